"""Named start distributions and the draws of a campaign's starts.

Start k of a campaign with seed s is drawn from its own generator,
``numpy.random.default_rng([s, k])``, with the env's own draw (``draw_episode``): the same
start for every policy (common random numbers), whatever the chunking, and the same
draws at every inclination but the inclination itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from edt_gym.constants import MU_EARTH, SECONDS_PER_DAY
from edt_gym.envs.config_v1 import EnvConfigV1

START_DISTRIBUTIONS = {
    "paper": {},
    "random": {"libration_deg": 10.0, "libration_rate": 0.2,
               "arg_latitude_deg": (0.0, 360.0), "greenwich_angle_deg": (0.0, 360.0),
               "epoch_offset_days": (0.0, 100.0), "f107": (70.0, 150.0)},
}
"""'paper': the paper's start (at rest on the local vertical, u = 0, epoch 2024-01-01,
F10.7 = 70, Ap = 5). 'random': angles uniform in +-10 deg and rates in +-0.2 (times the
orbital rate), argument of latitude and Earth rotation phase uniform over 360 deg, epoch
2024-01-01 plus 0-100 days, F10.7 = F10.7a uniform in 70-150 sfu, Ap 5."""


SYSTEM_FIELDS = ("main_mass", "sub_mass", "tether_length", "tether_linear_density",
                 "tether_diameter", "max_current")


@dataclass(frozen=True)
class Case:
    """What the policies fly besides the start: the inclination, the tether system (the
    paper's where empty) and other EDTDeorbit-v1 arguments (the design: initial_altitude,
    goal_drop, eccentricity, arg_perigee_deg, epoch, field_model, f107, ap ...), numbers
    only: the start distribution draws the rest."""

    inclination_deg: float
    system: dict = field(default_factory=dict)
    """TetherSystem arguments among SYSTEM_FIELDS."""
    env: dict = field(default_factory=dict)
    name: str = ""

    def __post_init__(self):
        bad = set(self.system) - set(SYSTEM_FIELDS)
        if bad:
            raise ValueError(f"case system {sorted(bad)}: valid keys {list(SYSTEM_FIELDS)}")

    @property
    def label(self) -> str:
        return self.name or f"{self.inclination_deg:g} deg"

    @property
    def max_current(self) -> float:
        """[A] the case's I_max."""
        return float(self.system.get("max_current", 0.1))

    def as_dict(self) -> dict:
        return {"inclination_deg": self.inclination_deg, "system": dict(self.system),
                "env": dict(self.env), "name": self.label}

    @classmethod
    def from_dict(cls, d: dict) -> Case:
        return cls(float(d["inclination_deg"]), dict(d.get("system") or {}),
                   dict(d.get("env") or {}), d.get("name", ""))


@dataclass(frozen=True)
class Start:
    """One drawn start: its index, the simulator's parameter objects and the numbers."""

    index: int
    system: object
    orbit: object
    libration: object
    environment: object
    goal_altitude: float
    drop: float
    values: dict


def check_distribution(name: str) -> dict:
    """The env arguments of a named start distribution, or ValueError."""
    if name not in START_DISTRIBUTIONS:
        raise ValueError(f"start distribution {name!r}; valid: "
                         f"{', '.join(START_DISTRIBUTIONS)}")
    return START_DISTRIBUTIONS[name]


def case_config(distribution: str, case: Case) -> EnvConfigV1:
    """The env configuration a case's starts are drawn from (the case's own values over
    the distribution's)."""
    return EnvConfigV1(**{**check_distribution(distribution), **case.system, **case.env,
                          "inclination_deg": case.inclination_deg})


def draw_starts(distribution: str, seed: int, indices, case: Case) -> list[Start]:
    """The starts with these indices of (distribution, seed) for the case (EDTDeorbit-v1's
    draw: with the paper's design, exactly v0's)."""
    config = case_config(distribution, case)
    epoch0 = np.datetime64(config.epoch, "us")
    starts = []
    for k in indices:
        d = config.draw(np.random.default_rng([int(seed), int(k)]))
        n = math.sqrt(MU_EARTH / d.orbit.a ** 3)
        offset = float((d.environment.epoch_datetime64 - epoch0).astype(np.int64)) * 1e-6 / \
            SECONDS_PER_DAY
        values = {"pitch0_deg": d.libration.pitch_deg, "roll0_deg": d.libration.roll_deg,
                  "pitch_rate0": d.libration.pitch_rate / n,
                  "roll_rate0": d.libration.roll_rate / n,
                  "arg_latitude0_deg": d.orbit.true_anomaly_deg + d.orbit.arg_perigee_deg,
                  "greenwich_angle0_deg": d.environment.greenwich_angle_deg,
                  "epoch_offset_days": offset, "f107": d.environment.f107,
                  "ap": d.environment.ap}
        starts.append(Start(int(k), d.system, d.orbit, d.libration, d.environment,
                            d.goal_altitude, d.drop, values))
    return starts


def simulator_of(starts: list[Start], settings=None):
    """One batched ``Simulator`` of the starts, in their order (each its own system, orbit,
    libration, environment and goal)."""
    from edt_gym.simulator import Simulator

    return Simulator(system=[s.system for s in starts], orbit=[s.orbit for s in starts],
                     libration=[s.libration for s in starts],
                     environment=[s.environment for s in starts], settings=settings,
                     goal_altitude=[s.goal_altitude for s in starts])
