"""The outcome of ``Simulator.run_deorbit``."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core import layout as L


@dataclass
class DeorbitResult:
    """Outcome of ``Simulator.run_deorbit``, one entry per system (times in days)."""

    days_goal_osculating: np.ndarray
    """First time the osculating a reached the goal (NaN if never)."""
    days_goal_mean: np.ndarray
    """Middle of the first revolution whose mean a reached the goal (NaN if never)."""
    tumbled: np.ndarray
    days_tumble: np.ndarray
    max_abs_theta_deg: np.ndarray
    max_abs_phi_deg: np.ndarray
    on_fraction: np.ndarray
    """Fraction of the run's time with a nonzero current."""
    days_simulated: np.ndarray
    lorentz_work: np.ndarray
    """[J] integral of F_L . v_rel (negative: work that deorbits)."""
    j_libration: np.ndarray
    """The libration part of the paper's index J = integral of f_F d nu, up to the
    osculating goal (to the end of the run where it was not reached)."""
    j_deorbit: np.ndarray
    """The deorbit part of J (negative while the current deorbits), likewise."""
    j_hinge: np.ndarray
    """The integral of the hinge's libration excess, likewise."""
    history: list = field(default_factory=list)
    """Per system a dict of arrays: time_days, a_osc, a_mean, theta, phi, current, emf."""
    field_span_end: np.ndarray | None = None
    """(N,) bool: the run stopped at the end of the field model's span (with
    ``until_field_end``) before reaching both goals."""

    @property
    def j(self) -> np.ndarray:
        """J = j_libration + j_deorbit."""
        return self.j_libration + self.j_deorbit

    def summary(self, i: int = 0) -> dict:
        """System i's figures as plain Python numbers (NaN where undefined)."""
        return {
            "days_goal_osculating": float(self.days_goal_osculating[i]),
            "days_goal_mean": float(self.days_goal_mean[i]),
            "tumbled": bool(self.tumbled[i]),
            "days_tumble": float(self.days_tumble[i]),
            "max_abs_theta_deg": float(self.max_abs_theta_deg[i]),
            "max_abs_phi_deg": float(self.max_abs_phi_deg[i]),
            "on_fraction": float(self.on_fraction[i]),
            "days_simulated": float(self.days_simulated[i]),
            "lorentz_work": float(self.lorentz_work[i]),
            "J": float(self.j[i]), "J_libration": float(self.j_libration[i]),
            "J_deorbit": float(self.j_deorbit[i]), "J_hinge": float(self.j_hinge[i]),
        }


def deorbit_result(run: np.ndarray, readout: np.ndarray, t0: np.ndarray,
                   history: list) -> DeorbitResult:
    """The result of runs from their bookkeeping (N, N_RUN), final readout (N, N_OUT) and
    start times t0 (N,) [s]."""
    days = (run[:, L.R_TIME] - t0) / SECONDS_PER_DAY
    j = np.empty((run.shape[0], 3))
    for i in range(run.shape[0]):
        if not math.isnan(run[i, L.R_GOAL_J_LIBRATION]):
            j[i] = run[i, [L.R_GOAL_J_LIBRATION, L.R_GOAL_J_DEORBIT, L.R_GOAL_J_HINGE]]
        else:
            # Not stamped yet: the goal came at the end of the last period (or never).
            j[i] = readout[i, [L.O_J_LIBRATION, L.O_J_DEORBIT, L.O_J_HINGE]]
    with np.errstate(invalid="ignore"):
        return DeorbitResult(
            days_goal_osculating=(run[:, L.R_T_GOAL_OSC] - t0) / SECONDS_PER_DAY,
            days_goal_mean=(run[:, L.R_T_GOAL_MEAN] - t0) / SECONDS_PER_DAY,
            tumbled=~np.isnan(run[:, L.R_T_TUMBLE]),
            days_tumble=(run[:, L.R_T_TUMBLE] - t0) / SECONDS_PER_DAY,
            max_abs_theta_deg=np.degrees(run[:, L.R_MAX_THETA]),
            max_abs_phi_deg=np.degrees(run[:, L.R_MAX_PHI]),
            on_fraction=run[:, L.R_ON_TIME] / np.maximum(days * SECONDS_PER_DAY, 1e-300),
            days_simulated=days,
            lorentz_work=run[:, L.R_WORK].copy(),
            j_libration=j[:, 0], j_deorbit=j[:, 1], j_hinge=j[:, 2],
            history=history,
        )
