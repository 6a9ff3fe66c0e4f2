"""Observation and reward ingredients of a batch in one compiled call.

The same quantities as ``edt_gym.observation.observe`` (which reads the Simulator's
properties with numpy, and which a test compares this kernel with), computed without
leaving compiled code, because the environment calls it on every step.
"""

import math

import numba as nb
import numpy as np

from edt_gym.constants import R_EARTH
from edt_gym.core.layout import (
    D_ALTITUDE,
    D_ARGLAT,
    D_B_PHI,
    D_B_THETA,
    D_BX,
    D_BY,
    D_BZ,
    D_EMF,
    D_OMEGA_ORBIT,
    D_VREL,
    N_DIAG,
    P_GOAL_A,
    R_A_MEAN,
    R_CURRENT,
    R_REV_SUM,
    R_REV_TIME,
    R_T_TUMBLE,
    R_TIME,
)
from edt_gym.core.propagate import diagnose_one, osculating_a
from edt_gym.observation import ALTITUDE_SCALE, ANGLE_SCALE, EMF_SCALE, FIELD_SCALE

# Columns of the auxiliary output (N, N_AUX).
X_LIBRATION, X_EMF_OVER_E0, X_OMEGA, X_A_OSC, X_A_MEAN, X_ALTITUDE, X_EMF = range(7)
N_AUX = 7


@nb.njit(cache=True)
def _outputs_one(i, states, prm_all, run, epochs, g_all, h_all, nmax, max_current,
                 dipole_moment, obs, aux):
    """Row i of env_outputs: the Simulator's diagnostics (without the density), scaled."""
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    d = np.empty(N_DIAG)
    y = states[i]
    prm = prm_all[i]
    diagnose_one(y, prm, run[i, R_TIME], run[i, R_CURRENT], epochs, g_all, h_all, nmax, gc,
                 hc, False, d)
    omega = d[D_OMEGA_ORBIT]
    emf = d[D_EMF]
    u = d[D_ARGLAT]
    a = osculating_a(y)
    o = obs[i]
    o[0] = y[6] / ANGLE_SCALE
    o[1] = y[7] / ANGLE_SCALE
    o[2] = y[8] / omega
    o[3] = y[9] / omega
    o[4] = d[D_BX] / FIELD_SCALE
    o[5] = d[D_BY] / FIELD_SCALE
    o[6] = d[D_BZ] / FIELD_SCALE
    o[7] = emf / EMF_SCALE
    o[8] = d[D_B_THETA] / FIELD_SCALE
    o[9] = d[D_B_PHI] / FIELD_SCALE
    o[10] = math.sin(u)
    o[11] = math.cos(u)
    o[12] = (a - prm[P_GOAL_A]) / ALTITUDE_SCALE
    o[13] = run[i, R_CURRENT] / max_current
    rm = d[D_ALTITUDE] + R_EARTH
    vm = d[D_VREL]
    x = aux[i]
    x[X_LIBRATION] = y[6] * y[6] + y[7] * y[7]
    x[X_EMF_OVER_E0] = emf / (dipole_moment / (rm * rm * rm) * vm)
    x[X_OMEGA] = omega
    x[X_A_OSC] = a
    # The last completed revolution's mean; during the first, the running mean.
    if not math.isnan(run[i, R_A_MEAN]):
        x[X_A_MEAN] = run[i, R_A_MEAN]
    elif run[i, R_REV_TIME] > 0.0:
        x[X_A_MEAN] = run[i, R_REV_SUM] / run[i, R_REV_TIME]
    else:
        x[X_A_MEAN] = a
    x[X_ALTITUDE] = d[D_ALTITUDE]
    x[X_EMF] = emf


@nb.njit(cache=True)
def env_outputs(states, prm_all, run, epochs, g_all, h_all, nmax, max_current, dipole_moment,
                obs, aux):
    """obs (N, 14) float32 as documented in edt_gym.observation; aux (N, N_AUX) float64:
    theta^2 + phi^2, E_m / E_0 (E_0 = dipole_moment / R^3 |v_rel|), omega_O, osculating
    and mean a (the running mean during the first revolution), altitude, E_m."""
    for i in range(states.shape[0]):
        _outputs_one(i, states, prm_all, run, epochs, g_all, h_all, nmax, max_current,
                     dipole_moment, obs, aux)


@nb.njit(cache=True, parallel=True)
def env_outputs_parallel(states, prm_all, run, epochs, g_all, h_all, nmax, max_current,
                         dipole_moment, obs, aux):
    """env_outputs with the systems spread over the cores."""
    for i in nb.prange(states.shape[0]):
        _outputs_one(i, states, prm_all, run, epochs, g_all, h_all, nmax, max_current,
                     dipole_moment, obs, aux)


@nb.njit(cache=True)
def step_terms(before, after, currents, active, max_current, deorbit_weight, period, run,
               steps, limits, goal_a, lib, dep, flags):
    """Reward terms of one step (minus the trapezoid integral of f_F's two parts on the
    nu clock) into lib, dep; flags[:, 0..2] = tumbled, goal reached, step limit reached.
    Inactive systems get zero terms and keep their step count."""
    for i in range(before.shape[0]):
        if active[i]:
            steps[i] += 1
            dnu = 0.5 * (before[i, X_OMEGA] + after[i, X_OMEGA]) * period
            lib[i] = -dnu * 0.5 * (before[i, X_LIBRATION] + after[i, X_LIBRATION])
            dep[i] = -dnu * deorbit_weight * (currents[i] / max_current) * 0.5 * (
                -before[i, X_EMF_OVER_E0] - after[i, X_EMF_OVER_E0])
        else:
            lib[i] = 0.0
            dep[i] = 0.0
        flags[i, 0] = not math.isnan(run[i, R_T_TUMBLE])
        flags[i, 1] = after[i, X_A_OSC] <= goal_a
        flags[i, 2] = steps[i] >= limits[i]


@nb.njit(cache=True)
def first_bad_action(actions):
    """Index of the first action outside [-1, 1] or non-finite, else -1."""
    for i in range(actions.shape[0]):
        x = actions[i]
        if not (-1.0 <= x <= 1.0):
            return i
    return -1
