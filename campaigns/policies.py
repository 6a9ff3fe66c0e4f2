"""Policy specs: the strings that name a campaign's policies, so that tasks can build them
in any worker, and the families they belong to (for fronts and sweeps).

- ``strategy1:CHI`` / ``strategy2:CHI``: the paper's direct strategies with limit chi
  [deg] and the literal switch test (``strategy2:25:physical`` for the other);
  ``strategy2:12,15,18`` expands to one spec per chi;
- ``strategy3`` or ``strategy3:W_E``: the optimal reference with tracking
  (``baselines.optimal.OptimalStrategy``, default w_E = 0.25);
- ``rigid``: the rigid-tether reference (``baselines.reference``);
- ``tilt`` or ``tilt:DEG``: the tilt hold at that pitch [deg] (default the drag-optimal
  35.26) behind the energy switch at chi 45 with its cap at 45 (``baselines.tilt``), on
  EDTDeorbit-v1's observation;
- ``planner`` or ``planner:DEG``: the receding-horizon periodic planner with its
  repeating orbit within DEG (default 40) behind the energy switch at chi 45 with its cap
  at 45, as the tilt hold (``baselines.optimal.planner``); ``planner:DEG:TARGET``: the same
  planner whose plan ends, instead of repeating, with the libration's energy at most the
  start's or a TARGET-deg roll's (family 'planner (end energy)'); ``planner:DEG:TARGET:N``
  plans N orbits instead of two (round 51; family 'planner (end energy, N orbits)');
  ``planner:DEG:TARGET:N:igrf`` plans on the simulator's own (IGRF) field along its frozen
  orbit instead of eq. (20)'s dipole (round 52; family 'planner (end energy[, N orbits],
  igrf field)'; ``:dipole`` is the default);
- ``oracle``, ``oracle:PEAK`` or ``oracle:PEAK:TARGET``: strategy 2 with its chi chosen every
  12 minutes by a perfect-model look-ahead one orbit ahead, within PEAK and holding the
  libration's energy at a roll of TARGET (defaults 36 and 30; ``baselines.lookahead``);
  a reference that sees the future, not a controller;
- the path of a training run folder (or model .zip), ``PATH@best`` for its best
  evaluation model: a trained agent (``agents.policy.TrainedAgent``);
- ``shield:CHI:AGENT``: that agent behind the paper's energy switch with limit chi
  (``agents.shield.SwitchShield``). An agent trained behind the switch (the env's
  ``switch_chi_deg``) flies behind it at its training chi unless a shield spec names
  another; one trained over a range of limits needs a shield spec with a chi inside that
  range (and, if it observes the limit, ``observe_switch_chi``, is told that chi);
- ``cap:DEG:SHIELDED``: a shielded agent (``shield:CHI:AGENT``, or an agent trained
  behind a switch), a direct strategy (``strategy2:CHI``, ``strategy1:CHI:physical``) or a
  law flown behind the switch (``tilt...``, ``planner...``: its cap 45 replaced) with the
  switch's energy cap at the energy of a pure pitch libration of DEG
  (``edt_gym.actions.energy_switch``; 0: none), in the family '... (energy cap DEG)'. An
  agent trained with a cap (the env's ``switch_energy_cap_deg``, and the high-authority one
  of ``switch_energy_cap_high_authority``, ', energy cap DEG (high authority)', with
  ``switch_energy_cap_low_authority_deg`` '(high authority; LOW below)' and with
  ``switch_energy_cap_low_inclination_deg`` '(high authority; ...; EQ near the equator)') flies
  behind it unless a cap spec names another, which is the same on every system;
- ``equator:DEG:SHIELDED``: a shielded agent whose cap is the high-authority one, flown
  with that cap at the energy of a pure pitch libration of DEG on orbits within 30 deg of
  the equatorial plane, falling to its own over 30-60 deg
  (``edt_gym.actions.inclination_energy_cap``; the env's
  ``switch_energy_cap_low_inclination_deg``, here at flight only), in the family
  '... (equator cap DEG)'.
- ``roll:DEG:SHIELDED``: a shielded agent (any spec above that flies behind the shield) or
  strategy 2 (``roll:DEG:strategy2:CHI``) with the switch split by angle: the pitch within
  the shield's chi, the roll within DEG, each angle beyond its limit passing only the
  currents that take energy out of it (``edt_gym.actions.split_energy_switch``), in the
  family '... (roll limit DEG)'.
- ``pitch:DEG:SHIELDED``: a shielded agent or strategy 2 (``pitch:DEG:strategy2:CHI``), with
  or behind a plain energy cap (``cap:...``), whose switch also caps the pitch's own energy
  at that of a pure pitch libration of DEG (``edt_gym.actions.pitch_capped_energy_switch``),
  in the family '... (pitch cap DEG)'.

Every policy acts through one interface: ``control_row()`` (the compiled loop),
a Python policy ``policy(simulator) -> currents`` (strategy 3), or ``predict`` on the
env's observations (agents), in that order of preference.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from edt_gym.params import check_range

DIRECT = {"strategy1": ("strategy 1", "constant"), "strategy2": ("strategy 2", "signed")}
LAWS = (*DIRECT, "strategy3", "rigid", "tilt", "planner", "oracle")
"""The heads of specs that name a law, not a trained agent (the shield and the equator cap
wrap agents only)."""


@dataclass(frozen=True)
class PolicySpec:
    """A policy named by its spec, with its family and the family's parameter."""

    spec: str
    family: str
    """'strategy 1', 'strategy 2', 'strategy 3', 'rigid tether' or an agent family such as
    'PPO hinge' (the algorithm and the reward)."""
    parameter: float | None
    """chi [deg], w_E, or the agent's hinge limit [deg] (None for the paper's reward)."""
    label: str

    @property
    def is_reference(self) -> bool:
        return self.family == "rigid tether"


def expand(specs) -> list[str]:
    """Specs with comma lists of parameters expanded (``strategy2:12,15`` -> two, and
    ``cap:30:strategy2:12,15`` -> two capped)."""
    out = []
    for spec in specs:
        cap = split_cap(spec)
        if cap and cap[1].partition(":")[0] in DIRECT:
            out += [f"cap:{cap[0]}:{inner}" for inner in expand([cap[1]])]
            continue
        head, sep, rest = str(spec).partition(":")
        if head in (*DIRECT, "strategy3") and "," in rest:
            value, _, tail = rest.partition(":")
            out += [f"{head}:{v}{':' + tail if tail else ''}" for v in value.split(",")]
        else:
            out.append(str(spec))
    return out


def _split_wrapper(spec, head: str) -> tuple[str, str] | None:
    """(NUMBER text, inner spec) of a ``HEAD:NUMBER:INNER`` spec; None for any other."""
    s = str(spec)
    if not s.startswith(head + ":"):
        return None
    number, _, inner = s.removeprefix(head + ":").partition(":")
    return number, inner


def split_cap(spec: str) -> tuple[str, str] | None:
    """(DEG text, SHIELDED spec) of a ``cap:DEG:SHIELDED`` spec; None for any other spec."""
    return _split_wrapper(spec, "cap")


def split_roll(spec: str) -> tuple[str, str] | None:
    """(DEG text, SHIELDED spec) of a ``roll:DEG:SHIELDED`` spec; None for any other."""
    return _split_wrapper(spec, "roll")


def split_pitch(spec: str) -> tuple[str, str] | None:
    """(DEG text, SHIELDED spec) of a ``pitch:DEG:SHIELDED`` spec; None for any other."""
    return _split_wrapper(spec, "pitch")


def split_equator(spec: str) -> tuple[str, str] | None:
    """(DEG text, SHIELDED spec) of an ``equator:DEG:SHIELDED`` spec; None for any other."""
    return _split_wrapper(spec, "equator")


def unwrap(spec: str) -> tuple[str, str]:
    """(the ``pitch:DEG:``, ``roll:DEG:``, ``cap:DEG:`` and ``equator:DEG:`` prefixes of a
    spec, the spec they wrap): ('', spec) for a spec without them."""
    prefix, inner = "", str(spec)
    while True:
        for head in ("pitch", "roll", "cap", "equator"):
            wrapped = _split_wrapper(inner, head)
            if wrapped:
                prefix, inner = f"{prefix}{head}:{wrapped[0]}:", wrapped[1]
                break
        else:
            return prefix, inner


def split_shield(spec: str) -> tuple[str, str] | None:
    """(CHI text, AGENT spec) of a ``shield:CHI:AGENT`` spec; None for any other spec."""
    return _split_wrapper(spec, "shield")


def describe(spec: str) -> PolicySpec:
    """The family of a spec; raises ``ValueError`` for a spec that names no policy."""
    s = str(spec)
    head, _, rest = s.partition(":")
    if head in DIRECT:
        parts = rest.split(":") if rest else []
        if not parts or len(parts) > 2:
            raise ValueError(f"policy {spec!r}: write {head}:CHI or {head}:CHI:physical")
        chi = check_range(f"{head} chi", _number(parts[0], spec), 0.0, 90.0, low_open=True,
                          high_open=True)
        test = parts[1] if len(parts) > 1 else "literal"
        if test not in ("literal", "physical"):
            raise ValueError(f"policy {spec!r}: the switch test is 'literal' or 'physical'")
        family = DIRECT[head][0] + ("" if test == "literal" else " (physical)")
        return PolicySpec(s, family, chi, f"{DIRECT[head][0]}, chi {chi:g}" +
                          ("" if test == "literal" else ", physical"))
    if head == "strategy3":
        from baselines.optimal import OPTIMAL_DEORBIT_WEIGHT

        w = _number(rest, spec) if rest else OPTIMAL_DEORBIT_WEIGHT
        return PolicySpec(s, "strategy 3", w, f"strategy 3, w_E {w:g}")
    if s == "rigid":
        return PolicySpec(s, "rigid tether", None, "rigid tether")
    if head in ("tilt", "planner"):
        return _describe_switched_law(head, rest, s, spec)
    if head == "oracle":
        return _describe_oracle(rest, s, spec)
    if head in ("cap", "equator", "roll", "pitch"):
        return {"cap": _describe_cap, "equator": _describe_equator,
                "roll": _describe_roll, "pitch": _describe_pitch}[head](s, spec)
    if head == "shield":
        chi_text, agent = split_shield(s)
        if not agent:
            raise ValueError(f"policy {spec!r}: write shield:CHI:AGENT (a training run "
                             "folder)")
        chi = check_range("shield chi", _number(chi_text, spec), 0.0, 90.0, low_open=True,
                          high_open=True)
        if split_shield(agent) or agent.partition(":")[0] in LAWS:
            raise ValueError(f"policy {spec!r}: the shield wraps a trained agent (a run "
                             f"folder), not {agent!r}")
        inner, training_chi, cap_label = _describe_run(agent, spec)
        if isinstance(training_chi, tuple) and not \
                training_chi[0] <= chi <= training_chi[1]:
            raise ValueError(f"policy {spec!r}: the agent was trained behind switch limits "
                             f"{training_chi[0]:g}-{training_chi[1]:g} deg; valid: a shield "
                             "chi in that range")
        return PolicySpec(s, f"{inner.family} (shield)", inner.parameter,
                          f"{inner.label}, shield chi {chi:g}{cap_label}")
    inner, training_chi, cap_label = _describe_run(s, spec)
    if isinstance(training_chi, tuple):
        raise ValueError(f"policy {spec!r}: the agent was trained behind switch limits "
                         f"{training_chi[0]:g}-{training_chi[1]:g} deg; name the one to "
                         "fly behind: shield:CHI:" + s)
    if training_chi:
        return PolicySpec(s, f"{inner.family} (shield)", inner.parameter,
                          f"{inner.label}, shield chi {training_chi:g}{cap_label}")
    return inner


def _describe_switched_law(head: str, rest: str, s: str, spec: str) -> PolicySpec:
    """A ``tilt[:DEG]`` or ``planner[:DEG]`` spec: a law flown behind the energy switch at
    chi 45 with its cap at 45."""
    if head == "tilt":
        from baselines.tilt import (
            DRAG_OPTIMAL_TILT_DEG,
            SWITCH_CHI_DEG,
            SWITCH_ENERGY_CAP_DEG,
            TiltHold,
        )

        law = TiltHold(_number(rest, spec) if rest else DRAG_OPTIMAL_TILT_DEG)
        return PolicySpec(s, "tilt hold", law.tilt_deg,
                          f"{law.name} (chi {SWITCH_CHI_DEG:g}, cap {SWITCH_ENERGY_CAP_DEG:g})")
    if head == "planner":
        from baselines.optimal.planner import DEFAULT_ORBITS
        from baselines.tilt import SWITCH_CHI_DEG, SWITCH_ENERGY_CAP_DEG

        bound, target, orbits, field = _planner_angles(rest, spec)
        switch = f"(chi {SWITCH_CHI_DEG:g}, cap {SWITCH_ENERGY_CAP_DEG:g})"
        if target is None:
            return PolicySpec(s, "periodic planner", bound,
                              f"periodic planner, bound {bound:g} {switch}")
        family = ["end energy"]
        label = "planner"
        if orbits != DEFAULT_ORBITS:
            family.append(f"{orbits} orbits")
            label += f" over {orbits} orbits"
        if field != "dipole":
            family.append(f"{field} field")
            label += f" on the {field} field"
        return PolicySpec(s, f"planner ({', '.join(family)})", bound,
                          f"{label}, bound {bound:g}, end energy at a {target:g} deg roll "
                          f"{switch}")
    raise ValueError(f"policy {spec!r}: not a switched law")


def _optional_parts(rest: str, spec: str, forms: str, most: int = 2) -> list[str]:
    """The ':'-separated parts after a spec's head, at most ``most`` of them (``forms``
    names the valid spellings in the error)."""
    parts = rest.split(":") if rest else []
    if len(parts) > most:
        raise ValueError(f"policy {spec!r}: write {forms}")
    return parts


def _planner_angles(rest: str, spec: str) -> tuple[float, float | None, int, str]:
    """(bound, energy target or None [deg], orbits, field) of a
    ``planner[:DEG[:TARGET[:ORBITS[:FIELD]]]]`` spec."""
    from baselines.optimal.planner import DEFAULT_BOUND_DEG, DEFAULT_ORBITS, PLAN_FIELDS

    parts = _optional_parts(rest, spec, "planner, planner:DEG, planner:DEG:TARGET, "
                            "planner:DEG:TARGET:ORBITS or planner:DEG:TARGET:ORBITS:FIELD",
                            most=4)
    bound = check_range("planner bound", _number(parts[0], spec), 0.0, 80.0,
                        low_open=True) if parts else DEFAULT_BOUND_DEG
    target = check_range("planner energy target", _number(parts[1], spec), 0.0, 80.0,
                         low_open=True) if len(parts) > 1 else None
    orbits = DEFAULT_ORBITS
    if len(parts) > 2:
        if not parts[2].isdigit() or int(parts[2]) < 2:
            raise ValueError(f"policy {spec!r}: planner orbits = {parts[2]!r}; valid: an "
                             "integer >= 2")
        orbits = int(parts[2])
    field = "dipole"
    if len(parts) > 3:
        if parts[3] not in PLAN_FIELDS:
            raise ValueError(f"policy {spec!r}: planner field = {parts[3]!r}; valid: "
                             f"{', '.join(PLAN_FIELDS)}")
        field = parts[3]
    return bound, target, orbits, field


def _oracle_angles(rest: str, spec: str) -> tuple[float, float]:
    """(peak, target) [deg] of an ``oracle[:PEAK[:TARGET]]`` spec."""
    from baselines.lookahead import DEFAULT_PEAK_DEG, DEFAULT_TARGET_DEG

    parts = _optional_parts(rest, spec, "oracle, oracle:PEAK or oracle:PEAK:TARGET")
    peak = check_range("oracle peak", _number(parts[0], spec), 0.0, 90.0, low_open=True,
                       high_open=True) if parts else DEFAULT_PEAK_DEG
    target = check_range("oracle target", _number(parts[1], spec), 0.0, peak,
                         low_open=True) if len(parts) > 1 else min(DEFAULT_TARGET_DEG, peak)
    return peak, target


def _describe_oracle(rest: str, s: str, spec: str) -> PolicySpec:
    peak, target = _oracle_angles(rest, spec)
    return PolicySpec(s, "look-ahead oracle", peak,
                      f"look-ahead oracle, peak {peak:g}, target {target:g}")


def _describe_cap(s: str, spec: str) -> PolicySpec:
    """A ``cap:DEG:SHIELDED`` spec: the shielded agent's or direct strategy's, capped."""
    deg_text, inner_spec = split_cap(s)
    deg = check_range("energy cap", _number(deg_text, spec), 0.0, 89.0)
    inner = describe(inner_spec) if inner_spec and not split_cap(inner_spec) else None
    direct = inner is not None and inner_spec.partition(":")[0] in DIRECT
    switched_law = inner is not None and inner_spec.partition(":")[0] in ("tilt", "planner")
    if direct and not inner.family.endswith("(physical)") and \
            inner_spec.startswith("strategy1"):
        raise ValueError(f"policy {spec!r}: the capped switch takes the physical test; "
                         f"write cap:{deg_text}:{inner_spec}:physical")
    if inner is None or not (direct or switched_law or inner.family.endswith("(shield)")):
        raise ValueError(f"policy {spec!r}: the energy cap is the switch's; write "
                         "cap:DEG:shield:CHI:AGENT, cap:DEG:AGENT for an agent trained "
                         "behind a switch, cap:DEG:strategy2:CHI, cap:DEG:tilt or "
                         "cap:DEG:planner:...")
    label = inner.label.split(", energy cap ")[0]
    if switched_law:  # its own switch's cap is replaced, so the label drops it
        from baselines.tilt import SWITCH_CHI_DEG

        label = label.rsplit(" (chi ", 1)[0] + f" (chi {SWITCH_CHI_DEG:g})"
    if not deg:
        return PolicySpec(s, inner.family, inner.parameter, label)
    return PolicySpec(s, f"{inner.family} (energy cap {deg:g})", inner.parameter,
                      f"{label}, energy cap {deg:g}")


def _describe_equator(s: str, spec: str) -> PolicySpec:
    """An ``equator:DEG:SHIELDED`` spec: the shielded agent's high-authority cap set to DEG
    near the equator at flight."""
    deg_text, inner_spec = split_equator(s)
    deg = check_range("equator cap", _number(deg_text, spec), 0.0, 89.0, low_open=True)
    head = inner_spec.partition(":")[0] if inner_spec else ""
    inner = describe(inner_spec) if head not in ("", "cap", "equator", *LAWS) else None
    if inner is None or not inner.family.endswith("(shield)") or \
            "(high authority" not in inner.label:
        raise ValueError(f"policy {spec!r}: the equator cap sets the level of an agent's "
                         "high-authority cap (switch_energy_cap_high_authority in training) "
                         "near the equator; write equator:DEG:shield:CHI:AGENT for such an "
                         "agent")
    label = inner.label.split(" near the equator")[0].rsplit("; ", 1)[0] \
        if " near the equator" in inner.label else inner.label[:-1]
    return PolicySpec(s, f"{inner.family} (equator cap {deg:g})", inner.parameter,
                      f"{label}; {deg:g} near the equator at flight)")


def _describe_roll(s: str, spec: str) -> PolicySpec:
    """A ``roll:DEG:SHIELDED`` spec: the shielded agent's or strategy 2's switch split by
    angle, the roll's limit DEG."""
    deg_text, inner_spec = split_roll(s)
    deg = check_range("roll limit", _number(deg_text, spec), 0.0, 90.0, low_open=True,
                      high_open=True)
    head = inner_spec.partition(":")[0] if inner_spec else ""
    inner = describe(inner_spec) if head not in ("", "roll", *LAWS) or \
        head == "strategy2" else None
    if inner is None or not (head == "strategy2" or "(shield)" in inner.family):
        raise ValueError(f"policy {spec!r}: the roll limit splits a switch; write "
                         "roll:DEG:strategy2:CHI or roll:DEG:SHIELDED (shield:CHI:AGENT, "
                         "or it behind cap: or equator:)")
    return PolicySpec(s, f"{inner.family} (roll limit {deg:g})", inner.parameter,
                      f"{inner.label}, roll limit {deg:g}")


def _describe_pitch(s: str, spec: str) -> PolicySpec:
    """A ``pitch:DEG:SHIELDED`` spec: the shielded agent's or strategy 2's switch with a cap
    on the pitch's own energy."""
    deg_text, inner_spec = split_pitch(s)
    deg = check_range("pitch cap", _number(deg_text, spec), 0.0, 89.0, low_open=True)
    head = inner_spec.partition(":")[0] if inner_spec else ""
    inner = describe(inner_spec) if head not in ("", "pitch", "roll", "equator", *LAWS) or \
        head == "strategy2" else None
    core = unwrap(inner_spec)[1] if inner else ""
    if inner is None or "(high authority" in inner.label or not (
            core.startswith("strategy2:") or "(shield)" in inner.family) or \
            inner.family.endswith("(physical)"):
        raise ValueError(f"policy {spec!r}: the pitch cap is a switch's; write "
                         "pitch:DEG:strategy2:CHI, pitch:DEG:shield:CHI:AGENT or either behind "
                         "cap:DEG: (a plain cap, not an agent's high-authority one)")
    return PolicySpec(s, f"{inner.family} (pitch cap {deg:g})", inner.parameter,
                      f"{inner.label}, pitch cap {deg:g}")


def _describe_run(s: str, spec: str) -> tuple[PolicySpec, float | tuple, str]:
    """A trained agent's spec, the switch chi it was trained behind (0: none; a (low, high)
    range for a run that observes it), and ', energy cap DEG' if its switch was capped
    (else '')."""
    path = Path(s[:-5] if s.endswith("@best") else s)
    run_dir = path if path.is_dir() else path.parent
    config_path = run_dir / "config.json"
    if not config_path.exists():
        raise ValueError(f"policy {spec!r}: not strategy1:CHI, strategy2:CHI, strategy3, "
                         "rigid, tilt, or a training run folder (with config.json) / model .zip")
    config = json.loads(config_path.read_text())
    kwargs = config["hyperparams"].get("env_kwargs") or {}
    reward = kwargs.get("reward") or (config["hyperparams"].get("reward") or {}).get("kind",
                                                                                     "paper")
    limit = kwargs.get("hinge_limit_deg") or \
        (config["hyperparams"].get("reward") or {}).get("limit_deg")
    family = f"{config['algo'].upper()} {reward}"
    if config.get("env_id") == "EDTDeorbit-v1":  # the generalist: not one of the v0 family
        family = f"generalist {config['algo'].upper()} {reward}"
    parameter = float(limit if limit is not None else 45.0) if reward == "hinge" else None
    label = f"{family}" + (f" {parameter:g}" if parameter is not None else "") + \
        f" ({run_dir.name}{'@best' if s.endswith('@best') else ''})"
    chi = kwargs.get("switch_chi_deg", 0.0)
    cap = kwargs.get("switch_energy_cap_deg", 0.0)
    cap_label = f", energy cap {cap:g}" if cap else ""
    if cap and kwargs.get("switch_energy_cap_high_authority", False):
        low = kwargs.get("switch_energy_cap_low_authority_deg", 0.0)
        equator = kwargs.get("switch_energy_cap_low_inclination_deg", 0.0)
        notes = ["high authority"] + ([f"{low:g} below"] if low else []) + \
            ([f"{equator:g} near the equator"] if equator else [])
        cap_label += f" ({'; '.join(notes)})"
    if isinstance(chi, list | tuple):
        return PolicySpec(s, family, parameter, label), (float(chi[0]), float(chi[1])), \
            cap_label
    return PolicySpec(s, family, parameter, label), float(chi), cap_label


def trained_switch_chi(run: str) -> float | tuple:
    """The switch limit a run folder's agent was trained behind: a number (0: none) or,
    for one trained over limits drawn per episode, their (low, high) range."""
    return _describe_run(str(run), str(run))[1]


def _number(text, spec):
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"policy {spec!r}: {text!r} is not a number") from None


def build(spec: str, max_current: float = 0.1):
    """The policy object of a spec (in the process that runs it), for systems whose I_max
    is max_current [A] (the direct strategies' I_0 and the reference's current)."""
    s = str(spec)
    head, _, rest = s.partition(":")
    desc = describe(s)
    if head in DIRECT:
        from baselines.direct import DirectStrategy

        test = rest.split(":")[1] if ":" in rest else "literal"
        return DirectStrategy(DIRECT[head][1], max_current, desc.parameter, test, max_current)
    if head == "strategy3":
        from baselines.optimal import OptimalStrategy

        return OptimalStrategy(deorbit_weight=desc.parameter, max_current=max_current)
    if s == "rigid":
        from baselines.reference import RigidTetherReference

        return RigidTetherReference(max_current)
    if head == "tilt":
        from agents.shield import SwitchShield
        from baselines.tilt import SWITCH_CHI_DEG, SWITCH_ENERGY_CAP_DEG, TiltHold

        return SwitchShield(TiltHold(desc.parameter), SWITCH_CHI_DEG, desc.label,
                            SWITCH_ENERGY_CAP_DEG)
    if head == "oracle":
        from baselines.lookahead import LookaheadOracle

        return LookaheadOracle(*_oracle_angles(rest, s))
    if head == "planner":
        from agents.shield import SwitchShield
        from baselines.optimal.planner import PeriodicPlanner
        from baselines.tilt import SWITCH_CHI_DEG, SWITCH_ENERGY_CAP_DEG

        bound, target, orbits, field = _planner_angles(rest, s)
        return SwitchShield(PeriodicPlanner(bound, energy_target_deg=target, orbits=orbits,
                                            field=field),
                            SWITCH_CHI_DEG, desc.label, SWITCH_ENERGY_CAP_DEG)
    if head in ("cap", "pitch", "equator", "roll"):
        return _build_wrapped(head, s, desc, max_current)
    if head == "shield":
        from agents.shield import SwitchShield

        chi_text, run = split_shield(s)
        agent = _load_agent(run, desc.label)
        return SwitchShield(agent, float(chi_text), desc.label,
                            agent.training_energy_cap_deg, agent.training_cap_high_authority,
                            agent.training_low_authority_cap_deg,
                            agent.training_low_inclination_cap_deg)
    agent = _load_agent(s, desc.label)
    if agent.training_switch_chi_deg > 0.0:
        from agents.shield import SwitchShield

        return SwitchShield(agent, agent.training_switch_chi_deg, desc.label,
                            agent.training_energy_cap_deg, agent.training_cap_high_authority,
                            agent.training_low_authority_cap_deg,
                            agent.training_low_inclination_cap_deg)
    return agent


def _build_wrapped(head: str, s: str, desc: PolicySpec, max_current: float):
    """The shield of a ``cap:``, ``pitch:``, ``equator:`` or ``roll:`` spec."""
    from agents.shield import SwitchShield
    from baselines.direct import FullCandidate

    number, inner_spec = _split_wrapper(s, head)
    inner_head = inner_spec.partition(":")[0]
    if head == "cap" and inner_head in DIRECT:
        frame = "current" if inner_head == "strategy1" else "emf"
        return SwitchShield(FullCandidate(frame), desc.parameter, desc.label, float(number))
    if head in ("pitch", "roll") and inner_head == "strategy2":
        return SwitchShield(FullCandidate("emf"), desc.parameter, desc.label,
                            roll_chi_deg=float(number) if head == "roll" else 0.0,
                            pitch_cap_deg=float(number) if head == "pitch" else 0.0)
    inner = build(inner_spec, max_current)
    if head == "cap":
        return SwitchShield(inner.agent, inner.chi_deg, desc.label, float(number))
    if head == "pitch":
        return SwitchShield(inner.agent, inner.chi_deg, desc.label, inner.energy_cap_deg,
                            pitch_cap_deg=float(number))
    if head == "equator":
        return SwitchShield(inner.agent, inner.chi_deg, desc.label, inner.energy_cap_deg,
                            True, inner.low_authority_cap_deg, float(number))
    return SwitchShield(inner.agent, inner.chi_deg, desc.label, inner.energy_cap_deg,
                        inner.cap_high_authority, inner.low_authority_cap_deg,
                        inner.low_inclination_cap_deg, float(number))


def _load_agent(s: str, label: str):
    """The trained agent of a run-folder spec, without any switch."""
    from agents.policy import TrainedAgent

    best = s.endswith("@best")
    return TrainedAgent.load(Path(s[:-5] if best else s), best=best, name=label)
