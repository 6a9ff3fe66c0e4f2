"""The receding-horizon periodic planner (baselines.optimal.planner).

Its NLP is checked on test_periodic's closed-form case (an equatorial orbit under an
untilted dipole, the field along the orbit normal): the plan, re-integrated by scipy's
DOP853 through its piecewise-constant currents, passes through its own states and does its
own work; its second orbit repeats; the angles stay within the bounds. The controller is
flown briefly in the full simulation, alone and behind the energy switch, through the
campaign harness's spec.
"""

import json
import math

import numpy as np
import pytest
from test_periodic import ALTITUDE, UNTILTED, reintegrate, system_with_authority

from agents.shield import SwitchShield
from baselines.optimal.model import control_coefficient
from baselines.optimal.periodic import model_constants, orbit_context
from baselines.optimal.planner import LEAD_ROOM, PeriodicPlanner, PlanNLP, lead_bound
from edt_gym.params import InitialLibration, InitialOrbit
from edt_gym.simulator import Simulator

SEGMENTS = 32
AUTHORITY = 3.0


@pytest.fixture(scope="module")
def nlp():
    return PlanNLP(SEGMENTS)


@pytest.fixture(scope="module")
def constant_field_plan(nlp):
    system = system_with_authority(AUTHORITY)
    ctx = orbit_context(system, UNTILTED, 0.0, ALTITUDE, 0.0)
    model = model_constants(0.0, control_coefficient(system, UNTILTED.moment),
                            system.max_current)
    x0 = np.array([0.5, 0.05, 0.1, 0.0])  # pitch 28.6 deg, outside the 20 deg bound
    bound, lead = math.radians(20.0), 0.5 + 0.02
    return nlp.solve(x0, ctx, model, bound, lead), bound, lead


def test_plan_reintegrates_repeats_and_keeps_its_bounds(nlp, constant_field_plan):
    plan, bound, lead = constant_field_plan
    assert plan.success, plan.status
    m = SEGMENTS
    assert plan.states.shape == (2 * m + 1, 4) and plan.fractions.shape == (2 * m,)
    # DOP853 through the plan's currents: its segment ends and work, to the RK4
    # transcription's accuracy (2 substeps of 2 pi / 32), as in test_periodic.
    ends, work = reintegrate(plan, AUTHORITY, orbits=2, states=True)
    np.testing.assert_allclose(ends, plan.states[1:], atol=2e-4)
    assert work == pytest.approx(plan.work, abs=2e-4)
    # The second orbit repeats (the NLP's constraint, to IPOPT's tolerance).
    np.testing.assert_allclose(plan.states[m], plan.states[2 * m], atol=1e-6)
    # The lead orbit within the start's angles plus LEAD_ROOM, the cycle within the bound.
    assert np.all(np.abs(plan.states[1:m + 1, :2]) <= lead + 1e-6)
    assert np.all(np.abs(plan.states[m:, :2]) <= bound + 1e-6)
    assert np.all(np.abs(plan.fractions) <= 1.0 + 1e-9)
    assert 0.0 < plan.work <= 1.0 + 1e-9  # it drags, and never beyond the rigid tether


def test_an_energy_terminal_plan_reintegrates_and_ends_within_its_cap(constant_field_plan):
    """The plan that ends with the libration's energy at most a cap instead of repeating
    (round 29): DOP853 through its currents, on the closed-form field along the normal."""
    from edt_gym.core.libration import libration_energy

    repeat, bound, lead = constant_field_plan
    energy_nlp = PlanNLP(SEGMENTS, terminal="energy")
    system = system_with_authority(AUTHORITY)
    ctx = orbit_context(system, UNTILTED, 0.0, ALTITUDE, 0.0)
    model = model_constants(0.0, control_coefficient(system, UNTILTED.moment),
                            system.max_current)
    x0 = repeat.states[0]
    cap = 0.5 * libration_energy(*x0, 1.0)  # below the start's: the plan must damp
    plan = energy_nlp.solve(x0, ctx, model, bound, lead, energy_cap=cap)
    assert plan.success, plan.status
    ends, work = reintegrate(plan, AUTHORITY, orbits=2, states=True)
    np.testing.assert_allclose(ends, plan.states[1:], atol=2e-4)
    assert work == pytest.approx(plan.work, abs=2e-4)
    assert libration_energy(*ends[-1], 1.0) <= cap + 1e-3
    # The lead orbit within the lead bound, the second orbit's segment ends within the bound.
    assert np.all(np.abs(plan.states[1:SEGMENTS + 1, :2]) <= lead + 1e-6)
    assert np.all(np.abs(plan.states[SEGMENTS + 1:, :2]) <= bound + 1e-6)
    assert 0.0 < plan.work <= 1.0 + 1e-9
    with pytest.raises(ValueError, match="energy_cap"):
        energy_nlp.solve(x0, ctx, model, bound, lead)
    with pytest.raises(ValueError, match="terminal"):
        PlanNLP(SEGMENTS, terminal="free")


@pytest.mark.parametrize("terminal", ["repeat", "energy"])
def test_a_three_orbit_plan_reintegrates_and_ends_as_asked(constant_field_plan, terminal):
    """The longer horizon (round 51's ``orbits``): a plan over three orbits, re-integrated by
    DOP853 through its currents on the closed-form field along the normal, passes through
    its own segment ends and does its own work (the two-orbit plan's tolerances). With the
    repeat terminal its third orbit repeats its second; with the energy terminal it ends
    within the cap. The lead orbit keeps the lead bound, the two after it the bound, and
    ``shifted`` continues the cycle from the last orbit."""
    from edt_gym.core.libration import libration_energy

    two_orbits, bound, lead = constant_field_plan
    three = PlanNLP(SEGMENTS, terminal=terminal, orbits=3)
    m = SEGMENTS
    system = system_with_authority(AUTHORITY)
    ctx = orbit_context(system, UNTILTED, 0.0, ALTITUDE, 0.0)
    model = model_constants(0.0, control_coefficient(system, UNTILTED.moment),
                            system.max_current)
    x0 = two_orbits.states[0]
    cap = 0.5 * libration_energy(*x0, 1.0) if terminal == "energy" else None
    plan = three.solve(x0, ctx, model, bound, lead, energy_cap=cap)
    assert plan.success, plan.status
    assert plan.states.shape == (3 * m + 1, 4) and plan.fractions.shape == (3 * m,)
    ends, work = reintegrate(plan, AUTHORITY, orbits=3, states=True)
    np.testing.assert_allclose(ends, plan.states[1:], atol=2e-4)
    assert work == pytest.approx(plan.work, abs=2e-4)
    if terminal == "repeat":
        np.testing.assert_allclose(plan.states[2 * m], plan.states[3 * m], atol=1e-6)
    else:
        assert libration_energy(*ends[-1], 1.0) <= cap + 1e-3
    assert np.all(np.abs(plan.states[1:m + 1, :2]) <= lead + 1e-6)
    assert np.all(np.abs(plan.states[m + 1:, :2]) <= bound + 1e-6)
    assert 0.0 < plan.work <= 1.0 + 1e-9
    k = 4
    shifted = three.shifted(plan.primal, k).reshape(-1)
    xs = plan.primal[:4 * 3 * m].reshape(3 * m, 4)
    np.testing.assert_array_equal(shifted[:4 * 3 * m].reshape(3 * m, 4),
                                  np.vstack((xs[k:], xs[2 * m:2 * m + k])))
    with pytest.raises(ValueError, match="orbits"):
        PlanNLP(SEGMENTS, orbits=1)


def test_from_the_steady_tilt_the_plan_does_at_least_its_work(nlp):
    """The steady tilt at the bound (theta = -bound held by the drag current f =
    3 sin(bound) cos(bound) / T, from theta'' = -3 sin cos - T f) is a feasible
    plan in closed form; started from it, IPOPT ends with at least its work, cos(bound) f.
    A cold start from the same state ends in a worse local optimum on this machine (0.293
    against 0.302): the problem is not convex, which is why re-plans start from the last
    plan."""
    system = system_with_authority(AUTHORITY)
    ctx = orbit_context(system, UNTILTED, 0.0, ALTITUDE, 0.0)
    model = model_constants(0.0, control_coefficient(system, UNTILTED.moment),
                            system.max_current)
    bound = math.radians(20.0)
    x0 = np.array([-bound, 0.0, 0.0, 0.0])
    steady_fraction = 3 * math.sin(bound) * math.cos(bound) / AUTHORITY
    guess = np.concatenate((np.tile(x0, nlp.n), np.full(nlp.n, steady_fraction)))
    plan = nlp.solve(x0, ctx, model, bound, bound, guess=guess)
    assert plan.success, plan.status
    steady = steady_fraction * math.cos(bound)
    assert steady - 1e-4 <= plan.work <= 1.0 + 1e-9


def test_a_warm_replan_from_the_shifted_plan_is_faster_and_no_worse(nlp,
                                                                    constant_field_plan):
    plan, bound, _ = constant_field_plan
    system = system_with_authority(AUTHORITY)
    k = 4
    ctx = orbit_context(system, UNTILTED, 0.0, ALTITUDE, 0.0)
    ctx[1] += k * nlp.h  # the clock starts k segments on
    model = model_constants(0.0, control_coefficient(system, UNTILTED.moment),
                            system.max_current)
    x0 = plan.states[k]
    lead = lead_bound(x0, bound)
    warm = nlp.solve(x0, ctx, model, bound, lead, plan, k)
    cold = nlp.solve(x0, ctx, model, bound, lead)
    assert warm.success and cold.success
    assert warm.iterations < cold.iterations
    # The problem is not convex: here the shifted plan leads IPOPT to a better local
    # optimum than the cold start does (0.343 against 0.332 on this machine).
    assert warm.work >= cold.work - 1e-4


def test_lead_bound_covers_a_free_librations_reach():
    bound = math.radians(40.0)
    assert lead_bound(np.zeros(4), bound) == bound
    # At 30 deg of pitch moving at one orbital rate, the Jacobi integral is
    # 1.5 sin^2(30) + 0.5 = 1.5 sin^2(a) with a = 49.8 deg, beyond 30 + room.
    x0 = np.array([math.radians(30.0), 0.0, 1.0, 0.0])
    expected = math.asin(math.sqrt((1.5 * 0.25 + 0.5) / 1.5)) + LEAD_ROOM
    assert math.degrees(expected - LEAD_ROOM) == pytest.approx(49.80, abs=0.01)
    assert lead_bound(x0, bound) == pytest.approx(expected, rel=1e-12)
    # A tumbling state: no more than 80 deg.
    assert lead_bound(np.array([0.0, 0.0, 3.0, 0.0]), bound) == math.radians(80.0)


def test_shifted_guess_continues_the_cycle(nlp):
    m, n = nlp.m, nlp.n
    z = np.arange(5.0 * n)
    shifted = nlp.shifted(z, 3)
    xs = shifted[:4 * n].reshape(n, 4)
    old = z[:4 * n].reshape(n, 4)
    np.testing.assert_array_equal(xs[:n - 3], old[3:])
    np.testing.assert_array_equal(xs[n - 3:], old[m:m + 3])
    np.testing.assert_array_equal(shifted[4 * n:], np.concatenate((z[4 * n + 3:],
                                                                  z[4 * n + m:4 * n + m + 3])))


def strong_simulator(n=2):
    """A light sub-satellite and a strong current, librating: where the switch binds."""
    from edt_gym.params import TetherSystem

    system = TetherSystem(main_mass=1000.0, sub_mass=0.5, max_current=0.2)
    return Simulator(system=[system] * n,
                     orbit=[InitialOrbit(inclination_deg=20.0 + 10 * k) for k in range(n)],
                     libration=[InitialLibration(pitch_deg=10.0 * k, roll_deg=5.0)
                                for k in range(n)])


def test_planner_flies_a_batch_within_i_max():
    sim = strong_simulator()
    planner = PeriodicPlanner(30.0)
    seen = []

    def policy(s):
        out = planner(s)
        seen.append(out.copy())
        return out

    res = sim.run_deorbit(policy, max_days=0.1, progress=False)
    currents = np.array(seen)
    i_max = sim.max_current
    assert np.all(np.abs(currents) <= i_max + 1e-12)
    assert np.any(np.abs(currents) > 0.5 * i_max)  # it does fly the current
    summary = planner.summary()
    # About 1.5 orbits: a solve every eighth of an orbit for each of the two systems.
    assert summary["n_solves"] >= 16 and summary["n_failures"] <= summary["n_solves"] // 4
    assert summary["compiled"] in (True, False)
    for j in range(2):
        row = res.summary(j)
        assert np.isfinite(row["lorentz_work"]) and not row["tumbled"]


def test_predict_needs_attach_and_gives_emf_frame_fractions():
    sim = strong_simulator(1)
    planner = PeriodicPlanner()
    with pytest.raises(RuntimeError, match="attach"):
        planner.predict(np.zeros((1, planner.n_obs)))
    planner.attach(sim)
    with pytest.raises(ValueError, match="running systems"):
        planner.predict(np.zeros((2, planner.n_obs)))
    shield = SwitchShield(planner, 45.0, None, 45.0)
    assert shield.attach(sim) is shield
    action, _ = planner.predict(np.zeros((1, planner.n_obs)))
    assert action.shape == (1, 1) and abs(float(action[0, 0])) <= 1.0


@pytest.mark.parametrize("kwargs, name", [
    ({"bound_deg": 0.0}, "bound_deg"), ({"bound_deg": 85.0}, "bound_deg"),
    ({"segments_per_orbit": 4}, "segments_per_orbit"),
    ({"segments_per_orbit": 32.5}, "segments_per_orbit"),
    ({"resolve_fraction": 0.0}, "resolve_fraction"),
    ({"resolve_fraction": 0.1}, "resolve_fraction"),
    ({"gains": (1.0,)}, "gains"), ({"time_limit": 0.0}, "time_limit"),
    ({"fallback": "strategy2"}, "fallback"), ({"dipole": "paper"}, "dipole"),
    ({"energy_target_deg": 0.0}, "energy_target_deg"),
    ({"energy_target_deg": 85.0}, "energy_target_deg"),
    ({"orbits": 1}, "orbits"), ({"orbits": 2.5}, "orbits"), ({"orbits": True}, "orbits"),
])
def test_bad_arguments_are_refused_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        PeriodicPlanner(**kwargs)


def test_planner_spec_flies_behind_the_switch_in_a_campaign(tmp_path):
    from campaigns import CampaignSpec, Case, run_campaign
    from campaigns.engine import read_runs
    from campaigns.policies import build, describe

    assert describe("planner").parameter == 40.0
    assert describe("planner:30").family == "periodic planner"
    with pytest.raises(ValueError, match="planner bound"):
        describe("planner:90")
    built = build("planner:30")
    assert isinstance(built, SwitchShield) and built.agent.bound_deg == 30.0
    assert built.chi_deg == 45.0 and built.energy_cap_deg == 45.0
    spec = CampaignSpec(["planner:30"], [Case(44.0)], starts=1, max_days=0.05,
                        chunk_size=1, name="p")
    result = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    assert not result.failed
    rows = read_runs(tmp_path / "runs.parquet")
    assert len(rows) == 1 and rows[0]["status"] == "ok"
    summary = json.loads(rows[0]["policy_summary"])
    assert summary["bound_deg"] == 30.0 and summary["n_solves"] >= 4
    assert summary["shield_chi_deg"] == 45.0


def test_the_planner_benchmark_writes_its_figures():
    """edt-gym benchmark optimal's planner figures, in a smoke run (speed itself is the
    benchmark's business, not a test's)."""
    from edt_gym.benchmark.optimal import bench_planner

    solve, day = bench_planner(0.05, 1)
    assert solve["unit"] == day["unit"] == "s" and solve["repeats"] == 1
    assert solve["value"] > 0.0 and day["value"] > 0.0 and solve["n_solves"] >= 4
    assert len(day["cpu_seconds_per_day"]) == 1


def test_planner_pickles_as_its_settings():
    import pickle

    sim = strong_simulator(1)
    planner = PeriodicPlanner(30.0, resolve_fraction=0.25)
    sim.run_deorbit(planner, max_days=0.02, progress=False)
    assert planner.summary()["n_solves"] >= 1
    copy = pickle.loads(pickle.dumps(planner))
    assert (copy.bound_deg, copy.resolve_segments, copy.gains) == (30.0, 8, planner.gains)
    assert pickle.loads(pickle.dumps(PeriodicPlanner(30.0, orbits=3))).orbits == 3
    # A copy starts afresh: no solver, no plans, no counts.
    assert copy.summary()["n_solves"] == 0 and copy.summary()["compiled"] is None


def test_the_end_energy_spec_builds_that_planner_behind_the_switch():
    from campaigns.policies import build, describe

    assert describe("planner:35:30").family == "planner (end energy)"
    assert describe("planner:35").family == "periodic planner"
    shield = build("planner:35:30")
    assert (shield.agent.bound_deg, shield.agent.energy_target_deg) == (35.0, 30.0)
    assert shield.agent.orbits == 2
    assert build("planner").agent.energy_target_deg is None
    # Round 51's longer horizon: planner:DEG:TARGET:N plans N orbits, in a family of its own,
    # and behind a cap as any switched law.
    assert describe("planner:35:30:3").family == "planner (end energy, 3 orbits)"
    capped = build("cap:41.6:planner:35:30:3")
    assert (capped.agent.orbits, capped.agent.energy_target_deg, capped.energy_cap_deg) == \
        (3, 30.0, 41.6)
    for bad in ("planner:35:0", "planner:35:30:1", "planner:35:30:2.5", "planner:35:30:3:4"):
        with pytest.raises(ValueError, match="planner"):
            describe(bad)
