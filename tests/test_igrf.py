"""Tests of edt_gym.core.igrf (IGRF synthesis kernels) against ppigrf and analytic limits."""

import datetime as dt

import numpy as np
import pytest

from edt_gym.core.igrf import (
    IGRF_REFERENCE_RADIUS,
    IGRFModel,
    decimal_year,
    igrf_coefficients_at,
    igrf_field_ecef,
    igrf_field_spherical,
    load_igrf,
)

ppigrf_mod = pytest.importorskip("ppigrf.ppigrf")

A_KM = IGRF_REFERENCE_RADIUS / 1e3
SHC_FILES = {"igrf13": ppigrf_mod.shc_fn_igrf13, "igrf14": ppigrf_mod.shc_fn_igrf14}
SPANS = {"igrf13": (1950, 2025), "igrf14": (1950, 2030)}


def coefficients(generation, year):
    model = load_igrf(generation)
    g = np.zeros((14, 14))
    h = np.zeros((14, 14))
    igrf_coefficients_at(year, model.epochs, model.g, model.h, g, h)
    return g, h


def sph_to_ecef(br, bt, bp, colat, lon):
    """Rotate (B_r, B_theta, B_phi) to ECEF: B = B_r r^ + B_theta theta^ + B_phi phi^."""
    st, ct, sp, cp = np.sin(colat), np.cos(colat), np.sin(lon), np.cos(lon)
    r_hat = np.array([st * cp, st * sp, ct])
    t_hat = np.array([ct * cp, ct * sp, -st])
    p_hat = np.array([-sp, cp, 0.0])
    return br * r_hat + bt * t_hat + bp * p_hat


def ecef_position(r, colat, lon):
    return r * np.array([np.sin(colat) * np.cos(lon), np.sin(colat) * np.sin(lon), np.cos(colat)])


# ---------------------------------------------------------------------------------------
# Coefficient file and time handling
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("generation,last", [("igrf13", 2025.0), ("igrf14", 2030.0)])
def test_load_igrf_structure(generation, last):
    """Shapes, epochs, span, a known coefficient (g10(1900) = -31543 nT), zero padding,
    caching and read-only arrays."""
    model = load_igrf(generation)
    assert isinstance(model, IGRFModel)
    assert model.generation == generation
    k = model.epochs.size
    assert model.g.shape == (k, 14, 14) and model.h.shape == (k, 14, 14)
    np.testing.assert_array_equal(model.epochs, 1900.0 + 5.0 * np.arange(k))
    assert model.span == (1900.0, last)
    assert model.g[0, 1, 0] == -31543.0 and model.h[0, 1, 1] == 5922.0
    assert np.all(model.g[:, 0, :] == 0.0) and np.all(model.h[:, :, 0] == 0.0)
    assert np.all(np.triu(model.g, 1) == 0.0) and np.all(np.triu(model.h, 1) == 0.0)
    assert load_igrf(generation) is model
    assert not model.g.flags.writeable


def test_load_igrf_unknown_generation():
    """An unknown generation raises ValueError naming the parameter and the valid names."""
    with pytest.raises(ValueError, match="generation") as err:
        load_igrf("nope")
    assert "nope" in str(err.value) and "igrf13" in str(err.value) and "igrf14" in str(err.value)


def test_decimal_year_convention():
    """decimal_year is exact (== E) at Jan 1 of each 5-year epoch E, linear in elapsed time
    inside the 5-year interval (ppigrf's time interpolation), within 0.6 day of the calendar
    decimal year, and identical for datetime / datetime64 / date / tz-aware inputs (1e-12)."""
    for e in (1950, 2000, 2020, 2025):
        assert decimal_year(dt.datetime(e, 1, 1)) == float(e)
        assert decimal_year(np.datetime64(f"{e}-01-01")) == float(e)
    t0, t1 = dt.datetime(2020, 1, 1), dt.datetime(2025, 1, 1)  # 1827 days
    t = dt.datetime(2021, 1, 1)
    assert decimal_year(t) == pytest.approx(2020.0 + 5.0 * 366.0 / 1827.0, abs=1e-12)
    calendar = 2021.0
    assert abs(decimal_year(t) - calendar) < 0.6 / 365.0
    mid = t0 + (t1 - t0) / 2
    assert decimal_year(mid) == pytest.approx(2022.5, abs=1e-12)
    t = dt.datetime(2023, 7, 14, 5, 6, 7, 123456)
    ref = decimal_year(t)
    assert decimal_year(np.datetime64(t)) == pytest.approx(ref, abs=1e-12)
    assert decimal_year(np.datetime64(t, "ns")) == pytest.approx(ref, abs=1e-12)
    aware = t.replace(tzinfo=dt.timezone(dt.timedelta(hours=2)))
    assert decimal_year(aware) == pytest.approx(decimal_year(t - dt.timedelta(hours=2)), abs=1e-12)
    assert decimal_year(dt.date(2023, 7, 14)) == decimal_year(dt.datetime(2023, 7, 14))
    with pytest.raises(TypeError):
        decimal_year(2023.5)


def test_coefficients_at_epochs_and_interpolation():
    """At an epoch and at the last epoch the interpolated coefficients equal the file column
    times 1e-9 (tesla) to 1e-12 relative; half-way they equal the mean of two columns."""
    model = load_igrf("igrf14")
    for k in (0, 10, model.epochs.size - 2, model.epochs.size - 1):
        g, h = coefficients("igrf14", model.epochs[k])
        np.testing.assert_allclose(g, model.g[k] * 1e-9, rtol=1e-12, atol=0)
        np.testing.assert_allclose(h, model.h[k] * 1e-9, rtol=1e-12, atol=0)
    g, h = coefficients("igrf14", 2022.5)
    np.testing.assert_allclose(g, 0.5e-9 * (model.g[24] + model.g[25]), rtol=1e-12, atol=1e-25)
    np.testing.assert_allclose(h, 0.5e-9 * (model.h[24] + model.h[25]), rtol=1e-12, atol=1e-25)


# ---------------------------------------------------------------------------------------
# Field synthesis
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("generation", ["igrf13", "igrf14"])
def test_field_matches_ppigrf(generation):
    """igrf_field_spherical and igrf_field_ecef (rotated to spherical) vs
    ppigrf.igrf_gc (Br, Btheta, Bphi in nT) at 250 random points (seed 12345):
    r = a + 100..2000 km, colatitude 0.5..179.5 deg, longitude 0..360 deg, random instants
    in 1950..2025 (IGRF-13) / 1950..2030 (IGRF-14).  Max abs difference < 0.1 nT."""
    rng = np.random.default_rng(12345)
    npts = 250
    r_km = A_KM + rng.uniform(100.0, 2000.0, npts)
    theta = rng.uniform(0.5, 179.5, npts)
    phi = rng.uniform(0.0, 360.0, npts)
    y0, y1 = SPANS[generation]
    start = dt.datetime(y0, 1, 1)
    seconds = rng.uniform(0.0, (dt.datetime(y1, 1, 1) - start).total_seconds(), npts)
    dates = [start + dt.timedelta(seconds=float(s)) for s in seconds]
    # ppigrf evaluates every date at every point: output (n_dates, n_points); take the diagonal
    ref = ppigrf_mod.igrf_gc(r_km, theta, phi, dates, coeff_fn=SHC_FILES[generation])
    ref = np.stack([np.diag(c) for c in ref], axis=1)  # (npts, 3) [nT]
    ours = np.empty((npts, 3))
    ours_ecef = np.empty((npts, 3))
    for i in range(npts):
        g, h = coefficients(generation, decimal_year(dates[i]))
        colat, lon = np.radians(theta[i]), np.radians(phi[i])
        ours[i] = igrf_field_spherical(r_km[i] * 1e3, colat, lon, g, h, 13)
        b = np.array(igrf_field_ecef(*ecef_position(r_km[i] * 1e3, colat, lon), g, h, 13))
        st, ct, sp, cp = np.sin(colat), np.cos(colat), np.sin(lon), np.cos(lon)
        ours_ecef[i] = (
            b @ np.array([st * cp, st * sp, ct]),
            b @ np.array([ct * cp, ct * sp, -st]),
            b @ np.array([-sp, cp, 0.0]),
        )
    assert np.max(np.abs(ours * 1e9 - ref)) < 0.1
    assert np.max(np.abs(ours_ecef * 1e9 - ref)) < 0.1


def test_ecef_matches_rotated_spherical():
    """igrf_field_ecef vs igrf_field_spherical rotated to ECEF at 300 random points
    (r = a + 0..3000 km, any colatitude/longitude, IGRF-14 at 2027.3, nmax 13 and 7):
    |difference| / |B| < 1e-12 for every point."""
    rng = np.random.default_rng(7)
    g, h = coefficients("igrf14", 2027.3)
    worst = 0.0
    for nmax in (13, 7):
        for _ in range(300):
            r = IGRF_REFERENCE_RADIUS + rng.uniform(0.0, 3000e3)
            colat, lon = rng.uniform(0.0, np.pi), rng.uniform(-np.pi, 2.0 * np.pi)
            ref = sph_to_ecef(*igrf_field_spherical(r, colat, lon, g, h, nmax), colat, lon)
            b = np.array(igrf_field_ecef(*ecef_position(r, colat, lon), g, h, nmax))
            worst = max(worst, np.linalg.norm(b - ref) / np.linalg.norm(ref))
    assert worst < 1e-12


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_poles(sign):
    """On the rotation axis (x = y = 0, north and south):
    - igrf_field_ecef is finite and equals igrf_field_spherical at colat = 0 / pi
      (any longitude, rotated to ECEF) to 1e-12 relative (the standard B_phi limit);
    - it is the limit of off-axis values: at an offset of d = 1e-6 rad (and 1e-8 rad) from
      the pole the relative difference is below 5 d, i.e. it vanishes linearly with d
      (the field really changes by ~1.5 d, so 1e-6 relative is only reached for d <~ 5e-7)."""
    g, h = coefficients("igrf14", 2024.0)
    r = IGRF_REFERENCE_RADIUS + 700e3
    b0 = np.array(igrf_field_ecef(0.0, 0.0, sign * r, g, h, 13))
    assert np.all(np.isfinite(b0))
    pole = 0.0 if sign > 0 else np.pi
    for lon in (0.0, 1.0, 2.5, -2.0):
        ref = sph_to_ecef(*igrf_field_spherical(r, pole, lon, g, h, 13), pole, lon)
        assert np.linalg.norm(ref - b0) / np.linalg.norm(b0) < 1e-12
        for d in (1e-6, 1e-8):
            colat = d if sign > 0 else np.pi - d
            b1 = np.array(igrf_field_ecef(*ecef_position(r, colat, lon), g, h, 13))
            assert np.linalg.norm(b1 - b0) / np.linalg.norm(b0) < 5.0 * d


def dipole_field(pos, g10, g11, h11):
    """B = (a^3/r^3) [3 (m . r^) r^ - m] with m = (g11, h11, g10) in ECEF axes (from the
    degree-1 potential V = a^3 (m . r) / r^3)."""
    r = np.linalg.norm(pos)
    rh = pos / r
    m = np.array([g11, h11, g10])
    return (IGRF_REFERENCE_RADIUS / r) ** 3 * (3.0 * (m @ rh) * rh - m)


def test_degree_one_is_dipole():
    """With only g10, g11, h11 nonzero (IGRF-14 2020 values, in tesla), both kernels equal the
    analytic dipole (dipole_field) to 1e-12 relative (norm), with nmax = 13 and nmax = 1;
    also nmax = 1 with the full coefficient set gives that same dipole."""
    g_full, h_full = coefficients("igrf14", 2020.0)
    g = np.zeros((14, 14))
    h = np.zeros((14, 14))
    g[1, 0], g[1, 1], h[1, 1] = g_full[1, 0], g_full[1, 1], h_full[1, 1]
    rng = np.random.default_rng(3)
    for _ in range(100):
        r = IGRF_REFERENCE_RADIUS + rng.uniform(0.0, 5000e3)
        colat, lon = rng.uniform(0.0, np.pi), rng.uniform(0.0, 2.0 * np.pi)
        pos = ecef_position(r, colat, lon)
        ref = dipole_field(pos, g[1, 0], g[1, 1], h[1, 1])
        scale = np.linalg.norm(ref)
        cases = [(g, h, 13), (g, h, 1), (g_full, h_full, 1)]
        for gg, hh, nmax in cases:
            b = np.array(igrf_field_ecef(*pos, gg, hh, nmax))
            assert np.linalg.norm(b - ref) / scale < 1e-12
            bs = sph_to_ecef(*igrf_field_spherical(r, colat, lon, gg, hh, nmax), colat, lon)
            assert np.linalg.norm(bs - ref) / scale < 1e-12
    # on the axis (r^ = z^): B = (a/r)^3 (-g11, -h11, 2 g10)
    r = 7.0e6
    b = np.array(igrf_field_ecef(0.0, 0.0, r, g, h, 13))
    ref = (IGRF_REFERENCE_RADIUS / r) ** 3 * np.array([-g[1, 1], -h[1, 1], 2.0 * g[1, 0]])
    assert np.linalg.norm(b - ref) / np.linalg.norm(ref) < 1e-12
