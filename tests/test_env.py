"""EDTDeorbit-v0: both checkers, seeding, pickling, reward terms, episode end, the
vector env against single envs, and the direct strategies through the env."""

import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest

import edt_gym  # noqa: F401  (registers the env)
from baselines.direct import strategy_1, strategy_2
from edt_gym.core import layout as L
from edt_gym.envs import EDTDeorbitEnv, EDTDeorbitVectorEnv

RANDOM = dict(libration_deg=10.0, libration_rate=0.2, arg_latitude_deg=(0.0, 360.0),
              greenwich_angle_deg=(0.0, 360.0), inclination_deg=(40.0, 70.0),
              epoch_offset_days=(0.0, 100.0), f107=(70.0, 150.0), ap=(3.0, 15.0))

# Warnings we accept, by name: Gymnasium's make warns that EDTDeorbit-v0 "is out of date"
# since EDTDeorbit-v1 is registered (v1 is the generalist's env; v0 stays the paper's).
ALLOWED_WARNINGS: tuple = ("is out of date. You should consider upgrading to version `v1`",)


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
    _checked(lambda: check_env(gym.make("EDTDeorbit-v0", reward="hinge", goal="mean").unwrapped))
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    _checked(lambda: sb3_check_env(EDTDeorbitEnv(**RANDOM), warn=True))


def test_registration_and_make_vec():
    env = gym.make("edt_gym:EDTDeorbit-v0")
    assert isinstance(env.unwrapped, EDTDeorbitEnv)
    assert env.spec.max_episode_steps == 4320
    assert gym.make("EDTDeorbitFull-v0").spec.max_episode_steps == 365 * 1440
    venv = gym.make_vec("EDTDeorbit-v0", num_envs=3)
    assert isinstance(venv.unwrapped, EDTDeorbitVectorEnv)
    obs, info = venv.reset(seed=0)
    assert obs.shape == (3, 14) and info["semi_major_axis"].shape == (3,)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP

    assert "EDTDeorbit-v0" in edt_gym.__doc__ and "EDTDeorbitEnv" in edt_gym.__doc__


def _episode_length(env, action, limit=10_000):
    env.reset(seed=0)
    for n in range(1, limit + 1):
        out = env.step(action)
        if np.any(out[2]) or np.any(out[3]):
            return n, out
    raise AssertionError("no episode end")


@pytest.mark.parametrize("mode", ["single", "vector", "sync", "async"])
def test_max_episode_steps_reaches_every_front_end(mode):
    """gym.make(..., max_episode_steps=N) truncates after N steps (TimeLimit), and so do
    the native, sync and async vector envs; TimeAwareObservation reads the horizon. N is
    small here; the horizon passed is the argument, not the env's own default."""
    n = 40
    if mode == "single":
        env = gym.make("EDTDeorbit-v0", max_episode_steps=n)
        action = np.zeros(1, dtype=np.float32)
    else:
        env = gym.make_vec("EDTDeorbit-v0", num_envs=2, max_episode_steps=n,
                           vectorization_mode={"vector": "vector_entry_point"}.get(mode, mode))
        action = np.zeros((2, 1), dtype=np.float32)
    length, out = _episode_length(env, action)
    assert length == n and np.all(out[3]) and not np.any(out[2])
    env.close()
    from gymnasium.wrappers import TimeAwareObservation

    timed = TimeAwareObservation(gym.make("EDTDeorbit-v0"))
    assert timed.reset(seed=0)[0].shape == (15,)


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


def test_reward_is_minus_the_integral_of_the_performance_integrand():
    """The env's reward over a 60 s step against minus the integral of
    edt_gym.performance.performance_integrand over nu, by Simpson's rule on 5 s samples of
    the same trajectory (a twin simulator stepped at a 5 s control period with the same
    current held: RK4 at 5 s against the env's 10 s, the states within 1e-6 here).
    Tolerance 2e-3 relative: the env's trapezoid rule over the step is second order, and a
    step is 0.067 rad of the orbit, so its error is about 0.067^2 / 12 = 4e-4 of the
    integrand's curvature; the same rule on the twin's two end samples matches to 1e-6."""
    from edt_gym import Settings, Simulator
    from edt_gym.constants import DIPOLE_MOMENT_PAPER
    from edt_gym.performance import performance_integrand, reference_emf

    env = EDTDeorbitEnv(libration_deg=15.0, libration_rate=0.3)
    env.reset(seed=2)
    sim = env.simulator
    twin = Simulator(libration=sim.librations[0], environment=sim.environments[0],
                     orbit=sim.orbits[0], settings=Settings(step=5.0, control_period=5.0))
    for k in range(5):
        current = 0.1 * (0.8 if k % 2 else -0.6)
        _, reward, *_ = env.step(np.array([current / 0.1], dtype=np.float32))
        f, nu = [], []
        for j in range(13):
            x = twin.readout()[0]
            e0 = reference_emf(x[L.O_RADIUS], x[L.O_VREL], DIPOLE_MOMENT_PAPER)
            f.append(performance_integrand.py_func(x[L.O_THETA], x[L.O_PHI], current, 0.1,
                                                   x[L.O_EMF], e0, 0.4))
            nu.append(x[L.O_OMEGA_ORBIT])
            if j < 12:
                twin.step(current)
        # d nu = omega_O dt: integrate f omega_O over time by Simpson's rule.
        from scipy.integrate import simpson

        g = np.array(f) * np.array(nu)
        integral = simpson(g, dx=5.0)
        assert reward == pytest.approx(-integral, rel=2e-3)
        trapezoid = 0.5 * (nu[0] + nu[-1]) * 60.0 * 0.5 * (f[0] + f[-1])
        assert reward == pytest.approx(-trapezoid, rel=1e-6)
        np.testing.assert_allclose(twin.states, env.simulator.states, rtol=1e-6, atol=1e-7)


def test_hinge_reward_and_goal_options():
    """reward='hinge': the deorbit work plus minus hinge_weight times the integral of the
    libration beyond the limit (zero inside it), computed by the same kernel; the paper's
    libration term stays in info. goal='mean' runs past the osculating goal."""
    paper = EDTDeorbitEnv(libration_deg=30.0)
    hinge = EDTDeorbitEnv(libration_deg=30.0, reward="hinge", hinge_limit_deg=20.0,
                          hinge_weight=5.0)
    loose = EDTDeorbitEnv(libration_deg=30.0, reward="hinge", hinge_limit_deg=80.0)
    for env in (paper, hinge, loose):
        env.reset(seed=3)
    seen_hinge = False
    for _ in range(60):
        a = np.array([0.3], dtype=np.float32)
        _, rp, *_, ip = paper.step(a)
        _, rh, *_, ih = hinge.step(a)
        _, rl, *_, il = loose.step(a)
        assert ip["libration"] == pytest.approx(ih["libration"], rel=1e-12)
        assert rp == pytest.approx(ip["libration"] + ip["deorbit_work"], abs=1e-15)
        assert rh == pytest.approx(ih["libration_hinge"] + ih["deorbit_work"], abs=1e-15)
        assert il["libration_hinge"] == 0.0 and rl == pytest.approx(il["deorbit_work"])
        seen_hinge |= ih["libration_hinge"] < 0.0
    assert seen_hinge
    env = EDTDeorbitEnv(initial_altitude=452e3, goal="mean")
    env.reset(seed=0)
    n = 0
    while n < 3000:
        _, _, te, tr, info = env.step(np.array([0.0], dtype=np.float32))
        n += 1
        if te:
            break
    assert te and info["goal_mean"] == 1.0 and info["goal_osculating"] == 1.0 and n > 30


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
    env = gym.make("EDTDeorbit-v0", max_episode_steps=5)
    env.reset(seed=0)
    flags = [env.step(np.array([0.0], dtype=np.float32))[2:4] for _ in range(5)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])
    raw = EDTDeorbitEnv()
    raw.reset(seed=0)
    raw.step(np.array([0.0], dtype=np.float32))
    raw._done = True  # as after an episode end
    with pytest.raises(RuntimeError, match="reset"):
        raw.step(np.array([0.0], dtype=np.float32))
    # A constant full current with no switch tumbles within hours (MODEL.md section 10).
    env = EDTDeorbitEnv()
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
    venv = EDTDeorbitVectorEnv(num_envs=n, max_episode_steps=8, **RANDOM)
    singles = [gym.make("EDTDeorbit-v0", max_episode_steps=8, **RANDOM) for _ in range(n)]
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


def test_vector_env_same_step_autoreset_and_reset_mask():
    """AutoresetMode.SAME_STEP: the step that ends an episode returns the next episode's
    first observation, the last one in info['final_obs'] (as SyncVectorEnv does); the
    next-step env's observation at that step equals final_obs. reset(options=
    {'reset_mask': m}) resets only the masked envs."""
    from gymnasium.vector import AutoresetMode

    same = gym.make_vec("EDTDeorbit-v0", num_envs=2, max_episode_steps=4,
                        autoreset_mode=AutoresetMode.SAME_STEP, **RANDOM)
    nxt = gym.make_vec("EDTDeorbit-v0", num_envs=2, max_episode_steps=4, **RANDOM)
    same.reset(seed=1)
    nxt.reset(seed=1)
    zeros = np.zeros((2, 1), dtype=np.float32)
    for _ in range(3):
        same.step(zeros)
        nxt.step(zeros)
    obs_s, _, _, tr_s, info_s = same.step(zeros)
    obs_n, _, _, tr_n, _ = nxt.step(zeros)
    assert tr_s.all() and tr_n.all() and info_s["_final_obs"].all()
    np.testing.assert_array_equal(info_s["final_obs"][0], obs_n[0])
    np.testing.assert_array_equal(obs_s, nxt.step(zeros)[0])  # next-step: reset obs now
    assert "final_info" in info_s and info_s["final_info"]["_time_days"].all()
    # reset_mask: only env 1 restarts.
    venv = EDTDeorbitVectorEnv(num_envs=2, **RANDOM)
    obs0, _ = venv.reset(seed=4)
    venv.step(zeros)
    moved = venv.step(zeros)[0]
    obs, info = venv.reset(options={"reset_mask": np.array([False, True])})
    np.testing.assert_array_equal(obs[0], moved[0])
    assert info["time_days"][1] == 0.0 and info["time_days"][0] > 0.0
    with pytest.raises(ValueError, match="reset_mask"):
        venv.reset(options={"reset_mask": np.array([False, False])})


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
    np.testing.assert_allclose(obs, observe(env.simulator)[0], rtol=1e-6, atol=1e-7)


def test_bad_input():
    with pytest.raises(ValueError, match="max_current"):
        EDTDeorbitEnv(max_current=-1.0)
    with pytest.raises(ValueError, match="inclination_deg"):
        EDTDeorbitEnv(inclination_deg=(50.0, 200.0))
    with pytest.raises(TypeError, match="gravity"):
        EDTDeorbitEnv(gravity=9.8)
    with pytest.raises(ValueError, match="unknown argument"):
        EDTDeorbitVectorEnv(num_envs=2, gravity=9.8)
    with pytest.raises(ValueError, match="reward"):
        EDTDeorbitEnv(reward="fast")
    with pytest.raises(ValueError, match="goal"):
        EDTDeorbitEnv(goal="apogee")
    # Epoch offsets that would draw starts past IGRF-13's span (2025-01-01) are refused
    # at construction, not at a random reset in the middle of a training.
    with pytest.raises(ValueError, match="epoch_offset_days.*span"):
        EDTDeorbitEnv(epoch_offset_days=(0.0, 400.0))
    with pytest.raises(ValueError, match="epoch"):
        EDTDeorbitEnv(epoch=2024)
    with pytest.raises(ValueError, match="render_mode"):
        EDTDeorbitEnv(render_mode="human3d")
    env = EDTDeorbitEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"wind": 3})
    with pytest.raises(ValueError, match="libration_deg"):
        env.reset(options={"libration_deg": -5.0})
    # A failing reset leaves a vector batch as it was.
    venv = EDTDeorbitVectorEnv(num_envs=2)
    obs_before, _ = venv.reset(seed=0)
    with pytest.raises(ValueError, match="inclination_deg"):
        venv.reset(options={"inclination_deg": 180.0})
    np.testing.assert_array_equal(venv.simulator.states[:, 6:], 0.0)
    np.testing.assert_array_equal(venv.reset(seed=0)[0], obs_before)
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


def test_render_rgb_array_and_human():
    env = EDTDeorbitEnv(render_mode="rgb_array", libration_deg=20.0)
    env.reset(seed=1)
    for _ in range(30):
        env.step(np.array([0.0], dtype=np.float32))
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 5  # something was drawn
    import matplotlib

    matplotlib.use("Agg")  # no display here: the window draws off-screen
    human = EDTDeorbitEnv(render_mode="human")
    human.reset(seed=1)
    human.step(np.array([0.0], dtype=np.float32))
    window = human._window
    assert window is not None and window._image.get_array().shape == frame.shape
    human.close()
    assert human._window is None


def test_sb3_vec_env_adapter():
    pytest.importorskip("stable_baselines3")
    from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv

    venv = EDTDeorbitSB3VecEnv(num_envs=2, max_episode_steps=3, **RANDOM)
    venv.seed(5)
    obs = venv.reset()
    single = EDTDeorbitEnv(**RANDOM)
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
    env = gym.make("EDTDeorbitFull-v0", epoch_offset_days=364.0)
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
