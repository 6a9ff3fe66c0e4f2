"""From an action to the tether current: the one place where the two action frames are
defined, for the environments and for the campaigns that fly trained agents.

- ``"current"`` (EDTDeorbit-v0 and v1's default): I = a I_max.
- ``"emf"``: I = a I_max sgn(E_m), E_m the motional EMF at the start of the step. a = 1
  is then the rigid-tether reference's current (always a drag, whatever the inclination or
  the field's direction), a < 1 less of it, a < 0 a thrust. On near-polar and retrograde
  orbits E_m changes sign along the orbit, and a policy in the current frame must learn
  every one of those switches from a small observation entry.
"""

from __future__ import annotations

import numpy as np

ACTION_FRAMES = ("current", "emf")


def action_currents(actions, max_currents, emf, frame: str) -> np.ndarray:
    """(N,) currents [A] from actions (N,) in [-1, 1], each system's I_max (N,) [A] and
    E_m (N,) [V/m] (only read in the emf frame)."""
    currents = np.asarray(actions, dtype=np.float64) * max_currents
    if frame == "emf":
        return currents * np.sign(emf)
    if frame != "current":
        raise ValueError(f"action_frame = {frame!r}; valid: {', '.join(ACTION_FRAMES)}")
    return currents
