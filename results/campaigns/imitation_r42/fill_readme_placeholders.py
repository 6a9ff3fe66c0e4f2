from pathlib import Path
import sys
seed1_tumbles = sys.argv[1]  # e.g. "0"
runs = sys.argv[2]           # e.g. "768"
p = Path("README.md")
s = p.read_text()
intro = (f"On the 12 held-out designs it has no tumble in {runs} runs. Wherever strategy 2 has "
         "a stable chi it is\nno later than 1 % after strategy 2 at its best chi (01 1.008, 07 "
         "0.942 [0.938, 0.946] at\na lower p95 peak, 10 0.896, 02, 03, 09, 11 and 12 1.000), and "
         "it flies to the goal the two\ndesigns where strategy 2 tumbles at every chi. Where the "
         "switch binds, \"10 % sooner with a\nlower peak\" is **met on held-out 10** (0.896 [0.896, "
         "0.897] of strategy 2's time, p95 peak\n52 against 70 deg) and on five of six polar test "
         "designs (round 38, generalist31), and\nmissed on held-out 07 (5.8 % sooner at 36.4 deg "
         "against 37.1).")
s = s.replace("INTRO_HELDOUT", intro, 1)
summary = (f"It has no tumble in {runs}\nheld-out runs. It is 0.896 [0.896, 0.897] of strategy 2's "
           "best chi on 10 (both halves of\nthe 10 % aim met), 0.942 on 07 at a lower p95 peak, "
           "1.008 on 01, 1.000 on 02, 03, 09, 11\nand 12, and within 0.2 % of generalist39's time "
           "on 04, 05 and 06 (on 10 and 07 1.013 and\n1.008 of it).")
s = s.replace("HELDOUT_SUMMARY", summary, 1)
status = f'''  - no tumble over 32 paired starts on every held-out design: met (0 of {runs} runs);
  - no later than 1 % after strategy 2 at its best stable chi: met on every held-out
    design that has one (01 1.008, 07 0.942, 10 0.896, the others 1.000);
  - where the switch binds, 10 % sooner with a lower p95 peak: met on held-out 10 (10.4 %
    sooner, p95 peak 52 against 70 deg), missed on held-out 07 (5.8 % sooner at 36.4 deg
    against 37.1; generalist39 6.5 %); met on five of six polar test designs (round 38,
    generalist31);'''
s = s.replace("STATUS_HELDOUT", status, 1)
i = s.index("| 01 | behind 40 | 0, 0 | 49.0 | 48.1 |")
j = s.index("| 12 | behind 12 | 0, 0 | 16.5 | 16.5 |")
j = s.index("\n", j) + 1
t = seed1_tumbles
rows = f'''| 01 | behind 40 | 0, {t} | 49.0 | 48.2 | 1.008 [1.007, 1.009] (40, 1 %) | 1.028 | yes | - (off 1 %) |
| 02 | behind 16 | 0, {t} | 26.0 | 21.1 | 1.000 [0.997, 1.000] (16, 0 %) | 0.950 | yes | - |
| 03 | behind 16 | 0, {t} | 130.2 | 12.5 | 1.000 [1.000, 1.000] (16, 0 %) | 1.005 | yes | - |
| 04 | behind 45 | 0, {t} | 131.4 | 36.8 | strategy 2 tumbles at every chi | 1.847 | - | - |
| 05 | behind 45 | 0, {t} | 171.8 | 53.9 | strategy 2 tumbles at every chi | 4.520 | - | - |
| 06 | behind 25 | 0, {t} | not within 365 d | 27.5 | no chi arrives | - | - | - |
| 07 | cap 42.9 (a roll's energy at P - 1) behind 45 | 0, {t} | 30.1 | 36.4 | 0.942 [0.938, 0.946] (24, 7 %) | 0.448 | yes | no (peak lower, 5.8 % sooner) |
| 07, generalist39 (round 39) | cap 42.9 behind 45 | 0, 0 | 29.9 | 36.4 | 0.935 [0.930, 0.939] | 0.445 | yes | no (peak lower, 6.5 % sooner) |
| 07, generalist31 behind round 36's cap (P + 2) | cap 39.1 behind 45 | 0, 0 | 32.8 | 33.4 | 1.024 [1.018, 1.028] | 0.487 | no (2.4 % later) | no (peak lower, 2.4 % later) |
| 07, generalist31 behind round 34's cap (35) | cap 35 behind 45 | 0, 0 | 36.8 | 30.2 | 1.153 [1.145, 1.159] | 0.548 | no | no (peak lower, 15 % later) |
| 07, generalist31 uncapped (round 31) | behind 45 | 0, 0 | 25.4 | 48.8 | 0.798 [0.792, 0.806] | 0.380 | yes | no (20 % sooner, peak higher) |
| 08 | behind 45 | 0, {t} | not within 365 d | 30.4 | none stable | - | - | - |
| 09 | behind 12 | 0, {t} | 64.0 | 11.2 | 1.000 (12, 0 %) | 1.006 | yes | - |
| 10 | behind 45 | 0, {t} | 61.3 | 52.0 | 0.896 [0.896, 0.897] (9, 53 %) | 2.583 | yes | **yes** (peak lower, 10.4 % sooner) |
| 10, generalist39 (round 39) | behind 45 | 0, 0 | 60.5 | 50.4 | 0.885 [0.884, 0.886] | 2.549 | yes | **yes** (peak lower, 11.5 % sooner) |
| 11 | behind 12 | 0, {t} | 16.9 | 12.1 | 1.000 (12, 0 %) | 1.005 | yes | - |
| 12 | behind 12 | 0, {t} | 16.5 | 16.5 | 1.000 (12, 0 %) | 1.012 | yes | - |
'''
s = s[:i] + rows + s[j:]
p.write_text(s)
d = Path("docs/generalist_rounds.md")
s = d.read_text()
bullets = f'''- **No tumble in {runs} held-out runs**; elsewhere it flies as generalist39 does: 01 1.008
  of strategy 2's time at its best chi, 02, 03, 09, 11 and 12 1.000, 04, 05 and 06 within
  0.2 % of generalist39. Where the switch binds it gives back a little: 10 0.896 [0.896,
  0.897] of strategy 2's time (the 10 % aim still met, 10.4 % sooner at a p95 peak of 52.0
  deg against 69.7; generalist39 0.885), 07 0.942 [0.938, 0.946] at 36.4 deg (generalist39
  0.935), 1.013 and 1.008 of generalist39's time (seed 1's starts the same).'''
s = s.replace("HELDOUT_BULLETS", bullets, 1)
s += f'''- **Round 42's generalist42 meets the paper's-system aim**: taught the hinge 40
  specialist's currents in the wide frame (rounds 40-41) and flown there behind the switch
  without the training's caps, it is 1.009 and 1.019 of hinge 40's time at 44 and 65 deg
  at lower peaks, with no tumble in {runs} held-out runs and the 10 % aim still met on 10
  (0.896). Still missed: 10 % sooner on 07 (5.8 %).
'''
d.write_text(s)
