"""The reward, the episode's end and the info of one env step, for a whole batch in one
compiled call, from the Simulator's readouts before and after the step.

The reward terms are minus the increments over the step of the Simulator's performance
integrals (``edt_gym.performance``, integrated on the nu clock by the trapezoid rule):

- ``libration``: minus the integral of theta^2 + phi^2 (the paper's f_F, libration part);
- ``deorbit_work``: minus the integral of w_E (I / I_max)(-E_m / E_0) (positive while the
  current deorbits), times the episode's deorbit scale (1 but in v1 with
  ``deorbit_scaling="dipole"``: ``dipole_deorbit_scale``, or "dipole_low_authority":
  that scale through ``authority_faded_scale``);
- ``libration_hinge``: minus ``hinge_weight`` times the integral of
  max(0, |theta| - limit)^2 + max(0, |phi| - limit)^2;
- ``tumble_penalty``: minus the penalty on the step that tumbles, else 0 (in v1 with
  ``tumble_penalty_scaled``, times the episode's deorbit scale);
- ``libration_energy``: minus ``libration_energy_weight`` times the step's increase of
  max(0, h - h_0), h the libration energy (``libration_energy``) and h_0 the energy floor
  below which pumping is free (0 by default: the increase of h itself; the term is 0 when
  the weight is 0, as in v0). In v1 with ``libration_energy_high_authority`` the weight
  is the episode's: times ``high_authority_share`` of its C_u I_max.

reward = libration + deorbit_work + tumble_penalty (``"paper"``), or
libration_hinge + deorbit_work + tumble_penalty (``"hinge"``), plus libration_energy.

The energy term charges each step with the energy it pumps into the libration (and
credits the energy it takes out). A current that pumps the libration a little every
orbit tumbles the tether only after days to weeks, far beyond the discount's horizon
(gamma 0.995: 3 hours), and one step's share of that is lost in the noise of the
return; the term makes it immediate. It is the shaping of Ng, Harada and Russell (1999)
with the potential -weight h but without the discount on the next state's potential:
over an episode it sums to minus the weight times h's net change, and in the discounted
return it adds to their (policy-invariant) shaping a state cost of weight (1 - gamma) h
per step, a preference for low libration energy.

E_m / E_0 of a vertical tether is the dipole field's component along the orbit normal,
about cos i of E_0: a near-polar orbit earns a tenth of an equatorial one's deorbit reward
for the same current, while its libration terms cost the same. A policy trained over all
inclinations then weighs libration ten times more against speed near the poles. The
dipole scale divides the term by that component's RMS, so that every inclination trades
the same. Near the poles the current's torque comes from the in-plane field, which that
scale does not measure: where the Lorentz torque overpowers the gravity gradient
(C_u I_max > 1), "dipole_low_authority" fades the scale back to 1.

The floor h_0 (v1's ``libration_energy_threshold_deg``: h_0 = 1.5 sin^2 of that pitch
amplitude) leaves a small libration free: a libration that never comes near a tumble costs
deorbit speed to damp, and with h_0 = 0 the state cost does damp it.
"""

import math

import numba as nb

from edt_gym.constants import SECONDS_PER_DAY
from edt_gym.core.layout import (
    O_A_GOAL,
    O_A_MEAN,
    O_A_OSC,
    O_ALTITUDE,
    O_CURRENT,
    O_EMF,
    O_GOAL_MEAN,
    O_GOAL_OSC,
    O_J_DEORBIT,
    O_J_HINGE,
    O_J_LIBRATION,
    O_OMEGA_ORBIT,
    O_PHI,
    O_PHI_DOT,
    O_THETA,
    O_THETA_DOT,
    O_TIME,
    O_TUMBLED,
)
from edt_gym.core.libration import libration_energy

# AUTHORITY_FADE re-exported: this was its home until the switch's cap shared it.
from edt_gym.observation import AUTHORITY_FADE as AUTHORITY_FADE
from edt_gym.observation import high_authority_share, observe_readout

REWARDS = ("paper", "hinge")
GOALS = ("osculating", "mean")
GOAL_COLUMNS = {"osculating": O_GOAL_OSC, "mean": O_GOAL_MEAN}

INFO_KEYS = ("libration", "deorbit_work", "libration_hinge", "tumble_penalty",
             "semi_major_axis", "mean_semi_major_axis", "altitude", "current", "emf",
             "time_days", "deorbit_progress", "theta", "phi", "goal_osculating", "goal_mean",
             "libration_energy")
"""The info entries of a step, in the columns of the info array (flags are 0.0 or 1.0)."""
(I_LIBRATION, I_DEORBIT, I_HINGE, I_PENALTY, I_A_OSC, I_A_MEAN, I_ALTITUDE, I_CURRENT,
 I_EMF, I_TIME_DAYS, I_PROGRESS, I_THETA, I_PHI, I_GOAL_OSC, I_GOAL_MEAN,
 I_ENERGY) = range(16)
N_INFO = len(INFO_KEYS)


DIPOLE_TILT_DEG = 10.0
"""[deg] the geomagnetic dipole's tilt from the spin axis (IGRF: 9.4-11.5 deg, 1900-2030)."""

DEORBIT_SCALINGS = ("none", "dipole", "dipole_low_authority")


def authority_faded_scale(scale: float, authority: float) -> float:
    """1 + (scale - 1) w, w falling linearly from 1 to 0 as C_u I_max goes over
    AUTHORITY_FADE: where the Lorentz torque overpowers the gravity gradient the libration
    is pumped within hours, and the deorbit term keeps its unscaled weight there."""
    return 1.0 + (scale - 1.0) * (1.0 - high_authority_share(authority))


def dipole_deorbit_scale(inclination_rad: float, tilt_deg: float = DIPOLE_TILT_DEG) -> float:
    """1 / the RMS over Earth's rotation of the orbit-normal component of a unit dipole
    tilted by tilt_deg: the angle between the orbit normal and the dipole axis sweeps
    i +- tilt as the axis turns, and the mean of its cos^2 is
    cos^2 i cos^2 tilt + sin^2 i sin^2 tilt / 2. 1 / cos(tilt) at i = 0, sqrt(2) /
    sin(tilt) (8.1) at 90 deg."""
    c, s = math.cos(inclination_rad), math.sin(inclination_rad)
    t = math.radians(tilt_deg)
    return 1.0 / math.sqrt((c * math.cos(t)) ** 2 + 0.5 * (s * math.sin(t)) ** 2)


@nb.njit(cache=True)
def _energy_excess(x, floor):
    h = libration_energy(x[O_THETA], x[O_PHI], x[O_THETA_DOT], x[O_PHI_DOT],
                         x[O_OMEGA_ORBIT])
    return max(0.0, h - floor)


@nb.njit(cache=True)
def step_outputs(before, after, active, hinge, hinge_weight, tumble_penalties, energy_weights,
                 energy_floor, goal_col, a0, deorbit_scales, steps, limits, obs, rewards,
                 terminated, truncated, info):
    """Observations, rewards, end flags and info of a step (or of a reset, with no system
    active) for every system.

    before, after: (N, N_OUT) readouts around the step; active (N,) bool: the systems that
    stepped (the others get zero terms and no flags); hinge: the reward kind; goal_col:
    the readout flag that terminates; a0 (N,): each episode's initial osculating a;
    tumble_penalties (N,): each episode's penalty on the step that tumbles;
    deorbit_scales (N,): each episode's factor on the deorbit term (1 in v0);
    energy_weights (N,): each episode's weight on the libration-energy term (0 in v0);
    steps, limits (N,) int: steps taken (incremented here) and the truncation limit.
    """
    observe_readout(after, obs)
    for i in range(after.shape[0]):
        x = after[i]
        row = info[i]
        if active[i]:
            steps[i] += 1
            lib = before[i, O_J_LIBRATION] - x[O_J_LIBRATION]
            dep = deorbit_scales[i] * (before[i, O_J_DEORBIT] - x[O_J_DEORBIT])
            hin = hinge_weight * (before[i, O_J_HINGE] - x[O_J_HINGE])
            tumbled = x[O_TUMBLED] != 0.0
            pen = -tumble_penalties[i] if tumbled else 0.0
            eng = -energy_weights[i] * (_energy_excess(x, energy_floor)
                                        - _energy_excess(before[i], energy_floor)) \
                if energy_weights[i] != 0.0 else 0.0
            rewards[i] = (hin if hinge else lib) + dep + pen + eng
            terminated[i] = tumbled or x[goal_col] != 0.0
            truncated[i] = (not terminated[i]) and steps[i] >= limits[i]
        else:
            lib = dep = hin = pen = eng = 0.0
            rewards[i] = 0.0
            terminated[i] = False
            truncated[i] = False
        row[I_LIBRATION] = lib
        row[I_DEORBIT] = dep
        row[I_HINGE] = hin
        row[I_PENALTY] = pen
        row[I_A_OSC] = x[O_A_OSC]
        row[I_A_MEAN] = x[O_A_MEAN]
        row[I_ALTITUDE] = x[O_ALTITUDE]
        row[I_CURRENT] = x[O_CURRENT]
        row[I_EMF] = x[O_EMF]
        row[I_TIME_DAYS] = x[O_TIME] / SECONDS_PER_DAY
        row[I_PROGRESS] = (a0[i] - x[O_A_OSC]) / (a0[i] - x[O_A_GOAL])
        row[I_THETA] = x[O_THETA]
        row[I_PHI] = x[O_PHI]
        row[I_GOAL_OSC] = x[O_GOAL_OSC]
        row[I_GOAL_MEAN] = x[O_GOAL_MEAN]
        row[I_ENERGY] = eng


@nb.njit(cache=True)
def first_bad_action(actions):
    """Index of the first action outside [-1, 1] or non-finite, else -1."""
    for i in range(actions.shape[0]):
        x = actions[i]
        if not (-1.0 <= x <= 1.0):
            return i
    return -1
