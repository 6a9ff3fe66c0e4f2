"""Writes explorations.md: validation round 18's chosen flight, the shipped generalist19
wide with the cap at 60 near the equator (`equator:60:shield:45:results/agents/generalist19`
on the strong-current held-out designs 04, 05, 08 and 10; every other design flies as per
design), from seed 0's and seed 1's 32 starts (365 d), against strategy 2 at the design's
best chi (seed 0's starts only: no reference flew seed 1's) and the same model per design
(behind round 4's limits, `validation_r14/explorations`), from the committed run tables.
And strategy 2 behind the capped switch on held-out 10 (`capdiag_s2_10`, flown after round
17).

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_r18/explorations/compare.py
"""

from pathlib import Path

from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
PER_DESIGN = CAMPAIGNS / "validation_r14" / "explorations"
DESIGNS = ("04", "05", "08", "10")


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def per_design(rows, case):
        return next(r["policy"] for r in rows if r["case"] == case and
                    r["policy"].startswith("shield:") and
                    r["policy"].endswith("results/agents/generalist19"))

    def seed0_references(rows, runs):
        case = runs[0]["case"]
        return round10.best_stable_chi(rows, case)["best"], per_design(rows, case)

    def seed1_references(rows, runs):
        return (per_design(rows, runs[0]["case"]),)

    flight = "generalist19, wide, equator cap 60"
    out = ["# Validation round 18: the chosen flight on the strong-current held-out designs "
           "(K = 32, 365 d, paired)", "",
           "## Seed 0's starts", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
           "best chi | ratio to generalist19 per design |", "|" + "---|" * 7]
    out += round10.section(HERE, {flight: "heldout_s0_g19wq_*"},
                           (*round10.HELDOUT_REFERENCES,
                            *(PER_DESIGN / f"heldout_g19s4_{d}" for d in DESIGNS)),
                           seed0_references)
    out += ["", "## Seed 1's starts", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to generalist19 "
            "per design |", "|" + "---|" * 6]
    out += round10.section(HERE, {flight: "heldout_s1_g19wq_*"},
                           tuple(PER_DESIGN / f"heldout_s1_g19s4_{d}" for d in DESIGNS),
                           seed1_references)
    out += ["", "## Strategy 2 behind the capped switch on held-out 10 (seed 0)", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi |", "|" + "---|" * 6]
    capped = read_runs(HERE / "capdiag_s2_10" / "runs.parquet")
    rows = round10.rows_of(*round10.HELDOUT_REFERENCES) + capped
    best = round10.best_stable_chi(rows, capped[0]["case"])["best"]
    for policy in dict.fromkeys(r["policy"] for r in capped):
        out.append(round10.line(rows, [r for r in capped if r["policy"] == policy], (best,),
                                policy))
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
