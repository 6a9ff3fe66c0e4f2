"""Simulator, env and agent figures: the right-hand side, one control step, batches of 64,
a full deorbit, import-plus-compile time (cold and from numba's cache), the single and the
vector env, PPO training throughput."""

from __future__ import annotations

import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba as nb
import numpy as np

from baselines.direct import strategy_2
from edt_gym import Simulator
from edt_gym.benchmark.harness import figure
from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core.dynamics import rhs
from edt_gym.core.propagate import coefficients_at, sample_segment

REPO = Path(__file__).resolve().parents[2]
BATCH = 64
CHI_DEG = 18.0
STEP_CURRENT = 0.05  # [A]
# Timed work per mode: (calls or days per repeat, repeats).
PLAN = {
    "full": {"rhs": (100_000, 7), "step": (500, 7), "batch_step": (50, 7),
             "batch_loop": (1.0, 3), "deorbit": (365.0, 3), "env_single": (3000, 5),
             "env_vector": (100, 5), "ppo": (30.0, 3), "cached": 3},
    "quick": {"rhs": (100_000, 3), "step": (100, 3), "batch_step": (10, 3),
              "batch_loop": (0.05, 2), "deorbit": (5.0, 2), "env_single": (300, 2),
              "env_vector": (10, 2), "ppo": (5.0, 1), "cached": 3},
}

# What the child process of the import-plus-compile figure does: the public calls that
# compile every kernel a user meets (the serial step, the diagnostics, the compiled
# deorbit loop for a few periods, and the parallel kernel of a batch).
CHILD = """\
import time
t = time.perf_counter()
from edt_gym import Simulator
from baselines.direct import strategy_2
s = Simulator()
s.step(0.0)
s.altitude
s.reset()
s.run_deorbit(strategy_2(18.0), max_days=5 * 60.0 / 86400.0, progress=False)
b = Simulator(n_systems=64)
b.step(0.0)
print(time.perf_counter() - t)
"""



@nb.njit
def _rhs_loop(y0, current, rho, b_eci, prm, n):
    """n calls of rhs on states that move a little (the true longitude sweeps 1e-6 rad
    per call) so nothing is loop-invariant; returns a checksum."""
    y = y0.copy()
    dy = np.empty(y0.size)
    total = 0.0
    for i in range(n):
        y[5] = y0[5] + 1e-6 * i
        rhs(y, current, rho, b_eci, prm, dy)
        total += dy[8]
    return total


def bench_rhs(n, repeats):
    """One rhs evaluation [ns], in an njit loop on states that move."""
    sim = Simulator()
    y = sim.states[0].copy()
    # A librating tether (well away from zero and from subnormal floats).
    y[6], y[7], y[8], y[9] = 0.1, 0.05, 1e-4, -5e-5
    prm = sim.params[0].copy()
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    bn = np.zeros((4, 3))
    coefficients_at(0.0, prm, sim.field, gc, hc)
    rho = sample_segment(0.0, y, 60.0, gc, hc, sim.field.nmax, prm, bn)
    b_eci = (float(bn[0, 0]), float(bn[0, 1]), float(bn[0, 2]))
    check = _rhs_loop(y, STEP_CURRENT, rho, b_eci, prm, 100)  # compile
    if not math.isfinite(check):
        raise RuntimeError(f"rhs checksum {check!r} is not finite")
    samples = []
    for _ in range(repeats):
        t = time.perf_counter()
        _rhs_loop(y, STEP_CURRENT, rho, b_eci, prm, n)
        samples.append((time.perf_counter() - t) / n * 1e9)
    return figure("rhs evaluation (in an njit loop)", samples, "ns/call", repeats,
                  note=f"{n} calls per repeat, drag on (rho = {rho:.3g} kg/m^3), "
                       f"current {STEP_CURRENT} A, IGRF field at the initial state")


def _step_walls(sim, currents, n, repeats):
    """Wall seconds of n consecutive step(currents) calls, per repeat, each repeat after a
    reset and one untimed step (the first call compiles)."""
    sim.step(currents)  # compile
    walls = []
    for _ in range(repeats):
        sim.reset()
        sim.step(currents)
        t = time.perf_counter()
        for _ in range(n):
            sim.step(currents)
        walls.append(time.perf_counter() - t)
    return walls


def bench_step(n, repeats):
    """One 60 s control step of one system through the Python API [us]."""
    samples = [w / n * 1e6 for w in _step_walls(Simulator(), STEP_CURRENT, n, repeats)]
    return figure("Simulator().step(0.05), one 60 s step", samples, "us/step", repeats,
                  target=20.0, note=f"{n} consecutive steps per repeat after reset()")


def bench_env_single(n, repeats):
    """EDTDeorbit-v0 through gym.make (with its wrappers), zero current, resets included."""
    import gymnasium as gym

    import edt_gym  # noqa: F401  (registers the env)

    env = gym.make("EDTDeorbit-v0")
    env.reset(seed=0)
    action = np.zeros(1, dtype=np.float32)  # 4320-step episodes: resets are timed too
    env.step(action)  # compile
    samples = []
    for _ in range(repeats):
        env.reset(seed=0)
        t = time.perf_counter()
        for _ in range(n):
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        samples.append(n / (time.perf_counter() - t))
    return figure("env via gym.make, single", samples, "steps/s", repeats, target=20_000.0,
                  better="higher", note=f"{n} steps per repeat, action 0")


def _vector_env_rates(n, repeats, env_id, **kwargs):
    """env-steps/s of gym.make_vec(env_id, num_envs=64, **kwargs), one sample a repeat of
    n steps after a first (compiling) step."""
    import gymnasium as gym

    import edt_gym  # noqa: F401

    env = gym.make_vec(env_id, num_envs=BATCH, **kwargs)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.2, 0.2, (BATCH, 1)).astype(np.float32)
    env.step(actions)  # compile
    samples = []
    for _ in range(repeats):
        env.reset(seed=0)
        t = time.perf_counter()
        for _ in range(n):
            env.step(actions)
        samples.append(n * BATCH / (time.perf_counter() - t))
    return samples


def bench_env_vector(n, repeats):
    """gym.make_vec("EDTDeorbit-v0", num_envs=64): the native batched VectorEnv."""
    return figure(f"vector env, {BATCH} envs (make_vec)",
                  _vector_env_rates(n, repeats, "EDTDeorbit-v0"), "env-steps/s", repeats,
                  target=100_000.0, better="higher", note=f"{n} steps of {BATCH} per repeat")


def bench_env_vector_tilt(n, repeats):
    """gym.make_vec("EDTDeorbit-v1", num_envs=64, action_frame="tilt"): the generalist's
    env with the action a residual on the tilt hold (edt_gym.actions.tilt_fraction each
    step), the shipped generalist23's training env."""
    return figure(f"v1 vector env, tilt frame, {BATCH} envs (make_vec)",
                  _vector_env_rates(n, repeats, "EDTDeorbit-v1", action_frame="tilt"),
                  "env-steps/s", repeats, better="higher",
                  note=f"{n} steps of {BATCH} per repeat")


def bench_ppo(seconds, repeats):
    """PPO training throughput on the batched SB3 vector env (agents.throughput)."""
    try:
        from agents.throughput import ppo_throughput
    except ImportError as exc:  # the rl extra is not installed
        return figure("PPO training", [], "env-steps/s", 0, note=f"skipped: {exc}")
    runs = [ppo_throughput(seconds) for _ in range(repeats)]
    share = statistics.median(r["env_time_share"] for r in runs)
    return figure("PPO training (32 envs, 1 torch thread)",
                  [r["env_steps_per_s"] for r in runs], "env-steps/s", repeats, better="higher",
                  note=f"{seconds:g} s of training per repeat; median share of time in the "
                       f"env {100 * share:.0f} %", env_time_share=share)


def bench_batch_step(n, repeats, threads=None):
    """A batch of 64 stepped from Python [system-steps/s]."""
    sim = Simulator(n_systems=BATCH)
    currents = np.linspace(-0.1, 0.1, BATCH)
    old = nb.get_num_threads()
    if threads is not None:
        nb.set_num_threads(threads)
    try:
        samples = [BATCH * n / w for w in _step_walls(sim, currents, n, repeats)]
    finally:
        nb.set_num_threads(old)
    used = threads if threads is not None else old
    if threads is None:
        label = f"batch of {BATCH}: step(currents) from Python"
        target = 100_000.0
    else:
        label = f"  same with numba threads = {threads}"
        target = None
    return figure(label, samples, "system-steps/s", repeats, target=target, better="higher",
                  note=f"{n} calls of step() on {BATCH} systems per repeat, {used} numba "
                       "thread(s), parallel kernel")


def bench_batch_loop(days, repeats):
    """A batch of 64 in the compiled loop under strategy 2 [system-steps/s]."""
    sim = Simulator(n_systems=BATCH)
    control = strategy_2(CHI_DEG)
    sim.run_deorbit(control, max_days=0.01, progress=False)  # compile
    period = sim.settings.control_period
    samples = []
    for _ in range(repeats):
        sim.reset()  # run_deorbit does nothing to systems whose run has ended
        t = time.perf_counter()
        result = sim.run_deorbit(control, max_days=days, progress=False)
        wall = time.perf_counter() - t
        steps = float(np.sum(result.days_simulated)) * SECONDS_PER_DAY / period
        samples.append(steps / wall)
    return figure(f"batch of {BATCH}: run_deorbit (compiled loop)", samples,
                  "system-steps/s", repeats, target=100_000.0, better="higher",
                  note=f"{days:g} simulated days per repeat, strategy 2, chi = {CHI_DEG:g} "
                       "deg; system-steps = sum of days simulated / 60 s")


def bench_deorbit(max_days, repeats, quick):
    """A full deorbit of one system at 44 deg under strategy 2 [s]."""
    control = strategy_2(CHI_DEG)
    Simulator().run_deorbit(control, max_days=0.01, progress=False)  # compile
    samples = []
    result = None
    for _ in range(repeats):
        sim = Simulator()
        t = time.perf_counter()
        result = sim.run_deorbit(control, max_days=max_days, progress=False)
        samples.append(time.perf_counter() - t)
    s = result.summary(0)
    if quick:
        note = (f"QUICK MODE: only {max_days:g} simulated days, not a full deorbit; "
                "the target applies to the full run")
    else:
        note = "44 deg, strategy 2, chi = 18 deg; run_deorbit timed, construction not"
    return figure("full deorbit, one system", samples, "s", repeats,
                  target=None if quick else 3.0, note=note,
                  max_days=max_days, days_simulated=s["days_simulated"],
                  deorbit_days_osculating=s["days_goal_osculating"],
                  deorbit_days_mean=s["days_goal_mean"], tumbled=s["tumbled"])


def _child(cache_dir):
    env = dict(os.environ)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = str(cache_dir)
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", CHILD], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=900)
    wall = time.perf_counter() - t
    if proc.returncode != 0:
        raise RuntimeError(f"import/compile child failed:\n{proc.stderr}")
    return float(proc.stdout.strip().splitlines()[-1]), wall


def bench_import(repeats, quick):
    """(cold figure, cached figure). Full mode: a fresh NUMBA_CACHE_DIR, compiled once
    cold, then loaded from it `repeats` times. Quick mode: no cold run; the inherited
    cache location, primed by one untimed run."""
    what = ("import, Simulator(), step, altitude, run_deorbit for 5 periods, "
            "Simulator(n_systems=64).step; timed inside a fresh process")
    if quick:
        _child(None)  # prime the usual cache (mostly written already by this process)
        cold = figure("import + compile, cold", [], "s", 0,
                      note="skipped in quick mode (takes ~30-60 s)",
                      reason="skipped in --quick mode: a cold compile takes ~30-60 s")
        cache_note = "the inherited numba cache location, primed by one untimed run"
        cached_runs = [_child(None) for _ in range(repeats)]
    else:
        tmp = Path(tempfile.mkdtemp(prefix="edt_numba_cache_"))
        try:
            t_cold, wall_cold = _child(tmp)
            cold = figure("import + compile, cold", [t_cold], "s", 1,
                          note=f"empty NUMBA_CACHE_DIR: everything compiles; {what}",
                          process_wall=[wall_cold])
            cached_runs = [_child(tmp) for _ in range(repeats)]
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        cache_note = "the NUMBA_CACHE_DIR the cold run filled"
    cached = figure("import + compile, cached", [c[0] for c in cached_runs], "s", repeats,
                    target=2.0, note=f"{cache_note}; {what}",
                    process_wall=[c[1] for c in cached_runs])
    return cold, cached




def run_simulator(quick: bool, log) -> dict:
    """The simulator's figures."""
    plan = PLAN["quick" if quick else "full"]
    figures = {}
    log("rhs ...")
    figures["rhs_ns"] = bench_rhs(*plan["rhs"])
    log("step ...")
    figures["step_us"] = bench_step(*plan["step"])
    log("batch step ...")
    figures["batch64_step_per_s"] = bench_batch_step(*plan["batch_step"])
    figures["batch64_step_1thread_per_s"] = bench_batch_step(*plan["batch_step"], threads=1)
    log("batch compiled loop ...")
    figures["batch64_loop_per_s"] = bench_batch_loop(*plan["batch_loop"])
    log("deorbit ...")
    figures["deorbit_s"] = bench_deorbit(*plan["deorbit"], quick=quick)
    log("import + compile (subprocesses) ...")
    figures["import_cold_s"], figures["import_cached_s"] = bench_import(plan["cached"], quick)
    return figures


def run_env(quick: bool, log) -> dict:
    """The env's figures."""
    plan = PLAN["quick" if quick else "full"]
    log("env ...")
    return {"env_single_per_s": bench_env_single(*plan["env_single"]),
            "env_vector64_per_s": bench_env_vector(*plan["env_vector"]),
            "env_v1_tilt_vector64_per_s": bench_env_vector_tilt(*plan["env_vector"])}


def run_agents(quick: bool, log) -> dict:
    """PPO's training throughput."""
    plan = PLAN["quick" if quick else "full"]
    log("PPO training ...")
    return {"ppo_train_per_s": bench_ppo(*plan["ppo"])}
