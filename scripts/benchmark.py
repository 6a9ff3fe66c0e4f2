#!/usr/bin/env python
"""Benchmark the simulator: the right-hand side, one control step, batches of 64, a full
deorbit, and import-plus-compile time (cold and from numba's cache).

Every figure is the median over a stated number of repeats, each timed with
``time.perf_counter`` after the kernels have been compiled (warm-up runs are not
timed); the table shows each figure beside its target. Writes the figures and a
description of the machine as JSON.

    python scripts/benchmark.py                      # full run, ~2 minutes with the cold compile
    python scripts/benchmark.py --quick              # smoke mode: short runs, no cold compile
    python scripts/benchmark.py --out results/benchmark.json
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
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
from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core.dynamics import rhs
from edt_gym.core.propagate import coefficients_at, sample_segment

REPO = Path(__file__).resolve().parents[1]

# Timed work per mode: (calls or days per repeat, repeats).
PLAN = {
    "full": {
        "rhs": (100_000, 7),
        "step": (500, 7),
        "batch_step": (50, 7),
        "batch_loop": (1.0, 3),  # simulated days
        "deorbit": (365.0, 3),  # max days
        "env_single": (3000, 5),
        "env_vector": (100, 5),
        "ppo": (30.0, 3),
        "cached": 3,
    },
    "quick": {
        "rhs": (100_000, 3),
        "step": (100, 3),
        "batch_step": (10, 3),
        "batch_loop": (0.05, 2),
        "deorbit": (5.0, 2),
        "env_single": (300, 2),
        "env_vector": (10, 2),
        "ppo": (5.0, 1),
        "cached": 3,
    },
}
BATCH = 64
CHI_DEG = 18.0
STEP_CURRENT = 0.05  # [A]
# Variables that change how the parallel kernel behaves (recorded when set).
THREAD_VARIABLES = ("NUMBA_NUM_THREADS", "NUMBA_THREADING_LAYER", "OMP_NUM_THREADS",
                    "OMP_WAIT_POLICY", "NUMBA_CACHE_DIR")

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


# ------------------------------------------------------------------------- machine


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine() -> dict:
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        usable = os.cpu_count()
    return {
        "cpu_model": cpu_model(),
        "cores": os.cpu_count(),
        "cores_usable": usable,
        "numba_threads": nb.get_num_threads(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": nb.__version__,
        "platform": platform.platform(),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "load_average_start": list(os.getloadavg()),
        "environment": {k: os.environ[k] for k in THREAD_VARIABLES if k in os.environ},
    }


# ------------------------------------------------------------------------- figures


def figure(label, samples, unit, repeats, target=None, better="lower", note="", **extra):
    """A figure: the median of samples, compared with its target (None = no target)."""
    value = statistics.median(samples) if samples else None
    met = None
    if target is not None and value is not None:
        met = value <= target if better == "lower" else value >= target
    out = {"label": label, "value": value, "unit": unit, "repeats": repeats,
           "samples": list(samples), "target": target,
           "target_is": "max" if better == "lower" else "min", "met": met, "note": note}
    out.update(extra)
    return out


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
    sim = Simulator()
    y = sim.states[0].copy()
    # A librating tether (well away from zero and from subnormal floats).
    y[6], y[7], y[8], y[9] = 0.1, 0.05, 1e-4, -5e-5
    prm = sim.params[0].copy()
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    bn = np.zeros((4, 3))
    coefficients_at(0.0, prm, sim.field.epochs, sim.field.g, sim.field.h, gc, hc)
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


def bench_step(n, repeats):
    sim = Simulator()
    sim.step(STEP_CURRENT)  # compile
    samples = []
    for _ in range(repeats):
        sim.reset()
        sim.step(STEP_CURRENT)
        t = time.perf_counter()
        for _ in range(n):
            sim.step(STEP_CURRENT)
        samples.append((time.perf_counter() - t) / n * 1e6)
    return figure("Simulator().step(0.05), one 60 s step", samples, "us/step", repeats,
                  target=20.0, note=f"{n} consecutive steps per repeat after reset()")


def bench_env_single(n, repeats):
    """EDTDeorbit-v0 through gym.make (with its wrappers), zero current, resets included."""
    import gymnasium as gym

    import edt_gym  # noqa: F401  (registers the env)

    env = gym.make("EDTDeorbit-v0")
    env.reset(seed=0)
    action = np.zeros(1, dtype=np.float32)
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


def bench_env_vector(n, repeats):
    """gym.make_vec("EDTDeorbit-v0", num_envs=64): the native batched VectorEnv."""
    import gymnasium as gym

    import edt_gym  # noqa: F401

    env = gym.make_vec("EDTDeorbit-v0", num_envs=BATCH)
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
    return figure(f"vector env, {BATCH} envs (make_vec)", samples, "env-steps/s", repeats,
                  target=100_000.0, better="higher", note=f"{n} steps of {BATCH} per repeat")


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
    sim = Simulator(n_systems=BATCH)
    currents = np.linspace(-0.1, 0.1, BATCH)
    old = nb.get_num_threads()
    if threads is not None:
        nb.set_num_threads(threads)
    try:
        sim.step(currents)  # compile
        samples = []
        for _ in range(repeats):
            sim.reset()
            sim.step(currents)
            t = time.perf_counter()
            for _ in range(n):
                sim.step(currents)
            samples.append(BATCH * n / (time.perf_counter() - t))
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


# ------------------------------------------------------------------------- output


def _clean(x):
    """JSON-safe: non-finite floats become null."""
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def _fmt(v):
    if v is None:
        return "-"
    if abs(v) >= 1e4:
        return f"{v:,.0f}"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.3g}"


def table(figures) -> str:
    rows = [("figure", "median", "unit", "target", "met", "n")]
    for f in figures.values():
        target = "-" if f["target"] is None else \
            ("<= " if f["target_is"] == "max" else ">= ") + _fmt(f["target"])
        met = {True: "yes", False: "NO", None: "-"}[f["met"]]
        rows.append((f["label"], _fmt(f["value"]), f["unit"], target, met, str(f["repeats"])))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = []
    for j, r in enumerate(rows):
        lines.append("  ".join(c.ljust(w) if i in (0, 2) else c.rjust(w)
                               for i, (c, w) in enumerate(zip(r, widths))))
        if j == 0:
            lines.append("-" * len(lines[0]))
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "results" / "benchmark.json",
                        help="JSON output (default results/benchmark.json)")
    parser.add_argument("--quick", action="store_true",
                        help="smoke mode: short runs, 5-day deorbit, no cold compile")
    args = parser.parse_args(argv)
    mode = "quick" if args.quick else "full"
    plan = PLAN[mode]
    info = machine()

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    figures = {}
    log(f"benchmark ({mode} mode) on {info['cpu_model']}, {info['cores']} cores")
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
    figures["deorbit_s"] = bench_deorbit(*plan["deorbit"], quick=args.quick)
    log("env ...")
    figures["env_single_per_s"] = bench_env_single(*plan["env_single"])
    figures["env_vector64_per_s"] = bench_env_vector(*plan["env_vector"])
    log("PPO training ...")
    figures["ppo_train_per_s"] = bench_ppo(*plan["ppo"])
    log("import + compile (subprocesses) ...")
    figures["import_cold_s"], figures["import_cached_s"] = bench_import(plan["cached"],
                                                                        args.quick)
    info["load_average_end"] = list(os.getloadavg())
    try:
        info["numba_threading_layer"] = nb.threading_layer()
    except ValueError:  # no parallel kernel ran
        info["numba_threading_layer"] = None

    d = figures["deorbit_s"]
    print(f"\nedt_gym benchmark, {mode} mode, {info['date']}")
    print(f"{info['cpu_model']}, {info['cores']} cores ({info['cores_usable']} usable, "
          f"{info['numba_threads']} numba threads, {info['numba_threading_layer']}), "
          f"Python {info['python']}, numpy {info['numpy']}, numba {info['numba']}")
    print("load average at start / end: "
          + " / ".join(", ".join(f"{x:.2f}" for x in info[k])
                       for k in ("load_average_start", "load_average_end")))
    print("medians over n repeats, after JIT compilation\n")
    print(table(figures))
    print(f"\ndeorbit: {d['days_simulated']:.2f} days simulated; goal reached (osculating a) "
          f"after {d['deorbit_days_osculating']:.2f} days, (revolution mean) after "
          f"{d['deorbit_days_mean']:.2f} days; tumbled: {d['tumbled']}")
    for key, f in figures.items():
        if f["note"]:
            print(f"  {key}: {f['note']}")

    out = {"benchmark": "edt_gym", "mode": mode, "machine": info, "figures": figures}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(_clean(out), indent=2) + "\n")
    print(f"\nwrote {args.out}")
    return 0


# ------------------------------------------------------------------------- strategy 3
# The optimal-strategy section (baselines/optimal/); run with --optimal. Figures: building
# the problem (generate + compile C into an empty cache, and loading it from the cache), a
# one-orbit LG solve (N = 50) cold and warm, and a full strategy-3 deorbit at 44 deg
# (w_E default) with its time split into IPOPT solves and the per-period loop. Each figure
# records the load average around it. Written to runs/benchmark_optimal.json by default.
#
#     python scripts/benchmark.py --optimal                   # fast solver, ~2 minutes
#     python scripts/benchmark.py --optimal --solver legacy   # the legacy solver, ~6 minutes
#     python scripts/benchmark.py --optimal --quick           # smoke: 1-day deorbit

OPTIMAL_TARGETS = {"warm": 0.01, "deorbit": 30.0}  # [s], issue 10
OPTIMAL_BUILD_CHILD = """\
import sys, time
t = time.perf_counter()
from baselines.optimal import LibrationOCP
ocp = LibrationOCP(fast={fast})
print(time.perf_counter() - t, ocp.compiled)
"""


def _load():
    return [round(x, 2) for x in os.getloadavg()]


def bench_optimal_build(fast, quick):
    """Problem construction in a fresh process: into an empty compiled-code cache (the
    once-per-machine generate + compile) and from the filled one."""
    if not fast or quick:  # the compile alone takes tens of seconds
        return None
    out = {}
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, EDT_GYM_CACHE_DIR=cache,
                   PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
        for name, runs in (("cold", 1), ("cached", 3)):
            samples, load = [], _load()
            for _ in range(runs):
                proc = subprocess.run([sys.executable, "-c", OPTIMAL_BUILD_CHILD.format(
                    fast=fast)], env=env, capture_output=True, text=True, check=True)
                samples.append(float(proc.stdout.split()[0]))
            out[name] = (samples, load, _load())
    cold, cached = out["cold"], out["cached"]
    return (figure("strategy 3: build the problem, empty cache (generate + gcc)", cold[0],
                   "s", len(cold[0]), load_average=[cold[1], cold[2]],
                   note="once per machine and mesh shape"),
            figure("strategy 3: build the problem, from the cache", cached[0], "s",
                   len(cached[0]), load_average=[cached[1], cached[2]],
                   note="includes importing baselines.optimal and CasADi"))


def bench_optimal_solve(repeats, fast):
    """One-orbit solves: cold (from the constant-state guess) and warm (from the previous
    orbit's solution, primal and multipliers, with the Earth turned by one orbit's worth),
    as in a receding-horizon run."""
    from baselines.optimal import LibrationOCP, horizon_context, sim_nondimensional_state
    from edt_gym import InitialOrbit

    sim = Simulator(orbit=InitialOrbit(inclination_deg=44.0))
    ocp = LibrationOCP(fast=fast)
    ctx = horizon_context(sim, ocp.dipole, 0.25)
    x0 = sim_nondimensional_state(sim)
    ocp.solve(x0, ctx)  # warm-up (first call allocations)
    load = _load()
    cold, cold_cpu = [], []
    for k in range(repeats):
        c0 = time.process_time()
        cold.append(ocp.solve(x0 + np.array([0.01 * k, -0.01 * k, 0.0, 0.0]), ctx).wall)
        cold_cpu.append(time.process_time() - c0)
    load_cold = [load, _load()]
    sol = ocp.solve(x0, ctx)
    warm, warm_cpu, iters = [], [], []
    for k in range(repeats + 1):
        c = ctx.copy()
        c[2] += 0.42 * (k + 1)  # the Earth turns about 24 deg per orbit
        c0 = time.process_time()
        sol = ocp.solve(sol.end_state, c, warm=sol)
        if k:  # the first warm solve may also build the warm solver
            warm_cpu.append(time.process_time() - c0)
            warm.append(sol.wall)
            iters.append(sol.iterations)
    label = "fast" if fast else "legacy"
    return (figure(f"strategy 3: one-orbit solve, cold (N = 50, {label})", cold, "s",
                   repeats, load_average=load_cold, cpu_median=statistics.median(cold_cpu)),
            figure(f"strategy 3: one-orbit solve, warm (N = 50, {label})", warm, "s",
                   repeats, target=OPTIMAL_TARGETS["warm"],
                   median_iterations=statistics.median(iters),
                   cpu_median=statistics.median(warm_cpu),
                   load_average=[load_cold[1], _load()]))


def bench_optimal_deorbit(max_days, repeats, fast):
    """A full strategy-3 deorbit at 44 deg (w_E default, N = 50), problem build excluded;
    the wall time split into the IPOPT solves and the rest (the per-period loop: the
    simulator's step and properties, the clocks, the tracking law)."""
    from baselines.optimal import OptimalStrategy
    from edt_gym import InitialOrbit

    samples, extra, loads, cpu = [], {}, [], []
    for _ in range(repeats):
        sim = Simulator(orbit=InitialOrbit(inclination_deg=44.0))
        strat = OptimalStrategy(fast=fast).attach(sim)
        load = _load()
        t, c = time.perf_counter(), time.process_time()
        res = sim.run_deorbit(strat, max_days=max_days, progress=False)
        wall = time.perf_counter() - t
        # CPU time beside the wall: on a shared machine it shows what contention added.
        cpu.append(time.process_time() - c)
        samples.append(wall)
        loads.append([load, _load()])
        s = strat.summary()
        periods = s["n_periods"]
        extra = {"days_goal_osculating": float(res.days_goal_osculating[0]),
                 "days_simulated": float(res.days_simulated[0]),
                 "max_abs_theta_deg": float(res.max_abs_theta_deg[0]),
                 "max_abs_phi_deg": float(res.max_abs_phi_deg[0]),
                 "n_solves": s["n_solves"], "n_failures": s["n_failures"],
                 "solve_wall_total": s["solve_wall_total"],
                 "solve_wall_median": s["solve_wall_median"],
                 "solve_iterations_median": s["solve_iterations_median"],
                 "loop_wall": wall - s["solve_wall_total"], "n_periods": periods,
                 "loop_us_per_period": 1e6 * (wall - s["solve_wall_total"]) / max(periods, 1)}
    label = "fast" if fast else "legacy"
    return figure(f"strategy 3: deorbit at 44 deg ({max_days:g} days max, {label})", samples,
                  "s", repeats, target=OPTIMAL_TARGETS["deorbit"] if max_days >= 365 else None,
                  load_average=loads, cpu_seconds=cpu, **extra)


def main_optimal(argv=None) -> int:
    parser = argparse.ArgumentParser(description="strategy-3 benchmark (--optimal)")
    parser.add_argument("--out", type=Path, default=REPO / "runs" / "benchmark_optimal.json",
                        help="JSON output (default runs/benchmark_optimal.json)")
    parser.add_argument("--quick", action="store_true", help="1-day deorbit, 3 solves each")
    parser.add_argument("--solver", choices=("fast", "legacy"), default="fast")
    parser.add_argument("--repeats", type=int, default=None,
                        help="full deorbits to time (default 3; quick: 1)")
    args = parser.parse_args(argv)
    fast = args.solver == "fast"
    info = machine()
    figures = {}
    print("strategy 3: problem build ...", file=sys.stderr, flush=True)
    build = bench_optimal_build(fast, args.quick)
    if build is not None:
        figures["optimal_build_cold_s"], figures["optimal_build_cached_s"] = build
    print("strategy 3: solves ...", file=sys.stderr, flush=True)
    figures["optimal_solve_cold_s"], figures["optimal_solve_warm_s"] = \
        bench_optimal_solve(3 if args.quick else 30, fast)
    print("strategy 3: deorbit ...", file=sys.stderr, flush=True)
    repeats = args.repeats or (1 if args.quick else 3)
    figures["optimal_deorbit_s"] = bench_optimal_deorbit(1.0 if args.quick else 365.0,
                                                         repeats, fast)
    info["load_average_end"] = list(os.getloadavg())
    print(table(figures))
    d = figures["optimal_deorbit_s"]
    print(f"deorbit: CPU {statistics.median(d['cpu_seconds']):.1f} s, "
          f"{d['days_goal_osculating']:.2f} days, {d['n_solves']} solves "
          f"({d['solve_wall_total']:.1f} s, median {d['solve_wall_median'] * 1e3:.1f} ms, "
          f"{d['solve_iterations_median']:g} iterations), loop {d['loop_wall']:.1f} s "
          f"({d['loop_us_per_period']:.0f} us per period); load {info['load_average_end']}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(_clean({"mode": "quick" if args.quick else "full", "solver": args.solver,
                          "machine": info, "figures": figures}), f, indent=1)
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    if "--optimal" in sys.argv[1:]:  # strategy 3's figures (section above)
        sys.exit(main_optimal([a for a in sys.argv[1:] if a != "--optimal"]))
    sys.exit(main())
