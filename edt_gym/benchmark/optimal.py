"""``edt-gym benchmark optimal``: strategy 3 (``baselines.optimal``). Figures: building the
problem (generate and compile C into an empty cache, and loading it from the cache), a
one-orbit LG solve (N = 50) cold and warm, and a full strategy-3 deorbit at 44 deg (w_E
default) with its time split into the IPOPT solves and the per-period loop; the periodic
planner's re-plan and its wall time per simulated day (round 29's plan without the repeat too,
on the dipole and on the IGRF field). Each figure
records the load average around it; the deorbit records its CPU time beside its wall time
(on a shared machine the difference is other processes' work)."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from edt_gym import Simulator
from edt_gym.benchmark.harness import figure

_ROOT = Path(__file__).resolve().parents[2]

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
                   PYTHONPATH=os.pathsep.join([str(_ROOT), os.environ.get("PYTHONPATH", "")]))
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


def bench_planner(days, repeats, spec="planner", title="periodic planner"):
    """The periodic planner (``baselines.optimal.planner``, its defaults, or the policy
    ``spec``) behind the switch at chi 45 cap 45, flying one strong-current system (600 kg /
    1 kg, 0.3 A, 20 deg) for ``days``: its re-plans' median wall time (the samples: the
    median of each repeat) and the wall time per simulated day, the compile excluded (a
    short warm-up flight first)."""
    from campaigns.execute import PredictPolicy
    from campaigns.policies import build
    from edt_gym import InitialOrbit, TetherSystem

    def flight(max_days):
        sim = Simulator(system=TetherSystem(sub_mass=1.0, max_current=0.3),
                        orbit=InitialOrbit(inclination_deg=20.0))
        policy = build(spec, 0.3)
        policy.attach(sim)
        t, c = time.perf_counter(), time.process_time()
        sim.run_deorbit(PredictPolicy(policy, 1, sim, [50.0e3]), max_days=max_days,
                        progress=False)
        return time.perf_counter() - t, time.process_time() - c, policy.summary(), sim

    flight(0.02)  # compiles the NLP on an empty cache, loads it otherwise
    solves, days_wall, cpu, loads, extra = [], [], [], [], {}
    for _ in range(repeats):
        load = _load()
        wall, used, summary, sim = flight(days)
        simulated = float(sim.time[0]) / 86400.0
        solves.append(summary["solve_wall_median"])
        days_wall.append(wall / simulated)
        cpu.append(used / simulated)
        loads.append([load, _load()])
        extra = {"n_solves": summary["n_solves"], "n_failures": summary["n_failures"],
                 "solve_iterations_median": summary["solve_iterations_median"],
                 "days_simulated": simulated}
    return (figure(f"{title}: one re-plan (32 segments an orbit, two orbits)", solves,
                   "s", repeats, load_average=loads, **extra),
            figure(f"{title}: one simulated day behind the switch", days_wall, "s",
                   repeats, load_average=loads, cpu_seconds_per_day=cpu))


def run_optimal(quick: bool, log, solver: str = "fast") -> dict:
    """Strategy 3's figures with the fast (default) or the legacy solver."""
    if solver not in ("fast", "legacy"):
        raise ValueError(f"solver must be 'fast' or 'legacy', got {solver!r}")
    fast = solver == "fast"
    figures = {}
    log("strategy 3: problem build ...")
    build = bench_optimal_build(fast, quick)
    if build is not None:
        figures["optimal_build_cold_s"], figures["optimal_build_cached_s"] = build
    log("strategy 3: solves ...")
    figures["optimal_solve_cold_s"], figures["optimal_solve_warm_s"] = \
        bench_optimal_solve(3 if quick else 30, fast)
    log("strategy 3: deorbit ...")
    figures["optimal_deorbit_s"] = bench_optimal_deorbit(1.0 if quick else 365.0,
                                                         1 if quick else 3, fast)
    planner_days, planner_repeats = (0.1, 1) if quick else (1.0, 3)
    log("periodic planner: one day behind the switch ...")
    figures["planner_solve_s"], figures["planner_day_s"] = bench_planner(
        planner_days, planner_repeats)
    # Round 52: the same plan on the dipole and on the simulator's IGRF field (its table
    # of the field at every node, built at each re-plan, is the difference).
    log("periodic planner without the repeat, on the dipole and on the IGRF field ...")
    for key, spec in (("planner_end_energy", "planner:35:30"),
                      ("planner_end_energy_igrf", "planner:35:30:2:igrf")):
        figures[f"{key}_solve_s"], figures[f"{key}_day_s"] = bench_planner(
            planner_days, planner_repeats, spec, f"planner {spec}")
    d = figures["optimal_deorbit_s"]
    log(f"strategy 3 deorbit: CPU {statistics.median(d['cpu_seconds']):.1f} s, "
        f"{d['days_goal_osculating']:.2f} days, {d['n_solves']} solves "
        f"({d['solve_wall_total']:.1f} s, median {d['solve_wall_median'] * 1e3:.1f} ms, "
        f"{d['solve_iterations_median']:g} iterations), loop {d['loop_wall']:.1f} s "
        f"({d['loop_us_per_period']:.0f} us per period)")
    return figures
