"""Hyperparameters in rl-baselines3-zoo's exact format (YAML keyed by env id; zoo reads
the same files), plus edt-gym's own section, and the run configuration a training writes
into its folder.

A file (``agents/hyperparams/ALGO.yml``) holds:

- ``EDTDeorbit-v0``: zoo's entry. zoo's own keys (``n_envs``, ``n_timesteps``, ``policy``,
  ``normalize``, ``env_kwargs``, ``env_wrapper``) and the algorithm's arguments;
  ``policy_kwargs`` and ``normalize`` as zoo's strings
  (``"dict(..., activation_fn=nn.Tanh)"``),
  evaluated here the way zoo evaluates them; the observation selection as the
  ``edt_gym.wrappers.SelectObservation`` env wrapper; the reward as env arguments.
- ``edt-gym``: what zoo ignores: ``eval_freq``, ``eval_envs``, ``eval_episode_steps``,
  ``checkpoint_freq``, ``episode_steps`` and ``variants`` (name -> keys that override the
  entry, written with YAML anchors rather than copied files).
"""

from __future__ import annotations

import copy
from pathlib import Path

import yaml

from edt_gym import ENV_ID

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
ALGOS = ("ppo", "sac")
PROJECT_SECTION = "edt-gym"
PROJECT_DEFAULTS = {"eval_freq": 100_000, "eval_envs": 8, "eval_episode_steps": 1440,
                    "checkpoint_freq": 100_000, "episode_steps": 4320}
"""edt-gym's own settings: evaluation and checkpoint frequencies [env steps], evaluation
episodes and their length, and the training episodes' length (4320, EDTDeorbit-v0's
registered horizon, as zoo trains)."""
ZOO_KEYS = ("n_envs", "n_timesteps", "policy", "normalize", "env_kwargs", "env_wrapper")
"""The keys of zoo's entry that are zoo's own (the rest go to the algorithm)."""
UNSUPPORTED_ZOO_KEYS = ("vec_env_wrapper", "frame_stack", "callback", "monitor_kwargs")
SELECT_WRAPPER = "edt_gym.wrappers.SelectObservation"


def check_algo(algo: str) -> str:
    """algo if it is one of ALGOS, else ValueError."""
    if algo not in ALGOS:
        raise ValueError(f"algo = {algo!r}; valid: {', '.join(ALGOS)}")
    return algo


def default_hyperparams_file(algo: str) -> Path:
    """agents/hyperparams/ALGO.yml."""
    return HYPERPARAMS_DIR / f"{check_algo(algo)}.yml"


def load_hyperparams(algo: str, path=None, variant: str | None = None,
                     env_id: str = ENV_ID) -> tuple[dict, dict]:
    """(zoo's entry for env_id with the variant's overrides, edt-gym's own settings) from
    a zoo-format file (default ``agents/hyperparams/ALGO.yml``)."""
    path = Path(path) if path is not None else default_hyperparams_file(algo)
    try:
        with open(path) as f:
            table = yaml.safe_load(f) or {}
    except FileNotFoundError:
        raise ValueError(f"hyperparameter file {path} does not exist") from None
    except yaml.YAMLError as exc:
        raise ValueError(f"hyperparameter file {path} is not valid YAML: {exc}") from None
    if env_id not in table:
        raise ValueError(f"{path} has no entry for {env_id!r} (keys: {sorted(table)})")
    hp = copy.deepcopy(table[env_id])
    project = dict(PROJECT_DEFAULTS)
    own = copy.deepcopy(table.get(PROJECT_SECTION) or {})
    variants = own.pop("variants", {}) or {}
    unknown = set(own) - set(PROJECT_DEFAULTS)
    if unknown:
        raise ValueError(f"{path}: unknown key(s) {sorted(unknown)} in {PROJECT_SECTION!r}; "
                         f"valid: {sorted(PROJECT_DEFAULTS)} and 'variants'")
    project.update(own)
    if variant is not None:
        if variant not in variants:
            raise ValueError(f"variant = {variant!r} is not in {path} (variants: "
                             f"{sorted(variants)})")
        # A variant's keys override zoo's entry, except edt-gym's own settings (such as
        # episode_steps), which override those.
        for key, value in copy.deepcopy(variants[variant] or {}).items():
            (project if key in PROJECT_DEFAULTS else hp)[key] = value
    bad = set(hp) & set(UNSUPPORTED_ZOO_KEYS)
    if bad:
        raise ValueError(f"{path}: {sorted(bad)} are zoo keys the batched trainer does not "
                         "support; train with rl_zoo3 instead")
    if "n_timesteps" not in hp:
        raise ValueError(f"{path}: the {env_id!r} entry needs n_timesteps")
    hp["n_timesteps"] = int(float(hp["n_timesteps"]))
    return hp, project


def _zoo_eval(text: str, what: str):
    """Evaluate one of zoo's Python-expression strings (``dict(...)`` with ``nn``), as zoo
    does."""
    import torch.nn as nn

    try:
        return eval(text, {"__builtins__": {}}, {"dict": dict, "nn": nn})  # noqa: S307
    except Exception as exc:  # noqa: BLE001 - any error in the expression is the user's
        raise ValueError(f"{what} = {text!r} is not a zoo expression such as "
                         f"\"dict(net_arch=[64, 64], activation_fn=nn.Tanh)\": {exc}") from None


def normalize_kwargs(hp: dict) -> dict | None:
    """VecNormalize's arguments from zoo's ``normalize`` (bool, dict or string), with
    gamma the algorithm's as in zoo; None when not normalising."""
    value = hp.get("normalize", False)
    if isinstance(value, str):
        value = _zoo_eval(value, "normalize")
    if value is False or value is None:
        return None
    kwargs = {} if value is True else dict(value)
    if "gamma" in hp:
        kwargs["gamma"] = hp["gamma"]
    return kwargs


def policy_kwargs(hp: dict) -> dict:
    """The policy's keyword arguments from zoo's ``policy_kwargs`` (dict or string)."""
    value = hp.get("policy_kwargs") or {}
    if isinstance(value, str):
        value = _zoo_eval(value, "policy_kwargs")
    return dict(value)


def observation_indices(hp: dict) -> list[int] | None:
    """The indices of the SelectObservation env wrapper, or None for the whole
    observation; any other wrapper raises (the batched trainer applies only this one)."""
    wrappers = hp.get("env_wrapper")
    if not wrappers:
        return None
    entries = wrappers if isinstance(wrappers, list) else [wrappers]
    indices = None
    for entry in entries:
        name, kwargs = (entry, {}) if isinstance(entry, str) else next(iter(entry.items()))
        if name != SELECT_WRAPPER:
            raise ValueError(f"env_wrapper {name!r}: the batched trainer applies only "
                             f"{SELECT_WRAPPER}; train with rl_zoo3 for others")
        indices = list((kwargs or {}).get("indices", []))
    return indices


def algo_kwargs(hp: dict) -> dict:
    """The algorithm's keyword arguments: every key that is not zoo's own, with zoo's
    strings evaluated and learning-rate schedules ("lin_3e-4") as functions."""
    kwargs = {k: v for k, v in hp.items() if k not in ZOO_KEYS}
    if "policy_kwargs" in kwargs:
        kwargs["policy_kwargs"] = policy_kwargs(hp)
    for key in ("learning_rate", "clip_range"):
        value = kwargs.get(key)
        if isinstance(value, str):
            kind, _, start = value.partition("_")
            if kind != "lin":
                raise ValueError(f"{key} = {value!r}; valid: a number or 'lin_<start>'")
            start = float(start)
            kwargs[key] = lambda progress, start=start: progress * start
    if isinstance(kwargs.get("train_freq"), list):
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    return kwargs


def parse_kwargs(pairs) -> dict:
    """['key=value', ...] with each value read as YAML (numbers, lists, true/false)."""
    out = {}
    for pair in pairs or ():
        if "=" not in pair:
            raise ValueError(f"{pair!r} is not key=value")
        key, value = pair.split("=", 1)
        out[key.strip()] = yaml.safe_load(value)
    return out
