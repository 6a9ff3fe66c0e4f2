"""The paper's performance index, shared by the optimal strategy and the env's reward.

MODEL.md section 9, (27)-(28): the integrand over the argument-of-latitude clock nu is

    f_F = theta^2 + phi^2 + w_E * (I / I_max) * (-E_m / E_0),   E_0 = (mu_m / R^3) |v_rel|

the libration penalty plus the Lorentz power -I l E_m scaled by P_0 = I_max l E_0 so that
it is of order one (negative while the current deorbits). The functions use only
arithmetic, so they work on floats, numpy arrays and CasADi symbols alike.
"""

from __future__ import annotations

from edt_gym.constants import DIPOLE_MOMENT_PAPER

DEFAULT_DEORBIT_WEIGHT = 0.4
"""w_E; MODEL.md: about 0.4 reproduces the paper's strategy-3 deorbit times."""


def reference_emf(radius, relative_speed, dipole_moment=DIPOLE_MOMENT_PAPER):
    """E_0 = (mu_m / R^3) |v_rel| [V/m]: the EMF scale of a dipole field at radius R [m]."""
    return dipole_moment / radius**3 * relative_speed


def libration_term(theta, phi):
    """theta^2 + phi^2 [rad^2]."""
    return theta * theta + phi * phi


def deorbit_term(current, max_current, emf, e0):
    """(I / I_max)(-E_m / E_0): the normalised Lorentz power, negative when it deorbits."""
    return (current / max_current) * (-emf / e0)


def performance_integrand(theta, phi, current, max_current, emf, e0,
                          deorbit_weight=DEFAULT_DEORBIT_WEIGHT):
    """f_F of (28)."""
    return libration_term(theta, phi) + deorbit_weight * deorbit_term(current, max_current,
                                                                      emf, e0)
