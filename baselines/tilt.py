"""Tilt hold: a drag current modulated to hold the tether at a steady pitch, behind the
paper's energy switch: an analytic controller for the systems whose Lorentz torque
overpowers the gravity gradient (C_u I_max > 2), where strategy 2's switch binds.

The drag current's Lorentz torque pushes the pitch one way (the sign of sgn(E_m) b_theta)
and the gravity gradient pulls it back with 3 sin(theta) cos(theta) (MODEL.md section 9,
normalised by the orbital rate squared). At a steady tilt theta the current fraction of
I_max that the gravity gradient balances is f = 3 sin(theta) cos(theta) / T, T the
normalised torque of the full drag current, and the Lorentz power f I_max l |E_m| carries
E_m's factor cos(theta). So the deorbit work a steady tilt sustains is proportional to
sin(theta) cos^2(theta) / T, largest at tan(theta) = 1 / sqrt(2) (35.26 deg, the default),
where it is 1.155 / T of the rigid tether's. A system whose T is below 1.41 cannot reach
that tilt, and the law runs at full current.

The law is feedback linearisation with a PD term: the current fraction that makes the pitch
follow theta'' = -k_p (theta - theta*) - k_d theta', theta* = sgn(T) tilt, clipped to
[0, 1] (a drag, never a thrust). One current cannot hold the roll too, and on its own the
law pumps the roll over the top within days (validation 07, 11 deg: every start). So the
campaigns' ``tilt`` spec flies it behind the energy switch, the generalist's shield
(``agents.shield.SwitchShield``), at ``SWITCH_CHI_DEG`` with the energy cap at
``SWITCH_ENERGY_CAP_DEG``'s pitch energy: the shipped generalist's flight on such
systems. It reads only the EDTDeorbit-v1 observation: the pitch, its rate, b_theta, E_m's
sign, the orbit rate and C_u I_max, from which T follows.

It is a reference for the campaigns, not a controller tuned on their designs: the tilt is
the analytic one, and the gains were compared on validation designs 07 and 09 only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edt_gym import observation as obs_layout
from edt_gym.actions import DRAG_OPTIMAL_TILT_DEG, TILT_DAMPING, TILT_STIFFNESS, tilt_fraction
from edt_gym.params import check_range

SWITCH_CHI_DEG = 45.0
"""[deg] the energy switch's limit the ``tilt`` spec flies the law behind."""
SWITCH_ENERGY_CAP_DEG = 45.0
"""[deg] that switch's energy cap, as a pure pitch amplitude."""


@dataclass(frozen=True)
class TiltHold:
    """The drag current's fraction that holds the pitch at ``tilt_deg`` towards its torque
    (no switch of its own: ``SwitchShield(TiltHold(), chi, ...)`` puts it behind one)."""

    tilt_deg: float = DRAG_OPTIMAL_TILT_DEG
    stiffness: float = TILT_STIFFNESS
    """k_p, over the orbital rate squared."""
    damping: float = TILT_DAMPING
    """k_d, over the orbital rate."""

    action_frame = "emf"
    n_obs = obs_layout.N_OBS_V1

    def __post_init__(self):
        check_range("TiltHold.tilt_deg", self.tilt_deg, 0.0, 60.0)
        check_range("TiltHold.stiffness", self.stiffness, 0.0, 100.0)
        check_range("TiltHold.damping", self.damping, 0.0, 100.0)

    @property
    def name(self) -> str:
        return f"tilt hold, {self.tilt_deg:.3g} deg"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: v1 observations (N_OBS_V1,) or (n, N_OBS_V1) -> the drag current's
        fraction in [0, 1] (``edt_gym.actions.tilt_fraction``). Another shape or a
        non-finite entry raises ``ValueError``."""
        batch, single = obs_layout.check_observations(observation, self.n_obs)
        actions = tilt_fraction(batch, self.tilt_deg, self.stiffness,
                                self.damping).astype(np.float32)[:, None]
        return (actions[0] if single else actions), state
