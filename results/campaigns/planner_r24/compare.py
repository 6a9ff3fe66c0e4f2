"""Writes heldout10.md: round 24's periodic planner (`planner`, behind the switch at chi 45
with the cap at 45) on held-out design 10 from seed 0's starts 0-15 (365 d), paired with
strategy 2 at the design's best stable chi (`designs32`), the tilt hold (round 20) and
generalist23's shipped flight (round 22) on the same starts, from the committed run
tables. Ratios: the mean over the starts both reached the goal of days / the reference's
days, with a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From
the repository root:

    python results/campaigns/planner_r24/compare.py
"""

import json
from pathlib import Path

import numpy as np

from campaigns.analysis import best_stable_chi, mean_paired_ratio
from campaigns.engine import read_runs

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
CASE = "design 10"


def table(folder, starts):
    return [r for r in read_runs(folder / "runs.parquet")
            if r["case"] == CASE and r["start"] in starts]


def main():
    planner = read_runs(HERE / "heldout_s0_planner_10" / "runs.parquet")
    starts = {r["start"] for r in planner}
    base = table(CAMPAIGNS / "designs32" / "sources" / "designs32_baselines", starts)
    best = best_stable_chi(table(CAMPAIGNS / "designs32" / "sources" /
                                 "designs32_baselines", set(range(32))), CASE)
    flights = [
        (f"strategy 2 at its best chi ({best['chi_deg']:g})",
         [r for r in base if r["policy"] == best["best"]]),
        ("rigid tether", [r for r in base if r["policy"] == "rigid"]),
        ("tilt hold (round 20)",
         table(CAMPAIGNS / "tilt_r20" / "sources" / "tilt20_heldout_s0_010710", starts)),
        ("generalist23 seed 0, shipped (round 22)",
         table(CAMPAIGNS / "validation_r22" / "heldout" / "heldout_s0_g23wq45_10", starts)),
        ("periodic planner, bound 40 (round 24)", planner),
    ]
    rows = [r for _, runs in flights for r in runs]
    references = [(label, runs[0]["policy"]) for label, runs in flights[:4] if runs]
    out = [f"# Round 24: the periodic planner on held-out design 10 (K = {len(starts)}, "
           "seed 0's starts 0-15, 365 d, paired)", "",
           "| flight | tumbles | median d | p95 peak [deg] | Lorentz work a day [MJ, median] | "
           + " | ".join(f"ratio to {label}" for label, _ in references) + " |",
           "|" + "---|" * (5 + len(references))]
    for label, runs in flights:
        if not runs:
            out.append(f"| {label} | not flown |" + " |" * (3 + len(references)))
            continue
        days = [r["days_goal_osculating"] for r in runs if not r["tumbled"] and
                r["days_goal_osculating"] is not None and
                np.isfinite(r["days_goal_osculating"])]
        work = [abs(r["lorentz_work"]) / r["days_simulated"] / 1e6 for r in runs]
        peaks = [r["peak_libration_deg"] for r in runs]
        cells = []
        for _, ref in references:
            if ref == runs[0]["policy"]:
                cells.append("-")
                continue
            m = mean_paired_ratio(rows, runs[0]["policy"], ref, CASE)
            cells.append("-" if m is None else f"{m[0]:.3f} [{m[1]:.3f}, {m[2]:.3f}]")
        out.append(f"| {label} | {sum(r['tumbled'] for r in runs)} / {len(runs)} | "
                   f"{np.median(days):.1f} | {np.percentile(peaks, 95):.1f} | "
                   f"{np.median(work):.3f} | " + " | ".join(cells) + " |")
    # One policy summary per task (its systems together): the solver's counters.
    tasks = {r["policy_summary"]: r["task_wall_seconds"] for r in planner}
    summaries = [json.loads(text) for text in tasks]
    solves = sum(t["n_solves"] for t in summaries)
    median_ms = np.median([t["solve_wall_median"] for t in summaries]) * 1e3
    out += ["", f"The planner's solves: {solves} in {len(summaries)} tasks of "
            f"{len(planner) // len(summaries)} starts, "
            f"{sum(t['n_failures'] for t in summaries)} failed, "
            f"{sum(t['n_fallback_periods'] for t in summaries)} control periods on the "
            f"fallback; median solve {median_ms:.0f} ms (task medians; two tasks at a time "
            "on 2 cores), solves "
            f"{sum(t['solve_wall_total'] for t in summaries) / sum(tasks.values()):.0%} of "
            f"the tasks' wall time ({sum(tasks.values()) / 3600:.1f} h in all)."]
    (HERE / "heldout10.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
