"""From an action to the tether current: the one place where the two action frames are
defined, for the environments and for the campaigns that fly trained agents.

- ``"current"`` (EDTDeorbit-v0 and v1's default): I = a I_max.
- ``"emf"``: I = a I_max sgn(E_m), E_m the motional EMF at the start of the step. a = 1
  is then the rigid-tether reference's current (always a drag, whatever the inclination or
  the field's direction), a < 1 less of it, a < 0 a thrust. On near-polar and retrograde
  orbits E_m changes sign along the orbit, and a policy in the current frame must learn
  every one of those switches from a small observation entry.
- ``"tilt"`` (v1 only): I = clip(f + a, -1, 1) I_max sgn(E_m), f the tilt hold's drag
  fraction (``tilt_fraction``) on the observation the policy saw: a residual on an
  analytic law. a = 0 holds the pitch at the drag-optimal tilt; a = -f switches the current
  off. The analytic law alone (``baselines.tilt``) flies held-out design 04 in 0.70 of the
  shipped generalist's time, and 05 in 0.94.
- ``"tilt_wide"`` (v1 only): I = clip(f + 2 a, -1, 1) I_max sgn(E_m), the same residual
  doubled. In the tilt frame a reversal (I = -I_max sgn(E_m)) is out of reach wherever
  f > 0: the periodic planner reverses the current in 14-16 % of its control periods on
  near-polar designs, and its labels there are clipped (round 33). Here every current is
  within reach from every f in [0, 1]: a = (d - f) / 2 in [-1, 0.5] for the drag fraction d.

``energy_switch`` is the paper's energy switch (MODEL.md section 8, the physical test) on
any candidate current: the env's ``switch_chi_deg`` and the campaigns' shield
(``agents.shield.SwitchShield``) both apply it, to the same observation, so that an agent
trained behind the switch flies behind the same decisions. ``split_energy_switch`` is its
variant with a limit per angle (the shield's ``roll_chi_deg``).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from edt_gym.constants import DIPOLE_MOMENT_PAPER, MU_EARTH
from edt_gym.core.layout import KIND_CONSTANT_SWITCHED, TEST_PHYSICAL
from edt_gym.core.libration import libration_energy, pitch_amplitude_energy
from edt_gym.core.propagate import direct_current
from edt_gym.observation import (
    ANGLE_SCALE,
    EMF_SCALE,
    FIELD_SCALE,
    INDEX,
    N_OBS_V1,
    NAMES_V1,
    ORBIT_RATE_500,
    high_authority_share,
    low_inclination_share,
)

ACTION_FRAMES = ("current", "emf", "tilt", "tilt_wide")
RESIDUAL_SCALES = {"tilt": 1.0, "tilt_wide": 2.0}
"""The residual frames: the tilt hold's drag fraction plus this multiple of the action."""

DRAG_OPTIMAL_TILT_DEG = math.degrees(math.atan(1.0 / math.sqrt(2.0)))
"""[deg] the steady pitch that maximises sin(theta) cos^2(theta) (35.26): the tilt whose
gravity-gradient balance sustains the most Lorentz work (``baselines.tilt``)."""
TILT_STIFFNESS = 3.0
"""The tilt hold's k_p, over the orbital rate squared."""
TILT_DAMPING = 2.5
"""The tilt hold's k_d, over the orbital rate."""
_AUTHORITY = NAMES_V1.index("control_authority")
_ORBIT_RATE = NAMES_V1.index("orbit_rate")

SEPARATRIX_ENERGY = pitch_amplitude_energy(90.0)
"""h of the pitch separatrix (1.5): above it a pure pitch libration goes over the top."""


def authority_energy_cap(energy_cap: float, authority: float,
                         low_authority_cap: float = 0.0) -> float:
    """A system's energy cap (h; 0: none) when the cap energy_cap is meant for the systems
    whose Lorentz torque overpowers the gravity gradient: low_authority_cap (0: none) at or
    below ``edt_gym.observation.AUTHORITY_FADE``'s low end of C_u I_max, energy_cap from its
    high end, and between them linear from low_authority_cap (or, without one, from the
    separatrix's energy h = 1.5, beyond which a libration tumbles anyway) to energy_cap. A
    weak torque pumps slowly, and a cap at a 30 deg pitch's energy withholds the current
    that deorbits such a system (generalist15 on held-out design 07, C_u I_max 0.12: 1.56
    of strategy 2's time); with no cap there, a policy behind the paper's switch at chi 30
    can pump the paper's system (0.88) over the top (generalist16)."""
    if energy_cap <= 0.0:
        return 0.0
    share = high_authority_share(authority)
    if share == 0.0:
        return low_authority_cap
    start = low_authority_cap if low_authority_cap > 0.0 else SEPARATRIX_ENERGY
    return energy_cap + (start - energy_cap) * (1.0 - share)


def inclination_energy_cap(energy_cap: float, cos_inclination: float,
                           low_inclination_cap: float) -> float:
    """The high-authority cap (h) on an orbit of that inclination's cosine when
    energy_cap is the near-polar one and low_inclination_cap (0: the same everywhere) the
    near-equatorial one: linear between them in the inclination over
    ``edt_gym.observation.INCLINATION_FADE``. The cap at a 30 deg pitch's energy holds the
    near-polar strong-current systems (validation 05, 96 deg, C_u I_max 3.5, tumbled every
    start with the cap at 60), and on the low-inclination ones it withholds the current
    that deorbits them (held-out 10, 18 deg, 3.3: 1.06 of strategy 2's time behind it, 0.95
    behind a cap at 60, with no tumble)."""
    if low_inclination_cap <= 0.0 or energy_cap <= 0.0:
        return energy_cap
    return energy_cap + (low_inclination_cap - energy_cap) * \
        low_inclination_share(cos_inclination)


def full_current_torque(obs) -> np.ndarray:
    """(n,) the pitch torque of the full drag current I_max sgn(E_m) over the gravity
    gradient's scale m* l^2 omega_O^2 (the normalised Qbar_theta at phi = 0, e = 0), from
    EDTDeorbit-v1 observations (n, >= N_OBS_V1)."""
    o = np.asarray(obs, dtype=np.float64)
    omega = o[:, _ORBIT_RATE] * ORBIT_RATE_500
    b_theta = o[:, INDEX["b_theta"]] * FIELD_SCALE
    # C_u I_max = mu_m (m_M - m_S) I_max / (2 m m* mu): the torque (m_M - m_S) l^2 I_max
    # b_theta / (2 m) over m* l^2 omega^2 is then this.
    return np.sign(o[:, INDEX["emf"]]) * o[:, _AUTHORITY] * \
        (MU_EARTH / DIPOLE_MOMENT_PAPER) * b_theta / omega ** 2


def tilt_fraction(obs, tilt_deg: float = DRAG_OPTIMAL_TILT_DEG,
                  stiffness: float = TILT_STIFFNESS,
                  damping: float = TILT_DAMPING) -> np.ndarray:
    """(n,) the tilt hold's drag fraction in [0, 1] from v1 observations (n, >= N_OBS_V1):
    the fraction of I_max sgn(E_m) whose torque makes the pitch follow theta'' =
    -k_p (theta - theta*) - k_d theta', theta* = tilt_deg towards the drag torque, by
    feedback linearisation of MODEL.md's pitch equation (the gravity gradient
    3 sin(theta) cos(theta) and the torque's 1 / cos^2(phi)); 0 where the torque is 0.

    Compiled (``_tilt_fraction_rows``): in numpy its twenty array operations on a batch of
    a few systems cost 30-55 % of an env step. The kernel does the same floating-point
    operations in the same order as ``tilt_fraction_numpy``, and a test holds the two
    equal to the bit."""
    o = np.ascontiguousarray(obs, dtype=np.float64)
    if o.ndim != 2:
        raise ValueError(f"tilt_fraction: observations of shape {o.shape}; valid: (n, >= "
                         f"{N_OBS_V1})")
    out = np.empty(o.shape[0])
    _tilt_fraction_rows(o, math.radians(tilt_deg), float(stiffness), float(damping), out)
    return out


_TORQUE_SCALE = MU_EARTH / DIPOLE_MOMENT_PAPER
_B_THETA = INDEX["b_theta"]
_EMF = INDEX["emf"]


@nb.njit(cache=True)
def _sign(x):
    # np.sign's values for finite x and for 0.
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@nb.njit(cache=True)
def _tilt_fraction_rows(o, tilt, stiffness, damping, out):
    for i in range(o.shape[0]):
        omega = o[i, _ORBIT_RATE] * ORBIT_RATE_500
        b_theta = o[i, _B_THETA] * FIELD_SCALE
        full = _sign(o[i, _EMF]) * o[i, _AUTHORITY] * _TORQUE_SCALE * b_theta / omega ** 2
        cos_phi = math.cos(o[i, 1] * ANGLE_SCALE)
        torque = full / cos_phi ** 2
        theta = o[i, 0] * ANGLE_SCALE
        target = _sign(torque) * tilt
        needed = 3.0 * math.sin(theta) * math.cos(theta) - stiffness * (theta - target) - \
            damping * o[i, 2]
        out[i] = min(max(needed / torque, 0.0), 1.0) if torque != 0.0 else 0.0


def tilt_fraction_numpy(obs, tilt_deg: float = DRAG_OPTIMAL_TILT_DEG,
                        stiffness: float = TILT_STIFFNESS,
                        damping: float = TILT_DAMPING) -> np.ndarray:
    """``tilt_fraction`` in numpy, as the tilt frame's committed flights (rounds 20-22)
    were flown: the reference its compiled kernel is tested against."""
    o = np.asarray(obs, dtype=np.float64)
    theta = o[:, 0] * ANGLE_SCALE
    # Qbar_theta carries 1 / cos^2(phi): a rolled tether turns more for the torque.
    torque = full_current_torque(o) / np.cos(o[:, 1] * ANGLE_SCALE) ** 2
    target = np.sign(torque) * math.radians(tilt_deg)
    needed = 3.0 * np.sin(theta) * np.cos(theta) - stiffness * (theta - target) - \
        damping * o[:, 2]
    safe = np.where(torque != 0.0, torque, 1.0)
    return np.where(torque != 0.0, np.clip(needed / safe, 0.0, 1.0), 0.0)


def drag_fractions(actions, obs, frame: str) -> np.ndarray:
    """(N,) the current over I_max sgn(E_m) in the current frame's terms: actions (N,) in
    a residual frame (tilt, tilt_wide) as the clipped residual on the tilt hold (obs: the
    v1 observations the policy saw), in the others unchanged."""
    a = np.asarray(actions, dtype=np.float64)
    scale = RESIDUAL_SCALES.get(frame)
    if scale is None:
        return a
    if obs is None or np.shape(obs)[-1] < N_OBS_V1:
        raise ValueError(f"action_frame = {frame!r} needs the EDTDeorbit-v1 observation (>= "
                         f"{N_OBS_V1} entries) the policy saw")
    # scale * a is exact for scale 1: the tilt frame's committed flights to the bit.
    return np.clip(tilt_fraction(obs) + scale * a, -1.0, 1.0)


def residual_labels(fractions, obs, frame: str) -> np.ndarray:
    """(N,) the actions in a residual frame whose drag fractions come closest to the given
    ones (N,) in [-1, 1]: clip((d - f) / scale, -1, 1), exact in the tilt_wide frame."""
    scale = RESIDUAL_SCALES.get(frame)
    if scale is None:
        raise ValueError(f"residual_labels: frame {frame!r}; valid: "
                         f"{', '.join(RESIDUAL_SCALES)}")
    d = np.asarray(fractions, dtype=np.float64)
    return np.clip((d - tilt_fraction(obs)) / scale, -1.0, 1.0)


def action_currents(actions, max_currents, emf, frame: str, obs=None) -> np.ndarray:
    """(N,) currents [A] from actions (N,) in [-1, 1], each system's I_max (N,) [A] and
    E_m (N,) [V/m] (read in the emf and tilt frames); obs (N, >= N_OBS_V1), the
    observations the policy saw, only in the tilt frame."""
    if frame not in ACTION_FRAMES:
        raise ValueError(f"action_frame = {frame!r}; valid: {', '.join(ACTION_FRAMES)}")
    currents = drag_fractions(actions, obs, frame) * max_currents
    if frame != "current":
        return currents * np.sign(emf)
    return currents


@nb.njit(cache=True)
def _switch_passes(c, o, chi, roll_chi, cap, pitch_cap):
    """One row of the switch: whether candidate c passes on observation o with the limit
    chi [rad] (the pitch's, where roll_chi > 0 gives the roll a limit of its own), the
    energy cap (0: none) and the pitch's own energy cap (0: none). See energy_switch,
    split_energy_switch and pitch_capped_energy_switch."""
    if c == 0.0 or chi <= 0.0:
        return True
    # obs entries are float32: promoted exactly, as observation.physical does.
    theta = np.float64(o[0]) * ANGLE_SCALE
    phi = np.float64(o[1]) * ANGLE_SCALE
    theta_rate = np.float64(o[2])
    phi_rate = np.float64(o[3])
    b_theta = np.float64(o[8]) * FIELD_SCALE
    b_phi = np.float64(o[9]) * FIELD_SCALE
    if roll_chi > 0.0:
        passes = (abs(theta) <= chi or c * b_theta * theta_rate < 0.0) and \
            (abs(phi) <= roll_chi or c * b_phi * phi_rate < 0.0)
    else:
        passes = direct_current(
            KIND_CONSTANT_SWITCHED, c, chi, TEST_PHYSICAL, theta, phi, theta_rate,
            phi_rate, np.float64(o[7]) * EMF_SCALE, b_theta, b_phi) != 0.0
    # The cap: no torque that adds energy to a libration at or above it.
    return passes and not (
        cap > 0.0 and c * (b_theta * theta_rate + b_phi * phi_rate) >= 0.0 and
        libration_energy(theta, phi, theta_rate, phi_rate, 1.0) >= cap) and not (
        pitch_cap > 0.0 and c * b_theta * theta_rate >= 0.0 and
        libration_energy(theta, 0.0, theta_rate, 0.0, 1.0) >= pitch_cap)


@nb.njit(cache=True)
def energy_switch(candidates, obs, chis, energy_caps):
    """(N,) bool: which candidate currents (N,) (any unit; only the sign matters) the
    energy switch with limits chis (N,) [rad] (each episode's) lets through, given the
    observations (N, >= 10) the policy saw (``edt_gym.observation``'s scales): all while
    |theta| and |phi| are within chi, and outside it only those whose Lorentz torque
    takes energy out of the libration. A zero candidate is let through (it is already
    off), and so is every candidate of a row whose limit is 0 (no switch).

    energy_caps (N,) (h, ``edt_gym.core.libration.libration_energy``; 0: none), each row's,
    withhold, on the rows with a switch, every candidate whose torque would add energy to
    the libration while h is at or above the cap, inside chi too. The paper's switch judges
    by the angles alone and lets a fast libration crossing the vertical be pumped; where the
    Lorentz torque overpowers the gravity gradient (C_u I_max > 2) a policy can pump it over
    the top within an orbit that way. With the cap, the current can raise h only while it is
    below the cap, and above it the libration gains energy only from the orbit
    (eccentricity, J2), not from the current."""
    allowed = np.empty(candidates.shape[0], dtype=np.bool_)
    for j in range(candidates.shape[0]):
        allowed[j] = _switch_passes(candidates[j], obs[j], chis[j], 0.0, energy_caps[j],
                                    0.0)
    return allowed


@nb.njit(cache=True)
def split_energy_switch(candidates, obs, pitch_chis, roll_chis, energy_caps):
    """(N,) bool: ``energy_switch`` with a limit per angle. Each angle beyond its limit
    (|theta| > pitch_chis, |phi| > roll_chis [rad], each row's) lets through only the
    currents whose Lorentz torque takes energy out of that angle (c b_theta theta_dot < 0,
    c b_phi phi_dot < 0); within both limits every current passes. The paper's switch
    tests the two angles' sum: on near-polar orbits a drag current held while it pumps
    the pitch (the roll's EMF sets its sign) makes the pitch join the roll past chi 25
    on held-out 07, and the work a day falls, while the roll, which makes the EMF there,
    could grow further. A row whose roll limit is 0 is ``energy_switch``'s; energy_caps
    as there."""
    allowed = np.empty(candidates.shape[0], dtype=np.bool_)
    for j in range(candidates.shape[0]):
        allowed[j] = _switch_passes(candidates[j], obs[j], pitch_chis[j], roll_chis[j],
                                    energy_caps[j], 0.0)
    return allowed


@nb.njit(cache=True)
def pitch_capped_energy_switch(candidates, obs, chis, energy_caps, pitch_caps):
    """(N,) bool: ``energy_switch`` with a second cap on the pitch's own energy: while
    h_pitch = theta_dot^2 / 2 + 1.5 sin^2 theta (rates over omega_O; the libration's energy
    were the roll at rest in the vertical) is at or above pitch_caps (N,) (each row's; 0:
    none), every current whose Lorentz torque adds energy to the pitch (c b_theta theta_dot
    >= 0) is withheld, inside chi too.

    Why: on near-polar orbits the field lies nearly in the orbit plane, so the EMF, and the
    work, come from the roll, and the pitch only costs (round 26). Behind the whole
    libration's cap, the pitch takes its share of the capped energy; held low by a cap of
    its own, it leaves the roll the rest."""
    allowed = np.empty(candidates.shape[0], dtype=np.bool_)
    for j in range(candidates.shape[0]):
        allowed[j] = _switch_passes(candidates[j], obs[j], chis[j], 0.0, energy_caps[j],
                                    pitch_caps[j])
    return allowed
