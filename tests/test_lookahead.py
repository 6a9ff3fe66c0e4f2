"""The perfect-model look-ahead over strategy 2's limit (baselines.lookahead).

Its currents are compared with the simulator's compiled strategy 2 (the same flight,
period by period), and its first decision with separate flights of each candidate from
the same state over the same horizon.
"""

import math

import numpy as np
import pytest

from baselines import strategy_2
from baselines.lookahead import LookaheadOracle, strategy2_row
from campaigns.policies import build, describe
from edt_gym import InitialLibration, InitialOrbit, Simulator
from edt_gym.core import layout as L


def _simulator(n=2):
    return Simulator(orbit=[InitialOrbit(inclination_deg=44.0 + 20.0 * j,
                                         true_anomaly_deg=90.0 * j) for j in range(n)],
                     libration=[InitialLibration(pitch_deg=25.0 - 8.0 * j,
                                                 roll_deg=12.0 + 5.0 * j) for j in range(n)])


def _fly_python(sim, policy, periods):
    for _ in range(periods):
        sim.advance(1, currents=policy(sim))


def test_one_candidate_flies_exactly_the_compiled_strategy_2():
    periods = 240  # four hours, well past the first libration beyond chi
    compiled = _simulator()
    compiled.set_control(np.array([strategy_2(chi_deg=20.0).control_row()] * compiled.n))
    compiled.advance(periods)
    oracle_sim = _simulator()
    oracle = LookaheadOracle(peak_deg=80.0, target_deg=80.0, chis_deg=(20.0,), segment=5)
    oracle.attach(oracle_sim)
    _fly_python(oracle_sim, oracle, periods)
    run_c, run_o = np.array(compiled.run_record), np.array(oracle_sim.run_record)
    # The switch was open and shut during the flight: the comparison covers both.
    assert 0.1 < run_c[0, L.R_ON_TIME] / run_c[0, L.R_TIME] < 0.99
    assert np.allclose(oracle_sim.states, compiled.states, rtol=1e-12, atol=1e-12)
    assert np.allclose(run_o[:, L.R_WORK], run_c[:, L.R_WORK], rtol=1e-10)
    assert oracle.summary()["chosen_share"] == [1.0]


def test_its_decision_is_the_candidate_whose_own_flight_removes_most_energy():
    chis = (5.0, 20.0, 60.0)
    sim = _simulator(1)
    oracle = LookaheadOracle(peak_deg=80.0, target_deg=80.0, chis_deg=chis, segment=1000)
    oracle.attach(sim)
    currents = oracle(sim)
    ends = []
    for chi in chis:
        alone = _simulator(1)
        alone.set_control(strategy2_row(chi, alone.max_current[0])[None, :])
        alone.advance(oracle.horizon)
        ends.append(alone.semi_major_axis[0])
    assert len(set(np.round(ends, 3))) == 3  # the candidates differ
    best = int(np.argmin(ends))
    assert oracle.summary()["chosen_share"] == [float(j == best) for j in range(3)]
    # The current it flies now is that candidate's first current.
    first = _simulator(1)
    first.set_control(strategy2_row(chis[best], first.max_current[0])[None, :])
    first.advance(1)
    assert currents[0] == pytest.approx(first.current[0], abs=0)
    # A bound no candidate keeps: it falls back to the least libration energy.
    tight = LookaheadOracle(peak_deg=1.0, target_deg=1.0, chis_deg=chis)
    tight_sim = _simulator(1)
    tight.attach(tight_sim)
    tight(tight_sim)
    assert tight.summary()["fallback_share"] == 1.0


def test_bad_arguments_and_specs_name_the_parameter():
    for kwargs, name in (({"peak_deg": 0.0}, "peak_deg"), ({"peak_deg": 95.0}, "peak_deg"),
                         ({"target_deg": 50.0}, "target_deg"), ({"chis_deg": ()}, "chis_deg"),
                         ({"chis_deg": (5.0, 95.0)}, "chis_deg"), ({"segment": 0}, "segment"),
                         ({"segment": 2.5}, "segment"), ({"horizon_orbits": 0.0},
                                                          "horizon_orbits")):
        with pytest.raises(ValueError, match=name):
            LookaheadOracle(**kwargs)
    assert describe("oracle").parameter == 36.0
    built = build("oracle:40:28")
    assert (built.peak_deg, built.target_deg) == (40.0, 28.0)
    assert math.isclose(built.energy_target, 2 * math.sin(math.radians(28.0)) ** 2)
    for bad in ("oracle:95", "oracle:30:35", "oracle:x", "oracle:30:20:10"):
        with pytest.raises(ValueError, match="oracle"):
            describe(bad)


def test_constant_candidates_and_the_rollout_fly_as_written():
    # A held constant of -0.5 I_max as the only candidate: the flight is that current.
    sim = _simulator(1)
    oracle = LookaheadOracle(peak_deg=80.0, target_deg=80.0, chis_deg=(20.0,),
                             constants=(-0.5,), segment=3)
    oracle.attach(sim)
    oracle._decide(sim)
    shares = oracle.summary()
    assert shares["candidates"] == ["chi 20", "I/I_max -0.5"]
    # A rollout of the candidate's own chi flies its look-ahead exactly as no rollout does
    # (the segment, then the rest of the horizon); another candidate's it changes.
    ends = []
    for continuation in (None, 20.0, 5.0):
        look = LookaheadOracle(peak_deg=80.0, target_deg=80.0, chis_deg=(20.0, 60.0),
                               continuation_chi_deg=continuation)
        s = _simulator(1)
        look.attach(s)
        look._decide(s)
        ends.append(look._look.states.copy())
    assert np.array_equal(ends[0][0], ends[1][0])
    assert not np.allclose(ends[0][1], ends[1][1], rtol=1e-6)
    assert not np.allclose(ends[0][0], ends[2][0], rtol=1e-6)
    held = _simulator(1)
    policy = LookaheadOracle(peak_deg=80.0, target_deg=80.0, chis_deg=(20.0,),
                             constants=(-0.5,), segment=50)
    policy.attach(held)
    policy._pick = np.array([1])
    policy._period = 1  # no new decision this period
    currents = policy(held)
    assert currents[0] == pytest.approx(-0.5 * held.max_current[0], rel=1e-15)
    with pytest.raises(ValueError, match="constants"):
        LookaheadOracle(constants=(1.5,))
    with pytest.raises(ValueError, match="continuation_chi_deg"):
        LookaheadOracle(continuation_chi_deg=95.0)


def test_a_campaign_flies_the_oracle_beside_strategy_2(tmp_path):
    """The harness attaches the oracle to its simulator and records its choices."""
    import json

    from campaigns import CampaignSpec, Case, run_campaign

    spec = CampaignSpec(["oracle:40:30", "strategy2:24"], [Case(97.0)], starts=2,
                        max_days=0.1, name="oracle")
    result = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    assert not result.failed
    oracle = [r for r in result.rows if r["family"] == "look-ahead oracle"]
    assert len(oracle) == 2
    summary = json.loads(oracle[0]["policy_summary"])
    assert summary["candidates"] == [f"chi {c:g}" for c in (5, 16, 24, 32, 40)]
    assert math.isclose(sum(summary["chosen_share"]), 1.0)
    assert summary["peak_deg"] == 40.0 and summary["target_deg"] == 30.0
