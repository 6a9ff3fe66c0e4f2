"""Writes results.md: round 29's planner without the repeat (`planner:35:30`) over full
deorbits of held-out 07, against strategy 2 at chi 24 (its fastest stable) from the same
starts, paired. From the repository root:

    python results/campaigns/planner_r29/compare.py

The ratio is the mean over the starts both reached of the paired ratio of days, with its
95 % bootstrap interval (`campaigns.analysis.mean_paired_ratio`); the median ratio and the
range are of the same pairs.
"""

import json
from pathlib import Path

import numpy as np

from campaigns.analysis import paired_ratios, ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
REFERENCE = "strategy2:24"


def main():
    out = ["# Round 29: the planner without the repeat on held-out 07", "",
           "Written by compare.py from the committed run tables (365 d).", "",
           "| campaign | flight | K | tumbles | median d | p95 peak [deg] | on-time | ratio to "
           "strategy 2 at chi 24 [95 % CI] | median ratio, range | solves, failed |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for folder in sorted(p for p in (HERE / "heldout").iterdir() if p.is_dir()):
        rows = read_runs(folder / "runs.parquet")
        case = rows[0]["case"]
        for policy in sorted({r["policy"] for r in rows}, key=lambda p: p == REFERENCE):
            runs = [r for r in rows if r["policy"] == policy]
            s = policy_summary(runs)
            ratio, spread, solver = "-", "-", "-"
            if policy != REFERENCE:
                ratio = ratio_cell(rows, policy, REFERENCE, case)
                pairs = paired_ratios(rows, policy, REFERENCE, case)
                spread = f"{np.median(pairs):.3f}, {pairs.min():.3f}-{pairs.max():.3f}"
                # A task's summary (its batch's counters) is on each of its rows.
                shares = [(json.loads(x["policy_summary"]), x["task_size"]) for x in runs
                          if x.get("policy_summary")]
                solves = sum(q.get("n_solves", 0) / n for q, n in shares)
                failed = sum(q.get("n_failures", 0) / n for q, n in shares)
                solver = f"{solves:.0f}, {failed:.0f}"
            out.append(f"| {folder.name} | {policy} | {s['runs']} | {s['tumbles']} | "
                       f"{s['days_osculating_median']:.1f} | {s['peak_libration_p95']:.1f} | "
                       f"{100 * s['on_fraction_median']:.0f} % | {ratio} | {spread} | "
                       f"{solver} |")
    out.append("")
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
