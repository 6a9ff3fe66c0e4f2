"""Writes results.md: round 39's candidate (generalist31 taught generalist25's actions on
the equatorial strong-current designs, DAgger) against generalist31 on PROTOCOL.md's rule,
which is round 37's (its compare.py, read for this round's flights). From the repository
root:

    python results/campaigns/imitation_r39/compare.py

The candidate's flights are in sources/val39_* (flown by imitation_r30/validate.sh with
ROUND=39), generalist31's are round 31's val31_* (the same network, byte for byte).
"""

import importlib.util
from pathlib import Path

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("compare37", HERE.parent / "imitation_r37" /
                                               "compare.py")
r37 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(r37)
r37.HERE, r37.ROUND = HERE, "39"
r37.TITLE = "# Round 39: generalist31 taught generalist25's equatorial actions, with DAgger"

if __name__ == "__main__":
    r37.main()
