"""Choosing a generalist's shipped seed on the validation designs, never on the held-out
ones.

The sweep's own rule (``agents.sweep.SELECTION_RULE``) ranks seeds by a training
evaluation of 8 short episodes; over generalist5's and generalist6's two seeds it chose the
slower one on the paper's system and where the switch binds. This rule ranks them by full
deorbits of the validation designs (``campaigns.designs.validation_designs``), flown by
``edt-gym evaluate --designs --design-set validation`` from the same paired starts. It is
fixed here before the seeds it chooses among are flown on the held-out set.

The protocol: every seed of a configuration flies K = 8 paired starts (seed 0) of each of
the six validation designs, to 150 days::

    edt-gym evaluate RUN-seed0 RUN-seed1 RUN-seed2 --designs --design-set validation \
        -k 8 --max-days 150 --name NAME
    edt-gym select runs/NAME

From round 14 (``results/campaigns/validation_r14/PROTOCOL.md``) the cases also include the
paper's system at 44 and 65 deg (``edt-gym evaluate --paper-validation``, named "validation
paper 44 deg"), flown from seed 1's starts to 200 days, so that the rule sees the system
the specialists fly; a round's flights are ranked alone, never pooled with another round's
other cases.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from edt_gym.io import read_json

VALIDATION_RULE = (
    "validation designs: of a configuration's seeds, flown from the same paired starts of "
    "every validation design, the one with the fewest tumbles, then the least geometric "
    "mean over the designs of the median deorbit days (a start that tumbles or does not "
    "arrive within the campaign's max_days counts as max_days), then the lower seed; "
    "among configurations (a variant, or a variant behind the shield at a chi), the same "
    "order ranks their chosen seeds, and the first is the one flown on the held-out set")

_SEED = re.compile(r"^(?P<config>.+)-seed(?P<seed>\d+)$")


def _configuration(policy: str) -> tuple[str, int]:
    """('ppo-generalist7', 0) of a training run folder's spec .../ppo-generalist7-seed0;
    ('ppo-generalist7 shield 10', 0) of shield:10:.../ppo-generalist7-seed0;
    ('ppo-generalist9 shield per design', 0) of shield:CHI:.../ppo-generalist9-seed0 for an
    agent trained over a range of limits, flown behind each design's own; behind an energy
    cap (cap:30:...), the configuration's name ends 'energy cap 30', and with the cap
    set near the equator at flight (equator:60:...), 'equator cap 60'."""
    from campaigns.policies import split_cap, split_equator, split_shield

    cap = split_cap(policy)
    if cap:
        deg, inner = cap
        config, seed = _configuration(inner)
        return f"{config} energy cap {float(deg):g}", seed
    equator = split_equator(policy)
    if equator:
        deg, inner = equator
        config, seed = _configuration(inner)
        return f"{config} equator cap {float(deg):g}", seed
    shield = split_shield(policy)
    if shield:
        chi, agent = shield
        config, seed = _configuration(agent)
        if chi == "*" or _trained_over_limits(agent):
            return f"{config} shield per design", seed
        return f"{config} shield {float(chi):g}", seed
    path = Path(policy.split("@")[0])
    match = _SEED.match(path.name)
    if match:
        return match["config"], int(match["seed"])
    if (path / "config.json").exists():  # a shipped model's folder, named otherwise
        config = read_json(path / "config.json", "run configuration")
        return f"{config['algo']}-{config['variant']}", int(config["seed"])
    raise ValueError(f"policy {policy!r} is not a training run folder (ALGO-VARIANT-seedN, "
                     "or one with its config.json); the validation rule chooses among seeds")


def load_validation_runs(folders) -> tuple[list[dict], float]:
    """The runs of one or more campaign folders over the validation designs, and their
    max_days (which must agree)."""
    from campaigns.report import load_campaign

    rows, max_days = [], set()
    for folder in map(Path, folders):
        runs, spec = load_campaign(folder)
        names = [c.get("name") or "" for c in spec["cases"]]
        if not all(n.startswith("validation ") for n in names):
            raise ValueError(f"{folder}: cases {names} are not all validation designs; the "
                             "rule never chooses on held-out designs (fly them with "
                             "--designs --design-set validation)")
        max_days.add(float(spec["max_days"]))
        rows += runs
    if len(max_days) != 1:
        raise ValueError(f"the campaigns' max_days differ ({sorted(max_days)}): fly every "
                         "seed to the same horizon")
    return rows, max_days.pop()


def _per_design_pattern(policy: str) -> str:
    """shield:*:RUN for a shield spec of a run trained over a range of limits (behind a
    cap: cap:DEG:shield:*:RUN); else the spec."""
    parts = _split_shielded(policy)
    if parts and _trained_over_limits(parts[2]):
        return f"{parts[0]}shield:*:{parts[2]}"
    return policy


def _split_shielded(policy: str) -> tuple[str, str, str] | None:
    """(cap or equator prefix or '', CHI text, RUN) of a
    ``[cap:DEG:|equator:DEG:]shield:CHI:RUN`` spec."""
    from campaigns.policies import split_shield, unwrap

    prefix, inner = unwrap(policy)
    shield = split_shield(inner)
    return (prefix, *shield) if shield else None


def _gone_runs_per_design(rows, pattern) -> dict:
    """{spec: its per-design name} for agents whose run folder is not on this machine (the
    committed sources of earlier rounds): their config cannot say whether they were
    trained over a range of limits, and the runs do. An agent flown behind several limits
    with each (design, start) flown once was flown behind a limit per design; one flown
    behind several limits over the same starts (generalist7 behind 5, 10 and 20) was not."""
    groups: dict = {}
    for spec, name in pattern.items():
        parts = _split_shielded(spec)
        if name == spec and parts and not Path(parts[2].split("@")[0]).exists():
            groups.setdefault((parts[0], parts[2]), []).append(spec)
    out = {}
    for (prefix, run), specs in groups.items():
        flown = [(r["case"], r["start"]) for r in rows if r["policy"] in specs]
        if len(specs) > 1 and len(flown) == len(set(flown)):
            out.update({spec: f"{prefix}shield:*:{run}" for spec in specs})
    return out


def _trained_over_limits(agent: str) -> bool:
    """Whether a run's agent was trained over a range of switch limits (a run folder
    without its config.json, as in the rule's hand-made tests, was not)."""
    from campaigns.policies import trained_switch_chi

    run = Path(agent.split("@")[0])
    folder = run if run.suffix != ".zip" else run.parent
    return (folder / "config.json").exists() and isinstance(trained_switch_chi(str(run)),
                                                             tuple)


def _capped_days(row, max_days: float) -> float:
    days = row["days_goal_osculating"]
    arrived = days is not None and math.isfinite(days)
    return min(days, max_days) if arrived and not row["tumbled"] else max_days


def validation_scores(rows: list[dict], max_days: float) -> list[dict]:
    """Per policy: tumbles, runs, median days per design and their geometric mean, ranked
    by VALIDATION_RULE (best first). Every policy must have flown the same starts. The
    specs of an agent flown behind a limit chosen per design (``shield:CHI:RUN`` of a run
    trained over a range of limits, one chi per design) are one policy, named
    ``shield:*:RUN``."""
    import numpy as np

    failed = sorted({r["policy"] for r in rows if r["status"] != "ok"})
    if failed:
        raise ValueError(f"validation runs of {failed} failed; rerun them before choosing")
    # One read of each run's config.json per spec, not per row.
    pattern = {p: _per_design_pattern(p) for p in {r["policy"] for r in rows}}
    pattern.update(_gone_runs_per_design(rows, pattern))
    by_policy: dict = {}
    for r in rows:
        by_policy.setdefault(pattern[r["policy"]], []).append(r)
    pairs = {p: sorted((r["case"], r["start"]) for r in g) for p, g in by_policy.items()}
    doubled = [p for p, v in pairs.items() if "shield:*:" in p and
               len(set(v)) < len(v)]
    if doubled:
        raise ValueError(f"{doubled} flew some (design, start) pairs twice (behind two "
                         "limits on one design?); the rule takes one run per pair")
    if len({tuple(v) for v in pairs.values()}) > 1:
        raise ValueError("the policies did not fly the same (design, start) pairs; the rule "
                         "compares seeds on paired starts only")
    scores = []
    for policy, group in by_policy.items():
        config, seed = _configuration(policy)
        cases = sorted({r["case"] for r in group})
        medians = {c: float(np.median([_capped_days(r, max_days) for r in group
                                       if r["case"] == c])) for c in cases}
        scores.append({
            "policy": policy, "configuration": config, "seed": seed, "runs": len(group),
            "tumbles": sum(bool(r["tumbled"]) for r in group),
            "not_arrived": sum(not r["tumbled"] and _capped_days(r, math.inf) == math.inf
                               for r in group),
            "median_days": medians,
            "geometric_mean_days": float(np.exp(np.mean(np.log(list(medians.values())))))})
    scores.sort(key=lambda s: (s["tumbles"], s["geometric_mean_days"], s["seed"]))
    return scores


def select_on_validation(scores: list[dict]) -> dict:
    """{configuration: its best-ranked score} (scores as ``validation_scores`` ranks them)."""
    chosen: dict = {}
    for s in scores:
        chosen.setdefault(s["configuration"], s)
    return chosen


def scores_markdown(scores: list[dict], chosen: dict) -> str:
    """The ranking as a Markdown table, one row per seed."""
    designs = sorted(scores[0]["median_days"]) if scores else []
    head = ["configuration", "seed", "tumbles", "not arrived", "geometric mean [d]",
            *[f"{d} [d]" for d in designs], "chosen"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in scores:
        row = [s["configuration"], str(s["seed"]), f"{s['tumbles']} / {s['runs']}",
               str(s["not_arrived"]), f"{s['geometric_mean_days']:.1f}",
               *[f"{s['median_days'][d]:.1f}" for d in designs],
               "yes" if chosen[s["configuration"]] is s else ""]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


__all__ = ["VALIDATION_RULE", "load_validation_runs", "scores_markdown",
           "select_on_validation", "validation_scores"]
