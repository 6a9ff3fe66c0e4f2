"""Strategy 3's reproduction runs (``scripts/reproduce_optimal.py``, ``scripts/wE_tradeoff.py``):
one full deorbit from the paper's start or from a seeded random start, with its summary,
the solver's counters, wall time and load average."""

from __future__ import annotations

import math
import os
import time

import numpy as np

from baselines.optimal.strategy import DEFAULT_NODES, OPTIMAL_DEORBIT_WEIGHT, OptimalStrategy
from baselines.paper import DIRECT_TABLES, STRATEGY_3_DAYS
from edt_gym import Environment, InitialLibration, InitialOrbit, Settings, Simulator
from edt_gym.constants import MU_EARTH, R_EARTH
from edt_gym.simulator import field_end_seconds

CHI = 18.0
PAPER_S3 = STRATEGY_3_DAYS
PAPER_S2_CHI18 = {inc: t["signed"][18] for inc, t in DIRECT_TABLES.items()}
PAPER_S1_CHI18 = {inc: t["constant"][18] for inc, t in DIRECT_TABLES.items()}
INCLINATIONS = (44.0, 65.0)


SOLVERS = {"fast": True, "legacy": False}
RANDOM_SEED = 10


def random_starts(n, seed=RANDOM_SEED):
    """n seeded random starts (dicts of the drawn numbers), the same for every solver."""
    rng = np.random.default_rng(seed)
    out = []
    for r in rng.uniform(size=(n, 8)):
        out.append({"pitch_deg": -10 + 20 * r[0], "roll_deg": -10 + 20 * r[1],
                    "pitch_rate_nd": -0.2 + 0.4 * r[2], "roll_rate_nd": -0.2 + 0.4 * r[3],
                    "u_deg": 360 * r[4], "greenwich_deg": 360 * r[5],
                    "epoch_days": 100 * r[6], "f107": 70 + 80 * r[7]})
    return out


def start_parameters(inclination_deg, start=None):
    """Simulator keyword arguments of the paper's start (start None) or a random one."""
    if start is None:
        return {"orbit": InitialOrbit(inclination_deg=inclination_deg),
                "environment": Environment()}
    a = R_EARTH + 500.0e3
    n = math.sqrt(MU_EARTH / a**3)
    epoch = np.datetime64("2024-01-01T00:00:00", "s") + np.timedelta64(
        int(round(start["epoch_days"] * 86400)), "s")
    env = Environment(epoch=str(epoch), f107=start["f107"], f107a=start["f107"], ap=5.0,
                      greenwich_angle_deg=start["greenwich_deg"])
    return {"orbit": InitialOrbit(inclination_deg=inclination_deg,
                                  true_anomaly_deg=start["u_deg"]),
            "libration": InitialLibration(pitch_deg=start["pitch_deg"],
                                          roll_deg=start["roll_deg"],
                                          pitch_rate=start["pitch_rate_nd"] * n,
                                          roll_rate=start["roll_rate_nd"] * n),
            "environment": env}


def run_strategy3(inclination_deg, deorbit_weight=OPTIMAL_DEORBIT_WEIGHT,
                  n_nodes=DEFAULT_NODES, max_days=365.0, record_interval=60.0,
                  dipole=None, warm_start=True, solver="fast", start=None,
                  n_intervals=None):
    """One full strategy-3 deorbit; returns a dict (summary, strategy counters, wall time,
    load average, history arrays). start: None (the paper's) or a :func:`random_starts`
    entry; max_days is cut to the field model's span."""
    sim = Simulator(settings=Settings(), **start_parameters(inclination_deg, start))
    max_days = min(max_days, field_end_seconds(sim.environments[0]) / 86400.0 - 0.01)
    strat = OptimalStrategy(deorbit_weight=deorbit_weight, n_nodes=n_nodes, dipole=dipole,
                            warm_start=warm_start, fast=SOLVERS[solver],
                            n_intervals=n_intervals)
    strat.attach(sim)  # builds (or loads) the problem before the clock starts
    load = os.getloadavg()
    start_clock = time.perf_counter()
    res = sim.run_deorbit(strat, max_days=max_days, record_interval=record_interval,
                          progress=False)
    wall = time.perf_counter() - start_clock
    return {"inclination_deg": inclination_deg, "solver": solver, "start": start,
            "summary": res.summary(0), "strategy": strat.summary(), "wall_seconds": wall,
            "load_average_start": list(load), "load_average_end": list(os.getloadavg()),
            "history": {k: np.asarray(v) for k, v in res.history[0].items()}}
