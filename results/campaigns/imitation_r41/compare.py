"""Writes results.md: round 41's candidate (round 40's lesson in the tilt_wide frame)
against generalist39 on PROTOCOL.md's rule, which is round 40's (its compare.py, read for
this round's flights), and, if it is chosen, its shipping flights. From the repository
root:

    python results/campaigns/imitation_r41/compare.py

The candidate's flights are in sources/val41_* (flown by imitation_r30/validate.sh with
ROUND=41); generalist39's are round 39's val39_*.
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
r40 = load_round_script(HERE.parent / "imitation_r40" / "compare.py")
r40.HERE, r40.ROUND = HERE, "41"
r40.TITLE = "# Round 41: round 40's lesson in the wide residual frame"

if __name__ == "__main__":
    r40.main()
