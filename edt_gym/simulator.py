"""The batch simulator: parameters in, compiled kernels underneath, plain arrays out.

``Simulator`` holds N systems (a single system is a batch of one), their states
(N, 10), times and parameters; ``step(currents)`` advances all of them by one control
period; ``run_deorbit`` runs full deorbits under a control law inside compiled code.
It knows nothing of Gymnasium or of particular strategies: a control law for the
compiled loop is any object with a ``control_row()`` method returning the row of
:mod:`edt_gym.core.layout`'s control layout (the direct strategies in ``baselines``).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from edt_gym.constants import MU_EARTH, R_EARTH, SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.elements import classical_to_mee
from edt_gym.core.igrf import IGRF_REFERENCE_RADIUS, decimal_year, load_igrf
from edt_gym.core.propagate import (
    advance_parallel,
    advance_serial,
    diagnostics,
    init_run,
)
from edt_gym.params import (
    Environment,
    InitialLibration,
    InitialOrbit,
    Settings,
    TetherSystem,
    validate_combination,
)

# Below this batch size the thread start-up of the parallel kernel costs more than it saves.
PARALLEL_THRESHOLD = 4


@dataclass(frozen=True)
class FieldTable:
    """Coefficient table the kernels interpolate: epochs (K,), g and h (K, 14, 14) [nT]."""

    epochs: np.ndarray
    g: np.ndarray
    h: np.ndarray
    nmax: int


def field_table(environment: Environment) -> FieldTable:
    if environment.field_model == "dipole":
        # Eq. (20)'s dipole as degree-1 Gauss coefficients: north pole at colatitude
        # beta_m, east longitude alpha_m; the moment points to the southern pole.
        b0 = environment.dipole_moment / IGRF_REFERENCE_RADIUS**3 * 1e9  # [nT]
        tilt = math.radians(environment.dipole_tilt_deg)
        lon = math.radians(environment.dipole_pole_longitude_deg)
        g = np.zeros((2, 14, 14))
        h = np.zeros((2, 14, 14))
        g[:, 1, 0] = -b0 * math.cos(tilt)
        g[:, 1, 1] = -b0 * math.sin(tilt) * math.cos(lon)
        h[:, 1, 1] = -b0 * math.sin(tilt) * math.sin(lon)
        return FieldTable(np.array([-1.0e6, 1.0e6]), g, h, 1)
    model = load_igrf(environment.field_model)
    return FieldTable(np.ascontiguousarray(model.epochs, dtype=float),
                      np.ascontiguousarray(model.g, dtype=float),
                      np.ascontiguousarray(model.h, dtype=float), 13)


def _epoch_numbers(environment: Environment):
    """(day of year, UT seconds, days in that year, decimal year, years per second)."""
    epoch = environment.epoch_datetime64
    year = epoch.astype("datetime64[Y]")
    day0 = epoch.astype("datetime64[D]")
    doy = float((day0 - year.astype("datetime64[D]")).astype(int) + 1)
    sec = float((epoch - day0.astype("datetime64[us]")).astype(np.int64)) * 1e-6
    next_year = (year + 1).astype("datetime64[D]")
    year_days = float((next_year - year.astype("datetime64[D]")).astype(int))
    dy = decimal_year(epoch)
    # The rate of the decimal-year clock over the next day (IGRF's convention is linear
    # in time within each 5-year interval).
    rate = (decimal_year(epoch + np.timedelta64(1, "D")) - dy) / SECONDS_PER_DAY
    return doy, sec, year_days, dy, rate


def parameter_row(system: TetherSystem, environment: Environment, settings: Settings,
                  fixed_field_orbital=None) -> np.ndarray:
    """The kernels' per-system parameter vector (layout P_*).

    fixed_field_orbital: a field (B_x, B_y, B_z) [T] held in the orbital frame instead
    of the field model, for analytic tests.
    """
    prm = np.zeros(L.N_PARAM)
    prm[L.P_MASS_M] = system.main_mass
    prm[L.P_MASS_S] = system.sub_mass
    prm[L.P_MASS_T] = system.tether_mass
    prm[L.P_LENGTH] = system.tether_length
    prm[L.P_AREA_M] = system.main_area
    prm[L.P_AREA_S] = system.sub_area
    prm[L.P_TETHER_DIAMETER] = system.tether_diameter
    prm[L.P_CD] = system.drag_coefficient
    prm[L.P_MASS] = system.total_mass
    prm[L.P_MSTAR] = system.reduced_mass
    prm[L.P_LEVER_M] = system.main_lever
    prm[L.P_LEVER_S] = system.sub_lever
    prm[L.P_F107] = environment.f107
    prm[L.P_F107A] = environment.f107a
    prm[L.P_AP] = environment.ap
    prm[L.P_ATMOSPHERE_ON] = 1.0 if environment.atmosphere == "nrlmsise00" else 0.0
    prm[L.P_J2_ON] = 1.0 if environment.j2 else 0.0
    prm[L.P_THETA_G0] = math.radians(environment.greenwich_angle_deg)
    doy, sec, year_days, dy, rate = _epoch_numbers(environment)
    prm[L.P_EPOCH_DOY] = doy
    prm[L.P_EPOCH_SEC] = sec
    prm[L.P_YEAR_DAYS] = year_days
    prm[L.P_EPOCH_YEAR] = dy
    prm[L.P_YEARS_PER_SECOND] = rate
    prm[L.P_EPOCH_CALENDAR_YEAR] = float(environment.epoch_datetime64.astype("datetime64[Y]")
                                         .astype(int) + 1970)
    if fixed_field_orbital is not None:
        prm[L.P_FIELD_FIXED] = 1.0
        prm[L.P_BFIX_X:L.P_BFIX_Z + 1] = fixed_field_orbital
    prm[L.P_GOAL_A] = R_EARTH + settings.goal_altitude
    prm[L.P_TUMBLE_ANGLE] = math.radians(settings.tumble_angle_deg)
    return prm


def initial_state(orbit: InitialOrbit, libration: InitialLibration) -> np.ndarray:
    y = np.zeros(L.N_STATE)
    y[:6] = classical_to_mee(orbit.a, orbit.eccentricity, math.radians(orbit.inclination_deg),
                             math.radians(orbit.raan_deg), math.radians(orbit.arg_perigee_deg),
                             math.radians(orbit.true_anomaly_deg))
    y[L.S_THETA] = math.radians(libration.pitch_deg)
    y[L.S_PHI] = math.radians(libration.roll_deg)
    y[L.S_THETA_DOT] = libration.pitch_rate
    y[L.S_PHI_DOT] = libration.roll_rate
    return y


def _broadcast(name, value, default, n):
    if value is None:
        value = default
    if isinstance(value, (list, tuple)):
        if n is not None and len(value) != n:
            raise ValueError(f"{name} has {len(value)} entries but the batch has {n} systems")
        return list(value)
    return [value] * (n or 1)


@dataclass
class DeorbitResult:
    """Outcome of ``Simulator.run_deorbit``, one entry per system (times in days)."""

    days_goal_osculating: np.ndarray
    """First time the osculating a reached the goal (NaN if never)."""
    days_goal_mean: np.ndarray
    """Middle of the first revolution whose mean a reached the goal (NaN if never)."""
    tumbled: np.ndarray
    days_tumble: np.ndarray
    max_abs_theta_deg: np.ndarray
    max_abs_phi_deg: np.ndarray
    on_fraction: np.ndarray
    """Fraction of the run's time with a nonzero current."""
    days_simulated: np.ndarray
    lorentz_work: np.ndarray
    """[J] integral of F_L . v_rel (negative: work that deorbits)."""
    history: list = field(default_factory=list)
    """Per system a dict of arrays: time_days, a_osc, a_mean, theta, phi, current, emf."""

    def summary(self, i: int = 0) -> dict:
        return {
            "days_goal_osculating": float(self.days_goal_osculating[i]),
            "days_goal_mean": float(self.days_goal_mean[i]),
            "tumbled": bool(self.tumbled[i]),
            "days_tumble": float(self.days_tumble[i]),
            "max_abs_theta_deg": float(self.max_abs_theta_deg[i]),
            "max_abs_phi_deg": float(self.max_abs_phi_deg[i]),
            "on_fraction": float(self.on_fraction[i]),
            "days_simulated": float(self.days_simulated[i]),
        }


class Simulator:
    """N electrodynamic tether systems under the full model of MODEL.md.

    Each of ``system``, ``orbit``, ``libration`` and ``environment`` is one object for
    the whole batch or a sequence of ``n_systems`` of them; the field model must be the
    same across the batch. ``settings`` is shared.
    """

    def __init__(self, system=None, orbit=None, libration=None, environment=None,
                 settings: Settings | None = None, n_systems: int | None = None,
                 fixed_field_orbital: Sequence[float] | None = None):
        if n_systems is not None and (not isinstance(n_systems, (int, np.integer))
                                      or n_systems < 1):
            raise ValueError(f"n_systems = {n_systems!r} must be an integer >= 1")
        lengths = {len(v) for v in (system, orbit, libration, environment)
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
        for name, items, cls in (("system", self.systems, TetherSystem),
                                 ("orbit", self.orbits, InitialOrbit),
                                 ("libration", self.librations, InitialLibration),
                                 ("environment", self.environments, Environment)):
            for item in items:
                if not isinstance(item, cls):
                    raise ValueError(f"{name} must be a {cls.__name__} (or a sequence of "
                                     f"them), got {type(item).__name__}")
        models = {e.field_model for e in self.environments}
        if len(models) > 1:
            raise ValueError(f"Environment.field_model must be the same for the whole batch, "
                             f"got {sorted(models)}")
        for orb, env in zip(self.orbits, self.environments):
            validate_combination(orb, env, self.settings)
        if fixed_field_orbital is not None:
            fixed_field_orbital = np.asarray(fixed_field_orbital, dtype=float)
            if fixed_field_orbital.shape != (3,) or not np.all(np.isfinite(fixed_field_orbital)):
                raise ValueError("fixed_field_orbital must be three finite numbers [T]")
        self.n = n
        self.field = field_table(self.environments[0])
        self.params = np.array([parameter_row(s, e, self.settings, fixed_field_orbital)
                                for s, e in zip(self.systems, self.environments)])
        self._fixed_field = fixed_field_orbital
        # Between runs every row's kind is KIND_GIVEN (0): step() only writes currents.
        self._ctrl = np.zeros((n, L.N_CONTROL))
        self._no_hist = np.zeros((n, 0, L.N_HIST))
        self._n_rec = np.zeros(n, dtype=np.int64)
        self._step_kernel = advance_parallel if n >= PARALLEL_THRESHOLD else advance_serial
        self.field_end = np.array([field_end_seconds(e) for e in self.environments])
        """(N,) seconds after each system's epoch where its field model's span ends."""
        self.reset()

    # ---------------------------------------------------------------- state

    def reset(self, states: np.ndarray | None = None, time: float = 0.0):
        """Back to the initial states (or to given (N, 10) states) at time ``time`` [s]."""
        if states is None:
            states = np.array([initial_state(o, lb) for o, lb in
                               zip(self.orbits, self.librations)])
        states = np.array(states, dtype=float).reshape(self.n, L.N_STATE)
        if not np.all(np.isfinite(states)):
            raise ValueError("states must be finite")
        check_time = float(time)
        if not math.isfinite(check_time) or check_time < 0:
            raise ValueError(f"time = {time!r} must be finite and >= 0 [s]")
        self._states = states
        self._run = _fresh_run(self.n, check_time)
        init_run(self._states, self.params, self._run)
        self._update_field_slack()
        self._diag = None
        s = self.settings
        # The argument tuples of one step, built once: step() is on the env's hot path.
        common = (self._states, self.params, self._ctrl, self._run, self.field.epochs,
                  self.field.g, self.field.h, self.field.nmax, s.step, s.steps_per_period, 1)
        self._step_args = common + (False, 0, self._no_hist, self._n_rec)
        self._step_active_args = common + (True, 0, self._no_hist, self._n_rec)

    def reset_systems(self, indices, orbits=None, librations=None, environments=None):
        """Re-initialise some systems in place, at time 0, optionally with new initial
        orbits, librations and environments (one per index; the field model must stay
        the batch's). The others are untouched."""
        indices = [int(i) for i in np.atleast_1d(indices)]
        for name, seq in (("orbits", orbits), ("librations", librations),
                          ("environments", environments)):
            if seq is not None and len(seq) != len(indices):
                raise ValueError(f"{name} has {len(seq)} entries for {len(indices)} indices")
        for j, i in enumerate(indices):
            if not 0 <= i < self.n:
                raise ValueError(f"system index {i} is outside [0, {self.n - 1}]")
            orbit = orbits[j] if orbits is not None else self.orbits[i]
            lib = librations[j] if librations is not None else self.librations[i]
            env = environments[j] if environments is not None else self.environments[i]
            if env.field_model != self.environments[0].field_model:
                raise ValueError(f"Environment.field_model = {env.field_model!r} must stay "
                                 f"the batch's {self.environments[0].field_model!r}")
            validate_combination(orbit, env, self.settings)
            self.orbits[i], self.librations[i], self.environments[i] = orbit, lib, env
            self.params[i] = parameter_row(self.systems[i], env, self.settings,
                                           self._fixed_field)
            self._states[i] = initial_state(orbit, lib)
            self._run[i] = _fresh_run(1, 0.0)[0]
            init_run(self._states[i:i + 1], self.params[i:i + 1], self._run[i:i + 1])
            self.field_end[i] = field_end_seconds(env)
        self._update_field_slack()
        self._diag = None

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

    def _advance(self, n_periods, stop_when_done, record_every, hist, n_rec):
        kernel = advance_parallel if self.n >= PARALLEL_THRESHOLD else advance_serial
        s = self.settings
        code = kernel(self._states, self.params, self._ctrl, self._run, self.field.epochs,
                      self.field.g, self.field.h, self.field.nmax, s.step,
                      s.steps_per_period, n_periods, stop_when_done, record_every, hist, n_rec)
        self._update_field_slack()
        self._diag = None
        if code:
            self._raise_problem(code)

    def _raise_problem(self, code):
        if code < 0:
            i = -code - 1
            raise ValueError(f"currents[{i}] = {self._ctrl[i, L.C_CURRENT]!r} is not finite; "
                             "valid: any finite current [A]")
        i = code - 1
        t = self._run[i, L.R_TIME]
        raise FloatingPointError(
            f"system {i} went non-finite by t = {t:.1f} s ({t / SECONDS_PER_DAY:.4f} days); "
            f"state {self._states[i].tolist()}")

    def _update_field_slack(self):
        # The least time any system has left inside its field model's span: step() only
        # looks closer when it runs out.
        self._field_slack = float(np.min(self.field_end - self._run[:, L.R_TIME]))

    def _check_field_span(self, t_end, name, active=None):
        """Raise if a system (among the active ones) would run past its field span."""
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

        currents: a number (every system) or a sequence of N. Non-finite currents raise
        ``ValueError`` before anything moves; a state that goes non-finite raises
        ``FloatingPointError`` naming the system and the time. Inactive systems keep
        their state and time.
        """
        try:
            # A number or N of them; NaN/inf are refused by the kernel before it moves.
            self._ctrl[:, L.C_CURRENT] = currents
        except (ValueError, TypeError):
            shape = np.shape(currents)
            raise ValueError(f"currents must be a number or {self.n} numbers, got "
                             f"{currents!r} (shape {shape})") from None
        period = self.settings.control_period
        if self._field_slack < period:
            self._check_field_span(self._run[:, L.R_TIME] + period, "step",
                                   None if active is None else np.asarray(active, dtype=bool))
        if active is None:
            code = self._step_kernel(*self._step_args)
        else:
            mask = np.asarray(active, dtype=bool)
            if mask.shape != (self.n,):
                raise ValueError(f"active must have shape ({self.n},), got {mask.shape}")
            # The kernel skips systems whose status is not 'running' in this mode.
            status = self._run[:, L.R_STATUS].copy()
            self._run[:, L.R_STATUS] = np.where(mask, L.STATUS_RUNNING, L.STATUS_DONE)
            code = self._step_kernel(*self._step_active_args)
            self._run[~mask, L.R_STATUS] = status[~mask]
        if active is None:
            self._field_slack -= period
        else:
            self._update_field_slack()
        self._diag = None
        if code:
            self._raise_problem(code)

    def run_deorbit(self, control, max_days: float = 365.0, record_interval: float = 600.0,
                    progress: bool = True, chunk_days: float = 2.0) -> DeorbitResult:
        """Run every system until it reaches the goal by both definitions, tumbles, or
        ``max_days`` pass, and return the outcome with a decimated history.

        control: either control laws for the compiled loop (one object with
        ``control_row()``, or a sequence of N; the direct strategies of
        ``baselines.direct``), which never leave compiled code; or a Python policy,
        any callable ``policy(simulator) -> currents (N,)`` called at the start of every
        control period (for controllers that need Python, e.g. an optimiser). Systems
        that have finished are no longer advanced. The history is recorded every
        ``record_interval`` seconds (rounded to whole control periods).
        """
        check = float(max_days)
        if not math.isfinite(check) or check <= 0:
            raise ValueError(f"max_days = {max_days!r} must be finite and > 0")
        done = np.flatnonzero(self._run[:, L.R_STATUS] != L.STATUS_RUNNING)
        if done.size:
            raise ValueError(f"system {int(done[0])} has already finished a run (goal, "
                             "tumble or end time); call reset() before run_deorbit()")
        period = self.settings.control_period
        t0 = self._run[:, L.R_TIME].copy()
        self._check_field_span(t0 + max_days * SECONDS_PER_DAY, "max_days")
        record_every = max(1, int(round(record_interval / period)))
        self._run[:, L.R_T_END] = t0 + max_days * SECONDS_PER_DAY
        python_policy = callable(control) and not hasattr(control, "control_row")
        if python_policy:
            self._ctrl[:, L.C_KIND] = L.KIND_GIVEN
            periods_per_chunk = 1
        else:
            controls = _broadcast("control", control, None, self.n)
            for c in controls:
                if not hasattr(c, "control_row"):
                    raise ValueError(f"control {c!r} has neither control_row() nor is it a "
                                     "callable policy(simulator) -> currents")
            self._ctrl[:] = np.array([c.control_row() for c in controls], dtype=float)
            periods_per_chunk = max(1, int(round(chunk_days * SECONDS_PER_DAY / period)))
        n_chunk_rec = periods_per_chunk // record_every + 1
        pieces = [[] for _ in range(self.n)]
        bar = _progress(progress, max_days)
        hist = np.full((self.n, n_chunk_rec, L.N_HIST), np.nan)
        n_rec = np.zeros(self.n, dtype=np.int64)
        period_index = 0
        last_bar = -1.0
        try:
            while np.any(self._run[:, L.R_STATUS] == L.STATUS_RUNNING):
                if python_policy:
                    currents = np.asarray(control(self), dtype=float)
                    if currents.shape not in ((self.n,), ()):
                        raise ValueError(f"the policy returned currents of shape "
                                         f"{currents.shape}; expected ({self.n},)")
                    self._ctrl[:, L.C_CURRENT] = currents
                    record = period_index % record_every == 0
                    self._advance(1, True, 1 if record else 0, hist, n_rec)
                    period_index += 1
                else:
                    self._advance(periods_per_chunk, True, record_every, hist, n_rec)
                for i in range(self.n):
                    if n_rec[i]:
                        pieces[i].append(hist[i, :n_rec[i]].copy())
                days = float(np.max(self._run[:, L.R_TIME] - t0)) / SECONDS_PER_DAY
                if bar is not None and (days - last_bar >= 0.5 or not python_policy):
                    running = self._run[:, L.R_STATUS] == L.STATUS_RUNNING
                    bar.n = days
                    bar.set_postfix(running=f"{int(running.sum())}/{self.n}")
                    bar.refresh()
                    last_bar = days
        finally:
            self._ctrl[:, L.C_KIND] = L.KIND_GIVEN
            if bar is not None:
                bar.close()
        run = self._run
        days = (run[:, L.R_TIME] - t0) / SECONDS_PER_DAY
        history = []
        for i in range(self.n):
            rec = np.concatenate(pieces[i]) if pieces[i] else np.zeros((0, L.N_HIST))
            history.append({
                "time_days": rec[:, L.H_TIME] / SECONDS_PER_DAY,
                "a_osc": rec[:, L.H_A_OSC], "a_mean": rec[:, L.H_A_MEAN],
                "theta": rec[:, L.H_THETA], "phi": rec[:, L.H_PHI],
                "current": rec[:, L.H_CURRENT], "emf": rec[:, L.H_EMF],
            })
        with np.errstate(invalid="ignore"):
            return DeorbitResult(
                days_goal_osculating=(run[:, L.R_T_GOAL_OSC] - t0) / SECONDS_PER_DAY,
                days_goal_mean=(run[:, L.R_T_GOAL_MEAN] - t0) / SECONDS_PER_DAY,
                tumbled=~np.isnan(run[:, L.R_T_TUMBLE]),
                days_tumble=(run[:, L.R_T_TUMBLE] - t0) / SECONDS_PER_DAY,
                max_abs_theta_deg=np.degrees(run[:, L.R_MAX_THETA]),
                max_abs_phi_deg=np.degrees(run[:, L.R_MAX_PHI]),
                on_fraction=run[:, L.R_ON_TIME] / np.maximum(days * SECONDS_PER_DAY, 1e-300),
                days_simulated=days,
                lorentz_work=run[:, L.R_WORK].copy(),
                history=history,
            )

    # ---------------------------------------------------------------- quantities

    def _diagnostics(self) -> np.ndarray:
        if self._diag is None:
            out = np.empty((self.n, L.N_DIAG))
            diagnostics(self._states, self.params, self._run, self.field.epochs, self.field.g,
                        self.field.h, self.field.nmax, out)
            self._diag = out
        return self._diag

    def _d(self, col):
        return self._diagnostics()[:, col].copy()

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
        return self._d(L.D_ALTITUDE)

    @property
    def eccentricity(self) -> np.ndarray:
        return self._d(L.D_ECC)

    @property
    def inclination(self) -> np.ndarray:
        """(N,) [rad]."""
        return self._d(L.D_INC)

    @property
    def raan(self) -> np.ndarray:
        """(N,) [rad] in [0, 2 pi)."""
        return self._d(L.D_RAAN)

    @property
    def argument_of_latitude(self) -> np.ndarray:
        """(N,) u = L - RAAN [rad] in [0, 2 pi)."""
        return self._d(L.D_ARGLAT)

    @property
    def field_orbital(self) -> np.ndarray:
        """(N, 3) geomagnetic field in the orbital frame [T]."""
        return self._diagnostics()[:, L.D_BX:L.D_BZ + 1].copy()

    @property
    def emf(self) -> np.ndarray:
        """(N,) motional EMF per length E_m [V/m]."""
        return self._d(L.D_EMF)

    @property
    def switch_terms(self) -> np.ndarray:
        """(N, 2) b_theta, b_phi [T] of the energy switch."""
        return self._diagnostics()[:, [L.D_B_THETA, L.D_B_PHI]].copy()

    @property
    def current(self) -> np.ndarray:
        """(N,) current of the last control period [A]."""
        return self._run[:, L.R_CURRENT].copy()

    @property
    def lorentz_power(self) -> np.ndarray:
        """(N,) F_L . v_rel [W] at the current state with the last current."""
        return self._d(L.D_LORENTZ_POWER)

    @property
    def density(self) -> np.ndarray:
        """(N,) NRLMSISE-00 density at the centre of mass [kg/m^3]."""
        return self._d(L.D_DENSITY)

    @property
    def orbit_rate(self) -> np.ndarray:
        """(N,) omega_O [rad/s]."""
        return self._d(L.D_OMEGA_ORBIT)

    @property
    def relative_speed(self) -> np.ndarray:
        """(N,) |v_rel| [m/s]."""
        return self._d(L.D_VREL)

    @property
    def libration(self) -> np.ndarray:
        """(N, 4) theta, phi [rad], theta_dot, phi_dot [rad/s]."""
        return self._states[:, 6:10].copy()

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


def _fresh_run(n, time):
    run = np.full((n, L.N_RUN), np.nan)
    for col in (L.R_STATUS, L.R_MAX_THETA, L.R_MAX_PHI, L.R_ON_TIME, L.R_REV_SUM,
                L.R_REV_TIME, L.R_CURRENT, L.R_WORK):
        run[:, col] = 0.0
    run[:, L.R_TIME] = time
    run[:, L.R_T_END] = np.inf
    return run


def field_end_seconds(environment: Environment) -> float:
    """Seconds from the epoch to the end of the field model's span (inf for the dipole)."""
    if environment.field_model == "dipole":
        return math.inf
    end_year = load_igrf(environment.field_model).span[1]
    end = np.datetime64(f"{int(round(end_year))}-01-01T00:00:00", "us")
    return float((end - environment.epoch_datetime64).astype(np.int64)) * 1e-6


def _progress(enabled, total_days):
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=float(total_days), unit="day", file=sys.stderr,
                bar_format="{l_bar}{bar}| {n:.1f}/{total:.0f} days [{elapsed}{postfix}]")
