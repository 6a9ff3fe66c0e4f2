"""A follow-up of rounds 46-47 (chooses nothing: the rules were fixed before it): round 43's
fresh designs whose flight the caps at strategy 2's peak change, fresh 02 (C_u I_max 1.89)
and fresh 05 (3.08), flown behind round 47's flight (read from round 43's sweep from each
seed's starts), from the same 16 starts of seeds 0 and 1 as round 43's flights, 365 d,
against strategy 2 at its best stable chi, the rigid tether and round 43's flight, paired.
From the repository root, single-threaded:

    python results/campaigns/peakceiling_r47/fresh.py fly SEED    # SEED 0 or 1
    python results/campaigns/peakceiling_r47/fresh.py compare     # writes fresh/results.md
"""
import sys
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.engine import read_runs
from campaigns.flights import sweep_flight
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r43 = load_round_script(CAMPAIGNS / "fresh_r43" / "flights.py")
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")  # runs_of, line, header
r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")  # aims, design_lines
NAMES = ("fresh 02", "fresh 05")
COLUMNS = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
           "ratio to round 43's flight", "strategy 2's best stable chi",
           "no later than 1 % after strategy 2 (medians)",
           "switch binds: 10 % sooner and a lower p95 peak")


def designs() -> list[dict]:
    return [d for d in r43.fresh_designs() if d["name"] in NAMES]


def folder(d, seed: int) -> Path:
    return HERE / "fresh" / f"fresh47_s{seed}_{d['name'].split()[-1]}"


def flight(d, seed: int) -> str:
    """Round 47's flight on the design, from its sweep from seed's starts."""
    return sweep_flight(d, read_runs(r43.folder("sweep", d, seed) / "runs.parquet"),
                        rules_round=47)


def compare():
    out = ["# A follow-up of rounds 46-47: round 43's fresh 02 and 05 behind round 47's flight",
           "", "Written by fresh.py from the committed run tables; K = "
           f"{r43.STARTS} paired starts from each seed (round 43's), {r43.MAX_DAYS:g} d.", "",
           *r36c.design_lines(designs()), ""]
    for seed in (0, 1):
        out += [f"## Seed {seed}'s starts", "", *r30.header(COLUMNS)]
        for d in designs():
            rows = r30.runs_of(r43.folder("sweep", d, seed), r43.folder("generalist", d, seed),
                               folder(d, seed))
            new, old = flight(d, seed), r43.flight(d, seed)
            if not any(r["policy"] == new for r in rows):
                continue
            best = best_stable_chi(rows, d["name"])["best"]
            for policy, replaced in ((new, old), (old, "-")):
                text = r30.line(rows, d["name"], policy, (best, "rigid", replaced))
                out.append(text[:-1] + f"| {r30.best_chi_text(rows, d['name'])} | "
                           f"{r36c.aims(rows, d['name'], policy, best)} |")
            out.append(r30.line(rows, d["name"], best, ("-",) * 3) + " - | - | - |")
        out.append("")
    (HERE / "fresh" / "results.md").write_text("\n".join(out))
    print("\n".join(out))


def main(argv):
    if argv[1:] == ["compare"]:
        compare()
    elif len(argv) == 3 and argv[1] == "fly" and argv[2] in ("0", "1"):
        seed = int(argv[2])
        (HERE / "fresh").mkdir(exist_ok=True)
        for d in sorted(designs(), key=lambda d: d["name"] != "fresh 05"):  # the short first
            r43.fly([flight(d, seed)], d, folder(d, seed), seed)
    else:
        sys.exit("usage: fresh.py fly SEED (0 or 1), or fresh.py compare")


if __name__ == "__main__":
    main(sys.argv)
