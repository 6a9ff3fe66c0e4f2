"""Training callbacks, on SB3's own: TensorBoard scalars of the reward terms, libration and
deorbit rate (``EDTScalarsCallback``); SB3's ``EvalCallback`` with the episode metrics of
this problem and the normalisation statistics of the best model (``EDTEvalCallback``);
SB3's ``CheckpointCallback`` with a ``state.json`` that names the last complete checkpoint
and a copy of the best model as of it, so that a killed run resumes and rolls its
evaluations back with it (``EDTCheckpointCallback``)."""

from __future__ import annotations

import logging
import math
import shutil
import time
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback

from edt_gym.io import read_json, write_json

log = logging.getLogger(__name__)

ON_THRESHOLD = 1e-3  # |I| / I_max above which the current counts as on
REVOLUTION_STEPS = 200  # two revolutions at 500 km (the env's mean a settles after one
# complete revolution, which from a random argument of latitude starts part-way)
EPISODE_KEYS = ("return_paper", "libration_term", "deorbit_work_term", "libration_hinge_term",
                "tumble_penalty_term", "J", "max_libration_deg", "max_theta_deg",
                "max_phi_deg", "deorbit_rate_km_per_day", "on_fraction")


class EpisodeStats:
    """Per-env running sums of an episode from the env's info dicts."""

    def __init__(self, n: int, max_current: float):
        self.n = n
        self.max_current = float(max_current)
        z = np.zeros(n)
        self.lib, self.dep, self.hinge, self.pen = z.copy(), z.copy(), z.copy(), z.copy()
        self.max_theta, self.max_phi, self.on, self.steps = z.copy(), z.copy(), z.copy(), \
            z.copy()
        self.a_first, self.t_first = np.full(n, np.nan), np.full(n, np.nan)

    def clear(self, i):
        for a in (self.lib, self.dep, self.hinge, self.pen, self.max_theta, self.max_phi,
                  self.on, self.steps):
            a[i] = 0.0
        self.a_first[i] = np.nan
        self.t_first[i] = np.nan

    def add(self, i, info):
        """Accumulate one step of env i."""
        self.lib[i] += info["libration"]
        self.dep[i] += info["deorbit_work"]
        self.hinge[i] += info["libration_hinge"]
        self.pen[i] += info["tumble_penalty"]
        self.max_theta[i] = max(self.max_theta[i], abs(info["theta"]))
        self.max_phi[i] = max(self.max_phi[i], abs(info["phi"]))
        self.on[i] += abs(info["current"]) > ON_THRESHOLD * self.max_current
        self.steps[i] += 1
        # The revolution-mean a, from one revolution in (the osculating a swings by
        # several km within an orbit).
        if math.isnan(self.a_first[i]) and self.steps[i] >= REVOLUTION_STEPS:
            self.a_first[i] = info["mean_semi_major_axis"]
            self.t_first[i] = info["time_days"]

    def summary(self, i, info) -> dict:
        """The finished episode of env i (info: its last step's)."""
        days = info["time_days"] - self.t_first[i]
        rate = (self.a_first[i] - info["mean_semi_major_axis"]) / 1e3 / days \
            if days > 0 else math.nan
        return {
            "return_paper": float(self.lib[i] + self.dep[i] + self.pen[i]),
            "libration_term": float(self.lib[i]), "deorbit_work_term": float(self.dep[i]),
            "libration_hinge_term": float(self.hinge[i]),
            "tumble_penalty_term": float(self.pen[i]),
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
        self.stats = EpisodeStats(self.training_env.num_envs, self.max_current)

    def _on_step(self) -> bool:
        infos = self.locals["infos"]
        dones = self.locals["dones"]
        for i, info in enumerate(infos):
            self.stats.add(i, info)
        for i in np.flatnonzero(dones):
            s = self.stats.summary(i, infos[i])
            self.episodes += 1
            for key in EPISODE_KEYS:
                if not math.isnan(s[key]):
                    self.logger.record_mean(f"edt/{key}", s[key])
            self.logger.record_mean("edt/tumbled", float(s["tumbled"]))
            self.stats.clear(i)
        if np.any(dones):
            self.logger.record("edt/episodes", self.episodes)
        return True


class EDTEvalCallback(EvalCallback):
    """SB3's ``EvalCallback`` (deterministic episodes on a VecNormalize'd eval env whose
    statistics are synced from training; ``best_model.zip`` by mean reward), re-seeded
    before each evaluation so every evaluation sees the same episodes, recording this
    problem's episode metrics (paper return, J, libration, deorbit rate, tumbles) in
    ``evaluations.json`` and ``eval/`` scalars, and saving the best model's
    normalisation statistics as ``best_vecnormalize.pkl``.

    eval_freq is in env steps (SB3's is in calls of the vector env).
    """

    def __init__(self, eval_env, run_dir, n_envs_training: int, eval_freq: int,
                 seed: int = 10_000, max_current: float = 0.1, verbose: int = 0,
                 report=None):
        self.run_dir = Path(run_dir)
        self.report = report
        self.seed = int(seed)
        self.path = self.run_dir / "evaluations.json"
        self.history = read_json(self.path, "evaluations") if self.path.exists() else []
        calls = max(1, int(eval_freq) // max(1, int(n_envs_training)))
        super().__init__(eval_env, n_eval_episodes=eval_env.num_envs, eval_freq=calls,
                         best_model_save_path=str(self.run_dir), deterministic=True,
                         verbose=verbose, warn=False)
        if self.history:
            self.best_mean_reward = max(h["mean_reward"] for h in self.history)
        self.max_current = float(max_current)
        self._stats = None
        self._episodes: list[dict] = []

    def _log_success_callback(self, locals_, globals_):
        i, info = locals_["i"], locals_["info"]
        self._stats.add(i, info)
        if locals_["done"]:
            self._episodes.append(self._stats.summary(i, info))
            self._stats.clear(i)

    def _on_step(self) -> bool:
        if not (self.eval_freq > 0 and self.n_calls % self.eval_freq == 0):
            return True
        return self.evaluate()

    def evaluate(self) -> bool:
        """Evaluate now (also called at the end of training)."""
        self.eval_env.seed(self.seed)
        self._stats = EpisodeStats(self.eval_env.num_envs, self.max_current)
        self._episodes = []
        start = time.perf_counter()
        best_before = self.best_mean_reward
        calls, self.n_calls = self.n_calls, self.eval_freq  # run the parent's evaluation
        try:
            keep_going = super()._on_step()
        finally:
            self.n_calls = calls
        done = self._episodes
        entry = {"timesteps": int(self.num_timesteps),
                 "wall_seconds": time.perf_counter() - start, "episodes": len(done),
                 "mean_reward": float(self.last_mean_reward),
                 "tumbles": int(sum(r["tumbled"] for r in done))}
        for key in ("return_paper", "J", "max_libration_deg", "deorbit_rate_km_per_day",
                    "on_fraction"):
            values = [r[key] for r in done if not math.isnan(r[key])]
            entry[f"mean_{key}"] = float(np.mean(values)) if values else None
        entry["max_max_libration_deg"] = max((r["max_libration_deg"] for r in done),
                                             default=None)
        self.history.append(entry)
        write_json(self.path, self.history)
        if self.report is not None:
            self.report(entry)
        for key, value in entry.items():
            if key not in ("timesteps", "wall_seconds") and value is not None:
                self.logger.record(f"eval/{key}", value)
        self.logger.dump(self.num_timesteps)
        if self.best_mean_reward > best_before:
            vn = self.model.get_vec_normalize_env()
            if vn is not None:
                vn.save(str(self.run_dir / "best_vecnormalize.pkl"))
        log.info("eval at %d: reward %.3f, tumbles %d/%d, max libration %s deg, %s km/day",
                 self.num_timesteps, entry["mean_reward"], entry["tumbles"], len(done),
                 entry["max_max_libration_deg"], entry["mean_deorbit_rate_km_per_day"])
        return keep_going


CHECKPOINT_PREFIX = "model"
BEST_FILES = ("best_model.zip", "best_vecnormalize.pkl")


def checkpoint_files(ckpt_dir: Path, steps: int) -> dict:
    """The files of the checkpoint at ``steps`` (SB3's CheckpointCallback names)."""
    stem = f"{CHECKPOINT_PREFIX}_{{}}{steps}_steps"
    return {"model": ckpt_dir / (stem.format("") + ".zip"),
            "vecnormalize": ckpt_dir / (stem.format("vecnormalize_") + ".pkl"),
            "replay_buffer": ckpt_dir / (stem.format("replay_buffer_") + ".pkl")}


class EDTCheckpointCallback(CheckpointCallback):
    """SB3's ``CheckpointCallback`` (model, VecNormalize statistics and, off-policy, the
    replay buffer) every ``save_freq`` env steps, then ``state.json`` written last: it
    names the complete checkpoint, the wall time so far and the evaluations up to it, and
    the best model as of it is copied beside it. Older checkpoints are deleted."""

    def __init__(self, run_dir, save_freq: int, n_envs_training: int,
                 wall_before: float = 0.0, verbose: int = 0):
        self.run_dir = Path(run_dir)
        calls = max(1, int(save_freq) // max(1, int(n_envs_training)))
        super().__init__(calls, str(self.run_dir / "checkpoints"), CHECKPOINT_PREFIX,
                         save_replay_buffer=True, save_vecnormalize=True, verbose=verbose)
        self.wall_before = float(wall_before)
        self._t0 = None

    def _on_training_start(self):
        self._t0 = time.perf_counter()

    def wall(self) -> float:
        return self.wall_before + (time.perf_counter() - self._t0 if self._t0 else 0.0)

    def _on_step(self) -> bool:
        if self.n_calls % self.save_freq == 0:
            self.save()
        return True

    def save(self):
        """Write a complete checkpoint now."""
        calls, self.n_calls = self.n_calls, self.save_freq
        try:
            super()._on_step()
        finally:
            self.n_calls = calls
        ckpt = Path(self.save_path)
        files = checkpoint_files(ckpt, self.num_timesteps)
        for name in BEST_FILES:
            src = self.run_dir / name
            if src.exists():
                shutil.copyfile(src, ckpt / name)
            else:
                (ckpt / name).unlink(missing_ok=True)
        write_json(ckpt / "state.json",
                   {"num_timesteps": int(self.num_timesteps), "wall_seconds": self.wall(),
                    "files": {k: p.name for k, p in files.items() if p.exists()}})
        keep = {p.name for p in files.values()} | set(BEST_FILES) | {"state.json"}
        for p in ckpt.glob(f"{CHECKPOINT_PREFIX}_*_steps.*"):
            if p.name not in keep:
                p.unlink()
        log.info("checkpoint at %d steps", self.num_timesteps)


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
