"""PROTOCOL.md's follow-up, flown only if round 45's rule is adopted: round 43's fresh 02
(C_u I_max 1.89, the design that gave round 44 its lead, so not a clean test) behind the
strong-current flight, from the same 16 starts of seeds 0 and 1 as round 43's flights,
365 d, against strategy 2 at its best stable chi (round 43's sweeps), the rigid tether and
round 43's flight (behind strategy 2's chi 8), paired. From the repository root,
single-threaded:

    python results/campaigns/midcurrent_r45/fresh02.py fly SEED    # SEED 0 or 1
    python results/campaigns/midcurrent_r45/fresh02.py compare     # writes fresh02/results.md
"""
import sys
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.flights import SHIPPED_GENERALIST
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r43 = load_round_script(CAMPAIGNS / "fresh_r43" / "flights.py")
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")  # runs_of, line, header
r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")  # aims
STRONG = f"equator:45:shield:45:{SHIPPED_GENERALIST}"
COLUMNS = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
           "ratio to round 43's flight", "strategy 2's best stable chi",
           "no later than 1 % after strategy 2 (medians)",
           "switch binds: 10 % sooner and a lower p95 peak")


def design() -> dict:
    (fresh02,) = [d for d in r43.fresh_designs() if d["name"] == "fresh 02"]
    return fresh02


def folder(seed: int) -> Path:
    return HERE / "fresh02" / f"fresh02_s{seed}"


def compare():
    d = design()
    out = ["# Round 45's follow-up: round 43's fresh 02 behind the strong-current flight", "",
           "Written by fresh02.py from the committed run tables; K = "
           f"{r43.STARTS} paired starts from each seed (round 43's), {r43.MAX_DAYS:g} d.", "",
           *r36c.design_lines([d]), ""]
    for seed in (0, 1):
        rows = r30.runs_of(r43.folder("sweep", d, seed), r43.folder("generalist", d, seed),
                           folder(seed))
        old = r43.flight(d, seed)
        if not any(r["policy"] == STRONG for r in rows):
            continue
        best = best_stable_chi(rows, d["name"])["best"]
        out += [f"## Seed {seed}'s starts", "", *r30.header(COLUMNS)]
        for policy, reference in ((STRONG, old), (old, "-")):
            text = r30.line(rows, d["name"], policy, (best, "rigid", reference))
            out.append(text[:-1] + f"| {r30.best_chi_text(rows, d['name'])} | "
                       f"{r36c.aims(rows, d['name'], policy, best)} |")
        out += [r30.line(rows, d["name"], best, ("-",) * 3) + " - | - | - |", ""]
    (HERE / "fresh02" / "results.md").write_text("\n".join(out))
    print("\n".join(out))


def main(argv):
    if argv[1:] == ["compare"]:
        compare()
    elif len(argv) == 3 and argv[1] == "fly" and argv[2] in ("0", "1"):
        seed = int(argv[2])
        folder(seed).parent.mkdir(exist_ok=True)
        r43.fly([STRONG], design(), folder(seed), seed)
    else:
        sys.exit("usage: fresh02.py fly SEED (0 or 1), or fresh02.py compare")


if __name__ == "__main__":
    main(sys.argv)
