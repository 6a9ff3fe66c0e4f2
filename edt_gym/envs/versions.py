"""The env versions: each one's configuration class and observation bounds, for the
batched front-ends (the native vector env and the SB3 adapter)."""

from __future__ import annotations

from dataclasses import fields

from edt_gym.envs.config_v1 import EnvConfigV1
from edt_gym.envs.core import EnvConfig
from edt_gym.observation import HIGH, HIGH_V1, LOW, LOW_V1

VERSIONS = {0: (EnvConfig, LOW, HIGH), 1: (EnvConfigV1, LOW_V1, HIGH_V1)}


def version_parts(version: int):
    """(config class, observation low, high) of an env version."""
    if version not in VERSIONS:
        raise ValueError(f"version = {version!r}; valid: {sorted(VERSIONS)}")
    return VERSIONS[version]


def make_config(version: int, kwargs: dict):
    """The version's configuration from env arguments (unknown ones refused)."""
    config_class = version_parts(version)[0]
    names = {f.name for f in fields(config_class)}
    unknown = set(kwargs) - names
    if unknown:
        raise ValueError(f"unknown argument(s) {sorted(unknown)}; valid: {sorted(names)} "
                         f"(EDTDeorbit-v{version}'s arguments)")
    return config_class(**kwargs)


ENV_VERSIONS = {"EDTDeorbit-v0": 0, "EDTDeorbitFull-v0": 0, "EDTDeorbit-v1": 1,
                "EDTDeorbitFull-v1": 1}


def env_version(env_id: str) -> int:
    """The version (0 or 1) of a registered EDTDeorbit id."""
    if env_id not in ENV_VERSIONS:
        raise ValueError(f"env id {env_id!r}; valid: {sorted(ENV_VERSIONS)}")
    return ENV_VERSIONS[env_id]


def env_observation_size(env_id: str, env_kwargs: dict | None = None) -> int:
    """The observation's length of a registered EDTDeorbit id with those arguments (v1's
    ``observe_switch_chi`` appends one entry)."""
    low = version_parts(env_version(env_id))[1]
    return int(low.shape[0]) + int(bool((env_kwargs or {}).get("observe_switch_chi", False)))
