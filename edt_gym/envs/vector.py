"""The native batched EDTDeorbit-v0: N episodes over one Simulator, one compiled call per
step for all of them (``gym.make_vec("EDTDeorbit-v0", num_envs=N)``)."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.utils.seeding import np_random
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.core.outputs import X_A_MEAN, X_A_OSC, X_ALTITUDE, X_EMF
from edt_gym.envs.core import CONFIG_FIELDS, EnvConfig, EpisodeBatch
from edt_gym.envs.deorbit import check_actions
from edt_gym.observation import HIGH, LOW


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


def stack_infos(batch, lib, dep, penalty):
    """Gymnasium's vector info: each key an (N,) array, with its '_key' mask.

    The same keys and values as ``EpisodeBatch.info`` (a test holds them equal), built as
    arrays here because a dict per environment costs ten times as much on this hot path."""
    x = batch.aux
    sim = batch.sim
    span = batch.a0 - batch.goal_a
    values = {
        "libration": np.array(lib, dtype=float), "deorbit_work": np.array(dep, dtype=float),
        "tumble_penalty": np.array(penalty, dtype=float),
        "semi_major_axis": x[:, X_A_OSC].copy(), "mean_semi_major_axis": x[:, X_A_MEAN].copy(),
        "altitude": x[:, X_ALTITUDE].copy(), "current": sim._run[:, L.R_CURRENT].copy(),
        "emf": x[:, X_EMF].copy(), "time_days": sim._run[:, L.R_TIME] / SECONDS_PER_DAY,
        "deorbit_progress": (batch.a0 - x[:, X_A_OSC]) / span,
        "theta": sim._states[:, L.S_THETA].copy(), "phi": sim._states[:, L.S_PHI].copy(),
    }
    mask = np.ones(batch.n, dtype=bool)
    infos = {}
    for key, value in values.items():
        infos[key] = value
        infos["_" + key] = mask
    return infos


class EDTDeorbitVectorEnv(VectorEnv):
    """num_envs episodes of EDTDeorbit-v0 (see ``EDTDeorbitEnv`` for the manual), with
    next-step autoreset: the step after an episode ends returns the new episode's first
    observation, reward 0 and no termination, and ignores that environment's action."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, **kwargs):
        if not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r} must be an integer >= 1")
        unknown = set(kwargs) - set(CONFIG_FIELDS) - {"render_mode"}
        if unknown:
            raise ValueError(f"unknown argument(s) {sorted(unknown)}; valid: "
                             f"{sorted(CONFIG_FIELDS)}")
        if kwargs.pop("render_mode", None) is not None:
            raise ValueError("the vector env does not render; use EDTDeorbitEnv")
        self.num_envs = int(num_envs)
        self.config = EnvConfig(**kwargs)
        self.single_action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        self.single_observation_space = spaces.Box(LOW, HIGH, dtype=np.float32)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._batch = EpisodeBatch(self.config, self.num_envs)
        self._rngs = [np_random(None)[0] for _ in range(self.num_envs)]
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    def reset(self, *, seed=None, options=None):
        for i, s in enumerate(episode_seeds(seed, self.num_envs)):
            if s is not None or not self._started:
                self._rngs[i] = np_random(s)[0]
        self._batch.reset(list(range(self.num_envs)), self._rngs, options)
        self._autoreset[:] = False
        self._started = True
        zeros = np.zeros(self.num_envs)
        return self._batch.obs.copy(), stack_infos(self._batch, zeros, zeros, zeros)

    def step(self, actions):
        if not self._started:
            raise RuntimeError("step() before reset()")
        a = check_actions(actions, self.num_envs)
        b = self._batch
        restart = np.flatnonzero(self._autoreset)
        if restart.size:
            b.reset(list(restart), [self._rngs[i] for i in restart])
            a = np.where(self._autoreset, 0.0, a)
        active = None if not restart.size else ~self._autoreset
        lib, dep, tumbled, goal, truncated = b.step(a * self.config.max_current, active)
        penalty = np.where(tumbled, -self.config.tumble_penalty, 0.0)
        terminated = tumbled | goal
        truncated = truncated & ~terminated
        if restart.size:
            penalty[restart] = 0.0
            terminated[restart] = False
            truncated[restart] = False
        rewards = lib + dep + penalty
        if not np.all(np.isfinite(rewards)):
            raise FloatingPointError(f"reward went non-finite: {rewards.tolist()}")
        self._autoreset = terminated | truncated
        infos = stack_infos(b, lib, dep, penalty)
        return b.obs.copy(), rewards, terminated, truncated, infos

    @property
    def simulator(self):
        return self._batch.sim
