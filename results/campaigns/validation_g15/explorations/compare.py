"""Writes explorations.md: the held-out explorations of validation round 9 (K = 32, 365 d,
behind round 4's limits), per design, against strategy 2 at its best chi and generalist12
uncapped behind the same limit: the mean of the paired ratios of deorbit days with a 95 %
paired bootstrap interval (`campaigns.stats.paired_bootstrap`, as the reports and
limits_g12/compare.py). From the repository root:

    python results/campaigns/validation_g15/explorations/compare.py
"""

from pathlib import Path

from campaigns.analysis import mean_paired_ratio
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
BASELINES = CAMPAIGNS / "designs32" / "sources" / "designs32_baselines" / "runs.parquet"
G12 = CAMPAIGNS / "designs32_g12" / "sources"
BEST_CHI = {"design 01": 25, "design 04": None, "design 07": 25, "design 10": 8}
FLIGHTS = {"generalist12 behind the cap at flight": "heldout_g12cap_",
           "generalist15 seed 2": "heldout_g15s2_"}


def ratio_cell(rows, policy, reference, case):
    ratio = mean_paired_ratio(rows, policy, reference, case)
    return "-" if ratio is None else "{:.3f} [{:.3f}, {:.3f}]".format(*ratio)


def main():
    baselines = read_runs(BASELINES)
    g12 = [r for f in sorted(G12.glob("*/runs.parquet")) for r in read_runs(f)]
    lines = ["| flight | design | K | tumbles | median d | p95 peak [deg] | ratio to strategy 2 "
             "at best chi [95 % CI] | ratio to generalist12 uncapped [95 % CI] |",
             "|---|---|---|---|---|---|---|---|"]
    for name, prefix in FLIGHTS.items():
        for folder in sorted(HERE.glob(prefix + "*")):
            runs = read_runs(folder / "runs.parquet")
            case, policy = runs[0]["case"], runs[0]["policy"]
            uncapped = [r for r in g12 if r["case"] == case][0]["policy"]
            rows = runs + baselines + g12
            s = policy_summary(runs)
            chi = BEST_CHI[case]
            to_s2 = ratio_cell(rows, policy, f"strategy2:{chi}", case) if chi else "none stable"
            lines.append(
                f"| {name} | {case[-2:]} | {s['runs']} | {s['tumbles']} | "
                f"{s['days_osculating_median']:.1f} | {s['peak_libration_p95']:.1f} | "
                f"{to_s2} | {ratio_cell(rows, policy, uncapped, case)} |")
    (HERE / "explorations.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
