"""The paper's performance index: one definition, shared by the env's reward, the optimal
strategy's cost and every report of J.

MODEL.md section 9, (27)-(28): the integrand over the argument-of-latitude clock nu is

    f_F = theta^2 + phi^2 + w_E * (I / I_max) * (-E_m / E_0),   E_0 = (mu_m / R^3) |v_rel|

the libration penalty plus the Lorentz power -I l E_m scaled by P_0 = I_max l E_0 so that
it is of order one (negative while the current deorbits).

``performance_integrand`` is a numba-compiled function: the env's reward kernel calls it
directly. Its body is plain arithmetic, so ``performance_integrand.py_func`` is the same
function on floats, numpy arrays and CasADi symbols (the optimal strategy's NLP cost).
The libration part alone is the integrand at zero current.
"""

from __future__ import annotations

import numba as nb

from edt_gym.constants import DIPOLE_MOMENT_PAPER

DEFAULT_DEORBIT_WEIGHT = 0.4
"""w_E; MODEL.md: about 0.4 reproduces the paper's strategy-3 deorbit times."""


@nb.njit(cache=True)
def reference_emf(radius, relative_speed, dipole_moment=DIPOLE_MOMENT_PAPER):
    """E_0 = (mu_m / R^3) |v_rel| [V/m]: the EMF scale of a dipole field at radius R [m]."""
    return dipole_moment / (radius * radius * radius) * relative_speed


@nb.njit(cache=True)
def performance_integrand(theta, phi, current, max_current, emf, e0,
                          deorbit_weight=DEFAULT_DEORBIT_WEIGHT):
    """f_F of (28): theta^2 + phi^2 + w_E (I / I_max)(-E_m / E_0) [rad^2 units].

    theta, phi [rad]; current, max_current [A]; emf, e0 [V/m]; deorbit_weight w_E.
    """
    return theta * theta + phi * phi + deorbit_weight * (current / max_current) * (-emf / e0)


@nb.njit(cache=True)
def libration_hinge(theta, phi, limit):
    """max(0, |theta| - limit)^2 + max(0, |phi| - limit)^2 [rad^2]: the hinge reward's
    libration penalty (zero inside the limit)."""
    over_theta = max(0.0, abs(theta) - limit)
    over_phi = max(0.0, abs(phi) - limit)
    return over_theta * over_theta + over_phi * over_phi
