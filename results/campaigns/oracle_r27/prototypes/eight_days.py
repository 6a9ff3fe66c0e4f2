"""Round 27's exploration driver: the look-ahead oracle (or strategy 2) over the first days
from seed 0's first K starts of a held-out design, with the orbit's energy removed a day
(the Lorentz work with the inertial velocity, ``baselines.work_bound.WorkLedger``).

    python results/campaigns/oracle_r27/prototypes/eight_days.py 07 8 8 36 30

Arguments: DESIGN K DAYS PEAK TARGET [CHIS [HORIZON_ORBITS [CONSTANTS [CONTINUATION]]]];
PEAK 0 flies strategy 2 at chi TARGET instead; CONSTANTS are fractions of I_max held for a
segment ("-" for none), CONTINUATION the base chi of a rollout. Prints to the terminal only.
"""

import json
import sys
import time

import numpy as np

from baselines.lookahead import DEFAULT_CHIS_DEG, LookaheadOracle
from baselines.work_bound import WorkLedger, fly
from campaigns.designs import design_case, heldout_designs, select_designs
from campaigns.policies import build
from campaigns.starts import draw_starts, simulator_of
from edt_gym.core import layout as L


def main(argv):
    design, k, days = argv[0], int(argv[1]), float(argv[2])
    peak, target = float(argv[3]), float(argv[4])
    chis = [float(c) for c in argv[5].split(",")] if len(argv) > 5 else DEFAULT_CHIS_DEG
    horizon = float(argv[6]) if len(argv) > 6 else 1.0
    constants = [float(c) for c in argv[7].split(",")] if len(argv) > 7 and argv[7] != "-" \
        else []
    continuation = float(argv[8]) if len(argv) > 8 else None
    case = design_case(select_designs(heldout_designs(), [design])[0])
    starts = draw_starts("random", 0, range(k), case)
    sim = simulator_of(starts)
    if peak == 0:
        policy = build(f"strategy2:{target:g}", case.max_current)
    else:
        policy = LookaheadOracle(peak, target, chis, horizon_orbits=horizon,
                                 constants=constants, continuation_chi_deg=continuation)
        policy.attach(sim)
    ledger = WorkLedger(sim, (90.0,))
    wall = time.time()
    fly(sim, policy, ledger, days)
    run = np.array(sim.run_record)
    per_day = ledger.flown / (ledger.seconds / 86400.0) / 1e6
    print(argv, "wall", round(time.time() - wall), "s")
    print("orbit energy removed, MJ a day", per_day.round(3), "median",
          round(float(np.median(per_day)), 3))
    print("peak", np.degrees(np.maximum(run[:, L.R_MAX_THETA], run[:, L.R_MAX_PHI])).round(1))
    print("tumbled", int((run[:, L.R_STATUS] == L.STATUS_TUMBLED).sum()))
    if hasattr(policy, "summary"):
        print(json.dumps(policy.summary()))


if __name__ == "__main__":
    main(sys.argv[1:])
