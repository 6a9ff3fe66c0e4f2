"""The switch split by angle (edt_gym.actions.split_energy_switch, the shield's
roll_chi_deg, the campaigns' roll:DEG: specs): on hand-made observations against its rule
written out, and flown against an independent numpy law on the simulator's readout."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agents.shield import SwitchShield
from baselines.direct import FullCandidate
from campaigns import CampaignSpec, Case, run_campaign
from campaigns.policies import build, describe
from edt_gym import InitialOrbit, Simulator
from edt_gym.actions import energy_switch, split_energy_switch
from edt_gym.observation import ANGLE_SCALE, N_OBS, N_OBS_V1
from edt_gym.simulator import READOUT_COLUMNS as COL


def _observations(n, seed=0):
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(n, N_OBS))
    obs[:, 0:2] = rng.uniform(-0.6, 0.6, size=(n, 2))  # angles over +-54 deg
    return obs.astype(np.float32)


def test_the_split_switch_follows_its_rule_on_each_angle():
    """Each angle beyond its own limit passes only a current that takes energy out of that
    angle (c b theta' < 0 for the pitch, c b phi' < 0 for the roll), whatever it does to
    the other; within both limits every current passes; a zero roll limit is the paper's
    switch (the sum's test, beyond a common chi)."""
    obs = _observations(4000)
    c = np.where(np.arange(4000) % 2, 1.0, -1.0)
    pitch, roll = math.radians(15.0), math.radians(35.0)
    got = split_energy_switch(c, obs, np.full(4000, pitch), np.full(4000, roll),
                              np.zeros(4000))
    theta, phi = obs[:, 0].astype(float) * ANGLE_SCALE, obs[:, 1].astype(float) * ANGLE_SCALE
    pitch_out = c * obs[:, 8].astype(float) * obs[:, 2] < 0
    roll_out = c * obs[:, 9].astype(float) * obs[:, 3] < 0
    rule = ((np.abs(theta) <= pitch) | pitch_out) & ((np.abs(phi) <= roll) | roll_out)
    np.testing.assert_array_equal(got, rule)
    # every branch is exercised: inside both, beyond each with and without its energy out
    for mask in ((np.abs(theta) <= pitch) & (np.abs(phi) <= roll),
                 (np.abs(theta) > pitch) & pitch_out, (np.abs(theta) > pitch) & ~pitch_out,
                 (np.abs(phi) > roll) & roll_out, (np.abs(phi) > roll) & ~roll_out):
        assert mask.sum() > 100
    paper = split_energy_switch(c, obs, np.full(4000, pitch), np.zeros(4000), np.zeros(4000))
    np.testing.assert_array_equal(paper, energy_switch(c, obs, np.full(4000, pitch),
                                                       np.zeros(4000)))
    assert (paper != got).mean() > 0.1


class ReadoutTwoLimit:
    """The roll-limited strategy 2 written out on the readout in float64 (an independent
    implementation): I_max sgn(E_m), withheld where an angle beyond its limit would gain
    energy from it."""

    def __init__(self, pitch_deg, roll_deg):
        self.pitch, self.roll = math.radians(pitch_deg), math.radians(roll_deg)

    def __call__(self, sim):
        r = sim.readout()
        c = np.sign(r[:, COL["emf"]]) * sim.max_current
        pitch_ok = (np.abs(r[:, COL["theta"]]) <= self.pitch) | \
            (c * r[:, COL["b_theta"]] * r[:, COL["theta_dot"]] < 0)
        roll_ok = (np.abs(r[:, COL["phi"]]) <= self.roll) | \
            (c * r[:, COL["b_phi"]] * r[:, COL["phi_dot"]] < 0)
        return np.where(pitch_ok & roll_ok & sim.running, c, 0.0)


def test_roll_limited_strategy_2_flies_as_the_rule_on_the_readout():
    """roll:35:strategy2:10 (the shield on FullCandidate, float32 observations) and the
    readout law above give the same currents over 0.3 day of a retrograde orbit (the
    paper's system at 97 deg), sign by sign wherever the angles are not within 1e-5 rad
    of a limit, and the switch withholds some of them."""
    spec = "roll:35:strategy2:10"
    assert describe(spec).family == "strategy 2 (roll limit 35)"
    assert describe(spec).parameter == 10.0
    runs = {}
    for name, policy in (("spec", None), ("readout", ReadoutTwoLimit(10.0, 35.0))):
        sim = Simulator(orbit=InitialOrbit(inclination_deg=97.0))
        if policy is None:
            from campaigns.execute import PredictPolicy

            policy = PredictPolicy(build(spec, 0.1), 1)
        runs[name] = sim.run_deorbit(policy, max_days=0.3, record_interval=60.0,
                                     progress=False).history[0]
    a, b = runs["spec"], runs["readout"]
    near = (np.abs(np.abs(a["theta"]) - math.radians(10.0)) < 1e-5) | \
        (np.abs(np.abs(a["phi"]) - math.radians(35.0)) < 1e-5)
    np.testing.assert_allclose(a["current"][~near], b["current"][~near], rtol=0, atol=1e-12)
    assert 0.02 < np.mean(a["current"] == 0.0) < 0.98


def test_roll_specs_wrap_shields_and_strategy_2_and_refuse_the_rest():
    """roll:DEG: wraps strategy 2 and the shipped generalist's flight (keeping its chi and
    its caps), names its family, and is refused around a bare law, strategy 1, and with a
    limit out of range."""
    from edt_gym.cli import REPO

    flight = f"equator:45:shield:20:{REPO / 'results/agents/generalist25'}"
    plain, shielded = build(flight), build(f"roll:40:{flight}")
    assert isinstance(shielded, SwitchShield) and shielded.roll_chi_deg == 40.0
    for kept in ("chi_deg", "energy_cap_deg", "cap_high_authority", "low_authority_cap_deg",
                 "low_inclination_cap_deg"):
        assert getattr(shielded, kept) == getattr(plain, kept)
    assert shielded.chi_deg == 20.0 and plain.roll_chi_deg == 0.0
    assert describe(f"roll:40:{flight}").family == describe(flight).family + " (roll limit 40)"
    law = build("roll:35:strategy2:10")
    assert isinstance(law.agent, FullCandidate) and law.chi_deg == 10.0
    assert law.summary()["shield_roll_chi_deg"] == 35.0
    for bad, message in (("roll:35:rigid", "splits a switch"),
                         ("roll:35:strategy1:10", "splits a switch"),
                         ("roll:95:strategy2:10", "roll limit"),
                         ("roll:0:strategy2:10", "roll limit")):
        with pytest.raises(ValueError, match=message):
            describe(bad)
    with pytest.raises(ValueError, match="roll_chi_deg"):
        SwitchShield(FullCandidate("emf"), 10.0, roll_chi_deg=90.0)


def test_a_campaign_flies_a_roll_spec(tmp_path):
    """A short campaign runs roll:35:strategy2:10 beside strategy 2 on the same starts."""
    spec = CampaignSpec(["roll:35:strategy2:10", "strategy2:10"], [Case(97.0)], starts=2,
                        max_days=0.1, name="roll")
    result = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    assert not result.failed
    assert {r["family"] for r in result.rows} == {"strategy 2", "strategy 2 (roll limit 35)"}
    assert N_OBS < N_OBS_V1  # the law reads the v0 observation's first ten entries
