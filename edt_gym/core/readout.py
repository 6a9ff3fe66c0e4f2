"""The readout: every per-system quantity of the current state that a consumer needs (the
env's observation and reward, Python policies, reports), in one compiled call over the
batch (layout O_* in edt_gym.core.layout).

The field, E_m and the integrands are computed exactly as the propagation loop computes
them at the start of the next control period, so the performance integrals read here
(the open period closed at this state) are the ones the loop will accumulate.
"""

import math

import numba as nb
import numpy as np

from edt_gym.constants import MU_EARTH, R_EARTH
from edt_gym.core.dynamics import (
    density_eci,
    field_eci,
    kinematics,
    lorentz_power,
    motional_emf,
    switch_terms,
)
from edt_gym.core.elements import mee_to_classical, mee_to_rv
from edt_gym.core.layout import (
    O_A_GOAL,
    O_A_MEAN,
    O_A_OSC,
    O_ALTITUDE,
    O_ARGLAT,
    O_B_PHI,
    O_B_THETA,
    O_BX,
    O_BY,
    O_BZ,
    O_CURRENT,
    O_ECC,
    O_EMF,
    O_GOAL_MEAN,
    O_GOAL_OSC,
    O_INC,
    O_J_DEORBIT,
    O_J_HINGE,
    O_J_LIBRATION,
    O_LORENTZ_POWER,
    O_MAX_CURRENT,
    O_NU,
    O_OMEGA_ORBIT,
    O_PHI,
    O_PHI_DOT,
    O_RAAN,
    O_RADIUS,
    O_RUNNING,
    O_THETA,
    O_THETA_DOT,
    O_TIME,
    O_TUMBLED,
    O_VREL,
    P_GOAL_A,
    P_LENGTH,
    P_MAX_CURRENT,
    R_A_MEAN,
    R_CURRENT,
    R_REV_SUM,
    R_REV_TIME,
    R_STATUS,
    R_T_GOAL_MEAN,
    R_T_GOAL_OSC,
    R_T_TUMBLE,
    R_TIME,
    STATUS_RUNNING,
)
from edt_gym.core.propagate import (
    TWO_PI,
    argument_of_latitude,
    closed_integrals,
    coefficients_at,
    orbit_rate,
    osculating_a,
    reference_emf_at,
)


@nb.njit(cache=True)
def readout_one(y, prm, run, field, gc, hc, out):
    """System state y's readout into out (N_OUT,); gc, hc are scratch (14, 14)."""
    t = run[R_TIME]
    coefficients_at(t, prm, field, gc, hc)
    r, _ = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
    b_eci = field_eci(t, r[0], r[1], r[2], gc, hc, field.nmax, prm)
    r, _, b_orb, vrel = kinematics(y, b_eci, prm)
    emf = motional_emf(y[6], y[7], b_orb, vrel)
    e0 = reference_emf_at(r, vrel)
    omega = orbit_rate(y)
    b_theta, b_phi, _ = switch_terms(y[6], y[7], b_orb)
    a = osculating_a(y)
    _, e, inc, raan, _, _ = mee_to_classical(y[0], y[1], y[2], y[3], y[4], y[5])
    radius = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    jl, jd, jh, nu = closed_integrals(run, prm, y[6], y[7], emf, e0, omega, t)
    out[O_TIME] = t
    out[O_THETA] = y[6]
    out[O_PHI] = y[7]
    out[O_THETA_DOT] = y[8]
    out[O_PHI_DOT] = y[9]
    out[O_OMEGA_ORBIT] = omega
    out[O_BX] = b_orb[0]
    out[O_BY] = b_orb[1]
    out[O_BZ] = b_orb[2]
    out[O_EMF] = emf
    out[O_B_THETA] = b_theta
    out[O_B_PHI] = b_phi
    out[O_ARGLAT] = argument_of_latitude(y)
    out[O_A_OSC] = a
    # The last completed revolution's mean; during the first, the running mean.
    if not math.isnan(run[R_A_MEAN]):
        out[O_A_MEAN] = run[R_A_MEAN]
    elif run[R_REV_TIME] > 0.0:
        out[O_A_MEAN] = run[R_REV_SUM] / run[R_REV_TIME]
    else:
        out[O_A_MEAN] = a
    out[O_A_GOAL] = prm[P_GOAL_A]
    out[O_ALTITUDE] = radius - R_EARTH
    out[O_RADIUS] = radius
    out[O_VREL] = math.sqrt(vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2])
    out[O_ECC] = e
    out[O_INC] = inc
    out[O_RAAN] = raan % TWO_PI
    out[O_CURRENT] = run[R_CURRENT]
    out[O_MAX_CURRENT] = prm[P_MAX_CURRENT]
    out[O_LORENTZ_POWER] = lorentz_power(run[R_CURRENT], prm[P_LENGTH], emf)
    out[O_J_LIBRATION] = jl
    out[O_J_DEORBIT] = jd
    out[O_J_HINGE] = jh
    out[O_NU] = nu
    out[O_TUMBLED] = 0.0 if math.isnan(run[R_T_TUMBLE]) else 1.0
    out[O_GOAL_OSC] = 0.0 if math.isnan(run[R_T_GOAL_OSC]) else 1.0
    out[O_GOAL_MEAN] = 0.0 if math.isnan(run[R_T_GOAL_MEAN]) else 1.0
    out[O_RUNNING] = 1.0 if run[R_STATUS] == STATUS_RUNNING else 0.0


@nb.njit(cache=True)
def readout_serial(batch, field, out):
    """The readout of every system into out (N, N_OUT)."""
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    for i in range(batch.states.shape[0]):
        readout_one(batch.states[i], batch.params[i], batch.run[i], field, gc, hc, out[i])


@nb.njit(cache=True, parallel=True)
def readout_parallel(batch, field, out):
    """readout_serial with the systems spread over the cores."""
    for i in nb.prange(batch.states.shape[0]):
        gc = np.zeros((14, 14))
        hc = np.zeros((14, 14))
        readout_one(batch.states[i], batch.params[i], batch.run[i], field, gc, hc, out[i])


@nb.njit(cache=True)
def field_eci_points(times, positions, prm, field, out):
    """The field model of one system (its parameter row prm) [T] in ECI at K ECI positions
    (K, 3) [m] and simulation times (K,) [s] into out (K, 3): the propagation's own
    synthesis, for consumers that predict the field along an orbit of their own."""
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    for k in range(times.shape[0]):
        coefficients_at(times[k], prm, field, gc, hc)
        bx, by, bz = field_eci(times[k], positions[k, 0], positions[k, 1], positions[k, 2],
                               gc, hc, field.nmax, prm)
        out[k, 0] = bx
        out[k, 1] = by
        out[k, 2] = bz


@nb.njit(cache=True)
def densities(batch, out):
    """NRLMSISE-00 density at each system's centre of mass [kg/m^3] into out (N,)."""
    for i in range(batch.states.shape[0]):
        y = batch.states[i]
        r, _ = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
        out[i] = density_eci(batch.run[i, R_TIME], r[0], r[1], r[2], batch.params[i])
