"""Round 49's held-out flights (PROTOCOL.md: flown only if its rule is adopted): held-out 07,
the polar class's one held-out design (strategy 2's p95 peak 37.1 deg at its fastest stable
chi, 24, on the committed fine sweep, so the roll cap at 42.9), behind round 49's flight,
from seed 0's and seed 1's 32 starts, 365 d, against strategy 2 at its best chi (seed 0),
the rigid tether and round 42's flight on the same starts (round 46's heldout.py's tables).
From the repository root, single-threaded:

    python results/campaigns/pitchcap_r49/heldout.py fly SEED    # SEED 0 or 1
    python results/campaigns/pitchcap_r49/heldout.py compare     # writes heldout/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import heldout_designs, select_designs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
r46 = load_round_script(HERE.parent / "peakcap_r46" / "heldout.py")
r46.HERE, r46.ROUND, r46.RULES_ROUND = HERE, 49, 49
r46.TITLE = "# Round 49's held-out flights: held-out 07 behind the pitch cap"
r46.REFERENCE = "round 42's flight"


def design() -> dict:
    (d07,) = select_designs(heldout_designs(), ["07"])
    return d07


r46.design = design
r46.folder = lambda seed: HERE / "heldout" / f"heldout_s{seed}_d49_07"
r46.reference = lambda seed: HERE.parent / "imitation_r42" / "heldout" / f"heldout_s{seed}_d42_07"

if __name__ == "__main__":
    r46.main(sys.argv)
