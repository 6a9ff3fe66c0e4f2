"""Writes results.md: round 43's flights (PROTOCOL.md), the shipped generalist42 on the six
fresh designs against strategy 2 at each design's best stable chi and the rigid tether,
paired, with the aims' verdicts, from seed 0's and seed 1's 16 starts apart. From the
repository root:

    python results/campaigns/fresh_r43/compare.py
"""
import json
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")  # runs_of, line, header
r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")  # aims, the tables' rows
flights = load_round_script(HERE / "flights.py")  # the designs, folders and starts
COLUMNS = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
           "strategy 2's best stable chi", "no later than 1 % after strategy 2 (medians)",
           "switch binds: 10 % sooner and a lower p95 peak")


def seed_section(designs, seed) -> list[str]:
    """Strategy 2's sweep and generalist42's flights from seed's 16 starts."""
    rows = r30.runs_of(*(flights.folder(kind, d, seed) for kind in ("sweep", "generalist")
                         for d in designs))
    cases = [d["name"] for d in designs if any(r["case"] == d["name"] for r in rows)]
    if not cases:
        return []
    out = [f"## Seed {seed}'s {flights.STARTS} starts", ""] + r36c.sweep_table(rows, cases)
    out += ["generalist42 behind its shipped flight:", ""] + r30.header(COLUMNS)
    for case in cases:
        best = best_stable_chi(rows, case)["best"]
        for policy in sorted({r["policy"] for r in rows if r["case"] == case and
                              r["policy"].endswith("generalist42")}):
            text = r30.line(rows, case, policy, (best, "rigid"))
            out.append(text[:-1] + f"| {r30.best_chi_text(rows, case)} | "
                       f"{r36c.aims(rows, case, policy, best)} |")
        if best is not None:
            out.append(r30.line(rows, case, best, ("-",) * 2) + " - | - | - |")
    return out + [""]


def main():
    designs = json.loads((HERE / "designs.json").read_text())
    assert [d["name"] for d in designs] == [d["name"] for d in flights.fresh_designs()], \
        "designs.json is not flights.fresh_designs(): write it again with flights.py designs"
    out = ["# Round 43: generalist42 on six designs drawn after it shipped", "",
           "Written by compare.py from the committed run tables; K = "
           f"{flights.STARTS} paired starts from each seed, {flights.MAX_DAYS:g} d.", ""]
    out += r36c.design_lines(designs) + [""]
    for seed in (0, 1):
        out += seed_section(designs, seed)
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
