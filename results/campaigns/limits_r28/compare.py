"""Writes results.md: round 28's validation of the limit rule on a bracketed sweep
(PROTOCOL.md), from the committed run table, and its verdict. From the repository root:

    python results/campaigns/limits_r28/compare.py

The ratios are the mean over the starts both reached of the paired ratio of days, with its
95 % bootstrap interval (`campaigns.analysis.mean_paired_ratio`).
"""

from pathlib import Path

from campaigns.analysis import mean_paired_ratio, ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CASE = "validation 01"
SHIPPED = "equator:45:shield:25:results/agents/generalist25"
RULE = "equator:45:shield:40:results/agents/generalist25"
REFERENCES = ("strategy2:25", "strategy2:40")


def main():
    rows = read_runs(HERE / "validation" / "val28_01" / "runs.parquet")
    out = ["# Round 28: the limit rule on a bracketed sweep, validation 01 (seed 2, K = 16, "
           "200 d)", "", "Written by compare.py from the committed run table.", "",
           "| flight | tumbles | median d | p95 peak [deg] | on-time | ratio to the shipped "
           "flight | ratio to strategy 2 at 40 |", "|---|---|---|---|---|---|---|"]
    for policy in (SHIPPED, RULE, *REFERENCES):
        runs = [r for r in rows if r["policy"] == policy and r["case"] == CASE]
        s = policy_summary(runs)
        name = {SHIPPED: "shipped (behind 25)", RULE: "rule (behind 40)"}.get(policy, policy)
        to_shipped, to_s2 = (
            "-" if policy == reference else ratio_cell(rows, policy, reference, CASE)
            for reference in (SHIPPED, "strategy2:40"))
        out.append(f"| {name} | {s['tumbles']} / {s['runs']} | "
                   f"{s['days_osculating_median']:.1f} | {s['peak_libration_p95']:.1f} | "
                   f"{100 * s['on_fraction_median']:.0f} % | {to_shipped} | {to_s2} |")
    rule_runs = [r for r in rows if r["policy"] == RULE and r["case"] == CASE]
    tumbles = sum(bool(r["tumbled"]) for r in rule_runs)
    ratio = mean_paired_ratio(rows, RULE, SHIPPED, CASE)
    passes = tumbles == 0 and ratio is not None and ratio[0] < 1.0
    out += ["", f"Verdict (PROTOCOL.md: no tumble in the rule's 16 runs and a mean paired "
                f"ratio below 1): tumbles {tumbles}, ratio {ratio[0]:.4f}: "
                f"**{'passes' if passes else 'fails'}**.", ""]
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
