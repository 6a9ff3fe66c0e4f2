"""One harness for every policy: full deorbits of ``EDTDeorbitEnv(full_deorbit=True)``
driven step by step through ``policy.predict(observation)`` (raw observations, action =
current over I_max), so the paper's strategies and the trained agents are measured on
exactly the same cases.

Metrics of a run (``DeorbitRun.metrics``):

- ``days_osculating``: when the env terminates by its goal, the osculating semi-major axis
  at R_E + 450 km (the paper's definition); NaN if it tumbled or ran out of days.
- ``days_mean``: the first time ``info["mean_semi_major_axis"]`` (mean over the last
  revolution) is at or below the goal. The env stops at the osculating goal, which comes
  first, so the harness keeps stepping the env's episode batch with the same policy past
  it until the mean crosses too (at most ``mean_extra_days``); NaN if it never does.
- ``max_theta_deg``, ``max_phi_deg``: maxima of |theta|, |phi| over the whole run (to the
  later of the two goals, as ``Simulator.run_deorbit`` reports them).
- ``J``: the paper's index over the env's episode (to the osculating goal),
  J = integral of f_F d nu = -(sum of info["libration"] + info["deorbit_work"]); the
  reward is -J minus the tumble penalty.
- ``tumbled`` (and ``days_tumble``): |theta| or |phi| passed 85 deg.
- ``on_fraction``: fraction of the steps (to the osculating goal) with |I| > 1e-3 I_max.

Policies are named by spec strings so that cases can run in worker processes:
``strategy1:CHI`` / ``strategy2:CHI`` (the literal switch test; ``strategy2:25:physical``
for the other), ``strategy3`` (``baselines.optimal.OptimalStrategy``, attached to the
env's simulator through its ``attach``), or the path of a training run folder / model .zip
(``TrainedAgent``; ``PATH@best`` for its best evaluation model).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from agents.callbacks import ON_THRESHOLD
from edt_gym.constants import R_EARTH, SECONDS_PER_DAY
from edt_gym.envs.core import FULL_DEORBIT_DAYS
from edt_gym.envs.deorbit import EDTDeorbitEnv

GOAL_A = R_EARTH + 450.0e3
BIN_DAYS = 0.5  # resolution of the stored histories (envelopes and means per bin)
RANDOM_STARTS = {"libration_deg": 10.0, "libration_rate": 0.2,
                 "arg_latitude_deg": (0.0, 360.0), "greenwich_angle_deg": (0.0, 360.0),
                 "epoch_offset_days": (0.0, 100.0), "f107": (70.0, 150.0)}


def strategy3_available() -> tuple[bool, str]:
    try:
        from baselines.optimal import OptimalStrategy  # noqa: F401
    except Exception as exc:  # noqa: BLE001 - any import problem means unavailable
        return False, f"{type(exc).__name__}: {exc}"
    return True, ""


def make_policy(spec: str):
    """The policy object for a spec string (see the module docstring)."""
    s = str(spec)
    if s.startswith(("strategy1:", "strategy2:")):
        from baselines.direct import strategy_1, strategy_2

        parts = s.split(":")
        chi = float(parts[1])
        test = parts[2] if len(parts) > 2 else "literal"
        make = strategy_1 if parts[0] == "strategy1" else strategy_2
        return make(chi, switch_test=test)
    if s == "strategy3" or s.startswith("strategy3:"):
        ok, why = strategy3_available()
        if not ok:
            raise ValueError(f"strategy3 needs baselines.optimal.OptimalStrategy ({why})")
        from baselines.optimal import OptimalStrategy

        return OptimalStrategy()
    from agents.policy import TrainedAgent

    best = s.endswith("@best")
    path = Path(s[:-5] if best else s)
    if not path.exists():
        raise ValueError(f"policy {spec!r}: not strategy1:CHI, strategy2:CHI, strategy3 or "
                         "an existing run folder / model .zip")
    agent = TrainedAgent.load(path, best=best)
    if best:
        agent.name += " best"
    return agent


def policy_name(policy, spec: str | None = None) -> str:
    name = getattr(policy, "name", None)
    if isinstance(name, str) and name:
        return name
    return spec or type(policy).__name__


@dataclass
class DeorbitRun:
    name: str
    inclination_deg: float
    metrics: dict
    history: dict = field(default_factory=dict)

    def as_dict(self):
        return {"name": self.name, "inclination_deg": self.inclination_deg,
                "metrics": self.metrics, "history": self.history}


class _Recorder:
    """Per-step samples, kept as arrays and binned for storage."""

    def __init__(self, capacity: int):
        self.data = np.empty((capacity, 6))
        self.n = 0

    def add(self, info):
        if self.n == len(self.data):
            self.data = np.concatenate([self.data, np.empty_like(self.data)])
        self.data[self.n] = (info["time_days"], info["semi_major_axis"],
                             info["mean_semi_major_axis"], info["theta"], info["phi"],
                             info["current"])
        self.n += 1

    def binned(self, max_current: float) -> dict:
        d = self.data[: self.n]
        if not self.n:
            return {}
        bins = np.floor(d[:, 0] / BIN_DAYS).astype(np.int64)
        edges = np.flatnonzero(np.diff(bins)) + 1
        groups = np.split(np.arange(self.n), edges)
        out = {k: [] for k in ("days", "a_osc_km", "a_osc_min_km", "a_mean_km",
                               "max_abs_theta_deg", "max_abs_phi_deg", "mean_abs_current",
                               "on_fraction")}
        for g in groups:
            x = d[g]
            out["days"].append(float(x[-1, 0]))
            out["a_osc_km"].append(float(np.mean(x[:, 1]) - R_EARTH) / 1e3)
            out["a_osc_min_km"].append(float(np.min(x[:, 1]) - R_EARTH) / 1e3)
            out["a_mean_km"].append(float(x[-1, 2] - R_EARTH) / 1e3)
            out["max_abs_theta_deg"].append(float(np.degrees(np.max(np.abs(x[:, 3])))))
            out["max_abs_phi_deg"].append(float(np.degrees(np.max(np.abs(x[:, 4])))))
            out["mean_abs_current"].append(float(np.mean(np.abs(x[:, 5])) / max_current))
            out["on_fraction"].append(float(np.mean(np.abs(x[:, 5]) > ON_THRESHOLD *
                                                    max_current)))
        return {k: np.round(v, 5).tolist() for k, v in out.items()}


def _action(policy, obs):
    action, _ = policy.predict(obs, None, None, True)
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    return np.clip(a, -1.0, 1.0)


def run_deorbit(policy, inclination_deg: float = 44.0, env_kwargs: dict | None = None,
                seed: int = 0, name: str | None = None, until_mean: bool = True,
                mean_extra_days: float = 60.0, progress=None) -> DeorbitRun:
    """One full deorbit of ``policy`` (any object with SB3-style ``predict`` on raw
    observations; ``attach(simulator)`` is called when it has one, ``reset()`` first)."""
    kwargs = dict(env_kwargs or {})
    kwargs.pop("max_episode_steps", None)
    kwargs.update(full_deorbit=True, inclination_deg=inclination_deg)
    env = EDTDeorbitEnv(**kwargs)
    max_current = env.config.max_current
    if hasattr(policy, "reset") and callable(policy.reset):
        policy.reset()
    obs, info = env.reset(seed=seed)
    if hasattr(policy, "attach"):
        policy.attach(env.simulator)
    rec = _Recorder(200_000)
    rec.add(info)
    lib_sum = dep_sum = 0.0
    on = steps = 0
    terminated = truncated = False
    tumbled = False
    days_mean = math.nan
    t0 = time.perf_counter()
    span_end = False
    while not (terminated or truncated):
        try:
            obs, _, terminated, truncated, info = env.step(_action(policy, obs))
        except ValueError as exc:
            # The field model's span (IGRF-13 to 2025) ends before the env's 365-day limit
            # when the epoch is shifted: count the run as truncated there.
            if "span" not in str(exc):
                raise
            span_end = truncated = True
            break
        rec.add(info)
        lib_sum += info["libration"]
        dep_sum += info["deorbit_work"]
        on += abs(info["current"]) > ON_THRESHOLD * max_current
        steps += 1
        if math.isnan(days_mean) and info["mean_semi_major_axis"] <= GOAL_A:
            days_mean = info["time_days"]
        if progress is not None and steps % 1440 == 0:
            progress(info["time_days"])
    tumbled = info["tumble_penalty"] < 0
    goal = terminated and not tumbled
    days_osc = info["time_days"] if goal else math.nan
    days_tumble = info["time_days"] if tumbled else math.nan
    days_end = info["time_days"]
    extra_steps = 0
    if goal and until_mean and math.isnan(days_mean):
        # Past the env's osculating goal: step the env's own episode batch (same
        # simulator, observation and terms) with the same policy until the mean crosses.
        # TODO(env): an env argument to stop at the mean goal would make this public.
        batch = env.unwrapped._batch
        sim = env.simulator
        # Not past the env's own 365-day limit (the field model's span ends soon after).
        limit = min(days_end + mean_extra_days, FULL_DEORBIT_DAYS)
        while True:
            a = _action(policy, batch.obs[0].copy())
            lib, dep, tumb, _, _ = batch.step(a * max_current)
            pen = -env.config.tumble_penalty if tumb[0] else 0.0
            info = batch.info(0, lib[0], dep[0], pen)
            rec.add(info)
            extra_steps += 1
            if info["mean_semi_major_axis"] <= GOAL_A:
                days_mean = info["time_days"]
                break
            t_next = info["time_days"] * SECONDS_PER_DAY + 2 * sim.settings.control_period
            if tumb[0] or info["time_days"] >= limit or t_next > sim.field_end[0]:
                break
    wall = time.perf_counter() - t0
    d = rec.data[: rec.n]
    metrics = {
        "days_osculating": days_osc, "days_mean": days_mean, "tumbled": bool(tumbled),
        "days_tumble": days_tumble, "field_span_end": span_end,
        "max_theta_deg": float(np.degrees(np.max(np.abs(d[:, 3])))),
        "max_phi_deg": float(np.degrees(np.max(np.abs(d[:, 4])))),
        "J": float(-(lib_sum + dep_sum)), "J_libration": float(-lib_sum),
        "J_deorbit": float(-dep_sum), "on_fraction": on / max(steps, 1), "steps": steps,
        "steps_after_osculating_goal": extra_steps, "days_simulated": float(d[-1, 0]),
        "wall_seconds": wall, "us_per_step": 1e6 * wall / max(steps + extra_steps, 1),
        "seed": seed,
    }
    if hasattr(policy, "summary") and callable(policy.summary):
        try:
            metrics["policy_summary"] = policy.summary()
        except Exception:  # noqa: BLE001 - a summary is optional
            pass
    return DeorbitRun(name or policy_name(policy), float(inclination_deg), metrics,
                      rec.binned(max_current))


def run_case(job: dict) -> dict:
    """Worker entry: {"spec", "inclination_deg", "env_kwargs", "seed", "random"} -> dict."""
    import torch

    torch.set_num_threads(1)
    policy = make_policy(job["spec"])
    kwargs = dict(RANDOM_STARTS) if job.get("random") else {}
    kwargs.update(job.get("env_kwargs") or {})
    run = run_deorbit(policy, job["inclination_deg"], kwargs, job.get("seed", 0),
                      name=policy_name(policy, job["spec"]))
    out = run.as_dict()
    out["spec"] = job["spec"]
    out["random_start"] = bool(job.get("random"))
    if job.get("random"):
        out.pop("history")
    return out


def run_cases(jobs, workers: int = 1, log=print) -> list[dict]:
    """Run jobs (dicts for run_case), in worker processes when workers > 1."""
    results = [None] * len(jobs)
    if workers <= 1:
        for k, job in enumerate(jobs):
            try:
                results[k] = run_case(job)
            except Exception as exc:  # noqa: BLE001 - report the case, keep the others
                results[k] = _failed(job, exc)
            _log_done(log, results[k])
        return results
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    with ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn")) as pool:
        futures = {pool.submit(run_case, job): k for k, job in enumerate(jobs)}
        for fut in as_completed(futures):
            k = futures[fut]
            try:
                results[k] = fut.result()
            except Exception as exc:  # noqa: BLE001 - report the case, keep the others
                results[k] = _failed(jobs[k], exc)
            _log_done(log, results[k])
    return results


def _failed(job, exc) -> dict:
    return {"spec": job["spec"], "name": job["spec"], "inclination_deg": job["inclination_deg"],
            "random_start": bool(job.get("random")), "error": f"{type(exc).__name__}: {exc}",
            "metrics": None, "history": {}}


def _log_done(log, r):
    if log is None:
        return
    if r.get("error"):
        log(f"  {r['name']} at {r['inclination_deg']:.0f} deg FAILED: {r['error']}")
        return
    m = r["metrics"]
    what = f"tumbled at day {m['days_tumble']:.2f}" if m["tumbled"] else \
        f"{m['days_osculating']:.2f} days (osc.)"
    start = f" (random start, seed {m['seed']})" if r.get("random_start") else ""
    log(f"  {r['name']} at {r['inclination_deg']:.0f} deg{start}: {what}, "
        f"{m['wall_seconds']:.0f} s ({m['us_per_step']:.0f} us/step)")


def _fmt(x, spec=".2f"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x, spec)


def table(results) -> str:
    """Markdown table of the default-start runs."""
    head = ("| inc | policy | days (osc. a) | days (mean a) | max abs theta | max abs phi | J "
            "| tumbled | on-time |")
    lines = [head, "|" + "---|" * 9]
    for r in results:
        if r.get("random_start"):
            continue
        if r.get("error"):
            lines.append(f"| {r['inclination_deg']:.0f} | {r['name']} | failed: {r['error']} |"
                         + " |" * 6)
            continue
        m = r["metrics"]
        tumble = f"yes (day {m['days_tumble']:.2f})" if m["tumbled"] else "no"
        lines.append(
            f"| {r['inclination_deg']:.0f} | {r['name']} | {_fmt(m['days_osculating'])} | "
            f"{_fmt(m['days_mean'])} | {m['max_theta_deg']:.1f} | {m['max_phi_deg']:.1f} | "
            f"{m['J']:.1f} | {tumble} | {100 * m['on_fraction']:.0f} % |")
    return "\n".join(lines)


def random_table(results) -> str:
    """Markdown summary of the randomised-start runs, per policy and inclination."""
    rows = {}
    for r in results:
        if r.get("random_start") and not r.get("error"):
            rows.setdefault((r["inclination_deg"], r["name"]), []).append(r["metrics"])
    if not rows:
        return ""
    lines = ["| inc | policy | runs | tumbled | days (osc. a), min-max | max abs theta/phi, "
             "worst |", "|" + "---|" * 6]
    for (inc, name), ms in rows.items():
        days = [m["days_osculating"] for m in ms if not m["tumbled"]]
        span = f"{min(days):.2f}-{max(days):.2f}" if days else "-"
        worst = max(max(m["max_theta_deg"], m["max_phi_deg"]) for m in ms)
        lines.append(f"| {inc:.0f} | {name} | {len(ms)} | {sum(m['tumbled'] for m in ms)} | "
                     f"{span} | {worst:.1f} |")
    return "\n".join(lines)


def figures(results, out_dir) -> list[Path]:
    """Per inclination: semi-major axis against days, libration envelopes, current."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    incs = sorted({r["inclination_deg"] for r in results if not r.get("random_start")})
    for inc in incs:
        sel = [r for r in results if r["inclination_deg"] == inc and not r.get("random_start")]
        fig, axes = plt.subplots(4, 1, figsize=(10, 12), sharex=True)
        for k, r in enumerate(sel):
            h = r["history"]
            if not h:
                continue
            c = f"C{k}"
            axes[0].plot(h["days"], h["a_mean_km"], color=c, label=r["name"])
            axes[0].plot(h["days"], h["a_osc_min_km"], color=c, lw=0.5, alpha=0.5)
            axes[1].plot(h["days"], h["max_abs_theta_deg"], color=c, lw=0.8, label=r["name"])
            axes[2].plot(h["days"], h["max_abs_phi_deg"], color=c, lw=0.8, label=r["name"])
            axes[3].plot(h["days"], h["mean_abs_current"], color=c, lw=0.8, label=r["name"])
            axes[3].plot(h["days"], h["on_fraction"], color=c, lw=0.5, ls="--")
        axes[0].axhline(450.0, color="k", ls=":", lw=0.8)
        axes[0].set_ylabel("a - R_E [km]\n(mean; thin: osc. min per bin)")
        axes[1].set_ylabel(f"max |theta| per {BIN_DAYS} day [deg]")
        axes[2].set_ylabel(f"max |phi| per {BIN_DAYS} day [deg]")
        axes[3].set_ylabel(f"mean |I| / I_max per {BIN_DAYS} day\n(dashed: on-fraction)")
        axes[3].set_xlabel("days")
        axes[0].set_title(f"full deorbits at i = {inc:.0f} deg (EDTDeorbit-v0, paper's system)")
        axes[0].legend(fontsize=7)
        for ax in axes:
            ax.grid(alpha=0.3)
        fig.tight_layout()
        path = out_dir / f"comparison_{inc:.0f}deg.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        paths.append(path)
    return paths

