"""Writes results.md: round 27's look-ahead oracle (`baselines.lookahead`, spec
`oracle[:PEAK[:TARGET]]`) against strategy 2 at each design's fastest stable chi, paired,
and the kinematic bound of `scripts/work_bound.py` (`work_bound.json`). From the
repository root:

    python results/campaigns/oracle_r27/compare.py

Every folder in flights/ is one campaign (seed 0's first K starts of a held-out design,
365 d) that flew the oracle beside strategy 2 at the design's fastest stable chi; the
ratios are the mean over the starts both reached of the paired ratio of days, with its
95 % bootstrap interval (`campaigns.analysis.mean_paired_ratio`).
"""

import json
from pathlib import Path

from campaigns.analysis import ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent


def _num(x, fmt=".1f"):
    return "-" if x is None or x != x else format(x, fmt)


def flight_table() -> list[str]:
    out = ["| campaign | case | policy | K | tumbles | median d | p95 peak [deg] | on "
           "fraction (median) | ratio to strategy 2 [95 % CI] | the oracle's choices |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for folder in sorted(p for p in (HERE / "flights").iterdir() if p.is_dir()):
        rows = read_runs(folder / "runs.parquet")
        for case in sorted({r["case"] for r in rows}):
            mine = [r for r in rows if r["case"] == case]
            reference = next(p for p in sorted({r["policy"] for r in mine})
                             if p.startswith("strategy2:"))
            for policy in sorted({r["policy"] for r in mine}):
                runs = [r for r in mine if r["policy"] == policy]
                s = policy_summary(runs)
                choices = "-"
                summaries = [json.loads(r["policy_summary"]) for r in runs
                             if r.get("policy_summary")]
                if summaries:
                    shares = [sum(x["chosen_share"][j] for x in summaries) / len(summaries)
                              for j in range(len(summaries[0]["chis_deg"]))]
                    choices = ", ".join(f"{c:g}: {v:.2f}" for c, v in
                                        zip(summaries[0]["chis_deg"], shares))
                    fallback = sum(x["fallback_share"] for x in summaries) / len(summaries)
                    choices += f"; fallback {fallback:.3f}"
                ratio = "-" if policy == reference else ratio_cell(mine, policy, reference, case)
                out.append(f"| {folder.name} | {case} | {policy} | {s['runs']} | "
                           f"{s['tumbles']} | {_num(s['days_osculating_median'])} | "
                           f"{_num(s['peak_libration_p95'])} | "
                           f"{_num(s['on_fraction_median'], '.3f')} | {ratio} | "
                           f"{choices} |")
    return out


def bound_table() -> list[str]:
    path = HERE / "work_bound.json"
    if not path.exists():
        return ["(work_bound.json not yet written)"]
    report = json.loads(path.read_text())
    bounds = report["bounds_deg"]
    out = ["| design | flight | K | rigid tether / flight | " +
           " | ".join(f"within {b:g}" for b in bounds) + " |",
           "|---|---|---|---|" + "---|" * len(bounds)]
    for d in report["designs"]:
        out.append(f"| {d['name']} | {d['policy']} | {d['starts']} | "
                   f"{d['rigid_over_flown_median']:.3f} | " +
                   " | ".join(f"{d['bound_over_flown_median'][f'{b:g}']:.2f}"
                              for b in bounds) + " |")
    return out


def main():
    lines = ["# Round 27: the look-ahead oracle and the kinematic bound", "",
             "Written by compare.py from the committed run tables.", "",
             "## Full deorbits (seed 0's starts, 365 d)", "", *flight_table(), "",
             "## The kinematic bound (`scripts/work_bound.py`)", "",
             "Lorentz work on the orbit (inertial velocity) that full current with the best "
             "tether direction within each libration bound [deg] allows, over the flight's "
             "(strategy 2 at the design's fastest stable chi, full deorbits from seed 0's "
             "first K starts), at the same states; medians over the starts.", "",
             *bound_table(), ""]
    (HERE / "results.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
