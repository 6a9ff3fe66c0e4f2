"""One simulated day under strategy 2 (chi = 18 deg, IGRF-13, NRLMSISE-00 drag, J2): the
compiled fixed-step simulator against scipy's DOP853 at rtol 1e-11 on the plain numpy
right-hand side of ``edt_gym.reference`` (density from pymsis at every call, field from
the independent spherical synthesis at every call), driven period by period by the same
currents. Tolerances: theta and phi within 1e-4 rad, osculating a within 1 m, at every
control period boundary of the day."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from baselines.direct import strategy_2
from edt_gym import Simulator
from edt_gym.reference import ReferenceModel

ATOL = np.array([1e-5, 1e-11, 1e-11, 1e-11, 1e-11, 1e-11, 1e-11, 1e-11, 1e-14, 1e-14])


def _a(y):
    return y[0] / (1 - y[1] ** 2 - y[2] ** 2)


@pytest.mark.slow
def test_one_day_against_dop853():
    sim = Simulator()
    result = sim.run_deorbit(strategy_2(18.0), max_days=1.0, record_interval=60.0,
                             progress=False)
    hist = result.history[0]
    currents = hist["current"]
    assert len(currents) == 1440 and 0 < np.count_nonzero(currents) < 1440

    # Re-run the fixed-step simulator with the same currents, keeping every state.
    sim2 = Simulator()
    ours = [sim2.states[0].copy()]
    for c in currents:
        sim2.step(c)
        ours.append(sim2.states[0].copy())
    ours = np.array(ours)
    np.testing.assert_allclose(ours[-1], sim.states[0], rtol=0, atol=1e-9)

    model = ReferenceModel(sim.systems[0], sim.environments[0])
    # Integrate each run of equal currents in one go (DOP853 restarts are what cost),
    # stopping at every period boundary to compare.
    y = ours[0].copy()
    max_angle, max_a = 0.0, 0.0
    j = 0
    first_step = None
    while j < len(currents):
        k = j
        while k + 1 < len(currents) and currents[k + 1] == currents[j]:
            k += 1
        sol = solve_ivp(model, (60.0 * j, 60.0 * (k + 1)), y, method="DOP853", rtol=1e-11,
                        atol=ATOL, args=(float(currents[j]),), first_step=first_step,
                        t_eval=60.0 * np.arange(j + 1, k + 2))
        assert sol.success
        y = sol.y[:, -1]
        for col, n in enumerate(range(j + 1, k + 2)):
            max_angle = max(max_angle, np.max(np.abs(sol.y[6:8, col] - ours[n, 6:8])))
            max_a = max(max_a, abs(_a(sol.y[:, col]) - _a(ours[n])))
        first_step = min(60.0, float(np.diff(sol.t[-2:])[0])) if sol.t.size > 1 else None
        j = k + 1
    assert max_angle < 1e-4, max_angle
    assert max_a < 1.0, max_a
    # The day really exercised the model: the libration moved and the orbit decayed.
    assert np.max(np.abs(ours[:, 6])) > 0.1
    assert _a(ours[0]) - _a(ours[-1]) > 100.0
