"""Agents: the zoo-format hyperparameter files, short PPO/SAC trainings end to end,
TensorBoard scalars, resuming a killed training (with its evaluations rolled back), clear
errors for broken run folders, and a shipped model on a plain gym.make env."""

from __future__ import annotations

import dataclasses
import json
import math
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

from agents.config import (  # noqa: E402
    algo_kwargs,
    load_hyperparams,
    normalize_kwargs,
    observation_indices,
    parse_kwargs,
)
from agents.policy import TrainedAgent  # noqa: E402
from agents.training import build_config, train  # noqa: E402

pytestmark = pytest.mark.rl

ROOT = Path(__file__).resolve().parents[1]
TINY = {
    "ppo": {"n_envs": 2, "n_steps": 128, "batch_size": 128, "n_epochs": 2,
            "eval_freq": 512, "eval_envs": 2, "eval_episode_steps": 60,
            "checkpoint_freq": 512, "episode_steps": 300},
    "sac": {"n_envs": 2, "learning_starts": 200, "buffer_size": 5000, "batch_size": 64,
            "eval_freq": 400, "eval_envs": 2, "eval_episode_steps": 60,
            "checkpoint_freq": 400, "episode_steps": 300},
}
STEPS = {"ppo": 1024, "sac": 800}


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """One tiny PPO (hinge variant) and one tiny SAC run folder."""
    import torch

    torch.set_num_threads(1)
    runs = {}
    for algo, variant in (("ppo", "hinge45"), ("sac", None)):
        out = tmp_path_factory.mktemp(algo)
        config = build_config(algo, variant=variant, n_timesteps=STEPS[algo], seed=1,
                              overrides=TINY[algo])
        summary = train(config, out)
        runs[algo] = (out, summary)
    return runs


def test_hyperparameter_files_are_zoo_format():
    """Numbers are numbers (PyYAML reads '4.0e6' as a string), policy_kwargs and normalize
    are zoo's strings, the selection is the SelectObservation env wrapper, edt-gym's own
    keys and variants sit where zoo ignores them."""
    import yaml

    for algo in ("ppo", "sac"):
        raw = yaml.safe_load((ROOT / "agents" / "hyperparams" / f"{algo}.yml").read_text())
        entry = raw["EDTDeorbit-v0"]
        assert isinstance(entry["n_timesteps"], float)
        assert isinstance(entry["policy_kwargs"], str) and "nn." in entry["policy_kwargs"]
        assert "eval_freq" not in entry and "variants" in raw["edt-gym"]
        hp, project = load_hyperparams(algo)
        assert hp["n_timesteps"] > 0 and normalize_kwargs(hp)["norm_obs"]
        assert normalize_kwargs(hp)["gamma"] == hp["gamma"]  # zoo's rule
        assert observation_indices(hp) == [i for i in range(14) if i != 12]
        kwargs = algo_kwargs(hp)
        assert "env_kwargs" not in kwargs and callable(kwargs["policy_kwargs"]["activation_fn"])
        assert project["eval_freq"] > 0
    hinge, _ = load_hyperparams("ppo", variant="hinge45")
    assert hinge["env_kwargs"]["reward"] == "hinge" and hinge["env_kwargs"]["f107"] == [70, 150]
    # A variant may set edt-gym's own settings too (the second generalist's 10-day
    # episodes), which go to the project settings, not to the algorithm.
    g2, g2_project = load_hyperparams("ppo", variant="generalist2", env_id="EDTDeorbit-v1")
    assert g2_project["episode_steps"] == 14400 and "episode_steps" not in g2
    assert g2["env_kwargs"]["log_uniform"] and g2["env_kwargs"]["field_model"] == "igrf14"
    assert "episode_steps" not in algo_kwargs(g2)
    with pytest.raises(ValueError, match="variant"):
        load_hyperparams("ppo", variant="nope")
    with pytest.raises(ValueError, match="CartPole"):
        load_hyperparams("ppo", env_id="CartPole-v1")
    assert parse_kwargs(["inclination_deg=[40, 70]", "f107=100"]) == \
        {"inclination_deg": [40, 70], "f107": 100}


def test_every_generalist_variant_makes_a_valid_v1_configuration():
    """Each generalist variant's env_kwargs, as the sweep reads them, pass EDTDeorbit-v1's
    checks (a misspelt or out-of-range argument would otherwise surface only at training),
    and the reward options of generalist10-14 and the energy cap of generalist15 arrive as
    written; generalist19 differs from generalist18 in its hinge alone, generalist20
    from generalist19 in its shaping weight alone, generalist21 from it in its cap near the
    equator alone, generalist22 in its action frame (the tilt hold's residual) alone, and
    generalist23 from generalist22 in its hinge alone."""
    import yaml

    from edt_gym.envs.config_v1 import EnvConfigV1

    raw = yaml.safe_load((ROOT / "agents" / "hyperparams" / "ppo.yml").read_text())
    names = [v for v in raw["edt-gym"]["variants"] if v.startswith("generalist")]
    assert len(names) >= 11
    configs = {}
    for name in names:
        hp, _ = load_hyperparams("ppo", variant=name, env_id="EDTDeorbit-v1")
        configs[name] = EnvConfigV1(**hp["env_kwargs"])
    assert configs["generalist10"].deorbit_scaling == "dipole"
    assert configs["generalist11"].tumble_penalty_scaled
    assert configs["generalist13"].libration_energy_weight == 0.0
    assert configs["generalist14"].libration_energy_high_authority
    assert configs["generalist14"].libration_energy_weight == 3.0
    assert configs["generalist15"].switch_energy_cap_deg == 30.0
    assert configs["generalist15"].switch_chi_deg == configs["generalist12"].switch_chi_deg
    assert configs["generalist16"].switch_energy_cap_high_authority
    assert configs["generalist16"].libration_energy_high_authority
    assert configs["generalist16"].switch_energy_cap_deg == 30.0
    assert configs["generalist17"].switch_energy_cap_low_authority_deg == 45.0
    assert configs["generalist18"].switch_chi_deg == (8.0, 45.0)
    assert configs["generalist18"].switch_energy_cap_low_authority_deg == 60.0
    # generalist19 is generalist18 with the specialists' hinge, and nothing else changed.
    assert configs["generalist19"].hinge_limit_deg == 30.0
    assert configs["generalist18"].hinge_limit_deg == 40.0
    assert dataclasses.replace(configs["generalist19"], hinge_limit_deg=40.0) == \
        configs["generalist18"]
    # generalist20 is generalist19 without the libration-energy shaping, nothing else.
    assert configs["generalist19"].libration_energy_weight == 3.0
    assert configs["generalist20"].libration_energy_weight == 0.0
    assert dataclasses.replace(configs["generalist20"], libration_energy_weight=3.0,
                               libration_energy_high_authority=True) == configs["generalist19"]
    # generalist21 is generalist19 with a wider high-authority cap near the equator alone.
    assert configs["generalist21"].switch_energy_cap_low_inclination_deg == 60.0
    assert dataclasses.replace(configs["generalist21"],
                               switch_energy_cap_low_inclination_deg=0.0) == \
        configs["generalist19"]
    assert configs["generalist22"].action_frame == "tilt"
    assert dataclasses.replace(configs["generalist22"], action_frame="emf") == \
        configs["generalist19"]
    assert configs["generalist23"].hinge_limit_deg == 45.0
    assert dataclasses.replace(configs["generalist23"], hinge_limit_deg=30.0) == \
        configs["generalist22"]
    assert configs["generalist12"].deorbit_scaling == "dipole_low_authority"
    assert configs["generalist9"].deorbit_scaling == "none"


@pytest.mark.parametrize("algo", ["ppo", "sac"])
@pytest.mark.slow
def test_short_training_saves_loads_and_predicts(trained, algo):
    out, summary = trained[algo]
    assert summary["num_timesteps"] >= STEPS[algo]
    for name in ("config.json", "model.zip", "vecnormalize.pkl", "evaluations.json",
                 "summary.json", "best_model.zip", "checkpoints/state.json"):
        assert (out / name).exists(), name
    config = json.loads((out / "config.json").read_text())
    assert config["algo"] == algo and config["provenance"]["edt_gym"]
    assert "git_commit" in config["provenance"]
    evals = json.loads((out / "evaluations.json").read_text())
    assert evals and evals[-1]["episodes"] == 2 and "mean_return_paper" in evals[-1]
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
    with pytest.raises(ValueError, match="shape"):
        agent.predict(obs[:13])
    with pytest.raises(ValueError, match="non-finite"):
        agent.predict(np.full(14, np.nan, dtype=np.float32))


@pytest.mark.slow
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
                    "eval/mean_return_paper", "eval/mean_reward"):
            assert tag in tags, (algo, tag, sorted(tags))


def test_callbacks_are_sb3_subclasses_and_shadow_no_sb3_name():
    import stable_baselines3.common.callbacks as sb3_callbacks

    from agents import callbacks

    assert issubclass(callbacks.EDTEvalCallback, sb3_callbacks.EvalCallback)
    assert issubclass(callbacks.EDTCheckpointCallback, sb3_callbacks.CheckpointCallback)
    ours = {n for n in dir(callbacks) if isinstance(getattr(callbacks, n), type)
            and getattr(callbacks, n).__module__ == callbacks.__name__}
    assert not ours & set(dir(sb3_callbacks))


def _train_args(out, timesteps):
    return ["--algo", "ppo", "--seed", "2", "--n-envs", "2", "--out", str(out),
            "--no-progress", "--timesteps", str(timesteps),
            "--set", "n_steps=128", "batch_size=128", "n_epochs=1", "eval_freq=256",
            "eval_envs=1", "eval_episode_steps=20", "checkpoint_freq=512"]


@pytest.mark.slow
def test_killed_training_resumes_from_its_checkpoint(tmp_path):
    """Killed after its first checkpoint (and possibly after later evaluations), the run
    resumes from the checkpoint: evaluations after it are rolled back with it."""
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "train.py"),
                             *_train_args(out, 1_000_000)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    state = out / "checkpoints" / "state.json"
    deadline = time.time() + 90
    try:
        while not state.exists():
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.time() < deadline, "no checkpoint within 90 s"
            time.sleep(0.2)
        time.sleep(1.0)  # let it run on past the checkpoint
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    done = json.loads(state.read_text())["num_timesteps"]
    assert 512 <= done < 1_000_000 and not (out / "model.zip").exists()
    target = done + 512
    res = subprocess.run([sys.executable, "-m", "edt_gym.cli", "-v", "train",
                          *_train_args(out, target)], capture_output=True, text=True,
                         timeout=180)
    assert res.returncode == 0, res.stderr
    assert f"resuming from the checkpoint at {done} steps" in res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["resumed_from"] == done and summary["num_timesteps"] >= target
    evals = json.loads((out / "evaluations.json").read_text())
    steps = [e["timesteps"] for e in evals]
    assert steps == sorted(set(steps))  # nothing of the killed part left behind
    assert len([p for p in (out / "tb").iterdir() if p.is_dir()]) == 1


@pytest.mark.slow
def test_broken_run_folders_give_clear_errors(trained, tmp_path):
    import shutil

    src, _ = trained["ppo"]
    run = tmp_path / "copy"
    shutil.copytree(src, run)
    (run / "summary.json").unlink()  # not finished: a resume would read the checkpoint
    config = json.loads((run / "config.json").read_text())
    config["hyperparams"]["n_timesteps"] = 10**9
    state = run / "checkpoints" / "state.json"
    state.write_text("{not json")
    with pytest.raises(ValueError, match=r"checkpoint state .*state.json is not valid JSON"):
        train(config, run)
    state.write_text(json.dumps({"num_timesteps": 999, "files": {"model": "x"}}))
    with pytest.raises(ValueError, match=r"model_999_steps.zip is missing.*--fresh"):
        train(config, run)
    (run / "model.zip").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match=r"model file .*model.zip cannot be read"):
        TrainedAgent.load(run)
    (run / "config.json").unlink()
    with pytest.raises(ValueError, match=r"run configuration .*config.json does not exist"):
        TrainedAgent.load(run)


@pytest.mark.slow
def test_shipped_model_on_a_plain_gym_make_env():
    """A shipped v0 agent (13 observations) loads with PPO.load and acts on a plain
    gym.make env through the documented SelectObservation wrapper and its VecNormalize."""
    import gymnasium as gym
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    import edt_gym  # noqa: F401
    from edt_gym.wrappers import SHIPPED_OBSERVATION, SelectObservation

    run = ROOT / "results" / "agents" / "ppo_hinge"
    if not (run / "model.zip").exists():
        pytest.skip("no shipped model in this checkout")
    venv = DummyVecEnv([lambda: SelectObservation(gym.make("EDTDeorbit-v0"),
                                                  SHIPPED_OBSERVATION)])
    venv = VecNormalize.load(str(run / "vecnormalize.pkl"), venv)
    venv.training, venv.norm_reward = False, False
    model = PPO.load(run / "model.zip", device="cpu")
    obs = venv.reset()
    assert obs.shape == (1, 13)
    agent = TrainedAgent.load(run)
    raw = gym.make("EDTDeorbit-v0")
    raw_obs, _ = raw.reset(seed=0)
    venv.seed(0)
    obs = venv.reset()
    for _ in range(5):
        action, _ = model.predict(obs, deterministic=True)
        ref, _ = agent.predict(raw_obs)
        np.testing.assert_allclose(np.clip(action[0], -1, 1), ref, atol=1e-5)
        obs, *_ = venv.step(action)
        raw_obs, *_ = raw.step(np.clip(action[0], -1, 1))


@pytest.mark.slow
def test_ppo_throughput_reports_steps_and_env_share():
    from agents.throughput import ppo_throughput

    r = ppo_throughput(2.0, n_envs=4)
    assert r["steps"] > 0 and r["env_steps_per_s"] > 0 and 0 < r["env_time_share"] < 1


@pytest.mark.slow
def test_rl_zoo3_trains_and_enjoys_with_the_project_files(tmp_path):
    """rl-zoo3's own train and enjoy, with agents/hyperparams/ppo.yml unchanged (a few
    hundred steps, 2 envs). rl_zoo3 is looked up, not imported: importing it replaces
    Gymnasium's TimeLimit process-wide (rl_zoo3.gym_patches), which other tests would see."""
    import importlib.util

    if importlib.util.find_spec("rl_zoo3") is None:
        pytest.skip("rl_zoo3 is not installed")
    logs = tmp_path / "logs"
    common = ["--algo", "ppo", "--env", "EDTDeorbit-v0", "--gym-packages", "edt_gym",
              "-f", str(logs)]
    train_cmd = [sys.executable, "-m", "rl_zoo3.train", *common, "--conf-file",
                 str(ROOT / "agents" / "hyperparams" / "ppo.yml"), "-n", "256",
                 "--eval-freq", "-1", "--hyperparams", "n_envs:2", "n_steps:128",
                 "batch_size:128", "--seed", "0", "--device", "cpu"]
    # SB3_LOGDIR: zoo trains without TensorBoard here, and SB3 would otherwise make its
    # logger's folder in the system's temp directory and leave it there.
    res = subprocess.run(train_cmd, capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, OMP_NUM_THREADS="1",
                                  SB3_LOGDIR=str(tmp_path / "sb3")))
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    assert list(logs.rglob("EDTDeorbit-v0.zip")) and list(logs.rglob("vecnormalize.pkl"))
    enjoy = [sys.executable, "-m", "rl_zoo3.enjoy", *common, "-n", "50", "--no-render",
             "--device", "cpu", "--exp-id", "1", "--deterministic"]
    res = subprocess.run(enjoy, capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]


@pytest.mark.slow
def test_a_generalist_trains_on_v1_and_evaluates_on_a_design(tmp_path):
    """The EDTDeorbit-v1 entry of ppo.yml (21 observations, randomised systems) trains on
    the batched v1 adapter (its generalist4 variant: EMF action frame, shaping, log-uniform
    draws), and the saved agent, which carries its action frame, flies a non-paper design
    in a campaign task (the v1 observation built from the design)."""
    import torch

    from campaigns.execute import run_task
    from campaigns.starts import Case

    torch.set_num_threads(1)
    config = build_config("ppo", variant="generalist4", n_timesteps=512, seed=0,
                          env_id="EDTDeorbit-v1", overrides=dict(TINY["ppo"], eval_freq=10_000))
    summary = train(config, tmp_path / "v1")
    assert summary["num_timesteps"] >= 512
    agent = TrainedAgent.load(tmp_path / "v1")
    assert agent.n_obs == 21 and agent.action_frame == "emf"
    assert TrainedAgent.load(ROOT / "results" / "agents" / "generalist").action_frame == \
        "current"
    case = Case(60.0, system={"main_mass": 300.0, "sub_mass": 5.0, "tether_length": 2000.0,
                              "max_current": 0.2},
                env={"initial_altitude": 600e3, "goal_drop": 40e3, "field_model": "igrf14"})
    rows = run_task({"policy": str(tmp_path / "v1"), "case": case.as_dict(),
                     "distribution": "random", "seed": 0, "indices": [0, 1],
                     "max_days": 0.05})
    assert len(rows) == 2 and all(r["status"] == "ok" for r in rows)
    assert all(math.isfinite(r["J"]) for r in rows)


@pytest.mark.slow
def test_a_two_trial_sweep_on_local_ray_resumes_after_a_kill(tmp_path):
    """edt-gym sweep with two trials (PPO paper and hinge45, a few thousand steps) on the
    embedded Ray: killed once a trial has checkpointed, the same command resumes (finished
    trials kept, the others from their checkpoints) and both run folders are complete; the
    selection rule names one trial per configuration."""
    out = tmp_path / "sweep"
    cmd = [sys.executable, "-m", "edt_gym.cli", "-v", "sweep", "ppo:paper", "ppo:hinge45",
           "--seeds", "0", "--timesteps", "4096", "--out", str(out), "--set", "n_envs=2",
           "n_steps=128", "batch_size=128", "n_epochs=1", "eval_freq=1024", "eval_envs=1",
           "eval_episode_steps=20", "checkpoint_freq=1024", "episode_steps=200"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    states = [out / "runs" / f"ppo-{v}-seed0" / "checkpoints" / "state.json"
              for v in ("paper", "hinge45")]
    deadline = time.time() + 180
    try:
        while not any(s.exists() for s in states):
            assert proc.poll() is None, proc.stderr.read().decode()[-3000:]
            assert time.time() < deadline, "no checkpoint within 180 s"
            time.sleep(0.5)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not all((out / "runs" / f"ppo-{v}-seed0" / "summary.json").exists()
                   for v in ("paper", "hinge45"))
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "resuming the sweep" in res.stderr
    for v in ("paper", "hinge45"):
        summary = json.loads((out / "runs" / f"ppo-{v}-seed0" / "summary.json").read_text())
        assert summary["num_timesteps"] >= 4096
    assert "selected for ppo paper: seed 0" in res.stdout
    assert "tensorboard --logdir" in res.stdout
