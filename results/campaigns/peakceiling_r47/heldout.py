"""Round 47's held-out flights (PROTOCOL.md: flown only if its rule is adopted): held-out 10
behind round 47's flight (strategy 2's p95 peak 69.7 deg there, so the cap at the ceiling,
58), from seed 0's and seed 1's 32 starts, 365 d, against strategy 2 at its best chi (seed
0), the rigid tether and round 46's flight on the same starts (round 46's heldout.py's
tables). From the repository root, single-threaded:

    python results/campaigns/peakceiling_r47/heldout.py fly SEED    # SEED 0 or 1
    python results/campaigns/peakceiling_r47/heldout.py compare     # writes heldout/results.md
"""
import sys
from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
r46 = load_round_script(HERE.parent / "peakcap_r46" / "heldout.py")
r46.HERE, r46.ROUND, r46.RULES_ROUND = HERE, 47, 47
r46.TITLE = "# Round 47's held-out flights: held-out 10 behind the cap's ceiling"
r46.REFERENCE = "round 46's flight"
r46.NOTE = ""
r46.reference = lambda seed: HERE.parent / "peakcap_r46" / "heldout" / f"heldout_s{seed}_d46_10"

if __name__ == "__main__":
    r46.main(sys.argv)
