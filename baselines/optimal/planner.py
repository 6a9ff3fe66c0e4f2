"""A receding-horizon planner of the periodic libration of most Lorentz work: round 23's
estimate (:mod:`baselines.optimal.periodic`) turned into a controller.

Every ``resolve_fraction`` of an orbit, from the measured state, IPOPT plans two orbits
(``orbits``, from round 51) on strategy 3's frozen-orbit model: a lead orbit, then an
orbit that must repeat (x(4 pi) = x(2 pi)), with the most Lorentz work over both,
|theta| and |phi| within ``bound_deg`` at the segment ends of the repeating orbit and
within :func:`lead_bound` (the bound, or the reach of a free libration from the start, if
more) on the lead one. Asking
for a repeating orbit at the end is what keeps the plan from spending the libration: a
plan of the most work over a fixed horizon would pump the libration up to the bound by the
horizon's end. Strategy 3's tracking law
(:func:`baselines.optimal.strategy.tracking_current`) flies the plan; a failed solve keeps
the previous plan, shifted, and a system with no plan left flies strategy 2 at chi 18.

Why: where strategy 2's switch binds, the estimate finds a bang-bang cycle (the full drag
current most of the orbit, the full reverse current near the bound, the pitch swinging
between 20 and 45 deg four times an orbit) with 1.16-1.47 times the tilt hold's work on
held-out design 10 (within 30-60 deg). Tracking a fixed periodic reference tumbles;
re-planning from the measured state does not (round 23). Over full deorbits of held-out
10, behind the switch, it is 0.903 of strategy 2's time at its best chi (round 24).

Transcription: multiple shooting, ``segments_per_orbit`` segments an orbit with the current
fraction constant on each, RK4 of :func:`baselines.optimal.periodic.parametric_work_step`.
The NLP is built once per segment count: the step is one CasADi function mapped over the
segments (so that the generated C stays small: the same NLP with the step inlined is
98 MB of C, which gcc cannot compile in 8 GB), its inputs the model constants and the
frozen orbit, compiled to C once per machine (:mod:`baselines.optimal.codegen`).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from baselines.direct import DirectStrategy, strategy_2
from baselines.optimal import codegen
from baselines.optimal.dipole import Dipole
from baselines.optimal.field_table import TABLE_WIDTH, horizon_field_hat, node_clock, segment_table
from baselines.optimal.model import N_CTX, control_coefficient, horizon_context
from baselines.optimal.ocp import SUCCESS_STATUSES, TWO_PI, limit_blas_threads
from baselines.optimal.periodic import FIELDS, N_MODEL, model_constants, parametric_work_step
from baselines.optimal.strategy import (
    DEFAULT_GAINS,
    _check_integer,
    check_gains,
    sim_control_gain,
    sim_nondimensional_state,
    tracking_current,
)
from edt_gym import observation as obs_layout
from edt_gym.core.libration import libration_energy, roll_amplitude_energy
from edt_gym.params import check_range

log = logging.getLogger(__name__)

DEFAULT_BOUND_DEG = 40.0
TERMINALS = ("repeat", "energy")
"""How a plan ends: the libration repeating over the last orbit (round 24), or with its
energy at most a cap (round 29)."""
DEFAULT_ORBITS = 2
"""The plan's orbits: a lead orbit and one more (rounds 24 and 29)."""
PLAN_FIELDS = ("dipole", "igrf")
"""PeriodicPlanner's model field: eq. (20)'s dipole, or the simulator's own field model
along the frozen orbit (round 52)."""
DEFAULT_SEGMENTS = 32
DEFAULT_RESOLVE_FRACTION = 0.125
LEAD_ROOM = 0.02
"""[rad] the lead orbit's bound beyond the start's reach (:func:`lead_bound`)."""
MAX_BOUND = math.radians(80.0)
"""[rad] no bound beyond this: the roll equation is singular at 90 deg."""
IPOPT_OPTIONS = {"print_level": 0, "sb": "yes", "tol": 1e-5, "mu_strategy": "adaptive",
                 "mumps_permuting_scaling": 0, "mumps_scaling": 0}
# A re-plan starts from the previous plan shifted, multipliers included, as strategy 3's
# warm solves do (baselines.optimal.ocp.FAST_WARM).
WARM_OPTIONS = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-3,
                "warm_start_mult_bound_push": 1e-3, "warm_start_slack_bound_push": 1e-3,
                "mu_init": 1e-4, "tol": 1e-4}


@dataclass
class Plan:
    """One solve. states (k m + 1, 4) over k orbits: the start, then the state at each
    segment's end; fractions (k m,): the current over I_max on each segment; work: the mean
    Lorentz work per radian over the k orbits, (I / I_max)(E_m / E_0) with drag positive."""

    states: np.ndarray
    fractions: np.ndarray
    work: float
    status: str
    iterations: int
    wall: float
    primal: np.ndarray = field(repr=False, default=None)
    lam_x: np.ndarray = field(repr=False, default=None)
    lam_g: np.ndarray = field(repr=False, default=None)

    @property
    def success(self) -> bool:
        return self.status in SUCCESS_STATUSES and bool(np.all(np.isfinite(self.primal)))


def lead_bound(x0, bound: float) -> float:
    """[rad] the lead orbit's angle bound from the non-dimensional state x0: the bound, or
    the largest angle a free libration of x0's energy reaches (the pitch amplitude of its
    Jacobi integral, ``edt_gym.core.libration.libration_energy``) plus LEAD_ROOM, if more,
    at most MAX_BOUND. A start's angles alone are not enough: a libration moving fast at
    the bound goes on past it, and the plan would be infeasible."""
    h = libration_energy(float(x0[0]), float(x0[1]), float(x0[2]), float(x0[3]), 1.0)
    reach = math.asin(math.sqrt(min(max(h, 0.0) / 1.5, 1.0)))
    reach = max(reach, abs(float(x0[0])), abs(float(x0[1])))
    return min(max(bound, reach + LEAD_ROOM), MAX_BOUND)


_SHARED: dict = {}


class PlanNLP:
    """The planning problem over ``orbits`` orbits (a lead orbit, then the rest; two by
    default) for ``segments_per_orbit`` segments an orbit, its parameters the start, the
    frozen orbit and the model constants; built (and compiled, unless ``compiled`` is False
    or no C compiler is found) once per process and shape. With the repeat terminal the
    last orbit repeats the one before it."""

    def __init__(self, segments_per_orbit: int = DEFAULT_SEGMENTS, time_limit: float = 1.0,
                 max_iter: int = 500, compiled: bool = True, terminal: str = "repeat",
                 orbits: int = DEFAULT_ORBITS, field: str = "dipole"):
        import casadi as ca

        if terminal not in TERMINALS:
            raise ValueError(f"terminal = {terminal!r}; valid: {', '.join(TERMINALS)}")
        if field not in FIELDS:
            raise ValueError(f"field = {field!r}; valid: {', '.join(FIELDS)}")
        _check_integer("orbits", orbits, 2)
        self.terminal = terminal
        self.field = field
        self.orbits = int(orbits)
        self.m = int(segments_per_orbit)
        self.n = self.orbits * self.m
        self.h = TWO_PI / self.m
        self.time_limit = float(time_limit)
        limit_blas_threads(1)
        key = (self.m, self.time_limit, int(max_iter), bool(compiled), terminal, self.orbits,
               field)
        if key not in _SHARED:
            _SHARED[key] = self._build(ca, int(max_iter), bool(compiled))
        self._solver, self._warm_solver, self.compiled = _SHARED[key]

    def _build(self, ca, max_iter, compiled):
        m, n = self.m, self.n
        steps = parametric_work_step(self.h, self.field).map(n, "serial")
        energy = self.terminal == "energy"
        # p: the start, the frozen orbit, the model constants, the energy cap (energy
        # terminal), the field at each segment's nodes (tabulated field), in that order.
        head = 4 + N_CTX + N_MODEL + (1 if energy else 0)
        table = self.field == "table"
        p = ca.MX.sym("p", head + (TABLE_WIDTH * n if table else 0))
        xs = ca.MX.sym("x", 4, n)   # the state at each segment's end
        fs = ca.MX.sym("f", 1, n)   # the current over I_max on each segment
        starts = ca.horzcat(p[:4], xs[:, :n - 1])
        clock = ca.DM(np.arange(n) * self.h).T
        inputs = [starts, fs, clock, ca.repmat(p[4:4 + N_CTX], 1, n),
                  ca.repmat(p[4 + N_CTX:4 + N_CTX + N_MODEL], 1, n)]
        if table:
            inputs.append(ca.reshape(p[head:], TABLE_WIDTH, n))
        ends, work = steps(*inputs)
        if energy:
            # The libration's energy at the horizon's end at most the cap (the last entry
            # of p): under a near-polar orbit the field changes from orbit to orbit as the
            # Earth turns, and a repeating libration may not exist there.
            # h is edt_gym.core.libration.libration_energy at omega 1, written again in
            # CasADi symbols: the numba function cannot take them.
            end = xs[:, n - 1]
            c2 = ca.cos(end[1]) ** 2
            h_end = 0.5 * (end[2] ** 2 * c2 + end[3] ** 2) - \
                0.5 * c2 * (1.0 + 3.0 * ca.cos(end[0]) ** 2) + 2.0
            terminal = h_end - p[4 + N_CTX + N_MODEL]
        else:
            terminal = xs[:, n - m - 1] - xs[:, n - 1]
        g = ca.vertcat(ca.vec(xs - ends), terminal)
        nlp = {"x": ca.vertcat(ca.vec(xs), ca.vec(fs)), "p": p,
               "f": -ca.sum2(work) / (self.orbits * TWO_PI), "g": g}
        ipopt = {**IPOPT_OPTIONS, "max_iter": max_iter, "max_cpu_time": self.time_limit}
        opts = {"ipopt": ipopt, "print_time": False}
        warm = {"ipopt": {**ipopt, **WARM_OPTIONS}, "print_time": False}
        if compiled:
            try:
                name = ("eplan" if energy else "plan") + ("_table" if table else "")
                source = ca.nlpsol(f"{name}_source", "ipopt", nlp, opts)
                library = str(codegen.compiled_library(source))
                return (ca.nlpsol("plan", "ipopt", library, opts),
                        ca.nlpsol("plan_warm", "ipopt", library, warm), True)
            except codegen.CompileError as exc:
                log.warning("periodic planner: %s; solving with CasADi's virtual machine "
                            "instead (slower, same problem)", exc)
        return (ca.nlpsol("plan", "ipopt", nlp, opts),
                ca.nlpsol("plan_warm", "ipopt", nlp, warm), False)

    def bounds(self, bound: float, lead_bound: float):
        """(lbx, ubx): the angles within lead_bound on the lead orbit's segment ends and
        within bound on the later orbits'; the fractions within [-1, 1]."""
        m, n = self.m, self.n
        hi = np.full(5 * n, np.inf)
        for row in (0, 1):
            hi[row:4 * m:4] = lead_bound
            hi[4 * m + row:4 * n:4] = bound
        hi[4 * n:] = 1.0
        return -hi, hi

    def solve(self, x0, context, model, bound: float, lead_bound: float,
              warm: Plan | None = None, shift: int = 0,
              guess: np.ndarray | None = None, energy_cap: float | None = None,
              field_table: np.ndarray | None = None) -> Plan:
        """Plan from the non-dimensional state x0 on the frozen orbit ``context``
        (:func:`baselines.optimal.model.horizon_context` at w_E = 1) with the model
        constants ``model`` (:func:`baselines.optimal.periodic.model_constants`); from
        ``warm``'s primal and multipliers ``shift`` segments on (:meth:`shifted`), else from
        the primal vector ``guess``, else from x0 held with half the drag current. The
        problem is not convex: a cold start can end in a worse local optimum than a good
        guess does (test_planner), which is why every re-plan starts from the last plan.
        A tabulated field needs ``field_table`` (segments, TABLE_WIDTH), Bhat at each
        segment's nodes (:func:`baselines.optimal.field_table.segment_table`)."""
        x0 = np.asarray(x0, dtype=float)
        n = self.n
        lbx, ubx = self.bounds(bound, lead_bound)
        p = np.concatenate((x0, np.asarray(context, dtype=float), np.asarray(model, float)))
        args = {"p": p, "lbx": lbx, "ubx": ubx, "lbg": 0.0, "ubg": 0.0}
        if self.terminal == "energy":
            if energy_cap is None or not math.isfinite(energy_cap):
                raise ValueError("an energy-terminal plan needs a finite energy_cap")
            args["p"] = np.append(p, float(energy_cap))
            args["lbg"] = np.append(np.zeros(4 * n), -np.inf)
            args["ubg"] = np.zeros(4 * n + 1)
        if self.field == "table":
            table = None if field_table is None else np.asarray(field_table, dtype=float)
            if table is None or table.shape != (n, TABLE_WIDTH) or \
                    not np.all(np.isfinite(table)):
                raise ValueError(f"a tabulated-field plan needs a finite field_table of shape "
                                 f"({n}, {TABLE_WIDTH}), got "
                                 f"{None if table is None else table.shape}")
            args["p"] = np.concatenate((args["p"], table.ravel()))
        solver = self._solver
        if warm is not None and warm.lam_x is not None:
            solver = self._warm_solver
            args.update(x0=np.clip(self.shifted(warm.primal, shift), lbx, ubx),
                        lam_x0=self.shifted(warm.lam_x, shift),
                        lam_g0=np.concatenate((self.shifted(warm.lam_g[:4 * n], shift,
                                                            False), warm.lam_g[4 * n:])))
        elif guess is not None:
            args["x0"] = np.clip(np.asarray(guess, dtype=float), lbx, ubx)
        else:
            args["x0"] = np.clip(np.concatenate((np.tile(x0, n), np.full(n, 0.5))), lbx, ubx)
        start = time.perf_counter()
        out = solver(**args)
        wall = time.perf_counter() - start
        stats = solver.stats()
        z = np.asarray(out["x"]).ravel()
        states = np.vstack((x0, z[:4 * n].reshape(n, 4)))
        return Plan(states, z[4 * n:].copy(), -float(out["f"]),
                    str(stats.get("return_status", "unknown")),
                    int(stats.get("iter_count", -1)), wall, z,
                    np.asarray(out["lam_x"]).ravel(), np.asarray(out["lam_g"]).ravel())

    def shifted(self, vector: np.ndarray, k: int, with_fractions: bool = True) -> np.ndarray:
        """A primal-shaped vector (or, without fractions, the dynamics' multipliers) k
        segments later: from segment k on, the last orbit's first k segments appended (the
        cycle goes on)."""
        m, n = self.m, self.n
        k = min(max(int(k), 0), m)
        last = n - m
        xs = np.asarray(vector[:4 * n]).reshape(n, 4)
        parts = [np.concatenate((xs[k:], xs[last:last + k])).ravel()]
        if with_fractions:
            fs = np.asarray(vector[4 * n:5 * n])
            parts.append(np.concatenate((fs[k:], fs[last:last + k])))
        return np.concatenate(parts)


class PeriodicPlanner:
    """The receding-horizon periodic planner (module docstring) as a controller.

    As a Python policy: ``sim.run_deorbit(PeriodicPlanner(), max_days=...)`` for a
    simulator of any number of systems (one plan each, each system's own I_max). As a
    ``predict`` policy in the EMF action frame (so that it can fly behind
    :class:`agents.shield.SwitchShield`): ``planner.attach(sim)`` first (the plan needs the
    orbit and the field model beyond the observation), then ``predict`` on the running
    systems' observations, in the simulator's order.

    bound_deg: the repeating orbit's angle bound [deg], in (0, 80]. segments_per_orbit: an
    integer >= 8. resolve_fraction: re-plan every this fraction of an orbit, in (0, 1],
    a whole number of segments. gains: the tracking law's (k_H, k_Hdot). time_limit: IPOPT's
    CPU-time limit per solve [s]. fallback: the direct strategy flown by a system with no
    plan left (default strategy 2 at chi 18). dipole: None (the simulation's field
    model's degree-1 dipole at the epoch) or a :class:`Dipole`. energy_target_deg: None
    (the last orbit repeats, round 24's plan) or a roll [deg] in (0, 80]: instead of the
    repeat, the libration's energy at the horizon's end is at most the start's or that of
    a pure roll of this amplitude (2 sin^2), whichever is higher (round 29). orbits: the
    plan's horizon, an integer >= 2 (a lead orbit, then the rest; the bound holds on the
    rest, and with the repeat terminal the last orbit repeats the one before). field: the
    plan model's field, "dipole" (eq. (20)'s, as before round 52) or "igrf" (the simulator's
    own field model, IGRF in every campaign, evaluated along the horizon's frozen orbit at
    each RK4 node: :mod:`baselines.optimal.field_table`).
    """

    action_frame = "emf"
    n_obs = obs_layout.N_OBS_V1

    def __init__(self, bound_deg: float = DEFAULT_BOUND_DEG,
                 segments_per_orbit: int = DEFAULT_SEGMENTS,
                 resolve_fraction: float = DEFAULT_RESOLVE_FRACTION, gains=DEFAULT_GAINS,
                 time_limit: float = 1.0, fallback: DirectStrategy | None = None,
                 dipole: Dipole | None = None, compiled: bool = True,
                 energy_target_deg: float | None = None, orbits: int = DEFAULT_ORBITS,
                 field: str = "dipole"):
        self.bound_deg = check_range("bound_deg", bound_deg, 0.0, 80.0, low_open=True)
        self.energy_target_deg = None if energy_target_deg is None else check_range(
            "energy_target_deg", energy_target_deg, 0.0, 80.0, low_open=True)
        _check_integer("segments_per_orbit", segments_per_orbit, 8)
        self.segments_per_orbit = int(segments_per_orbit)
        _check_integer("orbits", orbits, 2)
        self.orbits = int(orbits)
        if field not in PLAN_FIELDS:
            raise ValueError(f"field = {field!r}; valid: {', '.join(PLAN_FIELDS)}")
        self.field = field
        self.resolve_fraction = check_range("resolve_fraction", resolve_fraction, 0.0, 1.0,
                                            low_open=True)
        k = self.resolve_fraction * self.segments_per_orbit
        if abs(k - round(k)) > 1e-9:
            raise ValueError(f"resolve_fraction = {resolve_fraction!r} is not a whole number "
                             f"of the {self.segments_per_orbit} segments an orbit; valid: a "
                             f"multiple of 1/{self.segments_per_orbit} in (0, 1]")
        self.resolve_segments = int(round(k))
        self.gains = check_gains(gains)
        self.time_limit = check_range("time_limit", time_limit, 0.0, 3600.0, low_open=True)
        if fallback is not None and not isinstance(fallback, DirectStrategy):
            raise ValueError(f"fallback = {fallback!r}; valid: a baselines.direct."
                             "DirectStrategy or None")
        self.fallback = fallback if fallback is not None else strategy_2(18.0)
        if dipole is not None and not isinstance(dipole, Dipole):
            raise ValueError(f"dipole = {dipole!r}; valid: None or a Dipole")
        self.dipole = dipole
        self.compiled = bool(compiled)
        self._nlp = None
        self._unbind()

    @property
    def name(self) -> str:
        horizon = "" if self.orbits == DEFAULT_ORBITS else f", {self.orbits} orbits"
        if self.field != "dipole":
            horizon += f", {self.field} field"
        if self.energy_target_deg is None:
            return f"periodic planner (bound {self.bound_deg:g} deg{horizon})"
        return (f"planner (bound {self.bound_deg:g} deg, end energy at a "
                f"{self.energy_target_deg:g} deg roll{horizon})")

    def __getstate__(self):
        # Settings travel (e.g. to a Ray worker); the solver and the plans do not.
        return {k: self.__dict__[k] for k in _SETTINGS}

    def __setstate__(self, state):
        self.__dict__.update(state)
        self.__dict__.setdefault("energy_target_deg", None)  # pickled before round 29
        self.__dict__.setdefault("orbits", DEFAULT_ORBITS)  # pickled before round 51
        self.__dict__.setdefault("field", "dipole")  # pickled before round 52
        self._nlp = None
        self._unbind()

    # ------------------------------------------------------------------ binding

    def _unbind(self):
        """No simulator: no plans, and the counters of a run of no system."""
        self._sim = self._bound_sim = None
        self._alloc(0)

    def _alloc(self, n):
        self._plans: list[Plan | None] = [None] * n
        self._s = np.zeros(n)
        self._u_last = np.full(n, np.nan)
        self._solves = np.zeros(n, dtype=np.int64)
        self._failures = np.zeros(n, dtype=np.int64)
        self._fallback_periods = np.zeros(n, dtype=np.int64)
        self._walls: list[float] = []
        self._iterations: list[int] = []

    def _bind(self, sim):
        if self._nlp is None:
            self._nlp = PlanNLP(self.segments_per_orbit, self.time_limit,
                                compiled=self.compiled,
                                terminal="repeat" if self.energy_target_deg is None
                                else "energy", orbits=self.orbits,
                                field="dipole" if self.field == "dipole" else "table")
        dipoles: dict = {}
        self._dipoles = []
        for env in sim.environments:
            if self.dipole is not None:
                self._dipoles.append(self.dipole)
            else:
                if env not in dipoles:
                    dipoles[env] = Dipole.from_environment(env)
                self._dipoles.append(dipoles[env])
        # The plan's field nodes along its horizon, the same at every re-plan.
        self._nodes = node_clock(self._nlp.n, self._nlp.h) if self.field == "igrf" else None
        self._model = [model_constants(math.radians(d.tilt_deg),
                                       control_coefficient(s, d.moment), s.max_current)
                       for s, d in zip(sim.systems, self._dipoles, strict=True)]
        self._alloc(sim.n)
        self._bound_sim = sim

    def attach(self, simulator):
        """Give ``predict`` the simulator it controls. Returns self."""
        if simulator is not self._bound_sim:
            self._bind(simulator)
        self._sim = simulator
        return self

    # ------------------------------------------------------------------ control

    def _solve(self, sim, i: int):
        nlp = self._nlp
        x0 = sim_nondimensional_state(sim, i)
        old = self._plans[i]
        steps = int(round(self._s[i] / nlp.h))
        bound = math.radians(self.bound_deg)
        lead = lead_bound(x0, bound)
        context = horizon_context(sim, self._dipoles[i], 1.0, i)
        self._solves[i] += 1
        cap = None
        if self.energy_target_deg is not None:
            cap = max(libration_energy(float(x0[0]), float(x0[1]), float(x0[2]),
                                       float(x0[3]), 1.0),
                      roll_amplitude_energy(self.energy_target_deg))
        try:
            table = None
            if self._nodes is not None:
                table = segment_table(horizon_field_hat(sim, i, self._dipoles[i].moment,
                                                        self._nodes))
            plan = nlp.solve(x0, context, self._model[i], bound, lead,
                             old if old is not None and steps < nlp.m else None, steps,
                             energy_cap=cap, field_table=table)
            ok = plan.success
        except Exception as exc:  # noqa: BLE001 - any solver error keeps the old plan
            plan, ok = None, False
            log.warning("periodic planner: system %d: solve raised %r", i, exc)
        if plan is not None:
            self._walls.append(plan.wall)
            self._iterations.append(plan.iterations)
        if ok:
            self._plans[i] = plan
            self._s[i] = 0.0
        else:
            self._failures[i] += 1
            if old is not None and steps < nlp.m:
                # The old plan, k segments on: its lead orbit's rest and its cycle.
                z = nlp.shifted(old.primal, steps)
                self._plans[i] = Plan(np.vstack((x0, z[:4 * nlp.n].reshape(nlp.n, 4))),
                                      z[4 * nlp.n:], old.work, "shifted", 0, 0.0, z)
                self._s[i] = self._s[i] - steps * nlp.h
            else:
                self._plans[i] = None

    def _current(self, sim, i: int) -> float:
        u = float(sim.argument_of_latitude[i])
        if not math.isnan(self._u_last[i]):
            self._s[i] += (u - self._u_last[i] + math.pi) % TWO_PI - math.pi
        self._u_last[i] = u
        nlp = self._nlp
        if self._plans[i] is None or self._s[i] >= self.resolve_segments * nlp.h - 1e-12:
            self._solve(sim, i)
        plan = self._plans[i]
        i_max = float(self._model[i][3])
        if plan is None:
            lib, b = sim.libration[i], sim.switch_terms[i]
            self._fallback_periods[i] += 1
            cur = self.fallback.current_from(lib[0], lib[1], lib[2], lib[3],
                                             float(sim.emf[i]), b[0], b[1])
            return float(np.clip(cur, -i_max, i_max))
        j = min(max(int(self._s[i] / nlp.h), 0), nlp.n - 1)
        w = min(max(self._s[i] / nlp.h - j, 0.0), 1.0)
        reference = (1.0 - w) * plan.states[j] + w * plan.states[j + 1]
        return tracking_current(sim_nondimensional_state(sim, i), reference,
                                plan.fractions[j] * i_max,
                                sim_control_gain(sim, sim.systems[i], i), self.gains, i_max)

    def __call__(self, sim) -> np.ndarray:
        """The currents [A] for the next control period, shape (N,)."""
        if sim is not self._bound_sim:
            self._bind(sim)
        out = np.zeros(sim.n)
        for i in np.flatnonzero(sim.running):
            out[i] = self._current(sim, int(i))
        return out

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style, for the running systems of the attached simulator in its order: the
        planned current over I_max in the EMF frame (positive drags)."""
        if self._sim is None:
            raise RuntimeError("PeriodicPlanner.predict needs the simulator: call "
                               "planner.attach(simulator) first")
        sim = self._sim
        running = sim.running
        batch = np.atleast_2d(np.asarray(observation))
        if batch.shape[0] != int(running.sum()):
            raise ValueError(f"PeriodicPlanner.predict: {batch.shape[0]} observations for "
                             f"{int(running.sum())} running systems of the attached simulator")
        currents = self(sim)[running]
        sign = np.sign(sim.emf[running])
        sign[sign == 0.0] = 1.0
        fractions = currents / (sim.max_current[running] * sign)
        return np.clip(fractions, -1.0, 1.0).astype(np.float32)[:, None], state

    def summary(self) -> dict:
        """Solver counters over the run (a campaign row's policy_summary)."""
        walls, iters = self._walls, self._iterations
        return {"bound_deg": self.bound_deg, "energy_target_deg": self.energy_target_deg,
                "segments_per_orbit": self.segments_per_orbit, "orbits": self.orbits,
                "field": self.field, "resolve_fraction": self.resolve_fraction,
                "gains": list(self.gains),
                "compiled": None if self._nlp is None else self._nlp.compiled,
                "n_solves": int(self._solves.sum()),
                "n_failures": int(self._failures.sum()),
                "n_fallback_periods": int(self._fallback_periods.sum()),
                "solve_wall_median": float(np.median(walls)) if walls else None,
                "solve_wall_total": float(np.sum(walls)) if walls else 0.0,
                "solve_iterations_median": float(np.median(iters)) if iters else None}


_SETTINGS = ("bound_deg", "energy_target_deg", "segments_per_orbit", "orbits", "field",
             "resolve_fraction", "resolve_segments", "gains", "time_limit", "fallback",
             "dipole", "compiled")


__all__ = ["DEFAULT_BOUND_DEG", "LEAD_ROOM", "PLAN_FIELDS", "PeriodicPlanner", "Plan", "PlanNLP",
           "lead_bound"]
