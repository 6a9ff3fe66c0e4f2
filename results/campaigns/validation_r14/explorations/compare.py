"""Writes explorations.md: validation round 14's flights of its chosen seed, generalist19's
seed 4 (shipped as results/agents/generalist19), and of the two seeds trained for the
round (K = 32, 365 d, seed 0; never entered into a selection), from the committed run
tables:

- the paper's system behind chi 45: the shipped seed (flown in round 13, before this
  round's rule was written: `validation_g19/explorations`) and seeds 5 and 6 (flown after
  the ranking); and the shipped seed behind chi 30, the paper's switch; against the three
  hinge-30 specialists flown bare, strategy 2 at its best chi, generalist18 and
  generalist19's seed 2 behind the same limit;
- the 12 held-out designs behind round 4's limits, against strategy 2 at the design's best
  chi, generalist18 and generalist19's seed 2 (round 13's chosen seed);
- the same 12 flown again by the shipped seed from seed 1's 32 starts (no reference flew
  them, so no ratios): whether no tumble holds on other starts.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_r14/explorations/compare.py
"""

import math
from pathlib import Path

from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
G18 = CAMPAIGNS / "validation_g18" / "explorations"
G19 = CAMPAIGNS / "validation_g19" / "explorations"
SHIPPED = "generalist19 seed 4 (shipped)"


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def seed2(rows, runs):
        return round10.same_limit(rows, runs, "ppo-generalist19-seed2")

    def paper_references(rows, runs):
        return (*(f"ppo-hinge30-seed{s}" for s in range(3)),
                f"strategy2:{round10.BEST_CHI[runs[0]['case']]}",
                round10.same_limit(rows, runs, "generalist18"), seed2(rows, runs))

    def heldout_references(rows, runs):
        return (round10.best_stable_chi(rows, runs[0]["case"])["best"],
                round10.same_limit(rows, runs, "generalist18"), seed2(rows, runs))

    out = ["# Validation round 14: explorations (K = 32, 365 d, seed 0, paired)", "",
           "## The paper's system, behind chi 45 (and the shipped seed behind 30)", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to hinge 30 seed 0 | "
           "seed 1 | seed 2 | ratio to strategy 2 at best chi | ratio to generalist18 | "
           "ratio to generalist19 seed 2 |", "|" + "---|" * 11]
    paper = {f"{SHIPPED}, flown in round 13": "validation_g19/explorations/paper32_g19s4_*",
             "generalist19 seed 5": "validation_r14/explorations/paper32_g19s5_*",
             "generalist19 seed 6": "validation_r14/explorations/paper32_g19s6_*",
             f"{SHIPPED} behind 30": "validation_r14/explorations/paper32_g19s4_chi30_*"}
    out += round10.section(CAMPAIGNS, paper,
                           (*round10.PAPER_REFERENCES[:2],
                            *sorted(G18.glob("paper32_g18s0_chi*")),
                            *sorted(G19.glob("paper32_g19s2_chi*"))), paper_references)
    out += ["", "## Held-out designs, behind round 4's limits", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi | ratio to generalist18 | ratio to generalist19 seed 2 |", "|" + "---|" * 8]
    out += round10.section(HERE, {SHIPPED: "heldout_g19s4_*"},
                           (*round10.HELDOUT_REFERENCES, *sorted(G18.glob("heldout_g18s0_*")),
                            *sorted(G19.glob("heldout_g19s2_*"))), heldout_references)
    out += ["", "## Held-out designs from seed 1's starts (the shipped seed alone)", "",
            "| flight | case | tumbles | arrived | median d | p95 peak [deg] |", "|" + "---|" * 6]
    for folder in sorted(HERE.glob("heldout_s1_g19s4_*")):
        runs = read_runs(folder / "runs.parquet")
        s = policy_summary(runs)
        days = s["days_osculating_median"]
        median = "-" if days is None or not math.isfinite(days) else f"{days:.1f}"
        out.append(f"| {SHIPPED} | {runs[0]['case']} | {s['tumbles']} / {s['runs']} | "
                   f"{s['runs'] - s['not_reached']} | {median} | "
                   f"{s['peak_libration_p95']:.1f} |")
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
