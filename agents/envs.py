"""The training environment: ``EDTDeorbitSB3VecEnv`` (one batched simulator), the
observation selection of the hyperparameter file's ``SelectObservation`` wrapper, and
``VecNormalize``. The reward is the env's own (its ``reward`` argument)."""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import VecEnvWrapper, VecNormalize

from edt_gym.envs.core import TRAINING_HORIZON
from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv
from edt_gym.wrappers import check_indices, selected_space


class SelectObservationVec(VecEnvWrapper):
    """``edt_gym.wrappers.SelectObservation`` for a VecEnv: keep the entries ``indices``."""

    def __init__(self, venv, indices):
        self.indices = np.asarray(check_indices(indices, venv.observation_space.shape[0]),
                                  dtype=np.int64)
        super().__init__(venv, observation_space=selected_space(venv.observation_space,
                                                                 self.indices))

    def reset(self):
        return self.venv.reset()[:, self.indices]

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        for i in np.flatnonzero(dones):
            if "terminal_observation" in infos[i]:
                infos[i]["terminal_observation"] = infos[i]["terminal_observation"][self.indices]
        return obs[:, self.indices], rewards, dones, infos


def make_vec_env(n_envs: int, env_kwargs: dict | None = None, seed: int | None = 0,
                 obs_indices=None, max_episode_steps: int = TRAINING_HORIZON, version: int = 0):
    """The un-normalised training vector env: the SB3 adapter (EDTDeorbit-v0 or v1) and
    the selection."""
    venv = EDTDeorbitSB3VecEnv(int(n_envs), max_episode_steps, version, **(env_kwargs or {}))
    if seed is not None:
        venv.seed(int(seed))
    if obs_indices is not None and \
            list(obs_indices) != list(range(venv.observation_space.shape[0])):
        venv = SelectObservationVec(venv, obs_indices)
    return venv


def make_training_env(n_envs: int, env_kwargs: dict | None = None, seed: int | None = 0,
                      obs_indices=None, normalize: dict | None = None,
                      max_episode_steps: int = TRAINING_HORIZON, version: int = 0):
    """``make_vec_env`` wrapped in a fresh ``VecNormalize(**normalize)`` (none if None)."""
    venv = make_vec_env(n_envs, env_kwargs, seed, obs_indices, max_episode_steps, version)
    return venv if normalize is None else VecNormalize(venv, **normalize)


def normalize_observation(obs, obs_rms, clip_obs: float, epsilon: float = 1e-8):
    """VecNormalize's observation transform, for a policy outside a VecNormalize."""
    return np.clip((obs - obs_rms.mean) / np.sqrt(obs_rms.var + epsilon), -clip_obs,
                   clip_obs).astype(np.float32)
