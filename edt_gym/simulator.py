"""The batch simulator: parameters in, compiled kernels underneath, plain arrays out.

``Simulator`` holds N systems (a single system is a batch of one), their states
(N, 10), times and parameters; ``step(currents)`` advances all of them by one control
period; ``readout()`` returns every per-system quantity of the current state from one
compiled call; ``run_deorbit`` runs full deorbits under a control law (``edt_gym.runner``).
It knows nothing of Gymnasium or of particular strategies: a control law for the
compiled loop is any object with a ``control_row()`` method returning the row of
:mod:`edt_gym.core.layout`'s control layout (the direct strategies in ``baselines``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba as nb
import numpy as np

from edt_gym.constants import MU_EARTH, SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.propagate import Batch, advance_parallel, advance_serial, init_run
from edt_gym.core.readout import (
    densities,
    field_eci_points,
    readout_parallel,
    readout_serial,
)
from edt_gym.packing import field_end_seconds, field_model, initial_state, parameter_row
from edt_gym.params import (
    Environment,
    InitialLibration,
    InitialOrbit,
    Settings,
    TetherSystem,
    check_number,
    validate_combination,
)
from edt_gym.results import DeorbitResult

# Below this batch size the thread start-up of the parallel kernel costs more than it saves.
PARALLEL_THRESHOLD = 4

READOUT_COLUMNS = {name[2:].lower(): getattr(L, name) for name in dir(L)
                   if name.startswith("O_")}
"""Readout column of each quantity by name ('theta', 'emf', 'j_libration', ...)."""


def _broadcast(name, value, default, n):
    if value is None:
        value = default
    if isinstance(value, (list, tuple)):
        if n is not None and len(value) != n:
            raise ValueError(f"{name} has {len(value)} entries but the batch has {n} systems")
        return list(value)
    return [value] * (n or 1)


def _fresh_run(n, time):
    run = np.full((n, L.N_RUN), np.nan)
    for col in (L.R_STATUS, L.R_MAX_THETA, L.R_MAX_PHI, L.R_ON_TIME, L.R_REV_SUM,
                L.R_REV_TIME, L.R_CURRENT, L.R_WORK, L.R_J_LIBRATION, L.R_J_DEORBIT,
                L.R_J_HINGE, L.R_NU, L.R_GOAL_OPEN):
        run[:, col] = 0.0
    run[:, L.R_TIME] = time
    run[:, L.R_T_END] = np.inf
    return run


@dataclass(frozen=True)
class SimulatorSnapshot:
    """Everything that defines a batch's state: ``Simulator.snapshot()`` takes one,
    ``Simulator.restore()`` puts it back (arrays are copies)."""

    states: np.ndarray
    run: np.ndarray
    params: np.ndarray
    ctrl: np.ndarray
    systems: tuple
    orbits: tuple
    librations: tuple
    environments: tuple
    goal_altitudes: tuple
    field_end: np.ndarray


class Simulator:
    """N electrodynamic tether systems under the full model of MODEL.md.

    Each of ``system``, ``orbit``, ``libration`` and ``environment`` is one object for
    the whole batch or a sequence of ``n_systems`` of them; the field model must be the
    same across the batch. ``settings`` is shared; ``goal_altitude`` [m] (a number or one
    per system) overrides its goal per system.
    """

    def __init__(self, system=None, orbit=None, libration=None, environment=None,
                 settings: Settings | None = None, n_systems: int | None = None,
                 fixed_field_orbital: Sequence[float] | None = None, goal_altitude=None):
        if n_systems is not None and (isinstance(n_systems, bool) or not isinstance(
                n_systems, (int, np.integer)) or n_systems < 1):
            raise ValueError(f"n_systems = {n_systems!r} must be an integer >= 1")
        lengths = {len(v) for v in (system, orbit, libration, environment, goal_altitude)
                   if isinstance(v, (list, tuple))}
        if len(lengths) > 1:
            raise ValueError(f"system/orbit/libration/environment sequences differ in length "
                             f"({sorted(lengths)})")
        n = n_systems or (lengths.pop() if lengths else 1)
        self.settings = settings if settings is not None else Settings()
        if not isinstance(self.settings, Settings):
            raise ValueError(f"settings must be a Settings, got {type(self.settings).__name__}")
        self.systems = _broadcast("system", system, TetherSystem(), n)
        self.orbits = _broadcast("orbit", orbit, InitialOrbit(), n)
        self.librations = _broadcast("libration", libration, InitialLibration(), n)
        self.environments = _broadcast("environment", environment, Environment(), n)
        self.goal_altitudes = _broadcast("goal_altitude", goal_altitude,
                                         self.settings.goal_altitude, n)
        """Each system's goal altitude [m] (Settings.goal_altitude unless given)."""
        for j in range(n):
            self._check_types(self.systems[j], self.orbits[j], self.librations[j],
                              self.environments[j])
        models = {e.field_model for e in self.environments}
        if len(models) > 1:
            raise ValueError(f"Environment.field_model must be the same for the whole batch, "
                             f"got {sorted(models)}")
        for sy, orb, env, goal in zip(self.systems, self.orbits, self.environments,
                                      self.goal_altitudes):
            validate_combination(sy, orb, env, self.settings, goal)
        if fixed_field_orbital is not None:
            fixed_field_orbital = np.asarray(fixed_field_orbital, dtype=float)
            if fixed_field_orbital.shape != (3,) or not np.all(np.isfinite(fixed_field_orbital)):
                raise ValueError("fixed_field_orbital must be three finite numbers [T]")
        self.n = n
        self.field = field_model(self.environments[0])
        """The field model's coefficient table (``edt_gym.core.propagate.FieldModel``)."""
        self.params = np.array([parameter_row(s, e, self.settings, fixed_field_orbital, g)
                                for s, e, g in zip(self.systems, self.environments,
                                                   self.goal_altitudes)])
        self._fixed_field = fixed_field_orbital
        self._states = np.zeros((n, L.N_STATE))
        self._run = _fresh_run(n, 0.0)
        # Between runs every row's kind is KIND_GIVEN (0): step() only writes currents.
        self._ctrl = np.zeros((n, L.N_CONTROL))
        self._batch = Batch(self._states, self.params, self._ctrl, self._run)
        self._no_hist = np.zeros((n, 0, L.N_HIST))
        self._n_rec = np.zeros(n, dtype=np.int64)
        self._readout = np.zeros((n, L.N_OUT))
        self._readout_valid = False
        # One numba thread (e.g. inside a campaign's worker): the serial kernels, without
        # the parallel region's overhead.
        parallel = n >= PARALLEL_THRESHOLD and nb.get_num_threads() > 1
        self._advance_kernel = advance_parallel if parallel else advance_serial
        self._readout_kernel = readout_parallel if parallel else readout_serial
        s = self.settings
        # The argument tuples of one step, built once: step() is on the env's hot path.
        common = (self._batch, self.field, s.step, s.steps_per_period, 1)
        self._step_args = common + (False, 0, self._no_hist, self._n_rec)
        self._step_active_args = common + (True, 0, self._no_hist, self._n_rec)
        self.field_end = np.array([field_end_seconds(e) for e in self.environments])
        """(N,) seconds after each system's epoch where its field model's span ends."""
        self.reset()

    @staticmethod
    def _check_types(system, orbit, libration, environment):
        for name, item, cls in (("system", system, TetherSystem), ("orbit", orbit, InitialOrbit),
                                ("libration", libration, InitialLibration),
                                ("environment", environment, Environment)):
            if not isinstance(item, cls):
                raise ValueError(f"{name} must be a {cls.__name__} (or a sequence of "
                                 f"them), got {type(item).__name__}")

    # ---------------------------------------------------------------- state

    def _changed(self):
        self._readout_valid = False
        self._field_slack = float(np.min(self.field_end - self._run[:, L.R_TIME]))

    def reset(self, states: np.ndarray | None = None, time: float = 0.0):
        """Back to the initial states (or to given (N, 10) states) at time ``time`` [s]."""
        if states is None:
            states = np.array([initial_state(o, lb, self.settings.rigid_tether)
                               for o, lb in zip(self.orbits, self.librations)])
        states = np.array(states, dtype=float).reshape(self.n, L.N_STATE)
        if not np.all(np.isfinite(states)):
            raise ValueError("states must be finite")
        check_time = check_number("time", time)
        if not math.isfinite(check_time) or check_time < 0:
            raise ValueError(f"time = {time!r} must be finite and >= 0 [s]")
        self._states[:] = states
        self._run[:] = _fresh_run(self.n, check_time)
        self._ctrl[:] = 0.0
        init_run(self._states, self.params, self._run)
        self._changed()

    def reset_systems(self, indices, orbits=None, librations=None, environments=None,
                      systems=None, goal_altitudes=None):
        """Re-initialise some systems in place, at time 0, optionally with new initial
        orbits, librations, environments, tether systems and goal altitudes (one per
        index; the field model must stay the batch's). The others are untouched.
        Everything is checked before anything changes: a bad entry leaves the batch as
        it was."""
        indices = [int(i) for i in np.atleast_1d(indices)]
        for name, seq in (("orbits", orbits), ("librations", librations),
                          ("environments", environments), ("systems", systems),
                          ("goal_altitudes", goal_altitudes)):
            if seq is not None and len(seq) != len(indices):
                raise ValueError(f"{name} has {len(seq)} entries for {len(indices)} indices")
        plan = []
        for j, i in enumerate(indices):
            if not 0 <= i < self.n:
                raise ValueError(f"system index {i} is outside [0, {self.n - 1}]")
            system = systems[j] if systems is not None else self.systems[i]
            orbit = orbits[j] if orbits is not None else self.orbits[i]
            lib = librations[j] if librations is not None else self.librations[i]
            env = environments[j] if environments is not None else self.environments[i]
            goal = goal_altitudes[j] if goal_altitudes is not None else self.goal_altitudes[i]
            self._check_types(system, orbit, lib, env)
            if env.field_model != self.environments[0].field_model:
                raise ValueError(f"Environment.field_model = {env.field_model!r} must stay "
                                 f"the batch's {self.environments[0].field_model!r}")
            validate_combination(system, orbit, env, self.settings, goal)
            plan.append((i, system, orbit, lib, env, goal,
                         parameter_row(system, env, self.settings, self._fixed_field, goal),
                         initial_state(orbit, lib, self.settings.rigid_tether),
                         field_end_seconds(env)))
        for i, system, orbit, lib, env, goal, prm, y, end in plan:
            self.systems[i], self.orbits[i], self.goal_altitudes[i] = system, orbit, goal
            self.librations[i], self.environments[i] = lib, env
            self.params[i] = prm
            self._states[i] = y
            self._run[i] = _fresh_run(1, 0.0)[0]
            self._ctrl[i] = 0.0
            init_run(self._states[i:i + 1], self.params[i:i + 1], self._run[i:i + 1])
            self.field_end[i] = end
        self._changed()

    def snapshot(self) -> SimulatorSnapshot:
        """A copy of the whole batch state (states, bookkeeping, parameters, control laws
        and the parameter objects), for :meth:`restore` (pickling, branching runs)."""
        return SimulatorSnapshot(self._states.copy(), self._run.copy(), self.params.copy(),
                                 self._ctrl.copy(), tuple(self.systems), tuple(self.orbits),
                                 tuple(self.librations), tuple(self.environments),
                                 tuple(self.goal_altitudes), self.field_end.copy())

    def restore(self, snapshot: SimulatorSnapshot):
        """Put a :meth:`snapshot` of a batch of the same size and field model back."""
        if not isinstance(snapshot, SimulatorSnapshot):
            raise ValueError(f"snapshot must be a SimulatorSnapshot, got "
                             f"{type(snapshot).__name__}")
        if snapshot.states.shape != self._states.shape:
            raise ValueError(f"the snapshot holds {snapshot.states.shape[0]} systems; this "
                             f"simulator has {self.n}")
        if snapshot.environments[0].field_model != self.environments[0].field_model:
            raise ValueError("the snapshot's field model differs from this simulator's")
        self._states[:] = snapshot.states
        self._run[:] = snapshot.run
        self.params[:] = snapshot.params
        self._ctrl[:] = snapshot.ctrl
        self.systems[:] = list(snapshot.systems)
        self.orbits[:] = list(snapshot.orbits)
        self.librations[:] = list(snapshot.librations)
        self.environments[:] = list(snapshot.environments)
        self.goal_altitudes[:] = list(snapshot.goal_altitudes)
        self.field_end[:] = snapshot.field_end
        self._changed()

    @property
    def states(self) -> np.ndarray:
        """(N, 10) states (p, f, g, h, k, L, theta, phi, theta_dot, phi_dot), read-only."""
        view = self._states.view()
        view.flags.writeable = False
        return view

    @property
    def time(self) -> np.ndarray:
        """(N,) simulation time of each system [s]."""
        return self._run[:, L.R_TIME].copy()

    # ---------------------------------------------------------------- stepping

    def _raise_problem(self, code):
        if code < 0:
            i = -code - 1
            raise ValueError(
                f"currents[{i}] = {float(self._ctrl[i, L.C_CURRENT])!r} is not a finite current "
                f"within +-TetherSystem.max_current = {self.params[i, L.P_MAX_CURRENT]:g} A")
        i = code - 1
        t = self._run[i, L.R_TIME]
        raise FloatingPointError(
            f"system {i} went non-finite by t = {t:.1f} s ({t / SECONDS_PER_DAY:.4f} days); "
            f"state {self._states[i].tolist()}")

    def check_field_span(self, t_end, name, active=None):
        """Raise ``ValueError`` if a system (among the active ones) would pass its field
        model's span by time t_end [s] (a number or (N,))."""
        late = np.asarray(t_end) > self.field_end
        if active is not None:
            late &= active
        if np.any(late):
            i = int(np.flatnonzero(late)[0])
            raise ValueError(
                f"{name}: system {i} would reach {np.broadcast_to(t_end, (self.n,))[i] / 86400:.2f}"
                f" days after its epoch, past the end of "
                f"{self.environments[i].field_model}'s span ({self.field_end[i] / 86400:.2f} "
                f"days after the epoch); valid: a run that ends inside the field model's span")

    def step(self, currents, active=None):
        """Advance every system (or those where ``active`` is true) by one control
        period with the currents [A] held.

        currents: a number (every system) or a sequence of N, each finite and within
        +-max_current of its TetherSystem; otherwise ``ValueError`` before anything moves.
        A state that goes non-finite raises ``FloatingPointError`` naming the system and
        the time. Inactive systems keep their state and time.
        """
        try:
            self._ctrl[:, L.C_CURRENT] = currents
        except (ValueError, TypeError):
            shape = np.shape(currents)
            raise ValueError(f"currents must be a number or {self.n} numbers, got "
                             f"{currents!r} (shape {shape})") from None
        period = self.settings.control_period
        if self._field_slack < period:
            self.check_field_span(self._run[:, L.R_TIME] + period, "step",
                                  None if active is None else np.asarray(active, dtype=bool))
        if active is None:
            code = self._advance_kernel(*self._step_args)
            self._field_slack -= period
            self._readout_valid = False
        else:
            mask = np.asarray(active, dtype=bool)
            if mask.shape != (self.n,):
                raise ValueError(f"active must have shape ({self.n},), got {mask.shape}")
            # The kernel skips systems whose status is not 'running' in this mode.
            status = self._run[:, L.R_STATUS].copy()
            self._run[:, L.R_STATUS] = np.where(mask, L.STATUS_RUNNING, L.STATUS_DONE)
            code = self._advance_kernel(*self._step_active_args)
            self._run[~mask, L.R_STATUS] = status[~mask]
            self._changed()
        if code:
            self._raise_problem(code)

    def set_control(self, rows=None):
        """Load control laws for :meth:`advance`: (N, N_CONTROL) rows of the compiled
        loop's layout, or None for the given currents of :meth:`step`. Every I_0 must be
        within its system's max_current."""
        if rows is None:
            self._ctrl[:, L.C_KIND] = L.KIND_GIVEN
            return
        rows = np.asarray(rows, dtype=float)
        if rows.shape != (self.n, L.N_CONTROL):
            raise ValueError(f"control rows must have shape ({self.n}, {L.N_CONTROL}), got "
                             f"{rows.shape}")
        imax = self.params[:, L.P_MAX_CURRENT]
        bad = np.flatnonzero(~(np.abs(rows[:, L.C_CURRENT]) <= imax * (1 + 1e-12)))
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"control law {i}: current {float(rows[i, L.C_CURRENT])!r} A exceeds "
                             f"TetherSystem.max_current = {imax[i]:g} A")
        self._ctrl[:] = rows

    def set_end_time(self, t_end):
        """The time [s] (a number or (N,)) at which :meth:`advance` ends a system's run."""
        self._run[:, L.R_T_END] = t_end

    def advance(self, n_periods: int, record_every: int = 0, hist=None, n_rec=None,
                currents=None):
        """Advance the running systems by up to ``n_periods`` control periods in compiled
        code under the loaded control laws (:meth:`set_control`); a system stops when it
        has reached the goal by both definitions, tumbled or passed its end time.

        currents: (N,) given currents for this call (with no control laws loaded).
        hist (N, K, N_HIST) and n_rec (N,): every ``record_every`` periods a history
        record per system (records written in n_rec).
        """
        if currents is not None:
            self._ctrl[:, L.C_CURRENT] = currents
        if hist is None:
            hist, n_rec, record_every = self._no_hist, self._n_rec, 0
        s = self.settings
        code = self._advance_kernel(self._batch, self.field, s.step, s.steps_per_period,
                                    int(n_periods), True, int(record_every), hist, n_rec)
        self._changed()
        if code:
            self._raise_problem(code)

    def run_deorbit(self, control, max_days: float = 365.0, record_interval: float = 600.0,
                    progress: bool = True, chunk_days: float = 2.0,
                    until_field_end: bool = False) -> DeorbitResult:
        """Run every system until it reaches the goal by both definitions, tumbles, or
        ``max_days`` pass, and return the outcome with a decimated history.

        control: either control laws for the compiled loop (one object with
        ``control_row()``, or a sequence of N; the direct strategies of
        ``baselines.direct``), which never leave compiled code; or a Python policy,
        any callable ``policy(simulator) -> currents (N,)`` called at the start of every
        control period (for controllers that need Python, e.g. an optimiser). Systems
        that have finished are no longer advanced. The history is recorded every
        ``record_interval`` seconds (rounded to whole control periods). A run that would
        pass a system's field model span raises ``ValueError`` before it starts, unless
        ``until_field_end``: then each system stops at the end of its span
        (``DeorbitResult.field_span_end``).
        """
        from edt_gym.runner import run_deorbit

        return run_deorbit(self, control, max_days, record_interval, progress, chunk_days,
                           until_field_end)

    # ---------------------------------------------------------------- quantities

    def readout(self, out: np.ndarray | None = None) -> np.ndarray:
        """(N, N_OUT) every per-system quantity of the current state, from one compiled
        call: columns ``edt_gym.core.layout.O_*`` (by name in ``READOUT_COLUMNS``): time,
        libration and rates, orbital rate, field in the orbital frame, E_m, switch terms,
        argument of latitude, osculating and mean a (the running mean during the first
        revolution) and the goal's, altitude, radius, |v_rel|, e, i, RAAN, last current
        and I_max, Lorentz power, the performance integrals J (libration, deorbit,
        hinge) and nu travelled (the open period closed at this state), and the flags
        tumbled, goal reached (osculating, mean) and running (0 or 1).

        Without ``out``: a read-only array cached until the state changes. With ``out``
        (N, N_OUT) float64: written there and returned (for callers that keep several).
        """
        if out is None:
            if not self._readout_valid:
                self._readout_kernel(self._batch, self.field, self._readout)
                self._readout_valid = True
            view = self._readout.view()
            view.flags.writeable = False
            return view
        if out.shape != (self.n, L.N_OUT) or out.dtype != np.float64:
            raise ValueError(f"out must be a float64 array of shape ({self.n}, {L.N_OUT})")
        self._readout_kernel(self._batch, self.field, out)
        return out

    def _column(self, col):
        return self.readout()[:, col].copy()

    @property
    def semi_major_axis(self) -> np.ndarray:
        """(N,) osculating semi-major axis [m]."""
        s = self._states
        return s[:, 0] / (1.0 - s[:, 1] ** 2 - s[:, 2] ** 2)

    @property
    def mean_semi_major_axis(self) -> np.ndarray:
        """(N,) mean of a over the last completed revolution of u [m] (NaN before one)."""
        return self._run[:, L.R_A_MEAN].copy()

    @property
    def altitude(self) -> np.ndarray:
        """(N,) geocentric radius minus R_E [m]."""
        return self._column(L.O_ALTITUDE)

    @property
    def eccentricity(self) -> np.ndarray:
        return self._column(L.O_ECC)

    @property
    def inclination(self) -> np.ndarray:
        """(N,) [rad]."""
        return self._column(L.O_INC)

    @property
    def raan(self) -> np.ndarray:
        """(N,) [rad] in [0, 2 pi)."""
        return self._column(L.O_RAAN)

    @property
    def argument_of_latitude(self) -> np.ndarray:
        """(N,) u = L - RAAN [rad] in [0, 2 pi)."""
        return self._column(L.O_ARGLAT)

    @property
    def field_orbital(self) -> np.ndarray:
        """(N, 3) geomagnetic field in the orbital frame [T]."""
        return self.readout()[:, L.O_BX:L.O_BZ + 1].copy()

    @property
    def emf(self) -> np.ndarray:
        """(N,) motional EMF per length E_m [V/m]."""
        return self._column(L.O_EMF)

    @property
    def switch_terms(self) -> np.ndarray:
        """(N, 2) b_theta, b_phi [T] of the energy switch."""
        return self.readout()[:, [L.O_B_THETA, L.O_B_PHI]].copy()

    @property
    def current(self) -> np.ndarray:
        """(N,) current of the last control period [A]."""
        return self._run[:, L.R_CURRENT].copy()

    @property
    def max_current(self) -> np.ndarray:
        """(N,) I_max of each system [A]."""
        return self.params[:, L.P_MAX_CURRENT].copy()

    @property
    def lorentz_power(self) -> np.ndarray:
        """(N,) F_L . v_rel [W] at the current state with the last current."""
        return self._column(L.O_LORENTZ_POWER)

    @property
    def density(self) -> np.ndarray:
        """(N,) NRLMSISE-00 density at the centre of mass [kg/m^3]."""
        out = np.empty(self.n)
        densities(self._batch, out)
        return out

    def field_eci_at(self, index: int, times, positions) -> np.ndarray:
        """(K, 3) system ``index``'s field model [T] in ECI at ECI positions (K, 3) [m] and
        simulation times (K,) [s] (its own epoch, secular variation and Earth rotation), as
        the propagation computes it: for a controller that predicts the field along an
        orbit. Not available with a fixed orbital-frame field."""
        if self._fixed_field is not None:
            raise ValueError("field_eci_at: this simulator has a fixed_field_orbital, which "
                             "has no field at other positions")
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or \
                not 0 <= index < self.n:
            raise ValueError(f"index = {index!r}; valid: an integer in [0, {self.n - 1}]")
        times = np.ascontiguousarray(times, dtype=float).reshape(-1)
        positions = np.ascontiguousarray(positions, dtype=float)
        if positions.shape != (times.size, 3):
            raise ValueError(f"positions has shape {positions.shape}; valid: "
                             f"({times.size}, 3), one ECI position [m] per time")
        if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
            raise ValueError("field_eci_at: times and positions must be finite")
        out = np.empty((times.size, 3))
        field_eci_points(times, positions, self.params[index], self.field, out)
        return out

    @property
    def orbit_rate(self) -> np.ndarray:
        """(N,) omega_O [rad/s]."""
        return self._column(L.O_OMEGA_ORBIT)

    @property
    def relative_speed(self) -> np.ndarray:
        """(N,) |v_rel| [m/s]."""
        return self._column(L.O_VREL)

    @property
    def libration(self) -> np.ndarray:
        """(N, 4) theta, phi [rad], theta_dot, phi_dot [rad/s]."""
        return self._states[:, 6:10].copy()

    @property
    def performance_integrals(self) -> np.ndarray:
        """(N, 3) the integrals over nu since the run's start of the libration part and
        the deorbit part of the paper's f_F (their sum is J) and of the hinge's libration
        excess (``edt_gym.performance``), by the trapezoid rule per control period."""
        return self.readout()[:, L.O_J_LIBRATION:L.O_J_HINGE + 1].copy()

    @property
    def goal_reached(self) -> np.ndarray:
        """(N,) the osculating a has reached the goal."""
        return ~np.isnan(self._run[:, L.R_T_GOAL_OSC])

    @property
    def goal_reached_mean(self) -> np.ndarray:
        """(N,) a revolution-mean a has reached the goal."""
        return ~np.isnan(self._run[:, L.R_T_GOAL_MEAN])

    @property
    def running(self) -> np.ndarray:
        """(N,) still running: neither finished (both goals, or the end time) nor tumbled."""
        return self._run[:, L.R_STATUS] == L.STATUS_RUNNING

    @property
    def tumbled(self) -> np.ndarray:
        """(N,) |theta| or |phi| has passed Settings.tumble_angle_deg."""
        return ~np.isnan(self._run[:, L.R_T_TUMBLE])

    @property
    def goal_semi_major_axis(self) -> np.ndarray:
        return self.params[:, L.P_GOAL_A].copy()

    @property
    def mean_motion(self) -> np.ndarray:
        a = self.semi_major_axis
        return np.sqrt(MU_EARTH / a**3)

    @property
    def run_record(self) -> np.ndarray:
        """(N, N_RUN) read-only view of the run bookkeeping (layout R_* of
        edt_gym.core.layout: goal and tumble times, maxima, on-time, Lorentz work, the
        performance integrals), for result assembly."""
        view = self._run.view()
        view.flags.writeable = False
        return view
