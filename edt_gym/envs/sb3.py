"""A Stable-Baselines3 ``VecEnv`` over the same batch as the native vector env.

SB3 does not accept ``gymnasium.vector`` environments; this adapter speaks SB3's own
protocol (same-step autoreset, ``terminal_observation`` and ``TimeLimit.truncated`` in
the per-env info dicts, seeds through ``seed()``) over one Simulator, so training steps
all N episodes with one compiled call. Needs the ``rl`` extra.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.utils.seeding import np_random
from stable_baselines3.common.vec_env import VecEnv

from edt_gym.envs.core import TRAINING_HORIZON, EpisodeBatch
from edt_gym.envs.deorbit import check_actions
from edt_gym.envs.vector import check_num_envs
from edt_gym.envs.versions import make_config


class EDTDeorbitSB3VecEnv(VecEnv):
    """num_envs episodes of EDTDeorbit-v0 (or v1) for SB3 (``EDTDeorbitEnv``'s and
    ``EDTDeorbitEnvV1``'s docstrings are the manuals; ``**env_kwargs`` are their
    arguments), truncated after max_episode_steps."""

    def __init__(self, num_envs: int = 8, max_episode_steps: int | None = TRAINING_HORIZON,
                 version: int = 0, **env_kwargs):
        num_envs = check_num_envs(num_envs)
        self.config = make_config(version, env_kwargs)
        self.version = version
        self.env_kwargs = dict(env_kwargs)
        self.max_episode_steps = max_episode_steps
        low, high = self.config.observation_bounds
        super().__init__(num_envs, spaces.Box(low, high, dtype=np.float32),
                         spaces.Box(-1.0, 1.0, (1,), np.float32))
        self._batch = EpisodeBatch(self.config, self.num_envs, max_episode_steps)
        self._rngs = [np_random(None)[0] for _ in range(self.num_envs)]
        self._actions = None

    def reset(self):
        for i, s in enumerate(self._seeds):
            if s is not None:
                self._rngs[i] = np_random(int(s))[0]
        options = self._options[0] if self._options and self._options[0] else None
        out = self._batch.reset(list(range(self.num_envs)), self._rngs, options)
        self._reset_seeds()
        self._reset_options()
        return out.obs.copy()

    def step_async(self, actions):
        self._actions = check_actions(actions, self.num_envs)

    def step_wait(self):
        b = self._batch
        out = b.step_actions(self._actions)
        obs = out.obs.copy()
        rewards = out.rewards.astype(np.float32)
        truncated = out.truncated.copy()
        dones = out.terminated | truncated
        infos = b.infos()
        ended = np.flatnonzero(dones)
        if ended.size:
            for i in ended:
                infos[i]["terminal_observation"] = obs[i].copy()
                infos[i]["TimeLimit.truncated"] = bool(truncated[i])
            b.reset(list(ended), [self._rngs[i] for i in ended])
            obs[ended] = b.out.obs[ended]
        return obs, rewards, dones, infos

    def close(self):
        pass

    def _indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices

    def get_attr(self, attr_name, indices=None):
        if attr_name == "render_mode":
            return [None for _ in self._indices(indices)]
        value = getattr(self, attr_name)
        return [value for _ in self._indices(indices)]

    def set_attr(self, attr_name, value, indices=None):
        raise AttributeError(f"EDTDeorbitSB3VecEnv does not set per-env attribute "
                             f"{attr_name!r}; construct it with the arguments instead")

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        raise AttributeError(f"EDTDeorbitSB3VecEnv has no per-env method {method_name!r}")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._indices(indices)]

    @property
    def simulator(self):
        """The underlying ``Simulator`` (read it, do not step it directly)."""
        return self._batch.sim


__all__ = ["EDTDeorbitSB3VecEnv"]
