"""Round 44's test (PROTOCOL.md): the exploration's flights (explorations/explore.py) on
four test designs drawn for the round, seed 6's 16 starts. From the repository root,
single-threaded:

    python results/campaigns/midcurrent_r44/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/midcurrent_r44/test.py fly LANE
    python results/campaigns/midcurrent_r44/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explorations" / "explore.py")
explore.HERE = HERE / "test"
explore.SEED, explore.STARTS, explore.START_SEED = 2074, 16, 6
explore.LANES = {1: ("01", "04"), 2: ("02", "03")}
explore.TITLE = "# Round 44's test: the strong-current flight below C_u I_max 2"


def test_designs() -> list[dict]:
    drawn = draw_designs(4, explore.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 2.0)
    for d in drawn:
        d["name"] = "midcurrent test " + d["name"].split()[-1]
    return drawn


explore.designs = test_designs

if __name__ == "__main__":
    explore.HERE.mkdir(exist_ok=True)
    explore.main(sys.argv)
