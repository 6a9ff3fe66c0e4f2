"""Numba port of the NRLMSISE-00 total mass density (as computed by ``pymsis`` version 0).

The reference is ``pymsis.calculate(dates, lons, lats, alts, f107s, f107as, aps,
version=0)[..., 0]``.  pymsis 0.13 wraps the original NRL Fortran (``nrlmsise00_sub.for``);
its ``pymsiscalc`` wrapper (checked in the compiled ``msis00f`` extension) calls

* ``TSELEC`` with 25 switches all equal to 1 (so SW(9) = 1: daily Ap only, and every
  cross term switch SWC(i) = 1), then ``METERS(.TRUE.)`` (SI output);
* for every point ``GTD7D`` (not ``GTD7``), i.e. the "effective total mass density for
  drag" D(6) that *includes* anomalous oxygen, with MASS = 48,
  ``IYD = 10000 + floor(doy)``, ``SEC = utsec``, ``STL = utsec/3600 + glon/15`` where a
  negative longitude is first shifted by +360 deg.  Latitude, longitude and altitude are
  passed straight through as geodetic values (no coordinate conversion in pymsis; MSIS
  treats them as geodetic and uses the latitude only through GLATF's gravity/radius and
  the spherical harmonics).

This module reproduces exactly that code path (GTD7D -> GTD7 -> GTS7 -> GLOBE7, GLOB7S,
DENSU, DNET, CCOR, CCOR2, SCALH, SPLINE/SPLINT/SPLINI, ZETA) for altitudes >= 72.5 km,
and the GTD7 lower-atmosphere branch (DENSM, GLOB7S with the PMA tables) below 72.5 km
(following the Fortran: below ZMIX = 62.5 km GTS7 only computes N2, so GLOB7S sees the
APDF of the N2 table).  The code follows D. Brodowski's C port, checked against the
Fortran where they differ (He mixing for z <= ALTL(1), not z < ALTL(1)).
The coefficient tables were taken from the ``PARM7``/``LOWER7``/``MAVG7`` common blocks
(BLOCK DATA GTD7BK) of the very binary pymsis uses, printed as the shortest decimal that
round-trips the Fortran REAL value (identical to the literals in the NRLMSISE-00 sources,
e.g. Brodowski's ``nrlmsise-00_data.c``).  The model arithmetic is done in float64 here,
whereas the Fortran uses REAL (float32), so ~1e-6 relative agreement is the limit.

Switch-dependent factors that are identically 1 with the all-ones switch vector have been
folded away (multiplying by 1.0 is exact); no species or term is dropped.  For speed, and
without changing results beyond double-precision rounding:

* ``cos(c*(v - P(k)))`` terms of GLOBE7/GLOB7S are expanded with the angle-difference
  identity, using module-level cos/sin of the constant phases ``c*P(k)`` (input
  independent) and per-call cos/sin of day, UT, local time and longitude;
* the Legendre polynomials and local-time harmonics are computed once per call (the
  Fortran caches them too), the DENSU spline below ZA once per (TINF, TLB) pair instead of
  once per DENSU call, and the species-independent part of DENSU at the evaluation altitude
  once for all species.

Time convention (same instant as pymsis): pymsis converts a ``datetime64`` ``t`` to
``doy = (t.astype('M8[D]') - t.astype('M8[Y]')).days + 1`` (1..366, integer valued) and
``sec = (t.astype('M8[s]') - t.astype('M8[D]')).seconds`` (UT seconds of day, truncated
to whole seconds), and casts all inputs to float32 before calling MSIS.
"""

import math

import numba
import numpy as np

__all__ = ["density_ecef", "ecef_to_geodetic", "nrlmsise00_density"]

_DGTR = 1.74533e-2
_DR = 1.72142e-2
_HR = 0.2618
_SR = 7.2722e-5
_RGAS = 831.4

# Node altitudes [km] (GTS7 ZN1 with ZN1(1) replaced by ZA = PDL(16,2); GTD7 ZN2, ZN3).
_ZN2 = (72.5, 55.0, 45.0, 32.5)
_ZN3 = (32.5, 20.0, 15.0, 10.0, 0.0)
_ZMIX = 62.5
# Thermal diffusion coefficients (GTS7 ALPHA) and altitude limits for mixing (GTS7 ALTL).
_ALPHA = (-0.38, 0.0, 0.0, 0.0, 0.17, 0.0, -0.38, 0.0, 0.0)
_ALTL = (200.0, 300.0, 160.0, 250.0, 240.0, 450.0, 320.0, 450.0)

# WGS84
_WGS84_A = 6378137.0
_WGS84_F = 1.0 / 298.257223563
_WGS84_B = _WGS84_A * (1.0 - _WGS84_F)
_WGS84_E2 = _WGS84_F * (2.0 - _WGS84_F)
_WGS84_EP2 = _WGS84_E2 / (1.0 - _WGS84_E2)

@numba.njit(cache=True)
def _zeta(zz, zl, re):
    return (zz - zl) * (re + zl) / (re + zz)


@numba.njit(cache=True)
def _ccor(alt, r, h1, zh):
    """Chemistry/dissociation correction (CCOR)."""
    e = (alt - zh) / h1
    if e > 70.0:
        return 1.0
    if e < -70.0:
        return math.exp(r)
    return math.exp(r / (1.0 + math.exp(e)))


@numba.njit(cache=True)
def _ccor2(alt, r, h1, zh, h2):
    """O and O2 chemistry/dissociation correction (CCOR2)."""
    e1 = (alt - zh) / h1
    e2 = (alt - zh) / h2
    if e1 > 70.0 or e2 > 70.0:
        return 1.0
    if e1 < -70.0 and e2 < -70.0:
        return math.exp(r)
    return math.exp(r / (1.0 + 0.5 * (math.exp(e1) + math.exp(e2))))


@numba.njit(cache=True)
def _scalh(alt, xm, temp, gsurf, re):
    g = gsurf / (1.0 + alt / re) ** 2
    return _RGAS * temp / (g * xm)


@numba.njit(cache=True)
def _dnet(dd, dm, zhm, xmm, xm):
    """Turbopause correction (DNET): combine diffusive and mixed densities."""
    a = zhm / (xmm - xm)
    if not (dm > 0.0 and dd > 0.0):
        if dd == 0.0 and dm == 0.0:
            dd = 1.0
        if dm == 0.0:
            return dd
        if dd == 0.0:
            return dm
    ylog = a * math.log(dm / dd)
    if ylog < -10.0:
        return dd
    if ylog > 10.0:
        return dm
    return dd * (1.0 + math.exp(ylog)) ** (1.0 / a)


@numba.njit(cache=True)
def _spline(w, ix, iy, n, yp1, ypn, iy2, iu):
    """Second derivatives of a cubic spline (SPLINE, Numerical Recipes); in-place in w."""
    if yp1 > 0.99e30:
        w[iy2] = 0.0
        w[iu] = 0.0
    else:
        w[iy2] = -0.5
        w[iu] = (3.0 / (w[ix + 1] - w[ix])) * ((w[iy + 1] - w[iy]) / (w[ix + 1] - w[ix]) - yp1)
    for i in range(1, n - 1):
        sig = (w[ix + i] - w[ix + i - 1]) / (w[ix + i + 1] - w[ix + i - 1])
        p = sig * w[iy2 + i - 1] + 2.0
        w[iy2 + i] = (sig - 1.0) / p
        w[iu + i] = (
            6.0
            * (
                (w[iy + i + 1] - w[iy + i]) / (w[ix + i + 1] - w[ix + i])
                - (w[iy + i] - w[iy + i - 1]) / (w[ix + i] - w[ix + i - 1])
            )
            / (w[ix + i + 1] - w[ix + i - 1])
            - sig * w[iu + i - 1]
        ) / p
    if ypn > 0.99e30:
        qn = 0.0
        un = 0.0
    else:
        qn = 0.5
        un = (3.0 / (w[ix + n - 1] - w[ix + n - 2])) * (
            ypn - (w[iy + n - 1] - w[iy + n - 2]) / (w[ix + n - 1] - w[ix + n - 2])
        )
    w[iy2 + n - 1] = (un - qn * w[iu + n - 2]) / (qn * w[iy2 + n - 2] + 1.0)
    for k in range(n - 2, -1, -1):
        w[iy2 + k] = w[iy2 + k] * w[iy2 + k + 1] + w[iu + k]


@numba.njit(cache=True)
def _splint(w, ix, iy, iy2, n, x):
    """Cubic spline interpolation (SPLINT)."""
    klo = 0
    khi = n - 1
    while khi - klo > 1:
        k = (khi + klo) // 2
        if w[ix + k] > x:
            khi = k
        else:
            klo = k
    h = w[ix + khi] - w[ix + klo]
    a = (w[ix + khi] - x) / h
    b = (x - w[ix + klo]) / h
    return (
        a * w[iy + klo]
        + b * w[iy + khi]
        + ((a * a * a - a) * w[iy2 + klo] + (b * b * b - b) * w[iy2 + khi]) * h * h / 6.0
    )


@numba.njit(cache=True)
def _splini(w, ix, iy, iy2, n, x):
    """Integral of the cubic spline from xa[0] to x (SPLINI)."""
    yi = 0.0
    klo = 0
    khi = 1
    while x > w[ix + klo] and khi < n:
        xx = x
        if khi < n - 1:
            if x < w[ix + khi]:
                xx = x
            else:
                xx = w[ix + khi]
        h = w[ix + khi] - w[ix + klo]
        a = (w[ix + khi] - xx) / h
        b = (xx - w[ix + klo]) / h
        a2 = a * a
        b2 = b * b
        yi += (
            (1.0 - a2) * w[iy + klo] / 2.0
            + b2 * w[iy + khi] / 2.0
            + (
                (-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * w[iy2 + klo]
                + (b2 * b2 / 4.0 - b2 / 2.0) * w[iy2 + khi]
            )
            * h
            * h
            / 6.0
        ) * h
        klo += 1
        khi += 1
    return yi


@numba.njit(cache=True)
def _globe7(p, c, plg, df, dfa, ap, trig):
    """G(L) function of the upper thermosphere (GLOBE7), daily-Ap mode, all switches on.

    ``c`` holds the input-independent cos/sin of the phase constants of ``p`` (see
    ``_phase_consts``) and ``trig`` the per-evaluation cos/sin of day, local time,
    longitude and UT (see ``nrlmsise00_density``), so that e.g.
    ``cos(DR*(DAY - P(14))) = cos(DR*DAY)*cos(DR*P(14)) + sin(DR*DAY)*sin(DR*P(14))``
    needs no trigonometric call here (identical up to double-precision rounding).
    Returns (G(L) value, APDF) -- APDF is the LPOLY common variable used by GLOB7S.
    """
    (stloc, ctloc, s2tloc, c2tloc, s3tloc, c3tloc, clong, slong,
     cday, sday, c2day, s2day, csec, ssec, csl2, ssl2) = trig  # fmt: skip
    cd14 = cday * c[0] + sday * c[1]
    cd18 = c2day * c[2] + s2day * c[3]
    cd32 = cday * c[4] + sday * c[5]
    cd39 = c2day * c[6] + s2day * c[7]

    # F10.7 effect
    t0 = p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * dfa * dfa
    f1 = 1.0 + (p[47] * dfa + p[19] * df + p[20] * df * df)
    f2 = 1.0 + (p[49] * dfa + p[19] * df + p[20] * df * df)
    # time independent
    t1 = (p[1] * plg[0, 2] + p[2] * plg[0, 4] + p[22] * plg[0, 6]) + (
        p[14] * plg[0, 2]
    ) * dfa + p[26] * plg[0, 1]
    # symmetrical annual
    t2 = p[18] * cd32
    # symmetrical semiannual
    t3 = (p[15] + p[16] * plg[0, 2]) * cd18
    # asymmetrical annual
    t4 = f1 * (p[9] * plg[0, 1] + p[10] * plg[0, 3]) * cd14
    # asymmetrical semiannual
    t5 = p[37] * plg[0, 1] * cd39
    # diurnal
    t71 = (p[11] * plg[1, 2]) * cd14
    t72 = (p[12] * plg[1, 2]) * cd14
    t6 = f2 * (
        (p[3] * plg[1, 1] + p[4] * plg[1, 3] + p[27] * plg[1, 5] + t71) * ctloc
        + (p[6] * plg[1, 1] + p[7] * plg[1, 3] + p[28] * plg[1, 5] + t72) * stloc
    )
    # semidiurnal
    t81 = (p[23] * plg[2, 3] + p[35] * plg[2, 5]) * cd14
    t82 = (p[33] * plg[2, 3] + p[36] * plg[2, 5]) * cd14
    t7 = f2 * (
        (p[5] * plg[2, 2] + p[41] * plg[2, 4] + t81) * c2tloc
        + (p[8] * plg[2, 2] + p[42] * plg[2, 4] + t82) * s2tloc
    )
    # terdiurnal
    t13 = f2 * (
        (p[39] * plg[3, 3] + (p[93] * plg[3, 4] + p[46] * plg[3, 6]) * cd14) * s3tloc
        + (p[40] * plg[3, 3] + (p[94] * plg[3, 4] + p[48] * plg[3, 6]) * cd14) * c3tloc
    )
    # magnetic activity based on daily ap
    apd = ap - 4.0
    p44 = p[43]
    p45 = p[44]
    if p44 < 0.0:
        p44 = 1.0e-5
    apdf = apd + (p45 - 1.0) * (apd + (math.exp(-p44 * apd) - 1.0) / p44)
    t8 = apdf * (
        p[32]
        + p[45] * plg[0, 2]
        + p[34] * plg[0, 4]
        + (p[100] * plg[0, 1] + p[101] * plg[0, 3] + p[102] * plg[0, 5]) * cd14
        + (p[121] * plg[1, 1] + p[122] * plg[1, 3] + p[123] * plg[1, 5])
        * (ctloc * c[8] + stloc * c[9])
    )
    # longitudinal
    t10 = (1.0 + p[80] * dfa) * (
        (
            p[64] * plg[1, 2]
            + p[65] * plg[1, 4]
            + p[66] * plg[1, 6]
            + p[103] * plg[1, 1]
            + p[104] * plg[1, 3]
            + p[105] * plg[1, 5]
            + (p[109] * plg[1, 1] + p[110] * plg[1, 3] + p[111] * plg[1, 5]) * cd14
        )
        * clong
        + (
            p[90] * plg[1, 2]
            + p[91] * plg[1, 4]
            + p[92] * plg[1, 6]
            + p[106] * plg[1, 1]
            + p[107] * plg[1, 3]
            + p[108] * plg[1, 5]
            + (p[112] * plg[1, 1] + p[113] * plg[1, 3] + p[114] * plg[1, 5]) * cd14
        )
        * slong
    )
    # ut and mixed ut, longitude
    t11 = (
        (1.0 + p[95] * plg[0, 1])
        * (1.0 + p[81] * dfa)
        * (1.0 + p[119] * plg[0, 1] * cd14)
        * (
            (p[68] * plg[0, 1] + p[69] * plg[0, 3] + p[70] * plg[0, 5])
            * (csec * c[14] + ssec * c[15])
        )
    )
    t11 += (
        (p[76] * plg[2, 3] + p[77] * plg[2, 5] + p[78] * plg[2, 7])
        * (csl2 * c[16] + ssl2 * c[17])
        * (1.0 + p[137] * dfa)
    )
    # ut, longitude magnetic activity
    t12 = (
        apdf
        * (1.0 + p[120] * plg[0, 1])
        * (
            (p[60] * plg[1, 2] + p[61] * plg[1, 4] + p[62] * plg[1, 6])
            * (clong * c[10] + slong * c[11])
        )
        + apdf
        * (p[115] * plg[1, 1] + p[116] * plg[1, 3] + p[117] * plg[1, 5])
        * cd14
        * (clong * c[12] + slong * c[13])
        + apdf
        * (p[83] * plg[0, 1] + p[84] * plg[0, 3] + p[85] * plg[0, 5])
        * (csec * c[18] + ssec * c[19])
    )
    # parms not used: 82, 89, 99, 139-149;  T(10) is always zero
    tinf = p[30]
    tinf += t0
    tinf += t1
    tinf += t2
    tinf += t3
    tinf += t4
    tinf += t5
    tinf += t6
    tinf += t7
    tinf += t8
    tinf += t10
    tinf += t11
    tinf += t12
    tinf += t13
    return tinf, apdf


@numba.njit(cache=True)
def _glob7s(p, c, plg, dfa, apdf, trig):
    """Version of GLOBE7 for the lower atmosphere (GLOB7S), daily-Ap mode, switches on."""
    (stloc, ctloc, s2tloc, c2tloc, s3tloc, c3tloc, clong, slong,
     cday, sday, c2day, s2day, csec, ssec, csl2, ssl2) = trig  # fmt: skip
    cd14 = cday * c[0] + sday * c[1]
    cd18 = c2day * c[2] + s2day * c[3]
    cd32 = cday * c[4] + sday * c[5]
    cd39 = c2day * c[6] + s2day * c[7]
    # F10.7
    t0 = p[21] * dfa
    # time independent
    t1 = (
        p[1] * plg[0, 2]
        + p[2] * plg[0, 4]
        + p[22] * plg[0, 6]
        + p[26] * plg[0, 1]
        + p[14] * plg[0, 3]
        + p[59] * plg[0, 5]
    )
    # symmetrical annual
    t2 = (p[18] + p[47] * plg[0, 2] + p[29] * plg[0, 4]) * cd32
    # symmetrical semiannual
    t3 = (p[15] + p[16] * plg[0, 2] + p[30] * plg[0, 4]) * cd18
    # asymmetrical annual
    t4 = (p[9] * plg[0, 1] + p[10] * plg[0, 3] + p[20] * plg[0, 5]) * cd14
    # asymmetrical semiannual
    t5 = (p[37] * plg[0, 1]) * cd39
    # diurnal
    t71 = p[11] * plg[1, 2] * cd14
    t72 = p[12] * plg[1, 2] * cd14
    t6 = (p[3] * plg[1, 1] + p[4] * plg[1, 3] + t71) * ctloc + (
        p[6] * plg[1, 1] + p[7] * plg[1, 3] + t72
    ) * stloc
    # semidiurnal
    t81 = (p[23] * plg[2, 3] + p[35] * plg[2, 5]) * cd14
    t82 = (p[33] * plg[2, 3] + p[36] * plg[2, 5]) * cd14
    t7 = (p[5] * plg[2, 2] + p[41] * plg[2, 4] + t81) * c2tloc + (
        p[8] * plg[2, 2] + p[42] * plg[2, 4] + t82
    ) * s2tloc
    # terdiurnal
    t13 = p[39] * plg[3, 3] * s3tloc + p[40] * plg[3, 3] * c3tloc
    # magnetic activity
    t8 = apdf * (p[32] + p[45] * plg[0, 2])
    # longitudinal
    t10 = (
        1.0
        + plg[0, 1]
        * (
            p[80] * (cday * c[20] + sday * c[21])
            + p[85] * (c2day * c[22] + s2day * c[23])
        )
        + p[83] * (cday * c[24] + sday * c[25])
        + p[87] * (c2day * c[26] + s2day * c[27])
    ) * (
        (
            p[64] * plg[1, 2]
            + p[65] * plg[1, 4]
            + p[66] * plg[1, 6]
            + p[74] * plg[1, 1]
            + p[75] * plg[1, 3]
            + p[76] * plg[1, 5]
        )
        * clong
        + (
            p[90] * plg[1, 2]
            + p[91] * plg[1, 4]
            + p[92] * plg[1, 6]
            + p[77] * plg[1, 1]
            + p[78] * plg[1, 3]
            + p[79] * plg[1, 5]
        )
        * slong
    )
    tt = 0.0
    tt += t0
    tt += t1
    tt += t2
    tt += t3
    tt += t4
    tt += t5
    tt += t6
    tt += t7
    tt += t8
    tt += t10
    tt += t13
    return tt


# Work-array layout (float64 scratch, one per density evaluation).
_W_TN1 = 0  # TN1(1..5): node temperatures of the lower thermosphere spline
_W_TGN1 = 5  # TGN1(1..2): end-node gradients
_W_TN2 = 7  # TN2(1..4)
_W_TGN2 = 11  # TGN2(1..2)
_W_TN3 = 13  # TN3(1..5)
_W_TGN3 = 18  # TGN3(1..2)
_W_SPL = 20  # generic spline scratch for DENSM: xs, ys, y2, u (5 each)
_W_SET_MAIN = 40  # DENSU spline set for (TINF, TLB): xs, ys, y2, u, zgdif, t1
_W_SET_ANO = 64  # DENSU spline set for anomalous O (THO, THO)
_NW = 88
_ZN1_TAIL = (110.0, 100.0, 90.0, 72.5)  # ZN1(2..5); ZN1(1) = ZA = PDL(16,2)


@numba.njit(cache=True)
def _densu_prep(w, off, tinf, tlb, s2, zlb, za, re):
    """DENSU spline set-up below ZA (depends only on TINF, TLB, S2 and TN1/TGN1(2)).

    In DENSU this set-up is recomputed on every call below ZA with identical inputs for
    all species of one model evaluation; doing it once gives bit-identical results.
    """
    zg2 = _zeta(za, zlb, re)
    ta = tinf - (tinf - tlb) * math.exp(-s2 * zg2)
    dta = (tinf - ta) * s2 * ((re + zlb) / (re + za)) ** 2
    z1 = za
    z2 = 72.5
    t1 = ta
    t2 = w[_W_TN1 + 4]
    zgdif = _zeta(z2, z1, re)
    w[off] = _zeta(za, z1, re) / zgdif
    w[off + 5] = 1.0 / ta
    for k in range(1, 5):
        w[off + k] = _zeta(_ZN1_TAIL[k - 1], z1, re) / zgdif
        w[off + 5 + k] = 1.0 / w[_W_TN1 + k]
    yd1 = -dta / (t1 * t1) * zgdif
    yd2 = -w[_W_TGN1 + 1] / (t2 * t2) * zgdif * ((re + z2) / (re + z1)) ** 2
    _spline(w, off, off + 5, 5, yd1, yd2, off + 10, off + 15)
    w[off + 20] = zgdif
    w[off + 21] = t1


@numba.njit(cache=True)
def _densu_profile(alt, tinf, tlb, zlb, s2, za, w, off, gsurf, re):
    """Species-independent part of DENSU at one altitude (Bates temperature, spline
    temperature and its integral below ZA), shared by all species evaluated at ``alt``.

    Returns (below, zg2, tt, glb, tz, yi, zgdif, t1, glb2); see _densu_eval.
    """
    z = max(za, alt)
    # geopotential altitude difference from ZLB, Bates temperature
    zg2 = _zeta(z, zlb, re)
    tt = tinf - (tinf - tlb) * math.exp(-s2 * zg2)
    glb = gsurf / (1.0 + zlb / re) ** 2
    if alt >= za:
        return (0.0, zg2, tt, glb, 1.0, 0.0, 1.0, 1.0, 0.0)
    # below za: spline temperature profile between ZA and 72.5 km (set-up in _densu_prep)
    zgdif = w[off + 20]
    t1 = w[off + 21]
    zg = _zeta(max(72.5, alt), za, re)
    x = zg / zgdif
    tz = 1.0 / _splint(w, off, off + 5, off + 10, 5, x)
    glb2 = gsurf / (1.0 + za / re) ** 2
    yi = _splini(w, off, off + 5, off + 10, 5, x)
    return (1.0, zg2, tt, glb, tz, yi, zgdif, t1, glb2)


@numba.njit(cache=True)
def _densu_eval(prof, dlb, tinf, tlb, xm, alpha, s2):
    """Species-dependent part of DENSU (density for xm != 0) from _densu_profile."""
    below, zg2, tt, glb, tz, yi, zgdif, t1, glb2 = prof
    # density above za
    gamma = xm * glb / (s2 * _RGAS * tinf)
    expl = math.exp(-s2 * gamma * zg2)
    if expl > 50.0 or tt <= 0.0:
        expl = 50.0
    densa = dlb * (tlb / tt) ** (1.0 + alpha + gamma) * expl
    if below == 0.0:
        return densa
    # density below za
    gamm = xm * glb2 * zgdif / _RGAS
    expl = gamm * yi
    if expl > 50.0 or tz <= 0.0:
        expl = 50.0
    return densa * (t1 / tz) ** (1.0 + alpha) * math.exp(-expl)


@numba.njit(cache=True)
def _densu(alt, dlb, tinf, tlb, xm, alpha, zlb, s2, za, w, off, gsurf, re):
    """Density profile of the thermosphere (DENSU, xm != 0); spline set from _densu_prep."""
    prof = _densu_profile(alt, tinf, tlb, zlb, s2, za, w, off, gsurf, re)
    return _densu_eval(prof, dlb, tinf, tlb, xm, alpha, s2)


@numba.njit(cache=True)
def _densm_stage(alt, dens, xm, w, itn, itgn, zn, gsurf, re):
    """One spline stage of DENSM (nodes zn, temperatures w[itn..], gradients w[itgn..])."""
    mn = len(zn)
    z = max(zn[mn - 1], alt)
    z1 = zn[0]
    z2 = zn[mn - 1]
    t1 = w[itn]
    t2 = w[itn + mn - 1]
    zg = _zeta(z, z1, re)
    zgdif = _zeta(z2, z1, re)
    ix = _W_SPL
    iy = _W_SPL + 5
    iy2 = _W_SPL + 10
    iu = _W_SPL + 15
    for k in range(mn):
        w[ix + k] = _zeta(zn[k], z1, re) / zgdif
        w[iy + k] = 1.0 / w[itn + k]
    yd1 = -w[itgn] / (t1 * t1) * zgdif
    yd2 = -w[itgn + 1] / (t2 * t2) * zgdif * ((re + z2) / (re + z1)) ** 2
    _spline(w, ix, iy, mn, yd1, yd2, iy2, iu)
    x = zg / zgdif
    tz = 1.0 / _splint(w, ix, iy, iy2, mn, x)
    glb = gsurf / (1.0 + z1 / re) ** 2
    gamm = xm * glb * zgdif / _RGAS
    expl = gamm * _splini(w, ix, iy, iy2, mn, x)
    expl = min(expl, 50.0)
    return dens * (t1 / tz) * math.exp(-expl)


@numba.njit(cache=True)
def _densm(alt, d0, xm, w, gsurf, re):
    """Density of the stratosphere/mesosphere/troposphere (DENSM, xm != 0)."""
    if alt > _ZN2[0]:
        return d0
    dens = _densm_stage(alt, d0, xm, w, _W_TN2, _W_TGN2, _ZN2, gsurf, re)
    if alt > _ZN3[0]:
        return dens
    return _densm_stage(alt, dens, xm, w, _W_TN3, _W_TGN3, _ZN3, gsurf, re)


@numba.njit(cache=True)
def _legendre(glat, plg):
    c = math.sin(glat * _DGTR)
    s = math.cos(glat * _DGTR)
    c2 = c * c
    c4 = c2 * c2
    s2 = s * s
    plg[0, 1] = c
    plg[0, 2] = 0.5 * (3.0 * c2 - 1.0)
    plg[0, 3] = 0.5 * (5.0 * c * c2 - 3.0 * c)
    plg[0, 4] = (35.0 * c4 - 30.0 * c2 + 3.0) / 8.0
    plg[0, 5] = (63.0 * c2 * c2 * c - 70.0 * c2 * c + 15.0 * c) / 8.0
    plg[0, 6] = (11.0 * c * plg[0, 5] - 5.0 * plg[0, 4]) / 6.0
    plg[1, 1] = s
    plg[1, 2] = 3.0 * c * s
    plg[1, 3] = 1.5 * (5.0 * c2 - 1.0) * s
    plg[1, 4] = 2.5 * (7.0 * c2 * c - 3.0 * c) * s
    plg[1, 5] = 1.875 * (21.0 * c4 - 14.0 * c2 + 1.0) * s
    plg[1, 6] = (11.0 * c * plg[1, 5] - 6.0 * plg[1, 4]) / 5.0
    plg[2, 2] = 3.0 * s2
    plg[2, 3] = 15.0 * s2 * c
    plg[2, 4] = 7.5 * (7.0 * c2 - 1.0) * s2
    plg[2, 5] = 3.0 * c * plg[2, 4] - 2.0 * plg[2, 3]
    plg[2, 6] = (11.0 * c * plg[2, 5] - 7.0 * plg[2, 4]) / 4.0
    plg[2, 7] = (13.0 * c * plg[2, 6] - 8.0 * plg[2, 5]) / 5.0
    plg[3, 3] = 15.0 * s2 * s
    plg[3, 4] = 105.0 * s2 * s * c
    plg[3, 5] = (9.0 * c * plg[3, 4] - 7.0 * plg[3, 3]) / 2.0
    plg[3, 6] = (11.0 * c * plg[3, 5] - 8.0 * plg[3, 4]) / 3.0


@numba.njit(cache=True)
def nrlmsise00_density(doy, sec, alt_km, glat_deg, glon_deg, f107a, f107, ap):
    """Total mass density [kg/m^3] of NRLMSISE-00, as pymsis version=0 computes it.

    This is GTD7D's D(6) in SI units ("effective total mass density for drag", anomalous
    oxygen included), with all 25 switches = 1 (daily Ap only), exactly as
    ``pymsis.calculate(..., version=0)[..., 0]``.

    doy: day of year (1-366, float allowed; integer part used as MSIS's iyd), sec: UT
    seconds of day, alt_km / glat_deg / glon_deg: geodetic (WGS84) altitude, latitude,
    east longitude (any range; negative values are shifted by +360 as pymsis does),
    local solar time computed as pymsis does (sec/3600 + glon/15), f107a, f107 [sfu],
    ap daily Ap.

    To reproduce ``pymsis.calculate(t, ...)`` for a ``numpy.datetime64`` instant ``t``
    pass ``doy = (t.astype('M8[D]') - t.astype('M8[Y]')) / np.timedelta64(1, 'D') + 1``
    and ``sec = (t.astype('M8[s]') - t.astype('M8[D]')) / np.timedelta64(1, 's')``
    (pymsis truncates the time to whole seconds and ignores the fraction of the day in
    doy).  Note that pymsis' ``f107s`` is MSIS' F107 (previous day's flux) and ``f107as``
    its 81-day average F107A.

    Valid for all altitudes (the lower-atmosphere branch of GTD7 is ported as well); the
    tests compare with pymsis from 0 to 1000 km (max. relative difference ~4e-6, limited by
    pymsis' float32 arithmetic).  Cost ~2.5 us per call above 300 km, ~4 us at 100-300 km.
    Allocates two small scratch arrays per call; no other state.
    """
    w = np.empty(_NW)
    plg = np.zeros((4, 9))

    glong = glon_deg
    if glong < 0.0:
        glong += 360.0
    day = math.floor(doy)
    tloc = sec / 3600.0 + glong / 15.0
    alt = alt_km
    glat = glat_deg

    # GLATF: latitude variation of gravity and effective earth radius
    c2 = math.cos(2.0 * _DGTR * glat)
    gsurf = 980.616 * (1.0 - 0.0026373 * c2)
    re = 2.0 * gsurf / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5

    _legendre(glat, plg)
    trig = (
        math.sin(_HR * tloc),
        math.cos(_HR * tloc),
        math.sin(2.0 * _HR * tloc),
        math.cos(2.0 * _HR * tloc),
        math.sin(3.0 * _HR * tloc),
        math.cos(3.0 * _HR * tloc),
        math.cos(_DGTR * glong),
        math.sin(_DGTR * glong),
        math.cos(_DR * day),
        math.sin(_DR * day),
        math.cos(2.0 * _DR * day),
        math.sin(2.0 * _DR * day),
        math.cos(_SR * sec),
        math.sin(_SR * sec),
        math.cos(_SR * sec + 2.0 * _DGTR * glong),
        math.sin(_SR * sec + 2.0 * _DGTR * glong),
    )
    df = f107 - f107a
    dfa = f107a - 150.0

    # ---------------- GTS7 at max(alt, ZN2(1)) ----------------
    z = max(_ZN2[0], alt)
    # only N2 is needed from GTS7 in the fully mixed region (GTD7: MSS = 28)
    n2_only = alt < _ZMIX
    za = _PDL[1, 15]
    zlb = _PTM[5]

    # Tinf variations not important below ZA or ZN1(1)
    if z > za:
        g, apdf = _globe7(_PT, _CPT, plg, df, dfa, ap, trig)
        tinf = _PTM[0] * _PT[0] * (1.0 + g)
    else:
        tinf = _PTM[0] * _PT[0]
    # gradient variations not important below ZN1(5)
    if z > 72.5:
        g, apdf = _globe7(_PS, _CPS, plg, df, dfa, ap, trig)
        g0 = _PTM[3] * _PS[0] * (1.0 + g)
    else:
        g0 = _PTM[3] * _PS[0]
    g, apdf = _globe7(_PD[3], _CPD[3], plg, df, dfa, ap, trig)
    tlb = _PTM[1] * (1.0 + g) * _PD[3, 0]
    s = g0 / (tinf - tlb)

    # lower thermosphere temperature variations not significant above 300 km
    if z < 300.0:
        w[_W_TN1 + 1] = (
            _PTM[6] * _PTL[0, 0] / (1.0 - _glob7s(_PTL[0], _CPTL[0], plg, dfa, apdf, trig))
        )
        w[_W_TN1 + 2] = (
            _PTM[2] * _PTL[1, 0] / (1.0 - _glob7s(_PTL[1], _CPTL[1], plg, dfa, apdf, trig))
        )
        w[_W_TN1 + 3] = (
            _PTM[7] * _PTL[2, 0] / (1.0 - _glob7s(_PTL[2], _CPTL[2], plg, dfa, apdf, trig))
        )
        w[_W_TN1 + 4] = (
            _PTM[4] * _PTL[3, 0] / (1.0 - _glob7s(_PTL[3], _CPTL[3], plg, dfa, apdf, trig))
        )
        w[_W_TGN1 + 1] = (
            _PTM[8]
            * _PMA[8, 0]
            * (1.0 + _glob7s(_PMA[8], _CPMA[8], plg, dfa, apdf, trig))
            * w[_W_TN1 + 4]
            * w[_W_TN1 + 4]
            / (_PTM[4] * _PTL[3, 0]) ** 2
        )
    else:
        w[_W_TN1 + 1] = _PTM[6] * _PTL[0, 0]
        w[_W_TN1 + 2] = _PTM[2] * _PTL[1, 0]
        w[_W_TN1 + 3] = _PTM[7] * _PTL[2, 0]
        w[_W_TN1 + 4] = _PTM[4] * _PTL[3, 0]
        w[_W_TGN1 + 1] = (
            _PTM[8] * _PMA[8, 0] * w[_W_TN1 + 4] * w[_W_TN1 + 4] / (_PTM[4] * _PTL[3, 0]) ** 2
        )
    _densu_prep(w, _W_SET_MAIN, tinf, tlb, s, zlb, za, re)
    m = _W_SET_MAIN
    # DENSU quantities common to all species at the evaluation altitude
    p_alt = _densu_profile(z, tinf, tlb, zlb, s, za, w, m, gsurf, re)

    # N2 variation factor at Zlb
    g28, apdf = _globe7(_PD[2], _CPD[2], plg, df, dfa, ap, trig)
    # variation of turbopause height
    zhf = _PDL[1, 24] * (
        1.0 + _PDL[0, 24] * math.sin(_DGTR * glat) * math.cos(_DR * (day - _PT[13]))
    )
    xmm = _PDM[2, 4]

    # **** N2 density ****
    db28 = _PDM[2, 0] * math.exp(g28) * _PD[2, 0]
    d_n2 = _densu_eval(p_alt, db28, tinf, tlb, 28.0, _ALPHA[2], s)
    zh28 = _PDM[2, 2] * zhf
    zhm28 = _PDM[2, 3] * _PDL[1, 5]
    xmd = 28.0 - xmm
    b28 = _densu(zh28, db28, tinf, tlb, xmd, _ALPHA[2] - 1.0, zlb, s, za, w, m, gsurf, re)
    dm28 = 0.0
    if z <= _ALTL[2]:
        dm28 = _densu_eval(p_alt, b28, tinf, tlb, xmm, _ALPHA[2], s)
        d_n2 = _dnet(d_n2, dm28, zhm28, xmm, 28.0)

    d_he = 0.0
    d_o = 0.0
    d_o2 = 0.0
    d_ar = 0.0
    d_h = 0.0
    d_n = 0.0
    d_ao = 0.0
    if not n2_only:
        # **** HE density ****
        g4, apdf = _globe7(_PD[0], _CPD[0], plg, df, dfa, ap, trig)
        db04 = _PDM[0, 0] * math.exp(g4) * _PD[0, 0]
        d_he = _densu_eval(p_alt, db04, tinf, tlb, 4.0, _ALPHA[0], s)
        if z <= _ALTL[0]:
            zh04 = _PDM[0, 2]
            b04 = _densu(
                zh04, db04, tinf, tlb, 4.0 - xmm, _ALPHA[0] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm04 = _densu_eval(p_alt, b04, tinf, tlb, xmm, 0.0, s)
            d_he = _dnet(d_he, dm04, zhm28, xmm, 4.0)
            rl = math.log(b28 * _PDM[0, 1] / b04)
            zc04 = _PDM[0, 4] * _PDL[1, 0]
            hc04 = _PDM[0, 5] * _PDL[1, 1]
            d_he = d_he * _ccor(z, rl, hc04, zc04)

        # **** O density ****
        g16, apdf = _globe7(_PD[1], _CPD[1], plg, df, dfa, ap, trig)
        db16 = _PDM[1, 0] * math.exp(g16) * _PD[1, 0]
        d_o = _densu_eval(p_alt, db16, tinf, tlb, 16.0, _ALPHA[1], s)
        if z <= _ALTL[1]:
            zh16 = _PDM[1, 2]
            b16 = _densu(
                zh16, db16, tinf, tlb, 16.0 - xmm, _ALPHA[1] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm16 = _densu_eval(p_alt, b16, tinf, tlb, xmm, 0.0, s)
            d_o = _dnet(d_o, dm16, zhm28, xmm, 16.0)
            rl = _PDM[1, 1] * _PDL[1, 16] * (1.0 + _PDL[0, 23] * (f107a - 150.0))
            hc16 = _PDM[1, 5] * _PDL[1, 3]
            zc16 = _PDM[1, 4] * _PDL[1, 2]
            hc216 = _PDM[1, 5] * _PDL[1, 4]
            d_o = d_o * _ccor2(z, rl, hc16, zc16, hc216)
            # chemistry correction
            hcc16 = _PDM[1, 7] * _PDL[1, 13]
            zcc16 = _PDM[1, 6] * _PDL[1, 12]
            rc16 = _PDM[1, 3] * _PDL[1, 14]
            d_o = d_o * _ccor(z, rc16, hcc16, zcc16)

        # **** O2 density ****
        g32, apdf = _globe7(_PD[4], _CPD[4], plg, df, dfa, ap, trig)
        db32 = _PDM[3, 0] * math.exp(g32) * _PD[4, 0]
        d_o2 = _densu_eval(p_alt, db32, tinf, tlb, 32.0, _ALPHA[3], s)
        if z <= _ALTL[3]:
            zh32 = _PDM[3, 2]
            b32 = _densu(
                zh32, db32, tinf, tlb, 32.0 - xmm, _ALPHA[3] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm32 = _densu_eval(p_alt, b32, tinf, tlb, xmm, 0.0, s)
            d_o2 = _dnet(d_o2, dm32, zhm28, xmm, 32.0)
            rl = math.log(b28 * _PDM[3, 1] / b32)
            hc32 = _PDM[3, 5] * _PDL[1, 7]
            zc32 = _PDM[3, 4] * _PDL[1, 6]
            d_o2 = d_o2 * _ccor(z, rl, hc32, zc32)
        # correction for general departure from diffusive equilibrium above Zlb
        hcc32 = _PDM[3, 7] * _PDL[1, 22]
        hcc232 = _PDM[3, 7] * _PDL[0, 22]
        zcc32 = _PDM[3, 6] * _PDL[1, 21]
        rc32 = _PDM[3, 3] * _PDL[1, 23] * (1.0 + _PDL[0, 23] * (f107a - 150.0))
        d_o2 = d_o2 * _ccor2(z, rc32, hcc32, zcc32, hcc232)

        # **** AR density ****
        g40, apdf = _globe7(_PD[5], _CPD[5], plg, df, dfa, ap, trig)
        db40 = _PDM[4, 0] * math.exp(g40) * _PD[5, 0]
        d_ar = _densu_eval(p_alt, db40, tinf, tlb, 40.0, _ALPHA[4], s)
        if z <= _ALTL[4]:
            zh40 = _PDM[4, 2]
            b40 = _densu(
                zh40, db40, tinf, tlb, 40.0 - xmm, _ALPHA[4] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm40 = _densu_eval(p_alt, b40, tinf, tlb, xmm, 0.0, s)
            d_ar = _dnet(d_ar, dm40, zhm28, xmm, 40.0)
            rl = math.log(b28 * _PDM[4, 1] / b40)
            hc40 = _PDM[4, 5] * _PDL[1, 9]
            zc40 = _PDM[4, 4] * _PDL[1, 8]
            d_ar = d_ar * _ccor(z, rl, hc40, zc40)

        # **** Hydrogen density ****
        g1, apdf = _globe7(_PD[6], _CPD[6], plg, df, dfa, ap, trig)
        db01 = _PDM[5, 0] * math.exp(g1) * _PD[6, 0]
        d_h = _densu_eval(p_alt, db01, tinf, tlb, 1.0, _ALPHA[6], s)
        if z <= _ALTL[6]:
            zh01 = _PDM[5, 2]
            b01 = _densu(
                zh01, db01, tinf, tlb, 1.0 - xmm, _ALPHA[6] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm01 = _densu_eval(p_alt, b01, tinf, tlb, xmm, 0.0, s)
            d_h = _dnet(d_h, dm01, zhm28, xmm, 1.0)
            rl = math.log(b28 * _PDM[5, 1] * abs(_PDL[1, 17]) / b01)
            hc01 = _PDM[5, 5] * _PDL[1, 11]
            zc01 = _PDM[5, 4] * _PDL[1, 10]
            d_h = d_h * _ccor(z, rl, hc01, zc01)
            # chemistry correction
            hcc01 = _PDM[5, 7] * _PDL[1, 19]
            zcc01 = _PDM[5, 6] * _PDL[1, 18]
            rc01 = _PDM[5, 3] * _PDL[1, 20]
            d_h = d_h * _ccor(z, rc01, hcc01, zcc01)

        # **** Atomic nitrogen density ****
        g14, apdf = _globe7(_PD[7], _CPD[7], plg, df, dfa, ap, trig)
        db14 = _PDM[6, 0] * math.exp(g14) * _PD[7, 0]
        d_n = _densu_eval(p_alt, db14, tinf, tlb, 14.0, _ALPHA[7], s)
        if z <= _ALTL[7]:
            zh14 = _PDM[6, 2]
            b14 = _densu(
                zh14, db14, tinf, tlb, 14.0 - xmm, _ALPHA[7] - 1.0, zlb, s, za, w, m, gsurf, re
            )
            dm14 = _densu_eval(p_alt, b14, tinf, tlb, xmm, 0.0, s)
            d_n = _dnet(d_n, dm14, zhm28, xmm, 14.0)
            rl = math.log(b28 * _PDM[6, 1] * abs(_PDL[0, 2]) / b14)
            hc14 = _PDM[6, 5] * _PDL[0, 1]
            zc14 = _PDM[6, 4] * _PDL[0, 0]
            d_n = d_n * _ccor(z, rl, hc14, zc14)
            # chemistry correction
            hcc14 = _PDM[6, 7] * _PDL[0, 4]
            zcc14 = _PDM[6, 6] * _PDL[0, 3]
            rc14 = _PDM[6, 3] * _PDL[0, 5]
            d_n = d_n * _ccor(z, rc14, hcc14, zcc14)

        # **** Anomalous oxygen density ****
        g16h, apdf = _globe7(_PD[8], _CPD[8], plg, df, dfa, ap, trig)
        db16h = _PDM[7, 0] * math.exp(g16h) * _PD[8, 0]
        tho = _PDM[7, 9] * _PDL[0, 6]
        _densu_prep(w, _W_SET_ANO, tho, tho, s, zlb, za, re)
        dd = _densu(z, db16h, tho, tho, 16.0, _ALPHA[8], zlb, s, za, w, _W_SET_ANO, gsurf, re)
        zsht = _PDM[7, 5]
        zmho = _PDM[7, 4]
        zsho = _scalh(zmho, 16.0, tho, gsurf, re)
        d_ao = dd * math.exp(-zsht / zsho * (math.exp(-(z - zmho) / zsht) - 1.0))

    if alt >= _ZN2[0]:
        # GTD7D total mass density [g/cm^3 per cm^-3 * 1.66e-24]; *1e6 (cm^-3 -> m^-3),
        # /1000 (g -> kg) as METERS(.TRUE.) does.
        return (
            1.66e-24
            * (
                4.0 * d_he
                + 16.0 * d_o
                + 28.0 * d_n2
                + 32.0 * d_o2
                + 40.0 * d_ar
                + d_h
                + 14.0 * d_n
                + 16.0 * d_ao
            )
            * 1.0e3
        )

    # ---------------- GTD7 below ZN2(1): lower mesosphere / stratosphere ----------------
    # GLOB7S uses the APDF of the last GLOBE7 call of GTS7 (PD(.,9), or PD(.,3) if MSS=28).
    w[_W_TGN2] = w[_W_TGN1 + 1]
    w[_W_TN2] = w[_W_TN1 + 4]
    w[_W_TN2 + 1] = (
        _PMA[0, 0] * _PAVGM[0] / (1.0 - _glob7s(_PMA[0], _CPMA[0], plg, dfa, apdf, trig))
    )
    w[_W_TN2 + 2] = (
        _PMA[1, 0] * _PAVGM[1] / (1.0 - _glob7s(_PMA[1], _CPMA[1], plg, dfa, apdf, trig))
    )
    w[_W_TN2 + 3] = (
        _PMA[2, 0] * _PAVGM[2] / (1.0 - _glob7s(_PMA[2], _CPMA[2], plg, dfa, apdf, trig))
    )
    w[_W_TGN2 + 1] = (
        _PAVGM[8]
        * _PMA[9, 0]
        * (1.0 + _glob7s(_PMA[9], _CPMA[9], plg, dfa, apdf, trig))
        * w[_W_TN2 + 3]
        * w[_W_TN2 + 3]
        / (_PMA[2, 0] * _PAVGM[2]) ** 2
    )
    w[_W_TN3] = w[_W_TN2 + 3]
    if alt < _ZN3[0]:
        w[_W_TGN3] = w[_W_TGN2 + 1]
        for k in range(1, 5):
            w[_W_TN3 + k] = (
                _PMA[2 + k, 0]
                * _PAVGM[2 + k]
                / (1.0 - _glob7s(_PMA[2 + k], _CPMA[2 + k], plg, dfa, apdf, trig))
            )
        w[_W_TGN3 + 1] = (
            _PMA[7, 0]
            * _PAVGM[7]
            * (1.0 + _glob7s(_PMA[7], _CPMA[7], plg, dfa, apdf, trig))
            * w[_W_TN3 + 4]
            * w[_W_TN3 + 4]
            / (_PMA[6, 0] * _PAVGM[6]) ** 2
        )
    # linear transition to full mixing below ZN2(1)
    dmc = 0.0
    if alt > _ZMIX:
        dmc = 1.0 - (_ZN2[0] - alt) / (_ZN2[0] - _ZMIX)
    dz28 = d_n2
    dmr = d_n2 / dm28 - 1.0
    n2 = _densm(alt, dm28, xmm, w, gsurf, re) * (1.0 + dmr * dmc)
    dmr = d_he / (dz28 * _PDM[0, 1]) - 1.0
    he = n2 * _PDM[0, 1] * (1.0 + dmr * dmc)
    dmr = d_o2 / (dz28 * _PDM[3, 1]) - 1.0
    o2 = n2 * _PDM[3, 1] * (1.0 + dmr * dmc)
    dmr = d_ar / (dz28 * _PDM[4, 1]) - 1.0
    ar = n2 * _PDM[4, 1] * (1.0 + dmr * dmc)
    # O, H, N and anomalous O are zero below 72.5 km
    return 1.66e-24 * (4.0 * he + 28.0 * n2 + 32.0 * o2 + 40.0 * ar) * 1.0e3


@numba.njit(cache=True)
def ecef_to_geodetic(x, y, z):
    """WGS84 geodetic (lat_deg, lon_deg, alt_km) from ECEF metres.

    Bowring's iteration on the parametric latitude (tan(beta) = (1 - f) tan(lat)), started
    from tan(beta) = a z / (b p); written with sqrt/division only.  Each iteration roughly
    squares the relative error (1 iteration ~1e-7 deg, 2 iterations at the rounding level
    ~1e-14 deg for -5 km ... 50000 km altitude), and two are done.  The height is
    ``p cos(lat) + z sin(lat) - a sqrt(1 - e^2 sin^2 lat)``, well conditioned at all
    latitudes (poles included); error ~1e-8 m.  Longitude is in (-180, 180].
    """
    a = _WGS84_A
    b = _WGS84_B
    e2 = _WGS84_E2
    ep2 = _WGS84_EP2
    p = math.hypot(x, y)
    lon = math.atan2(y, x)
    sb = z * a  # unnormalised sin/cos of the parametric latitude
    cb = p * b
    num = z
    den = p
    for _ in range(2):
        r = math.hypot(sb, cb)
        s = sb / r
        c = cb / r
        num = z + ep2 * b * s * s * s
        den = p - e2 * a * c * c * c
        sb = (1.0 - _WGS84_F) * num
        cb = den
    r = math.hypot(num, den)
    sl = num / r
    cl = den / r
    lat = math.atan2(num, den)
    h = p * cl + z * sl - a * math.sqrt(1.0 - e2 * sl * sl)
    return math.degrees(lat), math.degrees(lon), h * 1.0e-3


@numba.njit(cache=True)
def density_ecef(x, y, z, doy, sec, f107a, f107, ap):
    """nrlmsise00_density at an ECEF position in metres (WGS84 geodetic conversion)."""
    lat, lon, alt = ecef_to_geodetic(x, y, z)
    return nrlmsise00_density(doy, sec, alt, lat, lon, f107a, f107, ap)


# ---------------------------------------------------------------------------------------
# NRLMSISE-00 coefficients (BLOCK DATA GTD7BK).  Fortran PD(150,9) is stored as _PD[9,150]
# (i.e. _PD[j, i] = PD(i+1, j+1)), likewise PDL, PTL, PMA, PDM.  SAM (unused) is omitted.
# ---------------------------------------------------------------------------------------
# fmt: off
_PT = np.array([
    0.986573, 0.0162228, 0.015527, -0.104323, -0.00375801, -0.00118538, -0.124043, 0.0045682,
    0.00876018, -0.136235, -0.0352427, 0.00884181, -0.00592127, -8.6165, 0.0, 0.0128492, 0.0,
    130.096, 0.0104567, 0.00165686, -5.53887e-06, 0.0029781, 0.0, 0.00513122, 0.0866784, 0.158727,
    0.0, 0.0, 0.0, -7.27026e-06, 0.0, 6.74494, 0.00493933, 0.00221656, 0.00250802, 0.0, 0.0,
    -0.0208841, -1.79873, 0.00145103, 0.000281769, -0.00144703, -5.16394e-05, 0.0847001, 0.170147,
    0.00572562, 5.07493e-05, 0.00436148, 0.000117863, 0.00474364, 0.00661278, 4.34292e-05,
    0.00144373, 2.4147e-05, 0.00284426, 0.00085656, 0.00204028, 0.0, -3159.94, -0.00246423,
    0.00113843, 0.000420512, 0.0, -97.7214, 0.00677794, 0.00527499, 0.00114936, 0.0, -0.00661311,
    -0.0184255, -0.0196259, 29861.8, 0.0, 0.0, 0.0, 644.574, 0.000884668, 0.000505066, 0.0,
    4028.81, -0.00189503, 0.0, 0.0, 0.000821407, 0.0020678, 0.0, 0.0, 0.0, 0.0, 0.0, -0.012041,
    -0.00363963, 9.9207e-05, -0.000115284, -6.33059e-05, -0.605545, 0.00834218, -91.3036,
    0.000371042, 0.0, 0.000419, 0.00270928, 0.00331507, -0.00444508, -0.00496334, -0.00160449,
    0.00395119, 0.00248924, 0.000509815, 0.00405302, 0.00224076, 0.0, 0.00684256, 0.000466354, 0.0,
    -0.000368328, 0.0, 0.0, -146.87, 0.0, 0.0, 0.00109501, 0.000465156, 0.000562583, 3.21596,
    0.000643168, 0.0031486, 0.00340738, 0.00178481, 0.000962532, 0.000558171, 3.43731, -0.233195,
    0.000510289, 0.0, 0.0, -92534.7, 0.0, -0.00199639, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0,
])

_PD = np.array([
    [
        1.09979, -0.048806, -0.197501, -0.091028, -0.00696558, 0.0242136, 0.391333, -0.00720068,
        -0.0322718, 1.41508, 0.168194, 0.0185282, 0.109384, -7.24282, 0.0, 0.296377, -0.049721,
        104.114, -0.0861108, -0.000729177, 1.48998e-06, 0.00108629, 0.0, 0.0, 0.083109, 0.112818,
        -0.0575005, -0.0129919, -0.0178849, -2.86343e-06, 0.0, -151.187, -0.00665902, 0.0,
        -0.00202069, 0.0, 0.0, 0.0432264, -28.0444, -0.00326789, 0.00247461, 0.0, 0.0, 0.09821,
        0.122714, -0.039645, 0.0, -0.00276489, 0.0, 0.00187723, -0.00809813, 4.34428e-05,
        -0.00770932, 0.0, -0.00228894, -0.0056907, -0.00522193, 0.00600692, -7804.34, -0.00348336,
        -0.00638362, -0.0018219, 0.0, -75.8976, -0.0217875, -0.0172524, -0.00906287, 0.0,
        0.0244725, 0.086604, 0.105712, 30254.3, 0.0, 0.0, 0.0, -6013.64, -0.00564668, -0.00254157,
        0.0, 315.611, -0.00569158, 0.0, 0.0, -0.00447216, -0.00449523, 0.00464428, 0.0, 0.0, 0.0,
        0.0, 0.0451236, 0.024652, 0.00617794, 0.0, 0.0, -0.362944, -0.0480022, -75.723,
        -0.00199656, 0.0, -0.0051878, -0.017399, -0.00903485, 0.00748465, 0.0153267, 0.0106296,
        0.0118655, 0.00255569, 0.0016902, 0.0351936, -0.0181242, 0.0, -0.100529, -0.00510574, 0.0,
        0.00210228, 0.0, 0.0, -173.255, 0.507833, -0.241408, 0.00875414, 0.00277527, -8.90353e-05,
        -5.25148, -0.00583899, -0.0209122, -0.0096353, 0.00977164, 0.00407051, 0.000253555,
        -5.52875, -0.355993, -0.00249231, 0.0, 0.0, 28.6026, 0.0, 0.000342722, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        1.02315, -0.15971, -0.10663, -0.0177074, -0.00442726, 0.0344803, 0.0445613, -0.0333751,
        -0.0573598, 0.35036, 0.0633053, 0.0216221, 0.0542577, -5.74193, 0.0, 0.190891, -0.0139194,
        101.102, 0.0816363, 0.000133717, 6.54403e-06, 0.00310295, 0.0, 0.0, 0.0538205, 0.12391,
        -0.0139831, 0.0, 0.0, -3.95915e-06, 0.0, -0.714651, -0.00501027, 0.0, -0.00324756, 0.0,
        0.0, 0.0442173, -13.1598, -0.00315626, 0.00124574, -0.00147626, -0.00155461, 0.0640682,
        0.134898, -0.0242415, 0.0, 0.0, 0.0, 0.000613666, -0.00540373, 2.61635e-05, -0.00333012,
        0.0, -0.00308101, -0.00242679, -0.00336086, 0.0, -1189.79, -0.0504738, -0.00261547,
        -0.00103132, 0.000191583, -83.8132, -0.0140517, -0.0114167, -0.00408012, 0.000173522,
        -0.0139644, -0.0664128, -0.0685152, -13441.4, 0.0, 0.0, 0.0, 607.916, -0.0041222,
        -0.00220996, 0.0, 1702.77, -0.00463015, 0.0, 0.0, -0.0022536, -0.00296204, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0392786, 0.0131186, -0.00178086, 0.0, 0.0, -0.390083, -0.0284741, -77.84,
        -0.00102601, 0.0, -0.000726485, -0.00542181, -0.00559305, 0.0122825, 0.0123868, 0.00668835,
        -0.0103303, -0.00951903, 0.000270021, -0.0257084, -0.013243, 0.0, -0.0381, -0.0031681, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.000905762, -0.0021459, -0.00117824, 3.66732, -0.000379729,
        -0.00613966, -0.00509082, -0.00196332, -0.0030828, -0.000975222, 4.03315, -0.25271, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        1.16112, 0.0, 0.0, 0.0333725, 0.0, 0.0348637, -0.00544368, 0.0, -0.067394, 0.174754, 0.0,
        0.0, 0.0, 174.712, 0.0, 0.126733, 0.0, 103.154, 0.0552075, 0.0, 0.0, 0.000813525, 0.0, 0.0,
        0.0866784, 0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, -25.0482, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.00248894, 0.000616053, -0.000579716, 0.00295482, 0.0847001, 0.170147, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 2.47425e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        0.944846, 0.0, 0.0, -0.0308617, 0.0, -0.0244019, 0.00648607, 0.0, 0.0308181, 0.0459392,
        0.0, 0.0, 0.0, 174.712, 0.0, 0.021326, 0.0, -356.958, 0.0, 0.000182278, 0.0, 0.000307472,
        0.0, 0.0, 0.0866784, 0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00383054, 0.0, 0.0,
        -0.00193065, -0.0014509, 0.0, 0.0, 0.0, 0.0, -0.00123493, 0.00136736, 0.0847001, 0.170147,
        0.00371469, 0.0, 0.0, 0.0, 0.0, 0.0051025, 2.47425e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.00368756, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0,
    ],
    [
        1.3558, 0.144816, 0.0, 0.0607767, 0.0, 0.0294777, 0.07469, 0.0, -0.0923822, 0.0857342, 0.0,
        0.0, 0.0, 23.8636, 0.0, 0.0771653, 0.0, 81.8751, 0.0187736, 0.0, 0.0, 0.0149667, 0.0, 0.0,
        0.0866784, 0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, -367.874, 0.00548158, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0847001, 0.170147, 0.0122631, 0.0, 0.0, 0.0, 0.0,
        0.00817187, 3.71617e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.00210826, -0.0031364, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0735742, -0.0500266, 0.0, 0.0,
        0.0, 0.0, 0.0194965, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0,
    ],
    [
        1.04761, 0.200165, 0.237697, 0.0368552, 0.0, 0.0357202, -0.214075, 0.0, -0.108018,
        -0.373981, 0.0, 0.0310022, -0.00116305, -20.7596, 0.0, 0.0864502, 0.0, 97.4908, 0.0516707,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0866784, 0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, 346.193, 0.0134297,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00348509, -0.000154689, 0.0, 0.0, 0.0847001, 0.170147,
        0.0147753, 0.0, 0.0, 0.0, 0.0, 0.018932, 3.68181e-05, 0.013257, 0.0, 0.0, 0.00359719,
        0.00744328, -0.00100023, -6505.28, 0.0, 0.0103485, -0.00100983, -0.00406916, -66.0864,
        -0.0171533, 0.0110605, 0.01203, -0.00520034, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -2627.69,
        0.00713755, 0.00417999, 0.0, 12591.0, 0.0, 0.0, 0.0, -0.00223595, 0.00460217, 0.00571794,
        0.0, 0.0, 0.0, 0.0, -0.0318353, -0.0235526, -0.0136189, 0.0, 0.0, 0.0, 0.0203522, -66.7837,
        -0.00109724, 0.0, -0.0138821, 0.0160468, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0151574,
        -0.00054447, 0.0, 0.0728224, 0.0659413, 0.0, -0.00515692, 0.0, 0.0, -3703.67, 0.0, 0.0,
        0.0136131, 0.00538153, 0.0, 4.76285, -0.0175677, 0.0226301, 0.0, 0.0176631, 0.00477162,
        0.0, 5.39354, 0.0, -0.0075171, 0.0, 0.0, -88.2736, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        1.26376, -0.214304, -0.149984, 0.230404, 0.0298237, 0.0268673, 0.296228, 0.02219,
        -0.0207655, 0.452506, 0.120105, 0.032442, 0.0424816, -9.14313, 0.0, 0.0247178, -0.0288229,
        81.2805, 0.051038, -0.00580611, 2.51236e-05, -0.0124083, 0.0, 0.0, 0.0866784, 0.158727,
        -0.034819, 0.0, 0.0, 2.89885e-05, 0.0, 153.595, -0.0168604, 0.0, 0.0101015, 0.0, 0.0, 0.0,
        0.0, 0.000284552, -0.00122181, 0.0, 0.0, 0.0847001, 0.170147, -0.0104927, 0.0, 0.0, 0.0,
        -0.00591313, -0.0230501, 3.14758e-05, 0.0, 0.0, 0.0126956, 0.00835489, 0.000310513, 0.0,
        3421.19, -0.00245017, -0.000427154, 0.000545152, 0.00189896, 28.9121, -0.00649973,
        -0.0193855, -0.0148492, 0.0, -0.0510576, 0.0787306, 0.0951981, -14942.2, 0.0, 0.0, 0.0,
        265.503, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0063711, 0.000324789, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0614274, 0.0100376, -0.000841083, 0.0, 0.0, 0.0, -0.0127099, 0.0, 0.0, 0.0,
        -0.00394077, -0.0128601, -0.00797616, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00671465, -0.00169799, 0.00193772, 3.8114,
        -0.0077929, -0.0182589, -0.012586, -0.0104311, -0.00302465, 0.00243063, 3.63237, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        70.9557, -0.32674, 0.0, -0.516829, -0.00171664, 0.090931, -0.6715, -0.147771, -0.0927471,
        -0.230862, -0.15641, 0.0134455, -0.119717, 2.52151, 0.0, -0.241582, 0.0592939, 4.39756,
        0.091528, 0.00441292, 0.0, 0.00866807, 0.0, 0.0, 0.0866784, 0.158727, 0.0974701, 0.0, 0.0,
        0.0, 0.0, 67.0217, -0.0013166, 0.0, -0.0165317, 0.0, 0.0, 0.0850247, 27.7428, 0.00498658,
        0.00615115, 0.00950156, -0.0212723, 0.0847001, 0.170147, -0.0238645, 0.0, 0.0, 0.0,
        0.0013738, -0.00841918, 2.80145e-05, 0.00712383, 0.0, -0.0166209, 0.000103533, -0.0168898,
        0.0, 3645.26, 0.0, 0.00654077, 0.00036913, 0.000994419, 84.2803, -0.0116124, -0.00774414,
        -0.00168844, 0.00142809, -0.00192955, 0.117225, -0.0241512, 15052.1, 0.0, 0.0, 0.0,
        1602.61, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.000354403, -0.018727, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0276439, 0.00643207, -0.03543, 0.0, 0.0, 0.0, -0.0280221, 81.1228, -0.000675255,
        0.0, -0.0105162, -0.00348292, -0.00697321, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00145546, -0.013197, -0.00357751, -1.09021,
        -0.0150181, -0.00712841, -0.0066459, -0.0035261, -0.0187773, -0.00222432, -0.393895, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        0.060405, 1.57034, 0.0299387, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.51018, 0.0, 0.0, 0.0,
        -8.6165, 0.0126454, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00550878, 0.0, 0.0, 0.0866784,
        0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0623881, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0847001, 0.170147, -0.0945934, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0,
    ],
])

_PS = np.array([
    0.956827, 0.0620637, 0.0318433, 0.0, 0.0, 0.03949, 0.0, 0.0, -0.00924882, -0.00794023, 0.0,
    0.0, 0.0, 174.712, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00274677, 0.0, 0.0154951, 0.0866784,
    0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.000699007, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0124362, -0.00528756, 0.0847001, 0.170147, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.47425e-05, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0,
])

_PDL = np.array([
    [
        1.0993, 3.90631, 3.07165, 0.986161, 16.3536, 4.6383, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.2884, 0.0310302, 0.118339,
    ],
    [
        1.0, 0.7, 1.1502, 3.44689, 1.2884, 1.0, 1.08738, 1.22947, 1.10016, 0.734129, 1.15241,
        2.22784, 0.795046, 4.01612, 4.47749, 123.435, -0.0760535, 1.68986e-06, 0.744294, 1.03604,
        172.783, 1.1502, 3.44689, -0.74623, 0.949154,
    ],
])

_PTL = np.array([
    [
        1.00858, 0.0456011, -0.0222972, -0.0544388, 0.000523136, -0.0188849, 0.0523707,
        -0.00943646, 0.00631707, -0.078046, -0.048843, 0.0, 0.0, -7.6025, 0.0, -0.0144635,
        -0.0176843, -121.517, 0.0285647, 0.0, 0.0, 0.000631792, 0.0, 0.00577197, 0.0866784,
        0.158727, 0.0, 0.0, 0.0, 0.0, 0.0, -8902.72, 0.00330611, 0.00302172, 0.0, -0.00213673,
        -0.00032091, 0.0, 0.0, 0.00276034, 0.00282487, -0.000297592, -0.00421534, 0.0847001,
        0.170147, 0.00896456, 0.0, -0.0108596, 0.0, 0.0, 0.00557917, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.00965405, 0.0, 0.0, 2.0,
    ],
    [
        0.939664, 0.0856514, -0.00679989, 0.0265929, -0.00474283, 0.0121855, -0.0214905,
        0.00649651, -0.0205477, -0.0424952, 0.0, 0.0, 0.0, 11.9148, 0.0, 0.0118777, -0.072823,
        -81.5965, 0.0173887, 0.0, 0.0, 0.0, -0.0144691, 0.000280259, 0.0866784, 0.158727, 0.0, 0.0,
        0.0, 0.0, 0.0, 216.584, 0.00318713, 0.00737479, 0.0, -0.00255018, -0.00392806, 0.0, 0.0,
        -0.00289757, -0.00133549, 0.00102661, 0.000353775, 0.0847001, 0.170147, -0.00917497, 0.0,
        0.0, 0.0, 0.0, 0.00356082, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0100902, 0.0, 0.0,
        2.0,
    ],
    [
        0.985982, -0.0455435, 0.0121106, 0.0204127, -0.00240836, 0.0111383, -0.0451926, 0.0135074,
        -0.00654139, 0.115275, 0.128247, 0.0, 0.0, -5.30705, 0.0, -0.0379332, -0.0624741, 0.771062,
        0.0296315, 0.0, 0.0, 0.0, 0.00681051, -0.00434767, 0.0866784, 0.158727, 0.0, 0.0, 0.0, 0.0,
        0.0, 10.7003, -0.00276907, 0.000432474, 0.0, 0.00131497, -0.000647517, 0.0, -22.0621,
        -0.00110804, -0.000809338, 0.000418184, 0.0042965, 0.0847001, 0.170147, 0.0, 0.0, 0.0, 0.0,
        0.0, -0.00404337, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.00095255, 0.000856253, 0.000433114, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00121223,
        0.000238694, 0.000915245, 0.00128385, 0.000867668, -5.61425e-06, 1.04445, 34.1112, 0.0,
        -0.840704, -239.639, 0.706668, -20.5873, -0.363696, 23.9245, 0.0, -0.00106657,
        -0.000767292, 0.000154534, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.0032, 0.0383501, -0.00238983, 0.0028395, 0.00420956, 0.000586619, 0.0219054, -0.0100946,
        -0.00350259, 0.0417392, -0.00844404, 0.0, 0.0, 4.96949, 0.0, -0.00706478, -0.0146494,
        31.3258, -0.00186493, 0.0, -0.0167499, 0.0, 0.0, 0.000512686, 0.0866784, 0.158727,
        -0.00464167, 0.0, 0.0, 0.0, 0.00437353, -199.069, 0.0, -0.00534884, 0.0, 0.00162458,
        0.00293016, 0.00267926, 590.449, 0.0, 0.0, -0.00117266, -0.00035889, 0.0847001, 0.170147,
        0.0, 0.0, 0.0138673, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.00160571, 0.000628078, 5.05469e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.00157829, -0.000400855, 5.04077e-05, -0.00139001, -0.00233406, -0.000481197, 1.46758,
        6.20332, 0.0, 0.366476, -61.976, 0.309198, -19.8999, 0.0, -329.933, 0.0, -0.0011008,
        -9.3931e-05, 0.000139638, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
])

_PMA = np.array([
    [
        0.981637, -0.00141317, 0.0387323, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0358707, -0.00863658,
        0.0, 0.0, -2.02226, 0.0, -0.00869424, -0.0191397, 87.6779, 0.00452188, 0.0, 0.022376, 0.0,
        0.0, 0.0, 0.0, 0.0, -0.00707572, 0.0, 0.0, 0.0, -0.0041121, 35.006, 0.0, 0.0, 0.0, 0.0,
        0.0, -0.00836657, 16.1347, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.014513, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00124152,
        0.000643365, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00133255, 0.00242657, 0.00160666,
        -0.00185728, -0.00146874, -4.79163e-06, 1.22464, 35.351, 0.0, 0.449223, -47.7466, 0.470681,
        8.41861, -0.288198, 167.854, 0.0, 0.000711493, 0.000605601, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 2.0,
    ],
    [
        1.00422, -0.00711212, 0.0052448, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0528914, -0.0241301, 0.0,
        0.0, -21.2219, -0.010383, -0.00328077, 0.0165727, 1.68564, -0.00668154, 0.0, 0.0145155,
        0.0, 0.00842365, 0.0, 0.0, 0.0, -0.00434645, 0.0, 0.0, 0.021678, 0.0, -138.459, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.00704573, -47.3204, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0108767,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00808279, 0.0, 0.0, 0.0, 0.0,
        0.000521769, -0.000227387, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00326769, 0.00316901,
        0.000460316, -0.000101431, 0.00102131, 0.000996601, 1.25707, 25.0114, 0.0, 0.424472,
        -27.7655, 0.344625, 27.5412, 0.0, 794.251, 0.0, 0.00245835, 0.00138871, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.0189, -0.0246603, 0.0100078, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0670977, -0.0402286, 0.0,
        0.0, -22.9466, -0.00747019, 0.0022658, 0.0263931, 37.2625, -0.00639041, 0.0, 0.00958383,
        0.0, 0.0, 0.0, 0.0, 0.0, -0.00185291, 0.0, 0.0, 0.0, 0.0, 139.717, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.00919771, -369.121, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0157067, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00707265, 0.0, 0.0, 0.0, 0.0, -0.00292953,
        -0.00277739, -0.000440092, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0024728, 0.000295035,
        -0.00181246, 0.00281945, 0.00427296, 0.000978863, 1.40545, -6.19173, 0.0, 0.0, -79.3632,
        0.444643, -403.085, 0.0, 11.5603, 0.0, 0.00225068, 0.000848557, -0.000298493, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        0.975801, 0.038068, -0.0305198, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0385575, 0.0504057, 0.0,
        0.0, -176.046, 0.0144594, -0.00148297, -0.0036856, 30.2185, -0.00323338, 0.0, 0.0153569,
        0.0, -0.0115558, 0.0, 0.0, 0.0, 0.0048962, 0.0, 0.0, -0.0100616, -0.00821324, -157.757,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.00663564, 45.841, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.025128, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00991215, 0.0, 0.0,
        0.0, 0.0, -0.000873148, -0.00129648, -7.32026e-05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -0.0046811, -0.00466003, -0.00131567, -0.00073939, 0.000632499, -0.000465588, -1.29785,
        -157.139, 0.0, 0.25835, -36.9453, 0.410672, 9.78196, -0.152064, -3850.84, 0.0,
        -0.000852706, -0.00140945, -0.000726786, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        0.960722, 0.0703757, -0.0300266, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0222671, 0.0410423, 0.0,
        0.0, -163.07, 0.0106073, 0.000540747, 0.00779481, 144.908, 0.000151484, 0.0, 0.0197547,
        0.0, -0.0141844, 0.0, 0.0, 0.0, 0.00577884, 0.0, 0.0, 0.00974319, 0.0, -2880.15, 0.0, 0.0,
        0.0, 0.0, 0.0, -0.00444902, -29.276, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0234419,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00536685, 0.0, 0.0, 0.0, 0.0,
        -0.000465325, -0.000550628, 0.000331465, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00206179,
        -0.00308575, -0.000793589, -0.000108629, 0.000595511, -0.00090505, 1.18997, 41.5924, 0.0,
        -0.472064, -947.15, 0.398723, 19.8304, 0.0, 3732.19, 0.0, -0.0015004, -0.00114933,
        -0.000156769, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.03123, -0.0705124, 0.00871615, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0382621, -0.00980975,
        0.0, 0.0, 28.9286, 0.00957341, 0.0, 0.0, 86.6153, 0.000791938, 0.0, 0.0, 0.0, 0.00468917,
        0.0, 0.0, 0.0, 0.00786638, 0.0, 0.0, 0.00990827, 0.0, 65.5573, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, -40.02, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00707457, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.00572268, 0.0, 0.0, 0.0, 0.0, -0.00020497, 0.0012156,
        -8.05579e-06, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.00249941, -0.000457256, -0.000159311,
        0.000296481, -0.00177318, -0.000637918, 1.02395, 12.8172, 0.0, 0.149903, -26.3818, 0.0,
        47.0628, -0.222139, 0.0482292, 0.0, -0.000867075, -0.000586479, 0.000532462, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.00828, -0.0910404, -0.0226549, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.023242, -0.00908925, 0.0,
        0.0, 33.6105, 0.0, 0.0, 0.0, -12.4957, -0.00587939, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 27.9765, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2012.37, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, -0.0175553, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.00329699, 0.00126659, 0.000268402, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.00117894, 0.00148746, 0.000106478, 0.000134743, -0.00220939, -0.000623523, 0.636539,
        11.3621, 0.0, -0.393777, 2386.87, 0.0, 661.865, -0.121434, 9.27608, 0.0, 0.000168478,
        0.00124892, 0.00171345, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.57293, -0.6784, 0.6475, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0762974, -0.360423, 0.0, 0.0,
        128.358, 0.0, 0.0, 0.0, 46.8038, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.167898, 0.0,
        0.0, 0.0, 0.0, 29099.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 31.5706, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 2.0,
    ],
    [
        0.860028, 0.377052, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.1757, 0.0, 0.0, 0.0, 0.00777757,
        0.0, 0.0, 0.0, 101.024, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        654.251, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.0156959, 0.0191001, 0.0315971, 0.0100982,
        -0.00671565, 0.00257693, 1.38692, 0.282132, 0.0, 0.0, 381.511, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
    [
        1.06029, -0.0525231, 0.373034, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0331072, -0.388409, 0.0,
        0.0, -165.295, -0.213801, -0.0438916, -0.322716, -88.2393, 0.118458, 0.0, -0.435863, 0.0,
        0.0, 0.0, 0.0, 0.0, -0.119782, 0.0, 0.0, 0.0, 0.0, 26.2229, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        -53.7443, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.455788, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0384009, 0.0396733, 0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0505494, 0.0739617, 0.01922, -0.00846151, -0.0134244, 0.0196338,
        1.50421, 18.8368, 0.0, 0.0, -51.3114, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0511923, 0.0361225, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
    ],
])

_PTM = np.array([
    1041.3, 386.0, 195.0, 16.6728, 213.0, 120.0, 240.0, 187.0, -2.0, 0.0,
])

_PDM = np.array([
    [
        2.456e+07, 6.71072e-06, 100.0, 0.0, 110.0, 10.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        8.594e+10, 1.0, 105.0, -8.0, 110.0, 10.0, 90.0, 2.0, 0.0, 0.0,
    ],
    [
        2.81e+11, 0.0, 105.0, 28.0, 28.95, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        3.3e+10, 0.26827, 105.0, 1.0, 110.0, 10.0, 110.0, -10.0, 0.0, 0.0,
    ],
    [
        1.33e+09, 0.0119615, 105.0, 0.0, 110.0, 10.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        176100.0, 1.0, 95.0, -8.0, 110.0, 10.0, 90.0, 2.0, 0.0, 0.0,
    ],
    [
        1e+07, 1.0, 105.0, -8.0, 110.0, 10.0, 90.0, 2.0, 0.0, 0.0,
    ],
    [
        1e+06, 1.0, 105.0, -8.0, 550.0, 76.0, 90.0, 2.0, 0.0, 4000.0,
    ],
])

_PAVGM = np.array([
    261.0, 264.0, 229.0, 217.0, 217.0, 223.0, 286.76, -2.9394, 2.5, 0.0,
])

# fmt: on

def _phase_consts(p):
    """cos/sin of the (input-independent) phase constants of one GLOBE7/GLOB7S table.

    GLOB7S tables (PTL, PMA) have 100 entries; their GLOBE7-only slots are set to 0.
    """
    p = np.concatenate((p, np.zeros(150 - len(p))))
    ang = np.array(
        [
            _DR * p[13],  # 0, 1: CD14
            2.0 * _DR * p[17],  # 2, 3: CD18
            _DR * p[31],  # 4, 5: CD32
            2.0 * _DR * p[38],  # 6, 7: CD39
            _HR * p[124],  # 8, 9: diurnal magnetic activity (GLOBE7)
            _DGTR * p[63],  # 10, 11: UT/longitude magnetic activity
            _DGTR * p[118],  # 12, 13
            _SR * p[71],  # 14, 15: UT
            _SR * p[79],  # 16, 17: mixed UT/longitude
            _SR * p[75],  # 18, 19: UT magnetic activity
            _DR * p[81],  # 20, 21: GLOB7S longitudinal (annual/semiannual modulation)
            2.0 * _DR * p[86],  # 22, 23
            _DR * p[84],  # 24, 25
            2.0 * _DR * p[88],  # 26, 27
        ]
    )
    return np.column_stack((np.cos(ang), np.sin(ang))).ravel()


_CPT = _phase_consts(_PT)
_CPS = _phase_consts(_PS)
_CPD = np.array([_phase_consts(row) for row in _PD])
_CPTL = np.array([_phase_consts(row) for row in _PTL])
_CPMA = np.array([_phase_consts(row) for row in _PMA])
