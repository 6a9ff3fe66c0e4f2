"""The tilted dipole of eq. (20), the field model inside strategy 3's optimal control problem.

By default the dipole is the one of the simulation's own field model (IGRF's degree-1 Gauss
coefficients at the epoch); the paper's alpha_m = 256 deg, beta_m = 11.7 deg,
mu_m = 8e15 T m^3 is ``Dipole.paper()``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from edt_gym.constants import IGRF_REFERENCE_RADIUS
from edt_gym.params import Environment


@dataclass(frozen=True)
class Dipole:
    """A centred tilted dipole, eq. (20).

    tilt_deg is beta_m (colatitude of the northern geomagnetic pole), pole_longitude_deg
    alpha_m (its east longitude, which is its right ascension when theta_g = 0), moment
    mu_m [T m^3].
    """

    tilt_deg: float
    pole_longitude_deg: float
    moment: float

    @classmethod
    def paper(cls) -> Dipole:
        """The paper's (21): alpha_m = 256 deg, beta_m = 11.7 deg, mu_m = 8e15 T m^3."""
        return cls(11.7, 256.0, 8.0e15)

    @classmethod
    def from_environment(cls, environment: Environment) -> Dipole:
        """The dipole of the simulation's field model at its epoch.

        For an IGRF model: the degree-1 Gauss coefficients g10, g11, h11 interpolated to
        the epoch (the same linear secular variation as the kernels). The moment points
        to the southern pole, so with B0 = sqrt(g10^2 + g11^2 + h11^2):
        cos(beta_m) = -g10 / B0, alpha_m = atan2(-h11, -g11), mu_m = B0 a^3 with
        a = 6371.2 km. For field_model = 'dipole', the environment's own dipole.
        """
        if environment.field_model == "dipole":
            return cls(environment.dipole_tilt_deg, environment.dipole_pole_longitude_deg,
                       environment.dipole_moment)
        from edt_gym.core.igrf import decimal_year, load_igrf

        model = load_igrf(environment.field_model)
        year = decimal_year(environment.epoch_datetime64)
        epochs = np.asarray(model.epochs, dtype=float)
        k = int(np.clip(np.searchsorted(epochs, year, side="right") - 1, 0, len(epochs) - 2))
        w = (year - epochs[k]) / (epochs[k + 1] - epochs[k])
        g = (1 - w) * np.asarray(model.g[k]) + w * np.asarray(model.g[k + 1])
        h = (1 - w) * np.asarray(model.h[k]) + w * np.asarray(model.h[k + 1])
        g10, g11, h11 = float(g[1, 0]), float(g[1, 1]), float(h[1, 1])
        b0 = math.sqrt(g10 * g10 + g11 * g11 + h11 * h11)  # [nT]
        tilt = math.degrees(math.acos(-g10 / b0))
        lon = math.degrees(math.atan2(-h11, -g11)) % 360.0
        return cls(tilt, lon, b0 * 1e-9 * IGRF_REFERENCE_RADIUS**3)


def dipole_field_hat(u, inclination, lam, tilt, m=np):
    """Bhat = B R^3 / mu_m of eq. (20) in the orbital frame (x radial, y along track).

    u: argument of latitude, lam = alpha_m + theta_g - RAAN, tilt = beta_m [rad];
    ``m`` is the math namespace (numpy or casadi). A numeric tilt is folded into
    constants; a symbolic one (a parameter of a compiled problem) stays symbolic.
    """
    if isinstance(tilt, (int, float)):
        sb, cb = math.sin(tilt), math.cos(tilt)
    else:
        sb, cb = m.sin(tilt), m.cos(tilt)
    return dipole_field_hat_sc(u, inclination, lam, sb, cb, m)


def dipole_field_hat_sc(u, inclination, lam, sin_tilt, cos_tilt, m=np):
    """:func:`dipole_field_hat` with the tilt given by its sine and cosine."""
    su, cu = m.sin(u), m.cos(u)
    si, ci = m.sin(inclination), m.cos(inclination)
    sl, cl = m.sin(lam), m.cos(lam)
    sb, cb = sin_tilt, cos_tilt
    bx = -2.0 * (su * si * cb + sb * (cl * cu + sl * su * ci))
    by = cu * si * cb - sb * (cl * su - sl * cu * ci)
    bz = ci * cb - sb * si * sl
    return bx, by, bz
