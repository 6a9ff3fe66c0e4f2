"""Orbit element conversions: modified equinoctial <-> classical <-> Cartesian (ECI).

Modified equinoctial elements (p, f, g, h, k, L) as in MODEL.md section 3 (Walker et
al. 1985). Angles in radians, lengths in metres. Scalar kernels return tuples so the
hot loop allocates nothing.
"""

import math

import numba as nb


@nb.njit(cache=True)
def classical_to_mee(a, e, i, raan, argp, nu):
    """(p, f, g, h, k, L) of classical elements (MODEL.md section 3)."""
    p = a * (1.0 - e * e)
    f = e * math.cos(argp + raan)
    g = e * math.sin(argp + raan)
    t = math.tan(0.5 * i)
    h = t * math.cos(raan)
    k = t * math.sin(raan)
    L = raan + argp + nu
    return p, f, g, h, k, L


@nb.njit(cache=True)
def mee_to_classical(p, f, g, h, k, L):
    """(a, e, i, raan, argp, nu); raan and argp are 0 where they are undefined."""
    e = math.sqrt(f * f + g * g)
    a = p / (1.0 - e * e)
    i = 2.0 * math.atan(math.sqrt(h * h + k * k))
    raan = math.atan2(k, h)
    lon_peri = math.atan2(g, f)
    argp = lon_peri - raan
    nu = L - lon_peri
    return a, e, i, raan, argp, nu


@nb.njit(cache=True)
def mee_to_rv(p, f, g, h, k, L, mu):
    """ECI position [m] and velocity [m/s] as two 3-tuples."""
    cL = math.cos(L)
    sL = math.sin(L)
    alpha2 = h * h - k * k
    s2 = 1.0 + h * h + k * k
    w = 1.0 + f * cL + g * sL
    r = p / w
    rs = r / s2
    rx = rs * (cL + alpha2 * cL + 2.0 * h * k * sL)
    ry = rs * (sL - alpha2 * sL + 2.0 * h * k * cL)
    rz = rs * 2.0 * (h * sL - k * cL)
    c = -math.sqrt(mu / p) / s2
    vx = c * (sL + alpha2 * sL - 2.0 * h * k * cL + g - 2.0 * f * h * k + alpha2 * g)
    vy = c * (-cL + alpha2 * cL + 2.0 * h * k * sL - f + 2.0 * g * h * k + alpha2 * f)
    vz = c * (-2.0 * (h * cL + k * sL + f * h + g * k))
    return (rx, ry, rz), (vx, vy, vz)


@nb.njit(cache=True)
def rv_to_mee(rx, ry, rz, vx, vy, vz, mu):
    """Modified equinoctial elements of an ECI state (prograde set, singular at i = 180)."""
    hx = ry * vz - rz * vy
    hy = rz * vx - rx * vz
    hz = rx * vy - ry * vx
    hm = math.sqrt(hx * hx + hy * hy + hz * hz)
    p = hm * hm / mu
    ux, uy, uz = hx / hm, hy / hm, hz / hm
    k = ux / (1.0 + uz)
    h = -uy / (1.0 + uz)
    s2 = 1.0 + h * h + k * k
    # Equinoctial frame: position is r (cos L fhat + sin L ghat).
    fx, fy, fz = (1.0 - k * k + h * h) / s2, 2.0 * k * h / s2, -2.0 * k / s2
    gx, gy, gz = 2.0 * k * h / s2, (1.0 + k * k - h * h) / s2, 2.0 * h / s2
    r = math.sqrt(rx * rx + ry * ry + rz * rz)
    # Eccentricity vector v x h / mu - r / |r|.
    ex = (vy * hz - vz * hy) / mu - rx / r
    ey = (vz * hx - vx * hz) / mu - ry / r
    ez = (vx * hy - vy * hx) / mu - rz / r
    f = ex * fx + ey * fy + ez * fz
    g = ex * gx + ey * gy + ez * gz
    L = math.atan2(rx * gx + ry * gy + rz * gz, rx * fx + ry * fy + rz * fz)
    return p, f, g, h, k, L


@nb.njit(cache=True)
def orbital_frame(rx, ry, rz, vx, vy, vz):
    """Unit vectors (x radial, y along-track, z orbit normal) of the orbital frame in ECI."""
    r = math.sqrt(rx * rx + ry * ry + rz * rz)
    xx, xy, xz = rx / r, ry / r, rz / r
    hx = ry * vz - rz * vy
    hy = rz * vx - rx * vz
    hz = rx * vy - ry * vx
    hm = math.sqrt(hx * hx + hy * hy + hz * hz)
    zx, zy, zz = hx / hm, hy / hm, hz / hm
    yx = zy * xz - zz * xy
    yy = zz * xx - zx * xz
    yz = zx * xy - zy * xx
    return (xx, xy, xz), (yx, yy, yz), (zx, zy, zz)
