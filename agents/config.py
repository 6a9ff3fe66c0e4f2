"""Hyperparameters in YAML keyed by env id (the rl-baselines3-zoo convention), and the
run configuration that a training writes into its folder."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import yaml

from edt_gym.envs import ENV_ID

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
ALGOS = ("ppo", "sac")

# Keys of a hyperparameter entry that are not arguments of the SB3 algorithm.
RUN_KEYS = ("n_envs", "n_timesteps", "policy", "normalize", "env_kwargs", "obs_indices",
            "reward", "eval_freq", "eval_envs", "eval_episode_steps", "checkpoint_freq")
DEFAULTS = {
    "n_envs": 8, "n_timesteps": 100_000, "policy": "MlpPolicy",
    "normalize": {"norm_obs": True, "norm_reward": True, "clip_obs": 10.0},
    "env_kwargs": {}, "obs_indices": None, "reward": {"kind": "paper"},
    "eval_freq": 100_000, "eval_envs": 4, "eval_episode_steps": 1440,
    "checkpoint_freq": 100_000,
}
ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")


def default_hyperparams_file(algo: str) -> Path:
    check_algo(algo)
    return HYPERPARAMS_DIR / f"{algo}.yml"


def check_algo(algo: str) -> str:
    if algo not in ALGOS:
        raise ValueError(f"algo = {algo!r}; valid: {', '.join(ALGOS)}")
    return algo


def load_hyperparams(algo: str, path: str | Path | None = None, env_id: str = ENV_ID) -> dict:
    """The entry for env_id of a zoo-style YAML file (default agents/hyperparams/ALGO.yml),
    with the run keys' defaults filled in."""
    check_algo(algo)
    path = Path(path) if path is not None else default_hyperparams_file(algo)
    with open(path) as f:
        table = yaml.safe_load(f) or {}
    if env_id not in table:
        raise KeyError(f"{path} has no entry for {env_id!r} (keys: {sorted(table)})")
    hp = copy.deepcopy(DEFAULTS)
    hp.update(copy.deepcopy(table[env_id]))
    hp["n_timesteps"] = int(float(hp["n_timesteps"]))
    return hp


def split_hyperparams(hp: dict) -> tuple[dict, dict]:
    """(run settings, keyword arguments of the SB3 algorithm)."""
    run = {k: hp[k] for k in RUN_KEYS if k in hp}
    algo_kwargs = {k: v for k, v in hp.items() if k not in RUN_KEYS}
    return run, algo_kwargs


def resolve_policy_kwargs(policy_kwargs: dict | None) -> dict:
    """YAML's policy_kwargs with activation_fn given by name turned into the torch class."""
    import torch.nn as nn

    kw = dict(policy_kwargs or {})
    act = kw.get("activation_fn")
    if isinstance(act, str):
        names = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU}
        if act not in names:
            raise ValueError(f"activation_fn = {act!r}; valid: {', '.join(ACTIVATIONS)}")
        kw["activation_fn"] = names[act]
    return kw


def parse_kwargs(pairs) -> dict:
    """['key=value', ...] with each value read as YAML (numbers, lists, true/false)."""
    out = {}
    for pair in pairs or ():
        if "=" not in pair:
            raise ValueError(f"{pair!r} is not key=value")
        key, value = pair.split("=", 1)
        out[key.strip()] = yaml.safe_load(value)
    return out


def write_json(path: Path, data) -> None:
    """Write JSON atomically (a run killed mid-write leaves the previous file)."""
    path = Path(path)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, default=_json_default)
    tmp.replace(path)


def _json_default(x):
    import numpy as np

    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, tuple):
        return list(x)
    raise TypeError(f"not JSON serialisable: {type(x).__name__}")
