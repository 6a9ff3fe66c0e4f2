"""What the single and the vector environment share: configuration, episode draws, and
a batch of episodes over one ``Simulator`` (one compiled call per step for all of them).

The environments are thin adapters over this; this in turn is a thin adapter over the
simulator: it turns simulator states into observations and rewards, and knows nothing
of Gymnasium.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from edt_gym.constants import DIPOLE_MOMENT_PAPER, MU_EARTH, R_EARTH, SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.outputs import (
    N_AUX,
    X_A_MEAN,
    X_A_OSC,
    X_ALTITUDE,
    X_EMF,
    env_outputs,
    env_outputs_parallel,
    step_terms,
)
from edt_gym.observation import N_OBS
from edt_gym.params import (
    ATMOSPHERE_MODELS,
    FIELD_MODELS,
    Environment,
    InitialLibration,
    InitialOrbit,
    Settings,
    TetherSystem,
    check_choice,
    check_range,
)
from edt_gym.performance import DEFAULT_DEORBIT_WEIGHT
from edt_gym.simulator import PARALLEL_THRESHOLD, Simulator, field_end_seconds

STEPS_PER_DAY = 1440  # at the default 60 s control period
FULL_DEORBIT_DAYS = 365.0


def _pair(name, value, low, high):
    """A number or a (low, high) range inside [low, high]."""
    if isinstance(value, (tuple, list, np.ndarray)):
        if len(value) != 2:
            raise ValueError(f"{name} = {value!r} must be a number or a (low, high) pair")
        lo = check_range(f"{name}[0]", value[0], low, high)
        hi = check_range(f"{name}[1]", value[1], low, high)
        if lo > hi:
            raise ValueError(f"{name} = {value!r}: low must not exceed high")
        return (lo, hi)
    x = check_range(name, value, low, high)
    return (x, x)


@dataclass(frozen=True)
class EnvConfig:
    """Every tunable of EDTDeorbit-v0 (the constructor's keyword arguments)."""

    max_current: float = 0.1
    """[A] I_max: the action a in [-1, 1] is the current a * I_max."""
    max_episode_steps: int = 3 * STEPS_PER_DAY
    """Truncation after this many 60 s steps (3 days: training); full_deorbit overrides."""
    full_deorbit: bool = False
    """Episodes run to the goal or a tumble (truncated at 365 days): for evaluation."""
    deorbit_weight: float = DEFAULT_DEORBIT_WEIGHT
    """w_E of f_F (MODEL.md section 9)."""
    tumble_penalty: float = 100.0
    """Subtracted from the reward of the step on which the tether tumbles."""
    initial_altitude: float = 500.0e3
    """[m] initial semi-major axis minus R_E (the goal is R_E + 450 km)."""
    inclination_deg: float | tuple = 44.0
    """[deg] initial inclination, or a (low, high) range drawn uniformly per episode."""
    libration_deg: float | tuple = 0.0
    """[deg] initial |theta|, |phi| bound: each drawn uniformly in [-x, x] (0: the paper's)."""
    libration_rate: float | tuple = 0.0
    """[-] initial |theta'|, |phi'| bound (rates over the orbital rate), drawn in [-x, x]."""
    arg_latitude_deg: float | tuple = 0.0
    """[deg] initial argument of latitude, or a (low, high) range."""
    greenwich_angle_deg: float | tuple = 0.0
    """[deg] Earth rotation phase theta_g0, or a (low, high) range."""
    epoch_offset_days: float | tuple = 0.0
    """[days] shift of the epoch from Environment's, or a (low, high) range."""
    f107: float | tuple = 70.0
    """[sfu] F10.7 = F10.7a, or a (low, high) range."""
    ap: float | tuple = 5.0
    """[-] daily Ap, or a (low, high) range."""
    field_model: str = "igrf13"
    atmosphere: str = "nrlmsise00"
    epoch: str = "2024-01-01T00:00:00"

    def __post_init__(self):
        check_range("max_current", self.max_current, 0.0, 10.0, low_open=True)
        if not isinstance(self.max_episode_steps, (int, np.integer)) or self.max_episode_steps < 1:
            raise ValueError(f"max_episode_steps = {self.max_episode_steps!r} must be an "
                             "integer >= 1")
        if not isinstance(self.full_deorbit, (bool, np.bool_)):
            raise ValueError(f"full_deorbit = {self.full_deorbit!r} must be True or False")
        check_range("deorbit_weight", self.deorbit_weight, 0.0, 1e3)
        check_range("tumble_penalty", self.tumble_penalty, 0.0, 1e9)
        check_range("initial_altitude", self.initial_altitude, 450.0e3, 2000.0e3,
                    low_open=True)
        check_choice("field_model", self.field_model, FIELD_MODELS)
        check_choice("atmosphere", self.atmosphere, ATMOSPHERE_MODELS)
        Environment(epoch=self.epoch)  # validates the epoch's format
        for name, lo, hi in (("inclination_deg", 0.0, 180.0), ("libration_deg", 0.0, 80.0),
                             ("libration_rate", 0.0, 5.0), ("arg_latitude_deg", -360.0, 360.0),
                             ("greenwich_angle_deg", -360.0, 360.0),
                             ("epoch_offset_days", 0.0, 3650.0), ("f107", 60.0, 300.0),
                             ("ap", 0.0, 300.0)):
            object.__setattr__(self, name, _pair(name, getattr(self, name), lo, hi))

    @property
    def steps_limit(self) -> int:
        return int(FULL_DEORBIT_DAYS * STEPS_PER_DAY) if self.full_deorbit else \
            int(self.max_episode_steps)

    def with_options(self, options: dict | None) -> EnvConfig:
        """reset(options=...): any of the range fields, for this episode only."""
        if not options:
            return self
        allowed = {"inclination_deg", "libration_deg", "libration_rate", "arg_latitude_deg",
                   "greenwich_angle_deg", "epoch_offset_days", "f107", "ap"}
        unknown = set(options) - allowed
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: "
                             f"{sorted(allowed)}")
        from dataclasses import replace

        return replace(self, **options)


CONFIG_FIELDS = tuple(f.name for f in fields(EnvConfig))


def draw_episode(config: EnvConfig, rng: np.random.Generator):
    """The initial orbit, libration and environment of one episode."""

    def u(pair):
        lo, hi = pair
        return float(lo) + 0.0 if lo == hi else float(rng.uniform(lo, hi))

    lib = config.libration_deg[1]
    rate = config.libration_rate[1]
    n = math.sqrt(MU_EARTH / (R_EARTH + config.initial_altitude) ** 3)
    libration = InitialLibration(
        pitch_deg=u((-lib, lib)), roll_deg=u((-lib, lib)),
        pitch_rate=u((-rate, rate)) * n, roll_rate=u((-rate, rate)) * n)
    orbit = InitialOrbit(altitude=config.initial_altitude,
                         inclination_deg=u(config.inclination_deg),
                         true_anomaly_deg=u(config.arg_latitude_deg))
    offset = u(config.epoch_offset_days)
    epoch = np.datetime64(config.epoch, "us") + np.timedelta64(
        int(round(offset * SECONDS_PER_DAY * 1e6)), "us")
    f107 = u(config.f107)
    environment = Environment(epoch=str(epoch), field_model=config.field_model,
                              atmosphere=config.atmosphere, f107=f107, f107a=f107,
                              ap=u(config.ap), greenwich_angle_deg=u(config.greenwich_angle_deg))
    return orbit, libration, environment


class EpisodeBatch:
    """N episodes of EDTDeorbit over one Simulator."""

    def __init__(self, config: EnvConfig, n: int):
        self.config = config
        self.n = n
        rng = np.random.default_rng(0)
        draws = [draw_episode(config, rng) for _ in range(n)]
        self.sim = Simulator(system=TetherSystem(), orbit=[d[0] for d in draws],
                             libration=[d[1] for d in draws],
                             environment=[d[2] for d in draws], settings=Settings())
        self.period = self.sim.settings.control_period
        self.obs = np.zeros((n, N_OBS), dtype=np.float32)
        self.aux = np.zeros((n, N_AUX))
        self._before = np.zeros((n, N_AUX))
        self._lib = np.zeros(n)
        self._dep = np.zeros(n)
        self._flags = np.zeros((n, 3), dtype=np.bool_)
        self._all_active = np.ones(n, dtype=np.bool_)
        self.steps = np.zeros(n, dtype=np.int64)
        self.a0 = np.zeros(n)
        self.limits = np.full(n, config.steps_limit, dtype=np.int64)
        self.goal_a = R_EARTH + self.sim.settings.goal_altitude
        self._refresh()
        self.a0[:] = self.aux[:, X_A_OSC]

    def _refresh(self):
        s = self.sim
        kernel = env_outputs_parallel if self.n >= PARALLEL_THRESHOLD else env_outputs
        kernel(s._states, s.params, s._run, s.field.epochs, s.field.g, s.field.h, s.field.nmax,
               self.config.max_current, DIPOLE_MOMENT_PAPER, self.obs, self.aux)

    def reset(self, indices, rngs, options=None):
        """New episodes for the given systems, drawn from their generators."""
        config = self.config.with_options(options)
        draws = [draw_episode(config, rngs[j]) for j in range(len(indices))]
        self.sim.reset_systems(indices, [d[0] for d in draws], [d[1] for d in draws],
                               [d[2] for d in draws])
        self._refresh()
        for j, i in enumerate(indices):
            self.steps[i] = 0
            self.a0[i] = self.aux[i, X_A_OSC]
            # An episode that would outlast the field model's span (a late epoch offset
            # with full_deorbit) is truncated at the span's end rather than fail there.
            end = field_end_seconds(draws[j][2])
            span_steps = int(end // self.period) if math.isfinite(end) else config.steps_limit
            self.limits[i] = min(config.steps_limit, span_steps)

    def step(self, currents, active=None):
        """Advance the active systems (all if None) with currents (N,) [A]; returns
        (libration term, deorbit term, tumbled, goal, step limit) arrays, the last three
        boolean. The arrays are reused by the next call."""
        self._before, self.aux = self.aux, self._before
        self.sim.step(currents, active)
        self._refresh()
        step_terms(self._before, self.aux, currents,
                   self._all_active if active is None else active, self.config.max_current,
                   self.config.deorbit_weight, self.period, self.sim._run, self.steps,
                   self.limits, self.goal_a, self._lib, self._dep, self._flags)
        f = self._flags
        return self._lib, self._dep, f[:, 0], f[:, 1], f[:, 2]

    def info(self, i, lib, dep, penalty) -> dict:
        x = self.aux[i]
        span = self.a0[i] - self.goal_a
        return {
            "libration": float(lib), "deorbit_work": float(dep), "tumble_penalty": float(penalty),
            "semi_major_axis": float(x[X_A_OSC]), "mean_semi_major_axis": float(x[X_A_MEAN]),
            "altitude": float(x[X_ALTITUDE]), "current": float(self.sim._run[i, L.R_CURRENT]),
            "emf": float(x[X_EMF]),
            "time_days": float(self.sim._run[i, L.R_TIME]) / SECONDS_PER_DAY,
            "deorbit_progress": float((self.a0[i] - x[X_A_OSC]) / span),
            "theta": float(self.sim._states[i, L.S_THETA]),
            "phi": float(self.sim._states[i, L.S_PHI]),
        }
