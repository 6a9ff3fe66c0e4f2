"""A second exploration of the pitch cap (chooses nothing yet; no held-out, test or fresh
design flown): on designs like held-out 07, where the aim where the switch binds is still
missed. Round 36's validation designs (round 26's eight near-polar heavy-sub-satellite
explorations 7-14, seeds 2043 and 2044; round 38 chose the polar cap's margin on them),
seed 5's 8 starts, 200 d, against round 26's strategy 2 sweep of them (P, strategy 2's p95
peak at its fastest stable chi, as rounds 36 and 38 read it). generalist42 behind today's
polar flight (the roll cap at P - 1, ``campaigns.flights.polar_cap_deg``) and behind it
with pitch caps of 10, 15 and 20 deg. From the repository root, single-threaded:

    python results/campaigns/pitchcap_r49/explorations/explore2.py fly LANE   # 1 or 2
    python results/campaigns/pitchcap_r49/explorations/explore2.py compare
"""
import math
import statistics
import sys
from pathlib import Path

from campaigns.flights import SHIPPED_GENERALIST, polar_cap_deg
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
r36 = load_round_script(CAMPAIGNS / "caps_r36" / "flights.py")
PITCH_CAPS_DEG = (10, 15, 20)
STARTS, START_SEED, MAX_DAYS = 8, 5, 200.0


def folder(case) -> Path:
    return HERE / "explore2" / f"fly49_{case.name.replace(' ', '')}"


def flights(peak) -> list[str]:
    today = f"cap:{polar_cap_deg(peak):g}:shield:45:{SHIPPED_GENERALIST}"
    return [today, *(f"pitch:{q}:{today}" for q in PITCH_CAPS_DEG)]


def fly(lane):
    for k, (case, peak) in enumerate(r36.validation_cases()):
        if k % 2 == lane - 1:
            r36.fly(flights(peak), [case], STARTS, START_SEED, MAX_DAYS, folder(case))


def compare():
    r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
    r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
    cases = r36.validation_cases()
    rows = r30.runs_of(*r36.ROUND26, *(folder(c) for c, _ in cases))
    out = ["# Exploration after round 47 (chooses nothing): the pitch cap on designs like "
           "held-out 07", "", f"Round 36's validation designs, seed {START_SEED}'s {STARTS} "
           f"starts, {MAX_DAYS:g} d (a median past it counts as {MAX_DAYS:g} d in the "
           "geometric mean).", ""]
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to today's flight",
                       "median peak pitch / roll [deg]", "strategy 2's best stable chi, P",
                       "switch binds: 10 % sooner and a lower p95 peak"))
    logs = {}
    for case, peak in cases:
        if not (folder(case) / "summary.json").exists():
            continue
        best = r36.strategy2_peak(rows, case.name)[0]
        flown = flights(peak)
        for k, policy in enumerate(flown):
            mine = [r for r in rows if r["case"] == case.name and r["policy"] == policy]
            days = policy_summary(mine)["days_osculating_median"]
            logs.setdefault(k, []).append(math.log(min(days or MAX_DAYS, MAX_DAYS)))
            angles = (f"{statistics.median(r['max_abs_theta_deg'] for r in mine):.1f} / "
                      f"{statistics.median(r['max_abs_phi_deg'] for r in mine):.1f}")
            out.append(r30.line(rows, case.name, policy, (best, "-" if k == 0 else flown[0]))
                       [:-1] + f"| {angles} | {r30.best_chi_text(rows, case.name)}, {peak:.1f} "
                       f"| {r36c.aims(rows, case.name, policy, best).split(' | ')[1]} |")
    base = ["cap at P - 1 (today's)", *(f"pitch cap {q} behind it" for q in PITCH_CAPS_DEG)]
    out += ["", "Geometric mean of the median days over the designs flown:", ""]
    out += [f"- {base[k]}: {math.exp(statistics.fmean(v)):.2f} d" for k, v in logs.items()]
    (HERE / "explore2.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    if sys.argv[1:] == ["compare"]:
        compare()
    elif len(sys.argv) == 3 and sys.argv[1] == "fly" and sys.argv[2] in ("1", "2"):
        fly(int(sys.argv[2]))
    else:
        sys.exit("usage: explore2.py fly LANE (1 or 2), or explore2.py compare")
