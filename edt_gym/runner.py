"""Full runs of a ``Simulator`` under a control law: compiled control laws (the direct
strategies, which never leave compiled code) or any Python policy called once per control
period. Both record a decimated history and return a ``DeorbitResult``."""

from __future__ import annotations

import math
import sys

import numpy as np

from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core import layout as L
from edt_gym.results import DeorbitResult, deorbit_result


def _broadcast_controls(control, n):
    controls = list(control) if isinstance(control, (list, tuple)) else [control] * n
    if len(controls) != n:
        raise ValueError(f"control has {len(controls)} entries but the batch has {n} systems")
    for c in controls:
        if not hasattr(c, "control_row"):
            raise ValueError(f"control {c!r} has neither control_row() nor is it a "
                             "callable policy(simulator) -> currents")
    return np.array([c.control_row() for c in controls], dtype=float)


def run_deorbit(sim, control, max_days: float = 365.0, record_interval: float = 600.0,
                progress: bool = True, chunk_days: float = 2.0,
                until_field_end: bool = False) -> DeorbitResult:
    """``Simulator.run_deorbit`` (see there)."""
    check = float(max_days)
    if not math.isfinite(check) or check <= 0:
        raise ValueError(f"max_days = {max_days!r} must be finite and > 0")
    if not np.all(sim.running):
        done = int(np.flatnonzero(~sim.running)[0])
        raise ValueError(f"system {done} has already finished a run (goal, tumble or end "
                         "time); call reset() before run_deorbit()")
    period = sim.settings.control_period
    t0 = sim.time
    t_end = t0 + max_days * SECONDS_PER_DAY
    if until_field_end:
        # The last whole control period inside each system's span.
        t_end = np.minimum(t_end, t0 + np.floor((sim.field_end - t0) / period) * period)
    else:
        sim.check_field_span(t_end, "max_days")
    record_every = max(1, int(round(record_interval / period)))
    python_policy = callable(control) and not hasattr(control, "control_row")
    if python_policy:
        sim.set_control(None)
        periods_per_chunk = 1
    else:
        sim.set_control(_broadcast_controls(control, sim.n))
        periods_per_chunk = max(1, int(round(chunk_days * SECONDS_PER_DAY / period)))
    sim.set_end_time(t_end)
    n_chunk_rec = periods_per_chunk // record_every + 1
    pieces = [[] for _ in range(sim.n)]
    bar = _progress(progress, max_days)
    hist = np.full((sim.n, n_chunk_rec, L.N_HIST), np.nan)
    n_rec = np.zeros(sim.n, dtype=np.int64)
    period_index = 0
    last_bar = -1.0
    try:
        while np.any(sim.running):
            if python_policy:
                currents = np.asarray(control(sim), dtype=float)
                if currents.shape not in ((sim.n,), ()):
                    raise ValueError(f"the policy returned currents of shape "
                                     f"{currents.shape}; expected ({sim.n},)")
                record = period_index % record_every == 0
                sim.advance(1, 1 if record else 0, hist, n_rec, currents=currents)
                period_index += 1
            else:
                sim.advance(periods_per_chunk, record_every, hist, n_rec)
            for i in range(sim.n):
                if n_rec[i]:
                    pieces[i].append(hist[i, :n_rec[i]].copy())
            days = float(np.max(sim.time - t0)) / SECONDS_PER_DAY
            if bar is not None and (days - last_bar >= 0.5 or not python_policy):
                bar.n = days
                bar.set_postfix(running=f"{int(sim.running.sum())}/{sim.n}")
                bar.refresh()
                last_bar = days
    finally:
        sim.set_control(None)
        sim.set_end_time(math.inf)
        if bar is not None:
            bar.close()
    history = []
    for i in range(sim.n):
        rec = np.concatenate(pieces[i]) if pieces[i] else np.zeros((0, L.N_HIST))
        history.append({
            "time_days": rec[:, L.H_TIME] / SECONDS_PER_DAY,
            "a_osc": rec[:, L.H_A_OSC], "a_mean": rec[:, L.H_A_MEAN],
            "theta": rec[:, L.H_THETA], "phi": rec[:, L.H_PHI],
            "current": rec[:, L.H_CURRENT], "emf": rec[:, L.H_EMF],
        })
    result = deorbit_result(np.array(sim.run_record), np.array(sim.readout()), t0, history)
    # Stopped by the field model's span before its day limit, the goals not both reached.
    result.field_span_end = (sim.time >= t_end - 1e-6) & (t_end < t0 + max_days *
                                                          SECONDS_PER_DAY - 1e-6) & \
        ~(sim.goal_reached & sim.goal_reached_mean) & ~sim.tumbled
    return result


def _progress(enabled, total_days):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=float(total_days), unit="day", file=sys.stderr,
                bar_format="{l_bar}{bar}| {n:.1f}/{total:.0f} days [{elapsed}{postfix}]")
