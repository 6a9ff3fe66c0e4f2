"""Writes explorations.md: validation round 11's explorations of generalist17 (K = 32, 365 d,
seed 0; never entered into a selection), with the tables and references of round 10's
script (`validation_g16/explorations/compare.py`). From the repository root:

    python results/campaigns/validation_g17/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
ROUND_10 = HERE.parents[1] / "validation_g16" / "explorations" / "compare.py"


def main():
    round10 = load_round_script(ROUND_10, "round10_compare")
    round10.explorations(HERE, "generalist17: explorations",
                         {"generalist17 seed 2 (chosen)": "paper32_g17s2_*",
                          "generalist17 seed 1": "paper32_g17s1_*"},
                         {"generalist17 seed 2 (chosen)": "heldout_g17s2_*"})


if __name__ == "__main__":
    main()
