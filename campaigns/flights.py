"""The shipped generalist's flight on a design: the policy spec its rules fly it behind.

Each rule was fixed before the held-out flights that followed it:

- C_u I_max >= ``STRONG_CURRENT_AUTHORITY`` (the switch's cap at 30 deg is then the
  training's high-authority one), and the paper's own system, where it was validated so
  (validation rounds 14-19): behind chi 45, with the cap at 45 within 30 deg of the
  equator, ``equator:45:shield:45:AGENT``;
- the near-polar moderate-current class (``campaigns.designs.is_polar_moderate_current``):
  behind chi 45 with the energy cap at ``POLAR_CAP_DEG`` on every system (round 34,
  ``results/campaigns/caps_r34/PROTOCOL.md``), ``cap:35:shield:45:AGENT``;
- elsewhere: behind strategy 2's fastest stable chi on the design within the agent's
  training range of limits (``FLIGHT_LIMIT_RANGE_DEG``; round 4, and round 28 on a sweep
  widened until that chi is bracketed), which ``edt-gym limits RUNS --range 8 45`` reads
  from a sweep of strategy 2 on the design: ``equator:45:shield:CHI:AGENT``.
"""

from __future__ import annotations

import math

from campaigns.designs import SYSTEM_KEYS, control_authority, is_polar_moderate_current
from edt_gym.observation import AUTHORITY_FADE
from edt_gym.params import TetherSystem, check_range

SHIPPED_GENERALIST = "results/agents/generalist31"
STRONG_CURRENT_AUTHORITY = AUTHORITY_FADE[1]
"""C_u I_max from which the switch's high-authority cap is whole (2)."""
POLAR_CAP_DEG = 35.0
FLIGHT_LIMIT_RANGE_DEG = (8.0, 45.0)


def is_paper_system(design: dict) -> bool:
    """The paper's tether system (``TetherSystem()``'s masses, tether and current)."""
    paper = TetherSystem()
    return all(math.isclose(design[k], getattr(paper, k), rel_tol=1e-9) for k in SYSTEM_KEYS)


def generalist_flight(design: dict, limit_deg: float | None = None,
                      agent: str = SHIPPED_GENERALIST) -> str:
    """The spec to fly ``agent`` (the shipped generalist) behind on ``design`` (a dict with
    ``SYSTEM_KEYS`` and ``inclination_deg``, as ``campaigns.designs`` draws them).
    ``limit_deg``, strategy 2's fastest stable chi on the design, is needed (and only
    used) where neither the strong-current nor the polar rule applies."""
    missing = [k for k in (*SYSTEM_KEYS, "inclination_deg") if k not in design]
    if missing:
        raise ValueError(f"design lacks {', '.join(missing)}; valid: a dict with "
                         f"{', '.join(SYSTEM_KEYS)} and inclination_deg")
    authority = control_authority(design)
    if is_polar_moderate_current({**design, "control_authority": authority}):
        return f"cap:{POLAR_CAP_DEG:g}:shield:45:{agent}"
    if authority >= STRONG_CURRENT_AUTHORITY or is_paper_system(design):
        return f"equator:45:shield:45:{agent}"
    if limit_deg is None:
        low, high = FLIGHT_LIMIT_RANGE_DEG
        raise ValueError(f"limit_deg is needed on this design (C_u I_max {authority:.3g}, "
                         f"below {STRONG_CURRENT_AUTHORITY:g}, inclination "
                         f"{design['inclination_deg']:g} deg, not the polar class): strategy "
                         f"2's fastest stable chi on it, in [{low:g}, {high:g}] deg "
                         f"(edt-gym limits RUNS --range {low:g} {high:g})")
    check_range("limit_deg", limit_deg, *FLIGHT_LIMIT_RANGE_DEG)
    return f"equator:45:shield:{limit_deg:g}:{agent}"
