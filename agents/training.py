"""Build and train an SB3 agent on EDTDeorbit-v0, writing a run folder that can be
replayed and that a killed run resumes from.

A run folder holds:

- ``config.json``: everything the run used (algorithm, resolved hyperparameters, env
  kwargs, observation selection, reward, seed, steps, versions);
- ``model.zip`` and ``vecnormalize.pkl``: the final agent and its normalisation
  statistics (``best_model.zip`` / ``best_vecnormalize.pkl``: the best evaluation);
- ``evaluations.json``: the periodic evaluations;
- ``tb/``: the TensorBoard logs (``edt/`` and ``eval/`` scalars besides SB3's own);
- ``checkpoints/``: the last checkpoint (model, statistics, replay buffer, state.json);
- ``summary.json``: steps, wall time and throughput of the finished run.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np

from agents.callbacks import (
    CheckpointCallback,
    EDTScalarsCallback,
    PeriodicEvaluation,
)
from agents.config import (
    check_algo,
    load_hyperparams,
    resolve_policy_kwargs,
    split_hyperparams,
    write_json,
)
from agents.envs import check_indices, check_reward, make_training_env
from edt_gym.envs import ENV_ID, EnvConfig


def algo_class(algo: str):
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[check_algo(algo)]


def build_config(algo: str, hyperparams_file=None, n_timesteps=None, n_envs=None, seed=0,
                 env_kwargs=None, overrides=None) -> dict:
    """The run configuration: the YAML entry with the command line's choices on top."""
    hp = load_hyperparams(algo, hyperparams_file)
    hp.update(overrides or {})
    if n_timesteps is not None:
        hp["n_timesteps"] = int(n_timesteps)
    if n_envs is not None:
        hp["n_envs"] = int(n_envs)
    hp["env_kwargs"] = dict(hp.get("env_kwargs") or {}, **(env_kwargs or {}))
    if hp["env_kwargs"].get("full_deorbit"):
        raise ValueError("full_deorbit=True is for evaluation; train on short episodes")
    EnvConfig(**hp["env_kwargs"])  # validates the kwargs
    hp["obs_indices"] = check_indices(hp.get("obs_indices"))
    hp["reward"] = check_reward(hp.get("reward"))
    import stable_baselines3
    import torch

    return {"algo": algo, "env_id": ENV_ID, "seed": int(seed),
            "hyperparams_file": str(hyperparams_file) if hyperparams_file else
            f"agents/hyperparams/{algo}.yml", "hyperparams": hp,
            "versions": {"python": platform.python_version(),
                         "stable_baselines3": stable_baselines3.__version__,
                         "torch": torch.__version__, "numpy": np.__version__}}


def make_model(config: dict, env, tensorboard_log=None):
    """A fresh SB3 model for the run configuration on env (a VecNormalize)."""
    _, kwargs = split_hyperparams(config["hyperparams"])
    kwargs = dict(kwargs)
    kwargs["policy_kwargs"] = resolve_policy_kwargs(kwargs.get("policy_kwargs"))
    cls = algo_class(config["algo"])
    return cls(config["hyperparams"].get("policy", "MlpPolicy"), env,
               tensorboard_log=tensorboard_log, seed=config["seed"], verbose=0, **kwargs)


def _comparable(config):
    c = json.loads(json.dumps(config))
    c["hyperparams"].pop("n_timesteps", None)
    c.pop("versions", None)
    c.pop("hyperparams_file", None)
    return c


def train(config: dict, run_dir, progress_bar: bool = False, verbose: int = 1,
          resume: bool = True) -> dict:
    """Train (or resume) the run in run_dir; returns the summary."""
    from stable_baselines3.common.vec_env import VecNormalize

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    hp = config["hyperparams"]
    total = int(hp["n_timesteps"])
    ckpt = run_dir / "checkpoints"
    state_path = ckpt / "state.json"
    config_path = run_dir / "config.json"
    if config_path.exists():
        old = json.loads(config_path.read_text())
        if _comparable(old) != _comparable(config):
            raise ValueError(f"{run_dir} holds a run with another configuration; use a new "
                             "output folder (or delete this one)")
    write_json(config_path, config)
    tb = str(run_dir / "tb")
    algo = config["algo"]
    state = json.loads(state_path.read_text()) if resume and state_path.exists() else None
    done_steps = state["num_timesteps"] if state else 0
    wall_before = state["wall_seconds"] if state else 0.0
    summary_path = run_dir / "summary.json"
    if resume and summary_path.exists() and (run_dir / "model.zip").exists() and \
            json.loads(summary_path.read_text())["num_timesteps"] >= total:
        # A finished run (e.g. a shipped one without its checkpoints): never retrain over it.
        if verbose:
            print(f"{run_dir}: already trained (summary.json); use a new folder to train again")
        return json.loads(summary_path.read_text())
    if state and done_steps >= total and (run_dir / "model.zip").exists():
        if verbose:
            print(f"{run_dir}: already trained for {done_steps} >= {total} steps")
        return json.loads((run_dir / "summary.json").read_text())
    # On resume the episodes' generators restart from another seed, so the run does not
    # replay the episodes it has already seen.
    env = make_training_env(hp["n_envs"], hp["env_kwargs"], config["seed"] + done_steps,
                            hp["obs_indices"], hp["reward"], hp["normalize"])
    if state:
        env = VecNormalize.load(str(ckpt / "vecnormalize.pkl"), env.venv)
        env.training = True
        _, kwargs = split_hyperparams(hp)
        model = algo_class(algo).load(ckpt / "model.zip", env=env, tensorboard_log=tb,
                                      device="cpu")
        if (ckpt / "replay_buffer.pkl").exists() and hasattr(model, "load_replay_buffer"):
            model.load_replay_buffer(ckpt / "replay_buffer.pkl")
        if verbose:
            print(f"{run_dir}: resuming from the checkpoint at {model.num_timesteps} steps")
    else:
        model = make_model(config, env, tensorboard_log=tb)
    max_current = EnvConfig(**hp["env_kwargs"]).max_current
    checkpoint = CheckpointCallback(run_dir, hp["checkpoint_freq"], wall_before, verbose)
    evaluation = PeriodicEvaluation(run_dir, hp["env_kwargs"], hp["obs_indices"], hp["reward"],
                                    hp["eval_envs"], hp["eval_episode_steps"], hp["eval_freq"],
                                    max_current=max_current, verbose=verbose)
    callbacks = [EDTScalarsCallback(max_current), evaluation, checkpoint]
    start_steps = model.num_timesteps
    t0 = time.perf_counter()
    model.learn(total_timesteps=total - start_steps, callback=callbacks,
                reset_num_timesteps=not state, tb_log_name=algo.upper(),
                progress_bar=progress_bar)
    wall = time.perf_counter() - t0
    if not evaluation.history or evaluation.history[-1]["timesteps"] != model.num_timesteps:
        evaluation.evaluate()
    checkpoint.save()
    model.save(run_dir / "model.zip")
    model.get_vec_normalize_env().save(str(run_dir / "vecnormalize.pkl"))
    if not (run_dir / "best_model.zip").exists():
        model.save(run_dir / "best_model.zip")
        model.get_vec_normalize_env().save(str(run_dir / "best_vecnormalize.pkl"))
    summary = {"algo": algo, "num_timesteps": int(model.num_timesteps),
               "wall_seconds_total": checkpoint.wall(),
               "wall_seconds_this_session": wall,
               "steps_per_second_this_session": (model.num_timesteps - start_steps) / wall,
               "resumed_from": int(start_steps) if state else None,
               "final_evaluation": evaluation.history[-1]}
    write_json(run_dir / "summary.json", summary)
    env.close()
    return summary
