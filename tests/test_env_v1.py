"""EDTDeorbit-v1 and v0's stability: v0's observations and rewards against values recorded
with the landed code before the env redesign; every new v1 argument validated (against
physics too), drawn from np_random reproducibly and passed through gym.make, make_vec and
the SB3 adapter; the new observation entries against hand-computed values."""

from __future__ import annotations

import json
import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401  (registers the envs)
from edt_gym.envs import EDTDeorbitEnv, EDTDeorbitEnvV1

DATA = Path(__file__).resolve().parent / "data" / "v0_reference.json"
SYSTEMS = dict(main_mass=(200.0, 1500.0), sub_mass=(0.5, 20.0), tether_length=(300.0, 5000.0),
               tether_linear_density=(5e-4, 3e-3), tether_diameter=(4e-4, 1.5e-3),
               max_current=(0.03, 0.5), initial_altitude=(450e3, 800e3),
               goal_drop=(30e3, 100e3), eccentricity=(0.0, 0.02), inclination_deg=(0.0, 98.0),
               arg_perigee_deg=(0.0, 360.0), f107=(70.0, 250.0), ap=(0.0, 50.0),
               field_model="igrf14", epoch_offset_days=(0.0, 1500.0),
               start_progress=(0.0, 0.9), libration_deg=10.0, libration_rate=0.2)


def test_v0_observations_and_rewards_are_unchanged():
    """Recorded with commit c9cfc81 (before the redesign of the env contract): the same
    observations (float32: 1e-6) and rewards (1e-9 relative: the reward is now the
    difference of the simulator's running integrals) step for step, tumble included."""
    ref = json.loads(DATA.read_text())
    kwargs = {k: tuple(v) if isinstance(v, list) else v for k, v in ref["kwargs"].items()}
    for ep in ref["episodes"]:
        env = EDTDeorbitEnv(**kwargs)
        obs, _ = env.reset(seed=ep["seed"])
        np.testing.assert_allclose(obs, ep["obs"][0], rtol=1e-6, atol=1e-6)
        for k, (r_ref, lib_ref) in enumerate(zip(ep["rewards"], ep["libration"])):
            a = np.array([0.9 * np.sin(0.05 * k + ep["seed"])], dtype=np.float32)
            obs, r, te, tr, info = env.step(a)
            np.testing.assert_allclose(obs, ep["obs"][k + 1], rtol=1e-6, atol=1e-6)
            assert r == pytest.approx(r_ref, rel=1e-9, abs=1e-13)
            assert info["libration"] == pytest.approx(lib_ref, rel=1e-9, abs=1e-13)
        assert [te, tr] == ep["end"]


BAD = [
    ({"main_mass": (0.0, 10.0)}, "main_mass"),
    ({"sub_mass": -1.0}, "sub_mass"),
    ({"tether_length": (5.0, 100.0)}, "tether_length"),
    ({"tether_linear_density": "1e-3"}, "tether_linear_density"),
    ({"tether_diameter": (2e-3, 1e-3)}, "tether_diameter"),
    ({"max_current": (0.0, 0.1)}, "max_current"),
    ({"goal_drop": 0.0}, "goal_drop"),
    ({"eccentricity": 0.3}, "eccentricity"),
    ({"start_progress": 1.0}, "start_progress"),
    ({"inclination_deg": (0.0, 180.0)}, "inclination_deg"),
    ({"initial_altitude": (100e3, 500e3)}, "initial_altitude"),
    # Physics: a 60 km tether from 250 km with a 50 km drop reaches below the 150 km floor.
    ({"initial_altitude": 250e3, "tether_length": 60e3}, "below the floor"),
    ({"epoch_offset_days": (0.0, 400.0)}, "span"),  # IGRF-13 ends 2025-01-01
    ({"log_uniform": ["inclination_deg"]}, "log_uniform"),
    ({"log_uniform": 3}, "log_uniform"),
    ({"high_authority_fraction": 1.5}, "high_authority_fraction"),
    ({"high_authority_fraction": 0.2, "high_authority_min": 0.0}, "high_authority_min"),
    # The paper's fixed system has C_u I_max = 0.88: no redraw can reach 2.
    ({"high_authority_fraction": 0.2, "high_authority_min": 2.0}, "reach"),
    ({"switch_chi_deg": 90.0}, "switch_chi_deg"),
    ({"switch_chi_deg": -5.0}, "switch_chi_deg"),
]


@pytest.mark.parametrize("kwargs,match", BAD, ids=[m for _, m in BAD])
def test_v1_arguments_are_validated(kwargs, match):
    with pytest.raises(ValueError, match=match):
        EDTDeorbitEnvV1(**kwargs)


def _first(env_or_vec, seed):
    out = env_or_vec.reset(seed=seed)
    return out[0] if isinstance(out, tuple) else out


def test_v1_draws_are_reproducible_and_reach_every_front_end():
    """Same seed, same system (masses, tether, I_max, orbit, epoch, solar activity) through
    gym.make, the native vector env and the SB3 adapter; another seed, another system."""
    single = gym.make("EDTDeorbit-v1", **SYSTEMS)
    obs_a = _first(single, 7)
    sim = single.unwrapped.simulator
    drawn = (sim.systems[0], sim.orbits[0], sim.environments[0], sim.goal_altitudes[0])
    assert drawn[0].main_mass != 600.0 and drawn[2].field_model == "igrf14"
    assert 450e3 - 100e3 <= drawn[3] <= 800e3 - 30e3
    again = gym.make("EDTDeorbit-v1", **SYSTEMS)
    np.testing.assert_array_equal(_first(again, 7), obs_a)
    assert again.unwrapped.simulator.systems[0] == drawn[0]
    other = gym.make("EDTDeorbit-v1", **SYSTEMS)
    assert not np.allclose(_first(other, 8), obs_a)
    vec = gym.make_vec("EDTDeorbit-v1", num_envs=2, **SYSTEMS)
    vobs, _ = vec.reset(seed=7)
    np.testing.assert_allclose(vobs[0], obs_a, rtol=1e-6)
    assert vobs.shape == (2, 21) and vec.unwrapped.simulator.systems[0] == drawn[0]
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    sb3 = EDTDeorbitSB3VecEnv(2, version=1, **SYSTEMS)
    sb3.seed(7)
    np.testing.assert_allclose(sb3.reset()[0], obs_a, rtol=1e-6)
    obs, rewards, dones, infos = sb3.step(np.full((2, 1), 0.5, dtype=np.float32))
    # The action is a fraction of each episode's own I_max.
    assert infos[0]["current"] == pytest.approx(0.5 * drawn[0].max_current)


def test_v1_observation_entries_for_the_papers_system():
    """With the defaults (the paper's system at 500 km, goal 50 km below, F10.7 = 70):
    C_u I_max = 8e15 (600 - 0.8) 0.1 / (2 m m* mu) = 0.88; I_max / 0.1 A = 1; the deorbit
    authority 1; cos 44 deg; the orbital rate over 500 km's = 1; F10.7/150; e = 0; the
    altitude to go 1 at the start. Entries 0-11 and 13 and the rewards are v0's."""
    v1 = EDTDeorbitEnvV1()
    v0 = EDTDeorbitEnv()
    o1, _ = v1.reset(seed=0)
    o0, _ = v0.reset(seed=0)
    m = 601.8
    mstar = (600.5 * 1.3) / m - 1.0 / 6
    assert o1[14] == pytest.approx(8e15 * 599.2 * 0.1 / (2 * m * mstar * 3.986004418e14),
                                   rel=1e-6)
    assert o1[14] == pytest.approx(0.88, abs=0.01)
    np.testing.assert_allclose(o1[15:], [1.0, 1.0, math.cos(math.radians(44.0)), 1.0,
                                         70.0 / 150.0, 0.0], rtol=1e-6, atol=1e-6)
    assert o1[12] == pytest.approx(1.0, rel=1e-6) and o0[12] == pytest.approx(0.5, rel=1e-6)
    keep = [i for i in range(14) if i != 12]
    for _ in range(30):
        a = np.array([0.4], dtype=np.float32)
        o1, r1, *_ = v1.step(a)
        o0, r0, *_ = v0.step(a)
        np.testing.assert_array_equal(o1[keep], o0[keep])
        assert r1 == r0
    assert o1[12] == pytest.approx((o0[12] * 100e3) / 50e3, rel=1e-6)


def test_a_v1_draw_with_a_fixed_design_is_the_v0_draw():
    """The campaigns draw every start with v1's draw: with the design fixed it consumes the
    generator exactly as v0's does, so v0 envs and campaigns see the same starts."""
    from edt_gym.envs.config_v1 import EnvConfigV1
    from edt_gym.envs.core import EnvConfig, draw_episode

    kwargs = dict(libration_deg=10.0, libration_rate=0.2, arg_latitude_deg=(0.0, 360.0),
                  f107=(70.0, 150.0), epoch_offset_days=(0.0, 100.0))
    d1 = EnvConfigV1(**kwargs).draw(np.random.default_rng(5))
    orbit, lib, env = draw_episode(EnvConfig(**kwargs), np.random.default_rng(5))
    assert (d1.orbit, d1.libration, d1.environment) == (orbit, lib, env)
    assert d1.goal_altitude == 450e3 and d1.drop == 50e3


def test_log_uniform_draws_are_uniform_in_the_logarithm_and_change_nothing_else():
    """log_uniform: the named range drawn as exp(U(log lo, log hi)), from the same single
    generator draw as the uniform one (so the other entries of the draw are unchanged);
    over 4000 draws the median sub-satellite mass is the geometric mean of (0.5, 20) kg,
    3.16 kg, to 10 %, where the uniform draw's is 10.25 kg; reproducible through gym.make,
    the native vector env and the SB3 adapter."""
    from edt_gym.envs.config_v1 import EnvConfigV1

    plain = EnvConfigV1(**SYSTEMS)
    logged = EnvConfigV1(**SYSTEMS, log_uniform=["sub_mass", "max_current"])
    a = plain.draw(np.random.default_rng(3))
    b = logged.draw(np.random.default_rng(3))
    u = np.random.default_rng(3).uniform(size=2)  # main_mass's draw, then sub_mass's
    assert b.system.sub_mass == pytest.approx(math.exp(math.log(0.5) + u[1] * math.log(40.0)),
                                              rel=1e-12)
    assert a.system.sub_mass == pytest.approx(0.5 + u[1] * 19.5, rel=1e-12)
    assert (b.system.main_mass, b.system.tether_length) == \
        (a.system.main_mass, a.system.tether_length)
    assert b.orbit == a.orbit and b.environment == a.environment
    rng = np.random.default_rng(0)
    masses = [logged.draw(rng).system.sub_mass for _ in range(4000)]
    assert np.median(masses) == pytest.approx(math.sqrt(0.5 * 20.0), rel=0.1)
    kwargs = dict(SYSTEMS, log_uniform=["sub_mass"])
    single = gym.make("EDTDeorbit-v1", **kwargs)
    obs = _first(single, 11)
    drawn = single.unwrapped.simulator.systems[0]
    # reset(seed=11) seeds np_random as default_rng(11) does.
    assert drawn == EnvConfigV1(**kwargs).draw(np.random.default_rng(11)).system
    np.testing.assert_array_equal(_first(gym.make("EDTDeorbit-v1", **kwargs), 11), obs)
    vec = gym.make_vec("EDTDeorbit-v1", num_envs=2, **kwargs)
    vobs, _ = vec.reset(seed=11)
    np.testing.assert_allclose(vobs[0], obs, rtol=1e-6)
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    sb3 = EDTDeorbitSB3VecEnv(2, version=1, **kwargs)
    sb3.seed(11)
    np.testing.assert_allclose(sb3.reset()[0], obs, rtol=1e-6)


def test_high_authority_draws_reach_the_fraction_asked_and_nothing_else_changes():
    """high_authority_fraction f: over 4000 draws, the share of systems with C_u I_max >= 2
    is f plus the ranges' own share (measured with f = 0 on the same ranges) times 1 - f,
    to 3 standard errors; f = 0 consumes no extra generator draw (the same systems as a
    configuration without the option); the draws are reproducible and pass through
    gym.make."""
    from edt_gym.envs.config_v1 import EnvConfigV1
    from edt_gym.observation import control_authority

    kwargs = dict(SYSTEMS, log_uniform=["sub_mass", "max_current"])
    plain = EnvConfigV1(**kwargs)
    assert EnvConfigV1(**kwargs, high_authority_fraction=0.0).draw(
        np.random.default_rng(5)) == plain.draw(np.random.default_rng(5))

    def share(config, n=4000):
        rng = np.random.default_rng(1)
        return np.mean([control_authority(config.draw(rng).system) >= 2.0 for _ in range(n)])

    base = share(plain)
    assert 0.005 < base < 0.2  # the ranges do reach it, rarely
    f = 0.3
    mixed = EnvConfigV1(**kwargs, high_authority_fraction=f, high_authority_min=2.0)
    expected = f + (1.0 - f) * base
    assert abs(share(mixed) - expected) < 3.0 * math.sqrt(expected * (1 - expected) / 4000)
    kwargs.update(high_authority_fraction=f, high_authority_min=2.0)
    env = gym.make("EDTDeorbit-v1", **kwargs)
    obs = _first(env, 4)
    assert env.unwrapped.simulator.systems[0] == \
        EnvConfigV1(**kwargs).draw(np.random.default_rng(4)).system
    np.testing.assert_array_equal(_first(gym.make("EDTDeorbit-v1", **kwargs), 4), obs)
    # A floor inside the bound but practically out of reach is refused, not looped on.
    import edt_gym.envs.config_v1 as config_v1

    near = EnvConfigV1(**dict(kwargs, high_authority_fraction=1.0, high_authority_min=50.0,
                              sub_mass=(0.011, 20.0)))
    old, config_v1.MAX_HIGH_AUTHORITY_TRIES = config_v1.MAX_HIGH_AUTHORITY_TRIES, 50
    try:
        with pytest.raises(ValueError, match="no system of the ranges reached it"):
            near.draw(np.random.default_rng(0))
    finally:
        config_v1.MAX_HIGH_AUTHORITY_TRIES = old


def _jacobi_energy(env) -> float:
    """h = H / n^2 + 2 of the env's first system, H the Jacobi integral of test_analytic,
    recomputed from the simulator's state (not from the reward kernel)."""
    from edt_gym.core import layout as L

    sim = env.unwrapped.simulator
    s = sim.states[0]
    th, ph, thd, phd, w = s[6], s[7], s[8], s[9], sim.readout()[0, L.O_OMEGA_ORBIT]
    jacobi = (0.5 * (thd**2 * math.cos(ph) ** 2 + phd**2) - 0.5 * w**2 * math.cos(ph) ** 2
              - 1.5 * w**2 * math.cos(ph) ** 2 * math.cos(th) ** 2)
    return jacobi / w**2 + 2.0


def test_libration_energy_shaping_is_the_jacobi_integrals_change():
    """libration_energy_weight w: each step's term is -w (h' - h), h = H / n^2 + 2 with H the
    Jacobi integral of test_analytic (recomputed here from the simulator's state, not from
    the kernel): the terms sum to -w (h_end - h_start) (1e-9), they are part of the
    reward (the reward less the other terms, 1e-12), and h is 1.5 sin^2 of a pitch held
    at rest and 2 sin^2 of a roll (1e-12). With w = 0 the reward has no such term."""
    from edt_gym.envs.reward import libration_energy

    assert libration_energy(0.3, 0.0, 0.0, 0.0, 1.1e-3) == pytest.approx(1.5 * math.sin(0.3) ** 2,
                                                                           rel=1e-12)
    assert libration_energy(0.0, 0.2, 0.0, 0.0, 1.1e-3) == pytest.approx(2.0 * math.sin(0.2) ** 2,
                                                                           rel=1e-12)

    weight = 7.0
    env = gym.make("EDTDeorbit-v1", libration_deg=20.0, libration_rate=0.2,
                   libration_energy_weight=weight)
    env.reset(seed=4)
    h0 = _jacobi_energy(env)
    total = 0.0
    for k in range(300):
        _, r, te, tr, info = env.step(np.array([0.8 * math.sin(0.03 * k)], dtype=np.float32))
        total += info["libration_energy"]
        others = info["libration"] + info["deorbit_work"] + info["tumble_penalty"]
        assert r - others == pytest.approx(info["libration_energy"], abs=1e-12)
    assert total == pytest.approx(-weight * (_jacobi_energy(env) - h0), rel=1e-9)
    assert abs(total) > 1e-3  # the current did change the libration's energy
    plain = gym.make("EDTDeorbit-v1", libration_deg=20.0, libration_rate=0.2)
    plain.reset(seed=4)
    _, r, *_, info = plain.step(np.array([0.5], dtype=np.float32))
    assert info["libration_energy"] == 0.0
    with pytest.raises(ValueError, match="libration_energy_weight"):
        EDTDeorbitEnvV1(libration_energy_weight=-1.0)


def test_libration_energy_threshold_leaves_the_energy_below_it_free():
    """libration_energy_threshold_deg A: the term is -w times the change of
    max(0, h - 1.5 sin^2 A), h recomputed from the simulator's state (1e-9): zero on every
    step while h stays below the floor, and the same as the plain shaping's, less the
    floor, once h is above it. A threshold outside 0-89 deg is refused by name."""
    weight = 5.0
    for threshold, libration in ((40.0, 10.0), (10.0, 25.0)):
        env = gym.make("EDTDeorbit-v1", libration_deg=libration, libration_rate=0.1,
                       libration_energy_weight=weight,
                       libration_energy_threshold_deg=threshold)
        env.reset(seed=3)
        floor = 1.5 * math.sin(math.radians(threshold)) ** 2
        h_start = _jacobi_energy(env)
        terms, h_max = [], h_start
        for k in range(30):  # 30 min: the 10 deg libration stays below 25 deg
            *_, info = env.step(np.array([0.9 * math.sin(0.05 * k)], dtype=np.float32))
            terms.append(info["libration_energy"])
            h_max = max(h_max, _jacobi_energy(env))
        expected = -weight * (max(0.0, _jacobi_energy(env) - floor) - max(0.0, h_start - floor))
        assert sum(terms) == pytest.approx(expected, rel=1e-9, abs=1e-12)
        if threshold == 40.0:
            assert h_max < floor and all(t == 0.0 for t in terms)
        else:
            assert h_start > floor and abs(sum(terms)) > 1e-4
    # The same steps with the plain shaping (no threshold) are charged.
    plain = gym.make("EDTDeorbit-v1", libration_deg=10.0, libration_rate=0.1,
                     libration_energy_weight=weight)
    plain.reset(seed=3)
    charged = [plain.step(np.array([0.9 * math.sin(0.05 * k)], dtype=np.float32))[4]
               ["libration_energy"] for k in range(30)]
    assert max(abs(t) for t in charged) > 1e-4
    for bad in (-1.0, 95.0):
        with pytest.raises(ValueError, match="libration_energy_threshold_deg"):
            EDTDeorbitEnvV1(libration_energy_threshold_deg=bad)


def test_the_emf_action_frame_makes_a_positive_action_a_drag():
    """action_frame='emf': the current is a I_max sgn(E_m), E_m the EMF at the start of the
    step (the previous step's info), exactly, through gym.make and the SB3 adapter, over a
    retrograde orbit where E_m changes sign; the default frame is a I_max; a bad frame is
    refused by name. And the function both the envs and the campaigns use."""
    from edt_gym.actions import action_currents

    np.testing.assert_array_equal(
        action_currents(np.array([0.5, 0.5, -1.0]), np.array([0.1, 0.2, 0.1]),
                        np.array([-0.3, 0.0, 0.2]), "emf"), [-0.05, 0.0, -0.1])
    np.testing.assert_array_equal(
        action_currents(np.array([0.5]), np.array([0.2]), np.array([-0.3]), "current"), [0.1])
    with pytest.raises(ValueError, match="action_frame"):
        EDTDeorbitEnvV1(action_frame="voltage")
    kwargs = dict(inclination_deg=97.0, arg_latitude_deg=(0.0, 360.0))
    for frame in ("emf", "current"):
        env = gym.make("EDTDeorbit-v1", action_frame=frame, **kwargs)
        _, info = env.reset(seed=2)
        signs = set()
        for _ in range(120):
            emf = info["emf"]
            _, _, _, _, info = env.step(np.array([0.7], dtype=np.float32))
            expected = 0.07 * (np.sign(emf) if frame == "emf" else 1.0)
            assert info["current"] == pytest.approx(expected, rel=1e-6)  # a is float32
            signs.add(np.sign(emf))
        assert signs == {-1.0, 1.0}  # the EMF did change sign along the orbit
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    sb3 = EDTDeorbitSB3VecEnv(2, version=1, action_frame="emf", **kwargs)
    sb3.seed(2)
    emf = sb3.reset()[:, 7]  # the observation's E_m / 0.5 V/m
    _, _, _, infos = sb3.step(np.full((2, 1), 0.7, dtype=np.float32))
    assert [i["current"] for i in infos] == pytest.approx(list(0.07 * np.sign(emf)), rel=1e-6)


def _flown(scaling, actions, seed, **kwargs):
    """(reward, terminated, truncated, info) of each action from reset(seed), with that
    deorbit_scaling: the same episode scaled and unscaled."""
    env = gym.make("EDTDeorbit-v1", deorbit_scaling=scaling, **kwargs)
    env.reset(seed=seed)
    return [env.step(a)[1:] for a in actions]


def test_dipole_deorbit_scaling_puts_every_inclination_on_one_scale():
    """deorbit_scaling='dipole': (1) the scale is 1 / the RMS, over Earth's rotation, of the
    orbit-normal component of a unit dipole tilted 10 deg, against a direct average over
    the axis' longitude (1e-12); (2) the reward's deorbit term is the unscaled one times
    that scale for the episode's inclination, every other term unchanged (same seed and
    actions; 1e-12); (3) with IGRF-14, the RMS of a vertical tether's E_m over a day at
    5-97 deg spans a factor of about 5, and times the scale about 1.5 (measured 0.17-0.26
    V/m), so the bound is 1.8 against an unscaled spread above 4; (4) a bad choice is
    refused by name, and the option reaches the SB3 adapter."""
    from edt_gym.envs.reward import DIPOLE_TILT_DEG, dipole_deorbit_scale

    tilt = math.radians(DIPOLE_TILT_DEG)
    lon = np.linspace(0.0, 2.0 * math.pi, 4096, endpoint=False)
    axis = np.stack([math.sin(tilt) * np.cos(lon), math.sin(tilt) * np.sin(lon),
                     np.full_like(lon, math.cos(tilt))])
    for inc_deg in (0.0, 30.0, 63.4, 90.0, 97.5):
        i = math.radians(inc_deg)
        normal = np.array([0.0, -math.sin(i), math.cos(i)])
        rms = math.sqrt(np.mean((normal @ axis) ** 2))
        assert dipole_deorbit_scale(i) == pytest.approx(1.0 / rms, rel=1e-12)

    actions = [np.array([0.9 * math.cos(0.07 * k)], dtype=np.float32) for k in range(60)]
    infos = {scaling: _flown(scaling, actions, 4, inclination_deg=75.0, libration_deg=10.0,
                             reward="hinge", hinge_limit_deg=5.0)
             for scaling in ("none", "dipole")}
    scale = dipole_deorbit_scale(math.radians(75.0))
    for (r0, *_, i0), (r1, *_, i1) in zip(infos["none"], infos["dipole"]):
        assert i1["deorbit_work"] == pytest.approx(scale * i0["deorbit_work"], rel=1e-12)
        assert i1["libration_hinge"] == i0["libration_hinge"]
        assert r1 - r0 == pytest.approx((scale - 1.0) * i0["deorbit_work"], rel=1e-9)
    assert sum(i["deorbit_work"] for *_, i in infos["none"]) > 0.0

    raw, scaled = [], []
    for inc_deg in (5.0, 45.0, 85.0, 97.0):
        env = gym.make("EDTDeorbit-v1", inclination_deg=inc_deg, field_model="igrf14",
                       arg_latitude_deg=(0.0, 360.0), greenwich_angle_deg=(0.0, 360.0))
        emf = []
        for seed in range(2):
            env.reset(seed=seed)
            emf += [env.step(np.array([0.0], dtype=np.float32))[4]["emf"] for _ in range(1440)]
        rms = math.sqrt(np.mean(np.square(emf)))
        raw.append(rms)
        scaled.append(rms * dipole_deorbit_scale(math.radians(inc_deg)))
    assert max(raw) / min(raw) > 4.0 and max(scaled) / min(scaled) < 1.8, (raw, scaled)

    with pytest.raises(ValueError, match="deorbit_scaling"):
        EDTDeorbitEnvV1(deorbit_scaling="cos")
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    sb3 = EDTDeorbitSB3VecEnv(1, version=1, inclination_deg=75.0, libration_deg=10.0,
                              deorbit_scaling="dipole", reward="hinge", hinge_limit_deg=5.0)
    sb3.seed(4)
    sb3.reset()
    _, _, _, sb3_infos = sb3.step(actions[0][None])
    assert sb3_infos[0]["deorbit_work"] == pytest.approx(infos["dipole"][0][-1]["deorbit_work"],
                                                         rel=1e-12)


def test_the_tumble_penalty_can_take_the_deorbit_scale():
    """tumble_penalty_scaled=True: on the step a strong current tumbles a high-authority
    near-polar tether (80 deg, 0.5 kg sub-satellite, 0.5 A), the penalty is
    tumble_penalty times dipole_deorbit_scale(80 deg) (1e-12), the same step and state as
    without it (-tumble_penalty); it needs a deorbit scale, and must be a bool."""
    from edt_gym.envs.reward import dipole_deorbit_scale

    kwargs = dict(inclination_deg=80.0, sub_mass=0.5, max_current=0.5, libration_deg=30.0,
                  libration_rate=0.3, deorbit_scaling="dipole", tumble_penalty=100.0)
    ends = {}
    for scaled in (False, True):
        env = gym.make("EDTDeorbit-v1", tumble_penalty_scaled=scaled, **kwargs)
        env.reset(seed=1)
        for _ in range(200):
            _, _, terminated, _, info = env.step(np.array([1.0], dtype=np.float32))
            if terminated:
                break
        assert terminated and np.isfinite(info["theta"])
        ends[scaled] = (info["time_days"], info["tumble_penalty"], info["theta"])
    assert ends[False][0] == ends[True][0] and ends[False][2] == ends[True][2]
    assert ends[False][1] == -100.0
    assert ends[True][1] == pytest.approx(-100.0 * dipole_deorbit_scale(math.radians(80.0)),
                                          rel=1e-12)
    with pytest.raises(ValueError, match="tumble_penalty_scaled"):
        EDTDeorbitEnvV1(tumble_penalty_scaled=True)
    with pytest.raises(ValueError, match="tumble_penalty_scaled"):
        EDTDeorbitEnvV1(deorbit_scaling="dipole", tumble_penalty_scaled="yes")


def test_low_authority_dipole_scaling_fades_with_the_lorentz_torque():
    """deorbit_scaling='dipole_low_authority' at 75 deg: the deorbit term over the unscaled
    one (same seed and actions, 1e-12) is the full dipole scale for the paper's system
    (C_u I_max 0.88), halfway to it at C_u I_max 1.5 (I_max chosen for it), and 1 for a
    0.5 kg sub-satellite at 0.5 A (C_u I_max above 2)."""
    from edt_gym.envs.reward import dipole_deorbit_scale
    from edt_gym.observation import control_authority
    from edt_gym.params import TetherSystem

    full = dipole_deorbit_scale(math.radians(75.0))
    paper = TetherSystem()
    mid_current = 0.1 * 1.5 / control_authority(paper)
    cases = ((dict(), full), (dict(max_current=mid_current), 1.0 + 0.5 * (full - 1.0)),
             (dict(sub_mass=0.5, max_current=0.5), 1.0))
    for system, expected in cases:
        authority = control_authority(TetherSystem(**system))
        actions = [np.array([0.8], dtype=np.float32)] * 5
        terms = {scaling: [info["deorbit_work"] for *_, info in
                           _flown(scaling, actions, 5, inclination_deg=75.0, **system)]
                 for scaling in ("none", "dipole_low_authority")}
        assert terms["none"][-1] > 0.0
        for raw, scaled in zip(terms["none"], terms["dipole_low_authority"]):
            assert scaled == pytest.approx(expected * raw, rel=1e-12), (authority, expected)
    assert control_authority(paper) < 1.0 and control_authority(
        TetherSystem(sub_mass=0.5, max_current=0.5)) > 2.0


def test_the_energy_shaping_can_be_kept_to_high_authority_systems():
    """libration_energy_high_authority=True: each step's libration-energy term over the
    plain shaping's (same seed and actions, 1e-12) is 0 for the paper's system (C_u I_max
    0.88), one half at C_u I_max 1.5 (I_max chosen for it) and 1 for a 0.5 kg
    sub-satellite at 0.5 A (above 2), with every other term unchanged; the option needs a
    weight, must be a bool, and reaches the SB3 adapter."""
    from edt_gym.observation import control_authority
    from edt_gym.params import TetherSystem

    paper = TetherSystem()
    mid_current = 0.1 * 1.5 / control_authority(paper)
    actions = [np.array([0.9 * math.sin(0.05 * k)], dtype=np.float32) for k in range(30)]
    kwargs = dict(libration_deg=20.0, libration_rate=0.2, libration_energy_weight=5.0)
    for system, share in ((dict(), 0.0), (dict(max_current=mid_current), 0.5),
                          (dict(sub_mass=0.5, max_current=0.5), 1.0)):
        infos = {}
        for faded in (False, True):
            env = gym.make("EDTDeorbit-v1", libration_energy_high_authority=faded,
                           **kwargs, **system)
            env.reset(seed=3)
            infos[faded] = []
            for a in actions:  # the high-authority tether may tumble within the 30 min
                _, _, terminated, truncated, info = env.step(a)
                infos[faded].append(info)
                if terminated or truncated:
                    break
        assert len(infos[False]) == len(infos[True]) >= 5
        assert max(abs(i["libration_energy"]) for i in infos[False]) > 1e-4
        for plain, faded in zip(infos[False], infos[True]):
            assert faded["libration_energy"] == pytest.approx(
                share * plain["libration_energy"], rel=1e-12, abs=1e-15), system
            assert faded["deorbit_work"] == plain["deorbit_work"]
            assert faded["libration"] == plain["libration"]
    with pytest.raises(ValueError, match="libration_energy_high_authority"):
        EDTDeorbitEnvV1(libration_energy_high_authority=True)
    with pytest.raises(ValueError, match="libration_energy_high_authority"):
        EDTDeorbitEnvV1(libration_energy_weight=1.0, libration_energy_high_authority=1)
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    sb3 = EDTDeorbitSB3VecEnv(1, version=1, libration_energy_high_authority=True,
                              max_current=mid_current, **kwargs)
    sb3.seed(3)
    sb3.reset()
    _, _, _, sb3_infos = sb3.step(actions[0][None])
    direct = gym.make("EDTDeorbit-v1", libration_energy_high_authority=True,
                      max_current=mid_current, **kwargs)
    direct.reset(seed=3)
    expected = direct.step(actions[0])[4]["libration_energy"]
    assert expected != 0.0
    assert sb3_infos[0]["libration_energy"] == pytest.approx(expected, rel=1e-12)


def test_a_pickled_v1_env_keeps_its_episodes_deorbit_scale():
    """A clone (pickle round trip: EzPickle rebuilds the env, whose constructor draws with
    a generator of its own, then the snapshot restores the episode) continues with the
    episode's own deorbit scale, tumble penalty and energy weight: rewards equal float for
    float over 20 steps of an episode drawn over 0-98 deg."""
    import pickle

    env = gym.make("EDTDeorbit-v1", inclination_deg=(0.0, 98.0), libration_deg=10.0,
                   deorbit_scaling="dipole", tumble_penalty_scaled=True,
                   libration_energy_weight=3.0, libration_energy_high_authority=True,
                   max_current=(0.1, 0.3)).unwrapped
    env.reset(seed=7)
    clone = pickle.loads(pickle.dumps(env))
    np.testing.assert_array_equal(clone._batch.deorbit_scales, env._batch.deorbit_scales)
    np.testing.assert_array_equal(clone._batch.tumble_penalties, env._batch.tumble_penalties)
    np.testing.assert_array_equal(clone._batch.energy_weights, env._batch.energy_weights)
    assert env._batch.deorbit_scales[0] != 1.0
    assert 0.0 < env._batch.energy_weights[0] < 3.0
    for k in range(20):
        a = np.array([0.8 * math.cos(0.3 * k)], dtype=np.float32)
        assert env.step(a)[1] == clone.step(a)[1]
