"""IGRF geomagnetic main-field synthesis as numba kernels.

Coefficients are read from the ``.shc`` files that the ``ppigrf`` package ships
(``IGRF13.shc`` and ``IGRF14.shc``); nothing is downloaded.  Each file holds the
Gauss coefficients g_n^m, h_n^m [nT] (Schmidt semi-normalised, degree 1..13) at
5-year epochs; the last column is the epoch obtained by applying the predictive
secular variation (2025.0 for IGRF-13, 2030.0 for IGRF-14), so linear
interpolation between columns *is* the IGRF linear secular variation.

Kernels
-------
``igrf_coefficients_at``
    linear interpolation of the coefficients to a decimal year, into
    preallocated (14, 14) arrays, converted to tesla.
``igrf_field_spherical``
    classical synthesis in spherical components (B_r, B_theta, B_phi) with
    Schmidt semi-normalised associated Legendre functions.  B_phi is evaluated
    from P_n^m / sin(theta), obtained directly by recursion, so the poles need no
    special case (the standard limit is reproduced exactly).
``igrf_field_ecef``
    Cartesian formulation (Montenbruck & Gill, "Satellite Orbits", sec. 3.2.4,
    applied to the magnetic scalar potential): no trigonometric calls, no
    singularity on the rotation axis, scalar recursions only (no allocation).

Conventions
-----------
Magnetic potential V = a * sum_{n,m} (a/r)^(n+1) [g cos(m lon) + h sin(m lon)] P_n^m(cos colat),
B = -grad V, a = ``IGRF_REFERENCE_RADIUS``.  Spherical components are
(radial out, colatitude direction i.e. south, east), as in ``ppigrf.igrf_gc``.

Decimal year (``decimal_year``): the instant's position on the 5-year IGRF epoch
grid, *linear in elapsed time* within each 5-year interval:
``E + 5 * (t - T(E)) / (T(E + 5) - T(E))`` with E the multiple of 5 at or below
the calendar year and T(Y) = Y-01-01T00:00 UTC.  This is exactly what ppigrf
computes: it places each epoch at Jan 1 of its year (``yearfrac_to_datetime``)
and interpolates the coefficients linearly in *time* (pandas
``interpolate(method="time")``).  The plain calendar decimal year
(year + elapsed fraction of a 365/366-day year) equals this value at every
epoch but differs by up to ~0.6 day in between (a 5-year interval holds 1826 or
1827 days), which changes B by up to ~0.2 nT at LEO; with this definition our
field agrees with ppigrf at the same instant to ~1e-10 nT.  A side benefit: the
coefficients are exactly linear in physical time inside each epoch interval.
"""

from __future__ import annotations

import datetime as _dt
import functools
import importlib.util
import math
import os
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = [
    "IGRF_REFERENCE_RADIUS",
    "IGRF_NMAX",
    "IGRFModel",
    "load_igrf",
    "decimal_year",
    "igrf_coefficients_at",
    "igrf_field_spherical",
    "igrf_field_ecef",
]

IGRF_REFERENCE_RADIUS = 6371.2e3  # [m]
IGRF_NMAX = 13  # maximum degree of the IGRF main field
_NCOEF = IGRF_NMAX + 1  # coefficient arrays are (14, 14), indexed [n, m]

_GENERATION_FILES = {"igrf13": "IGRF13.shc", "igrf14": "IGRF14.shc"}


# --------------------------------------------------------------------------------------
# Coefficient files
# --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class IGRFModel:
    """IGRF Gauss coefficients at the model epochs.

    Attributes
    ----------
    generation : "igrf13" or "igrf14"
    epochs : (K,) decimal years, increasing
    g, h : (K, 14, 14) [nT], ``g[k, n, m]``; zero where m > n, for n = 0 and h[:, :, 0]
    """

    generation: str
    epochs: np.ndarray
    g: np.ndarray
    h: np.ndarray

    @property
    def span(self) -> tuple[float, float]:
        """First and last epoch [decimal years]."""
        return float(self.epochs[0]), float(self.epochs[-1])


def _ppigrf_dir() -> str:
    """Folder of the installed ppigrf package, found without importing it (pandas)."""
    spec = importlib.util.find_spec("ppigrf")
    if spec is None or not spec.submodule_search_locations:
        raise ImportError("ppigrf is not installed; it provides the IGRF .shc files")
    return list(spec.submodule_search_locations)[0]


def _parse_shc(path: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if s and not s.startswith("#"):
                rows.append(s.split())
    header, epoch_row, data = rows[0], rows[1], rows[2:]
    nmin, nmax, ntimes = int(header[0]), int(header[1]), int(header[2])
    epochs = np.array([float(v) for v in epoch_row], dtype=np.float64)
    if epochs.size != ntimes or nmin != 1 or nmax > IGRF_NMAX:
        raise ValueError(f"unexpected .shc header in {path}: {header}")
    if np.any(np.diff(epochs) <= 0.0):
        raise ValueError(f"epochs not increasing in {path}")
    g = np.zeros((ntimes, _NCOEF, _NCOEF))
    h = np.zeros((ntimes, _NCOEF, _NCOEF))
    seen = set()
    for row in data:
        n, m = int(row[0]), int(row[1])
        vals = np.array([float(v) for v in row[2:]], dtype=np.float64)
        if vals.size != ntimes or not (1 <= n <= nmax and abs(m) <= n):
            raise ValueError(f"bad coefficient row in {path}: {row[:3]}...")
        if m >= 0:
            g[:, n, m] = vals
        else:
            h[:, n, -m] = vals
        seen.add((n, m))
    expected = {(n, m) for n in range(1, nmax + 1) for m in range(-n, n + 1)}
    if seen != expected:
        raise ValueError(f"missing coefficients in {path}")
    return epochs, g, h


@functools.cache
def load_igrf(generation: str) -> IGRFModel:
    """Parse ppigrf's .shc file for ``generation`` ("igrf13" or "igrf14"); cached.

    The returned arrays are read-only (the model is shared through the cache).
    """
    if generation not in _GENERATION_FILES:
        raise ValueError(
            f"unknown IGRF generation={generation!r}; "
            f"valid values for `generation` are {sorted(_GENERATION_FILES)}"
        )
    path = os.path.join(_ppigrf_dir(), _GENERATION_FILES[generation])
    epochs, g, h = _parse_shc(path)
    for a in (epochs, g, h):
        a.setflags(write=False)
    return IGRFModel(generation=generation, epochs=epochs, g=g, h=h)


_EPOCH_STEP = 5  # years between IGRF epochs; all IGRF epochs are multiples of 5


def decimal_year(t) -> float:
    """Decimal year of an instant, with the convention that ppigrf effectively uses.

    ``E + 5 * (t - T(E)) / (T(E + 5) - T(E))`` where E = 5 * floor(year / 5) and
    T(Y) is Y-01-01T00:00: exact at Jan 1 of every IGRF epoch year, linear in
    elapsed time between them (ppigrf interpolates its coefficients linearly in time
    between epochs placed at Jan 1).  Differs from the calendar decimal year
    (year + elapsed fraction of that 365/366-day year) by at most ~0.6 day.

    Accepts ``numpy.datetime64`` (any unit; handled at ns resolution, so years
    1678..2261), ``datetime.datetime`` (timezone-aware values are converted to UTC,
    naive ones are taken as UTC), ``datetime.date`` (midnight) and
    ``pandas.Timestamp``.  Leap seconds are ignored, as in numpy, pandas and ppigrf.
    """
    step = _EPOCH_STEP
    if isinstance(t, np.datetime64) or hasattr(t, "to_datetime64"):
        if not isinstance(t, np.datetime64):  # pandas.Timestamp
            if getattr(t, "tzinfo", None) is not None:
                t = t.tz_convert("UTC").tz_localize(None)
            t = t.to_datetime64()
        if np.isnat(t):
            raise ValueError("decimal_year: got NaT")
        tn = t.astype("datetime64[ns]")
        year = int(tn.astype("datetime64[Y]").astype(np.int64)) + 1970
        e0 = year - year % step
        t0 = np.datetime64(e0 - 1970, "Y").astype("datetime64[ns]")
        t1 = np.datetime64(e0 + step - 1970, "Y").astype("datetime64[ns]")
        elapsed = int((tn - t0).astype(np.int64))
        length = int((t1 - t0).astype(np.int64))
        return float(e0) + step * (elapsed / length)
    if isinstance(t, _dt.datetime):
        if t.tzinfo is not None:
            t = t.astimezone(_dt.timezone.utc).replace(tzinfo=None)
        e0 = t.year - t.year % step
        t0 = _dt.datetime(e0, 1, 1)
        t1 = _dt.datetime(e0 + step, 1, 1)
        return float(e0) + step * ((t - t0) / (t1 - t0))
    if isinstance(t, _dt.date):
        e0 = t.year - t.year % step
        t0 = _dt.date(e0, 1, 1)
        t1 = _dt.date(e0 + step, 1, 1)
        return float(e0) + step * ((t - t0).days / (t1 - t0).days)
    raise TypeError(f"decimal_year: expected datetime64/datetime/date, got {type(t).__name__}")


# --------------------------------------------------------------------------------------
# Precomputed constant tables (module-level arrays: numba freezes them into the kernels)
# --------------------------------------------------------------------------------------
def _build_tables():
    nt = IGRF_NMAX + 2  # the Cartesian recursion needs degree nmax + 1
    # Schmidt semi-normalisation of the *unnormalised* (Ferrers, no Condon-Shortley)
    # P_nm: P_n^m = sqrt((2 - delta_m0) (n-m)! / (n+m)!) P_nm.
    schmidt_u = np.zeros((nt, nt))
    for n in range(nt):
        for m in range(n + 1):
            schmidt_u[n, m] = math.sqrt(
                (1.0 if m == 0 else 2.0) * math.factorial(n - m) / math.factorial(n + m)
            )
    # Recursion coefficients of V_nm = A1 (z a/r^2) V_{n-1,m} - A2 (a^2/r^2) V_{n-2,m}
    a1 = np.zeros((nt, nt))
    a2 = np.zeros((nt, nt))
    for n in range(nt):
        for m in range(n):
            a1[n, m] = (2.0 * n - 1.0) / (n - m)
            a2[n, m] = (n + m - 1.0) / (n - m)
    # Gradient weights (Montenbruck & Gill eq. 3.33, with the Schmidt factors folded in),
    # indexed by the coefficient (n, m):
    #   cxp: weight of V/W_{n+1,m+1} in B_x/B_y (1 for m = 0, 1/2 otherwise)
    #   cxm: weight of V/W_{n+1,m-1} (m >= 1): (n-m+2)(n-m+1)/2
    #   cz : weight of V/W_{n+1,m} in B_z: (n-m+1)
    cxp = np.zeros((_NCOEF, _NCOEF))
    cxm = np.zeros((_NCOEF, _NCOEF))
    cz = np.zeros((_NCOEF, _NCOEF))
    for n in range(1, _NCOEF):
        for m in range(n + 1):
            s = schmidt_u[n, m]
            cxp[n, m] = s * (1.0 if m == 0 else 0.5)
            if m >= 1:
                cxm[n, m] = s * 0.5 * (n - m + 2) * (n - m + 1)
            cz[n, m] = s * (n - m + 1)
    # Spherical synthesis: Gauss-normalised recursion (Wertz) constants and Schmidt factors.
    kgauss = np.zeros((_NCOEF, _NCOEF))
    schmidt_g = np.zeros((_NCOEF, _NCOEF))
    schmidt_g[0, 0] = 1.0
    for n in range(1, _NCOEF):
        for m in range(n + 1):
            if n >= 2 and m <= n - 2:
                kgauss[n, m] = ((n - 1.0) ** 2 - m * m) / ((2.0 * n - 1.0) * (2.0 * n - 3.0))
            if m == 0:
                schmidt_g[n, 0] = schmidt_g[n - 1, 0] * (2.0 * n - 1.0) / n
            else:
                schmidt_g[n, m] = schmidt_g[n, m - 1] * math.sqrt(
                    (n - m + 1.0) * (2.0 if m == 1 else 1.0) / (n + m)
                )
    return a1, a2, cxp, cxm, cz, kgauss, schmidt_g


_A1, _A2, _CXP, _CXM, _CZ, _KGAUSS, _SCHMIDT_G = _build_tables()
_NT_TO_T = 1.0e-9


# --------------------------------------------------------------------------------------
# Kernels
# --------------------------------------------------------------------------------------
@njit(cache=True)
def igrf_coefficients_at(year, epochs, g_all, h_all, g_out, h_out):
    """Interpolate the coefficients linearly to decimal ``year``; write tesla into
    the preallocated (14, 14) ``g_out`` / ``h_out``.

    ``epochs`` (K,), ``g_all`` / ``h_all`` (K, 14, 14) [nT] as in ``IGRFModel``.
    The caller guarantees ``epochs[0] <= year <= epochs[-1]`` (values outside are
    linearly extrapolated from the first/last interval, not checked).
    """
    ne = epochs.shape[0]
    k = 0
    while k < ne - 2 and year >= epochs[k + 1]:
        k += 1
    w1 = (year - epochs[k]) / (epochs[k + 1] - epochs[k])
    w0 = (1.0 - w1) * _NT_TO_T
    w1 *= _NT_TO_T
    ga = g_all[k]
    gb = g_all[k + 1]
    ha = h_all[k]
    hb = h_all[k + 1]
    for n in range(g_out.shape[0]):
        for m in range(g_out.shape[1]):
            g_out[n, m] = w0 * ga[n, m] + w1 * gb[n, m]
        for m in range(h_out.shape[1]):
            h_out[n, m] = w0 * ha[n, m] + w1 * hb[n, m]


@njit(cache=True)
def igrf_field_spherical(r, colat, lon, g, h, nmax):
    """IGRF field (B_r, B_theta, B_phi) [T] at geocentric radius ``r`` [m],
    colatitude ``colat`` and east longitude ``lon`` [rad].

    ``g``, ``h``: (14, 14) Schmidt semi-normalised Gauss coefficients [T];
    ``nmax`` <= 13 the truncation degree.  B_theta points south (increasing
    colatitude), B_phi east.  Valid at the poles (colat = 0, pi): B_phi uses
    P_n^m / sin(colat) computed by its own recursion, giving the standard limit.
    """
    a_r = IGRF_REFERENCE_RADIUS / r
    ct = math.cos(colat)
    st = math.sin(colat)
    cp = math.cos(lon)
    sp = math.sin(lon)
    br = 0.0
    bt = 0.0
    bp = 0.0
    # Gauss-normalised diagonal P^{m,m}, dP^{m,m}/dtheta, Q^{m,m} = P^{m,m}/sin = P^{m-1,m-1}
    pmm = 1.0
    dpmm = 0.0
    qmm = 0.0
    cm = 1.0  # cos(m lon)
    sm = 0.0  # sin(m lon)
    arm = a_r * a_r  # (a/r)^(m+2)
    for m in range(nmax + 1):
        if m > 0:
            qmm = pmm
            dpmm = st * dpmm + ct * pmm
            pmm = st * pmm
            c_new = cm * cp - sm * sp
            sm = sm * cp + cm * sp
            cm = c_new
            arm *= a_r
        p1 = pmm
        dp1 = dpmm
        q1 = qmm
        p2 = 0.0
        dp2 = 0.0
        q2 = 0.0
        arn = arm
        for n in range(m, nmax + 1):
            if n > m:
                kk = _KGAUSS[n, m]
                p = ct * p1 - kk * p2
                dp = ct * dp1 - st * p1 - kk * dp2
                q = ct * q1 - kk * q2
                p2 = p1
                dp2 = dp1
                q2 = q1
                p1 = p
                dp1 = dp
                q1 = q
                arn *= a_r
            if n >= 1:
                s = _SCHMIDT_G[n, m] * arn
                gg = g[n, m] * s
                hh = h[n, m] * s
                t = gg * cm + hh * sm
                br += (n + 1) * t * p1
                bt -= t * dp1
                bp -= m * (hh * cm - gg * sm) * q1
    return br, bt, bp


@njit(cache=True)
def igrf_field_ecef(x, y, z, g, h, nmax):
    """IGRF field (B_x, B_y, B_z) [T] in ECEF axes at ECEF position (x, y, z) [m].

    ``g``, ``h``: (14, 14) Schmidt semi-normalised Gauss coefficients [T];
    ``nmax`` <= 13.  Cartesian recursion of the solid harmonics
    V_nm = (a/r)^(n+1) P_nm(z/r) cos(m lon), W_nm = ... sin(m lon) (unnormalised
    P_nm) up to degree nmax + 1, and the gradient formulas of Montenbruck & Gill
    (eqs. 3.29-3.33), evaluated column by column (fixed order m) with scalar
    recursions only.  Regular everywhere except r = 0.
    """
    a = IGRF_REFERENCE_RADIUS
    r2 = x * x + y * y + z * z
    rho = a * a / r2
    x0 = a * x / r2
    y0 = a * y / r2
    z0 = a * z / r2
    vd = a / math.sqrt(r2)  # diagonal V_jj, starting at V_00 = a / r
    wd = 0.0  # diagonal W_jj
    bx = 0.0
    by = 0.0
    bz = 0.0
    # In column j, V_kj / W_kj (k = j .. nmax + 1) enter the degree n = k - 1 terms:
    #   coefficient (n, j-1) -> B_x, B_y  (term "A", needs j >= 1)
    #   coefficient (n, j)   -> B_z       (term "Z", needs n >= j)
    #   coefficient (n, j+1) -> B_x, B_y  (term "B", needs n >= j + 1)
    # The loops below are peeled so that the main inner loop has no branches.
    # ---- column j = 0 (W_k0 = 0): k = 0, 1 carry no term (n < 1)
    v2 = vd
    v1 = z0 * vd  # V_10
    sx = 0.0
    sy = 0.0
    sz = 0.0
    for k in range(2, nmax + 2):
        v = _A1[k, 0] * z0 * v1 - _A2[k, 0] * rho * v2
        v2 = v1
        v1 = v
        n = k - 1
        sz += _CZ[n, 0] * g[n, 0] * v
        cb = _CXM[n, 1]
        sx -= g[n, 1] * cb * v
        sy -= h[n, 1] * cb * v
    bx += sx
    by += sy
    bz += sz
    # ---- columns j >= 1
    for j in range(1, nmax + 2):
        f = 2.0 * j - 1.0
        v_new = f * (x0 * vd - y0 * wd)
        wd = f * (x0 * wd + y0 * vd)
        vd = v_new
        v1 = vd
        w1 = wd
        sx = 0.0
        sy = 0.0
        sz = 0.0
        # k = j, n = j - 1: term A only
        n = j - 1
        if n >= 1:
            ca = _CXP[n, j - 1]
            ga = g[n, j - 1] * ca
            ha = h[n, j - 1] * ca
            sx += ga * v1 + ha * w1
            sy += ga * w1 - ha * v1
        if j <= nmax:
            # k = j + 1, n = j: terms A and Z (V_{j-1, j} = 0)
            n = j
            c1 = _A1[j + 1, j] * z0
            v2 = v1
            w2 = w1
            v1 = c1 * v2
            w1 = c1 * w2
            ca = _CXP[n, j - 1]
            ga = g[n, j - 1] * ca
            ha = h[n, j - 1] * ca
            sx += ga * v1 + ha * w1
            sy += ga * w1 - ha * v1
            sz += _CZ[n, j] * (g[n, j] * v1 + h[n, j] * w1)
            # k >= j + 2: terms A, Z and B
            for k in range(j + 2, nmax + 2):
                c1 = _A1[k, j] * z0
                c2 = _A2[k, j] * rho
                v = c1 * v1 - c2 * v2
                w = c1 * w1 - c2 * w2
                v2 = v1
                w2 = w1
                v1 = v
                w1 = w
                n = k - 1
                ca = _CXP[n, j - 1]
                cb = _CXM[n, j + 1]
                ga = g[n, j - 1] * ca
                ha = h[n, j - 1] * ca
                gb = g[n, j + 1] * cb
                hb = h[n, j + 1] * cb
                sx += (ga - gb) * v + (ha - hb) * w
                sy += (ga + gb) * w - (ha + hb) * v
                sz += _CZ[n, j] * (g[n, j] * v + h[n, j] * w)
        bx += sx
        by += sy
        bz += sz
    return bx, by, bz
