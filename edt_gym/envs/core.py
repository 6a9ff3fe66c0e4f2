"""What the single, the vector and the SB3 environment share: the configuration, the
episode draws, and ``EpisodeBatch``, N episodes over one ``Simulator`` that builds the
observations, rewards, end flags and info of every step in one compiled call. The three
front-ends only reshape its arrays.

This is a thin adapter over the simulator's public API (reset_systems, step, readout,
snapshot/restore); it knows nothing of Gymnasium.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import ClassVar

import numpy as np

from edt_gym.actions import action_currents, energy_switch
from edt_gym.constants import MU_EARTH, R_EARTH, SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.igrf import decimal_year, load_igrf
from edt_gym.envs.reward import (
    GOAL_COLUMNS,
    GOALS,
    INFO_KEYS,
    N_INFO,
    REWARDS,
    step_outputs,
)
from edt_gym.observation import HIGH, LOW, N_OBS, observe_features
from edt_gym.packing import field_end_seconds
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
    parse_epoch,
)
from edt_gym.performance import DEFAULT_DEORBIT_WEIGHT
from edt_gym.simulator import Simulator

STEPS_PER_DAY = 1440  # at the default 60 s control period
TRAINING_HORIZON = 3 * STEPS_PER_DAY
"""EDTDeorbit-v0's registered max_episode_steps (3 days)."""
FULL_DEORBIT_HORIZON = 365 * STEPS_PER_DAY
"""EDTDeorbitFull-v0's (365 days; whole deorbits take 110-230 days)."""

GOAL_ALTITUDE = 450.0e3
"""[m] v0's goal: the semi-major axis down to R_E + 450 km."""


@dataclass(frozen=True)
class EpisodeDraw:
    """What an episode starts from."""

    system: TetherSystem
    orbit: InitialOrbit
    libration: InitialLibration
    environment: Environment
    goal_altitude: float
    """[m] the goal: the semi-major axis down to R_E + goal_altitude."""
    drop: float | None = None
    """[m] the drop from the nominal start to the goal (v1's observation scale)."""
    switch_chi: float = 0.0
    """[rad] the energy switch's limit on the agent's current this episode (0: none)."""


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
    """Every tunable of EDTDeorbit-v0 (the constructor's keyword arguments; the manual is
    ``EDTDeorbitEnv``'s docstring)."""

    max_current: float = 0.1
    """[A] I_max: the action a in [-1, 1] is the current a * I_max."""
    deorbit_weight: float = DEFAULT_DEORBIT_WEIGHT
    """w_E of f_F (MODEL.md section 9)."""
    reward: str = "paper"
    """'paper' (minus the integral of f_F) or 'hinge' (deorbit work and a hinge on the
    libration beyond hinge_limit_deg)."""
    hinge_limit_deg: float = 45.0
    """[deg] the hinge reward's libration limit."""
    hinge_weight: float = 20.0
    """The hinge reward's weight on the integral of the squared excess [1/rad^2]."""
    tumble_penalty: float = 100.0
    """Subtracted from the reward of the step on which the tether tumbles."""
    goal: str = "osculating"
    """Which deorbit definition terminates: 'osculating' (the paper's: the osculating a at
    R_E + 450 km) or 'mean' (the revolution-mean a there, 15-40 days later)."""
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
    """[days] shift of the epoch from ``epoch``, or a (low, high) range."""
    f107: float | tuple = 70.0
    """[sfu] F10.7 = F10.7a, or a (low, high) range."""
    ap: float | tuple = 5.0
    """[-] daily Ap, or a (low, high) range."""
    field_model: str = "igrf13"
    """'igrf13', 'igrf14' or 'dipole'."""
    atmosphere: str = "nrlmsise00"
    """'nrlmsise00' or 'none'."""
    epoch: str = "2024-01-01T00:00:00"
    """[UTC] the epoch before the offset."""

    # The arguments that are numbers, with their valid range (low, high, low open), and
    # those that may be (low, high) ranges drawn per episode (also reset options).
    NUMBERS: ClassVar[dict] = {
        "max_current": (0.0, 100.0, True), "deorbit_weight": (0.0, 1e3, False),
        "hinge_weight": (0.0, 1e6, False), "tumble_penalty": (0.0, 1e9, False),
        "initial_altitude": (450.0e3, 2000.0e3, True)}
    PAIRS: ClassVar[dict] = {
        "inclination_deg": (0.0, InitialOrbit.MAX_INCLINATION_DEG),
        "libration_deg": (0.0, 80.0), "libration_rate": (0.0, 5.0),
        "arg_latitude_deg": (-360.0, 360.0), "greenwich_angle_deg": (-360.0, 360.0),
        "epoch_offset_days": (0.0, 3650.0), "f107": (60.0, 300.0), "ap": (0.0, 300.0)}

    def __post_init__(self):
        for name, (low, high, low_open) in self.NUMBERS.items():
            object.__setattr__(self, name, check_range(name, getattr(self, name), low, high,
                                                       low_open=low_open))
        object.__setattr__(self, "hinge_limit_deg", check_range(
            "hinge_limit_deg", self.hinge_limit_deg, 0.0, 85.0, low_open=True, high_open=True))
        check_choice("reward", self.reward, REWARDS)
        check_choice("goal", self.goal, GOALS)
        check_choice("field_model", self.field_model, FIELD_MODELS)
        check_choice("atmosphere", self.atmosphere, ATMOSPHERE_MODELS)
        object.__setattr__(self, "epoch", parse_epoch("epoch", self.epoch))
        for name, (lo, hi) in self.PAIRS.items():
            object.__setattr__(self, name, _pair(name, getattr(self, name), lo, hi))
        self._check_epochs()

    @property
    def n_obs(self) -> int:
        """The observation's length."""
        return N_OBS

    @property
    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) of the observation space."""
        return LOW, HIGH

    @property
    def energy_floor(self) -> float:
        """The libration energy below which the energy term charges nothing (none in v0)."""
        return 0.0

    @property
    def switch_energy_cap(self) -> float:
        """The libration energy at which the switch withholds every pumping current (0:
        no cap; v0 has no switch)."""
        return 0.0

    def episode_energy_cap(self, draw: EpisodeDraw) -> float:
        """This episode's switch energy cap (h; 0: none, as in v0)."""
        return self.switch_energy_cap

    def deorbit_scale(self, draw: EpisodeDraw) -> float:
        """The factor on the reward's deorbit term for this episode (1 in v0)."""
        return 1.0

    def episode_tumble_penalty(self, draw: EpisodeDraw) -> float:
        """The tumble penalty of this episode (v0: ``tumble_penalty``)."""
        return self.tumble_penalty

    def episode_energy_weight(self, draw: EpisodeDraw) -> float:
        """The weight of this episode's libration-energy term (none in v0)."""
        return 0.0

    @property
    def action_frame(self) -> str:
        """How an action becomes a current (``edt_gym.actions``; v0: 'current')."""
        return "current"

    def _check_epochs(self):
        """Every drawn epoch must lie inside the field model's span (episodes are
        truncated where they reach its end)."""
        if not self.field_model.startswith("igrf"):
            return
        lo, hi = load_igrf(self.field_model).span
        first = decimal_year(np.datetime64(self.epoch, "us"))
        last = decimal_year(self._epoch_at(self.epoch_offset_days[1]))
        if not lo <= first or not last < hi:
            raise ValueError(
                f"epoch = {self.epoch!r} with epoch_offset_days up to "
                f"{self.epoch_offset_days[1]:g} reaches year {last:.3f}, outside the span of "
                f"{self.field_model} [{lo}, {hi}); valid: epochs (plus offsets) before "
                f"{int(hi)}-01-01")

    def _epoch_at(self, offset_days):
        return np.datetime64(self.epoch, "us") + np.timedelta64(
            int(round(offset_days * SECONDS_PER_DAY * 1e6)), "us")

    def with_options(self, options: dict | None) -> EnvConfig:
        """reset(options=...): any of the range fields, for this episode only. A vector
        env's ``reset_mask`` (which Gymnasium's SyncVectorEnv passes on to every env) is
        the vector env's business and is not an episode option."""
        options = {k: v for k, v in (options or {}).items() if k != "reset_mask"}
        if not options:
            return self
        unknown = set(options) - set(self.PAIRS)
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: "
                             f"{sorted(self.PAIRS)}")
        return replace(self, **options)

    def system(self) -> TetherSystem:
        return TetherSystem(max_current=self.max_current)

    def settings(self) -> Settings:
        return Settings(deorbit_weight=self.deorbit_weight,
                        hinge_limit_deg=self.hinge_limit_deg)

    def draw(self, rng: np.random.Generator) -> EpisodeDraw:
        """One episode's start: the paper's system, the drawn orbit, libration and
        environment, the goal at 450 km."""
        orbit, libration, environment = draw_episode(self, rng)
        return EpisodeDraw(self.system(), orbit, libration, environment, GOAL_ALTITUDE)

    def static_features(self, draws) -> np.ndarray | None:
        """The per-episode observation entries (none in v0)."""
        return None


CONFIG_FIELDS = tuple(f.name for f in fields(EnvConfig))


def uniform(pair, rng: np.random.Generator) -> float:
    """A draw from a (low, high) range (the number itself when low == high, drawing
    nothing)."""
    lo, hi = pair
    return float(lo) + 0.0 if lo == hi else float(rng.uniform(lo, hi))


def loguniform(pair, rng: np.random.Generator) -> float:
    """A draw uniform in the logarithm of a positive (low, high) range, from the same single
    generator draw as ``uniform`` (the number itself when low == high, drawing nothing)."""
    lo, hi = pair
    return float(lo) + 0.0 if lo == hi else \
        float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def draw_libration(config: EnvConfig, rng: np.random.Generator, altitude: float):
    """The initial libration: angles and rates (over the circular orbital rate at the
    altitude) uniform within their bounds."""
    lib = config.libration_deg[1]
    rate = config.libration_rate[1]
    n = math.sqrt(MU_EARTH / (R_EARTH + altitude) ** 3)
    return InitialLibration(
        pitch_deg=uniform((-lib, lib), rng), roll_deg=uniform((-lib, lib), rng),
        pitch_rate=uniform((-rate, rate), rng) * n, roll_rate=uniform((-rate, rate), rng) * n)


def draw_environment(config: EnvConfig, rng: np.random.Generator) -> Environment:
    """The epoch (with its offset), solar activity and Earth rotation phase."""
    epoch = config._epoch_at(uniform(config.epoch_offset_days, rng))
    f107 = uniform(config.f107, rng)
    return Environment(epoch=str(epoch), field_model=config.field_model,
                       atmosphere=config.atmosphere, f107=f107, f107a=f107,
                       ap=uniform(config.ap, rng),
                       greenwich_angle_deg=uniform(config.greenwich_angle_deg, rng))


def draw_episode(config: EnvConfig, rng: np.random.Generator):
    """The initial orbit, libration and environment of one v0 episode."""
    libration = draw_libration(config, rng, config.initial_altitude)
    orbit = InitialOrbit(altitude=config.initial_altitude,
                         inclination_deg=uniform(config.inclination_deg, rng),
                         true_anomaly_deg=uniform(config.arg_latitude_deg, rng))
    return orbit, libration, draw_environment(config, rng)


@dataclass(frozen=True)
class StepArrays:
    """One step of N episodes (arrays reused by the next step: copy what you keep)."""

    obs: np.ndarray
    """(N, N_OBS) float32."""
    rewards: np.ndarray
    """(N,) float64."""
    terminated: np.ndarray
    """(N,) bool."""
    truncated: np.ndarray
    """(N,) bool."""
    info: np.ndarray
    """(N, N_INFO) float64, columns INFO_KEYS."""


class EpisodeBatch:
    """N episodes of EDTDeorbit over one Simulator.

    max_episode_steps: truncation after this many steps (None: only where an episode
    would pass the field model's span; the single env leaves the horizon to Gymnasium's
    TimeLimit).
    """

    def __init__(self, config: EnvConfig, n: int, max_episode_steps: int | None = None):
        self.config = config
        self.n = n
        self.max_episode_steps = max_episode_steps
        rng = np.random.default_rng(0)
        draws = [config.draw(rng) for _ in range(n)]
        self.sim = Simulator(system=[d.system for d in draws], orbit=[d.orbit for d in draws],
                             libration=[d.libration for d in draws],
                             environment=[d.environment for d in draws],
                             settings=config.settings(),
                             goal_altitude=[d.goal_altitude for d in draws])
        self.period = self.sim.settings.control_period
        self._before = np.zeros((n, L.N_OUT))
        self._after = np.zeros((n, L.N_OUT))
        self._none_active = np.zeros(n, dtype=np.bool_)
        self._all_active = np.ones(n, dtype=np.bool_)
        self.steps = np.zeros(n, dtype=np.int64)
        self.a0 = np.zeros(n)
        self.limits = np.zeros(n, dtype=np.int64)
        self.switch_chis = np.zeros(n)
        """(N,) each episode's energy-switch limit [rad] (0: none)."""
        self.energy_caps = np.zeros(n)
        """(N,) each episode's switch energy cap (h; 0: none; ``episode_energy_cap``)."""
        self.deorbit_scales = np.ones(n)
        """(N,) each episode's factor on the reward's deorbit term (``deorbit_scale``)."""
        self.tumble_penalties = np.zeros(n)
        """(N,) each episode's tumble penalty (``episode_tumble_penalty``)."""
        self.energy_weights = np.zeros(n)
        """(N,) each episode's libration-energy weight (``episode_energy_weight``)."""
        self._hinge = config.reward == "hinge"
        self._goal_col = GOAL_COLUMNS[config.goal]
        self.out = StepArrays(np.zeros((n, config.n_obs), dtype=np.float32), np.zeros(n),
                              np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.bool_),
                              np.zeros((n, N_INFO)))
        self.max_currents = self.sim.max_current
        """(N,) each episode's I_max [A]: actions are currents over it."""
        self._static = None
        self._refresh(list(range(n)), draws)

    def _outputs(self, active):
        c = self.config
        o = self.out
        step_outputs(self._before, self._after, active, self._hinge, c.hinge_weight,
                     self.tumble_penalties, self.energy_weights, c.energy_floor, self._goal_col,
                     self.a0, self.deorbit_scales, self.steps, self.limits, o.obs,
                     o.rewards, o.terminated,
                     o.truncated, o.info)
        if self._static is not None:
            observe_features(self._after, self._static, o.obs)
        if not np.all(np.isfinite(o.rewards)):
            i = int(np.flatnonzero(~np.isfinite(o.rewards))[0])
            raise FloatingPointError(f"the reward of episode {i} went non-finite at step "
                                     f"{int(self.steps[i])}")
        return o

    def _refresh(self, indices, draws):
        self.sim.readout(out=self._after)
        static = self.config.static_features(draws)
        if static is not None:
            if self._static is None:
                self._static = np.zeros((self.n, static.shape[1]))
            self._static[indices] = static
        for i, d in zip(indices, draws):
            self.steps[i] = 0
            self.a0[i] = self._after[i, L.O_A_OSC]
            self.max_currents[i] = d.system.max_current
            self.switch_chis[i] = d.switch_chi
            self.energy_caps[i] = self.config.episode_energy_cap(d)
            self.deorbit_scales[i] = self.config.deorbit_scale(d)
            self.tumble_penalties[i] = self.config.episode_tumble_penalty(d)
            self.energy_weights[i] = self.config.episode_energy_weight(d)
            # An episode that would outlast the field model's span (a late epoch offset
            # over a whole deorbit) is truncated at the span's end rather than fail there.
            end = field_end_seconds(d.environment)
            limit = int(end // self.period) if math.isfinite(end) else np.iinfo(np.int64).max
            if self.max_episode_steps is not None:
                limit = min(limit, int(self.max_episode_steps))
            self.limits[i] = limit
        self._outputs(self._none_active)

    def reset(self, indices, rngs, options=None) -> StepArrays:
        """New episodes for the given systems, drawn from their generators. A bad draw
        or option raises before anything changes."""
        config = self.config.with_options(options)
        draws = [config.draw(rngs[j]) for j in range(len(indices))]
        self.sim.reset_systems(indices, [d.orbit for d in draws], [d.libration for d in draws],
                               [d.environment for d in draws], [d.system for d in draws],
                               [d.goal_altitude for d in draws])
        self._refresh(indices, draws)
        return self.out

    def step_actions(self, actions, active=None) -> StepArrays:
        """Advance the active systems with actions (N,) in [-1, 1] (currents over each
        episode's I_max, in the configuration's action frame: ``edt_gym.actions``),
        behind the configuration's energy switch if it has one."""
        currents = action_currents(actions, self.max_currents, self._after[:, L.O_EMF],
                                   self.config.action_frame, self.out.obs)
        if self.switch_chis.any():
            # Decided on the observation the policy saw, as the campaigns' shield does.
            currents = np.where(energy_switch(currents, self.out.obs, self.switch_chis,
                                              self.energy_caps),
                                currents, 0.0)
        return self.step(currents, active)

    def step(self, currents, active=None) -> StepArrays:
        """Advance the active systems (all if None) with currents (N,) [A]."""
        self._before, self._after = self._after, self._before
        self.sim.step(currents, active)
        self.sim.readout(out=self._after)
        return self._outputs(self._all_active if active is None else active)

    def info(self, i: int) -> dict:
        """The info dict of episode i (from the last step or reset)."""
        return dict(zip(INFO_KEYS, self.out.info[i].tolist()))

    def infos(self) -> list[dict]:
        """The info dicts of all episodes."""
        return [dict(zip(INFO_KEYS, row)) for row in self.out.info.tolist()]

    def info_arrays(self) -> dict:
        """Gymnasium's vector info: each key an (N,) array, with its '_key' mask."""
        mask = np.ones(self.n, dtype=bool)
        infos = {}
        for j, key in enumerate(INFO_KEYS):
            infos[key] = self.out.info[:, j].copy()
            infos["_" + key] = mask
        return infos

    # Pickling and branching: the whole batch state through the Simulator's snapshot.
    def snapshot(self) -> dict:
        return {"sim": self.sim.snapshot(), "before": self._before.copy(),
                "after": self._after.copy(), "steps": self.steps.copy(), "a0": self.a0.copy(),
                "limits": self.limits.copy(), "max_currents": self.max_currents.copy(),
                "switch_chis": self.switch_chis.copy(), "energy_caps": self.energy_caps.copy(),
                "deorbit_scales": self.deorbit_scales.copy(),
                "tumble_penalties": self.tumble_penalties.copy(),
                "energy_weights": self.energy_weights.copy(),
                "static": None if self._static is None else self._static.copy()}

    def restore(self, state: dict):
        self.sim.restore(state["sim"])
        self._before[:] = state["before"]
        self._after[:] = state["after"]
        self.steps[:] = state["steps"]
        self.a0[:] = state["a0"]
        self.limits[:] = state["limits"]
        self.max_currents[:] = state["max_currents"]
        self.switch_chis[:] = state["switch_chis"]
        self.energy_caps[:] = state["energy_caps"]
        self.deorbit_scales[:] = state["deorbit_scales"]
        self.tumble_penalties[:] = state["tumble_penalties"]
        self.energy_weights[:] = state["energy_weights"]
        self._static = None if state["static"] is None else state["static"].copy()
        self._outputs(self._none_active)
