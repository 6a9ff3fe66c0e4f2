"""The questions a merged report answers beyond its table (``edt-gym report`` options):
agents across their training seeds against a reference per case, dominance of the
analytic fronts, the 65 deg aim, and per held-out design the generalists against strategy
2 at its best stable chi and the rigid tether. Written as JSON and markdown."""

from __future__ import annotations

import fnmatch
import math

from campaigns.analysis import (
    across_seeds,
    aim_65,
    design_report,
    dominance,
    generalist_pattern,
    seed_groups,
)


def parse_references(items) -> dict:
    """{case: policy spec} from ``CASE=SPEC`` strings (clear errors on others)."""
    out = {}
    for item in items or ():
        case, sep, spec = str(item).partition("=")
        if not sep or not case.strip() or not spec.strip():
            raise ValueError(f"--seed-reference {item!r}: expected CASE=SPEC, for example "
                             "'44 deg=strategy2:25'")
        out[case.strip()] = spec.strip()
    return out


def answer(rows, summary, seed_references=None, generalists=None, aim_reference=None,
           aim_case="65 deg") -> dict:
    """The report's answers as a JSON-ready dict (only the questions asked)."""
    cases = set(summary)
    policies = {r["policy"] for r in rows}
    for case, spec in (seed_references or {}).items():
        if case not in cases:
            raise ValueError(f"seed reference case {case!r} is not among the report's "
                             f"cases {sorted(cases)}")
        if spec not in policies:
            raise ValueError(f"seed reference {spec!r} is not among the report's policies")
    if aim_reference and (aim_case not in cases or aim_reference not in policies):
        raise ValueError(f"the aim needs case {aim_case!r} and policy {aim_reference!r} "
                         "in the report")
    missing = [g for g in generalists or ()
               if not any(fnmatch.fnmatchcase(p, generalist_pattern(g)) for p in policies)]
    if missing:
        raise ValueError(f"generalists {missing} are not among the report's policies")

    out = {"dominance": dominance(summary)}
    groups = seed_groups(rows) if seed_references or aim_reference else {}
    if seed_references:
        out["across_seeds"] = {"references": dict(seed_references),
                               "configurations": groups,
                               "statistics": across_seeds(rows, groups, seed_references)}
    if aim_reference:
        agents = [p for group in groups.values() for p in group]
        out["aim_65"] = [aim_65(rows, a, aim_reference, aim_case) for a in agents]
    if generalists:
        designs = sorted(c for c in cases if c.startswith("design"))
        out["designs"] = design_report(rows, list(generalists), designs)
    return out


def _f(x, spec=".3f"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def _ci(pair, spec=".3f"):
    return "-" if pair is None or None in pair or any(v != v for v in pair) else \
        f"[{format(pair[0], spec)}, {format(pair[1], spec)}]"


def answers_markdown(answers: dict, labels: dict) -> str:
    """The answers as markdown sections."""
    lines = []
    seeds = answers.get("across_seeds")
    if seeds:
        refs = ", ".join(f"{c}: {labels.get(s, s)}" for c, s in seeds["references"].items())
        lines += [f"### Across training seeds (paired deorbit ratio against {refs})", "",
                  "| configuration | seeds | per-seed mean ratio (" +
                  ", ".join(seeds["references"]) + ") | IQM [95 % CI] | tumbles / runs |",
                  "|---|---|---|---|---|"]
        for name, s in seeds["statistics"].items():
            per = "; ".join(", ".join(_f(v) for v in row) for row in s["per_seed_mean_ratio"])
            lines.append(f"| {name} | {s['seeds']} | {per} | {_f(s['iqm_ratio'])} "
                         f"{_ci(s['iqm_ratio_ci'])} | {s['tumbles']} / {s['runs']} |")
        lines.append("")
    lines += ["### Dominance (median days, p95 peak libration)", ""]
    for case, d in answers["dominance"].items():
        for p in d["points"]:
            by = ", ".join(labels.get(q, q) for q in p["dominated_by"]) or "none"
            lines.append(f"- {case}, {p['label']} ({_f(p['days'], '.1f')} d, "
                         f"{_f(p['peak_p95'], '.1f')} deg): dominated by {by}")
        if d["points"]:
            lines.append(f"- {case}: every point dominated: {d['all_dominated']}")
    lines.append("")
    if answers.get("aim_65"):
        lines += ["### The 65 deg aim (>= 25 % sooner, lower peak in >= 90 % of starts)", "",
                  "| agent | pairs | mean ratio [95 % CI] | lower-peak share | tumbles | met |",
                  "|---|---|---|---|---|---|"]
        for a in answers["aim_65"]:
            lines.append(f"| {labels.get(a['agent'], a['agent'])} | {a['pairs']} | "
                         f"{_f(a['mean_ratio'])} {_ci(a['ratio_ci'])} | "
                         f"{_f(a['lower_peak_share'], '.2f')} | {a['tumbles']} | {a['met']} |")
        lines.append("")
    if answers.get("designs"):
        lines += ["### Held-out designs", "",
                  "| design | best stable chi | off-time | strategy 2 median d, p95 peak | "
                  "rigid median d | generalist | tumbles | median d | p95 peak | "
                  "ratio vs best chi [95 % CI] | ratio vs rigid |",
                  "|" + "---|" * 11]
        for d in answers["designs"]:
            off = d.get("off_fraction")
            for g in d["generalists"]:
                lines.append(
                    f"| {d['case']} | {_f(d.get('chi_deg'), 'g')}"
                    f"{'' if d.get('bracketed', True) else ' (the widest swept)'} | "
                    f"{_f(None if off is None else 100 * off, '.0f')} % | "
                    f"{_f(d.get('median_days'), '.1f')}, {_f(d.get('best_p95_peak'), '.1f')} | "
                    f"{_f(d.get('rigid_median_days'), '.1f')} | "
                    f"{labels.get(g['policy'], g['policy'])} | "
                    f"{g['tumbles']} / {g['runs']} | {_f(g['median_days'], '.1f')} | "
                    f"{_f(g['p95_peak'], '.1f')} | {_f(g.get('ratio_vs_best_chi'))} "
                    f"{_ci(g.get('ratio_vs_best_chi_ci'))} | {_f(g.get('ratio_vs_rigid'))} |")
        lines.append("")
    return "\n".join(lines)


def design_table_markdown(designs: list[dict], properties: dict, max_days: float) -> str:
    """One row per held-out design (the report's ``answers["designs"]``): its inclination,
    sub-satellite mass and control authority (properties {name: held-out design}), the
    rigid tether, strategy 2 at its best stable chi, the first generalist listed (the
    shipped one) with its paired ratio, and the others' tumbles and medians. A median
    that is not a number reads "tumbles" when most starts tumbled, else "> max_days"
    (most did not arrive within the campaign's days)."""
    def days(g):
        if g["median_days"] is None:
            return "tumbles" if 2 * g["tumbles"] > g["runs"] else f"> {max_days:g}"
        return _f(g["median_days"], ".1f")

    lines = ["| design | i [deg] | sub mass [kg] | C_u I_max | rigid: median d | "
             "strategy 2 best chi: chi, median d, p95 peak, off-time | first generalist: "
             "tumbles, median d, p95 peak, ratio to best chi [95 % CI] | others: tumbles, "
             "median d |", "|" + "---|" * 8]
    for d in designs:
        if d.get("best"):
            best = (f"{d['chi_deg']:.0f}, {_f(d['median_days'], '.1f')}, "
                    f"{_f(d.get('best_p95_peak'), '.1f')}, {100 * d['off_fraction']:.0f} %")
        elif d.get("untumbled"):
            best = (f"{len(d['untumbled'])} chi without a tumble, but most starts do not "
                    f"arrive within {max_days:g} days")
        else:
            best = "none stable"
        cells = []
        for g in d["generalists"]:
            if not g["runs"]:
                cells.append("not flown")
            elif not cells:
                ratio = "-" if g.get("ratio_vs_best_chi") is None else \
                    f"{_f(g['ratio_vs_best_chi'])} {_ci(g.get('ratio_vs_best_chi_ci'))}"
                cells.append(f"{g['tumbles']} / {g['runs']}, {days(g)}, "
                             f"{_f(g['p95_peak'], '.1f')}, {ratio}")
            else:
                cells.append(f"{g['tumbles']} / {g['runs']}, {days(g)}")
        p = properties.get(d["case"], {})
        lines.append(
            f"| {d['case'].removeprefix('design ')} | {_f(p.get('inclination_deg'), '.0f')} | "
            f"{_f(p.get('sub_mass'), '.1f')} | {_f(p.get('control_authority'), '.2f')} | "
            f"{_f(d.get('rigid_median_days'), '.1f')} | {best} | "
            f"{cells[0] if cells else '-'} | {'; '.join(cells[1:]) or '-'} |")
    return "\n".join(lines) + "\n"


__all__ = ["answer", "answers_markdown", "design_table_markdown", "parse_references"]
