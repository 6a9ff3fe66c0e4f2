"""Gymnasium wrappers for EDTDeorbit-v0.

``SelectObservation`` keeps some of the observation's entries: the shipped v0 agents
act on 13 of the 14 (all but index 12, the altitude above the goal, which 3-day training
episodes never see fall). rl-baselines3-zoo names it in the hyperparameter files
(``env_wrapper: [{edt_gym.wrappers.SelectObservation: {indices: [...]}}]``), and a
trained model runs on a plain ``gym.make`` env through it::

    env = SelectObservation(gym.make("EDTDeorbitFull-v0"), SHIPPED_OBSERVATION)
    venv = VecNormalize.load("vecnormalize.pkl", DummyVecEnv([lambda: env]))
    venv.training, venv.norm_reward = False, False
    model = PPO.load("model.zip")
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from edt_gym.observation import N_OBS

SHIPPED_OBSERVATION = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13)
"""The observation entries the shipped v0 agents take (all but 12, altitude_to_go)."""


def check_indices(indices, n_obs: int = N_OBS) -> list[int]:
    """Distinct observation indices in [0, n_obs); None means all of them."""
    if indices is None:
        return list(range(n_obs))
    idx = [int(i) for i in indices]
    if not idx or len(set(idx)) != len(idx) or min(idx) < 0 or max(idx) >= n_obs:
        raise ValueError(f"indices = {indices!r}; valid: distinct integers in "
                         f"[0, {n_obs - 1}]")
    return idx


def selected_space(space: spaces.Box, indices) -> spaces.Box:
    """The Box of the selected entries of a Box."""
    idx = np.asarray(indices, dtype=np.int64)
    return spaces.Box(space.low[idx], space.high[idx], dtype=space.dtype)


class SelectObservation(gym.ObservationWrapper):
    """Keep the observation entries ``indices`` (in that order)."""

    def __init__(self, env: gym.Env, indices=SHIPPED_OBSERVATION):
        super().__init__(env)
        self.indices = np.asarray(check_indices(indices, env.observation_space.shape[0]),
                                  dtype=np.int64)
        self.observation_space = selected_space(env.observation_space, self.indices)

    def observation(self, observation):
        return observation[self.indices]
