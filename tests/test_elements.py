"""Element conversions: modified equinoctial <-> classical <-> Cartesian round trips.

Tolerance 1e-12 (relative for lengths and speeds, absolute in radians for angles),
over random orbits that avoid the retrograde-equatorial singularity of the prograde set.
"""

import math

import numpy as np

from edt_gym.constants import MU_EARTH
from edt_gym.core.elements import classical_to_mee, mee_to_classical, mee_to_rv, rv_to_mee


def _wrap(x):
    return (x + math.pi) % (2 * math.pi) - math.pi


def _random_orbits(n=300, seed=1):
    rng = np.random.default_rng(seed)
    a = rng.uniform(6.6e6, 4.2e7, n)
    e = rng.uniform(0.0, 0.9, n)
    i = rng.uniform(0.01, math.pi - 0.2, n)
    raan, argp, nu = (rng.uniform(-math.pi, math.pi, n) for _ in range(3))
    return zip(a, e, i, raan, argp, nu)


def test_classical_mee_round_trip():
    for a, e, i, raan, argp, nu in _random_orbits():
        back = mee_to_classical(*classical_to_mee(a, e, i, raan, argp, nu))
        assert abs(back[0] - a) / a < 1e-12
        assert abs(back[1] - e) < 1e-12
        assert abs(back[2] - i) < 1e-12
        assert abs(_wrap(back[3] - raan)) < 1e-12
        assert abs(_wrap(back[4] - argp)) < 1e-10 / max(e, 1e-2)  # argp ill-posed as e->0
        assert abs(_wrap(back[5] - nu)) < 1e-10 / max(e, 1e-2)


def test_mee_cartesian_round_trip():
    for orbit in _random_orbits(seed=2):
        mee = classical_to_mee(*orbit)
        r, v = mee_to_rv(*mee, MU_EARTH)
        back = rv_to_mee(*r, *v, MU_EARTH)
        assert abs(back[0] - mee[0]) / mee[0] < 1e-12
        for j in (1, 2, 3, 4):
            assert abs(back[j] - mee[j]) < 1e-12 * max(1.0, abs(mee[j]))
        assert abs(_wrap(back[5] - mee[5])) < 1e-12
        r2, v2 = mee_to_rv(*back, MU_EARTH)
        assert np.linalg.norm(np.subtract(r2, r)) / np.linalg.norm(r) < 1e-12
        assert np.linalg.norm(np.subtract(v2, v)) / np.linalg.norm(v) < 1e-12


def test_cartesian_matches_classical_geometry():
    """Independent check of mee_to_rv: the perifocal formula r = p/(1+e cos nu) rotated by
    R3(-raan) R1(-i) R3(-argp), to 1e-12 relative."""
    for a, e, i, raan, argp, nu in _random_orbits(50, seed=3):
        p = a * (1 - e * e)
        rp = p / (1 + e * math.cos(nu)) * np.array([math.cos(nu), math.sin(nu), 0.0])
        vp = math.sqrt(MU_EARTH / p) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])

        def r3(x):
            return np.array([[math.cos(x), -math.sin(x), 0], [math.sin(x), math.cos(x), 0],
                             [0, 0, 1]])

        def r1(x):
            return np.array([[1, 0, 0], [0, math.cos(x), -math.sin(x)],
                             [0, math.sin(x), math.cos(x)]])

        q = r3(raan) @ r1(i) @ r3(argp)
        r, v = mee_to_rv(*classical_to_mee(a, e, i, raan, argp, nu), MU_EARTH)
        assert np.linalg.norm(q @ rp - r) / np.linalg.norm(rp) < 1e-12
        assert np.linalg.norm(q @ vp - v) / np.linalg.norm(vp) < 1e-12
