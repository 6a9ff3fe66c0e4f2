"""Observation and reward ingredients of a batch in one compiled call.

The same quantities as ``edt_gym.observation.observe`` (which reads the Simulator's
properties with numpy, and which a test compares this kernel with), computed without
leaving compiled code, because the environment calls it on every step.
"""

import math

import numba as nb
import numpy as np

from edt_gym.constants import MU_EARTH, R_EARTH
from edt_gym.core.dynamics import field_eci, kinematics, motional_emf, switch_terms
from edt_gym.core.elements import mee_to_rv
from edt_gym.core.layout import (
    P_GOAL_A,
    R_A_MEAN,
    R_CURRENT,
    R_REV_SUM,
    R_REV_TIME,
    R_T_TUMBLE,
    R_TIME,
)
from edt_gym.core.propagate import argument_of_latitude, coefficients_at, osculating_a
from edt_gym.observation import ALTITUDE_SCALE, ANGLE_SCALE, EMF_SCALE, FIELD_SCALE

# Columns of the auxiliary output (N, N_AUX).
X_LIBRATION, X_EMF_OVER_E0, X_OMEGA, X_A_OSC, X_A_MEAN, X_ALTITUDE, X_EMF = range(7)
N_AUX = 7


@nb.njit(cache=True)
def _outputs_one(i, states, prm_all, run, epochs, g_all, h_all, nmax, max_current,
                 dipole_moment, obs, aux):
    """Row i of env_outputs."""
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    y = states[i]
    prm = prm_all[i]
    t = run[i, R_TIME]
    coefficients_at(t, prm, epochs, g_all, h_all, gc, hc)
    r, v = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
    b_eci = field_eci(t, r[0], r[1], r[2], gc, hc, nmax, prm)
    _, _, b, vrel = kinematics(y, b_eci, prm)
    emf = motional_emf(y[6], y[7], b, vrel)
    b_theta, b_phi, _ = switch_terms(y[6], y[7], b)
    cl = math.cos(y[5])
    sl = math.sin(y[5])
    w = 1.0 + y[1] * cl + y[2] * sl
    omega = math.sqrt(MU_EARTH * y[0]) * (w / y[0]) ** 2
    u = argument_of_latitude(y)
    a = osculating_a(y)
    o = obs[i]
    o[0] = y[6] / ANGLE_SCALE
    o[1] = y[7] / ANGLE_SCALE
    o[2] = y[8] / omega
    o[3] = y[9] / omega
    o[4] = b[0] / FIELD_SCALE
    o[5] = b[1] / FIELD_SCALE
    o[6] = b[2] / FIELD_SCALE
    o[7] = emf / EMF_SCALE
    o[8] = b_theta / FIELD_SCALE
    o[9] = b_phi / FIELD_SCALE
    o[10] = math.sin(u)
    o[11] = math.cos(u)
    o[12] = (a - prm[P_GOAL_A]) / ALTITUDE_SCALE
    o[13] = run[i, R_CURRENT] / max_current
    rm = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    vm = math.sqrt(vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2])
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
    x[X_ALTITUDE] = rm - R_EARTH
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
