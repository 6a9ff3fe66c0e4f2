"""The non-dimensional libration model of strategy 3 (MODEL.md (22)-(26)) and the frozen
orbit of one horizon.

With e = 0 and ' = d/ds, s = u - u_start the argument of latitude travelled since the
start of the horizon (the clock of the reference, MODEL.md's practical points),
x = (theta, phi, theta', phi'):

    theta'' = 2 (theta' + 1) phi' tan(phi) - 3 sin(theta) cos(theta)
              + C_u I bhat_theta / cos^2(phi)
    phi''   = -[(theta' + 1)^2 + 3 cos^2(theta)] sin(phi) cos(phi) + C_u I bhat_phi
    bhat_q  = (e_t x Bhat) . de_t/dq,   B = (mu_m / R^3) Bhat,
    C_u     = mu_m (m_M - m_S) / (2 m m* mu)

Derivation of C_u: Q_q = C_m (e_t x B) . de_t/dq with C_m = (m_M - m_S) l^2 I / (2m), and
Qbar = Q / (m* l^2 nu_dot^2) with nu_dot^2 = mu / R^3 on a circular orbit, so
Qbar_q = I (m_M - m_S) mu_m / (2 m m* mu) bhat_q (over cos^2 phi for theta).

The frozen orbit: inclination i, RAAN and semi-major axis a held at their values at the
start of the horizon; the Greenwich angle advances along the horizon at omega_E per mean
motion n = sqrt(mu / a^3), so lambda_m = alpha_m + theta_g - RAAN grows by omega_E / n per
radian of s. The EMF uses v_rel = v - omega_E Z x r of the circular orbit, in the orbital
frame (0, V - omega_E R cos i, omega_E R sin i cos u), V = sqrt(mu / R).
"""

from __future__ import annotations

import math

import numpy as np

from baselines.optimal.dipole import Dipole, dipole_field_hat_sc
from edt_gym.constants import MU_EARTH, OMEGA_EARTH
from edt_gym.params import TetherSystem
from edt_gym.performance import performance_integrand, reference_emf

# The NLP's parameter vector after the initial state: the frozen orbit of one horizon.
CTX_NAMES = ("inclination", "u0", "lam0", "lam_rate", "corot", "e0", "deorbit_weight")
N_CTX = len(CTX_NAMES)


def _unit_vectors(theta, phi, m=np):
    ct, st, cp, sp = m.cos(theta), m.sin(theta), m.cos(phi), m.sin(phi)
    et = (cp * ct, cp * st, sp)
    dth = (-cp * st, cp * ct, 0.0 * sp)
    dph = (-sp * ct, -sp * st, cp)
    return et, dth, dph


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def torque_terms(theta, phi, bhat, m=np):
    """bhat_theta, bhat_phi = (e_t x Bhat) . de_t/dq."""
    et, dth, dph = _unit_vectors(theta, phi, m)
    exb = _cross(et, bhat)
    return _dot(exb, dth), _dot(exb, dph)


def control_coefficient(system: TetherSystem, moment: float) -> float:
    """C_u = mu_m (m_M - m_S) / (2 m m* mu) [1/A] of (26)."""
    return moment * (system.main_mass - system.sub_mass) / (
        2.0 * system.total_mass * system.reduced_mass * MU_EARTH)


def gain_coefficient(system: TetherSystem) -> float:
    """(m_M - m_S) / (2 m m*) [1/kg]: q_H = this * b_H / omega_O^2 (over cos^2 phi for
    theta) is the tracking law's generalised acceleration per ampere."""
    return (system.main_mass - system.sub_mass) / (2.0 * system.total_mass
                                                   * system.reduced_mass)


def _context(a, inc, raan, u0, t, greenwich_deg, dipole: Dipole, deorbit_weight):
    theta_g = math.radians(greenwich_deg) + OMEGA_EARTH * t
    n = math.sqrt(MU_EARTH / a**3)
    v = math.sqrt(MU_EARTH / a)
    corot = OMEGA_EARTH * a / v
    lam0 = math.radians(dipole.pole_longitude_deg) + theta_g - raan
    vrel = v * math.hypot(1.0 - corot * math.cos(inc), corot * math.sin(inc) * math.cos(u0))
    e0 = reference_emf(a, vrel, dipole.moment)
    return np.array([inc, u0, lam0, OMEGA_EARTH / n, corot, e0, deorbit_weight])


def horizon_context(sim, dipole: Dipole, deorbit_weight: float, i: int = 0) -> np.ndarray:
    """The frozen orbit of a horizon starting at the simulator's current state.

    (inclination, u0, lambda_m at s = 0, d lambda_m / ds = omega_E / n, omega_E R / V,
    E_0 = reference_emf(R, |v_rel|, mu_m) at u0, w_E), with R = a (frozen, circular).
    """
    return _context(float(sim.semi_major_axis[i]), float(sim.inclination[i]),
                    float(sim.raan[i]), float(sim.argument_of_latitude[i]), float(sim.time[i]),
                    sim.environments[i].greenwich_angle_deg, dipole, deorbit_weight)


def horizon_contexts(sim, indices, dipoles, deorbit_weight: float) -> np.ndarray:
    """:func:`horizon_context` for several systems at once, (len(indices), N_CTX); one read
    of each simulator property for the whole batch. dipoles[k] belongs to indices[k]."""
    a, inc, raan = sim.semi_major_axis, sim.inclination, sim.raan
    u, t, envs = sim.argument_of_latitude, sim.time, sim.environments
    out = np.empty((len(indices), N_CTX))
    for k, i in enumerate(indices):
        out[k] = _context(float(a[i]), float(inc[i]), float(raan[i]), float(u[i]),
                          float(t[i]), envs[i].greenwich_angle_deg, dipoles[k], deorbit_weight)
    return out


def model_terms(x, current, s, ctx, tilt, c_u, max_current, m=np):
    """Right-hand side F(x, I, s) and cost integrand f_F of the non-dimensional model.

    x = (theta, phi, theta', phi') with ' = d/ds; ctx as :func:`horizon_context`; tilt
    [rad], c_u [1/A] and max_current [A] are numbers.
    """
    return model_terms_sc(x, current, s, ctx, math.sin(tilt), math.cos(tilt), c_u,
                          max_current, m)


def model_terms_sc(x, current, s, ctx, sin_tilt, cos_tilt, c_u, max_current, m=np):
    """:func:`model_terms` with the tilt given by its sine and cosine; the model constants
    may be symbols (the parameters of a compiled problem)."""
    bhat = context_dipole_hat(ctx, s, sin_tilt, cos_tilt, m)
    return field_model_terms(x, current, s, ctx, bhat, c_u, max_current, m)


def context_dipole_hat(ctx, s, sin_tilt, cos_tilt, m=np):
    """The model's dipole Bhat (eq. (20), orbital frame) at s radians along the frozen
    orbit ``ctx`` (:func:`horizon_context`): u = u0 + s, lambda_m = lam0 + lam_rate s."""
    inc, u0, lam0, lam_rate = ctx[0], ctx[1], ctx[2], ctx[3]
    return dipole_field_hat_sc(u0 + s, inc, lam0 + lam_rate * s, sin_tilt, cos_tilt, m)


def field_model_terms(x, current, s, ctx, bhat, c_u, max_current, m=np):
    """:func:`model_terms` with the field Bhat = B a^3 / mu_m in the orbital frame given
    (3 components) instead of the dipole's: the tabulated field of
    :mod:`baselines.optimal.field_table`, or the dipole's (:func:`model_terms_sc`)."""
    theta, phi, dtheta, dphi = x[0], x[1], x[2], x[3]
    inc, u0, corot, e0, w_e = ctx[0], ctx[1], ctx[4], ctx[5], ctx[6]
    u = u0 + s
    b_th, b_ph = torque_terms(theta, phi, bhat, m)
    cp = m.cos(phi)
    sp = m.sin(phi)
    ddtheta = (2.0 * (dtheta + 1.0) * dphi * sp / cp - 3.0 * m.sin(theta) * m.cos(theta)
               + c_u * current * b_th / (cp * cp))
    ddphi = (-((dtheta + 1.0) ** 2 + 3.0 * m.cos(theta) ** 2) * sp * cp + c_u * current * b_ph)
    # E_m / E_0 = (vhat_rel x Bhat) . e_t; E_m is scaled back by E_0 for the shared f_F.
    vy = 1.0 - corot * m.cos(inc)
    vz = corot * m.sin(inc) * m.cos(u)
    vn = m.sqrt(vy * vy + vz * vz)
    et, _, _ = _unit_vectors(theta, phi, m)
    ehat = _dot(_cross((0.0 * vy, vy / vn, vz / vn), bhat), et)
    # py_func: the compiled integrand's own body, on CasADi symbols and numpy arrays.
    f_f = performance_integrand.py_func(theta, phi, current, max_current, e0 * ehat, e0, w_e)
    return (dtheta, dphi, ddtheta, ddphi), f_f
