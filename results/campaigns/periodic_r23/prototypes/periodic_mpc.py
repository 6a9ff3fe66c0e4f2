"""Round 23's prototype (an exploration, not part of the package): a receding-horizon
planner for the periodic-libration cycle of `baselines.optimal.periodic`.

Every `resolve` orbits, from the measured state, IPOPT plans one lead orbit and then one
orbit that must repeat (x(4 pi) = x(2 pi)), with the most Lorentz work over both; the
angles within `bound` on the repeating orbit and within max(bound, the start's angles) on
the lead one. Strategy 3's tracking law flies the plan; a failed solve keeps the old plan,
shifted. Optionally behind the energy switch (`agents.shield.SwitchShield`). It prints
each start's Lorentz work a day, the tumbles and the peaks. From the repository root:

    python results/campaigns/periodic_r23/prototypes/periodic_mpc.py 08 40 1 4
    python results/campaigns/periodic_r23/prototypes/periodic_mpc.py 08 40 1 4 --shield

(validation-equatorial design, bound [deg], days, starts; seed 1's starts). One solve takes
1.2-1.7 s in CasADi's virtual machine, about 10 s an orbit: hours for a full deorbit.
"""

import argparse
import math
import time

import casadi as ca
import numpy as np

from baselines.optimal.dipole import Dipole
from baselines.optimal.model import N_CTX, control_coefficient, horizon_context
from baselines.optimal.periodic import work_step
from baselines.optimal.strategy import (
    sim_control_gain,
    sim_nondimensional_state,
    tracking_current,
)
from campaigns.designs import DESIGN_SETS, design_case
from campaigns.execute import PredictPolicy
from campaigns.starts import draw_starts
from edt_gym.params import Environment, Settings
from edt_gym.simulator import Simulator

LEAD_ROOM = 0.02
"""[rad] the lead orbit's bound beyond the start's angles."""


class PeriodicPlanner:
    """The planner of one system (module docstring)."""

    def __init__(self, system, dipole, bound_deg=40.0, segments=64, resolve=0.125,
                 gains=(0.1, 0.1)):
        self.system, self.gains = system, gains
        self.dipole = dipole
        self.i_max = system.max_current
        self.segments, self.h = segments, 2 * math.pi / segments
        self.bound = math.radians(bound_deg)
        self.resolve = resolve * 2 * math.pi
        self._build(control_coefficient(system, dipole.moment), math.radians(dipole.tilt_deg))
        self.plan, self.s, self.u_last = None, 0.0, None
        self.solves = self.failures = 0
        self.wall = 0.0

    def _build(self, c_u, tilt):
        i_max, n, h = self.i_max, 2 * self.segments, self.h
        step = work_step(h, tilt, c_u, i_max)
        o = ca.Opti()
        self.X, self.F = o.variable(4, n + 1), o.variable(1, n)
        self.P0, self.C, self.LB = o.parameter(4), o.parameter(N_CTX), o.parameter(1)
        o.subject_to(self.X[:, 0] == self.P0)
        total = 0
        for j in range(n):
            x_end, w_j = step(self.X[:, j], self.F[j], j * h, self.C)
            o.subject_to(self.X[:, j + 1] == x_end)
            total = total + w_j
        o.subject_to(self.X[:, self.segments] == self.X[:, n])
        o.subject_to(o.bounded(-self.bound, self.X[0:2, self.segments:], self.bound))
        o.subject_to(o.bounded(-self.LB, self.X[0:2, 1:self.segments], self.LB))
        o.subject_to(o.bounded(-1, self.F, 1))
        o.minimize(-total)
        o.solver("ipopt", {"print_time": False},
                 {"print_level": 0, "sb": "yes", "max_iter": 500, "tol": 1e-5,
                  "max_cpu_time": 5.0})
        self.opti = o

    def _shifted(self):
        xp, fp = self.plan
        k, m = int(round(self.s / self.h)), self.segments
        return (np.concatenate([xp[:, k:], xp[:, m + 1:m + 1 + k]], axis=1)[:, :2 * m + 1],
                np.concatenate([fp[k:], fp[m:m + k]])[:2 * m])

    def _solve(self, sim, i):
        x0 = sim_nondimensional_state(sim, i)
        o = self.opti
        o.set_value(self.P0, x0)
        o.set_value(self.C, horizon_context(sim, self.dipole, 1.0, i))
        o.set_value(self.LB, max(self.bound, abs(x0[0]) + LEAD_ROOM, abs(x0[1]) + LEAD_ROOM))
        if self.plan is not None:
            xs, fs = self._shifted()
            xs[:, 0] = x0
        else:
            xs = np.tile(x0[:, None], (1, 2 * self.segments + 1))
            fs = np.full(2 * self.segments, 0.5)
        o.set_initial(self.X, xs)
        o.set_initial(self.F, fs)
        t = time.perf_counter()
        self.solves += 1
        try:
            sol = o.solve()
            self.plan = (np.array(sol.value(self.X)), np.array(sol.value(self.F)).ravel())
        except RuntimeError:
            self.failures += 1
            if self.plan is not None:
                self.plan = self._shifted()
        self.wall += time.perf_counter() - t
        self.s = 0.0

    def current(self, sim, i):
        u = float(sim.argument_of_latitude[i])
        if self.u_last is not None:
            self.s += (u - self.u_last + math.pi) % (2 * math.pi) - math.pi
        self.u_last = u
        if self.plan is None or self.s >= self.resolve:
            self._solve(sim, i)
        if self.plan is None:
            return 0.0
        xp, fp = self.plan
        j = min(int(self.s / self.h), len(fp) - 1)
        w = self.s / self.h - j
        reference = (1 - w) * xp[:, j] + w * xp[:, j + 1]
        return tracking_current(sim_nondimensional_state(sim, i), reference,
                                fp[j] * self.i_max, sim_control_gain(sim, self.system, i),
                                self.gains, self.i_max)


class Planners:
    """The planners of a simulator's systems as a Python policy (currents [A])."""

    def __init__(self, planners):
        self.planners = planners

    def __call__(self, sim):
        out = np.zeros(sim.n)
        for i, p in enumerate(self.planners):
            if sim.running[i]:
                out[i] = p.current(sim, i)
        return out


class PlannerAgent:
    """The planners as an emf-frame predict policy reading the simulator, for SwitchShield."""

    action_frame = "emf"

    def __init__(self, planners, sim):
        from edt_gym import observation as obs_layout

        self.n_obs = obs_layout.N_OBS_V1
        self.planners, self.sim = planners, sim

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        sim, running = self.sim, self.sim.running
        sign = np.sign(sim.emf[running])
        sign[sign == 0] = 1.0
        a = np.clip(self.planners(sim)[running] / (sim.max_current[running] * sign), -1, 1)
        return a.astype(np.float32)[:, None], state


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("design", help="validation-equatorial design number, e.g. 08")
    p.add_argument("bound", type=float, help="[deg]")
    p.add_argument("days", type=float)
    p.add_argument("starts", type=int)
    p.add_argument("--shield", action="store_true", help="behind chi 45 with the cap at 45")
    args = p.parse_args()
    design = next(d for d in DESIGN_SETS["validation-equatorial"]()
                  if d["name"].endswith(args.design))
    dipole = Dipole.from_environment(Environment(field_model="igrf14",
                                                 epoch=f"{int(design['year'])}-01-01T00:00:00"))
    starts = draw_starts("random", 1, range(args.starts), design_case(design))
    sim = Simulator(system=[s.system for s in starts], orbit=[s.orbit for s in starts],
                    libration=[s.libration for s in starts],
                    environment=[s.environment for s in starts], settings=Settings(),
                    goal_altitude=[s.goal_altitude for s in starts])
    planners = Planners([PeriodicPlanner(s.system, dipole, args.bound) for s in starts])
    policy = planners
    if args.shield:
        from agents.shield import SwitchShield

        policy = PredictPolicy(SwitchShield(PlannerAgent(planners, sim), 45.0, None, 45.0),
                               sim.n, sim, [s.drop for s in starts])
    res = sim.run_deorbit(policy, max_days=args.days, progress=False, until_field_end=True)
    rows = [res.summary(j) for j in range(args.starts)]
    work = [abs(r["lorentz_work"]) / r["days_simulated"] / 1e6 for r in rows]
    peaks = [round(max(r["max_abs_theta_deg"], r["max_abs_phi_deg"]), 1) for r in rows]
    print(f"{design['name']}, bound {args.bound:g} deg{', shield' if args.shield else ''}: "
          f"MJ a day {np.round(work, 3)}, tumbles {sum(r['tumbled'] for r in rows)} / "
          f"{len(rows)}, peaks {peaks}; "
          f"{sum(q.solves for q in planners.planners)} solves, "
          f"{sum(q.failures for q in planners.planners)} failed")


if __name__ == "__main__":
    main()
