"""Writes explorations.md: validation round 13's explorations of generalist19 (K = 32, 365 d,
seed 0; never entered into a selection), from the committed run tables:

- the paper's system behind chi 45 (the chosen seed, then the other two, and two more
  seeds trained after the protocol's list only to see how the seeds spread there; they
  were not validated; and the chosen seed behind 30, the paper's switch), against the
  three hinge-30 specialists flown bare, strategy 2 at its best chi and generalist18
  behind the same limit;
- held-out designs behind round 4's limits, against strategy 2 at the design's best chi,
  generalist18 and generalist12 behind the same limit.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_g19/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
G18 = CAMPAIGNS / "validation_g18" / "explorations"
CHOSEN = "generalist19 seed 2 (chosen)"
"""The seed the rule chose (`../ranking.md`); the flights' folders are tagged g19s2."""


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def paper_references(rows, runs):
        return (*(f"ppo-hinge30-seed{s}" for s in range(3)),
                f"strategy2:{round10.BEST_CHI[runs[0]['case']]}",
                round10.same_limit(rows, runs, "generalist18"))

    def heldout_references(rows, runs):
        return (round10.best_stable_chi(rows, runs[0]["case"])["best"],
                round10.same_limit(rows, runs, "generalist18"),
                round10.same_limit(rows, runs, "generalist12"))

    out = ["# generalist19: explorations (K = 32, 365 d, paired)", "",
           "## The paper's system, behind chi 45 (and the chosen seed behind 30)", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to hinge 30 seed 0 | "
           "seed 1 | seed 2 | ratio to strategy 2 at best chi | ratio to generalist18 behind "
           "the same limit |", "|" + "---|" * 10]
    out += round10.section(HERE, {CHOSEN: "paper32_g19s2_chi45_*",
                                   "generalist19 seed 0": "paper32_g19s0_chi45_*",
                                   "generalist19 seed 1": "paper32_g19s1_chi45_*",
                                   "generalist19 seed 3 (not validated)":
                                       "paper32_g19s3_chi45_*",
                                   "generalist19 seed 4 (not validated)":
                                       "paper32_g19s4_chi45_*",
                                   f"{CHOSEN} behind 30": "paper32_g19s2_chi30_*"},
                           (*round10.PAPER_REFERENCES[:2],
                            *sorted(G18.glob("paper32_g18s0_chi*"))), paper_references)
    out += ["", "## Held-out designs, behind round 4's limits", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi | ratio to generalist18 | ratio to generalist12 |", "|" + "---|" * 8]
    out += round10.section(HERE, {CHOSEN: "heldout_g19s2_*"},
                           (*round10.HELDOUT_REFERENCES, *sorted(G18.glob("heldout_g18s0_*"))),
                           heldout_references)
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
