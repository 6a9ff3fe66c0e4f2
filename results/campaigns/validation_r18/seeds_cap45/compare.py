"""Writes cap45.md: generalist19's seven seeds on the validation cases where the equator cap
acts (03, 07, 08, 09; K = 8, seed 1, 200 d), flown per design, wide with the equator cap at
60 (round 18 and `../seeds`) and wide with it at 45 (this folder, flown after the round),
from the committed run tables. A start that tumbles or does not arrive counts as 200 d in
the medians, as the validation rule counts it. From the repository root:

    python results/campaigns/validation_r18/seeds_cap45/compare.py
"""

import math
import re
from pathlib import Path

import numpy as np

from campaigns.engine import read_runs

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
CASES = ("validation 03", "validation 07", "validation 08", "validation 09")
FLIGHTS = {
    "per design": (CAMPAIGNS / "validation_r14" / "sources", "val14_g19s*",
                   CAMPAIGNS / "validation_r18", "*/val18_g19s[0-9]_chi*"),
    "equator cap 60": (CAMPAIGNS / "validation_r18", "*/val18_g19wq_*",
                       CAMPAIGNS / "validation_r18", "seeds/val18_g19wqs*"),
    "equator cap 45": (HERE, "val18_g19wq45s*"),
}


NOTE = """Flown after round 18 (two at a time, about 11 min). The cap at 45 holds every run of every
seed on these cases (0 / 224); the cap at 60 tumbled seeds 0, 5 and 6 on validation 03.
Validation round 19 (`results/campaigns/validation_r19/`) ranks the shipped seed's flight
with the cap at 45 against round 18's.
"""


def rows_of(*pairs):
    rows = []
    for root, pattern in zip(pairs[::2], pairs[1::2], strict=True):
        for folder in sorted(root.glob(pattern)):
            rows += read_runs(folder / "runs.parquet")
    return rows


def seed_of(policy: str) -> int:
    return int(re.search(r"seed(\d+)", policy)[1])


def main():
    table = {}
    for flight, pairs in FLIGHTS.items():
        for r in rows_of(*pairs):
            if r["case"] in CASES:
                table.setdefault((seed_of(r["policy"]), flight, r["case"]), []).append(r)
    out = ["# The equator cap at 45 and at 60 over generalist19's seeds (K = 8, seed 1, 200 d)",
           "", "Per case: tumbles / runs, median days (a tumble or no arrival counts as 200).",
           "", "| seed | flight | " + " | ".join(CASES) + " |", "|" + "---|" * (2 + len(CASES))]
    for seed in sorted({k[0] for k in table}):
        for flight in FLIGHTS:
            cells = []
            for case in CASES:
                runs = table.get((seed, flight, case))
                if not runs:
                    cells.append("not flown")
                    continue
                days = [200.0 if r["tumbled"] or not math.isfinite(r["days_goal_osculating"])
                        else min(200.0, r["days_goal_osculating"]) for r in runs]
                tumbles = sum(bool(r["tumbled"]) for r in runs)
                cells.append(f"{tumbles} / {len(runs)}, {np.median(days):.1f}")
            out.append(f"| {seed} | {flight} | " + " | ".join(cells) + " |")
    out += ["", NOTE]
    (HERE / "cap45.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
