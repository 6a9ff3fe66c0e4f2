"""Writes explorations.md: validation round 19's chosen flight, the shipped generalist19 wide
with the equator cap at 45 (`equator:45:shield:45:results/agents/generalist19` on the
strong-current held-out designs 04, 05, 08 and 10), from seed 0's and seed 1's 32 starts
(365 d), against strategy 2 at the design's best chi (seed 0's starts only), the same model
per design (`validation_r14/explorations`) and round 18's flight with the cap at 60
(`validation_r18/explorations`), from the committed run tables.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_r19/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
PER_DESIGN = CAMPAIGNS / "validation_r14" / "explorations"
CAP_60 = CAMPAIGNS / "validation_r18" / "explorations"
DESIGNS = ("04", "05", "08", "10")


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def flight_of(rows, case, head):
        return next(r["policy"] for r in rows if r["case"] == case and
                    r["policy"].startswith(head) and
                    r["policy"].endswith("results/agents/generalist19"))

    def seed0_references(rows, runs):
        case = runs[0]["case"]
        return (round10.best_stable_chi(rows, case)["best"], flight_of(rows, case, "shield:"),
                flight_of(rows, case, "equator:60:"))

    def seed1_references(rows, runs):
        case = runs[0]["case"]
        return flight_of(rows, case, "shield:"), flight_of(rows, case, "equator:60:")

    flight = "generalist19, wide, equator cap 45"
    out = ["# Validation round 19: the chosen flight on the strong-current held-out designs "
           "(K = 32, 365 d, paired)", "", "## Seed 0's starts", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
           "best chi | ratio to per design | ratio to equator cap 60 |", "|" + "---|" * 8]
    out += round10.section(HERE, {flight: "heldout_s0_g19wq45_*"},
                           (*round10.HELDOUT_REFERENCES,
                            *(PER_DESIGN / f"heldout_g19s4_{d}" for d in DESIGNS),
                            *(CAP_60 / f"heldout_s0_g19wq_{d}" for d in DESIGNS)),
                           seed0_references)
    out += ["", "## Seed 1's starts", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to per design | "
            "ratio to equator cap 60 |", "|" + "---|" * 7]
    out += round10.section(HERE, {flight: "heldout_s1_g19wq45_*"},
                           (*(PER_DESIGN / f"heldout_s1_g19s4_{d}" for d in DESIGNS),
                            *(CAP_60 / f"heldout_s1_g19wq_{d}" for d in DESIGNS)),
                           seed1_references)
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
