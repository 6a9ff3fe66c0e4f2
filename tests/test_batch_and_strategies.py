"""Batch consistency and the direct strategies' switch logic."""

import math

import numpy as np
import pytest

from baselines.direct import DirectStrategy, strategy_1, strategy_2
from edt_gym import InitialLibration, InitialOrbit, Simulator
from edt_gym.core.layout import (
    KIND_CONSTANT_SWITCHED,
    KIND_SIGNED_SWITCHED,
    TEST_LITERAL,
    TEST_PHYSICAL,
)
from edt_gym.core.propagate import direct_current
from edt_gym.observation import observe


def test_batch_equals_single_runs():
    """A batch of 5 different systems (inclinations, strategies, initial libration), run in
    the parallel kernel, equals 5 single runs in the serial kernel to 1e-12."""
    orbits = [InitialOrbit(inclination_deg=i) for i in (44.0, 65.0, 30.0, 80.0, 44.0)]
    libs = [InitialLibration(pitch_deg=p) for p in (0.0, 5.0, -10.0, 20.0, 1.0)]
    controls = [strategy_2(18), strategy_1(12), strategy_2(25), strategy_1(15),
                strategy_2(12, switch_test="physical")]
    batch = Simulator(orbit=orbits, libration=libs)
    rb = batch.run_deorbit(controls, max_days=0.5, progress=False)
    for i in range(5):
        single = Simulator(orbit=orbits[i], libration=libs[i])
        rs = single.run_deorbit(controls[i], max_days=0.5, progress=False)
        np.testing.assert_allclose(single.states[0], batch.states[i], rtol=1e-12, atol=1e-15)
        assert rs.max_abs_theta_deg[0] == pytest.approx(rb.max_abs_theta_deg[i], rel=1e-12)
        np.testing.assert_array_equal(rs.history[0]["current"], rb.history[i]["current"])
    # Stepping a batch with per-system currents equals stepping singles.
    batch = Simulator(orbit=orbits)
    singles = [Simulator(orbit=o) for o in orbits]
    currents = np.array([0.1, -0.05, 0.0, 0.02, 0.07])
    for _ in range(30):
        batch.step(currents)
        for s, c in zip(singles, currents):
            s.step(c)
    for i, s in enumerate(singles):
        np.testing.assert_allclose(s.states[0], batch.states[i], rtol=1e-12, atol=1e-15)


CHI = math.radians(18.0)


@pytest.mark.parametrize(
    "kind,test,theta,phi,emf,rate_sign,expected",
    [
        # Inside the limit: the candidate current passes whatever the energy flow.
        (KIND_CONSTANT_SWITCHED, TEST_LITERAL, 0.1, -0.2, -0.1, +1, 0.1),
        (KIND_SIGNED_SWITCHED, TEST_LITERAL, 0.1, -0.2, -0.1, +1, -0.1),
        # Outside, libration gaining energy: withheld.
        (KIND_SIGNED_SWITCHED, TEST_LITERAL, 0.5, 0.0, 0.2, +1, 0.0),
        (KIND_SIGNED_SWITCHED, TEST_PHYSICAL, 0.0, -0.5, 0.2, +1, 0.0),
        # Outside, libration losing energy: passes.
        (KIND_SIGNED_SWITCHED, TEST_LITERAL, 0.5, 0.0, 0.2, -1, 0.1),
        (KIND_SIGNED_SWITCHED, TEST_LITERAL, 0.5, 0.0, -0.2, +1, -0.1),
        # Strategy 1 with E_m opposite to I_0: the literal test lets through the current
        # that pumps the libration (I_0 * rate > 0), the physical one does not.
        (KIND_CONSTANT_SWITCHED, TEST_LITERAL, 0.5, 0.0, -0.2, +1, 0.1),
        (KIND_CONSTANT_SWITCHED, TEST_PHYSICAL, 0.5, 0.0, -0.2, +1, 0.0),
        (KIND_CONSTANT_SWITCHED, TEST_PHYSICAL, 0.5, 0.0, -0.2, -1, 0.1),
    ],
)
def test_switch_branches(kind, test, theta, phi, emf, rate_sign, expected):
    """Hand-computed cases of (16): with b_theta = 2e-5 T, b_phi = -1e-5 T and rates
    (theta_dot, phi_dot) = rate_sign * (1e-3, 1e-3) rad/s, b . q_dot = rate_sign * 1e-8."""
    got = direct_current(kind, 0.1, CHI, test, theta, phi, rate_sign * 1e-3, rate_sign * 1e-3,
                         emf, 2e-5, -1e-5)
    assert got == expected


def test_strategy2_current_drags():
    """Strategy 2 over half a day: every nonzero current has the sign of E_m, so the
    Lorentz power -I l E_m is <= 0 in every period."""
    sim = Simulator()
    res = sim.run_deorbit(strategy_2(18), max_days=0.5, record_interval=60.0, progress=False)
    h = res.history[0]
    on = h["current"] != 0
    assert on.any() and (~on).any()
    assert np.all(np.sign(h["current"][on]) == np.sign(h["emf"][on]))
    assert np.all(-h["current"] * 1000.0 * h["emf"] <= 0.0)
    assert res.lorentz_work[0] < 0


def test_policy_from_observation_matches_compiled_loop():
    """The Python policy (acting on the float32 observation) decides the same currents as
    the compiled loop over 6 hours of strategy 1 and strategy 2."""
    for strategy in (strategy_1(15), strategy_2(18)):
        compiled = Simulator()
        res = compiled.run_deorbit(strategy, max_days=0.25, record_interval=60.0,
                                   progress=False)
        sim = Simulator()
        currents = []
        for _ in range(360):
            action, _ = strategy.predict(observe(sim)[0])
            currents.append(float(action[0]) * strategy.max_current)
            sim.step(currents[-1])
        np.testing.assert_allclose(currents, res.history[0]["current"], rtol=1e-6, atol=0)
        np.testing.assert_allclose(sim.states[0], compiled.states[0], rtol=1e-6, atol=1e-9)


def test_direct_strategy_rejects_bad_input():
    with pytest.raises(ValueError, match="chi_deg"):
        DirectStrategy(chi_deg=95.0)
    with pytest.raises(ValueError, match="kind"):
        DirectStrategy(kind="bang")
    with pytest.raises(ValueError, match="switch_test"):
        DirectStrategy(switch_test="maybe")
    with pytest.raises(ValueError, match="current"):
        DirectStrategy(current=0.5, max_current=0.1)


def test_fastest_tumble_case_reproduces_paper_verdict():
    """Table 4, 65 deg, strategy 1, chi = 18 deg: the paper's '-' (unstable); here it is
    the fastest tumble (within the first two days), while strategy 2 at the same chi
    stays bounded over the same time."""
    orbit = InitialOrbit(inclination_deg=65.0)
    sim = Simulator(orbit=[orbit, orbit])
    res = sim.run_deorbit([strategy_1(18), strategy_2(18)], max_days=2.0, progress=False)
    assert res.tumbled[0] and res.days_tumble[0] < 2.0
    assert not res.tumbled[1] and res.max_abs_theta_deg[1] < 85.0
