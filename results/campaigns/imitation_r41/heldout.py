"""Round 41's shipping flights (PROTOCOL.md: flown only if the candidate is chosen), as
round 40's heldout.py flies them, from the repository root, single-threaded:

    python results/campaigns/imitation_r41/heldout.py LANE     # LANE 1 or 2

The candidate was shipped by round 42 and moved to results/agents/generalist42 (a byte
copy): to fly these again, name that path below (the folders here name the old one, so
their runs would not be kept by a resume).
"""
import sys
from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
r40 = load_round_script(HERE.parent / "imitation_r40" / "heldout.py")

if __name__ == "__main__":
    r40.main(sys.argv, "results/agents/candidates/ppo-dagger41r1-seed0", "41", HERE)
