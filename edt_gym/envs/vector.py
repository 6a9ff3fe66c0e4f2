"""The native batched EDTDeorbit-v0: N episodes over one Simulator, one compiled call per
step for all of them (``gym.make_vec("EDTDeorbit-v0", num_envs=N)``)."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.utils.seeding import np_random
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from edt_gym.envs.core import TRAINING_HORIZON, EpisodeBatch
from edt_gym.envs.deorbit import check_actions
from edt_gym.envs.reward import INFO_KEYS
from edt_gym.envs.versions import make_config

AUTORESET_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP)


def episode_seeds(seed, n):
    """Per-episode seeds as Gymnasium's SyncVectorEnv makes them: seed + i."""
    if seed is None:
        return [None] * n
    if isinstance(seed, (int, np.integer)):
        return [int(seed) + i for i in range(n)]
    seeds = list(seed)
    if len(seeds) != n:
        raise ValueError(f"seed has {len(seeds)} entries for {n} environments")
    return seeds


def check_num_envs(num_envs) -> int:
    """num_envs as an int if it is an integer >= 1, else ValueError."""
    if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) \
            or num_envs < 1:
        raise ValueError(f"num_envs = {num_envs!r} must be an integer >= 1")
    return int(num_envs)


class EDTDeorbitVectorEnv(VectorEnv):
    """num_envs episodes of EDTDeorbit-v0 (``EDTDeorbitEnv``'s docstring is the manual;
    ``**env_kwargs`` are its arguments) with Gymnasium 1.x's autoreset modes:

    - ``AutoresetMode.NEXT_STEP`` (default): the step after an episode ends returns the
      new episode's first observation, reward 0 and no termination, and ignores that
      environment's action;
    - ``AutoresetMode.SAME_STEP``: the step on which an episode ends returns the new
      episode's first observation, with the last one in ``info["final_obs"]`` and its info
      in ``info["final_info"]``.

    ``reset(options={"reset_mask": mask})`` resets only the masked environments.
    max_episode_steps: truncation (``gym.make_vec`` passes the registration's).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}
    version = 0

    def __init__(self, num_envs: int = 1, max_episode_steps: int | None = TRAINING_HORIZON,
                 autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
                 render_mode: str | None = None, **env_kwargs):
        self.num_envs = check_num_envs(num_envs)
        if render_mode is not None:
            raise ValueError("the vector env does not render; use EDTDeorbitEnv")
        mode = AutoresetMode(autoreset_mode)
        if mode not in AUTORESET_MODES:
            raise ValueError(f"autoreset_mode = {autoreset_mode!r}; valid: "
                             f"{', '.join(m.value for m in AUTORESET_MODES)}")
        self.autoreset_mode = mode
        self.metadata = dict(self.metadata, autoreset_mode=mode)
        self.config = make_config(self.version, env_kwargs)
        low, high = self.config.observation_bounds
        self.single_action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        self.single_observation_space = spaces.Box(low, high, dtype=np.float32)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._batch = EpisodeBatch(self.config, self.num_envs, max_episode_steps)
        self._rngs = [np_random(None)[0] for _ in range(self.num_envs)]
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    def reset(self, *, seed=None, options=None):
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if mask is None:
            mask = np.ones(self.num_envs, dtype=bool)
        else:
            mask = np.asarray(mask)
            if mask.shape != (self.num_envs,) or mask.dtype != np.bool_ or not mask.any():
                raise ValueError(f"options['reset_mask'] must be a bool array of shape "
                                 f"({self.num_envs},) with at least one True, got {mask!r}")
            if not self._started:
                raise RuntimeError("the first reset() resets every environment; pass no "
                                   "reset_mask")
        for i, s in enumerate(episode_seeds(seed, self.num_envs)):
            if mask[i] and (s is not None or not self._started):
                self._rngs[i] = np_random(s)[0]
        indices = np.flatnonzero(mask)
        self._batch.reset(list(indices), [self._rngs[i] for i in indices], options or None)
        self._autoreset[mask] = False
        self._started = True
        return self._batch.out.obs.copy(), self._batch.info_arrays()

    def step(self, actions):
        if not self._started:
            raise RuntimeError("step() before reset()")
        a = check_actions(actions, self.num_envs)
        if self.autoreset_mode == AutoresetMode.SAME_STEP:
            return self._step_same(a)
        b = self._batch
        restart = np.flatnonzero(self._autoreset)
        active = None
        if restart.size:
            b.reset(list(restart), [self._rngs[i] for i in restart])
            active = ~self._autoreset
            a = np.where(self._autoreset, 0.0, a)
        out = b.step_actions(a, active)
        self._autoreset = out.terminated | out.truncated
        return (out.obs.copy(), out.rewards.copy(), out.terminated.copy(),
                out.truncated.copy(), b.info_arrays())

    def _step_same(self, a):
        b = self._batch
        out = b.step_actions(a)
        obs, rewards = out.obs.copy(), out.rewards.copy()
        terminated, truncated = out.terminated.copy(), out.truncated.copy()
        infos = b.info_arrays()
        ended = np.flatnonzero(terminated | truncated)
        if ended.size:
            final_obs = np.full(self.num_envs, None, dtype=object)
            final_info = {}
            mask = np.zeros(self.num_envs, dtype=bool)
            mask[ended] = True
            for key in INFO_KEYS:
                final_info[key] = np.where(mask, infos[key], 0.0)
                final_info["_" + key] = mask
            for i in ended:
                final_obs[i] = obs[i].copy()
            b.reset(list(ended), [self._rngs[i] for i in ended])
            obs[ended] = b.out.obs[ended]
            fresh = b.info_arrays()
            for key in INFO_KEYS:
                infos[key][ended] = fresh[key][ended]
            infos.update(final_obs=final_obs, _final_obs=mask, final_info=final_info,
                         _final_info=mask)
        return obs, rewards, terminated, truncated, infos

    @property
    def simulator(self):
        """The underlying ``Simulator`` (read it, do not step it directly)."""
        return self._batch.sim


class EDTDeorbitVectorEnvV1(EDTDeorbitVectorEnv):
    """num_envs episodes of EDTDeorbit-v1 (``EDTDeorbitEnvV1``'s docstring is the manual)."""

    version = 1
