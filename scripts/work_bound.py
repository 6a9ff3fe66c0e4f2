"""How much more Lorentz work than a flight could any attitude within a libration bound do?

Flies a policy over full deorbits on held-out designs from the campaigns' paired starts
and, at every control period, adds up the Lorentz work the flight did on the orbit, the
rigid tether's at full current at the same states, and the bound
(``baselines.work_bound``: full current and the best tether direction within each
libration bound). Writes JSON with, per design, the medians over the starts of the
bound and of the rigid tether over the flight's work, and the days flown (until both
goals, the osculating and the mean, are reached). From the repository root:

    python scripts/work_bound.py --designs 07 10 01 -k 8 --out runs/work_bound.json

About 20 s per start and deorbit month on one core.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np


def _parser():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--designs", nargs="+", default=["07"], help="held-out design numbers")
    p.add_argument("--policy", default=None,
                   help="a direct-strategy spec (default: strategy 2 at each design's best "
                        "stable chi from the committed sweeps, given by --chi)")
    p.add_argument("--chi", nargs="+", type=float, default=None,
                   help="strategy 2's chi per design [deg] (default: 24 on 07, 8 on 10, 40 "
                        "on 01, the fastest stable on the committed sweeps)")
    p.add_argument("-k", type=int, default=8, help="starts per design (seed 0's first k)")
    p.add_argument("--bounds", nargs="+", type=float,
                   default=[10.0, 20.0, 30.0, 35.0, 40.0, 45.0, 60.0, 90.0],
                   help="libration bounds [deg] in (0, 90]")
    p.add_argument("--max-days", type=float, default=365.0)
    p.add_argument("--out", type=Path, default=Path("runs/work_bound.json"))
    return p


BEST_CHI = {"07": 24.0, "10": 8.0, "01": 40.0}


def main(argv=None):
    args = _parser().parse_args(argv)
    from baselines.work_bound import WorkLedger, fly
    from campaigns.designs import design_case, heldout_designs, select_designs
    from campaigns.policies import build
    from campaigns.starts import draw_starts, simulator_of
    from edt_gym.core.layout import R_WORK

    if args.k < 1:
        raise SystemExit(f"-k = {args.k} must be >= 1")
    designs = select_designs(heldout_designs(), args.designs)
    if args.chi is not None and len(args.chi) != len(designs):
        raise SystemExit(f"--chi has {len(args.chi)} values for {len(designs)} designs")
    report = {"about": __doc__.split("\n\n")[0], "k": args.k, "seed": 0,
              "bounds_deg": args.bounds, "designs": []}
    for j, design in enumerate(designs):
        number = design["name"].split()[-1]
        if args.policy:
            spec = args.policy
        else:
            chi = args.chi[j] if args.chi is not None else BEST_CHI.get(number)
            if chi is None:
                raise SystemExit(f"no best chi known for design {number}: give --chi")
            spec = f"strategy2:{chi:g}"
        case = design_case(design)
        starts = draw_starts("random", 0, range(args.k), case)
        sim = simulator_of(starts)
        ledger = WorkLedger(sim, args.bounds)
        wall = time.perf_counter()
        fly(sim, build(spec, case.max_current), ledger, args.max_days,
            progress=lambda d, n, name=design["name"]: print(
                f"  {name}: day {d:.0f}, {n} running", file=sys.stderr, flush=True))
        tumbled = sim.tumbled
        ok = ~tumbled
        ratios = ledger.bound[ok] / ledger.flown[ok, None]
        report["designs"].append({
            "name": design["name"], "policy": spec, "starts": args.k,
            "tumbled": int(tumbled.sum()),
            "days_flown_median": float(np.median(ledger.seconds[ok]) / 86400.0),
            "rigid_over_flown_median": float(np.median(ledger.rigid[ok] / ledger.flown[ok])),
            "bound_over_flown_median": {f"{b:g}": float(np.median(ratios[:, i]))
                                        for i, b in enumerate(args.bounds)},
            "bound_over_flown_range": {f"{b:g}": [float(ratios[:, i].min()),
                                                  float(ratios[:, i].max())]
                                       for i, b in enumerate(args.bounds)},
            "sampling_check_median": float(np.median(
                ledger.relative / -np.array(sim.run_record)[:, R_WORK])),
            "wall_seconds": time.perf_counter() - wall})
        print(json.dumps(report["designs"][-1]), file=sys.stderr)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(report, indent=1, allow_nan=False)
    args.out.write_text(text + "\n")
    print(f"wrote {args.out}")
    return 0 if all(math.isfinite(d["days_flown_median"]) for d in report["designs"]) else 1


if __name__ == "__main__":
    raise SystemExit(main())
