"""The exploration's second set (chooses nothing): explore.py's flights with a third cap,
P - 6, on four more designs, ``draw_designs(4, 2078)`` of the candidates with C_u I_max in
[1, 4) (where strategy 2 is likelier to have a stable chi: two of explore.py's four, at
5.8 and 3.8, had none), named "peakcap 05-08", seed 9's 8 starts, 365 d. From the
repository root, single-threaded:

    python results/campaigns/peakcap_r46/explorations/explore2.py sweep LANE   # 1 or 2
    python results/campaigns/peakcap_r46/explorations/explore2.py fly LANE
    python results/campaigns/peakcap_r46/explorations/explore2.py compare      # results2.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explore.py")
explore.SEED = 2078
explore.MARGINS_DEG = (3.0, 6.0, 12.0)
explore.LANES = {1: ("05", "08"), 2: ("06", "07")}
explore.TITLE += ", second set"


def designs() -> list[dict]:
    drawn = draw_designs(4, explore.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 4.0)
    for d, n in zip(drawn, ("05", "06", "07", "08")):
        d["name"] = f"peakcap {n}"
    return drawn


explore.designs = designs

if __name__ == "__main__":
    explore.RESULTS = "results2.md"
    explore.main(sys.argv)
