"""Writes explorations.md: validation round 16's explorations of generalist20 (K = 32,
365 d, seed 0; never entered into a selection), from the committed run tables:

- the paper's system behind chi 45, per seed flown, against the three hinge-30 specialists
  flown bare, strategy 2 at its best chi and the shipped generalist19 behind the same limit;
- held-out designs behind round 4's limits (the chosen seed only), against strategy 2 at the
  design's best chi and the shipped generalist19.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_g20/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
G19_PAPER = CAMPAIGNS / "validation_g19" / "explorations"
G19_HELDOUT = CAMPAIGNS / "validation_r14" / "explorations"
CHOSEN = 2
"""The seed the rule chose (`../ranking.md`)."""


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")

    def shipped(rows, runs):
        return round10.same_limit(rows, runs, "generalist19")

    def paper_references(rows, runs):
        return (*(f"ppo-hinge30-seed{s}" for s in range(3)),
                f"strategy2:{round10.BEST_CHI[runs[0]['case']]}", shipped(rows, runs))

    def heldout_references(rows, runs):
        return round10.best_stable_chi(rows, runs[0]["case"])["best"], shipped(rows, runs)

    out = ["# generalist20: explorations (K = 32, 365 d, seed 0, paired)", "",
           "## The paper's system, behind chi 45", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to hinge 30 seed 0 | "
           "seed 1 | seed 2 | ratio to strategy 2 at best chi | ratio to generalist19 "
           "(shipped) |", "|" + "---|" * 10]
    flights = {f"generalist20 seed {s}" + (" (chosen)" if s == CHOSEN else ""):
               f"paper32_g20s{s}_chi45_*" for s in range(3)}
    out += round10.section(HERE, flights, (*round10.PAPER_REFERENCES[:2],
                                           *sorted(G19_PAPER.glob("paper32_g19s4_chi45_*"))),
                           paper_references)
    out += ["", "## Held-out designs, behind round 4's limits", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi | ratio to generalist19 (shipped) |", "|" + "---|" * 7]
    out += round10.section(HERE, {f"generalist20 seed {CHOSEN} (chosen)":
                                  f"heldout_g20s{CHOSEN}_*"},
                           (*round10.HELDOUT_REFERENCES,
                            *sorted(G19_HELDOUT.glob("heldout_g19s4_*"))), heldout_references)
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
