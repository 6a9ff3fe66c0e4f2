"""The observation vector: what a controller sees, normalised to order one.

Shared by the Gymnasium environment and by the policies that act on it (the direct
strategies of ``baselines``), so that both read the same indices and scales. Every
entry is a physical quantity divided by a fixed scale, so ``physical`` inverts it
exactly (up to float32 rounding). ``observe_readout`` builds it from a Simulator's
readout in compiled code (the env's hot path); ``observe`` is the same from the
Simulator's properties with numpy.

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

import numba as nb
import numpy as np

from edt_gym.core.layout import (
    O_A_GOAL,
    O_A_OSC,
    O_ARGLAT,
    O_B_PHI,
    O_B_THETA,
    O_BX,
    O_BY,
    O_BZ,
    O_CURRENT,
    O_ECC,
    O_EMF,
    O_INC,
    O_MAX_CURRENT,
    O_OMEGA_ORBIT,
    O_PHI,
    O_PHI_DOT,
    O_THETA,
    O_THETA_DOT,
)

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


@nb.njit(cache=True)
def observe_readout(readout, obs):
    """obs (N, N_OBS) float32 from a Simulator readout (N, N_OUT)."""
    for i in range(readout.shape[0]):
        x = readout[i]
        o = obs[i]
        omega = x[O_OMEGA_ORBIT]
        u = x[O_ARGLAT]
        o[0] = x[O_THETA] / ANGLE_SCALE
        o[1] = x[O_PHI] / ANGLE_SCALE
        o[2] = x[O_THETA_DOT] / omega
        o[3] = x[O_PHI_DOT] / omega
        o[4] = x[O_BX] / FIELD_SCALE
        o[5] = x[O_BY] / FIELD_SCALE
        o[6] = x[O_BZ] / FIELD_SCALE
        o[7] = x[O_EMF] / EMF_SCALE
        o[8] = x[O_B_THETA] / FIELD_SCALE
        o[9] = x[O_B_PHI] / FIELD_SCALE
        o[10] = math.sin(u)
        o[11] = math.cos(u)
        o[12] = (x[O_A_OSC] - x[O_A_GOAL]) / ALTITUDE_SCALE
        o[13] = x[O_CURRENT] / x[O_MAX_CURRENT]


def check_observations(observation, n_obs: int = N_OBS, name: str = "observation"):
    """(n, n_obs) float64 from an (n_obs,) or (n, n_obs) observation; a wrong shape or a
    non-finite entry raises ``ValueError``. Returns (batch, was_single)."""
    o = np.asarray(observation, dtype=np.float64)
    if o.ndim not in (1, 2) or o.shape[-1] != n_obs:
        raise ValueError(f"{name} must have shape ({n_obs},) or (n, {n_obs}), got {o.shape}")
    if not np.all(np.isfinite(o)):
        bad = np.argwhere(~np.isfinite(np.atleast_2d(o)))[0]
        raise ValueError(f"{name} has a non-finite entry at {tuple(int(k) for k in bad)}")
    return np.atleast_2d(o), o.ndim == 1


def observe(sim) -> np.ndarray:
    """(N, N_OBS) float32 observation of every system of a ``Simulator``, from its
    properties with numpy (the reference that ``observe_readout`` is tested against)."""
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
    out[:, 13] = sim.current / sim.max_current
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


# ----------------------------------------------------------------------------- v1
# EDTDeorbit-v1 appends what a policy needs to act on a system it never saw, each of
# order one, and measures index 12 against the episode's own drop to the goal:
#
# | index | name               | meaning                                               | bounds |
# |-------|--------------------|-------------------------------------------------------|--------|
# | 12    | altitude_to_go     | (a - a_goal) / the drop from the start to the goal    | +-20   |
# | 14    | control_authority  | C_u I_max, the Lorentz torque per gravity-gradient    | +-50   |
# |       |                    | stiffness at full current (paper's system: 0.88)      |        |
# | 15    | max_current        | I_max / 0.1 A                                         | 0-100  |
# | 16    | deorbit_authority  | I_max l / m over the paper system's (0.1 A km/602 kg) | 0-100  |
# | 17    | cos_inclination    | cos i                                                 | +-1    |
# | 18    | orbit_rate         | omega_O over the circular rate at 500 km              | 0-5    |
# | 19    | f107               | F10.7 / 150 sfu                                       | 0-3    |
# | 20    | eccentricity       | e / 0.01                                              | 0-100  |
#
# With ``observe_switch_chi`` one more, the episode's energy-switch limit, so that a single
# policy can be flown behind any limit a user picks:
#
# | 21    | switch_chi         | chi / 30 deg                                          | 0-3    |
NAMES_V1 = NAMES + ("control_authority", "max_current", "deorbit_authority",
                    "cos_inclination", "orbit_rate", "f107", "eccentricity")
N_OBS_V1 = len(NAMES_V1)
HIGH_V1 = np.concatenate((HIGH, np.array([50, 100, 100, 1, 5, 3, 100], dtype=np.float32)))
LOW_V1 = np.concatenate((LOW, np.array([-50, 0, 0, -1, 0, 0, 0], dtype=np.float32)))
NAMES_V1_CHI = NAMES_V1 + ("switch_chi",)
N_OBS_V1_CHI = len(NAMES_V1_CHI)
HIGH_V1_CHI = np.concatenate((HIGH_V1, np.array([3], dtype=np.float32)))
LOW_V1_CHI = np.concatenate((LOW_V1, np.array([0], dtype=np.float32)))
SWITCH_CHI_SCALE = math.radians(30.0)

PAPER_DEORBIT_AUTHORITY = 0.1 * 1000.0 / 601.8  # [A m / kg] the paper's I_max l / m
ORBIT_RATE_500 = math.sqrt(3.986004418e14 / (6378.137e3 + 500.0e3) ** 3)  # [rad/s]
F107_SCALE = 150.0  # [sfu]
ECCENTRICITY_SCALE = 0.01
(F_DROP, F_CONTROL, F_CURRENT, F_DEORBIT, F_F107, F_SWITCH_CHI) = range(6)
N_FEATURES = 6


def control_authority(system) -> float:
    """C_u I_max: the Lorentz torque at full current over the gravity gradient's scale."""
    from edt_gym.constants import DIPOLE_MOMENT_PAPER, MU_EARTH

    c_u = DIPOLE_MOMENT_PAPER * (system.main_mass - system.sub_mass) / (
        2.0 * system.total_mass * system.reduced_mass * MU_EARTH)
    return c_u * system.max_current


AUTHORITY_FADE = (1.0, 2.0)
"""C_u I_max over which the high-authority options come in (the v1 reward's
"dipole_low_authority" scale and ``libration_energy_high_authority`` shaping, the switch's
``switch_energy_cap_high_authority``): none at or below 1, where the gravity gradient is at
least as stiff as the Lorentz torque at full current; all from 2, where the torque can
pump a libration over the top within an orbit."""


def high_authority_share(authority: float) -> float:
    """0 at or below AUTHORITY_FADE's low end of C_u I_max, 1 at or above its high end,
    linear between."""
    lo, hi = AUTHORITY_FADE
    return min(1.0, max(0.0, (authority - lo) / (hi - lo)))


INCLINATION_FADE = (30.0, 60.0)
"""[deg] the orbit's inclination from the equatorial plane (prograde or retrograde) over
which the switch's ``switch_energy_cap_low_inclination_deg`` gives way to the polar cap:
all of it at or below 30, none from 60. Near the equator the field is close to the orbit
normal and the Lorentz torque is a pitch torque that the switch's angle test sees; near the
poles it turns the roll too, and changes sign along the orbit."""


def low_inclination_share(cos_inclination: float) -> float:
    """1 at or below INCLINATION_FADE's low end of the inclination whose cosine is given
    (retrograde folded onto prograde), 0 at or above its high end, linear in degrees
    between."""
    lo, hi = INCLINATION_FADE
    tilt = math.degrees(math.acos(min(1.0, abs(float(cos_inclination)))))
    return min(1.0, max(0.0, (hi - tilt) / (hi - lo)))


def static_features(system, environment, goal_drop: float,
                    switch_chi: float = 0.0) -> np.ndarray:
    """The per-episode entries of a v1 observation (N_FEATURES,): the drop to the goal
    [m] (for index 12), C_u I_max, I_max / 0.1 A, the deorbit authority, F10.7 / 150 and
    the energy switch's limit switch_chi [rad] over 30 deg (index 21, where observed)."""
    out = np.empty(N_FEATURES)
    out[F_DROP] = goal_drop
    out[F_CONTROL] = control_authority(system)
    out[F_CURRENT] = system.max_current / 0.1
    out[F_DEORBIT] = system.max_current * system.tether_length / system.total_mass / \
        PAPER_DEORBIT_AUTHORITY
    out[F_F107] = environment.f107 / F107_SCALE
    out[F_SWITCH_CHI] = switch_chi / SWITCH_CHI_SCALE
    return out


@nb.njit(cache=True)
def observe_features(readout, static, obs):
    """The v1 entries of obs (N, N_OBS_V1 or N_OBS_V1_CHI) from the readout and the
    static features (N, N_FEATURES); indices 0-11 and 13 are v0's (observe_readout)."""
    with_chi = obs.shape[1] > N_OBS_V1
    for i in range(readout.shape[0]):
        x = readout[i]
        s = static[i]
        o = obs[i]
        o[12] = (x[O_A_OSC] - x[O_A_GOAL]) / s[F_DROP]
        o[14] = s[F_CONTROL]
        o[15] = s[F_CURRENT]
        o[16] = s[F_DEORBIT]
        o[17] = math.cos(x[O_INC])
        o[18] = x[O_OMEGA_ORBIT] / ORBIT_RATE_500
        o[19] = s[F_F107]
        o[20] = x[O_ECC] / ECCENTRICITY_SCALE
        if with_chi:
            o[21] = s[F_SWITCH_CHI]
