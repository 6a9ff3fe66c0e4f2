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
