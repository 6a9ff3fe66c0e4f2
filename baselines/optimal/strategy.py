"""Strategy 3 as a controller: the LG reference of :mod:`baselines.optimal.ocp`, re-solved
every orbit, tracked by the feedback law (29)-(31) in the full simulation, with strategy 2
as the fallback for an orbit whose solve failed or timed out.

The controller drives a batch: one problem and one controller state (clock, plan, warm
start, counters) per system of a :class:`edt_gym.Simulator`. The per-period work for the
whole batch (the clocks, the reference lookup, the tracking law) runs in two compiled
kernels over plain arrays; Python only loops over the systems whose orbit ends there (the
solves) or who fly the fallback.
"""

from __future__ import annotations

import logging
import math
import numbers
from dataclasses import dataclass

import numba as nb
import numpy as np

from baselines.direct import DirectStrategy, strategy_2
from baselines.optimal.dipole import Dipole
from baselines.optimal.model import gain_coefficient, horizon_contexts
from baselines.optimal.ocp import DEFAULT_NODES, TWO_PI, LibrationOCP, OCPSolution
from edt_gym import observation as obs_layout
from edt_gym.params import Environment, TetherSystem

log = logging.getLogger(__name__)

DEFAULT_GAINS = (0.1, 0.1)
OPTIMAL_DEORBIT_WEIGHT = 0.25
"""Strategy 3's default w_E, chosen by scripts/wE_tradeoff.py's rule: the largest w_E whose
full deorbit is stable, within 10 % of the paper's time and with a smaller maximum
libration than strategy 2 at chi = 18 deg. At 44 deg: 129.96 days (+3.2 %), 50.9 deg
against 51.2 deg; at 65 deg: 178.82 days (+3.5 %), 36.6 deg against 54.2 deg
(results/optimal.json). The env's reward keeps edt_gym.performance's 0.4 (MODEL.md)."""
Q_MIN = 0.5
"""[1/A] |q_H| below which the tracking law does not divide (I_H = 0)."""


# --------------------------------------------------------------------------- tracking law


def tracking_current(x, x_ref, current_ref, q, gains=DEFAULT_GAINS, max_current=0.1,
                     q_min=Q_MIN):
    """The tracking law (29)-(31), negative feedback, non-dimensional:

        I_H = -[k_H (H - H_ref) + k_Hdot (H' - H'_ref)] / q_H,  H in {theta, phi}
        I_H = 0 where |q_H| < q_min;  I = clip(I_ref + I_theta + I_phi, -I_max, I_max)

    x, x_ref: (theta, phi, theta', phi'); q = (q_theta, q_phi) [1/A], the generalised
    acceleration per ampere; gains = (k_H, k_Hdot).
    """
    k_h, k_hd = gains
    total = float(current_ref)
    for j in (0, 1):
        if abs(q[j]) >= q_min:
            total -= (k_h * (x[j] - x_ref[j]) + k_hd * (x[j + 2] - x_ref[j + 2])) / q[j]
    return float(np.clip(total, -max_current, max_current))


def sim_nondimensional_state(sim, i=0):
    """(theta, phi, theta', phi') of system i, rates over the orbital rate omega_O."""
    lib = sim.libration[i]
    omega = float(sim.orbit_rate[i])
    return np.array([lib[0], lib[1], lib[2] / omega, lib[3] / omega])


def sim_control_gain(sim, system: TetherSystem, i=0):
    """(q_theta, q_phi) [1/A]: Qbar_H / I from the full simulation's field at its state,
    (m_M - m_S) b_q / (2 m m* omega_O^2), over cos^2(phi) for theta."""
    b = sim.switch_terms[i]
    omega = float(sim.orbit_rate[i])
    phi = float(sim.libration[i, 1])
    k = (system.main_mass - system.sub_mass) / (2.0 * system.total_mass * system.reduced_mass
                                                * omega * omega)
    return np.array([k * b[0] / math.cos(phi) ** 2, k * b[1]])


# --------------------------------------------------------------------------- kernels

# Columns of the per-system controller state (one float row per system).
K_S = 0            # argument of latitude travelled since the plan's start [rad]
K_U_LAST = 1       # u at the previous control period (NaN before the first)
K_PERIODS = 2      # control periods since the last solve
K_HAS_PLAN = 3     # 1 while a successful solve's plan is being tracked
K_FALLBACK = 4     # 1 for the rest of an orbit whose solve failed
K_NEED = 5         # 1 when this period starts a new plan (set by the clock kernel)
N_K = 6

# The kernels' configuration vector.
F_HORIZON, F_MAX_PERIODS, F_INTERVAL, F_K_H, F_K_HD, F_I_MAX, F_Q_MIN = range(7)
N_F = 7


@nb.njit(cache=True)
def clock_kernel(u, running, ctl, cfg, n_periods):
    """Advance each running system's clock by the change of u since the last period,
    count the period, and flag (K_NEED) the systems whose plan has run out; returns how
    many."""
    n_need = 0
    horizon, max_periods = cfg[F_HORIZON], cfg[F_MAX_PERIODS]
    for i in range(u.shape[0]):
        ctl[i, K_NEED] = 0.0
        if not running[i]:
            continue
        n_periods[i] += 1
        if not math.isnan(ctl[i, K_U_LAST]):
            ctl[i, K_S] += (u[i] - ctl[i, K_U_LAST] + math.pi) % (2.0 * math.pi) - math.pi
        ctl[i, K_U_LAST] = u[i]
        ctl[i, K_PERIODS] += 1.0
        if ((ctl[i, K_HAS_PLAN] == 0.0 and ctl[i, K_FALLBACK] == 0.0)
                or ctl[i, K_S] >= horizon or ctl[i, K_PERIODS] > max_periods):
            ctl[i, K_S] = 0.0
            ctl[i, K_PERIODS] = 1.0
            ctl[i, K_NEED] = 1.0
            n_need += 1
    return n_need


@nb.njit(cache=True)
def track_kernel(states, omega, b_terms, running, ctl, cfg, plan_x, plan_i, points, bary,
                 local_edges, gain, out):
    """The tracking law for every running system with a plan, into out [A]; the others
    get 0. Returns how many running systems have no plan (the fallback's currents are
    Python's business).

    plan_x (N, K, M+1, 4): each interval's collocation data; plan_i (N, K M) [A];
    gain (N, 2): (m_M - m_S, 2 m m*) of each system.
    """
    n_int = plan_x.shape[1]
    m = plan_x.shape[2] - 1
    h = cfg[F_INTERVAL]
    k_h, k_hd, i_max, q_min = cfg[F_K_H], cfg[F_K_HD], cfg[F_I_MAX], cfg[F_Q_MIN]
    x = np.empty(4)
    ref = np.empty(4)
    n_without = 0
    for i in range(states.shape[0]):
        out[i] = 0.0
        if not running[i]:
            continue
        if ctl[i, K_HAS_PLAN] == 0.0:
            n_without += 1
            continue
        s = ctl[i, K_S]
        j = min(max(int(math.floor(s / h)), 0), n_int - 1)
        t_raw = 2.0 * (s - j * h) / h - 1.0
        tau = min(max(t_raw, -1.0), 1.0)
        cell = 0
        while cell < m - 1 and local_edges[cell + 1] <= t_raw:
            cell += 1
        # Barycentric interpolation of the interval's collocation polynomial.
        hit = -1
        for k in range(m + 1):
            if abs(tau - points[k]) < 1e-14:
                hit = k
                break
        if hit >= 0:
            for c in range(4):
                ref[c] = plan_x[i, j, hit, c]
        else:
            csum = 0.0
            for c in range(4):
                ref[c] = 0.0
            for k in range(m + 1):
                ck = bary[k] / (tau - points[k])
                csum += ck
                for c in range(4):
                    ref[c] += ck * plan_x[i, j, k, c]
            for c in range(4):
                ref[c] /= csum
        w = omega[i]
        x[0] = states[i, 6]
        x[1] = states[i, 7]
        x[2] = states[i, 8] / w
        x[3] = states[i, 9] / w
        kq = gain[i, 0] / (gain[i, 1] * w * w)
        cphi = math.cos(x[1])
        q0 = kq * b_terms[i, 0] / (cphi * cphi)
        q1 = kq * b_terms[i, 1]
        total = plan_i[i, j * m + cell]
        if abs(q0) >= q_min:
            total -= (k_h * (x[0] - ref[0]) + k_hd * (x[2] - ref[2])) / q0
        if abs(q1) >= q_min:
            total -= (k_h * (x[1] - ref[1]) + k_hd * (x[3] - ref[3])) / q1
        out[i] = min(max(total, -i_max), i_max)
    return n_without


# --------------------------------------------------------------------------- strategy


@dataclass
class SolveRecord:
    """One orbit's solve: when, IPOPT's status and success, wall time, iterations, cost
    and the system of the batch it was for."""

    time_days: float
    status: str
    success: bool
    wall: float
    iterations: int
    cost: float
    system: int = 0


def _check_positive(name, value, unit=""):
    try:
        ok = math.isfinite(float(value)) and float(value) > 0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"{name} = {value!r}; valid: a finite number > 0{unit}")


def check_gains(gains) -> tuple[float, float]:
    """The tracking law's (k_H, k_Hdot) as two floats; ``ValueError`` naming ``gains``
    unless they are two finite numbers."""
    try:
        pair = tuple(float(g) for g in gains)
    except (TypeError, ValueError):
        pair = ()
    if len(pair) != 2 or not all(math.isfinite(g) for g in pair):
        raise ValueError(f"gains = {gains!r}; valid: two finite numbers (k_H, k_Hdot)")
    return pair


def _check_integer(name, value, low):
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:
        raise ValueError(f"{name} = {value!r}; valid: an integer >= {low}")


_SETTINGS = ("deorbit_weight", "n_nodes", "max_current", "dipole_choice", "gains",
             "warm_start", "time_limit", "fallback", "max_periods", "horizon", "fast",
             "n_intervals", "compiled")


class OptimalStrategy:
    """Strategy 3: receding-horizon LG reference, re-solved every orbit, tracked by (29)-(31).

    As a Python policy: ``sim.run_deorbit(OptimalStrategy(), max_days=365)``, for a
    simulator of any number of systems (one problem and one controller state each;
    returns (N,) currents, 0 for systems that have finished). As an SB3-style policy:
    ``strategy.attach(sim)`` once (the accessor: the reference needs the orbit, the
    epoch's Greenwich angle and the field model, which the observation does not carry),
    then ``strategy.predict(obs)`` at every control period returns the current over
    I_max (single-system simulators). A controller belongs to one simulator: given
    another one, it starts afresh (as :meth:`reset`); it pickles as its settings (a copy,
    e.g. in a Ray worker, starts afresh too).

    deorbit_weight: w_E of f_F, in [0, 100). n_nodes: N, LG nodes per horizon, an integer
    >= 4. max_current: I_max [A], finite > 0. dipole: None (the simulation's field model's
    degree-1 dipole at the epoch), 'paper', or a :class:`Dipole`. gains: (k_H, k_Hdot),
    finite. warm_start: start each solve from the previous solution (primal and
    multipliers). time_limit [s]: IPOPT's limit per solve, finite > 0: CPU time for the
    fast solver (so that machine load does not trip it), wall-clock time for the legacy one.
    fallback: the :class:`baselines.direct.DirectStrategy` flown for an orbit whose solve
    failed or timed out (default strategy 2 at chi = 18 deg). max_periods: re-solve after
    this many control periods even if the horizon has not run out, an integer >= 1.
    horizon: its length in argument of latitude [rad], finite > 0.
    fast: the fast solver (compiled code, K = 25 intervals of 2 nodes, IPOPT at tol 1e-4;
    :mod:`baselines.optimal.ocp`); False is the legacy solver strategy 3's first results
    were made with. n_intervals, compiled: override the fast/legacy choice of mesh and
    compilation (None: as ``fast`` says).
    """

    def __init__(self, deorbit_weight: float = OPTIMAL_DEORBIT_WEIGHT,
                 n_nodes: int = DEFAULT_NODES, max_current: float = 0.1, dipole=None,
                 gains=DEFAULT_GAINS, warm_start: bool = True, time_limit: float = 2.0,
                 fallback: DirectStrategy | None = None, max_periods: int = 110,
                 horizon: float = TWO_PI, fast: bool = True, n_intervals: int | None = None,
                 compiled: bool | None = None):
        try:
            w_e = float(deorbit_weight)
        except (TypeError, ValueError):
            w_e = math.nan
        if not (0.0 <= w_e < 100.0):
            raise ValueError(f"deorbit_weight = {deorbit_weight!r}; valid: [0, 100)")
        _check_integer("n_nodes", n_nodes, 4)
        _check_positive("max_current", max_current, " [A]")
        _check_positive("horizon", horizon, " [rad of argument of latitude]")
        _check_integer("max_periods", max_periods, 1)
        _check_positive("time_limit", time_limit, " [s]")
        pair = check_gains(gains)
        if fallback is not None and not isinstance(fallback, DirectStrategy):
            raise ValueError(f"fallback = {fallback!r}; valid: a baselines.direct."
                             "DirectStrategy (e.g. strategy_2(18.0)) or None")
        if not (dipole is None or dipole == "paper" or isinstance(dipole, Dipole)):
            raise ValueError(f"dipole = {dipole!r}; valid: None, 'paper' or a Dipole")
        if n_intervals is not None:
            _check_integer("n_intervals", n_intervals, 1)
            if n_nodes % n_intervals:
                raise ValueError(f"n_intervals = {n_intervals!r} does not divide n_nodes = "
                                 f"{n_nodes}; valid: a divisor of n_nodes")
        self.deorbit_weight = w_e
        self.n_nodes = int(n_nodes)
        self.max_current = float(max_current)
        self.dipole_choice = dipole
        self.gains = pair
        self.warm_start = bool(warm_start)
        self.time_limit = float(time_limit)
        self.fallback = fallback if fallback is not None else strategy_2(18.0)
        self.max_periods = int(max_periods)
        self.horizon = float(horizon)
        self.fast = bool(fast)
        self.n_intervals = n_intervals
        self.compiled = compiled
        self._problems: dict = {}
        self._dipoles: dict = {}
        self._sim = None
        self._bound = None
        self.n = 0
        self.reset()

    # ------------------------------------------------------------------ bookkeeping

    def reset(self):
        """Forget the plans and the counters (a new run)."""
        self._bound = None
        self._alloc(self.n)

    def _alloc(self, n):
        self.n = n
        self._ctl = np.zeros((n, N_K))
        self._ctl[:, K_U_LAST] = np.nan
        self._plans: list[OCPSolution | None] = [None] * n
        self._last_good: list[OCPSolution | None] = [None] * n
        self._n_solves = np.zeros(n, dtype=np.int64)
        self._n_failures = np.zeros(n, dtype=np.int64)
        self._n_fallback = np.zeros(n, dtype=np.int64)
        self._n_periods = np.zeros(n, dtype=np.int64)
        self.solves: list[SolveRecord] = []
        self._out = np.zeros(n)
        self._ocps: list[LibrationOCP] = []
        self._plan_x = None
        self._plan_i = None

    @property
    def name(self) -> str:
        return f"strategy 3 (w_E={self.deorbit_weight:g}, N={self.n_nodes})"

    @property
    def n_solves(self) -> int:
        return int(self._n_solves.sum())

    @property
    def n_failures(self) -> int:
        return int(self._n_failures.sum())

    @property
    def n_fallback_periods(self) -> int:
        return int(self._n_fallback.sum())

    @property
    def n_periods(self) -> int:
        return int(self._n_periods.sum())

    @property
    def ocp(self) -> LibrationOCP | None:
        """System 0's problem (None before the strategy has seen a simulator)."""
        return self._ocps[0] if self._ocps else None

    @property
    def plan(self) -> OCPSolution | None:
        """System 0's plan in use (None during a fallback orbit)."""
        return self._plans[0] if self.n else None

    def summary(self, i: int | None = None) -> dict:
        """Settings and solver counters: of system i, or totals over the batch (with a
        ``per_system`` list when it has more than one system)."""
        ocp = self._ocps[i if i is not None else 0] if self._ocps else None
        sel = [r for r in self.solves if i is None or r.system == i]
        walls = [r.wall for r in sel if math.isfinite(r.wall)]
        iters = [r.iterations for r in sel if r.iterations >= 0]
        pick = slice(None) if i is None else slice(i, i + 1)
        out = {"deorbit_weight": self.deorbit_weight, "n_nodes": self.n_nodes,
               "gains": list(self.gains), "warm_start": self.warm_start, "fast": self.fast,
               "n_intervals": None if ocp is None else ocp.n_intervals,
               "compiled": None if ocp is None else ocp.compiled,
               "ipopt_tol": None if ocp is None else ocp.ipopt_options["tol"],
               "ipopt_warm_tol": None if ocp is None else ocp.ipopt_warm_options["tol"],
               "current_representation": "piecewise constant on Gauss-weight cells",
               "dipole": None if ocp is None else vars(ocp.dipole),
               "n_solves": int(self._n_solves[pick].sum()),
               "n_failures": int(self._n_failures[pick].sum()),
               "n_fallback_periods": int(self._n_fallback[pick].sum()),
               "n_periods": int(self._n_periods[pick].sum()),
               "solve_wall_median": float(np.median(walls)) if walls else None,
               "solve_wall_max": float(np.max(walls)) if walls else None,
               "solve_wall_total": float(np.sum(walls)) if walls else 0.0,
               "solve_iterations_median": float(np.median(iters)) if iters else None}
        if i is None and self.n > 1:
            out["systems"] = self.n
            out["per_system"] = [self.summary(k) for k in range(self.n)]
        return out

    def _dipole_for(self, env: Environment) -> Dipole:
        if self.dipole_choice is None:
            if env not in self._dipoles:
                self._dipoles[env] = Dipole.from_environment(env)
            return self._dipoles[env]
        if isinstance(self.dipole_choice, str):
            return Dipole.paper()
        return self.dipole_choice

    def _problem_for(self, env: Environment, system: TetherSystem) -> LibrationOCP:
        key = (env, system)
        if key not in self._problems:
            self._problems[key] = LibrationOCP(
                self.n_nodes, self.horizon, self.max_current, self._dipole_for(env), system,
                time_limit=self.time_limit, fast=self.fast, n_intervals=self.n_intervals,
                compiled=self.compiled)
        return self._problems[key]

    def _bind(self, sim):
        """Set up one problem and one controller state per system of a new simulator."""
        self._alloc(sim.n)
        self._ocps = [self._problem_for(env, system)
                      for env, system in zip(sim.environments, sim.systems)]
        mesh = self._ocps[0].mesh
        n_int, m = mesh.shape
        self._plan_x = np.zeros((sim.n, n_int, m + 1, 4))
        self._plan_i = np.zeros((sim.n, n_int * m))
        self._points, self._bary = mesh.points, mesh.bary
        self._local_edges = mesh.local_edges
        self._cfg = np.zeros(N_F)
        self._cfg[F_HORIZON] = self.horizon
        self._cfg[F_MAX_PERIODS] = self.max_periods
        self._cfg[F_INTERVAL] = mesh.interval_length
        self._cfg[F_K_H], self._cfg[F_K_HD] = self.gains
        self._cfg[F_I_MAX] = self.max_current
        self._cfg[F_Q_MIN] = Q_MIN
        self._gain = np.array([[s.main_mass - s.sub_mass,
                                2.0 * s.total_mass * s.reduced_mass] for s in sim.systems])
        self._gain_coef = np.array([gain_coefficient(s) for s in sim.systems])
        self._bound = sim

    def __getstate__(self):
        # The settings travel (e.g. to a Ray worker); problems, plans and the simulator
        # binding do not (CasADi functions do not pickle): a copy starts afresh.
        state = {k: v for k, v in self.__dict__.items() if k in _SETTINGS}
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._problems, self._dipoles, self._sim, self._bound, self.n = {}, {}, None, None, 0
        self.reset()

    def attach(self, simulator):
        """Give ``predict`` the simulator whose state it controls (the documented accessor:
        the OCP needs the orbit elements, the time and the field model beyond the
        observation), and build its problems. Returns self."""
        if simulator is not self._bound:
            self._bind(simulator)
        self._sim = simulator
        return self

    # ------------------------------------------------------------------ control

    def _solve(self, sim, indices):
        lib = sim.libration
        omega = sim.orbit_rate
        ctxs = horizon_contexts(sim, indices, [self._ocps[i].dipole for i in indices],
                                self.deorbit_weight)
        days = sim.time / 86400.0
        for k, i in enumerate(indices):
            x0 = np.array([lib[i, 0], lib[i, 1], lib[i, 2] / omega[i], lib[i, 3] / omega[i]])
            warm = self._last_good[i] if self.warm_start else None
            try:
                sol = self._ocps[i].solve(x0, ctxs[k], warm=warm)
                ok, status, wall = sol.success, sol.status, sol.wall
                iters, cost = sol.iterations, sol.cost
            except Exception as exc:  # noqa: BLE001 - any solver error falls back
                sol, ok, status, wall, iters, cost = None, False, f"error: {exc!r}", \
                    math.nan, -1, math.nan
            self._n_solves[i] += 1
            day = float(days[i])
            self.solves.append(SolveRecord(day, status, ok, wall, iters, cost, int(i)))
            if ok:
                self._plans[i] = sol
                self._last_good[i] = sol
                self._plan_x[i] = sol.interval_states
                self._plan_i[i] = sol.currents
                self._ctl[i, K_HAS_PLAN] = 1.0
                self._ctl[i, K_FALLBACK] = 0.0
            else:
                self._n_failures[i] += 1
                self._plans[i] = None
                self._ctl[i, K_HAS_PLAN] = 0.0
                self._ctl[i, K_FALLBACK] = 1.0
                log.warning("strategy 3: system %d: solve failed at day %.3f (%s); falling "
                            "back to %s for this orbit (%d failures so far)", i, day, status,
                            self.fallback.name, self._n_failures[i])

    def _fallback_currents(self, sim, indices, out):
        lib, b, emf = sim.libration, sim.switch_terms, sim.emf
        for i in indices:
            cur = self.fallback.current_from(lib[i, 0], lib[i, 1], lib[i, 2], lib[i, 3],
                                             float(emf[i]), b[i, 0], b[i, 1])
            out[i] = float(np.clip(cur, -self.max_current, self.max_current))
            self._n_fallback[i] += 1

    def __call__(self, sim) -> np.ndarray:
        """The currents [A] for the next control period, shape (N,)."""
        if sim is not self._bound:
            self._bind(sim)
        running = sim.running
        ctl = self._ctl
        if clock_kernel(sim.argument_of_latitude, running, ctl, self._cfg, self._n_periods):
            self._solve(sim, np.flatnonzero(ctl[:, K_NEED]))
        out = self._out
        if track_kernel(sim.states, sim.orbit_rate, sim.switch_terms, running, ctl, self._cfg,
                        self._plan_x, self._plan_i, self._points, self._bary,
                        self._local_edges, self._gain, out):
            self._fallback_currents(sim, np.flatnonzero(running & (ctl[:, K_HAS_PLAN] == 0.0)),
                                    out)
        return out.copy()

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: observation (n_obs,) or (1, n_obs) -> (action, state).

        The action is the current over I_max, in [-1, 1]. Needs :meth:`attach` first;
        the state is read from the attached simulator (the observation's angles are
        checked against it, to catch a policy attached to the wrong simulator).
        """
        if self._sim is None:
            raise RuntimeError("OptimalStrategy.predict needs the simulator: call "
                               "strategy.attach(simulator) first")
        if self._sim.n != 1:
            raise ValueError(f"OptimalStrategy.predict drives one system; the attached "
                             f"simulator has {self._sim.n} (call the strategy on the "
                             "simulator instead)")
        o = np.asarray(observation, dtype=np.float64)
        batch = np.atleast_2d(o)
        if batch.shape[0] != 1:
            raise ValueError(f"OptimalStrategy.predict takes one observation, got "
                             f"{batch.shape[0]}")
        theta = batch[0, obs_layout.INDEX["theta"]] * obs_layout.ANGLE_SCALE
        if abs(theta - float(self._sim.libration[0, 0])) > 1e-3:
            raise ValueError("the observation does not match the attached simulator's state")
        current = float(self(self._sim)[0])
        action = np.array([current / self.max_current], dtype=np.float32)
        return (action if o.ndim == 1 else action[None, :]), state
