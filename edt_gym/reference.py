"""A plain numpy version of the full right-hand side, for tests against scipy's DOP853.

Written from MODEL.md in vector form (np.cross, rotation matrices), without the
kernels' parameter layout, segment sampling or density hold: the density comes from
``pymsis`` (NRLMSISE-00, version 0) at every call, and the field from the spherical-
component IGRF synthesis (a formulation independent of the Cartesian one the hot loop
uses; both are tested against ppigrf) with coefficients interpolated at every call.
It is slow (about 0.2 ms a call) and exists to be compared with.
"""

from __future__ import annotations

import numpy as np

from edt_gym.constants import J2, MU_EARTH, OMEGA_EARTH, R_EARTH, SECONDS_PER_DAY
from edt_gym.core.igrf import decimal_year, igrf_field_spherical
from edt_gym.packing import field_model
from edt_gym.params import Environment, TetherSystem

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563


def _geodetic(x, y, z):
    """WGS84 latitude [deg], longitude [deg], altitude [km], by fixed-point iteration."""
    e2 = WGS84_F * (2 - WGS84_F)
    lon = np.arctan2(y, x)
    rho = np.hypot(x, y)
    lat = np.arctan2(z, rho * (1 - e2))
    for _ in range(10):
        n = WGS84_A / np.sqrt(1 - e2 * np.sin(lat) ** 2)
        alt = rho / np.cos(lat) - n
        lat = np.arctan2(z, rho * (1 - e2 * n / (n + alt)))
    n = WGS84_A / np.sqrt(1 - e2 * np.sin(lat) ** 2)
    alt = rho / np.cos(lat) - n
    return np.degrees(lat), np.degrees(lon), alt / 1e3


def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


class ReferenceModel:
    """d/dt of (p, f, g, h, k, L, theta, phi, theta_dot, phi_dot) with a held current."""

    def __init__(self, system: TetherSystem, environment: Environment):
        self.sys = system
        self.env = environment
        self.table = field_model(environment)
        self.epoch = environment.epoch_datetime64
        self.year0 = decimal_year(self.epoch)
        self.year_rate = (decimal_year(self.epoch + np.timedelta64(1, "D")) - self.year0) \
            / SECONDS_PER_DAY
        self.calls = 0

    def coefficients(self, t):
        year = self.year0 + self.year_rate * t
        ep = self.table.epochs
        k = int(np.clip(np.searchsorted(ep, year) - 1, 0, len(ep) - 2))
        w = (year - ep[k]) / (ep[k + 1] - ep[k])
        g = ((1 - w) * self.table.g[k] + w * self.table.g[k + 1]) * 1e-9
        h = ((1 - w) * self.table.h[k] + w * self.table.h[k + 1]) * 1e-9
        return g, h

    def field_eci(self, t, r_eci):
        th = np.radians(self.env.greenwich_angle_deg) + OMEGA_EARTH * t
        c, s = np.cos(th), np.sin(th)
        to_ecef = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
        x = to_ecef @ r_eci
        r = np.linalg.norm(x)
        colat = np.arccos(x[2] / r)
        lon = np.arctan2(x[1], x[0])
        g, h = self.coefficients(t)
        br, bt, bp = igrf_field_spherical(r, colat, lon, g, h, self.table.nmax)
        st, ct, sl, cl = np.sin(colat), np.cos(colat), np.sin(lon), np.cos(lon)
        rhat = np.array([st * cl, st * sl, ct])
        that = np.array([ct * cl, ct * sl, -st])
        phat = np.array([-sl, cl, 0.0])
        b_ecef = br * rhat + bt * that + bp * phat
        return to_ecef.T @ b_ecef, to_ecef @ r_eci

    def density(self, t, x_ecef):
        if self.env.atmosphere == "none":
            return 0.0
        import pymsis

        lat, lon, alt = _geodetic(*x_ecef)
        date = self.epoch + np.timedelta64(int(round(t * 1e6)), "us")
        out = pymsis.calculate(np.array([date]), np.array([lon]), np.array([lat]),
                               np.array([alt]), np.array([self.env.f107]),
                               np.array([self.env.f107a]), np.array([[self.env.ap] * 7]),
                               version=0)
        return float(np.asarray(out).reshape(-1, 11)[0, 0])

    @staticmethod
    def rv(y):
        p, f, g, h, k, L = y[:6]
        a2, s2, w = h * h - k * k, 1 + h * h + k * k, 1 + f * np.cos(L) + g * np.sin(L)
        r = p / w
        cL, sL = np.cos(L), np.sin(L)
        rv = r / s2 * np.array([cL + a2 * cL + 2 * h * k * sL, sL - a2 * sL + 2 * h * k * cL,
                                2 * (h * sL - k * cL)])
        vv = -np.sqrt(MU_EARTH / p) / s2 * np.array([
            sL + a2 * sL - 2 * h * k * cL + g - 2 * f * h * k + a2 * g,
            -cL + a2 * cL + 2 * h * k * sL - f + 2 * g * h * k + a2 * f,
            -2 * (h * cL + k * sL + f * h + g * k)])
        return rv, vv

    def __call__(self, t, y, current):
        self.calls += 1
        sysp = self.sys
        p, f, g, h, k, L, th, ph, thd, phd = y
        r, v = self.rv(y)
        xh = r / np.linalg.norm(r)
        zh = _cross(r, v)
        zh /= np.linalg.norm(zh)
        yh = _cross(zh, xh)
        rot = np.array([xh, yh, zh])  # ECI -> orbital
        b_eci, x_ecef = self.field_eci(t, r)
        b = rot @ b_eci
        vrel = rot @ (v - _cross([0.0, 0.0, OMEGA_EARTH], r))
        et = np.array([np.cos(ph) * np.cos(th), np.cos(ph) * np.sin(th), np.sin(ph)])
        de = [np.array([-np.cos(ph) * np.sin(th), np.cos(ph) * np.cos(th), 0.0]),
              np.array([-np.sin(ph) * np.cos(th), -np.sin(ph) * np.sin(th), np.cos(ph)])]
        m, l_t = sysp.total_mass, sysp.tether_length
        exb = _cross(et, b)
        force = current * l_t * exb
        c_m = (sysp.main_mass - sysp.sub_mass) * l_t**2 * current / (2 * m)
        q = np.array([c_m * exb @ de[0], c_m * exb @ de[1]])
        rho = self.density(t, x_ecef)
        if rho > 0:
            vm = np.linalg.norm(vrel)
            area_t = sysp.tether_diameter * l_t * np.sqrt(max(0.0, 1 - (et @ vrel / vm) ** 2))
            drag = [-0.5 * rho * sysp.drag_coefficient * a * vm * vrel
                    for a in (sysp.main_area, sysp.sub_area, area_t)]
            force = force + drag[0] + drag[1] + drag[2]
            d_m, d_s = sysp.main_lever, sysp.sub_lever
            arm = -d_m * drag[0] + d_s * drag[1] + (l_t / 2 - d_m) * drag[2]
            q = q + np.array([arm @ de[0], arm @ de[1]])
        acc = force / m
        cL, sL = np.cos(L), np.sin(L)
        w = 1 + f * cL + g * sL
        s2 = 1 + h * h + k * k
        if self.env.j2:
            rr = p / w
            c = MU_EARTH * J2 * R_EARTH**2 / rr**4
            qq = h * sL - k * cL
            acc = acc + np.array([-1.5 * c * (1 - 12 * qq**2 / s2**2),
                                  -12 * c * qq * (h * cL + k * sL) / s2**2,
                                  -6 * c * (1 - h * h - k * k) * qq / s2**2])
        dx, dy, dz = acc
        spm = np.sqrt(p / MU_EARTH)
        qq = h * sL - k * cL
        omega = np.sqrt(MU_EARTH * p) * (w / p) ** 2
        n2 = MU_EARTH / (p / w) ** 3
        alpha = -2 * (f * sL - g * cL) * omega**2 / w
        ml2 = sysp.reduced_mass * l_t**2
        return np.array([
            2 * p / w * spm * dy,
            spm * (dx * sL + ((w + 1) * cL + f) * dy / w - qq * g * dz / w),
            spm * (-dx * cL + ((w + 1) * sL + g) * dy / w + qq * f * dz / w),
            spm * s2 * dz * cL / (2 * w),
            spm * s2 * dz * sL / (2 * w),
            omega + spm * qq * dz / w,
            thd,
            phd,
            -alpha + 2 * (thd + omega) * phd * np.tan(ph) - 3 * n2 * np.sin(th) * np.cos(th)
            + q[0] / (ml2 * np.cos(ph) ** 2),
            -((thd + omega) ** 2 + 3 * n2 * np.cos(th) ** 2) * np.sin(ph) * np.cos(ph)
            + q[1] / ml2,
        ])
