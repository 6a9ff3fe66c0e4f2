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
from baselines.tilt import DRAG_OPTIMAL_TILT_DEG, TiltHold, full_current_torque
from campaigns.policies import build, describe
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


def test_the_pitch_settles_at_the_tilt_asked_for():
    """Validation 05's system (C_u I_max 3.5) on a circular equatorial orbit, no switch in
    the env: flown by TiltHold's law (chi 89, no cap, so the switch never acts inside
    it), stiffness 1, from the vertical at rest. Over the third and fourth orbit the pitch
    stays within 3 deg of -25 deg (the side the drag torque pushes to here) and the
    current is neither off nor full: a torque scale 20 % wrong would settle it about
    10 deg away. (Low solar activity at 900 km: the air drag torque, which the law does not
    know, tilts it a further 10 deg at validation 05's 476 km and F10.7 245. The single
    current pumps the roll to 30 deg by the fourth orbit: behind the switch in flight.)"""
    law = TiltHold(25.0, stiffness=1.0, damping=1.4, chi_deg=89.0, energy_cap_deg=0.0)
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
    law = TiltHold(chi_deg=20.0, energy_cap_deg=0.0)
    obs = np.zeros(N_OBS_V1, np.float32)
    obs[0] = math.radians(30.0) / ANGLE_SCALE  # theta 30 deg, outside chi
    obs[7], obs[8] = 1.0, 0.5  # E_m > 0, b_theta > 0: the drag torque pushes theta up
    obs[14], obs[18] = 3.0, 1.0
    obs[2] = -0.8  # moving back toward the vertical: the torque takes energy out
    assert law.fractions(obs[None])[0] > 0.0
    assert law.predict(obs)[0][0] == law.fractions(obs[None])[0].astype(np.float32)
    obs[2] = 0.3  # moving out: the torque adds energy
    assert law.fractions(obs[None])[0] > 0.0
    assert law.predict(obs)[0][0] == 0.0


def test_bad_settings_observations_and_specs_are_refused():
    with pytest.raises(ValueError, match=r"TiltHold.tilt_deg .*\[0.0, 60.0\]"):
        TiltHold(70.0)
    with pytest.raises(ValueError, match="TiltHold.chi_deg"):
        TiltHold(chi_deg=0.0)
    with pytest.raises(ValueError, match="TiltHold.energy_cap_deg"):
        TiltHold(energy_cap_deg=95.0)
    with pytest.raises(ValueError, match=f"shape \\({N_OBS_V1},\\)"):
        TiltHold().predict(np.zeros(14, np.float32))
    bad = np.zeros(N_OBS_V1, np.float32)
    bad[3] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        TiltHold().predict(bad)
    for spec in ("tilt:70", "tilt:x", "shield:30:tilt", "cap:30:tilt", "equator:45:tilt"):
        with pytest.raises(ValueError):
            describe(spec)
    assert describe("tilt").parameter == pytest.approx(DRAG_OPTIMAL_TILT_DEG)
    assert describe("tilt:30").label == "tilt hold, 30 deg (chi 45, cap 45)"
    assert build("tilt:30") == TiltHold(30.0)
