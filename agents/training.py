"""Build and train an SB3 agent on EDTDeorbit-v0, writing a run folder that can be
replayed and that a killed run resumes from.

A run folder holds:

- ``config.json``: everything the run used (algorithm, hyperparameter file and variant,
  the resolved zoo entry and edt-gym's settings, seed, versions, git commit);
- ``model.zip`` and ``vecnormalize.pkl``: the final agent and its normalisation
  statistics (``best_model.zip`` / ``best_vecnormalize.pkl``: the best evaluation);
- ``evaluations.json``: the periodic evaluations;
- ``tb/``: the TensorBoard logs (``edt/`` and ``eval/`` scalars besides SB3's own);
- ``checkpoints/``: the last complete checkpoint (SB3's files and ``state.json``);
- ``summary.json``: steps, wall time and throughput of the finished run.
"""

from __future__ import annotations

import json
import logging
import platform
import shutil
import time
from pathlib import Path

import numpy as np

from agents.callbacks import (
    BEST_FILES,
    EDTCheckpointCallback,
    EDTEvalCallback,
    EDTScalarsCallback,
    checkpoint_files,
)
from agents.config import (
    algo_kwargs,
    check_algo,
    load_hyperparams,
    normalize_kwargs,
    observation_indices,
)
from agents.envs import make_training_env
from edt_gym import ENV_ID
from edt_gym.envs.versions import env_version, make_config
from edt_gym.io import provenance, read_json, write_json

log = logging.getLogger(__name__)

FRESH_HINT = "delete the run folder or train with --fresh to start over"


def algo_class(algo: str):
    """The SB3 class of 'ppo' or 'sac'."""
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[check_algo(algo)]


def build_config(algo: str, hyperparams_file=None, variant: str | None = None,
                 n_timesteps=None, n_envs=None, seed=0, env_kwargs=None,
                 overrides=None, env_id: str = ENV_ID) -> dict:
    """The run configuration: the zoo entry of env_id (with the variant) and the command
    line's choices on top."""
    check_algo(algo)
    version = env_version(env_id)
    hp, project = load_hyperparams(algo, hyperparams_file, variant, env_id)
    for key, value in (overrides or {}).items():
        (project if key in project else hp)[key] = value
    if n_timesteps is not None:
        hp["n_timesteps"] = int(n_timesteps)
    if n_envs is not None:
        hp["n_envs"] = int(n_envs)
    hp["env_kwargs"] = dict(hp.get("env_kwargs") or {}, **(env_kwargs or {}))
    make_config(version, hp["env_kwargs"])  # validates the env arguments now
    observation_indices(hp)
    import stable_baselines3
    import torch

    return {"algo": algo, "env_id": env_id, "seed": int(seed),
            "hyperparams_file": str(hyperparams_file) if hyperparams_file else
            f"agents/hyperparams/{algo}.yml", "variant": variant, "hyperparams": hp,
            "project": project, "provenance": provenance(),
            "versions": {"python": platform.python_version(),
                         "stable_baselines3": stable_baselines3.__version__,
                         "torch": torch.__version__, "numpy": np.__version__}}


def make_env(config: dict, seed: int | None, n_envs: int | None = None,
             max_episode_steps: int | None = None):
    """The run's VecNormalize'd vector env (n_envs and horizon: the training's unless
    given)."""
    hp = config["hyperparams"]
    return make_training_env(n_envs or hp["n_envs"], hp["env_kwargs"], seed,
                             observation_indices(hp), normalize_kwargs(hp),
                             max_episode_steps or config["project"]["episode_steps"],
                             env_version(config.get("env_id", ENV_ID)))


def make_model(config: dict, env, tensorboard_log=None):
    """A fresh SB3 model for the run configuration on env."""
    hp = config["hyperparams"]
    return algo_class(config["algo"])(hp.get("policy", "MlpPolicy"), env,
                                      tensorboard_log=tensorboard_log, seed=config["seed"],
                                      verbose=0, **algo_kwargs(hp))


def _comparable(config):
    c = json.loads(json.dumps(config))
    c["hyperparams"].pop("n_timesteps", None)
    for key in ("versions", "hyperparams_file", "provenance"):
        c.pop(key, None)
    return c


def _load_checkpoint(run_dir: Path, algo: str, env, tb):
    """(model, VecNormalize, state) from the last complete checkpoint, or raise naming
    the file that is missing or corrupt."""
    from stable_baselines3.common.vec_env import VecNormalize

    ckpt = run_dir / "checkpoints"
    state = read_json(ckpt / "state.json", "checkpoint state")
    try:
        steps = int(state["num_timesteps"])
        names = state["files"]
    except (KeyError, TypeError, ValueError):
        raise ValueError(f"checkpoint state {ckpt / 'state.json'} lacks num_timesteps/files; "
                         f"{FRESH_HINT}") from None
    files = checkpoint_files(ckpt, steps)
    for key in ("model", "vecnormalize"):
        if key not in names or not files[key].exists():
            raise ValueError(f"checkpoint file {files[key]} is missing; {FRESH_HINT}")
    if hasattr(env, "venv"):
        try:
            env = VecNormalize.load(str(files["vecnormalize"]), env.venv)
        except Exception as exc:  # noqa: BLE001 - a corrupt pickle raises many types
            raise ValueError(f"checkpoint file {files['vecnormalize']} cannot be read "
                             f"({type(exc).__name__}: {exc}); {FRESH_HINT}") from None
        env.training = True
    try:
        model = algo_class(algo).load(files["model"], env=env, tensorboard_log=tb,
                                      device="cpu")
    except Exception as exc:  # noqa: BLE001 - a corrupt zip raises many types
        raise ValueError(f"checkpoint file {files['model']} cannot be read "
                         f"({type(exc).__name__}: {exc}); {FRESH_HINT}") from None
    if "replay_buffer" in names and hasattr(model, "load_replay_buffer"):
        if not files["replay_buffer"].exists():
            raise ValueError(f"checkpoint file {files['replay_buffer']} is missing; "
                             f"{FRESH_HINT}")
        model.load_replay_buffer(files["replay_buffer"])
    return model, env, state


def _roll_back(run_dir: Path, steps: int):
    """Evaluations and best model back to the checkpoint at ``steps``: what came after it
    belongs to the part of the run that is replayed."""
    path = run_dir / "evaluations.json"
    if path.exists():
        history = read_json(path, "evaluations")
        write_json(path, [h for h in history if h["timesteps"] <= steps])
    for name in BEST_FILES:
        saved = run_dir / "checkpoints" / name
        if saved.exists():
            shutil.copyfile(saved, run_dir / name)
        else:
            (run_dir / name).unlink(missing_ok=True)


def _clear(run_dir: Path):
    shutil.rmtree(run_dir / "checkpoints", ignore_errors=True)
    for name in ("evaluations.json", "summary.json", "model.zip", "vecnormalize.pkl",
                 *BEST_FILES):
        (run_dir / name).unlink(missing_ok=True)


def train(config: dict, run_dir, progress_bar: bool = False, resume: bool = True,
          report=None) -> dict:
    """Train (or resume) the run in run_dir; returns the summary. resume=False starts over
    (the folder's earlier checkpoints, evaluations and models are removed). report: called
    with each evaluation's entry (a sweep's trial reports it to Ray Tune)."""
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    hp, project = config["hyperparams"], config["project"]
    total = int(hp["n_timesteps"])
    config_path = run_dir / "config.json"
    if config_path.exists():
        old = read_json(config_path, "run configuration")
        if _comparable(old) != _comparable(config):
            raise ValueError(f"{run_dir} holds a run with another configuration; use a new "
                             "output folder (or delete this one)")
    summary_path = run_dir / "summary.json"
    if resume and summary_path.exists() and (run_dir / "model.zip").exists():
        summary = read_json(summary_path, "run summary")
        if summary["num_timesteps"] >= total:
            # A finished run (e.g. a shipped one without its checkpoints): never retrain.
            log.info("%s: already trained (summary.json); use a new folder to train again",
                     run_dir)
            return summary
    if not resume:
        _clear(run_dir)
    write_json(config_path, config)
    tb = str(run_dir / "tb")
    algo = config["algo"]
    has_state = resume and (run_dir / "checkpoints" / "state.json").exists()
    state = read_json(run_dir / "checkpoints" / "state.json", "checkpoint state") \
        if has_state else None
    done_steps = int(state["num_timesteps"]) if state else 0
    # On resume the episodes' generators restart from another seed, so the run does not
    # replay the episodes it has already seen.
    env = make_env(config, config["seed"] + done_steps)
    if state:
        model, env, state = _load_checkpoint(run_dir, algo, env, tb)
        _roll_back(run_dir, done_steps)
        log.info("%s: resuming from the checkpoint at %d steps", run_dir, model.num_timesteps)
    else:
        model = make_model(config, env, tensorboard_log=tb)
    # The evaluation's on-fraction threshold scale: the (largest) I_max.
    max_current = float(np.max(make_config(env_version(config.get("env_id", ENV_ID)),
                                           hp["env_kwargs"]).max_current))
    eval_env = make_env(config, None, project["eval_envs"], project["eval_episode_steps"])
    if hasattr(eval_env, "training"):
        eval_env.training, eval_env.norm_reward = False, False
    checkpoint = EDTCheckpointCallback(run_dir, project["checkpoint_freq"], hp["n_envs"],
                                       state["wall_seconds"] if state else 0.0)
    evaluation = EDTEvalCallback(eval_env, run_dir, hp["n_envs"], project["eval_freq"],
                                 max_current=max_current, report=report)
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
    vn = model.get_vec_normalize_env()
    if vn is not None:
        vn.save(str(run_dir / "vecnormalize.pkl"))
    if not (run_dir / "best_model.zip").exists():
        shutil.copyfile(run_dir / "model.zip", run_dir / "best_model.zip")
        if vn is not None:
            shutil.copyfile(run_dir / "vecnormalize.pkl", run_dir / "best_vecnormalize.pkl")
    summary = {"algo": algo, "variant": config.get("variant"),
               "num_timesteps": int(model.num_timesteps),
               "wall_seconds_total": checkpoint.wall(), "wall_seconds_this_session": wall,
               "steps_per_second_this_session": (model.num_timesteps - start_steps) / wall,
               "resumed_from": int(start_steps) if state else None,
               "final_evaluation": evaluation.history[-1]}
    write_json(summary_path, summary)
    env.close()
    eval_env.close()
    return summary
