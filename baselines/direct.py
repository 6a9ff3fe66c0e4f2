"""The paper's direct strategies (MODEL.md section 8): an energy-based switch with limit
chi around a candidate current.

- strategy 1 (17): I_c = I_0, constant;
- strategy 2 (19): I_c = |I_0| sgn(E_m), a current that always drags.

The switch lets I_c through when |theta| <= chi and |phi| <= chi, or when the Lorentz
torques would take energy out of the libration. ``switch_test="literal"`` is the paper's
test, E_m (b_theta theta_dot + b_phi phi_dot) < 0, which reproduces its Tables 3 and 4;
``"physical"`` puts the sign of I_c in place of E_m (identical for strategy 2; for
strategy 1 it withholds the current that the literal test lets pump the libration).

A strategy runs in two ways that share one compiled decision function: inside the
simulator's compiled loop (``control_row``), and as a policy with Stable-Baselines3's
``predict`` signature acting on the observation of :mod:`edt_gym.observation`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from edt_gym import observation as obs_layout
from edt_gym.core import layout as L
from edt_gym.core.propagate import direct_current
from edt_gym.params import SWITCH_TESTS, check_choice, check_range

_KINDS = {
    "constant": L.KIND_CONSTANT_SWITCHED,
    "signed": L.KIND_SIGNED_SWITCHED,
    "always-on": L.KIND_CONSTANT,
}


@dataclass(frozen=True)
class DirectStrategy:
    """A switched direct strategy.

    kind: 'constant' (strategy 1), 'signed' (strategy 2) or 'always-on' (I_0 with no
    switch, which tumbles within hours: shown for contrast).
    """

    kind: str = "signed"
    current: float = 0.1
    """[A] I_0; its sign matters for strategy 1 only."""
    chi_deg: float = 18.0
    """[deg] libration limit chi, in (0, 90)."""
    switch_test: str = "literal"
    """'literal' (the paper's, default) or 'physical'."""
    max_current: float = 0.1
    """[A] the current that the action/observation scale refers to (predict's output)."""

    def __post_init__(self):
        check_choice("DirectStrategy.kind", self.kind, tuple(_KINDS))
        check_range("DirectStrategy.current", self.current, -10.0, 10.0)
        check_range("DirectStrategy.chi_deg", self.chi_deg, 0.0, 90.0, low_open=True,
                    high_open=True)
        check_choice("DirectStrategy.switch_test", self.switch_test, SWITCH_TESTS)
        check_range("DirectStrategy.max_current", self.max_current, 0.0, 10.0, low_open=True)
        if abs(self.current) > self.max_current:
            raise ValueError(f"DirectStrategy.current = {self.current!r} exceeds max_current "
                             f"= {self.max_current!r}; valid: |current| <= max_current")

    @property
    def name(self) -> str:
        number = {"constant": "strategy 1", "signed": "strategy 2", "always-on": "always on"}
        return f"{number[self.kind]} (chi={self.chi_deg:g} deg, {self.switch_test})"

    def control_row(self) -> np.ndarray:
        row = np.zeros(L.N_CONTROL)
        row[L.C_KIND] = _KINDS[self.kind]
        row[L.C_CURRENT] = self.current
        row[L.C_CHI] = math.radians(self.chi_deg)
        row[L.C_SWITCH_TEST] = L.TEST_LITERAL if self.switch_test == "literal" else \
            L.TEST_PHYSICAL
        return row

    def current_from(self, theta, phi, theta_dot, phi_dot, emf, b_theta, b_phi) -> float:
        """The strategy's current [A] for one system's physical quantities."""
        row = self.control_row()
        return direct_current(int(row[L.C_KIND]), self.current, row[L.C_CHI],
                              int(row[L.C_SWITCH_TEST]), theta, phi, theta_dot, phi_dot,
                              emf, b_theta, b_phi)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: observation (n_obs,) or (n_envs, n_obs) -> (action, state).

        The action is the current over max_current, in [-1, 1], shaped like SB3's. An
        observation of another shape or with a non-finite entry raises ``ValueError``.
        """
        batch, single = obs_layout.check_observations(observation)
        q = obs_layout.physical(batch)
        actions = np.empty((batch.shape[0], 1), dtype=np.float32)
        for j in range(batch.shape[0]):
            current = self.current_from(q["theta"][j], q["phi"][j], q["theta_dot"][j],
                                        q["phi_dot"][j], q["emf"][j], q["b_theta"][j],
                                        q["b_phi"][j])
            actions[j, 0] = current / self.max_current
        return (actions[0] if single else actions), state


@dataclass(frozen=True)
class FullCandidate:
    """The direct strategies' candidate current at I_0 = I_max as a ``predict`` policy, for
    a switch applied outside the compiled loop (``agents.shield.SwitchShield``, with the
    energy cap): a = 1 in the 'current' frame is strategy 1's I_c, in the 'emf' frame
    strategy 2's |I_0| sgn(E_m)."""

    action_frame: str = "emf"
    n_obs: int = obs_layout.N_OBS
    name: str = "full candidate current"

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        batch, single = obs_layout.check_observations(observation, self.n_obs)
        actions = np.ones((batch.shape[0], 1), dtype=np.float32)
        return (actions[0] if single else actions), state


def strategy_1(chi_deg: float = 18.0, current: float = 0.1, switch_test: str = "literal"):
    """The paper's strategy 1 (17): I_c = I_0 under the energy switch with limit chi."""
    return DirectStrategy("constant", current, chi_deg, switch_test)


def strategy_2(chi_deg: float = 18.0, current: float = 0.1, switch_test: str = "literal"):
    """The paper's strategy 2 (19): I_c = |I_0| sgn(E_m) under the energy switch."""
    return DirectStrategy("signed", current, chi_deg, switch_test)
