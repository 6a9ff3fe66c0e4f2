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


TITLE = "# Round 45's follow-up: round 43's fresh 02 behind the strong-current flight"
SCRIPT = "fresh02.py"
OUT = HERE / "fresh02"
"""Where the flights and results.md go (round 47's fresh.py sets these, the designs, the
folders and the flight)."""


def design() -> dict:
    (fresh02,) = [d for d in r43.fresh_designs() if d["name"] == "fresh 02"]
    return fresh02


def designs() -> list[dict]:
    return [design()]


def folder(d, seed: int) -> Path:
    return OUT / f"fresh02_s{seed}"


def flight(d, seed: int) -> str:
    """The flight flown on the design from seed's starts."""
    return STRONG


def seed_rows(d, seed: int) -> list[str]:
    """The design's rows of the seed's table (none where its flight is not flown yet)."""
    rows = r30.runs_of(r43.folder("sweep", d, seed), r43.folder("generalist", d, seed),
                       folder(d, seed))
    new, old = flight(d, seed), r43.flight(d, seed)
    if not any(r["policy"] == new for r in rows):
        return []
    best = best_stable_chi(rows, d["name"])["best"]
    out = []
    for policy, replaced in ((new, old), (old, "-")):
        text = r30.line(rows, d["name"], policy, (best, "rigid", replaced))
        out.append(text[:-1] + f"| {r30.best_chi_text(rows, d['name'])} | "
                   f"{r36c.aims(rows, d['name'], policy, best)} |")
    return out + [r30.line(rows, d["name"], best, ("-",) * 3) + " - | - | - |"]


def compare():
    out = [TITLE, "", f"Written by {SCRIPT} from the committed run tables; K = "
           f"{r43.STARTS} paired starts from each seed (round 43's), {r43.MAX_DAYS:g} d.", "",
           *r36c.design_lines(designs()), ""]
    for seed in (0, 1):
        lines = [line for d in designs() for line in seed_rows(d, seed)]
        if lines:
            out += [f"## Seed {seed}'s starts", "", *r30.header(COLUMNS), *lines, ""]
    (OUT / "results.md").write_text("\n".join(out))
    print("\n".join(out))


def main(argv):
    if argv[1:] == ["compare"]:
        compare()
    elif len(argv) == 3 and argv[1] == "fly" and argv[2] in ("0", "1"):
        seed = int(argv[2])
        OUT.mkdir(exist_ok=True)
        for d in sorted(designs(), key=lambda d: d["estimated_rigid_days"]):  # short first
            r43.fly([flight(d, seed)], d, folder(d, seed), seed)
    else:
        sys.exit(f"usage: {SCRIPT} fly SEED (0 or 1), or {SCRIPT} compare")


if __name__ == "__main__":
    main(sys.argv)
