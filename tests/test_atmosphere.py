"""Tests of the numba NRLMSISE-00 port (edt_gym.core.atmosphere) against pymsis.

The reference is ``pymsis.calculate(..., version=0)[:, 0]`` (GTD7D total mass density,
all switches 1, daily Ap).  f107, f107a and ap are always passed explicitly so pymsis
never tries to download space-weather files.
"""

import numpy as np
import pytest

from edt_gym.core.atmosphere import density_ecef, ecef_to_geodetic, nrlmsise00_density

pymsis = pytest.importorskip("pymsis")

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)

# Acceptance tolerance on the relative mass-density error vs pymsis (0.1 %).  pymsis runs
# the Fortran model in float32, so the port (float64) typically agrees to ~3e-6.
RTOL = 1e-3


def geodetic_to_ecef(lat_deg, lon_deg, alt_km):
    """Forward WGS84 conversion, ECEF metres."""
    lat = np.radians(lat_deg)
    lon = np.radians(lon_deg)
    h = np.asarray(alt_km) * 1e3
    n = WGS84_A / np.sqrt(1.0 - WGS84_E2 * np.sin(lat) ** 2)
    x = (n + h) * np.cos(lat) * np.cos(lon)
    y = (n + h) * np.cos(lat) * np.sin(lon)
    z = (n * (1.0 - WGS84_E2) + h) * np.sin(lat)
    return x, y, z


def random_inputs(rng, n, alt_lo, alt_hi, lon_lo=0.0, lon_hi=360.0):
    alt = rng.uniform(alt_lo, alt_hi, n)
    lat = rng.uniform(-90.0, 90.0, n)
    lon = rng.uniform(lon_lo, lon_hi, n)
    dates = np.datetime64("2024-01-01T00:00:00", "s") + rng.integers(
        0, 366 * 86400, n
    ).astype("timedelta64[s]")
    f107 = rng.uniform(65.0, 250.0, n)
    f107a = rng.uniform(65.0, 250.0, n)
    ap = rng.uniform(0.0, 50.0, n)
    return alt, lat, lon, dates, f107, f107a, ap


def doy_sec(dates):
    """Day of year and UT seconds exactly as pymsis.msis.create_input derives them."""
    doy = (dates.astype("M8[D]") - dates.astype("M8[Y]")) / np.timedelta64(1, "D") + 1.0
    sec = (dates.astype("M8[s]") - dates.astype("M8[D]")) / np.timedelta64(1, "s")
    return doy, sec


def pymsis_density(dates, lon, lat, alt, f107, f107a, ap):
    aps = np.repeat(np.asarray(ap)[:, None], 7, axis=1)
    out = pymsis.calculate(dates, lon, lat, alt, f107, f107a, aps, version=0)
    return out[:, 0]


def port_density(dates, lon, lat, alt, f107, f107a, ap):
    doy, sec = doy_sec(dates)
    return np.array(
        [
            nrlmsise00_density(doy[i], sec[i], alt[i], lat[i], lon[i], f107a[i], f107[i], ap[i])
            for i in range(len(alt))
        ]
    )


def max_rel_err(alt_lo, alt_hi, seed, n=300, lon_lo=0.0, lon_hi=360.0):
    rng = np.random.default_rng(seed)
    alt, lat, lon, dates, f107, f107a, ap = random_inputs(rng, n, alt_lo, alt_hi, lon_lo, lon_hi)
    ref = pymsis_density(dates, lon, lat, alt, f107, f107a, ap)
    got = port_density(dates, lon, lat, alt, f107, f107a, ap)
    assert np.all(np.isfinite(got)) and np.all(got > 0.0)
    return np.max(np.abs(got / ref - 1.0))


def test_density_matches_pymsis_150_1000km():
    """300 random points, 150-1000 km, all lat/lon/LT/doy (2024), f107/f107a 65-250,
    ap 0-50: max relative error vs pymsis version=0 below 0.1 % (RTOL = 1e-3)."""
    assert max_rel_err(150.0, 1000.0, seed=12345) < RTOL


def test_density_matches_pymsis_100_150km():
    """300 random points, 100-150 km (spline/turbopause region): max rel. error < 0.1 %."""
    assert max_rel_err(100.0, 150.0, seed=777) < RTOL


def test_density_matches_pymsis_negative_longitudes():
    """Longitudes in [-180, 0) (pymsis shifts them by +360): max rel. error < 0.1 %."""
    assert max_rel_err(100.0, 1000.0, seed=4242, n=100, lon_lo=-180.0, lon_hi=0.0) < RTOL


def test_density_matches_pymsis_below_100km():
    """Lower-atmosphere branch of GTD7 (0-100 km): max rel. error < 0.1 %."""
    assert max_rel_err(0.0, 100.0, seed=99, n=100) < RTOL


def test_ecef_to_geodetic_round_trip():
    """geodetic -> ECEF -> geodetic at 100-2000 km: |dh| < 1e-6 m, |dlat| < 1e-10 deg,
    east-west error |dlon| cos(lat) < 1e-10 deg (longitude is undefined at the poles)."""
    rng = np.random.default_rng(2024)
    n = 2000
    lat = np.concatenate((rng.uniform(-90.0, 90.0, n), [90.0, -90.0, 0.0, 89.999999]))
    lon = np.concatenate((rng.uniform(-180.0, 180.0, n), [10.0, -20.0, 180.0, 45.0]))
    alt = np.concatenate((rng.uniform(100.0, 2000.0, n), [400.0, 1500.0, 100.0, 700.0]))
    x, y, z = geodetic_to_ecef(lat, lon, alt)
    out = np.array([ecef_to_geodetic(x[i], y[i], z[i]) for i in range(len(x))])
    dlat = np.abs(out[:, 0] - lat)
    dlon = np.abs((out[:, 1] - lon + 180.0) % 360.0 - 180.0) * np.cos(np.radians(lat))
    dh_m = np.abs(out[:, 2] - alt) * 1e3
    assert dlat.max() < 1e-10
    assert dlon.max() < 1e-10
    assert dh_m.max() < 1e-6


def test_density_ecef_matches_pymsis():
    """density_ecef at random ECEF points (built from random geodetic coordinates,
    150-1000 km) vs pymsis at those geodetic coordinates: max rel. error < 0.1 %."""
    rng = np.random.default_rng(31337)
    n = 200
    alt, lat, lon, dates, f107, f107a, ap = random_inputs(rng, n, 150.0, 1000.0, -180.0, 180.0)
    x, y, z = geodetic_to_ecef(lat, lon, alt)
    doy, sec = doy_sec(dates)
    got = np.array(
        [
            density_ecef(x[i], y[i], z[i], doy[i], sec[i], f107a[i], f107[i], ap[i])
            for i in range(n)
        ]
    )
    ref = pymsis_density(dates, lon, lat, alt, f107, f107a, ap)
    assert np.max(np.abs(got / ref - 1.0)) < RTOL
