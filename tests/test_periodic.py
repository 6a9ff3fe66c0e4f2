"""The periodic-libration work estimate (baselines.optimal.periodic).

Checked on the one case with a closed form: an equatorial orbit under an untilted dipole,
where the field is along the orbit normal everywhere. There the model reduces to

    theta'' = 2 (theta' + 1) phi' tan(phi) - 3 sin(theta) cos(theta) - T f
    phi''   = -[(theta' + 1)^2 + 3 cos^2(theta)] sin(phi) cos(phi)
    work    = f cos(theta) cos(phi)        (rigid tether: 1),   T = C_u I_max

written out here independently of the CasADi model, and re-integrated with scipy's DOP853.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from baselines.optimal.dipole import Dipole
from baselines.optimal.model import control_coefficient
from baselines.optimal.periodic import periodic_work, work_estimate
from edt_gym.params import TetherSystem

UNTILTED = Dipole(0.0, 0.0, 8.0e15)
ALTITUDE = 500e3
SEGMENTS = 32


def system_with_authority(authority):
    c_u = control_coefficient(TetherSystem(), UNTILTED.moment)
    return TetherSystem(max_current=authority / c_u)


def reintegrate(result, authority, orbits=1, states=False):
    """DOP853 (rtol 1e-11) through the solution's piecewise-constant fractions over
    ``orbits`` orbits: the end state (with ``states``, every segment's end) and the mean
    work per radian."""
    n = len(result.fractions)
    h = 2 * math.pi * orbits / n
    y = np.append(result.states[0], 0.0)
    ends = []
    for j, f in enumerate(result.fractions):
        def rhs(s, z, f=f):
            th, ph, dth, dph = z[:4]
            return [dth, dph,
                    2 * (dth + 1) * dph * math.tan(ph) - 3 * math.sin(th) * math.cos(th)
                    - authority * f,
                    -((dth + 1) ** 2 + 3 * math.cos(th) ** 2) * math.sin(ph) * math.cos(ph),
                    f * math.cos(th) * math.cos(ph)]
        y = solve_ivp(rhs, (j * h, (j + 1) * h), y, method="DOP853", rtol=1e-11,
                      atol=1e-12).y[:, -1]
        ends.append(y[:4])
    return np.array(ends) if states else y[:4], y[4] / (2 * math.pi * orbits)


@pytest.mark.parametrize("bound_deg", [20.0, 45.0])
def test_constant_field_solution_is_periodic_and_beats_the_steady_tilt(bound_deg):
    authority = 3.0
    r = periodic_work(system_with_authority(authority), UNTILTED, 0.0, ALTITUDE, 0.0,
                      angle_bound_deg=bound_deg, segments_per_orbit=SEGMENTS)
    assert r.success
    # The rigid tether's |E_m / E_0| is 1 everywhere on this orbit (to the midpoint rule).
    assert r.rigid_work == pytest.approx(1.0, abs=1e-12)
    # Re-integrated independently: back to its start and the same work, to the RK4
    # transcription's accuracy (2 substeps of 2 pi / 32).
    end, work = reintegrate(r, authority)
    np.testing.assert_allclose(end, r.states[0], atol=2e-4)
    assert work == pytest.approx(r.work, abs=2e-4)
    # Within the bound, and never above the rigid tether (|cos theta cos phi| <= 1).
    assert np.all(np.abs(r.states[:, :2]) <= math.radians(bound_deg) + 1e-6)
    assert r.work <= 1.0 + 1e-9
    # At least the steady tilt's work at the bound or at 35.26 deg, the closed-form
    # feasible solution f = 3 sin(theta) cos(theta) / T (f <= 1 here).
    tilt = math.radians(min(bound_deg, math.degrees(math.atan(1 / math.sqrt(2)))))
    steady = 3 * math.sin(tilt) * math.cos(tilt) ** 2 / authority
    assert r.work >= steady - 1e-6


def test_a_weak_current_keeps_the_tether_near_the_vertical():
    # T = 0.05: the gravity gradient holds the tether within a degree, so the most work
    # is within 0.1 % of the rigid tether's.
    r = periodic_work(system_with_authority(0.05), UNTILTED, 0.0, ALTITUDE, 0.0,
                      segments_per_orbit=SEGMENTS)
    assert 0.999 <= r.ratio <= 1.0 + 1e-9
    assert np.max(np.abs(r.states[:, :2])) < math.radians(1.0)


def test_work_estimate_averages_work_over_longitudes():
    b = work_estimate(system_with_authority(3.0), UNTILTED, 0.0, ALTITUDE,
                   longitudes_deg=(0.0, 90.0), angle_bound_deg=20.0,
                   segments_per_orbit=SEGMENTS)
    # Untilted, the longitude does not matter.
    assert b.orbits[0].work == pytest.approx(b.orbits[1].work, abs=1e-6)
    assert b.ratio == pytest.approx(sum(o.work for o in b.orbits)
                                    / sum(o.rigid_work for o in b.orbits), rel=1e-12)


@pytest.mark.parametrize("kwargs, name", [
    ({"angle_bound_deg": 0.0}, "angle_bound_deg"),
    ({"angle_bound_deg": 85.0}, "angle_bound_deg"),
    ({"orbits": 0}, "orbits"),
    ({"segments_per_orbit": 4}, "segments_per_orbit"),
])
def test_bad_arguments_are_refused_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        periodic_work(TetherSystem(), UNTILTED, 0.0, ALTITUDE, 0.0, **kwargs)


def test_no_longitudes_is_refused():
    with pytest.raises(ValueError, match="longitudes_deg"):
        work_estimate(TetherSystem(), UNTILTED, 0.0, ALTITUDE, longitudes_deg=())
