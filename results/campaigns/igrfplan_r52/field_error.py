"""Round 52's motivation (chooses nothing): how far the planner's model field, the centred
dipole of eq. (20) on a frozen circular orbit, is from the simulator's IGRF field along a
flight. On start 0 of round 51's two exploration designs, with no current for 3 orbits
(the field does not depend on it), at every control period: the angle between the model's
field and the simulator's (``Simulator.field_orbital``), and the ratio of their magnitudes,
for the model of a horizon that started 0, 1 or 2 orbits earlier.

From the repository root:

    python results/campaigns/igrfplan_r52/field_error.py
"""
import math
from pathlib import Path

import numpy as np

from baselines.optimal.dipole import Dipole
from baselines.optimal.model import context_dipole_hat, horizon_context
from campaigns.round_scripts import load_round_script
from campaigns.starts import draw_starts, simulator_of

EXPLORE = Path(__file__).parents[1] / "frontier_r51" / "explorations" / "explore.py"
ORBITS = 3


def angle_deg(a, b) -> float:
    c = float(a @ b) / float(np.linalg.norm(a) * np.linalg.norm(b))
    return math.degrees(math.acos(min(max(c, -1.0), 1.0)))


def flight(design):
    """(unwrapped u, horizon context, simulator field, a) at every control period."""
    (start,) = draw_starts("random", design.seed, [0], design.case)
    sim = simulator_of([start])
    dipole = Dipole.from_environment(sim.environments[0])
    period = 2.0 * math.pi / float(sim.mean_motion[0])
    t0, u_prev, u_unwrapped, out = float(sim.time[0]), None, 0.0, []
    while float(sim.time[0]) - t0 < ORBITS * period:
        u = float(sim.argument_of_latitude[0])
        if u_prev is not None:
            u_unwrapped += (u - u_prev + math.pi) % (2.0 * math.pi) - math.pi
        u_prev = u
        out.append((u_unwrapped, horizon_context(sim, dipole, 1.0), sim.field_orbital[0],
                    float(sim.semi_major_axis[0])))
        sim.step(np.zeros(1))
    return dipole, out


def main():
    explore = load_round_script(EXPLORE)
    print("| design | lag [orbits] | direction error, median / p95 / max [deg] | "
          "model / simulator magnitude, 5-95 % |")
    print("|---|---|---|---|")
    for design in explore.designs():
        dipole, rows = flight(design)
        beta = math.radians(dipole.tilt_deg)
        tilt = (math.sin(beta), math.cos(beta))
        for lag in (0, 1, 2):
            errors, ratios = [], []
            for u, _, b, a in rows:
                # the horizon that started lag orbits earlier (its latest such period)
                starts = [r for r in rows if r[0] <= u - 2.0 * math.pi * lag + 1e-9]
                if not starts:
                    continue
                u_h, ctx = starts[-1][0], starts[-1][1]
                s = u - u_h
                model = np.array(context_dipole_hat(ctx, s, *tilt)) * dipole.moment / a**3
                errors.append(angle_deg(model, b))
                ratios.append(float(np.linalg.norm(model) / np.linalg.norm(b)))
            print(f"| {design.case.name} | {lag} | {np.median(errors):.1f} / "
                  f"{np.percentile(errors, 95):.1f} / {max(errors):.1f} | "
                  f"{np.percentile(ratios, 5):.2f}-{np.percentile(ratios, 95):.2f} |")


if __name__ == "__main__":
    main()
