#!/usr/bin/env python
"""How much Lorentz work could a current law do on a design? The periodic-libration
estimate of :mod:`baselines.optimal.periodic` (an estimate, not a bound: read its
docstring), per design and angle bound, as a ratio to the rigid tether's Lorentz work per
day; compare it with a flight's ``lorentz_work / days`` over the rigid tether's.

    python scripts/periodic_work.py --designs 01 07 10                # held-out designs
    python scripts/periodic_work.py --validation 05 09 --bounds 30 45
    python scripts/periodic_work.py --designs 10 --orbits 2 --longitudes 0 90 180 270

Writes ``runs/periodic_work/periodic_work.json`` (``--out``) and prints a table. Each design and
bound takes one IPOPT solve per longitude and initial guess (about 10-20 s a longitude on
this machine's cores).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from baselines.optimal.dipole import Dipole
from baselines.optimal.periodic import DEFAULT_LONGITUDES_DEG, work_estimate
from campaigns.designs import (
    SYSTEM_KEYS,
    control_authority,
    equatorial_validation_designs,
    heldout_designs,
    select_designs,
    validation_designs,
)
from edt_gym.io import write_json
from edt_gym.params import Environment, TetherSystem


def _range_deg(angles) -> list[float]:
    return [float(np.degrees(angles.min())), float(np.degrees(angles.max()))]


def design_estimates(design: dict, bounds, orbits: int, longitudes, segments: int) -> dict:
    system = TetherSystem(**{k: design[k] for k in SYSTEM_KEYS})
    epoch = f"{int(design['year'])}-01-01T00:00:00"
    dipole = Dipole.from_environment(Environment(field_model="igrf14", epoch=epoch))
    rows = []
    for bound in bounds:
        t0 = time.perf_counter()
        b = work_estimate(system, dipole, design["inclination_deg"], design["initial_altitude"],
                          longitudes_deg=longitudes, angle_bound_deg=bound, orbits=orbits,
                          segments_per_orbit=segments)
        rows.append({
            "angle_bound_deg": bound, "ratio_to_rigid": b.ratio,
            "longitudes": [{"longitude_deg": lon, "work": o.work, "rigid_work": o.rigid_work,
                            "guess": o.guess, "status": o.status,
                            "mean_abs_fraction": float(np.abs(o.fractions).mean()),
                            "theta_range_deg": _range_deg(o.states[:, 0]),
                            "phi_range_deg": _range_deg(o.states[:, 1])}
                           for lon, o in zip(b.longitudes_deg, b.orbits)]})
        print(f"  {design['name']}, bound {bound:g} deg: {b.ratio:.3f} of the rigid tether's "
              f"work ({time.perf_counter() - t0:.0f} s)", flush=True)
    return {"name": design["name"], "inclination_deg": design["inclination_deg"],
            "control_authority": control_authority(design), "bounds": rows}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--designs", nargs="*", default=None, metavar="NN",
                   help="held-out designs by number (default: 01 07 10, where the switch binds)")
    p.add_argument("--validation", nargs="*", default=None, metavar="NN",
                   help="validation designs by number")
    p.add_argument("--bounds", nargs="+", type=float, default=[30.0, 45.0, 60.0],
                   metavar="DEG", help="angle bounds [deg] in (0, 80] (default 30 45 60)")
    p.add_argument("--orbits", type=int, default=1, help="the period in orbits (default 1)")
    p.add_argument("--longitudes", nargs="+", type=float, default=list(DEFAULT_LONGITUDES_DEG),
                   metavar="DEG", help="dipole longitudes lambda_m averaged over [deg]")
    p.add_argument("--segments", type=int, default=96, help="segments an orbit (default 96)")
    p.add_argument("--out", type=Path, default=Path("runs/periodic_work"))
    args = p.parse_args(argv)

    designs = []
    if args.designs is not None or args.validation is None:
        designs += select_designs(heldout_designs(), args.designs or ["01", "07", "10"])
    if args.validation:
        designs += select_designs(validation_designs() + equatorial_validation_designs(),
                                  args.validation)
    out = []
    for design in designs:
        print(f"{design['name']}: C_u I_max {control_authority(design):.2f}, "
              f"i {design['inclination_deg']:.1f} deg", flush=True)
        out.append(design_estimates(design, args.bounds, args.orbits, args.longitudes,
                                 args.segments))
    args.out.mkdir(parents=True, exist_ok=True)
    path = write_json(args.out / "periodic_work.json",
                      {"orbits": args.orbits, "segments_per_orbit": args.segments,
                       "longitudes_deg": args.longitudes, "designs": out})
    print("\n| design | C_u I_max | i [deg] | " +
          " | ".join(f"bound {b:g} deg" for b in args.bounds) + " |")
    print("|---|---|---|" + "---|" * len(args.bounds))
    for d in out:
        print(f"| {d['name']} | {d['control_authority']:.2f} | {d['inclination_deg']:.1f} | " +
              " | ".join(f"{r['ratio_to_rigid']:.3f}" for r in d["bounds"]) + " |")
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
