"""The switch's energy cap (``edt_gym.actions.energy_switch``'s energy_caps, the env's
``switch_energy_cap_deg`` and ``switch_energy_cap_high_authority``, the campaigns'
``cap:DEG:SHIELDED``).

The physics is checked against the libration's Jacobi integral h
(``edt_gym.core.libration``): with the cap, a current can raise h only while h is below
the cap. An adversary that pumps the libration at every step (the sign of its current is
that of b_theta theta_dot + b_phi phi_dot) tumbles a high-authority system within hours
behind the paper's switch, and behind the capped switch stays far from the separatrix."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401
from agents.shield import SwitchShield
from edt_gym.actions import SEPARATRIX_ENERGY, authority_energy_cap, energy_switch
from edt_gym.core.libration import (
    libration_energy,
    pitch_amplitude_energy,
    pitch_amplitude_of_roll_deg,
    roll_amplitude_energy,
)
from edt_gym.observation import ANGLE_SCALE, N_OBS_V1

REPO = Path(__file__).resolve().parents[1]

# Validation design 05's system on its orbit (C_u I_max 3.5, 96 deg): every generalist
# but two of eighteen seeds tumbled there behind the paper's switch.
HIGH_AUTHORITY = dict(main_mass=689.08, sub_mass=0.6377, tether_length=691.65,
                      tether_linear_density=6.546e-4, tether_diameter=6.96e-4,
                      max_current=0.2753, inclination_deg=96.32, initial_altitude=475.9e3,
                      goal_drop=57.0e3, eccentricity=0.00172, arg_perigee_deg=201.3,
                      epoch="2019-01-01T00:00:00", field_model="igrf14", f107=244.7, ap=31.7,
                      libration_deg=10.0, libration_rate=0.2,
                      arg_latitude_deg=(0.0, 360.0), switch_chi_deg=20.0)


def _h(obs):
    return libration_energy(float(obs[0]) * ANGLE_SCALE, float(obs[1]) * ANGLE_SCALE,
                            float(obs[2]), float(obs[3]), 1.0)


def test_pitch_amplitude_energy_is_the_jacobi_integral_at_the_turning_point():
    """1.5 sin^2 A is h of a pitch at rest at amplitude A (the integral's own formula)."""
    for deg in (5.0, 30.0, 45.0, 89.0):
        assert pitch_amplitude_energy(deg) == pytest.approx(
            libration_energy(np.radians(deg), 0.0, 0.0, 0.0, 1.0), rel=1e-12)
    assert pitch_amplitude_energy(0.0) == 0.0


def test_roll_amplitude_energy_is_the_jacobi_integral_at_the_turning_point():
    """2 sin^2 A is h of a roll at rest at amplitude A, the pitch at zero."""
    for deg in (5.0, 30.0, 45.0, 80.0):
        assert roll_amplitude_energy(deg) == pytest.approx(
            libration_energy(0.0, np.radians(deg), 0.0, 0.0, 1.0), rel=1e-12)
    assert roll_amplitude_energy(0.0) == 0.0


def test_a_pitch_of_a_rolls_energy_has_the_rolls_jacobi_integral():
    """The pitch amplitude of a roll's energy: the Jacobi integral of a pitch at rest at it
    equals that of a pure roll at rest at the roll amplitude (rel 1e-12); a roll of 60 deg
    or more, whose energy is past the pitch's separatrix, and a negative one are refused."""
    for deg in (0.0, 10.0, 33.3, 45.0, 59.0):
        pitch = pitch_amplitude_of_roll_deg(deg)
        assert libration_energy(np.radians(pitch), 0.0, 0.0, 0.0, 1.0) == pytest.approx(
            libration_energy(0.0, np.radians(deg), 0.0, 0.0, 1.0), rel=1e-12, abs=1e-15)
        assert pitch >= deg
    for bad in (60.0, 75.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match=r"roll_deg = .* valid: \[0, 60\) deg"):
            pitch_amplitude_of_roll_deg(bad)


def test_the_cap_withholds_only_pumping_currents_at_or_above_it():
    """Inside chi (theta = phi = 0, so the paper's switch passes everything), a pitch rate
    of 1 orbital rate gives h = 0.5: with a cap below it the current whose torque adds
    energy (same sign as b_theta theta_dot) is withheld and the damping one passes; with a
    cap above it, or none, both pass. A row without a switch is never capped."""
    obs = np.zeros((2, N_OBS_V1), dtype=np.float32)
    obs[:, 2] = 1.0  # theta_dot / omega
    obs[:, 8] = 1.0  # b_theta > 0: a positive current pumps
    assert _h(obs[0]) == pytest.approx(0.5)
    candidates = np.array([1.0, -1.0])
    chis = np.radians([20.0, 20.0])
    low, high = pitch_amplitude_energy(30.0), pitch_amplitude_energy(60.0)
    assert low < 0.5 < high

    def passed(caps, limits=chis):
        return energy_switch(candidates, obs, limits, np.full(2, caps))

    np.testing.assert_array_equal(passed(low), [False, True])
    np.testing.assert_array_equal(passed(high), [True, True])
    np.testing.assert_array_equal(passed(0.0), [True, True])
    np.testing.assert_array_equal(passed(low, np.zeros(2)), [True, True])


def _pump(days, **extra):
    """The pumping adversary on the high-authority system, 3 starts: (tumbled, largest h,
    steps) per start."""
    env = gym.make("EDTDeorbit-v1", max_episode_steps=int(days * 1440), **HIGH_AUTHORITY,
                   **extra)
    out = []
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        largest, steps = _h(obs), 0
        while True:
            pump = np.sign(obs[8] * obs[2] + obs[9] * obs[3]) or 1.0
            obs, _, terminated, truncated, info = env.step(np.array([pump], np.float32))
            largest, steps = max(largest, _h(obs)), steps + 1
            if terminated or truncated:
                break
        out.append((info["tumble_penalty"] < 0, largest, steps))
    return out


def test_a_pumping_adversary_tumbles_behind_the_switch_and_not_behind_the_cap():
    """Behind the paper's switch at chi 20 the adversary tumbles every start within 0.1 d
    (h above the separatrix's 1.5). Behind the same switch capped at 30 deg (h 0.375) it
    flies half a day in every start with h at most 0.7: the cap plus one step's pumping
    at C_u I_max 3.5 (0.46-0.54 over 2 days when measured), under half the separatrix."""
    for tumbled, largest, steps in _pump(0.1):
        assert tumbled and largest > 1.5 and steps < 144
    for tumbled, largest, steps in _pump(0.5, switch_energy_cap_deg=30.0):
        assert not tumbled and steps == 720
        assert pitch_amplitude_energy(30.0) < largest < 0.7


def test_the_envs_cap_is_the_shields_step_for_step_and_reaches_make_vec_and_sb3():
    """The env with switch chi 20 and cap 30, stepped by the adversary's constant +1,
    flies float for float as the env without a switch stepped through SwitchShield(20,
    cap 30); gym.make_vec and the SB3 adapter give the single env's observations."""
    class Full:
        action_frame, n_obs, name = "current", N_OBS_V1, "full"

        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            n = np.atleast_2d(observation).shape[0]
            a = np.ones((n, 1), np.float32)
            return (a[0] if np.ndim(observation) == 1 else a), state

    def fly(policy, steps=200, **kwargs):
        env = gym.make("EDTDeorbit-v1", **kwargs)
        obs, _ = env.reset(seed=2)
        out = [obs]
        for _ in range(steps):
            obs, _, terminated, truncated, _ = env.step(policy.predict(obs)[0])
            out.append(obs)
            if terminated or truncated:
                break
        return np.array(out)

    capped = dict(HIGH_AUTHORITY, switch_energy_cap_deg=30.0)
    inside = fly(Full(), **capped)
    bare = {k: v for k, v in HIGH_AUTHORITY.items() if k != "switch_chi_deg"}
    shield = SwitchShield(Full(), 20.0, energy_cap_deg=30.0)
    np.testing.assert_array_equal(inside, fly(shield, **bare))
    assert shield.summary()["shield_energy_cap_deg"] == 30.0
    uncapped = fly(Full(), **HIGH_AUTHORITY)
    assert len(inside) == 201  # no tumble behind the cap
    assert not np.array_equal(inside[:len(uncapped)], uncapped[:len(inside)])

    for obs in _vec_and_sb3_after(200, **capped):
        np.testing.assert_array_equal(obs, inside[-1])


@pytest.mark.parametrize("kwargs,message", [
    (dict(switch_energy_cap_deg=30.0), "switch_energy_cap_deg = 30 needs a switch"),
    (dict(switch_chi_deg=20.0, switch_energy_cap_deg=90.0), "switch_energy_cap_deg"),
    (dict(switch_chi_deg=20.0, switch_energy_cap_deg=-1.0), "switch_energy_cap_deg"),
])
def test_bad_caps_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        gym.make("EDTDeorbit-v1", **kwargs)
    with pytest.raises(ValueError, match="shield energy_cap_deg"):
        SwitchShield(object(), 20.0, energy_cap_deg=90.0)


def test_cap_specs_parse_build_and_an_agent_trained_capped_flies_capped(generalist_run):
    """cap:DEG:shield:CHI:RUN builds the run's agent behind the switch at chi with the
    cap; a run trained with a cap flies behind it (bare, or behind a shield chi), and
    cap:0 removes it. A cap on anything but a shielded agent or a direct strategy is
    refused."""
    from campaigns.policies import build, describe

    run = generalist_run("ppo-capped-seed0", switch_chi_deg=15.0, switch_energy_cap_deg=40.0)
    bare = build(str(run))
    assert (bare.chi_deg, bare.energy_cap_deg) == (15.0, 40.0)
    assert describe(str(run)).label.endswith("shield chi 15, energy cap 40")
    assert build(f"shield:25:{run}").energy_cap_deg == 40.0
    assert describe(f"shield:25:{run}").label.endswith("shield chi 25, energy cap 40")
    other = build(f"cap:30:shield:25:{run}")
    assert (other.chi_deg, other.energy_cap_deg) == (25.0, 30.0)
    assert describe(f"cap:30:shield:25:{run}").label.endswith("shield chi 25, energy cap 30")
    assert build(f"cap:0:{run}").energy_cap_deg == 0.0
    plain = generalist_run("ppo-plain-seed0")
    for bad, match in ((f"cap:30:{plain}", "energy cap is the switch's"),
                       ("cap:30:rigid", "energy cap is the switch's"),
                       (f"cap:95:shield:20:{plain}", "energy cap"),
                       (f"cap:x:shield:20:{plain}", "not a number")):
        with pytest.raises(ValueError, match=match):
            describe(bad)


def test_a_capped_direct_strategy_is_the_strategy_behind_the_capped_shield():
    """cap:DEG:strategy2:CHI is FullCandidate (a = 1 in the EMF frame) behind SwitchShield
    with the cap: at cap 0 its actions are strategy 2's with the physical test on random
    observations (an independent path: the compiled direct_current of the strategy's
    predict), and a cap withholds a further share of them. strategy1 needs the physical
    test; comma lists expand under the cap, in their own family."""
    from baselines.direct import strategy_2
    from campaigns.policies import build, describe, expand

    rng = np.random.default_rng(3)
    obs = rng.normal(size=(3000, 14)).astype(np.float32)
    obs[:, 0:2] = rng.uniform(-1.0, 1.0, size=(3000, 2)).astype(np.float32)
    uncapped, _ = build("cap:0:strategy2:20", 0.1).predict(obs)
    reference, _ = strategy_2(20.0, current=0.1, switch_test="physical").predict(obs)
    np.testing.assert_array_equal(np.abs(uncapped[:, 0]), np.abs(reference[:, 0]))
    capped = build("cap:30:strategy2:20", 0.1)
    assert isinstance(capped, SwitchShield) and capped.energy_cap_deg == 30.0
    actions, _ = capped.predict(obs)
    h = np.array([_h(o) for o in obs])
    pumps = np.sign(obs[:, 7]) * (obs[:, 8] * obs[:, 2] + obs[:, 9] * obs[:, 3]) >= 0.0
    capped_rows = (h >= pitch_amplitude_energy(30.0)) & pumps
    assert np.all(actions[capped_rows, 0] == 0.0)
    np.testing.assert_array_equal(actions[~capped_rows], uncapped[~capped_rows])
    assert np.count_nonzero(capped_rows & (uncapped[:, 0] != 0.0)) > 30  # it withheld some
    assert describe("cap:30:strategy2:20").family == "strategy 2 (energy cap 30)"
    assert build("cap:30:strategy1:20:physical", 0.1).agent.action_frame == "current"
    with pytest.raises(ValueError, match="physical test"):
        describe("cap:30:strategy1:20")
    assert expand(["cap:30:strategy2:8,12"]) == ["cap:30:strategy2:8", "cap:30:strategy2:12"]


def test_the_validation_rule_names_a_cap_in_the_configuration():
    """cap:30:shield:20:.../ppo-generalist12-seed1 is configuration 'ppo-generalist12
    shield 20 energy cap 30', seed 1."""
    from agents.validation import _configuration

    assert _configuration("cap:30:shield:20:/x/ppo-generalist12-seed1") == \
        ("ppo-generalist12 shield 20 energy cap 30", 1)


def test_the_high_authority_cap_fades_in_over_c_u_i_max_1_to_2():
    """authority_energy_cap: none at or below C_u I_max 1 and for no cap, the whole cap from
    2, and between them linear from the separatrix's energy (1.5 sin^2 90 deg) down to the
    cap, so halfway at 1.5."""
    cap = pitch_amplitude_energy(30.0)
    assert SEPARATRIX_ENERGY == pytest.approx(1.5, rel=1e-15)
    assert authority_energy_cap(cap, 0.88) == 0.0 and authority_energy_cap(cap, 1.0) == 0.0
    assert authority_energy_cap(0.0, 3.0) == 0.0
    assert authority_energy_cap(cap, 2.0) == cap and authority_energy_cap(cap, 3.5) == cap
    assert authority_energy_cap(cap, 1.5) == pytest.approx((cap + 1.5) / 2.0, rel=1e-12)
    assert authority_energy_cap(cap, 1.0 + 1e-9) == pytest.approx(1.5, rel=1e-8)
    low = pitch_amplitude_energy(45.0)
    assert authority_energy_cap(cap, 0.88, low) == low
    assert authority_energy_cap(cap, 1.5, low) == pytest.approx((cap + low) / 2.0, rel=1e-12)
    assert authority_energy_cap(cap, 2.5, low) == cap


def test_a_low_authority_cap_level_is_the_uniform_cap_on_the_papers_system():
    """With switch_energy_cap_low_authority_deg 45 beside the high-authority cap at 30, the
    paper's system (C_u I_max 0.88) flies float for float as behind a uniform cap at 45, and
    validation 05's (3.5) as behind a uniform 30; the shield built for such a run does the
    same from the observation."""
    two = dict(switch_energy_cap_deg=30.0, switch_energy_cap_high_authority=True,
               switch_energy_cap_low_authority_deg=45.0)
    paper, env = _fly_constant(switch_chi_deg=20.0, **two)
    np.testing.assert_array_equal(
        paper, _fly_constant(switch_chi_deg=20.0, switch_energy_cap_deg=45.0)[0])
    assert env._batch.energy_caps[0] == pitch_amplitude_energy(45.0)
    high, _ = _fly_constant(**HIGH_AUTHORITY, **two)
    np.testing.assert_array_equal(
        high, _fly_constant(**HIGH_AUTHORITY, switch_energy_cap_deg=30.0)[0])
    class V1:
        n_obs = N_OBS_V1

    shield = SwitchShield(V1(), 20.0, energy_cap_deg=30.0, cap_high_authority=True,
                          low_authority_cap_deg=45.0)
    obs = np.zeros((2, N_OBS_V1))
    obs[:, 14] = (0.88, 3.5)
    np.testing.assert_array_equal(shield._energy_caps(obs), [pitch_amplitude_energy(45.0),
                                                             pitch_amplitude_energy(30.0)])


def _vec_and_sb3_after(steps, **kwargs):
    """The first env's observation of gym.make_vec and of the SB3 adapter (two envs each,
    seed 2) after steps of the constant +1 action."""
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    vec = gym.make_vec("EDTDeorbit-v1", num_envs=2, **kwargs)
    vec.reset(seed=2)
    sb3 = EDTDeorbitSB3VecEnv(2, version=1, **kwargs)
    sb3.seed(2)
    sb3.reset()
    for _ in range(steps):
        obs_vec, *_ = vec.step(np.ones((2, 1), np.float32))
        obs_sb3, *_ = sb3.step(np.ones((2, 1), np.float32))
    return obs_vec[0], obs_sb3[0]


def _fly_constant(steps=200, **kwargs):
    """The observations of the constant +1 action over steps (the adversary's, as above)."""
    env = gym.make("EDTDeorbit-v1", **kwargs)
    obs, _ = env.reset(seed=2)
    out = [obs]
    for _ in range(steps):
        obs, _, terminated, truncated, _ = env.step(np.ones(1, np.float32))
        out.append(obs)
        if terminated or truncated:
            break
    return np.array(out), env.unwrapped


def test_the_high_authority_cap_is_the_whole_cap_above_2_none_below_1_and_the_shields():
    """With switch_energy_cap_high_authority the env flies validation 05's system (C_u I_max
    3.5) float for float as with the plain cap, the paper's system (0.88) as with no cap,
    and a system between (I_max cut to C_u I_max about 1.5) as SwitchShield(cap_high_
    authority) flies it from the observation's C_u I_max; there its cap lies between the
    two, and the flight differs from both."""
    fade = dict(switch_energy_cap_deg=30.0, switch_energy_cap_high_authority=True)
    high_fade, env = _fly_constant(**HIGH_AUTHORITY, **fade)
    high_cap, _ = _fly_constant(**HIGH_AUTHORITY, switch_energy_cap_deg=30.0)
    np.testing.assert_array_equal(high_fade, high_cap)
    assert env._batch.energy_caps[0] == pitch_amplitude_energy(30.0)

    paper_fade, env = _fly_constant(switch_chi_deg=20.0, **fade)
    paper_switch, _ = _fly_constant(switch_chi_deg=20.0)
    np.testing.assert_array_equal(paper_fade, paper_switch)
    assert env._batch.energy_caps[0] == 0.0

    middle = dict(HIGH_AUTHORITY, max_current=HIGH_AUTHORITY["max_current"] * 1.5 / 3.5)
    mid_fade, env = _fly_constant(**middle, **fade)
    assert 1.4 < mid_fade[0, 14] < 1.6
    assert pitch_amplitude_energy(30.0) < env._batch.energy_caps[0] < 1.5
    bare = {k: v for k, v in middle.items() if k != "switch_chi_deg"}

    class Full:
        action_frame, n_obs, name = "current", N_OBS_V1, "full"

        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            return np.ones(1, np.float32), state

    shield = SwitchShield(Full(), 20.0, energy_cap_deg=30.0, cap_high_authority=True)
    env = gym.make("EDTDeorbit-v1", **bare)
    obs, _ = env.reset(seed=2)
    shielded = [obs]
    for _ in range(len(mid_fade) - 1):
        obs, *_ = env.step(shield.predict(obs)[0])
        shielded.append(obs)
    np.testing.assert_array_equal(mid_fade, np.array(shielded))
    assert shield.summary()["shield_energy_cap_high_authority"] is True
    for other in (_fly_constant(**middle)[0],
                  _fly_constant(**middle, switch_energy_cap_deg=30.0)[0]):
        n = min(len(other), len(mid_fade))
        assert not np.array_equal(other[:n], mid_fade[:n])


def test_a_high_authority_cap_without_a_cap_or_a_v1_observation_is_refused():
    with pytest.raises(ValueError, match="switch_energy_cap_high_authority = True needs a cap"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_high_authority=True)
    with pytest.raises(ValueError, match="switch_energy_cap_high_authority"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                 switch_energy_cap_high_authority="yes")
    with pytest.raises(ValueError, match="cap_high_authority = True needs an energy cap"):
        SwitchShield(object(), 20.0, cap_high_authority=True)
    with pytest.raises(ValueError, match="switch_energy_cap_low_authority_deg = 45 is the"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                 switch_energy_cap_low_authority_deg=45.0)
    with pytest.raises(ValueError, match="switch_energy_cap_low_authority_deg"):
        gym.make("EDTDeorbit-v1", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                 switch_energy_cap_high_authority=True, switch_energy_cap_low_authority_deg=95.0)
    with pytest.raises(ValueError, match="shield low_authority_cap_deg > 0"):
        SwitchShield(object(), 20.0, energy_cap_deg=30.0, low_authority_cap_deg=45.0)

    class V0:
        n_obs = 14

    with pytest.raises(ValueError, match="reads C_u I_max from an EDTDeorbit-v1 observation"):
        SwitchShield(V0(), 20.0, energy_cap_deg=30.0, cap_high_authority=True)


def test_a_run_trained_behind_the_high_authority_cap_flies_behind_it(generalist_run):
    """Its spec's label names the cap '(high authority)', and the shield built for it
    (bare or behind another chi) fades the cap as training did; a cap spec overrides it
    with the same cap on every system."""
    from campaigns.policies import build, describe

    run = generalist_run("ppo-fade-seed0", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                         switch_energy_cap_high_authority=True)
    assert describe(str(run)).label.endswith("shield chi 20, energy cap 30 (high authority)")
    for spec in (str(run), f"shield:25:{run}"):
        shield = build(spec)
        assert (shield.energy_cap_deg, shield.cap_high_authority) == (30.0, True)
    other = build(f"cap:30:shield:25:{run}")
    assert (other.energy_cap_deg, other.cap_high_authority) == (30.0, False)
    two = generalist_run("ppo-two-seed0", switch_chi_deg=20.0, switch_energy_cap_deg=30.0,
                         switch_energy_cap_high_authority=True,
                         switch_energy_cap_low_authority_deg=45.0)
    assert describe(str(two)).label.endswith("energy cap 30 (high authority; 45 below)")
    assert build(f"shield:25:{two}").low_authority_cap_deg == 45.0


@pytest.mark.parametrize("shipped", ["generalist18", "generalist19", "generalist23",
                                     "generalist25", "generalist31", "generalist39",
                                     "generalist42"])
def test_a_shipped_generalist_flies_behind_its_training_switch_on_any_limit_in_range(shipped):
    """results/agents/generalist18 (validation round 12's pick), generalist19 (round 14's),
    generalist23 (round 22's), generalist25 (round 25's, generalist23's network fitted to
    the planner, its training switch kept), generalist31 (round 31's, generalist25's
    fitted to planner:35:30 on the polar class), generalist39 (round 39's, generalist31's
    fitted to generalist25's actions on the equatorial class) and generalist42 (round 42's,
    generalist39's in the tilt_wide frame fitted to hinge 40 on the paper's system) were
    trained behind limits in
    8-45 deg and the cap at 30 deg from C_u I_max 2, 60 at or below 1: a shield at 45 keeps
    that cap, its label says so, and one flight task behind chi 45 on the paper's system runs
    to a finite result (0.02 d)."""
    from campaigns.execute import run_task
    from campaigns.policies import build, describe
    from campaigns.starts import Case

    run = REPO / "results" / "agents" / shipped
    shield = build(f"shield:45:{run}")
    assert shield.agent.training_switch_chi_deg == (8.0, 45.0)
    assert (shield.energy_cap_deg, shield.cap_high_authority,
            shield.low_authority_cap_deg) == (30.0, True, 60.0)
    assert describe(f"shield:45:{run}").label.endswith(
        "shield chi 45, energy cap 30 (high authority; 60 below)")
    rows = run_task({"policy": f"shield:45:{run}", "case": Case(44.0).as_dict(),
                     "distribution": "random", "seed": 0, "indices": [0], "max_days": 0.02})
    assert rows[0]["status"] == "ok" and math.isfinite(rows[0]["J"])


def test_a_cap_on_the_tilt_hold_or_the_planner_replaces_its_switchs_cap():
    """cap:DEG:planner:BOUND:TARGET and cap:DEG:tilt build the same law behind the same
    switch (chi 45) with the cap at DEG instead of the law's 45, and say so in the family
    and label; cap:0 removes the cap."""
    from baselines.optimal.planner import PeriodicPlanner
    from baselines.tilt import SWITCH_CHI_DEG, SWITCH_ENERGY_CAP_DEG, TiltHold
    from campaigns.policies import build, describe

    plain = build("planner:32:27", 0.1)
    capped = build("cap:39.1:planner:32:27", 0.1)
    assert (plain.chi_deg, plain.energy_cap_deg) == (SWITCH_CHI_DEG, SWITCH_ENERGY_CAP_DEG)
    assert isinstance(capped.agent, PeriodicPlanner)
    assert (capped.agent.bound_deg, capped.agent.energy_target_deg) == (32.0, 27.0)
    assert (capped.chi_deg, capped.energy_cap_deg) == (SWITCH_CHI_DEG, 39.1)
    spec = describe("cap:39.1:planner:32:27")
    assert spec.family == "planner (end energy) (energy cap 39.1)"
    assert spec.label.endswith("(chi 45), energy cap 39.1") and "cap 45" not in spec.label
    tilt = build("cap:40:tilt", 0.1)
    assert isinstance(tilt.agent, TiltHold) and tilt.energy_cap_deg == 40.0
    assert build("cap:0:tilt", 0.1).energy_cap_deg == 0.0
