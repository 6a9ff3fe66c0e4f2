"""Agents: short PPO/SAC trainings end to end, TensorBoard scalars, the evaluation harness on
a baseline and a saved agent, and resuming a killed training."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")
pytest.importorskip("torch")

from agents.config import load_hyperparams, parse_kwargs  # noqa: E402
from agents.policy import TrainedAgent  # noqa: E402
from agents.training import build_config, train  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHORT_ENV = {"max_episode_steps": 300}
TINY = {
    "ppo": {"n_envs": 2, "n_steps": 128, "batch_size": 128, "n_epochs": 2,
            "eval_freq": 512, "eval_envs": 2, "eval_episode_steps": 60,
            "checkpoint_freq": 512},
    "sac": {"n_envs": 2, "learning_starts": 200, "buffer_size": 5000, "batch_size": 64,
            "eval_freq": 400, "eval_envs": 2, "eval_episode_steps": 60,
            "checkpoint_freq": 400},
}
STEPS = {"ppo": 1024, "sac": 800}


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """One tiny PPO and one tiny SAC run folder."""
    import torch

    torch.set_num_threads(1)
    runs = {}
    for algo in ("ppo", "sac"):
        out = tmp_path_factory.mktemp(algo)
        config = build_config(algo, n_timesteps=STEPS[algo], seed=1, env_kwargs=SHORT_ENV,
                              overrides=TINY[algo])
        summary = train(config, out, verbose=0)
        runs[algo] = (out, summary)
    return runs


def test_hyperparams_are_keyed_by_env_id():
    for algo in ("ppo", "sac"):
        hp = load_hyperparams(algo)
        assert hp["n_timesteps"] > 0 and hp["normalize"]["norm_obs"]
        assert hp["reward"]["kind"] == "paper"
    with pytest.raises(KeyError):
        load_hyperparams("ppo", env_id="CartPole-v1")
    assert parse_kwargs(["inclination_deg=[40, 70]", "f107=100"]) == \
        {"inclination_deg": [40, 70], "f107": 100}


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_short_training_saves_loads_and_predicts(trained, algo):
    out, summary = trained[algo]
    assert summary["num_timesteps"] >= STEPS[algo]
    for name in ("config.json", "model.zip", "vecnormalize.pkl", "evaluations.json",
                 "summary.json", "best_model.zip", "checkpoints/state.json"):
        assert (out / name).exists(), name
    config = json.loads((out / "config.json").read_text())
    assert config["algo"] == algo and config["hyperparams"]["env_kwargs"]["max_episode_steps"] \
        == 300
    evals = json.loads((out / "evaluations.json").read_text())
    assert evals and evals[-1]["episodes"] == 2
    agent = TrainedAgent.load(out)
    slow = TrainedAgent.load(out, fast=False)
    assert agent._layers is not None
    from edt_gym.envs.deorbit import EDTDeorbitEnv

    env = EDTDeorbitEnv(libration_deg=10, libration_rate=0.2)
    obs, _ = env.reset(seed=3)
    for _ in range(20):
        action, _ = agent.predict(obs)
        ref, _ = slow.predict(obs)
        assert action.shape == (1,) and np.all(np.abs(action) <= 1)
        np.testing.assert_allclose(action, ref, atol=1e-5)
        obs, *_ = env.step(action)
    batch, _ = agent.predict(np.stack([obs, obs]))
    assert batch.shape == (2, 1)


def test_tensorboard_event_files_hold_custom_scalars(trained):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    for algo in ("ppo", "sac"):
        out, _ = trained[algo]
        files = list((out / "tb").rglob("events.out.tfevents.*"))
        assert files, algo
        tags = set()
        for f in files:
            acc = EventAccumulator(str(f))
            acc.Reload()
            tags |= set(acc.Tags()["scalars"])
        for tag in ("edt/libration_term", "edt/deorbit_work_term", "edt/tumble_penalty_term",
                    "edt/J", "edt/max_libration_deg", "edt/deorbit_rate_km_per_day",
                    "eval/mean_return_paper"):
            assert tag in tags, (algo, tag, sorted(tags))


def test_evaluate_script_on_a_baseline_and_a_saved_agent(trained, tmp_path, capsys):
    sys.path.insert(0, str(ROOT / "scripts"))
    import evaluate

    out, _ = trained["ppo"]
    # 462 km: the osculating a starts at its orbit maximum, ~5 km above the mean: a deorbit
    # of a few km (about 10 days), through the same full-deorbit harness.
    evaluate.main([str(out), "strategy2:25", "--inclinations", "44", "--workers", "1",
                   "--env-kwargs", "initial_altitude=462000", "--out", str(tmp_path)])
    text = capsys.readouterr().out
    assert "strategy 2 (chi=25 deg, literal)" in text and "PPO" in text
    data = json.loads((tmp_path / "evaluation.json").read_text())
    assert len(data["results"]) == 2
    s2 = next(r for r in data["results"] if r["spec"] == "strategy2:25")["metrics"]
    assert not s2["tumbled"] and 1 < s2["days_osculating"] < 40
    assert s2["days_mean"] >= s2["days_osculating"] and s2["J"] == pytest.approx(
        s2["J_libration"] + s2["J_deorbit"])
    assert (tmp_path / "comparison_44deg.png").exists()


def test_killed_training_resumes_from_its_checkpoint(tmp_path):
    out = tmp_path / "run"
    args = [sys.executable, str(ROOT / "scripts" / "train.py"), "--algo", "ppo", "--seed", "2",
            "--n-envs", "2", "--out", str(out), "--no-progress", "--env-kwargs",
            "max_episode_steps=200", "--set", "n_steps=128", "batch_size=128", "n_epochs=1",
            "eval_freq=100000", "checkpoint_freq=256"]
    env = dict(os.environ, EDT_TORCH_THREADS="1")
    proc = subprocess.Popen(args + ["--timesteps", "1000000"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    state = out / "checkpoints" / "state.json"
    deadline = time.time() + 60
    try:
        while not state.exists():
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.time() < deadline, "no checkpoint within 60 s"
            time.sleep(0.2)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    done = json.loads(state.read_text())["num_timesteps"]
    assert 256 <= done < 1_000_000 and not (out / "model.zip").exists()
    target = done + 512
    res = subprocess.run(args + ["--timesteps", str(target)], env=env, capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert f"resuming from the checkpoint at {done} steps" in res.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["resumed_from"] == done and summary["num_timesteps"] >= target
    # The TensorBoard log continues in the same run folder.
    assert len([p for p in (out / "tb").iterdir() if p.is_dir()]) == 1


def test_ppo_throughput_reports_steps_and_env_share():
    from agents.throughput import ppo_throughput

    r = ppo_throughput(2.0, n_envs=4)
    assert r["steps"] > 0 and r["env_steps_per_s"] > 0 and 0 < r["env_time_share"] < 1


def test_hinge_reward_replaces_the_libration_term_by_a_hinge():
    import math

    from agents.envs import D_NU, make_vec_env

    env = make_vec_env(2, {"max_episode_steps": 50, "libration_deg": 60.0}, 0, None,
                       {"kind": "hinge", "limit_deg": 30.0, "weight": 5.0})
    env.reset()
    for _ in range(3):
        _, rewards, _, infos = env.step(np.ones((2, 1), dtype=np.float32))
    for r, info in zip(rewards, infos):
        lim = math.radians(30.0)
        hinge = -5.0 * D_NU * (max(0.0, abs(info["theta"]) - lim) ** 2
                               + max(0.0, abs(info["phi"]) - lim) ** 2)
        assert r == pytest.approx(info["deorbit_work"] + info["tumble_penalty"] + hinge,
                                  rel=1e-5, abs=1e-7)
    with pytest.raises(ValueError):
        make_vec_env(1, {}, 0, None, {"kind": "hinge", "limit": 3})
