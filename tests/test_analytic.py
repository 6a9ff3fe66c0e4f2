"""The simulator against analytic results: two-body invariants, the libration's Jacobi
integral and small-oscillation frequencies, J2 secular rates, and the decay rate under
a constant Lorentz drag. Each test states what it compares and to what tolerance."""

import math

import numpy as np
import pytest

from edt_gym import Environment, InitialLibration, InitialOrbit, Settings, Simulator
from edt_gym.constants import J2, MU_EARTH, R_EARTH
from edt_gym.core.dynamics import j2_acceleration
from edt_gym.core.elements import mee_to_rv, orbital_frame

QUIET = Environment(atmosphere="none", j2=False)  # no drag, no J2; current zero => no Lorentz


def _run(sim, n_steps, current=0.0):
    states = [sim.states.copy()]
    for _ in range(n_steps):
        sim.step(current)
        states.append(sim.states.copy())
    return np.array(states)[:, 0, :]


def test_two_body_elements_constant_and_kepler_phase():
    """No perturbations, e = 0.05: p, f, g, h, k constant to 1e-10 relative over 10 orbits,
    and L follows Kepler's equation (solved independently) to 1e-8 rad."""
    orbit = InitialOrbit(altitude=700e3, eccentricity=0.05, inclination_deg=44.0,
                         raan_deg=30.0, arg_perigee_deg=40.0, true_anomaly_deg=0.0)
    sim = Simulator(orbit=orbit, environment=QUIET)
    a = orbit.a
    period = 2 * math.pi * math.sqrt(a**3 / MU_EARTH)
    n_steps = int(10 * period / 60.0)
    s = _run(sim, n_steps)
    for j in range(5):
        scale = abs(s[0, j]) if j == 0 else max(abs(s[0, j]), 1e-2)
        assert np.max(np.abs(s[:, j] - s[0, j])) / scale < 1e-10
    t = 60.0 * n_steps
    m_anom = math.sqrt(MU_EARTH / a**3) * t
    ecc_anom = m_anom
    for _ in range(50):
        residual = ecc_anom - 0.05 * math.sin(ecc_anom) - m_anom
        ecc_anom -= residual / (1 - 0.05 * math.cos(ecc_anom))
    nu = 2 * math.atan2(math.sqrt(1.05) * math.sin(ecc_anom / 2),
                        math.sqrt(0.95) * math.cos(ecc_anom / 2))
    expected_L = math.radians(70.0) + nu + 2 * math.pi * math.floor(m_anom / (2 * math.pi) + 0.5)
    diff = (s[-1, 5] - expected_L + math.pi) % (2 * math.pi) - math.pi
    assert abs(diff) < 1e-8


def _jacobi(s, omega):
    th, ph, thd, phd = s[:, 6], s[:, 7], s[:, 8], s[:, 9]
    return (0.5 * (thd**2 * np.cos(ph) ** 2 + phd**2) - 0.5 * omega**2 * np.cos(ph) ** 2
            - 1.5 * omega**2 * np.cos(ph) ** 2 * np.cos(th) ** 2)


def test_jacobi_integral_conserved():
    """Circular orbit, no perturbations, a large libration (30 deg pitch, 20 deg roll):
    the Jacobi integral of (8), H = (thd^2 cos^2 phi + phd^2)/2 - w^2 cos^2 phi / 2
    - 3/2 w^2 cos^2 phi cos^2 theta, is conserved to 1e-8 relative over 10 orbits."""
    lib = InitialLibration(pitch_deg=30.0, roll_deg=20.0, pitch_rate=2e-4, roll_rate=-1e-4)
    sim = Simulator(libration=lib, environment=QUIET)
    omega = math.sqrt(MU_EARTH / InitialOrbit().a ** 3)
    s = _run(sim, int(10 * 2 * math.pi / omega / 60.0))
    h = _jacobi(s, omega)
    assert np.max(np.abs(h - h[0])) / abs(h[0]) < 1e-8
    assert np.ptp(s[:, 6]) > 0.5  # the libration really moved


def _frequency(t, x):
    """Angular frequency from the mean spacing of upward zero crossings."""
    idx = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return 2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])


@pytest.mark.parametrize("axis,expected", [(6, math.sqrt(3.0)), (7, 2.0)])
def test_small_libration_frequencies(axis, expected):
    """Small librations on a circular orbit: in-plane sqrt(3) n, out-of-plane 2 n (the
    linearised (8)), within 1 %."""
    lib = InitialLibration(pitch_deg=0.5 if axis == 6 else 0.0,
                           roll_deg=0.5 if axis == 7 else 0.0)
    sim = Simulator(libration=lib, environment=QUIET, settings=Settings(control_period=20.0))
    n = math.sqrt(MU_EARTH / InitialOrbit().a ** 3)
    steps = int(6 * 2 * math.pi / n / 20.0)
    s = _run(sim, steps)
    t = 20.0 * np.arange(steps + 1)
    w = _frequency(t, s[:, axis])
    assert abs(w / n - expected) / expected < 0.01


def test_j2_acceleration_matches_potential_gradient():
    """The RSW J2 acceleration (A5) against the gradient of the J2 potential in Cartesian
    form, a = -mu J2 R^2 / (2 r^5) * 3 [x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2),
    z (3 - 5 z^2/r^2)], to 1e-12 relative."""
    rng = np.random.default_rng(5)
    for _ in range(100):
        p = rng.uniform(6.7e6, 8e6)
        f, g = rng.uniform(-0.05, 0.05, 2)
        h, k = rng.uniform(-1.0, 1.0, 2)
        L = rng.uniform(0, 2 * math.pi)
        r, v = mee_to_rv(p, f, g, h, k, L, MU_EARTH)
        x, y, z = r
        rm = math.sqrt(x * x + y * y + z * z)
        c = -1.5 * MU_EARTH * J2 * R_EARTH**2 / rm**5
        zz = 5 * z * z / rm**2
        cart = np.array([c * x * (1 - zz), c * y * (1 - zz), c * z * (3 - zz)])
        ex, ey, ez = orbital_frame(*r, *v)
        rsw = np.array([cart @ np.array(ex), cart @ np.array(ey), cart @ np.array(ez)])
        got = np.array(j2_acceleration(p, f, g, h, k, L))
        assert np.linalg.norm(got - rsw) / np.linalg.norm(rsw) < 1e-12


def test_j2_secular_rates():
    """J2 alone, e = 0.05, i = 44 deg, 10 days: the fitted RAAN and argument-of-perigee
    rates within 1 % of -3/2 n J2 (R/p)^2 cos i and 3/4 n J2 (R/p)^2 (5 cos^2 i - 1)."""
    orbit = InitialOrbit(altitude=800e3, eccentricity=0.05, inclination_deg=44.0)
    sim = Simulator(orbit=orbit, environment=Environment(atmosphere="none", j2=True),
                    settings=Settings(control_period=600.0))
    s = _run(sim, 10 * 144)
    t = 600.0 * np.arange(len(s))
    raan = np.unwrap(np.arctan2(s[:, 4], s[:, 3]))
    argp = np.unwrap(np.arctan2(s[:, 2], s[:, 1]) - raan)
    p = np.mean(s[:, 0])
    e2 = np.mean(s[:, 1] ** 2 + s[:, 2] ** 2)
    a = p / (1 - e2)
    n = math.sqrt(MU_EARTH / a**3)
    i = math.radians(44.0)
    k = n * J2 * (R_EARTH / p) ** 2
    raan_rate = np.polyfit(t, raan, 1)[0]
    argp_rate = np.polyfit(t, argp, 1)[0]
    assert abs(raan_rate / (-1.5 * k * math.cos(i)) - 1) < 0.01
    assert abs(argp_rate / (0.75 * k * (5 * math.cos(i) ** 2 - 1)) - 1) < 0.01


def test_constant_current_decay_rate():
    """A field held along the orbit normal, B = (0, 0, 3e-5 T), equal end masses (no
    Lorentz torque, so the tether stays vertical), 0.1 A, circular orbit: the along-track
    force -I l B_z gives da/dt = 2 sqrt(a^3/mu) D_y; the semi-major axis after one day
    matches the integrated a(t) = (a0^-1/2 - D t / sqrt(mu))^-2 within 1 % of the decay."""
    from edt_gym import TetherSystem

    system = TetherSystem(main_mass=300.0, sub_mass=300.0)
    bz = 3e-5
    sim = Simulator(system=system, environment=QUIET, fixed_field_orbital=(0.0, 0.0, bz))
    a0 = sim.semi_major_axis[0]
    for _ in range(1440):
        sim.step(0.1)
    d_y = -0.1 * system.tether_length * bz / system.total_mass
    t = 86400.0
    a_expected = (a0**-0.5 - d_y * t / math.sqrt(MU_EARTH)) ** -2
    decay, decay_expected = a0 - sim.semi_major_axis[0], a0 - a_expected
    assert decay_expected > 500.0
    assert abs(decay - decay_expected) / decay_expected < 0.01
    assert np.max(np.abs(sim.libration[0, :2])) < 1e-3


def test_rigid_tether_reference_decay_rate():
    """The rigid-tether reference (Settings(rigid_tether=True), baselines.reference): from a
    librating start the tether is held on the local vertical, the current is +-I_max with
    the sign of E_m; with B = (0, 0, -3e-5 T) along the orbit normal E_m < 0, so I = -0.1 A
    and the along-track force -I l B_z = -0.1 l |B_z| is a drag. The paper's unequal masses
    (a Lorentz torque that would pump the libration) do not matter: a after one day matches
    a(t) = (a0^-1/2 - D t / sqrt(mu))^-2 within 1 % of the decay, and the libration stays 0."""
    from baselines.reference import RigidTetherReference
    from edt_gym import TetherSystem

    system = TetherSystem()
    bz = -3e-5
    sim = Simulator(system=system, environment=QUIET, fixed_field_orbital=(0.0, 0.0, bz),
                    libration=InitialLibration(pitch_deg=20.0, roll_deg=-10.0, pitch_rate=1e-4),
                    settings=Settings(rigid_tether=True))
    assert np.all(sim.libration == 0.0)
    a0 = sim.semi_major_axis[0]
    result = sim.run_deorbit(RigidTetherReference(), max_days=1.0, progress=False)
    d_y = -0.1 * system.tether_length * abs(bz) / system.total_mass
    a_expected = (a0**-0.5 - d_y * 86400.0 / math.sqrt(MU_EARTH)) ** -2
    decay, decay_expected = a0 - sim.semi_major_axis[0], a0 - a_expected
    assert decay_expected > 500.0
    assert abs(decay - decay_expected) / decay_expected < 0.01
    assert np.all(sim.libration == 0.0) and result.on_fraction[0] == 1.0
    assert np.all(result.history[0]["current"] == -0.1)
