"""Writes explorations.md: validation round 12's explorations of generalist18 (K = 32, 365 d,
seed 0; never entered into a selection), with the tables and references of round 10's
script (`validation_g16/explorations/compare.py`), and generalist17's seed 2 behind chi 30
as one more reference on the paper's system. From the repository root:

    python results/campaigns/validation_g18/explorations/compare.py
"""

import importlib.util
from pathlib import Path

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
ROUND_10 = CAMPAIGNS / "validation_g16" / "explorations" / "compare.py"
G17 = CAMPAIGNS / "validation_g17" / "explorations"


def main():
    spec = importlib.util.spec_from_file_location("round10_compare", ROUND_10)
    round10 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(round10)
    round10.explorations(
        HERE, "generalist18: explorations",
        {"generalist18 seed 0 (shipped)": "paper32_g18s0_*"},
        {"generalist18 seed 0 (shipped)": "heldout_g18s0_*"},
        paper_limit=45,
        extra_paper=("ratio to generalist17 seed 2 behind 30",
                     sorted(G17.glob("paper32_g17s2_*")),
                     "shield:30:runs/sweeps/generalist17/runs/ppo-generalist17-seed2"))


if __name__ == "__main__":
    main()
