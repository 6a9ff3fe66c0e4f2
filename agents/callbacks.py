"""Training callbacks: TensorBoard scalars of the reward terms, libration and deorbit rate;
periodic deterministic evaluation (evaluations.json, best model); checkpoints with the
normalisation statistics (and the replay buffer for SAC) from which a killed run
resumes."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from agents.config import write_json
from agents.envs import make_vec_env

ON_THRESHOLD = 1e-3  # |I| / I_max above which the current counts as on
REVOLUTION_STEPS = 200  # two revolutions at 500 km (the env's mean a settles after one
# complete revolution, which from a random argument of latitude starts part-way)


class EpisodeStats:
    """Per-env running sums of an episode from the env's info dicts."""

    def __init__(self, n: int):
        self.n = n
        self.clear(np.arange(n))

    def clear(self, idx):
        if not hasattr(self, "lib"):
            z = np.zeros(self.n)
            self.lib, self.dep, self.pen, self.shaping = z.copy(), z.copy(), z.copy(), z.copy()
            self.max_theta, self.max_phi, self.on, self.steps = z.copy(), z.copy(), z.copy(), \
                z.copy()
            self.a_first, self.t_first = np.full(self.n, np.nan), np.full(self.n, np.nan)
        for a in (self.lib, self.dep, self.pen, self.shaping, self.max_theta, self.max_phi,
                  self.on, self.steps):
            a[idx] = 0.0
        self.a_first[idx] = np.nan
        self.t_first[idx] = np.nan

    def add(self, infos, max_current: float):
        """Accumulate one step; returns the finished episodes' summaries for dones."""
        for i, info in enumerate(infos):
            self.lib[i] += info["libration"]
            self.dep[i] += info["deorbit_work"]
            self.pen[i] += info["tumble_penalty"]
            self.shaping[i] += info.get("shaping", 0.0)
            self.max_theta[i] = max(self.max_theta[i], abs(info["theta"]))
            self.max_phi[i] = max(self.max_phi[i], abs(info["phi"]))
            self.on[i] += abs(info["current"]) > ON_THRESHOLD * max_current
            self.steps[i] += 1
            # The revolution-mean a, from one revolution in (the osculating a swings by
            # several km within an orbit).
            if math.isnan(self.a_first[i]) and self.steps[i] >= REVOLUTION_STEPS:
                self.a_first[i] = info["mean_semi_major_axis"]
                self.t_first[i] = info["time_days"]

    def summary(self, i, info) -> dict:
        days = info["time_days"] - self.t_first[i]
        rate = (self.a_first[i] - info["mean_semi_major_axis"]) / 1e3 / days \
            if days > 0 else math.nan
        return {
            "return_paper": float(self.lib[i] + self.dep[i] + self.pen[i]),
            "libration_term": float(self.lib[i]), "deorbit_work_term": float(self.dep[i]),
            "tumble_penalty_term": float(self.pen[i]), "shaping_term": float(self.shaping[i]),
            "J": float(-(self.lib[i] + self.dep[i])),
            "max_libration_deg": float(np.degrees(max(self.max_theta[i], self.max_phi[i]))),
            "max_theta_deg": float(np.degrees(self.max_theta[i])),
            "max_phi_deg": float(np.degrees(self.max_phi[i])),
            "deorbit_rate_km_per_day": float(rate),
            "on_fraction": float(self.on[i] / max(self.steps[i], 1)),
            "tumbled": bool(info["tumble_penalty"] < 0), "steps": int(self.steps[i]),
        }


class EDTScalarsCallback(BaseCallback):
    """TensorBoard scalars under ``edt/``: per finished training episode the reward terms,
    the paper's index J, maximum libration amplitude, deorbit rate, current on-fraction and
    tumbles (averaged between logger dumps)."""

    def __init__(self, max_current: float = 0.1, verbose: int = 0):
        super().__init__(verbose)
        self.max_current = float(max_current)
        self.stats: EpisodeStats | None = None
        self.episodes = 0

    def _on_training_start(self):
        self.stats = EpisodeStats(self.training_env.num_envs)

    def _on_step(self) -> bool:
        infos = self.locals["infos"]
        dones = self.locals["dones"]
        self.stats.add(infos, self.max_current)
        ended = np.flatnonzero(dones)
        for i in ended:
            s = self.stats.summary(i, infos[i])
            self.episodes += 1
            for key in ("return_paper", "libration_term", "deorbit_work_term",
                        "tumble_penalty_term", "shaping_term", "J", "max_libration_deg",
                        "max_theta_deg", "max_phi_deg", "deorbit_rate_km_per_day",
                        "on_fraction"):
                if not math.isnan(s[key]):
                    self.logger.record_mean(f"edt/{key}", s[key])
            self.logger.record_mean("edt/tumbled", float(s["tumbled"]))
        if ended.size:
            self.stats.clear(ended)
            self.logger.record("edt/episodes", self.episodes)
        return True

    def _on_training_end(self):
        self.logger.dump(self.num_timesteps)


class PeriodicEvaluation(BaseCallback):
    """Every ``eval_freq`` steps: ``n_envs`` deterministic episodes of ``episode_steps``
    from fixed seeds (the training randomisation), observations normalised with the
    training statistics. Appends to ``run_dir/evaluations.json``, logs ``eval/`` scalars
    and saves the best (highest mean paper return, no tumbles preferred) as
    ``best_model.zip`` + ``best_vecnormalize.pkl``."""

    def __init__(self, run_dir, env_kwargs, obs_indices=None, reward=None, n_envs: int = 4,
                 episode_steps: int = 1440, eval_freq: int = 100_000, seed: int = 10_000,
                 max_current: float = 0.1, verbose: int = 0):
        super().__init__(verbose)
        self.run_dir = Path(run_dir)
        kwargs = dict(env_kwargs or {})
        kwargs["max_episode_steps"] = int(episode_steps)
        kwargs.pop("full_deorbit", None)
        self.env_kwargs = kwargs
        self.obs_indices = obs_indices
        self.reward = reward
        self.n_envs = int(n_envs)
        self.episode_steps = int(episode_steps)
        self.eval_freq = int(eval_freq)
        self.seed = int(seed)
        self.max_current = float(max_current)
        self.path = self.run_dir / "evaluations.json"
        self.history = json.loads(self.path.read_text()) if self.path.exists() else []
        self._last = self.history[-1]["timesteps"] if self.history else 0
        self.best = max((self._score(h) for h in self.history), default=-math.inf)
        self.env = None

    @staticmethod
    def _score(h):
        return h["mean_return_paper"] - 1e3 * h["tumbles"]

    def _on_step(self) -> bool:
        if self.eval_freq > 0 and self.num_timesteps - self._last >= self.eval_freq:
            self._last = self.num_timesteps
            self.evaluate()
        return True

    def evaluate(self) -> dict:
        if self.env is None:
            self.env = make_vec_env(self.n_envs, self.env_kwargs, None, self.obs_indices,
                                    self.reward)
        vn = self.model.get_vec_normalize_env()
        start = time.perf_counter()
        self.env.seed(self.seed)
        obs = self.env.reset()
        stats = EpisodeStats(self.n_envs)
        alive = np.ones(self.n_envs, dtype=bool)
        results = [None] * self.n_envs
        for _ in range(self.episode_steps + 1):
            x = vn.normalize_obs(obs) if vn is not None else obs
            actions, _ = self.model.predict(x, deterministic=True)
            obs, _, dones, infos = self.env.step(np.clip(actions, -1.0, 1.0))
            stats.add(infos, self.max_current)
            for i in np.flatnonzero(dones & alive):
                results[i] = stats.summary(i, infos[i])
            alive &= ~dones
            if not alive.any():
                break
        done = [r for r in results if r is not None]
        entry = {"timesteps": int(self.num_timesteps), "wall_seconds": time.perf_counter() - start,
                 "episodes": len(done), "tumbles": int(sum(r["tumbled"] for r in done))}
        for key in ("return_paper", "J", "max_libration_deg", "deorbit_rate_km_per_day",
                    "on_fraction"):
            values = [r[key] for r in done if not math.isnan(r[key])]
            entry[f"mean_{key}"] = float(np.mean(values)) if values else math.nan
        entry["max_max_libration_deg"] = float(max((r["max_libration_deg"] for r in done),
                                                   default=math.nan))
        self.history.append(entry)
        write_json(self.path, self.history)
        for key, value in entry.items():
            if key not in ("timesteps", "wall_seconds"):
                self.logger.record(f"eval/{key}", value)
        self.logger.dump(self.num_timesteps)
        if done and self._score(entry) > self.best:
            self.best = self._score(entry)
            self.model.save(self.run_dir / "best_model.zip")
            if vn is not None:
                vn.save(str(self.run_dir / "best_vecnormalize.pkl"))
        if self.verbose:
            print(f"eval at {self.num_timesteps}: return {entry['mean_return_paper']:.3f}, "
                  f"tumbles {entry['tumbles']}/{len(done)}, max lib "
                  f"{entry['max_max_libration_deg']:.1f} deg, "
                  f"{entry['mean_deorbit_rate_km_per_day']:.3f} km/day")
        return entry


class CheckpointCallback(BaseCallback):
    """Every ``save_freq`` steps (and at the end): ``checkpoints/model.zip``,
    ``vecnormalize.pkl``, ``replay_buffer.pkl`` (off-policy) and ``state.json``, each
    written to a temporary name and renamed, so a kill mid-save keeps the last complete
    checkpoint. ``state.json`` is written last and names the step count."""

    def __init__(self, run_dir, save_freq: int, wall_before: float = 0.0, verbose: int = 0):
        super().__init__(verbose)
        self.dir = Path(run_dir) / "checkpoints"
        self.save_freq = int(save_freq)
        self.wall_before = float(wall_before)
        self._last = None
        self._t0 = None

    def _on_training_start(self):
        self.dir.mkdir(parents=True, exist_ok=True)
        self._last = self.num_timesteps
        self._t0 = time.perf_counter()

    def wall(self) -> float:
        return self.wall_before + (time.perf_counter() - self._t0 if self._t0 else 0.0)

    def _on_step(self) -> bool:
        if self.save_freq > 0 and self.num_timesteps - self._last >= self.save_freq:
            self.save()
        return True

    def save(self):
        self._last = self.num_timesteps
        tmp = self.dir / "model.tmp.zip"
        self.model.save(tmp)
        tmp.replace(self.dir / "model.zip")
        vn = self.model.get_vec_normalize_env()
        if vn is not None:
            vn.save(str(self.dir / "vecnormalize.tmp.pkl"))
            (self.dir / "vecnormalize.tmp.pkl").replace(self.dir / "vecnormalize.pkl")
        if isinstance(self.model, OffPolicyAlgorithm):
            self.model.save_replay_buffer(self.dir / "replay_buffer.tmp.pkl")
            (self.dir / "replay_buffer.tmp.pkl").replace(self.dir / "replay_buffer.pkl")
        write_json(self.dir / "state.json", {"num_timesteps": int(self.num_timesteps),
                                             "wall_seconds": self.wall()})
        if self.verbose:
            print(f"checkpoint at {self.num_timesteps} steps")


class StopAfter(BaseCallback):
    """Stop training after ``seconds`` of wall time (for throughput measurements)."""

    def __init__(self, seconds: float):
        super().__init__(0)
        self.seconds = float(seconds)
        self._t0 = None

    def _on_training_start(self):
        self._t0 = time.perf_counter()

    def _on_step(self) -> bool:
        return time.perf_counter() - self._t0 < self.seconds
