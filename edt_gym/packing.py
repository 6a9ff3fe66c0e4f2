"""Parameter objects packed into the kernels' flat arrays (layouts in edt_gym.core.layout):
the per-system parameter row, the initial state, the field model's coefficient table and
the end of its span."""

from __future__ import annotations

import math

import numpy as np

from edt_gym.constants import R_EARTH, SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.elements import classical_to_mee
from edt_gym.core.igrf import IGRF_REFERENCE_RADIUS, decimal_year, load_igrf
from edt_gym.core.propagate import FieldModel
from edt_gym.params import Environment, InitialLibration, InitialOrbit, Settings, TetherSystem


def field_model(environment: Environment) -> FieldModel:
    """The coefficient table of the environment's field model."""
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
        return FieldModel(np.array([-1.0e6, 1.0e6]), g, h, 1)
    model = load_igrf(environment.field_model)
    return FieldModel(np.ascontiguousarray(model.epochs, dtype=float),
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
                  fixed_field_orbital=None, goal_altitude: float | None = None) -> np.ndarray:
    """The kernels' per-system parameter vector (layout P_*).

    fixed_field_orbital: a field (B_x, B_y, B_z) [T] held in the orbital frame instead
    of the field model, for analytic tests. goal_altitude [m]: this system's goal in place
    of Settings.goal_altitude.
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
    prm[L.P_MAX_CURRENT] = system.max_current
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
    prm[L.P_GOAL_A] = R_EARTH + (settings.goal_altitude if goal_altitude is None
                                 else goal_altitude)
    prm[L.P_TUMBLE_ANGLE] = math.radians(settings.tumble_angle_deg)
    prm[L.P_DEORBIT_WEIGHT] = settings.deorbit_weight
    prm[L.P_HINGE_LIMIT] = math.radians(settings.hinge_limit_deg)
    prm[L.P_RIGID] = 1.0 if settings.rigid_tether else 0.0
    return prm


def initial_state(orbit: InitialOrbit, libration: InitialLibration,
                  rigid: bool = False) -> np.ndarray:
    """The (N_STATE,) state of an initial orbit and libration (none for a rigid tether)."""
    y = np.zeros(L.N_STATE)
    y[:6] = classical_to_mee(orbit.a, orbit.eccentricity, math.radians(orbit.inclination_deg),
                             math.radians(orbit.raan_deg), math.radians(orbit.arg_perigee_deg),
                             math.radians(orbit.true_anomaly_deg))
    if not rigid:
        y[L.S_THETA] = math.radians(libration.pitch_deg)
        y[L.S_PHI] = math.radians(libration.roll_deg)
        y[L.S_THETA_DOT] = libration.pitch_rate
        y[L.S_PHI_DOT] = libration.roll_rate
    return y


def field_end_seconds(environment: Environment) -> float:
    """Seconds from the epoch to the end of the field model's span (inf for the dipole)."""
    if environment.field_model == "dipole":
        return math.inf
    end_year = load_igrf(environment.field_model).span[1]
    end = np.datetime64(f"{int(round(end_year))}-01-01T00:00:00", "us")
    return float((end - environment.epoch_datetime64).astype(np.int64)) * 1e-6
