"""A trained agent behind the paper's energy switch: the agent chooses the current, and the
switch of the direct strategies (MODEL.md section 8, the physical test) lets it through
only while |theta| and |phi| are within the limit chi, or while the Lorentz torque it makes
takes energy out of the libration.

Every generalist tumbled within a day on the near-polar systems with a strong current
(C_u I_max above 2): its currents pumped the roll to 40 deg in an orbit. Strategy 2's
switch keeps those systems flying (at chi 5 on the validation design 02, peaks of
38-41 deg over 20 days). The shield is that switch and nothing else: the same compiled
decision function (``edt_gym.actions.energy_switch``), with the agent's current as the
candidate; ``EDTDeorbit-v1``'s ``switch_chi_deg`` applies the same function in training.
With ``roll_chi_deg`` the roll has a limit of its own (``split_energy_switch``; at flight
only): on near-polar orbits the roll makes the EMF and the pitch only costs.

With an energy cap (``energy_cap_deg``, the energy of a pure pitch libration of that
amplitude; ``switch_energy_cap_deg`` in training) the switch also withholds every current
that would add energy to a libration already at the cap, inside chi too: the paper's
switch judges by the angles alone, and a fast libration crossing the vertical can be
pumped over the top there. With ``cap_high_authority`` (``switch_energy_cap_high_authority``
in training) each system's cap is ``edt_gym.actions.authority_energy_cap`` of its C_u I_max,
read from the v1 observation: none (or ``low_authority_cap_deg``) where the gravity
gradient is the stiffer; with ``low_inclination_cap_deg``
(``switch_energy_cap_low_inclination_deg``) the high-authority cap is
``edt_gym.actions.inclination_energy_cap`` of the observation's inclination, wider near the
equator.
"""

from __future__ import annotations

import math

import numpy as np

from edt_gym import observation as obs_layout
from edt_gym.actions import (
    RESIDUAL_SCALES,
    authority_energy_cap,
    drag_fractions,
    energy_switch,
    inclination_energy_cap,
    pitch_capped_energy_switch,
    split_energy_switch,
)
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.params import check_range

CONTROL_AUTHORITY = obs_layout.NAMES_V1.index("control_authority")
COS_INCLINATION = obs_layout.NAMES_V1.index("cos_inclination")


class SwitchShield:
    """``agent`` (any ``predict`` policy on EDTDeorbit observations) with its current
    switched off outside chi unless it takes energy out of the libration (and, with an
    energy cap, anywhere while the libration's energy is at the cap unless it takes energy
    out)."""

    def __init__(self, agent, chi_deg: float, name: str | None = None,
                 energy_cap_deg: float = 0.0, cap_high_authority: bool = False,
                 low_authority_cap_deg: float = 0.0, low_inclination_cap_deg: float = 0.0,
                 roll_chi_deg: float = 0.0, pitch_cap_deg: float = 0.0):
        self.agent = agent
        self.chi_deg = check_range("shield chi_deg", chi_deg, 0.0, 90.0, low_open=True,
                                   high_open=True)
        self.energy_cap_deg = check_range("shield energy_cap_deg", energy_cap_deg, 0.0, 89.0)
        """[deg] the switch's energy cap, as a pure pitch amplitude (0: none)."""
        self._energy_cap = pitch_amplitude_energy(self.energy_cap_deg)
        self.cap_high_authority = bool(cap_high_authority)
        """The cap by system, from C_u I_max as read from the observation: the whole cap
        from 2, none (or low_authority_cap_deg) at or below 1
        (``edt_gym.actions.authority_energy_cap``)."""
        if self.cap_high_authority and not self.energy_cap_deg:
            raise ValueError("shield cap_high_authority = True needs an energy cap: "
                             "energy_cap_deg in (0, 89] deg")
        self.low_authority_cap_deg = check_range("shield low_authority_cap_deg",
                                                 low_authority_cap_deg, 0.0, 89.0)
        """[deg] with cap_high_authority, the cap where C_u I_max <= 1 (0: none)."""
        if self.low_authority_cap_deg and not self.cap_high_authority:
            raise ValueError("shield low_authority_cap_deg > 0 is the high-authority cap's "
                             "level where C_u I_max <= 1: it needs cap_high_authority = True")
        self._low_authority_cap = pitch_amplitude_energy(self.low_authority_cap_deg)
        self.low_inclination_cap_deg = check_range("shield low_inclination_cap_deg",
                                                   low_inclination_cap_deg, 0.0, 89.0)
        """[deg] with cap_high_authority, the high-authority cap within 30 deg of the
        equatorial plane, falling to energy_cap_deg over 30-60 (0: energy_cap_deg at every
        inclination)."""
        if self.low_inclination_cap_deg and not self.cap_high_authority:
            raise ValueError("shield low_inclination_cap_deg > 0 is the high-authority cap's "
                             "level near the equator: it needs cap_high_authority = True")
        self._low_inclination_cap = pitch_amplitude_energy(self.low_inclination_cap_deg)
        self.roll_chi_deg = check_range("shield roll_chi_deg", roll_chi_deg, 0.0, 90.0,
                                        high_open=True)
        """[deg] a limit of the roll's own (0: none): the switch is then
        ``edt_gym.actions.split_energy_switch``, chi_deg the pitch's limit."""
        self.pitch_cap_deg = check_range("shield pitch_cap_deg", pitch_cap_deg, 0.0, 89.0)
        """[deg] a cap on the pitch's own energy, as a pure pitch amplitude (0: none;
        ``edt_gym.actions.pitch_capped_energy_switch``)."""
        if self.pitch_cap_deg and (self.cap_high_authority or self.roll_chi_deg):
            raise ValueError("shield pitch_cap_deg > 0 goes with a plain energy cap (or none): "
                             "not with cap_high_authority or roll_chi_deg")
        self._pitch_cap = pitch_amplitude_energy(self.pitch_cap_deg)
        self.tells_chi = bool(getattr(agent, "observes_switch_chi", False))
        """The agent observes the limit (its last entry): the shield appends it to the
        observations it is given, which are the env's without it."""
        self.n_obs = getattr(agent, "n_obs", obs_layout.N_OBS) - int(self.tells_chi)
        if self.cap_high_authority and self.n_obs < obs_layout.N_OBS_V1:
            raise ValueError(f"shield cap_high_authority = True reads C_u I_max from an "
                             f"EDTDeorbit-v1 observation (>= {obs_layout.N_OBS_V1} entries); "
                             f"the agent's has {self.n_obs}")
        self.agent_frame = getattr(agent, "action_frame", "current")
        if self.agent_frame in RESIDUAL_SCALES and self.n_obs < obs_layout.N_OBS_V1:
            raise ValueError(f"shield: an agent in the {self.agent_frame} action frame reads an "
                             f"EDTDeorbit-v1 observation (>= {obs_layout.N_OBS_V1} "
                             f"entries); the agent's has {self.n_obs}")
        self.action_frame = "emf" if self.agent_frame in RESIDUAL_SCALES else \
            self.agent_frame
        """The frame of the shield's own actions: a residual-frame agent's residuals come out
        as fractions of the drag current (emf frame), so that a withheld one is 0 A."""
        self.name = name or f"{getattr(agent, 'name', 'agent')}, shield chi {chi_deg:g}"
        self.switched_off = 0
        """How many of the agent's non-zero actions the switch has withheld."""
        self.decisions = 0

    def attach(self, simulator):
        """Pass the simulator on to an agent that reads it beyond the observation (one
        with ``attach``, such as ``baselines.optimal.planner.PeriodicPlanner``). Returns
        self."""
        if hasattr(self.agent, "attach"):
            self.agent.attach(simulator)
        return self

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: the agent's action, or 0 where the switch withholds it."""
        batch, single = obs_layout.check_observations(observation, self.n_obs)
        chis = np.full(batch.shape[0], math.radians(self.chi_deg))
        if self.tells_chi:
            # float32, as the env hands the entry over.
            told = np.hstack((batch, (chis / obs_layout.SWITCH_CHI_SCALE)[:, None])).astype(
                np.float32)
            action, state = self.agent.predict(told[0] if single else told, state,
                                               episode_start, deterministic)
        else:
            action, state = self.agent.predict(observation, state, episode_start,
                                               deterministic)
        a = np.array(action, dtype=np.float32).reshape(batch.shape[0], -1)
        if self.agent_frame in RESIDUAL_SCALES:
            a[:, 0] = drag_fractions(a[:, 0], batch, self.agent_frame)
        # The switch needs the current's sign only: in the EMF frame a > 0 drags.
        candidates = a[:, 0].astype(np.float64)
        if self.action_frame == "emf":
            candidates = candidates * np.sign(batch[:, obs_layout.INDEX["emf"]])
        if self.roll_chi_deg:
            allowed = split_energy_switch(candidates, batch, chis,
                                          np.full(batch.shape[0],
                                                  math.radians(self.roll_chi_deg)),
                                          self._energy_caps(batch))
        elif self.pitch_cap_deg:
            allowed = pitch_capped_energy_switch(candidates, batch, chis,
                                                 self._energy_caps(batch),
                                                 np.full(batch.shape[0], self._pitch_cap))
        else:
            allowed = energy_switch(candidates, batch, chis, self._energy_caps(batch))
        self.decisions += int(np.count_nonzero(candidates))
        self.switched_off += int(np.count_nonzero(~allowed))
        a[~allowed, 0] = 0.0
        return (a[0] if single else a), state

    def _energy_caps(self, batch) -> np.ndarray:
        if not self.cap_high_authority:
            return np.full(batch.shape[0], self._energy_cap)
        return np.array([authority_energy_cap(
            inclination_energy_cap(self._energy_cap, c, self._low_inclination_cap), a,
            self._low_authority_cap)
            for a, c in zip(batch[:, CONTROL_AUTHORITY], batch[:, COS_INCLINATION],
                            strict=True)])

    def summary(self) -> dict:
        """The share of the agent's currents the switch withheld (a campaign row's
        policy_summary), after the agent's own summary if it has one."""
        summary = dict(self.agent.summary()) if hasattr(self.agent, "summary") else {}
        summary |= {"shield_chi_deg": self.chi_deg,
                   "withheld_fraction": self.switched_off / self.decisions if self.decisions
                   else 0.0}
        if self.roll_chi_deg:
            summary["shield_roll_chi_deg"] = self.roll_chi_deg
        if self.energy_cap_deg:
            summary["shield_energy_cap_deg"] = self.energy_cap_deg
        if self.pitch_cap_deg:
            summary["shield_pitch_cap_deg"] = self.pitch_cap_deg
        if self.cap_high_authority:
            summary["shield_energy_cap_high_authority"] = True
        if self.low_authority_cap_deg:
            summary["shield_low_authority_cap_deg"] = self.low_authority_cap_deg
        if self.low_inclination_cap_deg:
            summary["shield_low_inclination_cap_deg"] = self.low_inclination_cap_deg
        return summary


__all__ = ["SwitchShield"]
