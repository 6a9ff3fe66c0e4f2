"""Writes explorations.md: validation round 12's explorations of generalist18 (K = 32, 365 d,
seed 0; never entered into a selection), with the tables and references of round 10's
script (`validation_g16/explorations/compare.py`), and generalist17's seed 2 behind chi 30
as one more reference on the paper's system; and, after the protocol's list, generalist18 on
held-out 10 behind limits wider than strategy 2's best chi (8), against strategy 2 there and
generalist12 behind the same limit (`limits_g12`). From the repository root:

    python results/campaigns/validation_g18/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
G17 = CAMPAIGNS / "validation_g17" / "explorations"
LIMITS_G12_10 = CAMPAIGNS / "limits_g12" / "sources" / "limits_g12_10"


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")
    round10.explorations(
        HERE, "generalist18: explorations",
        {"generalist18 seed 0 (shipped) behind 45": "paper32_g18s0_chi45_*",
         "generalist18 seed 0 (shipped) behind 30": "paper32_g18s0_chi30_*"},
        {"generalist18 seed 0 (shipped)": "heldout_g18s0_*"},
        paper_limit="45 (and 30, after the protocol's list)",
        extra_paper=("ratio to generalist17 seed 2 behind 30",
                     sorted(G17.glob("paper32_g17s2_*")),
                     "shield:30:runs/sweeps/generalist17/runs/ppo-generalist17-seed2"))

    def limit_references(rows, runs):
        return (round10.best_stable_chi(rows, runs[0]["case"])["best"],
                round10.same_limit(rows, runs, round10.G12))
    out = ["", "## Held-out 10 behind wider limits (after the protocol's list)", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
           "best chi | ratio to generalist12 behind the same limit |", "|" + "---|" * 7]
    out += round10.section(HERE, {f"generalist18 seed 0 behind {chi}": f"limit_g18s0_10_chi{chi}"
                                  for chi in (30, 45)},
                           (*round10.HELDOUT_REFERENCES, LIMITS_G12_10), limit_references)
    with open(HERE / "explorations.md", "a") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
