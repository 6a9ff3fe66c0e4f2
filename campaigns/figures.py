"""The campaign's figures, one panel per case: the ECDF of deorbit days per policy; deorbit
time against peak libration with each family drawn as a front and the rigid-tether
reference marked; the tumble probability with its Wilson interval; the distribution of the
paired ratios against the reference."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np


def _axes(n_cases, width=6.0, height=4.2):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, n_cases, figsize=(width * n_cases, height), squeeze=False)
    return plt, fig, axes[0]


def _legend(ax):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=6)


def _save(plt, fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def _by_case(rows):
    cases = list(dict.fromkeys(r["case"] for r in rows))
    return cases, {c: [r for r in rows if r["case"] == c and r["status"] == "ok"]
                   for c in cases}


def ecdf_figure(rows, policies, path, starts):
    """The ECDF of deorbit days per policy, one panel per case."""
    cases, sel = _by_case(rows)
    plt, fig, axes = _axes(len(cases))
    for ax, case in zip(axes, cases):
        for k, p in enumerate(policies):
            mine = [r for r in sel[case] if r["policy"] == p]
            if not mine:
                continue
            days = np.sort([r["days_goal_osculating"] for r in mine
                            if r["days_goal_osculating"] == r["days_goal_osculating"]])
            if days.size:
                y = np.arange(1, days.size + 1) / len(mine)
                ax.step(np.concatenate(([days[0]], days)), np.concatenate(([0.0], y)),
                        where="post", color=f"C{k % 10}", label=mine[0]["label"])
        ax.set_xlabel("deorbit time (osculating a at 450 km) [days]")
        ax.set_ylabel("fraction of starts deorbited")
        ax.set_title(f"{case}: ECDF over K = {starts} starts (tumbles never reach 1)")
        ax.grid(alpha=0.3)
        _legend(ax)
    return _save(plt, fig, path)


def front_figure(result, path):
    """Median deorbit days against the 95th percentile of peak libration: each family a
    front over its parameter (through the median point of a parameter's seeds), the
    rigid-tether reference a star."""
    summary = result.summary
    cases = list(summary)
    plt, fig, axes = _axes(len(cases), 6.5, 4.8)
    for ax, case in zip(axes, cases):
        families = {}
        for s in summary[case].values():
            families.setdefault(s["family"], []).append(s)
        for k, (family, members) in enumerate(families.items()):
            pts = [(s["parameter"] if s["parameter"] is not None else 0.0,
                    s["days_osculating_median"], s["peak_libration_p95"],
                    s["tumble_probability"] or 0.0) for s in members
                   if s["days_osculating_median"] is not None]
            if not pts:
                continue
            pts.sort()
            color = f"C{k % 10}"
            if family == "rigid tether":
                ax.plot([p[2] for p in pts], [p[1] for p in pts], "*", ms=14, color="k",
                        label="rigid tether (no libration)")
                continue
            # Several seeds of one parameter: the front runs through their medians.
            params = list(dict.fromkeys(p[0] for p in pts))
            x = [float(np.median([p[2] for p in pts if p[0] == q])) for q in params]
            y = [float(np.median([p[1] for p in pts if p[0] == q])) for q in params]
            ax.plot(x, y, "-", color=color, lw=1, alpha=0.7)
            for p in pts:
                ax.plot(p[2], p[1], "o", color=color, mfc=color if p[3] == 0 else "none")
                if p[0]:
                    ax.annotate(f"{p[0]:g}", (p[2], p[1]), fontsize=6,
                                xytext=(3, 3), textcoords="offset points")
            ax.plot([], [], "o-", color=color, label=family)
        ax.set_xlabel("95th percentile of peak |theta|, |phi| [deg]")
        ax.set_ylabel("median deorbit time [days]")
        ax.set_title(f"{case}: speed against libration (hollow: some tumbles;\n"
                     "labels: chi, w_E or hinge limit)", fontsize=9)
        ax.grid(alpha=0.3)
        _legend(ax)
    return _save(plt, fig, path)


def tumble_figure(result, path):
    """The tumble probability of each policy with its Wilson 95 % interval."""
    summary = result.summary
    cases = list(summary)
    plt, fig, axes = _axes(len(cases), 6.5, 0.9 + 0.32 * max(len(v) for v in summary.values()))
    for ax, case in zip(axes, cases):
        items = list(summary[case].values())
        for j, s in enumerate(items):
            p = s["tumble_probability"]
            if p is None:
                continue
            lo, hi = s["tumble_probability_ci"]
            ax.errorbar([p], [j], xerr=[[p - lo], [hi - p]], fmt="o", color="C3", capsize=3)
        ax.set_yticks(range(len(items)))
        ax.set_yticklabels([s["label"] for s in items], fontsize=7)
        ax.set_xlim(-0.02, 1.02)
        ax.set_xlabel("tumble probability (Wilson 95 % interval)")
        ax.set_title(case)
        ax.grid(alpha=0.3)
    return _save(plt, fig, path)


def ratio_figure(result, path):
    """The paired ratios of deorbit days to the reference's, per policy (None without a
    reference)."""
    ref = result.spec.reference
    if ref is None:
        return None
    cases, sel = _by_case(result.rows)
    plt, fig, axes = _axes(len(cases), 6.5, 4.5)
    for ax, case in zip(axes, cases):
        base = {r["start"]: r["days_goal_osculating"] for r in sel[case] if r["policy"] == ref}
        data, labels = [], []
        for p in result.spec.policies:
            if p == ref:
                continue
            ratios = [r["days_goal_osculating"] / base[r["start"]] for r in sel[case]
                      if r["policy"] == p and r["start"] in base
                      and not math.isnan(r["days_goal_osculating"])
                      and not math.isnan(base[r["start"]])]
            if ratios:
                data.append(ratios)
                labels.append(next(r["label"] for r in sel[case] if r["policy"] == p))
        if data:
            ax.boxplot(data, vert=False)
            ax.set_yticks(range(1, len(labels) + 1))
            ax.set_yticklabels(labels, fontsize=7)
        ax.axvline(1.0, color="k", lw=0.8, ls=":")
        ax.set_xlabel("paired ratio of deorbit days to the reference (same start)")
        ax.set_title(f"{case}: against {ref}", fontsize=9)
        ax.grid(alpha=0.3)
    return _save(plt, fig, path)


def profile_figure(across_seeds: dict, path):
    """Performance profiles (rliable's): per configuration, the fraction of all its seeds'
    paired runs whose deorbit ratio against the case's reference is at most tau."""
    plt, fig, axes = _axes(1, 6.5, 4.2)
    ax = axes[0]
    for name, s in across_seeds["statistics"].items():
        if any(v is not None for v in s["profile_fraction"]):
            ax.plot(s["profile_tau"], s["profile_fraction"], label=f"{name} ({s['seeds']} seeds)")
    ax.axvline(1.0, color="k", lw=0.8, ls=":")
    refs = ", ".join(f"{c}: {p}" for c, p in across_seeds["references"].items())
    ax.set_xlabel("tau: paired ratio of deorbit days to the reference")
    ax.set_ylabel("fraction of runs with ratio <= tau")
    ax.set_title(f"performance profile against {refs}", fontsize=8)
    ax.grid(alpha=0.3)
    _legend(ax)
    return _save(plt, fig, path)


def campaign_figures(result, out_dir) -> list[Path]:
    """Every figure of a campaign into out_dir; returns their paths."""
    out_dir = Path(out_dir)
    paths = [ecdf_figure(result.rows, result.spec.policies, out_dir / "ecdf_days.png",
                         result.spec.starts),
             front_figure(result, out_dir / "front.png"),
             tumble_figure(result, out_dir / "tumble_probability.png"),
             ratio_figure(result, out_dir / "paired_ratios.png")]
    return [p for p in paths if p is not None]
