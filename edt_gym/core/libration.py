"""The libration's energy (the Jacobi integral of a dumbbell on a circular orbit): one
definition for the reward's energy term and for the energy cap on a switched current."""

import math

import numba as nb


@nb.njit(cache=True)
def libration_energy(theta, phi, theta_dot, phi_dot, omega):
    """h = H / omega^2 + 2 >= 0: the Jacobi integral of the libration on a circular orbit
    (H = (thd^2 cos^2 phi + phd^2)/2 - omega^2 cos^2 phi (1 + 3 cos^2 theta)/2, conserved
    without perturbations), zero at rest in the local vertical, 1.5 sin^2 of a pure pitch
    amplitude, 2 sin^2 of a pure roll amplitude; rates [rad/s], omega the orbital rate."""
    c2 = math.cos(phi) ** 2
    kinetic = 0.5 * (theta_dot * theta_dot * c2 + phi_dot * phi_dot) / (omega * omega)
    return kinetic - 0.5 * c2 * (1.0 + 3.0 * math.cos(theta) ** 2) + 2.0


def pitch_amplitude_energy(amplitude_deg: float) -> float:
    """h of a pure pitch libration of that amplitude [deg]: 1.5 sin^2. 1.5 at 90 deg, the
    separatrix over which the pitch tumbles."""
    return 1.5 * math.sin(math.radians(amplitude_deg)) ** 2


def roll_amplitude_energy(amplitude_deg: float) -> float:
    """h of a pure roll libration of that amplitude [deg], at rest at its turning point:
    2 sin^2 (the roll's stiffness is 4 orbital rates squared against the pitch's 3)."""
    return 2.0 * math.sin(math.radians(amplitude_deg)) ** 2


ROLL_OF_PITCH_SEPARATRIX_DEG = 60.0
"""[deg] the pure roll amplitude whose energy is a pitch's at 90 deg (2 sin^2 = 1.5)."""


def pitch_amplitude_of_roll_deg(roll_deg: float) -> float:
    """[deg] the pitch amplitude whose energy is that of a pure roll of amplitude roll_deg,
    asin(sqrt(4/3) sin roll): an energy cap written in a pitch's degrees that a roll reaches
    at roll_deg. Defined for rolls in [0, 60) deg."""
    if not 0.0 <= roll_deg < ROLL_OF_PITCH_SEPARATRIX_DEG:
        raise ValueError(f"roll_deg = {roll_deg:g} has no pitch amplitude of its energy; "
                         f"valid: [0, {ROLL_OF_PITCH_SEPARATRIX_DEG:g}) deg")
    return math.degrees(math.asin(math.sqrt(4.0 / 3.0) * math.sin(math.radians(roll_deg))))
