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

import math
from dataclasses import dataclass

import numpy as np

from edt_gym.constants import R_EARTH

FIELD_MODELS = ("igrf13", "igrf14", "dipole")
ATMOSPHERE_MODELS = ("nrlmsise00", "none")
SWITCH_TESTS = ("literal", "physical")

# Lowest perigee altitude each atmosphere model is validated for here [m]; below it the
# dumbbell model (no heating, no re-entry physics) is meaningless anyway.
ATMOSPHERE_FLOOR = {"nrlmsise00": 150.0e3, "none": 100.0e3}


def check_range(name, value, low=-math.inf, high=math.inf, *, low_open=False, high_open=False):
    """Raise ``ValueError`` unless ``value`` is a finite number inside the range."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    below = x <= low if low_open else x < low
    above = x >= high if high_open else x > high
    if not math.isfinite(x) or below or above:
        lo = "(" if low_open else "["
        hi = ")" if high_open else "]"
        raise ValueError(f"{name} = {value!r} is outside the valid range {lo}{low}, {high}{hi}")
    return x


def check_choice(name, value, choices):
    if value not in choices:
        raise ValueError(f"{name} = {value!r} is not one of {', '.join(map(repr, choices))}")
    return value


def _positive(obj, *names):
    for name in names:
        check_range(f"{type(obj).__name__}.{name}", getattr(obj, name), 0.0, low_open=True)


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

    def __post_init__(self):
        _positive(self, "main_mass", "sub_mass", "tether_length", "tether_linear_density",
                  "tether_diameter")
        for name in ("main_area", "sub_area", "drag_coefficient"):
            check_range(f"TetherSystem.{name}", getattr(self, name), 0.0)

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

    def __post_init__(self):
        if self.semi_major_axis is not None:
            check_range("InitialOrbit.semi_major_axis", self.semi_major_axis, R_EARTH,
                        low_open=True)
        elif self.altitude is not None:
            check_range("InitialOrbit.altitude", self.altitude, 0.0, low_open=True)
        else:
            raise ValueError("InitialOrbit needs altitude or semi_major_axis; both are None")
        check_range("InitialOrbit.eccentricity", self.eccentricity, 0.0, 1.0, high_open=True)
        check_range("InitialOrbit.inclination_deg", self.inclination_deg, 0.0, 180.0)
        for name in ("raan_deg", "arg_perigee_deg", "true_anomaly_deg"):
            check_range(f"InitialOrbit.{name}", getattr(self, name))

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
            check_range(f"InitialLibration.{name}", getattr(self, name), -85.0, 85.0,
                        low_open=True, high_open=True)
        for name in ("pitch_rate", "roll_rate"):
            check_range(f"InitialLibration.{name}", getattr(self, name), -0.1, 0.1)


@dataclass(frozen=True)
class Environment:
    """Environment models: epoch, geomagnetic field, atmosphere, J2, Earth rotation."""

    epoch: str = "2024-01-01T00:00:00"
    """[UTC, ISO 8601] the instant t = 0."""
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
        try:
            np.datetime64(self.epoch, "us")
        except (TypeError, ValueError):
            raise ValueError(f"Environment.epoch = {self.epoch!r} is not an ISO 8601 "
                             "date-time such as '2024-01-01T00:00:00'") from None
        check_range("Environment.f107", self.f107, 0.0, 400.0, low_open=True)
        check_range("Environment.f107a", self.f107a, 0.0, 400.0, low_open=True)
        check_range("Environment.ap", self.ap, 0.0, 400.0)
        if not isinstance(self.j2, (bool, np.bool_)):
            raise ValueError(f"Environment.j2 = {self.j2!r} must be True or False")
        check_range("Environment.greenwich_angle_deg", self.greenwich_angle_deg)
        check_range("Environment.dipole_pole_longitude_deg", self.dipole_pole_longitude_deg)
        check_range("Environment.dipole_tilt_deg", self.dipole_tilt_deg, 0.0, 180.0)
        check_range("Environment.dipole_moment", self.dipole_moment, 0.0, low_open=True)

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

    def __post_init__(self):
        check_range("Settings.step", self.step, 0.0, 600.0, low_open=True)
        check_range("Settings.control_period", self.control_period, 0.0, 86400.0,
                    low_open=True)
        ratio = self.control_period / self.step
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ValueError(f"Settings.control_period = {self.control_period!r} must be a "
                             f"whole multiple (>= 1) of Settings.step = {self.step!r}")
        check_range("Settings.goal_altitude", self.goal_altitude, 0.0, low_open=True)
        check_range("Settings.tumble_angle_deg", self.tumble_angle_deg, 0.0, 90.0,
                    low_open=True, high_open=True)

    @property
    def steps_per_period(self) -> int:
        return int(round(self.control_period / self.step))


def validate_combination(orbit: InitialOrbit, environment: Environment, settings: Settings):
    """Checks that involve more than one parameter object."""
    floor = ATMOSPHERE_FLOOR[environment.atmosphere]
    if orbit.perigee_altitude < floor:
        raise ValueError(
            f"InitialOrbit perigee altitude = {orbit.perigee_altitude / 1e3:.1f} km is below "
            f"the floor of atmosphere model {environment.atmosphere!r} "
            f"({floor / 1e3:.0f} km); valid: perigee altitude >= {floor / 1e3:.0f} km")
    if settings.goal_altitude >= orbit.a - R_EARTH:
        raise ValueError(
            f"Settings.goal_altitude = {settings.goal_altitude:.1f} m must be below the "
            f"initial altitude of the semi-major axis ({orbit.a - R_EARTH:.1f} m)")
    if environment.field_model.startswith("igrf"):
        from edt_gym.core.igrf import decimal_year, load_igrf

        lo, hi = load_igrf(environment.field_model).span
        year = decimal_year(environment.epoch_datetime64)
        if not lo <= year < hi:
            raise ValueError(
                f"Environment.epoch = {environment.epoch!r} (year {year:.3f}) is outside "
                f"the span of {environment.field_model} [{lo}, {hi})")
