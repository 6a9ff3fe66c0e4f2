"""The held-out design set: tether systems, orbits and launch dates that the generalist's
training never sees, fixed before training and committed (``heldout_designs.json``, drawn
by ``draw_designs(12, HELDOUT_SEED)``; a test holds the file to the function).

Designs lie inside the generalist's training ranges (agents/hyperparams/ppo.yml,
EDTDeorbit-v1). Candidates are drawn log-uniformly in the masses, tether and current
(uniformly in the rest), kept where a deorbit is a campaign's work and not a year's (the
rigid-tether estimate: 92 days for the paper's 50 km at 500 km, scaled by the drop, the
deorbit authority I_max l / m and the field's r^-3, between ``MIN_ESTIMATED_DAYS`` and
``MAX_ESTIMATED_DAYS``), and 12 of them chosen spread out (farthest points) over what
matters to a controller: the control authority C_u I_max (the switch binds where it is
large), the deorbit authority, the inclination and the altitude. Each design's epoch is
in 2000-2028, so that a whole deorbit stays inside IGRF-14's span.

A second, smaller set, the validation designs (``validation_designs.json``, drawn the same
way by ``draw_designs(6, VALIDATION_SEED)`` and named "validation NN"), is the one a
generalist's seed is chosen on (``agents.validation``), so that the held-out set is flown
only by the seed already chosen.

A third, the equatorial validation designs (``validation_equatorial_designs.json``,
``draw_equatorial_validation_designs()``: 3 of the candidates of seed 2028 whose C_u I_max
is at least 2 and whose orbit lies within 30 deg of the equatorial plane, named "validation
07-09"), adds the regime where the switch binds hardest and the Lorentz torque is a pitch
torque: the six validation designs have one such design (03), the held-out set two (05, 10).
It was added in validation round 18 (``results/campaigns/validation_r18/PROTOCOL.md``).

A fourth, the polar validation designs (``validation_polar_designs.json``,
``draw_polar_validation_designs()``: 4 of the candidates of seed 2042 whose orbit lies
within 20 deg of polar and whose C_u I_max is 0.08-0.6, named "validation 10-13"), is
the class where the roll makes the EMF and the switch split by angle is flown (round 26,
``results/campaigns/roll_r26/PROTOCOL.md``); the six validation designs have none of it,
the held-out set one (07).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from campaigns.starts import Case
from edt_gym.envs.core import loguniform, uniform
from edt_gym.observation import PAPER_DEORBIT_AUTHORITY
from edt_gym.params import TetherSystem

HELDOUT_SEED = 2026
HELDOUT_FILE = Path(__file__).resolve().parent / "heldout_designs.json"
VALIDATION_SEED = 2027
VALIDATION_COUNT = 6
VALIDATION_FILE = Path(__file__).resolve().parent / "validation_designs.json"
EQUATORIAL_SEED = 2028
EQUATORIAL_COUNT = 3
EQUATORIAL_FILE = Path(__file__).resolve().parent / "validation_equatorial_designs.json"
EQUATORIAL_MIN_AUTHORITY = 2.0
EQUATORIAL_MAX_TILT_DEG = 30.0
POLAR_SEED = 2042
POLAR_COUNT = 4
POLAR_FILE = Path(__file__).resolve().parent / "validation_polar_designs.json"
POLAR_MAX_TILT_DEG = 20.0
POLAR_AUTHORITY = (0.08, 0.6)
MIN_ESTIMATED_DAYS = 20.0
MAX_ESTIMATED_DAYS = 160.0
CANDIDATES = 4000
LOG_RANGES = {"main_mass": (100.0, 2000.0), "sub_mass": (0.5, 20.0),
              "tether_length": (500.0, 5000.0), "tether_linear_density": (5.0e-4, 3.0e-3),
              "max_current": (0.03, 0.5)}
DESIGN_RANGES = {
    **LOG_RANGES, "tether_diameter": (4.0e-4, 1.5e-3), "initial_altitude": (450.0e3, 800.0e3),
    "goal_drop": (30.0e3, 60.0e3), "eccentricity": (0.0, 0.02),
    "arg_perigee_deg": (0.0, 360.0), "inclination_deg": (0.0, 98.0),
    "year": (2000.0, 2028.0), "f107": (70.0, 250.0), "ap": (0.0, 50.0)}
SYSTEM_KEYS = ("main_mass", "sub_mass", "tether_length", "tether_linear_density",
               "tether_diameter", "max_current")


def estimated_rigid_days(design: dict) -> float:
    """The rigid-tether reference's deorbit days, roughly: 92 days per 50 km at 500 km for
    the paper's system, over the deorbit authority and the field's (r500 / r)^3."""
    mass = design["main_mass"] + design["sub_mass"] + \
        design["tether_linear_density"] * design["tether_length"]
    authority = design["max_current"] * design["tether_length"] / mass / \
        PAPER_DEORBIT_AUTHORITY
    field = ((6378.137e3 + 500e3) / (6378.137e3 + design["initial_altitude"])) ** 3
    return 92.0 * design["goal_drop"] / 50e3 / authority / field


def control_authority(design: dict) -> float:
    """C_u I_max of a design (the v1 observation's entry 14)."""
    from edt_gym.observation import control_authority as authority
    from edt_gym.params import TetherSystem

    return authority(TetherSystem(**{k: design[k] for k in SYSTEM_KEYS}))


def draw_designs(n: int = 12, seed: int = HELDOUT_SEED, keep=None) -> list[dict]:
    """n designs spread over the control authority, the deorbit authority, the inclination
    and the altitude (see the module docstring), of the candidates for which keep(design)
    is true (all when keep is None)."""
    rng = np.random.default_rng(seed)
    pool = []
    for _ in range(CANDIDATES):
        d = {}
        for k, (lo, hi) in DESIGN_RANGES.items():
            d[k] = (loguniform if k in LOG_RANGES else uniform)((lo, hi), rng)
        days = estimated_rigid_days(d)
        if MIN_ESTIMATED_DAYS <= days <= MAX_ESTIMATED_DAYS:
            d["estimated_rigid_days"] = days
            d["control_authority"] = control_authority(d)
            if keep is None or keep(d):
                pool.append(d)
    if len(pool) < n:
        raise ValueError(f"only {len(pool)} of {CANDIDATES} candidates qualify; valid: n <= "
                         f"{len(pool)}, or a wider keep")
    # Farthest-point selection in the normalised space of what a controller sees.
    x = np.array([[math.log(d["control_authority"]), math.log(d["estimated_rigid_days"]),
                   d["inclination_deg"] / 98.0, (d["initial_altitude"] - 450e3) / 350e3]
                  for d in pool])
    x = (x - x.mean(axis=0)) / x.std(axis=0)
    chosen = [int(np.argmin(np.sum(x * x, axis=1)))]
    distance = np.sum((x - x[chosen[0]]) ** 2, axis=1)
    while len(chosen) < n:
        k = int(np.argmax(distance))
        chosen.append(k)
        distance = np.minimum(distance, np.sum((x - x[k]) ** 2, axis=1))
    designs = [pool[k] for k in chosen]
    for k, d in enumerate(designs):
        d["name"] = f"design {k + 1:02d}"
    return designs


def design_case(design: dict) -> Case:
    """The campaign case of a design (IGRF-14, its epoch at the start of its year plus
    the start distribution's offset)."""
    year = int(math.floor(design["year"]))
    return Case(design["inclination_deg"],
                system={k: design[k] for k in SYSTEM_KEYS},
                env={"initial_altitude": design["initial_altitude"],
                     "goal_drop": design["goal_drop"], "eccentricity": design["eccentricity"],
                     "arg_perigee_deg": design["arg_perigee_deg"], "field_model": "igrf14",
                     "epoch": f"{year}-01-01T00:00:00", "f107": design["f107"],
                     "ap": design["ap"]},
                name=design["name"])


def select_designs(designs: list[dict], numbers) -> list[dict]:
    """The designs named by number ('02', '2' or 'design 02'), in the file's order; all of
    them when numbers is empty. An unknown number is refused with the valid ones."""
    if not numbers:
        return list(designs)
    by_number = {d["name"].split()[-1]: d for d in designs}
    wanted = []
    for n in numbers:
        key = str(n).split()[-1] if str(n).strip() else str(n)
        key = key.zfill(2) if key.isdigit() else key
        if key not in by_number:
            raise ValueError(f"--designs {n!r} is not a design of the set; valid: "
                             f"{', '.join(by_number)}")
        wanted.append(key)
    return [d for k, d in by_number.items() if k in wanted]


def heldout_designs() -> list[dict]:
    """The committed held-out designs."""
    return json.loads(HELDOUT_FILE.read_text())["designs"]


def draw_validation_designs() -> list[dict]:
    """The validation designs: drawn as the held-out ones, from another seed, and named
    "validation NN" so that no campaign table can mistake one for a held-out design."""
    designs = draw_designs(VALIDATION_COUNT, VALIDATION_SEED)
    for d in designs:
        d["name"] = d["name"].replace("design", "validation")
    return designs


def validation_designs() -> list[dict]:
    """The committed validation designs."""
    return json.loads(VALIDATION_FILE.read_text())["designs"]


def is_equatorial_strong_current(design: dict) -> bool:
    """C_u I_max of at least EQUATORIAL_MIN_AUTHORITY on an orbit within
    EQUATORIAL_MAX_TILT_DEG of the equatorial plane (prograde or retrograde)."""
    i = design["inclination_deg"]
    return design["control_authority"] >= EQUATORIAL_MIN_AUTHORITY and \
        min(i, 180.0 - i) <= EQUATORIAL_MAX_TILT_DEG


def draw_equatorial_validation_designs() -> list[dict]:
    """The equatorial validation designs: drawn as the others, from their own seed, among
    the strong-current near-equatorial candidates, and named "validation 07" onwards."""
    designs = draw_designs(EQUATORIAL_COUNT, EQUATORIAL_SEED, is_equatorial_strong_current)
    for k, d in enumerate(designs):
        d["name"] = f"validation {VALIDATION_COUNT + k + 1:02d}"
    return designs


def equatorial_validation_designs() -> list[dict]:
    """The committed equatorial validation designs."""
    return json.loads(EQUATORIAL_FILE.read_text())["designs"]


def is_polar_moderate_current(design: dict) -> bool:
    """An orbit within POLAR_MAX_TILT_DEG of polar and C_u I_max within POLAR_AUTHORITY:
    where the roll's EMF deorbits, the paper's switch binds, and the roll limit was
    explored without a tumble (round 26)."""
    low, high = POLAR_AUTHORITY
    return abs(design["inclination_deg"] - 90.0) <= POLAR_MAX_TILT_DEG and \
        low <= design["control_authority"] <= high


def draw_polar_validation_designs() -> list[dict]:
    """The polar validation designs: drawn as the others, from their own seed, among the
    near-polar moderate-current candidates, and named "validation 10" onwards."""
    designs = draw_designs(POLAR_COUNT, POLAR_SEED, is_polar_moderate_current)
    first = VALIDATION_COUNT + EQUATORIAL_COUNT + 1
    for k, d in enumerate(designs):
        d["name"] = f"validation {first + k:02d}"
    return designs


def polar_validation_designs() -> list[dict]:
    """The committed polar validation designs."""
    return json.loads(POLAR_FILE.read_text())["designs"]


def paper_validation_name(inclination_deg: float) -> str:
    """The name of the paper's system at an inclination flown as a validation case (from
    round 14, ``results/campaigns/validation_r14/PROTOCOL.md``): the rule chooses on the
    system the specialists fly, from other starts than the comparisons with them."""
    return f"validation paper {inclination_deg:g} deg"


PAPER_DESIGN_RANGES = {"inclination_deg": (40.0, 70.0), "f107": (70.0, 150.0)}
"""The paper's system's orbits that the specialists were trained over (the PPO hinge runs'
env_kwargs: inclination 40-70 deg, F10.7 70-150) and that its teacher designs are drawn
from (round 40)."""


def paper_system_designs(n: int, seed: int, prefix: str = "paper") -> list[dict]:
    """n designs of the paper's tether system (``TetherSystem()``) at the paper's start (500
    km, a circular orbit, the goal 50 km below, 2024, Ap 5), the inclination and F10.7
    drawn uniformly over PAPER_DESIGN_RANGES from seed, named "PREFIX NN"."""
    if n < 1:
        raise ValueError(f"n = {n!r}; valid: >= 1")
    rng = np.random.default_rng(seed)
    system = TetherSystem()
    designs = []
    for k in range(n):
        d = {key: float(getattr(system, key)) for key in SYSTEM_KEYS}
        d |= {"initial_altitude": 500.0e3, "goal_drop": 50.0e3, "eccentricity": 0.0,
              "arg_perigee_deg": 0.0, "year": 2024.0, "ap": 5.0}
        d |= {key: uniform(span, rng) for key, span in PAPER_DESIGN_RANGES.items()}
        d["estimated_rigid_days"] = estimated_rigid_days(d)
        d["control_authority"] = control_authority(d)
        d["name"] = f"{prefix} {k + 1:02d}"
        designs.append(d)
    return designs


DESIGN_SETS = {"heldout": heldout_designs, "validation": validation_designs,
               "validation-equatorial": equatorial_validation_designs,
               "validation-polar": polar_validation_designs}
"""The design sets by name: the held-out set, flown by a chosen seed, and the validation
sets, on which the seed is chosen."""


def write_validation_designs(path: Path = VALIDATION_FILE) -> Path:
    """Write the validation set (done once, before any generalist is chosen on it)."""
    from edt_gym.io import write_json

    return write_json(path, {"about": "validation designs of the generalist (campaigns."
                                      "designs.draw_validation_designs(): draw_designs("
                                      f"{VALIDATION_COUNT}, {VALIDATION_SEED})); a seed is "
                                      "chosen on them, never on the held-out designs",
                             "designs": draw_validation_designs()})


def write_equatorial_validation_designs(path: Path = EQUATORIAL_FILE) -> Path:
    """Write the equatorial validation set (done once, before any flight on it)."""
    from edt_gym.io import write_json

    return write_json(path, {"about": "equatorial validation designs of the generalist "
                                      "(campaigns.designs.draw_equatorial_validation_designs"
                                      f"(): draw_designs({EQUATORIAL_COUNT}, "
                                      f"{EQUATORIAL_SEED}, is_equatorial_strong_current)); a "
                                      "seed or flight configuration is chosen on them, never "
                                      "on the held-out designs",
                             "designs": draw_equatorial_validation_designs()})


def write_polar_validation_designs(path: Path = POLAR_FILE) -> Path:
    """Write the polar validation set (done once, before any flight on it)."""
    from edt_gym.io import write_json

    return write_json(path, {"about": "polar validation designs of the generalist's flight "
                                      "(campaigns.designs.draw_polar_validation_designs(): "
                                      f"draw_designs({POLAR_COUNT}, {POLAR_SEED}, "
                                      "is_polar_moderate_current)); the roll limit's rule is "
                                      "validated on them, never on the held-out designs",
                             "designs": draw_polar_validation_designs()})


def write_heldout_designs(path: Path = HELDOUT_FILE) -> Path:
    """Write the held-out set (done once, before the generalist's training)."""
    from edt_gym.io import write_json

    return write_json(path, {"about": "held-out designs of the generalist (campaigns.designs"
                                      f".draw_designs(12, {HELDOUT_SEED})); fixed before "
                                      "training", "designs": draw_designs()})
