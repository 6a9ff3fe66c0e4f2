"""The observation vector: what a controller sees, normalised to order one.

Shared by the Gymnasium environment and by the policies that act on it (the direct
strategies of ``baselines``), so that both read the same indices and scales. Every
entry is a physical quantity divided by a fixed scale, so ``physical`` inverts it
exactly (up to float32 rounding).

| index | name            | meaning                                   | scale          | bounds  |
|-------|-----------------|-------------------------------------------|----------------|---------|
| 0     | theta           | pitch angle                               | pi/2 rad       | +-2     |
| 1     | phi             | roll angle                                | pi/2 rad       | +-2     |
| 2     | theta_dot       | pitch rate over the orbital rate omega_O  | omega_O        | +-20    |
| 3     | phi_dot         | roll rate over omega_O                    | omega_O        | +-20    |
| 4-6   | b_x, b_y, b_z   | geomagnetic field in the orbital frame    | 6e-5 T         | +-2     |
| 7     | emf             | motional EMF per length E_m               | 0.5 V/m        | +-2     |
| 8     | b_theta         | switch term (e_t x B) . de_t/dtheta       | 6e-5 T         | +-2     |
| 9     | b_phi           | switch term (e_t x B) . de_t/dphi         | 6e-5 T         | +-2     |
| 10    | sin_u           | sine of the argument of latitude          | 1              | +-1     |
| 11    | cos_u           | cosine of the argument of latitude        | 1              | +-1     |
| 12    | altitude_to_go  | osculating a minus the goal's             | 100 km         | +-20    |
| 13    | last_current    | current of the last period over I_max     | I_max          | +-1     |
"""

from __future__ import annotations

import math

import numpy as np

NAMES = ("theta", "phi", "theta_dot", "phi_dot", "b_x", "b_y", "b_z", "emf", "b_theta",
         "b_phi", "sin_u", "cos_u", "altitude_to_go", "last_current")
INDEX = {name: i for i, name in enumerate(NAMES)}
N_OBS = len(NAMES)

ANGLE_SCALE = math.pi / 2  # [rad]
FIELD_SCALE = 6.0e-5  # [T]
EMF_SCALE = 0.5  # [V/m]
ALTITUDE_SCALE = 100.0e3  # [m]

HIGH = np.array([2, 2, 20, 20, 2, 2, 2, 2, 2, 2, 1, 1, 20, 1], dtype=np.float32)
LOW = -HIGH


def observe(sim, max_current: float) -> np.ndarray:
    """(N, N_OBS) float32 observation of every system of a ``Simulator``."""
    lib = sim.libration
    omega = sim.orbit_rate
    b = sim.field_orbital
    sw = sim.switch_terms
    u = sim.argument_of_latitude
    out = np.empty((sim.n, N_OBS), dtype=np.float64)
    out[:, 0] = lib[:, 0] / ANGLE_SCALE
    out[:, 1] = lib[:, 1] / ANGLE_SCALE
    out[:, 2] = lib[:, 2] / omega
    out[:, 3] = lib[:, 3] / omega
    out[:, 4:7] = b / FIELD_SCALE
    out[:, 7] = sim.emf / EMF_SCALE
    out[:, 8:10] = sw / FIELD_SCALE
    out[:, 10] = np.sin(u)
    out[:, 11] = np.cos(u)
    out[:, 12] = (sim.semi_major_axis - sim.goal_semi_major_axis) / ALTITUDE_SCALE
    out[:, 13] = sim.current / max_current
    return out.astype(np.float32)


def physical(obs: np.ndarray) -> dict:
    """The physical quantities a direct strategy needs, from (n, N_OBS) observations.

    Rates come back non-dimensional (over omega_O): the switch tests only compare signs
    of sums in which both rates carry the same factor, and the angle test needs angles.
    """
    o = np.asarray(obs, dtype=np.float64)
    return {
        "theta": o[:, 0] * ANGLE_SCALE,
        "phi": o[:, 1] * ANGLE_SCALE,
        "theta_dot": o[:, 2],
        "phi_dot": o[:, 3],
        "emf": o[:, 7] * EMF_SCALE,
        "b_theta": o[:, 8] * FIELD_SCALE,
        "b_phi": o[:, 9] * FIELD_SCALE,
    }
