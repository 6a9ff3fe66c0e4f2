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
law pumps the roll over the top within days (validation 07, 11 deg: every start). So it
flies behind the energy switch (``edt_gym.actions.energy_switch``, the generalist's shield):
at chi 45 deg with the energy cap at a 45 deg pitch's energy, the shipped generalist's
flight on such systems. It reads only the EDTDeorbit-v1 observation: the pitch, its rate,
b_theta, E_m's sign, the orbit rate and C_u I_max, from which T follows.

It is a reference for the campaigns, not a controller tuned on their designs: the tilt is
the analytic one, and the gains were compared on validation designs 07 and 09 only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from edt_gym import observation as obs_layout
from edt_gym.actions import (
    DRAG_OPTIMAL_TILT_DEG,
    TILT_DAMPING,
    TILT_STIFFNESS,
    energy_switch,
    full_current_torque,
    tilt_fraction,
)
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.params import check_range

__all__ = ["DRAG_OPTIMAL_TILT_DEG", "TiltHold", "full_current_torque"]


@dataclass(frozen=True)
class TiltHold:
    """The drag current's fraction that holds the pitch at ``tilt_deg`` towards its torque,
    behind the energy switch with limit ``chi_deg`` and cap ``energy_cap_deg``."""

    tilt_deg: float = DRAG_OPTIMAL_TILT_DEG
    stiffness: float = TILT_STIFFNESS
    """k_p, over the orbital rate squared."""
    damping: float = TILT_DAMPING
    """k_d, over the orbital rate."""
    chi_deg: float = 45.0
    """[deg] the energy switch's limit."""
    energy_cap_deg: float = 45.0
    """[deg] the switch's energy cap as a pure pitch amplitude (0: none)."""

    action_frame = "emf"
    n_obs = obs_layout.N_OBS_V1

    def __post_init__(self):
        check_range("TiltHold.tilt_deg", self.tilt_deg, 0.0, 60.0)
        check_range("TiltHold.stiffness", self.stiffness, 0.0, 100.0)
        check_range("TiltHold.damping", self.damping, 0.0, 100.0)
        check_range("TiltHold.chi_deg", self.chi_deg, 0.0, 90.0, low_open=True,
                    high_open=True)
        check_range("TiltHold.energy_cap_deg", self.energy_cap_deg, 0.0, 89.0)

    @property
    def name(self) -> str:
        cap = f", cap {self.energy_cap_deg:g}" if self.energy_cap_deg else ""
        return f"tilt hold, {self.tilt_deg:.3g} deg (chi {self.chi_deg:g}{cap})"

    def fractions(self, batch) -> np.ndarray:
        """(n,) the law's drag-current fraction in [0, 1] before the switch, from v1
        observations (n, N_OBS_V1) (``edt_gym.actions.tilt_fraction``)."""
        return tilt_fraction(batch, self.tilt_deg, self.stiffness, self.damping)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: v1 observations (N_OBS_V1,) or (n, N_OBS_V1) -> the drag current's
        fraction, 0 where the switch withholds it. Another shape or a non-finite entry
        raises ``ValueError``."""
        batch, single = obs_layout.check_observations(observation, self.n_obs)
        fraction = self.fractions(batch)
        candidates = fraction * np.sign(batch[:, obs_layout.INDEX["emf"]])
        n = batch.shape[0]
        allowed = energy_switch(candidates, batch, np.full(n, math.radians(self.chi_deg)),
                                np.full(n, pitch_amplitude_energy(self.energy_cap_deg)))
        actions = np.where(allowed, fraction, 0.0).astype(np.float32)[:, None]
        return (actions[0] if single else actions), state
