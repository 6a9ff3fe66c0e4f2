"""The training environment: ``EDTDeorbitSB3VecEnv`` (one batched simulator), an
observation selection, an optional shaped reward, and ``VecNormalize``.

Rewards:

- ``{"kind": "paper"}`` (default): the env's own reward, minus the integral of the paper's
  f_F over the step and the tumble penalty (``EDTDeorbitEnv``'s manual).
- ``{"kind": "hinge", "limit_deg": 45, "weight": 20.0, "libration_scale": 0.0}``: the
  deorbit work and the tumble penalty of the paper's reward, ``libration_scale`` times its
  quadratic libration term (0: dropped), minus a hinge penalty on libration beyond a limit,
  ``weight * d_nu * (max(0, |theta| - limit)^2 + max(0, |phi| - limit)^2)`` (angles in rad,
  d_nu ~ 0.066 the step on the argument-of-latitude clock): deorbit as fast as possible
  while the libration stays inside the limit. ``info["shaping"]`` holds the change from the
  paper's reward.
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnvWrapper, VecNormalize

from edt_gym.envs.sb3 import EDTDeorbitSB3VecEnv
from edt_gym.observation import HIGH, LOW, N_OBS

REWARD_KINDS = ("paper", "hinge")
D_NU = 60.0 * math.sqrt(3.986004418e14 / (6378137.0 + 500e3) ** 3)  # one step of nu


class SelectObservation(VecEnvWrapper):
    """Keep the observation entries ``indices`` (of the env's 14)."""

    def __init__(self, venv, indices):
        self.indices = np.asarray(check_indices(indices), dtype=np.int64)
        space = spaces.Box(LOW[self.indices], HIGH[self.indices], dtype=np.float32)
        super().__init__(venv, observation_space=space)

    def reset(self):
        return self.venv.reset()[:, self.indices]

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        for i in np.flatnonzero(dones):
            if "terminal_observation" in infos[i]:
                infos[i]["terminal_observation"] = infos[i]["terminal_observation"][self.indices]
        return obs[:, self.indices], rewards, dones, infos


class HingeReward(VecEnvWrapper):
    """Deorbit work + tumble penalty + libration_scale * libration term - hinge penalty on
    libration beyond ``limit_deg``."""

    def __init__(self, venv, limit_deg: float = 45.0, weight: float = 20.0,
                 libration_scale: float = 0.0):
        super().__init__(venv)
        if not 0.0 < float(limit_deg) < 85.0:
            raise ValueError(f"limit_deg = {limit_deg!r}; valid: (0, 85)")
        if not float(weight) >= 0.0:
            raise ValueError(f"weight = {weight!r}; valid: >= 0")
        self.limit = math.radians(float(limit_deg))
        self.weight = float(weight)
        self.libration_scale = float(libration_scale)

    def reset(self):
        return self.venv.reset()

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        rewards = rewards.astype(np.float64)
        for i, info in enumerate(infos):
            over_t = max(0.0, abs(info["theta"]) - self.limit)
            over_p = max(0.0, abs(info["phi"]) - self.limit)
            hinge = -self.weight * D_NU * (over_t ** 2 + over_p ** 2)
            shaped = info["deorbit_work"] + info["tumble_penalty"] + hinge + \
                self.libration_scale * info["libration"]
            info["shaping"] = shaped - (info["deorbit_work"] + info["tumble_penalty"] +
                                        info["libration"])
            rewards[i] = shaped
        return obs, rewards.astype(np.float32), dones, infos


def check_indices(indices):
    if indices is None:
        return list(range(N_OBS))
    idx = [int(i) for i in indices]
    if not idx or len(set(idx)) != len(idx) or min(idx) < 0 or max(idx) >= N_OBS:
        raise ValueError(f"obs_indices = {indices!r}; valid: distinct integers in "
                         f"[0, {N_OBS - 1}]")
    return idx


def check_reward(reward: dict | None) -> dict:
    reward = dict(reward or {"kind": "paper"})
    kind = reward.get("kind", "paper")
    if kind not in REWARD_KINDS:
        raise ValueError(f"reward kind = {kind!r}; valid: {', '.join(REWARD_KINDS)}")
    extra = set(reward) - ({"kind"} if kind == "paper" else
                           {"kind", "limit_deg", "weight", "libration_scale"})
    if extra:
        raise ValueError(f"reward {kind!r} takes no {sorted(extra)}")
    return reward


def make_vec_env(n_envs: int, env_kwargs: dict | None = None, seed: int | None = 0,
                 obs_indices=None, reward: dict | None = None):
    """The un-normalised training vector env: SB3 adapter, selection, reward."""
    venv = EDTDeorbitSB3VecEnv(int(n_envs), **(env_kwargs or {}))
    if seed is not None:
        venv.seed(int(seed))
    reward = check_reward(reward)
    if reward["kind"] == "hinge":
        venv = HingeReward(venv, reward.get("limit_deg", 45.0), reward.get("weight", 20.0),
                           reward.get("libration_scale", 0.0))
    if obs_indices is not None and list(obs_indices) != list(range(N_OBS)):
        venv = SelectObservation(venv, obs_indices)
    return venv


def make_training_env(n_envs: int, env_kwargs: dict | None = None, seed: int | None = 0,
                      obs_indices=None, reward: dict | None = None,
                      normalize: dict | None = None) -> VecNormalize:
    """``make_vec_env`` wrapped in a fresh ``VecNormalize(normalize)``."""
    venv = make_vec_env(n_envs, env_kwargs, seed, obs_indices, reward)
    return VecNormalize(venv, **(normalize or {}))


def normalize_observation(obs, obs_rms, clip_obs: float, epsilon: float = 1e-8):
    """VecNormalize's observation transform, for a policy outside a VecNormalize."""
    return np.clip((obs - obs_rms.mean) / np.sqrt(obs_rms.var + epsilon), -clip_obs,
                   clip_obs).astype(np.float32)
