"""Writes explorations.md: validation round 17's explorations of generalist21's chosen seed
(0), per design (behind round 4's limits) and wide (behind chi 45 where C_u I_max >= 2), on
held-out 10 and 05 (K = 32, 365 d, seed 0; never entered into a selection), against
strategy 2 at the design's best chi and the shipped generalist19 behind round 4's limits
(`validation_r14/explorations`), from the committed run tables.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_g21/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
SHIPPED = CAMPAIGNS / "validation_r14" / "explorations"


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def references(rows, runs):
        case = runs[0]["case"]
        shipped = next(r["policy"] for r in rows if r["case"] == case and
                       r["policy"].endswith("results/agents/generalist19"))
        return round10.best_stable_chi(rows, case)["best"], shipped

    out = ["# Validation round 17: explorations (K = 32, 365 d, seed 0, paired)", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
           "best chi | ratio to generalist19 (shipped, per design) |", "|" + "---|" * 7]
    out += round10.section(HERE, {"generalist21 seed 0, per design": "heldout_s0_g21s0_*",
                                  "generalist21 seed 0, wide (chi 45)": "heldout_s0_g21ws0_*"},
                           (*round10.HELDOUT_REFERENCES,
                            SHIPPED / "heldout_g19s4_05", SHIPPED / "heldout_g19s4_10"),
                           references)
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
