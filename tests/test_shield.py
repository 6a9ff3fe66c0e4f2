"""The switch shield: an agent that always asks for full current, behind the shield, is the
paper's strategy 1 (current frame) or strategy 2 (EMF frame) with the physical test, on
random observations, action for action (an independent implementation: the direct
strategies' predict); an agent's zero stays zero; the spec shield:CHI:AGENT parses,
builds, refuses bad input and flies in a campaign."""

from __future__ import annotations

import numpy as np
import pytest

from agents.shield import SwitchShield
from baselines.direct import strategy_1, strategy_2
from edt_gym.observation import N_OBS, N_OBS_V1


class ConstantAgent:
    def __init__(self, value, frame, n_obs=N_OBS):
        self.value, self.action_frame, self.n_obs, self.name = value, frame, n_obs, "const"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        n = np.atleast_2d(observation).shape[0]
        return np.full((n, 1), self.value, dtype=np.float32), state


def _observations(n, n_obs, seed=0):
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(n, n_obs))
    obs[:, 0:2] = rng.uniform(-1.0, 1.0, size=(n, 2))  # angles over +-1 rad: both sides of chi
    return obs.astype(np.float32)


@pytest.mark.parametrize("frame,strategy", [("current", strategy_1), ("emf", strategy_2)])
def test_a_full_current_agent_behind_the_shield_is_the_papers_strategy(frame, strategy):
    obs = _observations(2000, N_OBS)
    shielded = SwitchShield(ConstantAgent(1.0, frame), 20.0)
    actions, _ = shielded.predict(obs)
    reference, _ = strategy(20.0, current=0.1, switch_test="physical").predict(obs)
    ours = np.abs(actions[:, 0]) if frame == "emf" else actions[:, 0]
    np.testing.assert_array_equal(ours, np.abs(reference[:, 0]) if frame == "emf"
                                  else reference[:, 0])
    withheld = np.mean(actions[:, 0] == 0.0)
    assert 0.1 < withheld < 0.9  # both branches of the switch are exercised
    assert shielded.summary()["withheld_fraction"] == pytest.approx(withheld)


def test_the_shield_passes_a_v1_agents_fraction_and_keeps_a_zero():
    obs = _observations(500, N_OBS_V1, seed=1)
    half, _ = SwitchShield(ConstantAgent(0.5, "emf", N_OBS_V1), 20.0).predict(obs)
    full, _ = SwitchShield(ConstantAgent(1.0, "emf", N_OBS_V1), 20.0).predict(obs)
    np.testing.assert_array_equal(half[:, 0] == 0.0, full[:, 0] == 0.0)
    assert set(np.unique(half)) == {0.0, 0.5}
    zero, _ = SwitchShield(ConstantAgent(0.0, "emf", N_OBS_V1), 20.0).predict(obs)
    assert not zero.any()
    single, _ = SwitchShield(ConstantAgent(1.0, "emf", N_OBS_V1), 20.0).predict(obs[0])
    assert single.shape == (1,)
    with pytest.raises(ValueError, match="shield chi_deg"):
        SwitchShield(ConstantAgent(1.0, "emf"), 95.0)


def test_shield_specs_parse_build_and_fly(tmp_path):
    """shield:10:AGENT names the agent's family with '(shield)', builds a SwitchShield,
    and flies a short campaign whose rows report the share of currents withheld."""
    import json

    from campaigns import CampaignSpec, Case, run_campaign
    from campaigns.policies import build, describe
    from edt_gym.cli import REPO

    agent = str(REPO / "results" / "agents" / "generalist")
    desc = describe(f"shield:10:{agent}")
    assert desc.family.endswith("(shield)") and "shield chi 10" in desc.label
    assert isinstance(build(f"shield:10:{agent}"), SwitchShield)
    for bad, match in (("shield:10", "shield:CHI:AGENT"), (f"shield:0:{agent}", "chi"),
                       ("shield:10:strategy2:18", "trained agent"),
                       (f"shield:x:{agent}", "not a number")):
        with pytest.raises(ValueError, match=match):
            describe(bad)
    spec = CampaignSpec([f"shield:10:{agent}"], [Case(44.0)], starts=2, max_days=0.2,
                        chunk_size=2, name="s")
    result = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    assert not result.failed
    from campaigns.engine import read_runs

    rows = read_runs(tmp_path / "runs.parquet")
    assert len(rows) == 2 and all(r["status"] == "ok" for r in rows)
    summary = json.loads(rows[0]["policy_summary"])
    assert summary["shield_chi_deg"] == 10.0 and 0.0 <= summary["withheld_fraction"] <= 1.0


class WavingAgent:
    """A deterministic agent whose action changes with the observation (both signs), so
    that the switch sees every kind of candidate."""

    action_frame, n_obs, name = "emf", N_OBS_V1, "waving"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        o = np.atleast_2d(observation)
        a = np.clip(1.5 * np.cos(3.0 * o[:, 10] + o[:, 0]), -1.0, 1.0)[:, None]
        return a.astype(np.float32)[0] if np.ndim(observation) == 1 else a, state


STRONG = dict(main_mass=1000.0, sub_mass=0.5, max_current=0.2, inclination_deg=85.0,
              libration_deg=25.0, libration_rate=0.3, action_frame="emf")


def test_the_envs_switch_is_the_shield_step_for_step():
    """EDTDeorbit-v1 with switch_chi_deg = 15, stepped by an agent, flies the same
    trajectory, float for float, as the env without it stepped by that agent behind
    SwitchShield at 15 (the same decisions on the same observations: an agent trained
    behind the switch flies behind it unchanged). Over 600 steps of a system whose Lorentz
    torque overpowers the gravity gradient, the switch withholds some currents and passes
    others, and without any switch the trajectory is another."""
    import gymnasium as gym

    import edt_gym  # noqa: F401

    def fly(policy, **extra):
        env = gym.make("EDTDeorbit-v1", **STRONG, **extra)
        obs, _ = env.reset(seed=4)
        out = [obs]
        for _ in range(600):
            action, _ = policy.predict(obs)
            obs, _, terminated, truncated, _ = env.step(action)
            out.append(obs)
            if terminated or truncated:
                break
        return np.array(out)

    agent = WavingAgent()
    trained_behind = fly(agent, switch_chi_deg=15.0)
    shield = SwitchShield(agent, 15.0)
    shielded = fly(shield)
    np.testing.assert_array_equal(trained_behind, shielded)
    assert 0.05 < shield.summary()["withheld_fraction"] < 0.95
    unswitched = fly(agent)
    assert not np.array_equal(unswitched[:len(shielded)], shielded[:len(unswitched)])
    # Index 13 shows the current that flowed: 0 where the switch withheld it.
    assert np.any(trained_behind[1:, 13] == 0.0) and np.any(trained_behind[1:, 13] != 0.0)


def test_the_switch_reaches_make_vec_and_the_sb3_adapter():
    """The same first steps through gym.make_vec and the SB3 adapter as through gym.make
    (episode i of a vector env seeded s is the single env seeded s + i)."""
    import gymnasium as gym

    import edt_gym  # noqa: F401
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    def single(seed):
        env = gym.make("EDTDeorbit-v1", switch_chi_deg=10.0, **STRONG)
        obs, _ = env.reset(seed=seed)
        for _ in range(50):
            obs, *_ = env.step(np.ones(1, np.float32))
        return obs

    expected = np.array([single(7), single(8)])
    vec = gym.make_vec("EDTDeorbit-v1", num_envs=2, switch_chi_deg=10.0, **STRONG)
    vec.reset(seed=7)
    sb3 = EDTDeorbitSB3VecEnv(2, version=1, switch_chi_deg=10.0, **STRONG)
    sb3.seed(7)
    sb3.reset()
    for _ in range(50):
        obs_vec, *_ = vec.step(np.ones((2, 1), np.float32))
        obs_sb3, *_ = sb3.step(np.ones((2, 1), np.float32))
    np.testing.assert_array_equal(obs_vec, expected)
    np.testing.assert_array_equal(obs_sb3, expected)
    assert np.any(expected[:, 13] == 0.0)  # the switch acted within the 50 steps


def test_an_agent_trained_behind_the_switch_flies_behind_it(generalist_run):
    """A run whose env had switch_chi_deg = 15 builds as that agent behind SwitchShield at
    15, in the '(shield)' family; shield:25:RUN flies the same agent behind 25 instead
    (not behind both)."""
    from agents.policy import TrainedAgent
    from campaigns.policies import build, describe

    run = generalist_run("ppo-trained-behind-seed0", switch_chi_deg=15.0)
    desc = describe(str(run))
    assert desc.family.endswith("(shield)") and desc.label.endswith("shield chi 15")
    policy = build(str(run))
    assert isinstance(policy, SwitchShield) and policy.chi_deg == 15.0
    assert isinstance(policy.agent, TrainedAgent)
    other = build(f"shield:25:{run}")
    assert other.chi_deg == 25.0 and isinstance(other.agent, TrainedAgent)
    assert describe(f"shield:25:{run}").label.endswith("shield chi 25")


def test_default_agent_specs_resolve_in_the_source_tree():
    """The default campaign's agent lists may name shielded agents: shield:CHI:PATH keeps
    its chi (and a cap: or equator: wrapper its level) and gets the absolute path; a
    missing model is left out."""
    from edt_gym.cli import REPO, in_source_tree

    assert in_source_tree("shield:20:results/agents/generalist7") == \
        f"shield:20:{REPO / 'results/agents/generalist7'}"
    assert in_source_tree("results/agents/generalist@best") == \
        str(REPO / "results/agents/generalist@best")
    assert in_source_tree("shield:20:results/agents/no-such-agent") is None
    assert in_source_tree("equator:60:shield:45:results/agents/generalist19") == \
        f"equator:60:shield:45:{REPO / 'results/agents/generalist19'}"
    assert in_source_tree("cap:30:shield:20:results/agents/generalist8") == \
        f"cap:30:shield:20:{REPO / 'results/agents/generalist8'}"
    assert in_source_tree("equator:60:shield:45:results/agents/no-such-agent") is None


class ChiReadingAgent(WavingAgent):
    """A waving agent that also reads the switch's limit (the last entry of a v1
    observation with observe_switch_chi): its action depends on it."""

    n_obs, observes_switch_chi = N_OBS_V1 + 1, True

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        o = np.atleast_2d(observation)
        assert o.shape[1] == N_OBS_V1 + 1
        a = np.clip(1.5 * np.cos(3.0 * o[:, 10] + o[:, 0]) + 0.5 * o[:, 21] - 0.4,
                    -1.0, 1.0)[:, None]
        return a.astype(np.float32)[0] if np.ndim(observation) == 1 else a, state


def test_an_observed_switch_limit_drawn_per_episode_is_the_shield_told_that_limit():
    """EDTDeorbit-v1 with switch_chi_deg drawn from (8, 30) per episode and observed
    (index 21 = chi / 30 deg) flies, float for float over 400 steps, as the env without
    a switch with the agent behind SwitchShield at the episode's drawn chi, the shield
    appending that chi to the observation. The draw is reproducible from the seed, lies in
    the range, changes between episodes, and leaves every other entry of the first
    observation as with a fixed limit."""
    import math

    import gymnasium as gym

    import edt_gym  # noqa: F401

    def fly(policy, steps=400, **extra):
        env = gym.make("EDTDeorbit-v1", **STRONG, **extra)
        obs, _ = env.reset(seed=5)
        out = [obs]
        for _ in range(steps):
            action, _ = policy.predict(obs)
            obs, _, terminated, truncated, _ = env.step(action)
            out.append(obs)
            if terminated or truncated:
                break
        return np.array(out), env

    agent = ChiReadingAgent()
    drawn, env = fly(agent, switch_chi_deg=(8.0, 30.0), observe_switch_chi=True)
    assert drawn.shape[1] == N_OBS_V1 + 1 and env.observation_space.shape == (N_OBS_V1 + 1,)
    chi_deg = math.degrees(float(env.unwrapped._batch.switch_chis[0]))
    assert 8.0 < chi_deg < 30.0
    np.testing.assert_array_equal(drawn[:, 21], np.float32(math.radians(chi_deg) /
                                                           math.radians(30.0)))
    shield = SwitchShield(agent, chi_deg)
    assert shield.n_obs == N_OBS_V1
    shielded, _ = fly(shield)
    np.testing.assert_array_equal(drawn[:, :N_OBS_V1], shielded)
    assert 0.05 < shield.summary()["withheld_fraction"] < 0.95
    # The limit is drawn last: the first observation is the fixed limit's but for it.
    fixed, _ = fly(agent, steps=0, switch_chi_deg=20.0, observe_switch_chi=True)
    np.testing.assert_array_equal(fixed[0, :N_OBS_V1], drawn[0, :N_OBS_V1])
    assert fixed[0, 21] == np.float32(math.radians(20.0) / math.radians(30.0))
    again, _ = fly(agent, steps=0, switch_chi_deg=(8.0, 30.0), observe_switch_chi=True)
    assert again[0, 21] == drawn[0, 21]
    chis = {float(env.reset()[0][21]) for _ in range(5)}
    assert len(chis) == 5


def test_an_observed_switch_limit_reaches_make_vec_and_the_sb3_adapter():
    """Episode i of gym.make_vec and of the SB3 adapter seeded s draws the limit of the
    single env seeded s + i, and the spaces carry the 22nd entry (bounds 0-3)."""
    import gymnasium as gym

    import edt_gym  # noqa: F401
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    kwargs = dict(STRONG, switch_chi_deg=(8.0, 30.0), observe_switch_chi=True)
    expected = np.array([gym.make("EDTDeorbit-v1", **kwargs).reset(seed=s)[0]
                         for s in (3, 4)])
    vec = gym.make_vec("EDTDeorbit-v1", num_envs=2, **kwargs)
    obs_vec, _ = vec.reset(seed=3)
    sb3 = EDTDeorbitSB3VecEnv(2, version=1, **kwargs)
    sb3.seed(3)
    obs_sb3 = sb3.reset()
    np.testing.assert_array_equal(obs_vec, expected)
    np.testing.assert_array_equal(obs_sb3, expected)
    assert expected[0, 21] != expected[1, 21]
    for space in (vec.single_observation_space, sb3.observation_space):
        assert space.shape == (N_OBS_V1 + 1,) and space.high[21] == 3.0 and space.low[21] == 0


@pytest.mark.parametrize("kwargs,message", [
    (dict(observe_switch_chi=True), "needs a switch"),
    (dict(switch_chi_deg=(0.0, 20.0)), "switch_chi_deg"),
    (dict(switch_chi_deg=(10.0, 90.0)), "switch_chi_deg"),
    (dict(switch_chi_deg=(25.0, 10.0)), "low must not exceed high"),
    (dict(switch_chi_deg=20.0, observe_switch_chi="yes"), "observe_switch_chi"),
])
def test_bad_switch_limits_are_refused(kwargs, message):
    import gymnasium as gym

    import edt_gym  # noqa: F401

    with pytest.raises(ValueError, match=message):
        gym.make("EDTDeorbit-v1", **kwargs)


def test_an_agent_trained_over_switch_limits_needs_a_shield_chi_inside_them(generalist_run):
    """A run trained over switch_chi_deg (8, 30), observed, loads with 22 inputs and
    builds only behind a shield chi in that range, which it is told; its bare spec and a
    chi outside the range are refused with the range named."""
    from campaigns.policies import build, describe

    run = generalist_run("ppo-over-limits-seed0", switch_chi_deg=[8.0, 30.0],
                         observe_switch_chi=True)
    with pytest.raises(ValueError, match="8-30 deg"):
        describe(str(run))
    with pytest.raises(ValueError, match="8-30 deg"):
        describe(f"shield:35:{run}")
    policy = build(f"shield:25:{run}")
    assert isinstance(policy, SwitchShield) and policy.chi_deg == 25.0
    assert policy.agent.n_obs == N_OBS_V1 + 1 and policy.n_obs == N_OBS_V1
    assert policy.agent.training_switch_chi_deg == (8.0, 30.0)
