"""Parameters of the simulation, as frozen dataclasses validated on construction.

The defaults are the paper's (Tables 1 and 2) and MODEL.md section 1's: epoch
2024-01-01T00:00Z, Greenwich angle 0 at t = 0, solar minimum (F10.7 = F10.7a = 70 sfu,
Ap = 5). None of them is tuned to match the paper's results.

Every invalid value raises ``ValueError`` naming the parameter, its value and the valid
range. Cross-parameter checks (perigee above the atmosphere model's floor, epoch inside
the field model's span) are in :func:`validate_combination`, which the ``Simulator``
calls.
"""

from __future__ import annotations

import datetime
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from edt_gym.constants import R_EARTH
from edt_gym.performance import DEFAULT_DEORBIT_WEIGHT

FIELD_MODELS = ("igrf13", "igrf14", "dipole")
ATMOSPHERE_MODELS = ("nrlmsise00", "none")
SWITCH_TESTS = ("literal", "physical")

# Lowest perigee altitude each atmosphere model is validated for here [m]; below it the
# dumbbell model (no heating, no re-entry physics) is meaningless anyway.
ATMOSPHERE_FLOOR = {"nrlmsise00": 150.0e3, "none": 100.0e3}


def check_number(name, value) -> float:
    """``value`` as a float if it is a real number (int, float or a numpy number); strings,
    booleans and anything else raise ``ValueError`` (a string is not coerced, a boolean is
    not taken as 0 or 1)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                       np.floating)):
        raise ValueError(f"{name} must be a number, got {value!r} "
                         f"({type(value).__name__})")
    return float(value)


def check_range(name, value, low=-math.inf, high=math.inf, *, low_open=False, high_open=False):
    """Raise ``ValueError`` unless ``value`` is a finite number inside the range; returns it
    as a float."""
    x = check_number(name, value)
    below = x <= low if low_open else x < low
    above = x >= high if high_open else x > high
    if not math.isfinite(x) or below or above:
        lo = "(" if low_open else "["
        hi = ")" if high_open else "]"
        raise ValueError(f"{name} = {value!r} is outside the valid range {lo}{low}, {high}{hi}")
    return x


def check_choice(name, value, choices):
    """value if it is one of choices, else ValueError naming them."""
    if value not in choices:
        raise ValueError(f"{name} = {value!r} is not one of {', '.join(map(repr, choices))}")
    return value


def check_integer(name, value, low, high=None) -> int:
    """``value`` as an int if it is an integer (not a boolean) in [low, high]."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    if value < low or (high is not None and value > high):
        top = "inf" if high is None else high
        raise ValueError(f"{name} = {value!r} is outside the valid range [{low}, {top}]")
    return int(value)


def check_bool(name, value) -> bool:
    """value if it is a boolean (not a number), else ValueError."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} = {value!r} must be True or False")
    return bool(value)


def _check_fields(obj, ranges):
    """Check each field of a frozen dataclass against {name: (low, high, low_open)} and store
    it back as a float."""
    for name, (low, high, low_open) in ranges.items():
        x = check_range(f"{type(obj).__name__}.{name}", getattr(obj, name), low, high,
                        low_open=low_open)
        object.__setattr__(obj, name, x)


@dataclass(frozen=True)
class TetherSystem:
    """The dumbbell: main satellite M, sub-satellite S, a rigid conductive tether (Table 1)."""

    main_mass: float = 600.0
    """[kg] mass of the main satellite M."""
    sub_mass: float = 0.8
    """[kg] mass of the sub-satellite S."""
    tether_length: float = 1000.0
    """[m] tether length l."""
    tether_linear_density: float = 1.0e-3
    """[kg/m] tether mass per length (m_t = density * l)."""
    main_area: float = 2.8 * 1.6
    """[m^2] windward area of M."""
    sub_area: float = 0.5 * 0.3
    """[m^2] windward area of S."""
    drag_coefficient: float = 2.2
    """[-] C_d of all three bodies."""
    tether_diameter: float = 0.69e-3
    """[m] tether diameter (not given by the paper: aluminium wire of 1 g/m)."""
    max_current: float = 0.1
    """[A] I_max, the largest current the system drives: currents beyond it are refused, and
    it scales the performance index's deorbit term (MODEL.md section 9)."""

    # (low, high, low_open): the dumbbell model needs the tether short beside the orbit
    # radius, and below about 10 m the drag torques on the end bodies dominate the
    # gravity gradient (1 um tethers went non-finite on the first step).
    RANGES: ClassVar[dict] = {
        "main_mass": (0.0, 1.0e5, True), "sub_mass": (0.0, 1.0e5, True),
        "tether_length": (10.0, 1.0e5, False), "tether_linear_density": (0.0, 1.0, True),
        "main_area": (0.0, 1.0e3, False), "sub_area": (0.0, 1.0e3, False),
        "drag_coefficient": (0.0, 10.0, False), "tether_diameter": (0.0, 0.1, True),
        "max_current": (0.0, 100.0, True),
    }

    def __post_init__(self):
        _check_fields(self, self.RANGES)

    @property
    def tether_mass(self) -> float:
        """[kg] m_t."""
        return self.tether_linear_density * self.tether_length

    @property
    def total_mass(self) -> float:
        """[kg] m = m_M + m_S + m_t."""
        return self.main_mass + self.sub_mass + self.tether_mass

    @property
    def reduced_mass(self) -> float:
        """[kg] m* of eq. (5): the dumbbell's moment of inertia is m* l^2."""
        mt, m = self.tether_mass, self.total_mass
        return (self.main_mass + mt / 2) * (self.sub_mass + mt / 2) / m - mt / 6

    @property
    def main_lever(self) -> float:
        """[m] d_M, distance from the centre of mass to M (M sits at -d_M e_t)."""
        return (self.sub_mass + self.tether_mass / 2) * self.tether_length / self.total_mass

    @property
    def sub_lever(self) -> float:
        """[m] d_S, distance from the centre of mass to S (S sits at +d_S e_t)."""
        return (self.main_mass + self.tether_mass / 2) * self.tether_length / self.total_mass


@dataclass(frozen=True)
class InitialOrbit:
    """Classical elements of the initial osculating orbit (Table 2).

    Give either ``altitude`` (a = R_E + altitude) or ``semi_major_axis``, not both.
    """

    altitude: float | None = 500.0e3
    """[m] initial semi-major axis minus R_E (ignored if semi_major_axis is given)."""
    semi_major_axis: float | None = None
    """[m] initial semi-major axis; overrides altitude when given."""
    eccentricity: float = 0.0
    """[-] in [0, 1)."""
    inclination_deg: float = 44.0
    """[deg] in [0, 180]."""
    raan_deg: float = 0.0
    """[deg] right ascension of the ascending node."""
    arg_perigee_deg: float = 0.0
    """[deg] argument of perigee."""
    true_anomaly_deg: float = 0.0
    """[deg] true anomaly."""

    # Modified equinoctial elements are singular at 180 deg (h, k = tan(i/2) (cos, sin)
    # RAAN); retrograde orbits up to 175 deg integrate well.
    MAX_INCLINATION_DEG: ClassVar[float] = 175.0

    def __post_init__(self):
        if self.semi_major_axis is not None:
            x = check_range("InitialOrbit.semi_major_axis", self.semi_major_axis, R_EARTH,
                            R_EARTH + 4.0e7, low_open=True)
            object.__setattr__(self, "semi_major_axis", x)
        elif self.altitude is not None:
            x = check_range("InitialOrbit.altitude", self.altitude, 0.0, 4.0e7, low_open=True)
            object.__setattr__(self, "altitude", x)
        else:
            raise ValueError("InitialOrbit needs altitude or semi_major_axis; both are None")
        _check_fields(self, {"eccentricity": (0.0, 0.9, False),
                             "inclination_deg": (0.0, self.MAX_INCLINATION_DEG, False),
                             "raan_deg": (-math.inf, math.inf, False),
                             "arg_perigee_deg": (-math.inf, math.inf, False),
                             "true_anomaly_deg": (-math.inf, math.inf, False)})

    @property
    def a(self) -> float:
        """[m] semi-major axis."""
        if self.semi_major_axis is not None:
            return float(self.semi_major_axis)
        return R_EARTH + float(self.altitude)

    @property
    def perigee_altitude(self) -> float:
        """[m] a (1 - e) - R_E."""
        return self.a * (1.0 - self.eccentricity) - R_EARTH


@dataclass(frozen=True)
class InitialLibration:
    """Initial pitch and roll of the tether in the orbital frame (Table 2: all zero)."""

    pitch_deg: float = 0.0
    """[deg] in-plane angle theta, in (-85, 85)."""
    roll_deg: float = 0.0
    """[deg] out-of-plane angle phi, in (-85, 85)."""
    pitch_rate: float = 0.0
    """[rad/s] d theta / dt."""
    roll_rate: float = 0.0
    """[rad/s] d phi / dt."""

    def __post_init__(self):
        for name in ("pitch_deg", "roll_deg"):
            x = check_range(f"InitialLibration.{name}", getattr(self, name), -85.0, 85.0,
                            low_open=True, high_open=True)
            object.__setattr__(self, name, x)
        _check_fields(self, {"pitch_rate": (-0.1, 0.1, False), "roll_rate": (-0.1, 0.1, False)})


@dataclass(frozen=True)
class Environment:
    """Environment models: epoch, geomagnetic field, atmosphere, J2, Earth rotation."""

    epoch: str = "2024-01-01T00:00:00"
    """[UTC, ISO 8601] the instant t = 0 (a ``datetime.datetime`` or ``numpy.datetime64``
    is taken too and stored as its ISO string)."""
    field_model: str = "igrf13"
    """'igrf13', 'igrf14' (degree 13, linear secular variation) or 'dipole' (below)."""
    atmosphere: str = "nrlmsise00"
    """'nrlmsise00' or 'none'."""
    f107: float = 70.0
    """[sfu] daily F10.7 of the previous day (held constant)."""
    f107a: float = 70.0
    """[sfu] 81-day mean F10.7 (held constant)."""
    ap: float = 5.0
    """[-] daily Ap (held constant)."""
    j2: bool = True
    """Include the J2 perturbation."""
    greenwich_angle_deg: float = 0.0
    """[deg] theta_g0, Greenwich angle at t = 0 (eq. 21)."""
    dipole_pole_longitude_deg: float = 256.0
    """[deg] alpha_m, east longitude of the northern dipole pole (field_model='dipole')."""
    dipole_tilt_deg: float = 11.7
    """[deg] beta_m, colatitude of the northern dipole pole (field_model='dipole')."""
    dipole_moment: float = 8.0e15
    """[T m^3] mu_m of eq. (20) (field_model='dipole')."""

    def __post_init__(self):
        check_choice("Environment.field_model", self.field_model, FIELD_MODELS)
        check_choice("Environment.atmosphere", self.atmosphere, ATMOSPHERE_MODELS)
        object.__setattr__(self, "epoch", parse_epoch("Environment.epoch", self.epoch))
        _check_fields(self, {"f107": (0.0, 400.0, True), "f107a": (0.0, 400.0, True),
                             "ap": (0.0, 400.0, False),
                             "greenwich_angle_deg": (-math.inf, math.inf, False),
                             "dipole_pole_longitude_deg": (-math.inf, math.inf, False),
                             "dipole_tilt_deg": (0.0, 180.0, False),
                             "dipole_moment": (0.0, math.inf, True)})
        object.__setattr__(self, "j2", check_bool("Environment.j2", self.j2))

    @property
    def epoch_datetime64(self) -> np.datetime64:
        return np.datetime64(self.epoch, "us")


@dataclass(frozen=True)
class Settings:
    """Integration, control sampling and the end conditions of a deorbit."""

    step: float = 10.0
    """[s] fixed RK4 step; the control period must be a whole number of steps."""
    control_period: float = 60.0
    """[s] the current is decided at the start of each period and held over it."""
    goal_altitude: float = 450.0e3
    """[m] the deorbit goal: semi-major axis down to R_E + goal_altitude."""
    tumble_angle_deg: float = 85.0
    """[deg] a run has tumbled when |theta| or |phi| passes this (roll is singular at 90)."""
    deorbit_weight: float = DEFAULT_DEORBIT_WEIGHT
    """[-] w_E of the performance index the runs integrate (MODEL.md section 9)."""
    hinge_limit_deg: float = 45.0
    """[deg] the limit of the libration-excess integral (the env's hinge reward)."""
    rigid_tether: bool = False
    """The rigid-tether reference mode: the libration is held at zero (the tether along the
    local vertical, whatever the initial libration), so no current can make it tumble."""

    def __post_init__(self):
        # Below 0.1 s a 60 s period takes hundreds of steps for no gain in accuracy (RK4
        # at 10 s is converged to well under a metre per day).
        _check_fields(self, {"step": (0.1, 600.0, False),
                             "control_period": (0.0, 86400.0, True),
                             "goal_altitude": (0.0, 4.0e7, True),
                             "deorbit_weight": (0.0, 1.0e3, False)})
        ratio = self.control_period / self.step
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ValueError(f"Settings.control_period = {self.control_period!r} must be a "
                             f"whole multiple (>= 1) of Settings.step = {self.step!r}")
        for name in ("tumble_angle_deg", "hinge_limit_deg"):
            x = check_range(f"Settings.{name}", getattr(self, name), 0.0, 90.0,
                            low_open=True, high_open=True)
            object.__setattr__(self, name, x)
        object.__setattr__(self, "rigid_tether",
                           check_bool("Settings.rigid_tether", self.rigid_tether))

    @property
    def steps_per_period(self) -> int:
        return int(round(self.control_period / self.step))


def parse_epoch(name, value) -> str:
    """An epoch as its ISO 8601 string (microseconds); a number is refused (numpy would
    read 2024 as microseconds after 1970)."""
    if isinstance(value, np.datetime64):
        value = str(value.astype("datetime64[us]"))
    elif isinstance(value, datetime.datetime):
        if value.tzinfo is not None:
            value = value.astimezone(datetime.timezone.utc).replace(tzinfo=None)
        value = value.isoformat()
    if not isinstance(value, str):
        raise ValueError(f"{name} = {value!r} must be an ISO 8601 date-time string such as "
                         f"'2024-01-01T00:00:00' (UTC), got {type(value).__name__}")
    try:
        return str(np.datetime64(value, "us"))
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not an ISO 8601 date-time such as "
                         "'2024-01-01T00:00:00'") from None


def validate_combination(system: TetherSystem, orbit: InitialOrbit, environment: Environment,
                         settings: Settings, goal_altitude: float | None = None):
    """Checks that involve more than one parameter object (goal_altitude: a system's own
    goal in place of Settings.goal_altitude)."""
    floor = ATMOSPHERE_FLOOR[environment.atmosphere]
    if orbit.perigee_altitude < floor:
        raise ValueError(
            f"InitialOrbit perigee altitude = {orbit.perigee_altitude / 1e3:.1f} km is below "
            f"the floor of atmosphere model {environment.atmosphere!r} "
            f"({floor / 1e3:.0f} km); valid: perigee altitude >= {floor / 1e3:.0f} km")
    # Either end may swing below the centre of mass: the farther one (d_S for a heavy
    # main satellite) must stay above the floor at perigee.
    reach = max(system.main_lever, system.sub_lever)
    if orbit.perigee_altitude - reach < floor:
        raise ValueError(
            f"TetherSystem.tether_length = {system.tether_length:g} m: an end "
            f"{reach / 1e3:.1f} km from the centre of mass reaches "
            f"{(orbit.perigee_altitude - reach) / 1e3:.1f} km at perigee, below the floor of "
            f"atmosphere model {environment.atmosphere!r} ({floor / 1e3:.0f} km); valid: "
            f"perigee altitude - {reach / 1e3:.1f} km >= {floor / 1e3:.0f} km")
    goal = settings.goal_altitude if goal_altitude is None else check_range(
        "goal_altitude", goal_altitude, 0.0, 4.0e7, low_open=True)
    if goal >= orbit.a - R_EARTH:
        raise ValueError(
            f"Settings.goal_altitude = {goal:.1f} m must be below the "
            f"initial altitude of the semi-major axis ({orbit.a - R_EARTH:.1f} m)")
    if environment.field_model.startswith("igrf"):
        from edt_gym.core.igrf import decimal_year, load_igrf

        lo, hi = load_igrf(environment.field_model).span
        year = decimal_year(environment.epoch_datetime64)
        if not lo <= year < hi:
            raise ValueError(
                f"Environment.epoch = {environment.epoch!r} (year {year:.3f}) is outside "
                f"the span of {environment.field_model} [{lo}, {hi})")
