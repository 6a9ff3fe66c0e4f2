"""The 10-state right-hand side of MODEL.md sections 3-7, as numba kernels.

State y = (p, f, g, h, k, L, theta, phi, theta_dot, phi_dot). The perturbing
acceleration is D = (F_L + F_D)/m + D_J2 in the orbital (RSW) frame; the libration obeys
(8) with the Lorentz and drag generalised torques. The geomagnetic field (in ECI) is evaluated
along the trajectory (spherical-harmonic synthesis with
coefficients already interpolated to the control period's time) by the integrator,
which passes it in with the density.
"""

import math

import numba as nb

from edt_gym.constants import J2, MU_EARTH, OMEGA_EARTH, R_EARTH
from edt_gym.core.atmosphere import density_ecef
from edt_gym.core.elements import mee_to_rv, orbital_frame
from edt_gym.core.igrf import igrf_field_ecef
from edt_gym.core.layout import (
    P_AP,
    P_AREA_M,
    P_AREA_S,
    P_ATMOSPHERE_ON,
    P_BFIX_X,
    P_BFIX_Y,
    P_BFIX_Z,
    P_CD,
    P_EPOCH_CALENDAR_YEAR,
    P_EPOCH_DOY,
    P_EPOCH_SEC,
    P_F107,
    P_F107A,
    P_FIELD_FIXED,
    P_J2_ON,
    P_LENGTH,
    P_LEVER_M,
    P_LEVER_S,
    P_MASS,
    P_MASS_M,
    P_MASS_S,
    P_MSTAR,
    P_RIGID,
    P_TETHER_DIAMETER,
    P_THETA_G0,
)


@nb.njit(cache=True)
def greenwich_angle(t, prm):
    """theta_g(t) = theta_g0 + omega_E t [rad]."""
    return prm[P_THETA_G0] + OMEGA_EARTH * t


@nb.njit(cache=True)
def _year_days(year):
    leap = (year % 4 == 0 and year % 100 != 0) or year % 400 == 0
    return 366.0 if leap else 365.0


@nb.njit(cache=True)
def day_and_second(t, prm):
    """MSIS day of year and UT seconds at simulation time t (years roll over).

    The seconds are kept exact (pymsis truncates them to whole seconds, which only moves
    the local solar time by under a second).
    """
    total = prm[P_EPOCH_SEC] + t
    days = math.floor(total / 86400.0)
    sec = total - 86400.0 * days
    doy = prm[P_EPOCH_DOY] + days
    year = int(prm[P_EPOCH_CALENDAR_YEAR])
    while doy > _year_days(year):
        doy -= _year_days(year)
        year += 1
    return doy, sec


@nb.njit(cache=True)
def field_eci(t, rx, ry, rz, gc, hc, nmax, prm):
    """Geomagnetic field [T] in ECI at an ECI position [m] and time t [s]."""
    th = greenwich_angle(t, prm)
    c = math.cos(th)
    s = math.sin(th)
    bx, by, bz = igrf_field_ecef(c * rx + s * ry, -s * rx + c * ry, rz, gc, hc, nmax)
    return c * bx - s * by, s * bx + c * by, bz


@nb.njit(cache=True)
def density_eci(t, rx, ry, rz, prm):
    """NRLMSISE-00 mass density [kg/m^3] at an ECI position, or 0 without atmosphere."""
    if prm[P_ATMOSPHERE_ON] == 0.0:
        return 0.0
    th = greenwich_angle(t, prm)
    c = math.cos(th)
    s = math.sin(th)
    doy, sec = day_and_second(t, prm)
    return density_ecef(c * rx + s * ry, -s * rx + c * ry, rz, doy, sec,
                        prm[P_F107A], prm[P_F107], prm[P_AP])


@nb.njit(cache=True)
def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@nb.njit(cache=True)
def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@nb.njit(cache=True)
def tether_vectors(theta, phi):
    """e_t, d e_t/d theta, d e_t/d phi in the orbital frame (12)."""
    ct = math.cos(theta)
    st = math.sin(theta)
    cp = math.cos(phi)
    sp = math.sin(phi)
    return (cp * ct, cp * st, sp), (-cp * st, cp * ct, 0.0), (-sp * ct, -sp * st, cp)


@nb.njit(cache=True)
def kinematics(y, b_eci, prm):
    """Position, velocity, B and v_rel (orbital frame) of a state, given B in ECI.

    Returns (r_eci, v_eci, B_orb, vrel_orb), each a 3-tuple. With P_FIELD_FIXED the
    field is the one held in the orbital frame by the parameters instead.
    """
    r, v = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
    ex, ey, ez = orbital_frame(r[0], r[1], r[2], v[0], v[1], v[2])
    if prm[P_FIELD_FIXED] != 0.0:
        b_orb = (prm[P_BFIX_X], prm[P_BFIX_Y], prm[P_BFIX_Z])
    else:
        b_orb = (_dot(b_eci, ex), _dot(b_eci, ey), _dot(b_eci, ez))
    # Atmosphere co-rotating with the Earth: v_rel = v - omega_E Z x r.
    vr = (v[0] + OMEGA_EARTH * r[1], v[1] - OMEGA_EARTH * r[0], v[2])
    vrel_orb = (_dot(vr, ex), _dot(vr, ey), _dot(vr, ez))
    return r, v, b_orb, vrel_orb


@nb.njit(cache=True)
def switch_terms(theta, phi, b_orb):
    """b_theta, b_phi = (e_t x B) . d e_t/dq [T] (section 8), and e_t x B."""
    et, dth, dph = tether_vectors(theta, phi)
    exb = _cross(et, b_orb)
    return _dot(exb, dth), _dot(exb, dph), exb


@nb.njit(cache=True)
def motional_emf(theta, phi, b_orb, vrel_orb):
    """E_m = (v_rel x B) . e_t [V/m] (section 7)."""
    et, _, _ = tether_vectors(theta, phi)
    return _dot(_cross(vrel_orb, b_orb), et)


@nb.njit(cache=True)
def j2_acceleration(p, f, g, h, k, L):
    """J2 perturbing acceleration in RSW (A5) [m/s^2]."""
    cL = math.cos(L)
    sL = math.sin(L)
    w = 1.0 + f * cL + g * sL
    r = p / w
    s2 = 1.0 + h * h + k * k
    c = MU_EARTH * J2 * R_EARTH * R_EARTH / (r * r * r * r)
    q = h * sL - k * cL
    ax = -1.5 * c * (1.0 - 12.0 * q * q / (s2 * s2))
    ay = -12.0 * c * q * (h * cL + k * sL) / (s2 * s2)
    az = -6.0 * c * (1.0 - h * h - k * k) * q / (s2 * s2)
    return ax, ay, az


@nb.njit(cache=True)
def rhs(y, current, rho, b_eci, prm, dy):
    """dy/dt of the full model into dy (10,).

    current [A] along e_t (from M to S), rho [kg/m^3] the density and b_eci [T] the
    geomagnetic field in ECI to use at this state (the caller evaluates both).
    """
    p, f, g, h, k, L = y[0], y[1], y[2], y[3], y[4], y[5]
    theta, phi, thd, phd = y[6], y[7], y[8], y[9]
    r, v, b_orb, vrel = kinematics(y, b_eci, prm)
    length = prm[P_LENGTH]
    m = prm[P_MASS]
    et, dth, dph = tether_vectors(theta, phi)
    exb = _cross(et, b_orb)

    # Lorentz force on the tether (10) and torques (11): Q = C_m (e_t x B) . de_t/dq.
    il = current * length
    fx, fy, fz = il * exb[0], il * exb[1], il * exb[2]
    cm = (prm[P_MASS_M] - prm[P_MASS_S]) * length * length * current / (2.0 * m)
    q_theta = cm * _dot(exb, dth)
    q_phi = cm * _dot(exb, dph)

    # Drag on M, S and the tether (13), (14), (A4), all along -v_rel.
    if rho > 0.0:
        vm = math.sqrt(_dot(vrel, vrel))
        cos_t = _dot(et, vrel) / vm
        sin2 = 1.0 - cos_t * cos_t
        area_t = prm[P_TETHER_DIAMETER] * length * math.sqrt(sin2 if sin2 > 0.0 else 0.0)
        a_m = prm[P_AREA_M]
        a_s = prm[P_AREA_S]
        qd = 0.5 * rho * prm[P_CD] * vm
        area = a_m + a_s + area_t
        fx -= qd * area * vrel[0]
        fy -= qd * area * vrel[1]
        fz -= qd * area * vrel[2]
        d_m = prm[P_LEVER_M]
        lever = -d_m * a_m + prm[P_LEVER_S] * a_s + (0.5 * length - d_m) * area_t
        q_theta -= qd * lever * _dot(vrel, dth)
        q_phi -= qd * lever * _dot(vrel, dph)

    dx, dyy, dz = fx / m, fy / m, fz / m
    if prm[P_J2_ON] != 0.0:
        jx, jy, jz = j2_acceleration(p, f, g, h, k, L)
        dx += jx
        dyy += jy
        dz += jz

    # Gauss equations in modified equinoctial elements (2), (3).
    cL = math.cos(L)
    sL = math.sin(L)
    w = 1.0 + f * cL + g * sL
    s2 = 1.0 + h * h + k * k
    spm = math.sqrt(p / MU_EARTH)
    q = h * sL - k * cL
    dy[0] = 2.0 * p / w * spm * dyy
    dy[1] = spm * (dx * sL + ((w + 1.0) * cL + f) * dyy / w - q * g * dz / w)
    dy[2] = spm * (-dx * cL + ((w + 1.0) * sL + g) * dyy / w + q * f * dz / w)
    dy[3] = spm * s2 * dz * cL / (2.0 * w)
    dy[4] = spm * s2 * dz * sL / (2.0 * w)
    omega_o = math.sqrt(MU_EARTH * p) * (w / p) ** 2
    dy[5] = omega_o + spm * q * dz / w

    # Libration (8), with alpha = d omega_O / dt (9).
    alpha = -2.0 * (f * sL - g * cL) * omega_o * omega_o / w
    rr = p / w
    n2 = MU_EARTH / (rr * rr * rr)
    mstar_l2 = prm[P_MSTAR] * length * length
    cp = math.cos(phi)
    sp = math.sin(phi)
    st = math.sin(theta)
    ct = math.cos(theta)
    dy[6] = thd
    dy[7] = phd
    dy[8] = (-alpha + 2.0 * (thd + omega_o) * phd * sp / cp - 3.0 * n2 * st * ct
             + q_theta / (mstar_l2 * cp * cp))
    dy[9] = (-((thd + omega_o) ** 2 + 3.0 * n2 * ct * ct) * sp * cp + q_phi / mstar_l2)
    if prm[P_RIGID] != 0.0:
        # The rigid-tether reference: the tether held along the local vertical.
        dy[6] = 0.0
        dy[7] = 0.0
        dy[8] = 0.0
        dy[9] = 0.0


@nb.njit(cache=True)
def predicted_position(r, v, acc, tau):
    """Position after tau seconds: two-body f and g series to fourth order, plus the
    perturbing acceleration acc (ECI) held: r(tau) ~ F r + G v + acc tau^2 / 2.

    It places the field and density evaluations of a control period ahead of the
    integration; over 60 s its error is well under a metre.
    """
    rm2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2]
    u = MU_EARTH / (rm2 * math.sqrt(rm2))
    p = (r[0] * v[0] + r[1] * v[1] + r[2] * v[2]) / rm2
    q = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / rm2 - u
    t2 = tau * tau
    t3 = t2 * tau
    t4 = t3 * tau
    ff = 1.0 - 0.5 * u * t2 + 0.5 * u * p * t3 + u * (3.0 * q - 15.0 * p * p + u) * t4 / 24.0
    gg = tau - u * t3 / 6.0 + 0.25 * u * p * t4
    return (ff * r[0] + gg * v[0] + 0.5 * acc[0] * t2,
            ff * r[1] + gg * v[1] + 0.5 * acc[1] * t2,
            ff * r[2] + gg * v[2] + 0.5 * acc[2] * t2)


@nb.njit(cache=True)
def j2_acceleration_eci(y, r, v, prm):
    """The J2 acceleration (zero when J2 is off) in ECI axes."""
    if prm[P_J2_ON] == 0.0:
        return 0.0, 0.0, 0.0
    jx, jy, jz = j2_acceleration(y[0], y[1], y[2], y[3], y[4], y[5])
    ex, ey, ez = orbital_frame(r[0], r[1], r[2], v[0], v[1], v[2])
    return (jx * ex[0] + jy * ey[0] + jz * ez[0], jx * ex[1] + jy * ey[1] + jz * ez[1],
            jx * ex[2] + jy * ey[2] + jz * ez[2])


@nb.njit(cache=True)
def lorentz_power(current, length, emf):
    """F_L . v_rel = -I l E_m [W] (18)."""
    return -current * length * emf
