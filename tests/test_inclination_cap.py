"""The high-authority energy cap by inclination (the env's
``switch_energy_cap_low_inclination_deg``, ``edt_gym.actions.inclination_energy_cap``, the
shield's ``low_inclination_cap_deg``, the campaigns' ``equator:DEG:SHIELDED``).

Compared with the uniform cap of ``switch_energy_cap_deg``, whose physics
``tests/test_energy_cap.py`` checks against the libration's Jacobi integral: on an orbit
within 30 deg of the equatorial plane the capped flight is float for float the flight
behind a uniform cap at the near-equator level, from 60 deg on the flight behind the polar
level, and between them the cap is linear in the inclination."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401
from agents.shield import SwitchShield
from edt_gym.actions import inclination_energy_cap
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.observation import N_OBS_V1, low_inclination_share
from tests.test_energy_cap import HIGH_AUTHORITY, _fly_constant, _vec_and_sb3_after

POLAR, EQUATOR = pitch_amplitude_energy(30.0), pitch_amplitude_energy(60.0)
BY_INCLINATION = dict(switch_energy_cap_deg=30.0, switch_energy_cap_high_authority=True,
                      switch_energy_cap_low_authority_deg=60.0,
                      switch_energy_cap_low_inclination_deg=60.0)


def test_the_share_is_one_near_the_equator_none_near_the_poles_and_linear_between():
    """Exact at the fade's ends and its middle (45 deg), retrograde folded onto prograde
    (170 deg is 10 deg from the equatorial plane, 96 deg is 84)."""
    cos = lambda deg: math.cos(math.radians(deg))  # noqa: E731
    assert low_inclination_share(cos(0.0)) == 1.0
    assert low_inclination_share(cos(30.0)) == pytest.approx(1.0, abs=1e-12)
    assert low_inclination_share(cos(45.0)) == pytest.approx(0.5, abs=1e-12)
    assert low_inclination_share(cos(60.0)) == pytest.approx(0.0, abs=1e-12)
    assert low_inclination_share(cos(96.0)) == 0.0
    assert low_inclination_share(cos(170.0)) == 1.0
    assert low_inclination_share(1.0 + 1e-7) == 1.0  # float32 rounding past 1
    assert inclination_energy_cap(POLAR, cos(10.0), EQUATOR) == EQUATOR
    assert inclination_energy_cap(POLAR, cos(45.0), EQUATOR) == pytest.approx(
        (POLAR + EQUATOR) / 2.0, rel=1e-12)
    assert inclination_energy_cap(POLAR, cos(80.0), EQUATOR) == POLAR
    assert inclination_energy_cap(POLAR, cos(10.0), 0.0) == POLAR
    assert inclination_energy_cap(0.0, cos(10.0), EQUATOR) == 0.0


def test_near_the_equator_the_capped_flight_is_the_wide_caps_and_near_the_poles_the_polar():
    """Validation 05's system (C_u I_max 3.5) under the constant +1 action behind the switch
    at chi 20: at 10 deg of inclination float for float as behind a uniform cap at 60, at
    its own 96 deg as behind a uniform 30; at 45 deg the episode's cap is halfway in energy,
    and the flight differs from both."""
    equatorial = dict(HIGH_AUTHORITY, inclination_deg=10.0)
    flown, env = _fly_constant(**equatorial, **BY_INCLINATION)
    assert env._batch.energy_caps[0] == EQUATOR
    np.testing.assert_array_equal(
        flown, _fly_constant(**equatorial, switch_energy_cap_deg=60.0)[0])
    polar, env = _fly_constant(**HIGH_AUTHORITY, **BY_INCLINATION)
    assert env._batch.energy_caps[0] == POLAR
    np.testing.assert_array_equal(
        polar, _fly_constant(**HIGH_AUTHORITY, switch_energy_cap_deg=30.0)[0])
    middle, env = _fly_constant(**dict(HIGH_AUTHORITY, inclination_deg=45.0), **BY_INCLINATION)
    assert env._batch.energy_caps[0] == pytest.approx((POLAR + EQUATOR) / 2.0, rel=1e-6)
    for cap in (30.0, 60.0):
        other = _fly_constant(**dict(HIGH_AUTHORITY, inclination_deg=45.0),
                              switch_energy_cap_deg=cap)[0]
        n = min(len(other), len(middle))
        assert not np.array_equal(other[:n], middle[:n])


def test_the_shield_caps_by_the_observed_inclination_as_training_did():
    """SwitchShield(low_inclination_cap_deg=60) flies the equatorial case float for float as
    the env's own switch did, and reads each row's cap from its observation (C_u I_max at
    index 14, cos i at 17): the paper's system (0.88) keeps the low-authority cap at any
    inclination, a strong-current one (3.5) gets 60 near the equator, 30 near the poles."""
    class Full:
        action_frame, n_obs, name = "current", N_OBS_V1, "full"

        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.ones(1, np.float32), state

    shield = SwitchShield(Full(), 20.0, energy_cap_deg=30.0, cap_high_authority=True,
                          low_authority_cap_deg=60.0, low_inclination_cap_deg=60.0)
    equatorial = dict(HIGH_AUTHORITY, inclination_deg=10.0)
    flown, _ = _fly_constant(**equatorial, **BY_INCLINATION)
    env = gym.make("EDTDeorbit-v1", **{k: v for k, v in equatorial.items()
                                       if k != "switch_chi_deg"})
    obs, _ = env.reset(seed=2)
    shielded = [obs]
    for _ in range(len(flown) - 1):
        obs, *_ = env.step(shield.predict(obs)[0])
        shielded.append(obs)
    np.testing.assert_array_equal(flown, np.array(shielded))
    assert shield.summary()["shield_low_inclination_cap_deg"] == 60.0

    obs = np.zeros((4, N_OBS_V1))
    obs[:, 14] = (0.88, 0.88, 3.5, 3.5)
    obs[:, 17] = [math.cos(math.radians(d)) for d in (10.0, 96.0, 10.0, 96.0)]
    np.testing.assert_allclose(shield._energy_caps(obs), [EQUATOR, EQUATOR, EQUATOR, POLAR],
                               rtol=1e-12)


def test_a_low_inclination_cap_without_the_high_authority_cap_is_refused():
    with pytest.raises(ValueError, match="switch_energy_cap_low_inclination_deg = 60 is the"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                 switch_energy_cap_low_inclination_deg=60.0)
    with pytest.raises(ValueError, match="switch_energy_cap_low_inclination_deg"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                 switch_energy_cap_high_authority=True,
                 switch_energy_cap_low_inclination_deg=95.0)
    with pytest.raises(ValueError, match="shield low_inclination_cap_deg > 0"):
        SwitchShield(object(), 20.0, energy_cap_deg=30.0, low_inclination_cap_deg=60.0)
    with pytest.raises(ValueError, match="shield low_inclination_cap_deg"):
        SwitchShield(object(), 20.0, energy_cap_deg=30.0, cap_high_authority=True,
                     low_inclination_cap_deg=-1.0)


def test_a_run_trained_with_the_cap_by_inclination_flies_behind_it(generalist_run):
    """Its label names the level near the equator, and the shield built for it (behind any
    limit) carries it; a run without the option is labelled as before."""
    from campaigns.policies import build, describe

    run = generalist_run("ppo-equator-seed0", switch_chi_deg=[8.0, 45.0],
                         observe_switch_chi=True, switch_energy_cap_deg=30.0,
                         switch_energy_cap_high_authority=True,
                         switch_energy_cap_low_authority_deg=60.0,
                         switch_energy_cap_low_inclination_deg=60.0)
    label = describe(f"shield:45:{run}").label
    assert label.endswith("energy cap 30 (high authority; 60 below; 60 near the equator)")
    shield = build(f"shield:45:{run}")
    assert (shield.low_authority_cap_deg, shield.low_inclination_cap_deg) == (60.0, 60.0)
    plain = generalist_run("ppo-plain-seed0", switch_chi_deg=[8.0, 45.0],
                           observe_switch_chi=True, switch_energy_cap_deg=30.0,
                           switch_energy_cap_high_authority=True,
                           switch_energy_cap_low_authority_deg=60.0)
    assert describe(f"shield:45:{plain}").label.endswith("(high authority; 60 below)")
    assert build(f"shield:45:{plain}").low_inclination_cap_deg == 0.0


def test_an_equator_spec_sets_a_shipped_agents_cap_near_the_equator_at_flight(generalist_run):
    """equator:60:shield:CHI:RUN flies RUN's shield with its high-authority cap at 60 deg
    near the equator (its own elsewhere), in its own family and configuration; it is refused
    on an agent without a high-authority cap, on a direct strategy and around a cap spec."""
    from agents.validation import _configuration, _per_design_pattern
    from campaigns.policies import build, describe

    run = generalist_run("ppo-shipped-seed4", switch_chi_deg=[8.0, 45.0],
                         observe_switch_chi=True, switch_energy_cap_deg=30.0,
                         switch_energy_cap_high_authority=True,
                         switch_energy_cap_low_authority_deg=60.0)
    spec = f"equator:60:shield:45:{run}"
    desc = describe(spec)
    assert desc.family.endswith("(shield) (equator cap 60)")
    assert desc.label.endswith("energy cap 30 (high authority; 60 below; 60 near the equator "
                               "at flight)")
    shield = build(spec)
    assert (shield.chi_deg, shield.energy_cap_deg, shield.cap_high_authority,
            shield.low_authority_cap_deg, shield.low_inclination_cap_deg) == \
        (45.0, 30.0, True, 60.0, 60.0)
    obs = np.zeros((2, shield.n_obs))
    obs[:, 14] = 3.5
    obs[:, 17] = [math.cos(math.radians(d)) for d in (10.0, 96.0)]
    np.testing.assert_allclose(shield._energy_caps(obs), [EQUATOR, POLAR], rtol=1e-12)
    assert _configuration(spec) == ("ppo-shipped shield per design equator cap 60", 4)
    assert _per_design_pattern(spec) == f"equator:60:shield:*:{run}"

    plain = generalist_run("ppo-plain-seed0", switch_chi_deg=20.0,
                           switch_energy_cap_deg=30.0)
    for bad in (f"equator:60:shield:20:{plain}", "equator:60:strategy2:20",
                f"equator:60:cap:30:shield:45:{run}"):
        with pytest.raises(ValueError, match="the equator cap sets the level"):
            describe(bad)
    with pytest.raises(ValueError, match="equator cap"):
        describe(f"equator:0:shield:45:{run}")


def test_the_cap_by_inclination_reaches_make_vec_and_the_sb3_adapter():
    """gym.make_vec and the SB3 adapter, with the cap by inclination on validation 05's
    system moved to 10 deg, give the single env's observations after 150 steps of the
    constant +1 action. That action tumbles the system there within 200 steps (3.3 h)
    behind the cap at 60, and not within 720 behind a uniform cap at 30: near the equator
    the wide cap does not hold every policy (3 of generalist19's 7 seeds tumble validation
    03 behind it, results/campaigns/validation_r18/seeds/seeds.md)."""
    kwargs = dict(HIGH_AUTHORITY, inclination_deg=10.0, **BY_INCLINATION)
    single, env = _fly_constant(**kwargs)
    assert len(single) < 201 and env._batch.energy_caps[0] == EQUATOR
    polar, _ = _fly_constant(steps=720, **dict(HIGH_AUTHORITY, inclination_deg=10.0),
                             switch_energy_cap_deg=30.0)
    assert len(polar) == 721
    for obs in _vec_and_sb3_after(150, **kwargs):
        np.testing.assert_array_equal(obs, single[150])
