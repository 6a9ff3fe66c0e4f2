"""The campaign's markdown table: per case and policy, the distribution of its runs."""

from __future__ import annotations


def _num(x, spec=".1f"):
    if x is None:
        return "inf"
    return format(x, spec)


def _ci(pair, spec=".2f"):
    lo, hi = pair
    if lo is None or hi is None or lo != lo or hi != hi:
        return "-"
    return f"[{format(lo, spec)}, {format(hi, spec)}]"


def markdown_table(summary: dict, starts: int, reference: str | None = None) -> str:
    """One table per case (K starts per policy, paired)."""
    lines = []
    for case, policies in summary.items():
        ref_label = policies[reference]["label"] if reference in policies else None
        lines.append(f"### {case}: K = {starts} paired starts per policy" +
                     (f"; ratios against {ref_label}" if ref_label else ""))
        lines.append("")
        lines.append("| policy | runs | tumble p [95 % CI] | days osc. a: median [5-95 %] | "
                     "days mean a: median | peak libration: median / p95 [deg] | J median | "
                     "on-time | paired ratio [95 % CI] | faster |")
        lines.append("|" + "---|" * 10)
        for s in policies.values():
            p = s.get("paired")
            ratio = f"{p['ratio']:.3f} {_ci(p['ratio_ci'], '.3f')}" if p and p["pairs"] \
                else "-"
            faster = f"{100 * p['faster_fraction']:.0f} % of {p['pairs']}" \
                if p and p["pairs"] else "-"
            tp = s["tumble_probability"]
            on = s["on_fraction_median"]
            lines.append(
                f"| {s['label']} | {s['runs']}" + (f" ({s['failed']} failed)" if s["failed"]
                                                   else "") +
                f" | {_num(tp, '.2f') if tp is not None else '-'} "
                f"{_ci(s['tumble_probability_ci'])} | {_num(s['days_osculating_median'])} "
                f"[{_num(s['days_osculating_p05'])}, {_num(s['days_osculating_p95'])}] | "
                f"{_num(s['days_mean_median'])} | {_num(s['peak_libration_median'])} / "
                f"{_num(s['peak_libration_p95'])} | {_num(s['J_median'], '.0f')} | "
                f"{_num(None if on is None else 100 * on, '.0f')} % | {ratio} | {faster} |")
        lines.append("")
    return "\n".join(lines)


def load_campaign(folder):
    """(rows, campaign description) of a campaign folder."""
    from pathlib import Path

    from campaigns.engine import read_runs
    from edt_gym.io import read_json

    folder = Path(folder)
    desc = folder / "campaign.json"
    spec = read_json(desc, "campaign description") if desc.exists() else \
        read_json(folder / "summary.json", "campaign summary")["campaign"]
    return read_runs(folder / "runs.parquet"), spec


def merge_campaigns(folders, out_dir, reference: str | None = None, name: str = "report",
                    figures: bool = True, seed_references: dict | None = None,
                    generalists=None, aim_reference: str | None = None):
    """One report over several campaigns of the same start distribution and seed (so the
    same starts: their rows pair): summary.json, the markdown table and the figures in
    out_dir, and the answers of ``campaigns.questions`` (dominance always; across seeds
    against seed_references {case: spec}; the 65 deg aim against aim_reference; the
    held-out designs for the generalists) in summary.json and answers.md. Returns the
    CampaignResult."""
    from campaigns.engine import CampaignResult, CampaignSpec
    from campaigns.policies import describe
    from campaigns.stats import summarize
    from edt_gym.io import prepare_output_dir, provenance, write_json

    rows, specs = [], []
    for folder in folders:
        r, spec = load_campaign(folder)
        rows += r
        specs.append(spec)
    # Families and labels as the current code names them (a run folder still present).
    names = {}
    for p in {r["policy"] for r in rows}:
        try:
            names[p] = describe(p)
        except (ValueError, OSError):
            pass
    for r in rows:
        if r["policy"] in names:
            d = names[r["policy"]]
            r.update(family=d.family, label=d.label, parameter=d.parameter)
    keys = {(s["distribution"], s["seed"]) for s in specs}
    if len(keys) != 1:
        raise ValueError(f"campaigns of different start distributions or seeds do not pair: "
                         f"{sorted(keys)}")
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    if reference is not None and reference not in policies:
        raise ValueError(f"reference = {reference!r} is not among the campaigns' policies")
    cases = list({c["name"]: c for s in specs for c in s["cases"]}.values())
    spec = CampaignSpec(policies, cases, max(s["starts"] for s in specs), specs[0]["distribution"],
                        specs[0]["seed"], reference, max(s["max_days"] for s in specs),
                        name=name)
    from campaigns.questions import answer, answers_markdown, design_table_markdown

    summary = summarize(rows, reference)
    answers = answer(rows, summary, seed_references, generalists, aim_reference)
    out_dir = prepare_output_dir(out_dir)
    result = CampaignResult(spec, rows, summary, out_dir, 0.0)
    write_json(out_dir / "summary.json",
               {"campaigns": [str(f) for f in folders], "merged": spec.as_dict(),
                "runs": len(rows), "failed": result.failed, "provenance": provenance(),
                "statistics": result.summary, "answers": answers})
    (out_dir / "table.md").write_text(markdown_table(result.summary, spec.starts, reference))
    labels = {r["policy"]: r["label"] for r in rows}
    (out_dir / "answers.md").write_text(answers_markdown(answers, labels))
    if answers.get("designs"):
        from campaigns.designs import heldout_designs

        properties = {d["name"]: d for d in heldout_designs()}
        (out_dir / "design_table.md").write_text(
            design_table_markdown(answers["designs"], properties, spec.max_days))
    if figures:
        from campaigns.figures import campaign_figures, profile_figure

        campaign_figures(result, out_dir)
        if "across_seeds" in answers:
            profile_figure(answers["across_seeds"], out_dir / "performance_profile.png")
    return result
