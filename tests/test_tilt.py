"""The tilt hold (``baselines.tilt``, the campaigns' ``tilt`` spec).

Its torque scale is checked against MODEL.md's Lorentz torque computed from the masses
(Q_theta = C_m b_theta, C_m = (m_M - m_S) l^2 I / (2m), over m* l^2 omega_O^2), not from
C_u I_max as the law reads it; its feedback linearisation against the simulator's own
pitch dynamics: on a circular equatorial orbit the pitch settles at the tilt asked for.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401
from agents.shield import SwitchShield
from baselines.tilt import DRAG_OPTIMAL_TILT_DEG, TiltHold
from campaigns.policies import build, describe
from edt_gym.actions import full_current_torque, tilt_fraction, tilt_fraction_numpy
from edt_gym.observation import ANGLE_SCALE, N_OBS_V1
from tests.test_energy_cap import HIGH_AUTHORITY

EQUATORIAL = dict(HIGH_AUTHORITY, inclination_deg=0.0, eccentricity=0.0, libration_deg=0.0,
                  initial_altitude=900.0e3, f107=70.0, ap=4.0,
                  libration_rate=0.0, arg_latitude_deg=0.0, switch_chi_deg=0.0,
                  action_frame="emf")


def test_the_drag_optimal_tilt_maximises_the_sustained_work():
    """sin(theta) cos^2(theta) on a 0.01 deg grid peaks at 35.26 deg (tan = 1 / sqrt 2)."""
    grid = np.radians(np.arange(0.0, 90.0, 0.01))
    best = np.degrees(grid[np.argmax(np.sin(grid) * np.cos(grid) ** 2)])
    assert best == pytest.approx(DRAG_OPTIMAL_TILT_DEG, abs=0.01)
    assert DRAG_OPTIMAL_TILT_DEG == pytest.approx(35.2644, abs=1e-4)


def test_the_full_current_torque_is_models_lorentz_torque_over_the_gravity_gradients():
    """From the v1 observation (C_u I_max, b_theta, omega_O, sgn E_m: float32) against
    C_m b_theta / (m* l^2 omega_O^2) from the system's masses and the simulator's state
    (float64), at five points of an orbit: within 1e-5 relative."""
    env = gym.make("EDTDeorbit-v1", **dict(HIGH_AUTHORITY, inclination_deg=11.0))
    obs, _ = env.reset(seed=3)
    sim = env.unwrapped.simulator
    system = sim.systems[0]
    for _ in range(5):
        c_m = (system.main_mass - system.sub_mass) * system.tether_length ** 2 * \
            system.max_current / (2.0 * system.total_mass)
        expected = np.sign(sim.emf[0]) * c_m * sim.switch_terms[0, 0] / (
            system.reduced_mass * system.tether_length ** 2 * sim.orbit_rate[0] ** 2)
        assert full_current_torque(obs[None])[0] == pytest.approx(expected, rel=1e-5)
        for _ in range(20):
            obs, *_ = env.step(np.zeros(1, np.float32))


def test_the_compiled_law_equals_the_numpy_one_to_the_bit():
    """tilt_fraction (numba) against tilt_fraction_numpy, the law the tilt frame's
    committed flights were flown with: exactly equal on 100,000 random v1 observations
    (float32, as the env hands them over) and on rows with no torque (E_m = 0 or
    b_theta = 0), at the default tilt and gains and at others. Equal on this machine; on
    another, numpy's and LLVM's sin and cos may differ in the last bit."""
    from edt_gym.observation import INDEX

    rng = np.random.default_rng(12)
    obs = rng.uniform(-1.5, 1.5, (100_000, N_OBS_V1)).astype(np.float32)
    obs[:50, INDEX["emf"]] = 0.0
    obs[50:100, INDEX["b_theta"]] = 0.0
    for args in ((), (30.0, 1.0, 1.4), (0.0, 0.0, 0.0)):
        compiled, reference = tilt_fraction(obs, *args), tilt_fraction_numpy(obs, *args)
        assert np.array_equal(compiled, reference)
    assert np.all(tilt_fraction(obs[:100]) == 0.0)
    with pytest.raises(ValueError, match="tilt_fraction"):
        tilt_fraction(obs[0])


def test_the_pitch_settles_at_the_tilt_asked_for():
    """Validation 05's system (C_u I_max 3.5) on a circular equatorial orbit, no switch in
    the env: flown by TiltHold's law (no switch), stiffness 1, from the vertical at rest.
    Over the second orbit the pitch stays within 3 deg of -25 deg (the side the drag
    torque pushes to here) and the current is neither off nor full: a torque scale 20 %
    wrong would settle it about 10 deg away. (Low solar activity at 900 km: the air drag
    torque, which the law does not know, tilts it a further 10 deg at validation 05's
    476 km and F10.7 245. The single current pumps the roll to 30 deg by the fourth orbit:
    behind the switch in flight.)"""
    law = TiltHold(25.0, stiffness=1.0, damping=1.4)
    env = gym.make("EDTDeorbit-v1", **EQUATORIAL)
    obs, _ = env.reset(seed=0)
    period = 2 * math.pi / env.unwrapped.simulator.orbit_rate[0]
    steps = int(period / 60.0)
    pitches, actions = [], []
    for _ in range(2 * steps):
        action, _ = law.predict(obs)
        obs, _, terminated, truncated, _ = env.step(action)
        assert not (terminated or truncated)
        pitches.append(float(obs[0]) * ANGLE_SCALE)
        actions.append(float(action[0]))
    settled = np.degrees(pitches[steps:])
    assert np.all(np.abs(settled - (-25.0)) < 3.0), (settled.min(), settled.max())
    assert 0.05 < np.mean(actions[steps:]) < 0.95


def test_the_switch_withholds_the_laws_current_where_it_would_pump():
    """Outside chi with the pitch moving the way the drag torque pushes, the energy switch
    withholds the law's current; moving back, it lets it through."""
    law = SwitchShield(TiltHold(), 20.0)
    obs = np.zeros(N_OBS_V1, np.float32)
    obs[0] = math.radians(30.0) / ANGLE_SCALE  # theta 30 deg, outside chi
    obs[7], obs[8] = 1.0, 0.5  # E_m > 0, b_theta > 0: the drag torque pushes theta up
    obs[14], obs[18] = 3.0, 1.0
    obs[2] = -0.8  # moving back toward the vertical: the torque takes energy out
    assert TiltHold().predict(obs)[0][0] > 0.0
    assert law.predict(obs)[0][0] == TiltHold().predict(obs)[0][0]
    obs[2] = 0.3  # moving out: the torque adds energy
    assert TiltHold().predict(obs)[0][0] > 0.0
    assert law.predict(obs)[0][0] == 0.0


def test_bad_settings_observations_and_specs_are_refused():
    with pytest.raises(ValueError, match=r"TiltHold.tilt_deg .*\[0.0, 60.0\]"):
        TiltHold(70.0)
    with pytest.raises(ValueError, match="shield chi_deg"):
        SwitchShield(TiltHold(), 0.0)
    with pytest.raises(ValueError, match="shield energy_cap_deg"):
        SwitchShield(TiltHold(), 45.0, None, 95.0)
    with pytest.raises(ValueError, match=f"shape \\({N_OBS_V1},\\)"):
        TiltHold().predict(np.zeros(14, np.float32))
    bad = np.zeros(N_OBS_V1, np.float32)
    bad[3] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        TiltHold().predict(bad)
    # cap:DEG:tilt is a valid spec since round 36's exploration (test_energy_cap); a bad
    # tilt under it is refused as the bare one is.
    for spec in ("tilt:70", "tilt:x", "shield:30:tilt", "cap:30:tilt:70", "equator:45:tilt"):
        with pytest.raises(ValueError):
            describe(spec)
    assert describe("tilt").parameter == pytest.approx(DRAG_OPTIMAL_TILT_DEG)
    assert describe("tilt:30").label == "tilt hold, 30 deg (chi 45, cap 45)"
    built = build("tilt:30")
    assert isinstance(built, SwitchShield) and built.agent == TiltHold(30.0)
    assert (built.chi_deg, built.energy_cap_deg, built.name) == \
        (45.0, 45.0, "tilt hold, 30 deg (chi 45, cap 45)")


def test_the_tilt_frame_at_zero_flies_the_law_and_at_minus_the_law_is_off():
    """EDTDeorbit-v1 with action_frame='tilt': the action 0 flies the law's fraction in the
    emf frame (TiltHold without its switch) to 1e-5 relative over 150 steps (the law hands
    the env a float32 fraction, the frame a float64 one); make_vec and the SB3 adapter
    convert it alike; the action -f makes no current (index 13 reads 0)."""
    from edt_gym.actions import tilt_fraction

    law = TiltHold()
    kwargs = dict(HIGH_AUTHORITY, inclination_deg=11.0, switch_chi_deg=0.0)
    tilt = gym.make("EDTDeorbit-v1", **kwargs, action_frame="tilt")
    emf = gym.make("EDTDeorbit-v1", **kwargs, action_frame="emf")
    obs_t, _ = tilt.reset(seed=4)
    obs_e, _ = emf.reset(seed=4)
    for _ in range(150):
        obs_t, *_ = tilt.step(np.zeros(1, np.float32))
        obs_e, *_ = emf.step(law.predict(obs_e)[0])
        np.testing.assert_allclose(obs_t, obs_e, rtol=1e-5, atol=1e-6)
    assert 0.0 < abs(float(obs_t[13])) < 1.0
    off = -tilt_fraction(obs_t[None]).astype(np.float32)
    obs_t, *_ = tilt.step(off)
    assert abs(float(obs_t[13])) < 1e-6
    # The batched envs convert the same way, each from its own observations.
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    def start(env):
        if isinstance(env, EDTDeorbitSB3VecEnv):  # SB3's VecEnv: seed, then reset
            env.seed(2)
            return env.reset()
        return env.reset(seed=2)[0]

    for make in (lambda frame: gym.make_vec("EDTDeorbit-v1", num_envs=2, **kwargs,
                                            action_frame=frame),
                 lambda frame: EDTDeorbitSB3VecEnv(2, version=1, **kwargs,
                                                   action_frame=frame)):
        tilt_vec, emf_vec = make("tilt"), make("emf")
        obs_t, obs_e = start(tilt_vec), start(emf_vec)
        for _ in range(60):
            obs_t = tilt_vec.step(np.zeros((2, 1), np.float32))[0]
            obs_e = emf_vec.step(law.predict(obs_e)[0])[0]
        np.testing.assert_allclose(obs_t, obs_e, rtol=1e-5, atol=1e-6)
        assert np.all(np.abs(obs_t[:, 13]) > 0.0)


def test_the_tilt_frame_needs_v1_observations_and_the_shield_switches_it_off():
    """action_currents refuses the tilt frame without a v1 observation; a shielded tilt-frame
    agent acts in the emf frame, its withheld residuals at 0 (no current), the rest at
    clip(f + a)."""
    from agents.shield import SwitchShield
    from edt_gym.actions import action_currents, tilt_fraction

    with pytest.raises(ValueError, match="action_frame = 'tilt' needs the EDTDeorbit-v1"):
        action_currents(np.zeros(1), np.ones(1), np.ones(1), "tilt")
    with pytest.raises(ValueError, match="valid: current, emf, tilt"):
        action_currents(np.zeros(1), np.ones(1), np.ones(1), "thrust")

    class Residual:
        action_frame, n_obs, name = "tilt", N_OBS_V1, "residual"

        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            return np.full((len(obs), 1), 0.1, np.float32), state

    obs = np.zeros((2, N_OBS_V1), np.float32)
    obs[:, 0] = math.radians(30.0) / ANGLE_SCALE
    obs[:, 7], obs[:, 8], obs[:, 14], obs[:, 18] = 1.0, 0.5, 3.0, 1.0
    obs[:, 2] = (-0.8, 0.3)  # the second row's torque would pump outside chi 20
    shield = SwitchShield(Residual(), 20.0)
    assert shield.action_frame == "emf"
    action, _ = shield.predict(obs)
    expected = np.clip(tilt_fraction(obs) + np.float64(np.float32(0.1)), -1, 1)
    assert action[0, 0] == np.float32(expected[0]) and action[1, 0] == 0.0


def test_the_wide_tilt_frame_is_the_doubled_residual_and_reaches_a_reversal():
    """action_frame='tilt_wide' flies clip(f + 2 a, -1, 1) of the drag current: over 120
    steps of random actions in [-1, 1] its observations equal, to 1e-5 relative, the emf
    frame's flying that fraction computed from the same observations (gym.make and
    make_vec); residual_labels inverts it exactly for every fraction in [-1, 1], a reversal
    included, where the tilt frame's labels are clipped."""
    from edt_gym.actions import drag_fractions, residual_labels

    kwargs = dict(inclination_deg=80.0)  # the paper's system: no tumble in 120 steps
    rng = np.random.default_rng(0)
    for make in (lambda frame: gym.make("EDTDeorbit-v1", **kwargs, action_frame=frame),
                 lambda frame: gym.make_vec("EDTDeorbit-v1", num_envs=2, **kwargs,
                                            action_frame=frame)):
        wide, emf = make("tilt_wide"), make("emf")
        obs_w, _ = wide.reset(seed=3)
        obs_e, _ = emf.reset(seed=3)
        for _ in range(120):
            a = rng.uniform(-1.0, 1.0, np.shape(obs_w)[:-1] + (1,)).astype(np.float32)
            d = drag_fractions(a.reshape(-1), np.atleast_2d(obs_w), "tilt_wide")
            obs_w, _, done_w, *_ = wide.step(a)
            obs_e, _, done_e, *_ = emf.step(d.astype(np.float32).reshape(a.shape))
            np.testing.assert_allclose(obs_w, obs_e, rtol=1e-5, atol=1e-6)
            assert not np.any(done_w) and not np.any(done_e)
    obs = np.repeat(np.atleast_2d(obs_w)[:1], 201, axis=0)
    f = tilt_fraction(obs)
    assert 0.0 < f[0] <= 1.0
    d = np.linspace(-1.0, 1.0, 201)
    np.testing.assert_allclose(drag_fractions(residual_labels(d, obs, "tilt_wide"), obs,
                                              "tilt_wide"), d, atol=1e-12)
    tilt_back = drag_fractions(residual_labels(d, obs, "tilt"), obs, "tilt")
    assert tilt_back.min() == pytest.approx(f[0] - 1.0) and tilt_back.min() > -1.0
    with pytest.raises(ValueError, match="frame 'emf'; valid: tilt, tilt_wide"):
        residual_labels(d, obs, "emf")
