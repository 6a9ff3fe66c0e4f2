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
