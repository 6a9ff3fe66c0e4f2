"""EDTDeorbit-v0: both checkers, seeding, pickling, reward terms, episode end, the
vector env against single envs, and the direct strategies through the env."""

import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401  (registers the env)
from baselines.direct import strategy_1, strategy_2
from edt_gym.envs import EDTDeorbitEnv, EDTDeorbitVectorEnv

RANDOM = dict(libration_deg=10.0, libration_rate=0.2, arg_latitude_deg=(0.0, 360.0),
              greenwich_angle_deg=(0.0, 360.0), inclination_deg=(40.0, 70.0),
              epoch_offset_days=(0.0, 100.0), f107=(70.0, 150.0), ap=(3.0, 15.0))

# Warnings we accept from the checkers, by name: Gymnasium warns that the observation
# bounds are not infinite-free only for Box spaces without bounds (not ours), so none so
# far; SB3's checker suggests normalising unbounded spaces (ours are bounded).
ALLOWED_WARNINGS: tuple = ()


def _checked(fn):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fn()
    bad = [w for w in caught if not any(a in str(w.message) for a in ALLOWED_WARNINGS)]
    assert not bad, [str(w.message) for w in bad]


def test_gymnasium_and_sb3_checkers():
    from gymnasium.utils.env_checker import check_env

    _checked(lambda: check_env(gym.make("EDTDeorbit-v0", **RANDOM).unwrapped))
    _checked(lambda: check_env(gym.make("EDTDeorbit-v0", render_mode="rgb_array").unwrapped))
    sb3 = pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_checker import check_env as sb3_check_env
    from stable_baselines3.common.vec_env.util import obs_space_info  # noqa: F401

    _checked(lambda: sb3_check_env(EDTDeorbitEnv(**RANDOM), warn=True))
    assert sb3


def test_registration_and_make_vec():
    env = gym.make("edt_gym:EDTDeorbit-v0")
    assert isinstance(env.unwrapped, EDTDeorbitEnv)
    venv = gym.make_vec("EDTDeorbit-v0", num_envs=3)
    assert isinstance(venv.unwrapped, EDTDeorbitVectorEnv)
    obs, info = venv.reset(seed=0)
    assert obs.shape == (3, 14) and info["semi_major_axis"].shape == (3,)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP


def _rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, r, te, tr, _ = env.step(a)
        out.append(np.append(obs, r))
        if te or tr:
            break
    return out


def test_same_seed_same_episode_different_seed_different():
    actions = [np.array([x], dtype=np.float32) for x in np.sin(np.arange(30) * 0.3)]
    a = _rollout(EDTDeorbitEnv(**RANDOM), 7, actions)
    b = _rollout(EDTDeorbitEnv(**RANDOM), 7, actions)
    c = _rollout(EDTDeorbitEnv(**RANDOM), 8, actions)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert not np.allclose(a[0], c[0])


def test_pickle_round_trip_continues_identically():
    env = EDTDeorbitEnv(**RANDOM)
    env.reset(seed=3)
    for _ in range(5):
        env.step(np.array([0.3], dtype=np.float32))
    clone = pickle.loads(pickle.dumps(env))
    for _ in range(5):
        o1, r1, *_ = env.step(np.array([-0.2], dtype=np.float32))
        o2, r2, *_ = clone.step(np.array([-0.2], dtype=np.float32))
        np.testing.assert_array_equal(o1, o2)
        assert r1 == r2
    assert clone.reset(seed=4)[0].shape == (14,)


def test_reward_is_sum_of_terms_and_terms_have_their_meaning():
    """reward = libration + deorbit_work + tumble_penalty; the libration term is <= 0 and
    the deorbit term has the sign of I (E_m,start + E_m,end) (trapezoid rule), positive
    for a current with the sign of E_m."""
    env = EDTDeorbitEnv()
    obs, info = env.reset(seed=0)
    for _ in range(200):
        emf_start = info["emf"]
        action = np.array([0.5 * np.sign(obs[7])], dtype=np.float32)
        obs, reward, te, tr, info = env.step(action)
        assert reward == pytest.approx(info["libration"] + info["deorbit_work"]
                                       + info["tumble_penalty"], abs=1e-15)
        assert info["libration"] <= 0.0
        assert np.sign(info["deorbit_work"]) == np.sign(info["current"]
                                                        * (emf_start + info["emf"]))
        if te or tr:
            break


def test_truncation_tumble_and_goal():
    env = EDTDeorbitEnv(max_episode_steps=5)
    env.reset(seed=0)
    flags = [env.step(np.array([0.0], dtype=np.float32))[2:4] for _ in range(5)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.array([0.0], dtype=np.float32))
    # A constant full current with no switch tumbles within hours (MODEL.md section 10).
    env = EDTDeorbitEnv(max_episode_steps=2000)
    env.reset(seed=0)
    for _ in range(2000):
        _, reward, te, tr, info = env.step(np.array([1.0], dtype=np.float32))
        if te or tr:
            break
    assert te and not tr and info["tumble_penalty"] == -100.0
    assert max(abs(info["theta"]), abs(info["phi"])) > np.radians(85.0)
    # Starting 2 km above the goal, J2's short-period swing of the osculating a (+-4.6 km)
    # reaches it within a quarter orbit.
    env = EDTDeorbitEnv(initial_altitude=452e3)
    env.reset(seed=0)
    n_steps = 0
    while n_steps < 100:
        _, _, te, tr, info = env.step(np.array([0.0], dtype=np.float32))
        n_steps += 1
        if te:
            break
    assert te and info["semi_major_axis"] <= 6378137.0 + 450e3 and n_steps < 30


def test_vector_env_equals_single_envs():
    """N vector envs (one batch) give the same observations, rewards and infos as N single
    envs with seeds seed + i, through an episode end and the next-step autoreset. (The
    vector env builds its info arrays apart from the single env's dicts, for speed; this
    keeps the two in step.)"""
    n, seed = 3, 11
    kwargs = dict(RANDOM, max_episode_steps=8)
    venv = EDTDeorbitVectorEnv(num_envs=n, **kwargs)
    singles = [EDTDeorbitEnv(**kwargs) for _ in range(n)]
    vobs, _ = venv.reset(seed=seed)
    sobs = [s.reset(seed=seed + i)[0] for i, s in enumerate(singles)]
    np.testing.assert_allclose(vobs, np.array(sobs), rtol=1e-6, atol=1e-6)
    rng = np.random.default_rng(0)
    pending = [False] * n
    resets = 0
    for _ in range(20):
        actions = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        vobs, vrew, vte, vtr, vinfo = venv.step(actions)
        for i, s in enumerate(singles):
            if pending[i]:
                o, info = s.reset()
                r, te, tr = 0.0, False, False
                resets += 1
            else:
                o, r, te, tr, info = s.step(actions[i])
            assert set(info) == {k for k in vinfo if not k.startswith("_")}
            for key, value in info.items():
                assert vinfo[key][i] == pytest.approx(value, rel=1e-9, abs=1e-15), key
            pending[i] = te or tr
            np.testing.assert_allclose(vobs[i], o, rtol=1e-6, atol=1e-6)
            assert vrew[i] == pytest.approx(r, rel=1e-9, abs=1e-15)
            assert (vte[i], vtr[i]) == (te, tr)
    assert resets == 2 * n  # truncated at steps 8 and 17, reset at 9 and 18


@pytest.mark.parametrize("strategy", [strategy_1(15), strategy_2(18)],
                         ids=["strategy1", "strategy2"])
def test_direct_strategy_through_env_matches_simulator(strategy):
    """Strategies 1 and 2 acting on the env's observation give the same trajectory over
    six hours as the compiled loop on the simulator."""
    from edt_gym import Simulator

    sim = Simulator()
    ref = sim.run_deorbit(strategy, max_days=0.25, record_interval=60.0, progress=False)
    env = EDTDeorbitEnv()
    obs, _ = env.reset(seed=0)
    currents = []
    for _ in range(360):
        action, _ = strategy.predict(obs)
        obs, _, te, tr, info = env.step(action)
        currents.append(info["current"])
    np.testing.assert_allclose(currents, ref.history[0]["current"], rtol=1e-6, atol=0)
    np.testing.assert_allclose(env.simulator.states[0], sim.states[0], rtol=1e-6, atol=1e-9)


def test_observation_kernel_matches_numpy_observe():
    from edt_gym.observation import observe

    env = EDTDeorbitEnv(**RANDOM)
    obs, _ = env.reset(seed=5)
    for _ in range(10):
        obs, *_ = env.step(np.array([0.4], dtype=np.float32))
    np.testing.assert_allclose(obs, observe(env.simulator, 0.1)[0], rtol=1e-6, atol=1e-7)


def test_bad_input():
    with pytest.raises(ValueError, match="max_current"):
        EDTDeorbitEnv(max_current=-1.0)
    with pytest.raises(ValueError, match="inclination_deg"):
        EDTDeorbitEnv(inclination_deg=(50.0, 200.0))
    with pytest.raises(ValueError, match="unknown argument"):
        EDTDeorbitEnv(gravity=9.8)
    with pytest.raises(ValueError, match="render_mode"):
        EDTDeorbitEnv(render_mode="human3d")
    env = EDTDeorbitEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"wind": 3})
    with pytest.raises(ValueError, match="libration_deg"):
        env.reset(options={"libration_deg": -5.0})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="outside"):
        env.step(np.array([1.5], dtype=np.float32))
    with pytest.raises(ValueError, match="outside"):
        env.step(np.array([np.nan], dtype=np.float32))
    with pytest.raises(ValueError, match="action"):
        env.step(np.array([0.1, 0.2], dtype=np.float32))
    venv = EDTDeorbitVectorEnv(num_envs=2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"action\[1\]"):
        venv.step(np.array([[0.0], [2.0]], dtype=np.float32))


def test_render_rgb_array():
    env = EDTDeorbitEnv(render_mode="rgb_array", libration_deg=20.0)
    env.reset(seed=1)
    for _ in range(30):
        env.step(np.array([0.0], dtype=np.float32))
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 5  # something was drawn


def test_sb3_vec_env_adapter():
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    venv = EDTDeorbitSB3VecEnv(num_envs=2, max_episode_steps=3, **RANDOM)
    venv.seed(5)
    obs = venv.reset()
    single = EDTDeorbitEnv(max_episode_steps=3, **RANDOM)
    np.testing.assert_allclose(obs[1], single.reset(seed=6)[0], rtol=1e-6, atol=1e-7)
    for _ in range(3):
        obs, rewards, dones, infos = venv.step(np.zeros((2, 1), dtype=np.float32))
    assert dones.all() and all(i["TimeLimit.truncated"] for i in infos)
    assert infos[0]["terminal_observation"].shape == (14,)
    assert rewards.dtype == np.float32


def test_full_deorbit_truncates_at_the_field_span():
    """A full-deorbit episode from 2024-12-30 (IGRF-13 ends 2025-01-01) is truncated after
    the 2 days = 2880 steps left, instead of failing; a batch whose systems have different
    epochs checks each system's own span."""
    env = EDTDeorbitEnv(full_deorbit=True, epoch_offset_days=364.0)
    env.reset(seed=0)
    n, te, tr = 0, False, False
    while not (te or tr):
        _, _, te, tr, _ = env.step(np.array([0.0], dtype=np.float32))
        n += 1
    assert tr and not te and n == 2880
    from edt_gym import Environment, Simulator

    sim = Simulator(environment=[Environment(), Environment(epoch="2024-12-31T23:00:00")])
    sim.step([0.0, 0.0], active=[True, False])
    for _ in range(100):
        sim.step([0.0, 0.0], active=[True, False])  # system 1 does not move: no error
    with pytest.raises(ValueError, match="system 1"):
        for _ in range(61):
            sim.step([0.0, 0.0])
