"""Writes explorations.md: the held-out explorations of validation round 9 (K = 32, 365 d,
behind round 4's limits), per design, against strategy 2 at its best chi and generalist12
uncapped behind the same limit, paired by start, with bootstrap intervals on the median
ratio. From the repository root:

    python results/campaigns/validation_g15/explorations/compare.py
"""

from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import bootstrap

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
BASELINES = CAMPAIGNS / "designs32" / "sources" / "designs32_baselines" / "runs.parquet"
G12 = CAMPAIGNS / "designs32_g12" / "sources"
BEST_CHI = {"design 01": 25, "design 04": None, "design 07": 25, "design 10": 8}
FLIGHTS = {"generalist12 behind the cap at flight": "heldout_g12cap_",
           "generalist15 seed 2": "heldout_g15s2_"}


def ratio(runs, reference):
    m = runs.merge(reference[["start", "days_goal_osculating"]], on="start",
                   suffixes=("", "_ref"))
    r = (m.days_goal_osculating / m.days_goal_osculating_ref).to_numpy(float)
    if len(r) < len(runs) or not np.all(np.isfinite(r)):
        return "-"
    ci = bootstrap((r,), np.median, random_state=0).confidence_interval
    return f"{np.median(r):.3f} [{ci.low:.3f}, {ci.high:.3f}]"


def main():
    baselines = pd.read_parquet(BASELINES)
    g12 = pd.concat(pd.read_parquet(f) for f in G12.glob("*/runs.parquet"))
    lines = ["| flight | design | K | tumbles | median d | p95 peak [deg] | ratio to strategy 2 "
             "at best chi [95 % CI] | ratio to generalist12 uncapped [95 % CI] |",
             "|---|---|---|---|---|---|---|---|"]
    for name, prefix in FLIGHTS.items():
        for folder in sorted(HERE.glob(prefix + "*")):
            runs = pd.read_parquet(folder / "runs.parquet")
            case = runs.case.iloc[0]
            chi = BEST_CHI[case]
            s2 = baselines[(baselines.case == case) & (baselines.policy == f"strategy2:{chi}")]
            uncapped = g12[g12.case == case]
            lines.append(
                f"| {name} | {case[-2:]} | {len(runs)} | {int(runs.tumbled.sum())} | "
                f"{np.median(runs.days_goal_osculating):.1f} | "
                f"{np.percentile(runs.peak_libration_deg, 95):.1f} | "
                f"{ratio(runs, s2) if chi else 'none stable'} | {ratio(runs, uncapped)} |")
    (HERE / "explorations.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
