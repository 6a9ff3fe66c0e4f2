"""The rigid-tether reference: the fastest deorbit without libration.

The simulator's rigid-tether mode (``Settings(rigid_tether=True)``) holds the libration at
zero, the tether along the local vertical, and this law drives the largest current with
the sign of E_m at every control period, so the Lorentz force is the largest drag the
system can make. No libration, so no switch and no tumble: every campaign shows it beside
the policies, to say how much of the libration-free speed each keeps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edt_gym.core import layout as L
from edt_gym.params import check_range


@dataclass(frozen=True)
class RigidTetherReference:
    """I = I_0 sgn(E_m) always, on a tether held along the local vertical."""

    current: float = 0.1
    """[A] I_0 (the system's I_max)."""

    requires_rigid_tether = True
    """Run it only with ``Settings(rigid_tether=True)``."""

    def __post_init__(self):
        check_range("RigidTetherReference.current", self.current, 0.0, 100.0, low_open=True)

    @property
    def name(self) -> str:
        return "rigid tether"

    def control_row(self) -> np.ndarray:
        row = np.zeros(L.N_CONTROL)
        row[L.C_KIND] = L.KIND_SIGNED
        row[L.C_CURRENT] = self.current
        return row
