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

from edt_gym.constants import MU_EARTH, R_EARTH, SECONDS_PER_DAY
from edt_gym.envs.core import EnvConfig, draw_episode
from edt_gym.params import TetherSystem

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


@dataclass(frozen=True)
class Case:
    """What the policies fly besides the start: the inclination, the tether system and
    env arguments (EnvConfig fields other than the distribution's, e.g. field_model)."""

    inclination_deg: float
    system: dict = field(default_factory=dict)
    """TetherSystem arguments (the paper's system where empty)."""
    env: dict = field(default_factory=dict)
    name: str = ""

    @property
    def label(self) -> str:
        return self.name or f"{self.inclination_deg:g} deg"

    def tether_system(self) -> TetherSystem:
        return TetherSystem(**self.system)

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
    orbit: object
    libration: object
    environment: object
    values: dict


def check_distribution(name: str) -> dict:
    """The env arguments of a named start distribution, or ValueError."""
    if name not in START_DISTRIBUTIONS:
        raise ValueError(f"start distribution {name!r}; valid: "
                         f"{', '.join(START_DISTRIBUTIONS)}")
    return START_DISTRIBUTIONS[name]


def draw_starts(distribution: str, seed: int, indices, case: Case) -> list[Start]:
    """The starts with these indices of (distribution, seed) for the case."""
    config = EnvConfig(**check_distribution(distribution), **case.env,
                       inclination_deg=case.inclination_deg)
    n = math.sqrt(MU_EARTH / (R_EARTH + config.initial_altitude) ** 3)
    epoch0 = np.datetime64(config.epoch, "us")
    starts = []
    for k in indices:
        orbit, lib, env = draw_episode(config, np.random.default_rng([int(seed), int(k)]))
        offset = float((env.epoch_datetime64 - epoch0).astype(np.int64)) * 1e-6 / \
            SECONDS_PER_DAY
        values = {"pitch0_deg": lib.pitch_deg, "roll0_deg": lib.roll_deg,
                  "pitch_rate0": lib.pitch_rate / n, "roll_rate0": lib.roll_rate / n,
                  "arg_latitude0_deg": orbit.true_anomaly_deg,
                  "greenwich_angle0_deg": env.greenwich_angle_deg,
                  "epoch_offset_days": offset, "f107": env.f107, "ap": env.ap}
        starts.append(Start(int(k), orbit, lib, env, values))
    return starts
