"""The shipped generalist's flight on a design: the policy spec its rules fly it behind.

Each rule was fixed before the held-out flights that followed it:

- C_u I_max >= ``STRONG_CURRENT_AUTHORITY`` (1, where the training's high-authority cap
  begins to fade in, from round 45, ``results/campaigns/midcurrent_r45/PROTOCOL.md``; 2,
  where it is whole, until then), where strategy 2 has a fastest stable chi on the design
  with p95 peak P: behind chi 45 with the energy cap at P - ``PEAK_CAP_MARGIN_DEG``
  everywhere, no higher than ``PEAK_CAP_CEILING_DEG``, ``cap:C:shield:45:AGENT`` (round 46,
  ``results/campaigns/peakcap_r46/PROTOCOL.md``, and its ceiling from round 47,
  ``results/campaigns/peakceiling_r47/PROTOCOL.md``); where it has none, and everywhere with
  C_u I_max >= 1 until round 46, the strong-current flight: behind chi 45, with the cap at
  45 within 30 deg of the equator, ``equator:45:shield:45:AGENT``;
- the near-polar moderate-current class (``campaigns.designs.is_polar_moderate_current``):
  behind chi 45 with the energy cap at a pure roll's energy of amplitude P -
  ``POLAR_CAP_MARGIN_DEG``, P strategy 2's p95 peak libration on the design (the peak of its
  fastest stable chi, ``campaigns.analysis.best_chi_peak``, which ``edt-gym limits``
  prints with the cap): ``cap:C:shield:45:AGENT``, C = asin(sqrt(4/3) sin(P - 1)) (round 38,
  ``results/campaigns/rollcap_r38/PROTOCOL.md``). There the roll carries the libration, and
  behind a cap the roll rides at the cap's energy. Round 34's fixed cap at 35 kept the peak
  low and cost the time where strategy 2 flies wider (held-out 07: 1.153 of its time), and
  round 36's P + 2 left the peak 1.5-4 deg below strategy 2's where P is large. From round
  49 the pitch's own energy is capped too, at a pure pitch's of ``POLAR_PITCH_CAP_DEG``,
  ``pitch:20:cap:C:shield:45:AGENT`` (``results/campaigns/pitchcap_r49/PROTOCOL.md``): the
  roll cap C, in a pitch's degrees, is above P, and let a pitch that carries the libration
  ride past strategy 2's peak. From round 50, on the class's low-current corner (C_u I_max
  below ``POLAR_CORNER_AUTHORITY``) where strategy 2's switch does not bind at its fastest
  stable chi (its current off at most 5 % of the time, where the aims set no peak bar),
  without the roll cap: ``pitch:20:cap:89:shield:45:AGENT``
  (``results/campaigns/corner_r50/PROTOCOL.md``). There the roll cap held the roll at
  strategy 2's peak, and without it generalist42 flies the roll to 45-50 deg and deorbits
  in 0.4-0.9 of strategy 2's time;
- the paper's own system (C_u I_max 0.88): behind chi 45 with the training's caps lifted,
  ``PAPER_SYSTEM_FLIGHT`` (round 42; behind chi 45 and the equator cap from validation
  rounds 14-19 to round 42);
- elsewhere: behind strategy 2's fastest stable chi on the design within the agent's
  training range of limits (``FLIGHT_LIMIT_RANGE_DEG``; round 4, and round 28 on a sweep
  widened until that chi is bracketed), which ``edt-gym limits RUNS --range 8 45`` reads
  from a sweep of strategy 2 on the design: ``equator:45:shield:CHI:AGENT``.
"""

from __future__ import annotations

import math

from campaigns.analysis import flight_limit
from campaigns.designs import SYSTEM_KEYS, control_authority, is_polar_moderate_current
from edt_gym.core.libration import ROLL_OF_PITCH_SEPARATRIX_DEG, pitch_amplitude_of_roll_deg
from edt_gym.observation import AUTHORITY_FADE
from edt_gym.params import TetherSystem, check_range

SHIPPED_GENERALIST = "results/agents/generalist42"
PAPER_SYSTEM_FLIGHT = "cap:89:shield:45"
"""The flight on the paper's system: the switch at chi 45 with the training's caps lifted
(the cap at 89 deg, which no flight short of a tumble reaches). Round 42 chose it for
generalist42, which reverses where the hinge 40 specialist does (rounds 40-41): behind it
that network flies the paper's validation cases at hinge 40's peak, where behind the caps
it was cut 6.5-8.1 % of the time (generalist39 behind it rides 15 deg higher)."""
STRONG_CURRENT_AUTHORITY = AUTHORITY_FADE[0]
"""C_u I_max from which the strong-current flight is flown (1: where the switch's
high-authority cap begins to fade in). Round 45 moved it from 2 (where that cap is whole):
on designs with C_u I_max in [1, 2) behind strategy 2's own chi the generalist only matched
strategy 2 (round 43's fresh 02) or was later (round 44's test 01, 1.170)."""
STRONG_CURRENT_AUTHORITY_TO_ROUND_44 = AUTHORITY_FADE[1]
"""The threshold rounds 4-44 flew by (2)."""
PEAK_CAP_MARGIN_DEG = 3.0
"""[deg] from round 46 a strong-current design with a stable chi flies behind the energy cap
this far below strategy 2's p95 peak P there: on round 46's exploration the smallest of 3, 6
and 12, and the fastest, with every p95 peak below strategy 2's."""
PEAK_CAP_CEILING_DEG = 58.0
"""[deg] from round 47 the strong-current cap is no higher than this: on round 47's
exploration the cap at P - 3 = 68.1 tumbled in 8 of 8 starts (P 71.1), at 58 none did, and
caps from 57 up gave the same days where P was near 70."""
RULES_ROUND = 50
"""The round of the latest rules. ``generalist_flight(..., rules_round=R)`` applies the rules
as they stood in round R (42, when generalist42 shipped, to this): a committed round script
passes its own round, so that its campaigns keep the flights they flew."""
RULES_ROUND_RANGE = (42, RULES_ROUND)
POLAR_CAP_MARGIN_DEG = 1.0
"""[deg] the polar class's cap is a roll's energy this far below strategy 2's p95 peak: the
smallest margin of 0.5-2 at which generalist31's p95 peak stayed below strategy 2's on all
eight of round 38's validation designs."""
POLAR_PITCH_CAP_DEG = 20.0
"""[deg] from round 49 the polar class also flies behind a cap on the pitch's own energy at a
pure pitch's of this amplitude: on round 49's explorations the one of 10, 15 and 20 that cost
no time on eight designs like held-out 07 (0.999-1.003 of the flight's without it), and that
held a pitch riding to 48.7 deg at 28.5, below the roll, so the p95 peak fell below strategy
2's there (pitchcap 02)."""
POLAR_CORNER_AUTHORITY = 0.15
"""C_u I_max below which a design of the polar class is in its low-current corner: there,
from round 50, where strategy 2's switch does not bind the roll cap is lifted (fixed before
round 50's explorations, above the three designs where round 49's flight missed the 1 %
aim: C_u I_max 0.087, 0.135 and 0.144)."""
FLIGHT_LIMIT_RANGE_DEG = (8.0, 45.0)


def is_paper_system(design: dict) -> bool:
    """The paper's tether system (``TetherSystem()``'s masses, tether and current)."""
    paper = TetherSystem()
    return all(math.isclose(design[k], getattr(paper, k), rel_tol=1e-9) for k in SYSTEM_KEYS)


POLAR_PEAK_RANGE_DEG = (POLAR_CAP_MARGIN_DEG, ROLL_OF_PITCH_SEPARATRIX_DEG + POLAR_CAP_MARGIN_DEG)
"""[deg] strategy 2's p95 peaks the polar cap is defined for: [1, 61), a roll at or past 60
deg having a pitch's energy at the separatrix."""


def polar_cap_deg(strategy2_peak_deg: float) -> float:
    """[deg, to 0.1] the polar class's energy cap for strategy 2's p95 peak on the design:
    the pitch amplitude with the energy of a pure roll at that peak less the margin."""
    check_range("strategy2_peak_deg", strategy2_peak_deg, *POLAR_PEAK_RANGE_DEG,
                high_open=True)
    return round(pitch_amplitude_of_roll_deg(strategy2_peak_deg - POLAR_CAP_MARGIN_DEG), 1)


PEAK_CAP_RANGE_DEG = (PEAK_CAP_MARGIN_DEG + 5.0, 90.0)
"""[deg] strategy 2's p95 peaks the strong-current cap is defined for (a cap of 5-87 deg)."""


def check_rules_round(rules_round) -> int:
    """Raise ``ValueError`` unless ``rules_round`` is an int in ``RULES_ROUND_RANGE``."""
    low, high = RULES_ROUND_RANGE
    if not isinstance(rules_round, int) or not low <= rules_round <= high:
        raise ValueError(f"rules_round = {rules_round!r} is outside the valid range "
                         f"[{low}, {high}] (the rounds since generalist42 shipped)")
    return rules_round


def peak_cap_deg(strategy2_peak_deg: float, rules_round: int = RULES_ROUND) -> float:
    """[deg, to 0.1] the strong-current cap for strategy 2's p95 peak on the design: that
    peak less ``PEAK_CAP_MARGIN_DEG`` (round 46), no higher than ``PEAK_CAP_CEILING_DEG``
    (from round 47)."""
    check_rules_round(rules_round)
    check_range("strategy2_peak_deg", strategy2_peak_deg, *PEAK_CAP_RANGE_DEG)
    cap = round(strategy2_peak_deg - PEAK_CAP_MARGIN_DEG, 1)
    return min(cap, PEAK_CAP_CEILING_DEG) if rules_round >= 47 else cap


def generalist_flight(design: dict, limit_deg: float | None = None,
                      agent: str = SHIPPED_GENERALIST,
                      strategy2_peak_deg: float | None = None,
                      rules_round: int = RULES_ROUND,
                      strategy2_switch_binds: bool | None = None) -> str:
    """The spec to fly ``agent`` (the shipped generalist) behind on ``design`` (a dict with
    ``SYSTEM_KEYS`` and ``inclination_deg``, as ``campaigns.designs`` draws them).
    ``limit_deg``, strategy 2's fastest stable chi on the design, is needed (and only
    used) where neither the strong-current nor the polar rule applies;
    ``strategy2_peak_deg``, the p95 peak libration of strategy 2 at that chi, on the polar
    class and (from round 46) the strong-current designs, where None says that strategy 2
    has no stable chi on the design; ``rules_round``, the round whose rules to apply
    (``RULES_ROUND_RANGE``); ``strategy2_switch_binds``, whether strategy 2's current at
    that chi is off more than 5 % of the time, on the polar class's low-current corner
    (from round 50)."""
    missing = [k for k in (*SYSTEM_KEYS, "inclination_deg") if k not in design]
    if missing:
        raise ValueError(f"design lacks {', '.join(missing)}; valid: a dict with "
                         f"{', '.join(SYSTEM_KEYS)} and inclination_deg")
    check_rules_round(rules_round)
    strong_current_authority = (STRONG_CURRENT_AUTHORITY if rules_round >= 45
                                else STRONG_CURRENT_AUTHORITY_TO_ROUND_44)
    authority = control_authority(design)
    if is_polar_moderate_current({**design, "control_authority": authority}):
        if strategy2_peak_deg is None:
            raise ValueError("strategy2_peak_deg is needed on the near-polar moderate-current "
                             f"class (C_u I_max {authority:.3g}, inclination "
                             f"{design['inclination_deg']:g} deg): strategy 2's p95 peak "
                             "libration at its fastest stable chi on the design, in "
                             f"[{POLAR_PEAK_RANGE_DEG[0]:g}, {POLAR_PEAK_RANGE_DEG[1]:g}) deg "
                             "(edt-gym limits RUNS --range 8 45 prints it)")
        flight = f"cap:{polar_cap_deg(strategy2_peak_deg):g}:shield:45:{agent}"
        if rules_round >= 50 and authority < POLAR_CORNER_AUTHORITY:
            if strategy2_switch_binds is None:
                raise ValueError("strategy2_switch_binds is needed on the polar class's "
                                 f"low-current corner (C_u I_max {authority:.3g}, below "
                                 f"{POLAR_CORNER_AUTHORITY:g}): whether strategy 2's current "
                                 "at its fastest stable chi is off more than 5 % of the time "
                                 "(edt-gym limits RUNS --range 8 45 prints it)")
            if not strategy2_switch_binds:
                return f"pitch:{POLAR_PITCH_CAP_DEG:g}:{PAPER_SYSTEM_FLIGHT}:{agent}"
        return f"pitch:{POLAR_PITCH_CAP_DEG:g}:{flight}" if rules_round >= 49 else flight
    if is_paper_system(design):
        return f"{PAPER_SYSTEM_FLIGHT}:{agent}"
    if authority >= strong_current_authority:
        if rules_round >= 46 and strategy2_peak_deg is not None:
            return f"cap:{peak_cap_deg(strategy2_peak_deg, rules_round):g}:shield:45:{agent}"
        return f"equator:45:shield:45:{agent}"
    if limit_deg is None:
        low, high = FLIGHT_LIMIT_RANGE_DEG
        raise ValueError(f"limit_deg is needed on this design (C_u I_max {authority:.3g}, "
                         f"below {strong_current_authority:g}, inclination "
                         f"{design['inclination_deg']:g} deg, not the polar class): strategy "
                         f"2's fastest stable chi on it, in [{low:g}, {high:g}] deg "
                         f"(edt-gym limits RUNS --range {low:g} {high:g})")
    check_range("limit_deg", limit_deg, *FLIGHT_LIMIT_RANGE_DEG)
    return f"equator:45:shield:{limit_deg:g}:{agent}"


def sweep_flight(design: dict, rows, agent: str = SHIPPED_GENERALIST,
                 rules_round: int = RULES_ROUND) -> str:
    """``generalist_flight`` on a design (named as its case), with the limit and the peak
    (and whether the switch binds there) that ``campaigns.analysis.flight_limit`` reads
    from strategy 2's sweep rows on it over the training range of limits, as ``edt-gym
    limits SWEEP --generalist`` reads them."""
    limit = flight_limit(rows, design["name"], *FLIGHT_LIMIT_RANGE_DEG)
    return generalist_flight(design, limit["chi_deg"], agent, limit["peak_p95_deg"],
                             rules_round, limit["switch_binds"])
