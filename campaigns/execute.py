"""One campaign task: a chunk of starts of one policy and one case, flown together on one
batched ``Simulator`` to the goal by both definitions (or a tumble, or the day limit).

- compiled control laws (the direct strategies, the rigid reference) never leave
  compiled code;
- a Python policy on the simulator (strategy 3) is called once per control period;
- a ``predict`` policy (trained agents) gets the observations of the running systems as
  one (n, N_OBS) batch per control period (VecNormalize statistics applied in batch).

Systems that finish drop out of the batch (the kernels skip them, the policy no longer
sees them). Each run becomes a row: the policy, the case, the drawn start, every metric.
"""

from __future__ import annotations

import math
import time

import numpy as np

from campaigns.policies import build, describe
from campaigns.starts import Case, draw_starts, simulator_of
from edt_gym.actions import action_currents
from edt_gym.core.layout import O_EMF
from edt_gym.observation import (
    N_OBS,
    N_OBS_V1,
    observe_features,
    observe_readout,
    static_features,
)
from edt_gym.params import Settings

METRICS = ("days_goal_osculating", "days_goal_mean", "tumbled", "days_tumble",
           "max_abs_theta_deg", "max_abs_phi_deg", "peak_libration_deg", "J", "J_libration",
           "J_deorbit", "on_fraction", "lorentz_work", "days_simulated", "field_span_end")


class PredictPolicy:
    """A ``predict`` policy as a Python policy on a Simulator: one batched call on the
    observations of the running systems per control period; actions are the current
    over each system's I_max, in the policy's action frame (``edt_gym.actions``). A
    policy with ``n_obs = N_OBS_V1`` gets EDTDeorbit-v1's observation, its static entries
    from each system's design (``drops``: the drop from the start to the goal [m])."""

    def __init__(self, policy, n: int, sim=None, drops=None):
        self.policy = policy
        self.frame = getattr(policy, "action_frame", "current")
        width = getattr(policy, "n_obs", N_OBS)
        self.obs = np.zeros((n, width), dtype=np.float32)
        self.static = None
        if width == N_OBS_V1:
            if sim is None or drops is None:
                raise ValueError("a v1 policy needs the simulator and the drops to the goal")
            self.static = np.array([static_features(s, e, d) for s, e, d in
                                    zip(sim.systems, sim.environments, drops)])

    def __call__(self, sim) -> np.ndarray:
        readout = sim.readout()
        observe_readout(readout, self.obs)
        if self.static is not None:
            observe_features(readout, self.static, self.obs)
        running = sim.running
        currents = np.zeros(sim.n)
        if running.any():
            action, _ = self.policy.predict(self.obs[running], None, None, True)
            currents[running] = action_currents(
                np.asarray(action, dtype=np.float64).reshape(-1), sim.max_current[running],
                readout[running, O_EMF], self.frame, self.obs[running])
        return currents


def run_task(task: dict) -> list[dict]:
    """Rows of one task: {"policy": spec, "case": Case dict, "distribution", "seed",
    "indices": start indices, "max_days"}."""
    start = time.perf_counter()
    case = Case.from_dict(task["case"])
    desc = describe(task["policy"])
    policy = build(task["policy"], case.max_current)
    _single_threaded()
    starts = draw_starts(task["distribution"], task["seed"], task["indices"], case)
    rigid = bool(getattr(policy, "requires_rigid_tether", False))
    sim = simulator_of(starts, Settings(rigid_tether=rigid))
    if hasattr(policy, "attach"):  # it reads the simulator beyond the observation
        policy.attach(sim)
    if hasattr(policy, "control_row"):
        control = policy
    elif hasattr(policy, "predict") and not callable(policy):
        control = PredictPolicy(policy, sim.n, sim, [s.drop for s in starts])
    else:
        control = policy
    result = sim.run_deorbit(control, max_days=float(task["max_days"]), progress=False,
                             until_field_end=True)
    wall = time.perf_counter() - start
    extra = policy.summary() if hasattr(policy, "summary") else {}
    rows = []
    for j, s in enumerate(starts):
        m = result.summary(j)
        m["peak_libration_deg"] = max(m["max_abs_theta_deg"], m["max_abs_phi_deg"])
        m["field_span_end"] = bool(result.field_span_end[j])
        rows.append({"policy": desc.spec, "label": desc.label, "family": desc.family,
                     "parameter": desc.parameter, "case": case.label,
                     "inclination_deg": case.inclination_deg,
                     "distribution": task["distribution"], "seed": int(task["seed"]),
                     "start": s.index, **s.values, **{k: m[k] for k in METRICS},
                     "wall_seconds": wall / len(starts), "task_wall_seconds": wall,
                     "task_size": len(starts), "status": "ok", "error": None,
                     "policy_summary": _summary_text(extra)})
    return rows


def failed_rows(task: dict, error: str) -> list[dict]:
    """The rows of a task that failed twice: every metric empty, the error named."""
    case = Case.from_dict(task["case"])
    try:
        desc = describe(task["policy"])
        label, family, parameter = desc.label, desc.family, desc.parameter
    except ValueError:
        label, family, parameter = task["policy"], "unknown", None
    return [{"policy": task["policy"], "label": label, "family": family,
             "parameter": parameter, "case": case.label,
             "inclination_deg": case.inclination_deg, "distribution": task["distribution"],
             "seed": int(task["seed"]), "start": int(k),
             **{m: (False if m in ("tumbled", "field_span_end") else math.nan)
                for m in METRICS},
             "wall_seconds": math.nan, "task_wall_seconds": math.nan,
             "task_size": len(task["indices"]), "status": "failed", "error": error,
             "policy_summary": None}
            for k in task["indices"]]


def _summary_text(summary: dict) -> str | None:
    if not summary:
        return None
    import json

    from edt_gym.io import json_safe

    return json.dumps(json_safe(summary))


def _single_threaded():
    """One task per core: no thread pools of its own (torch)."""
    import sys

    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)
