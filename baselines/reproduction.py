"""The reproduction of the paper's Tables 3 and 4: strategies 1 and 2 over the libration
limit chi, every case as one batch spread over the cores, beside the paper's numbers."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from baselines.direct import DirectStrategy
from baselines.paper import DIRECT_TABLES, STRATEGY_NAMES
from edt_gym import Environment, InitialOrbit, Settings, Simulator


def cases():
    """Every (inclination, strategy, chi) of Tables 3 and 4 with the paper's days."""
    out = []
    for inc, table in DIRECT_TABLES.items():
        for kind, row in table.items():
            for chi, days in row.items():
                out.append({"inclination_deg": inc, "kind": kind, "chi_deg": float(chi),
                            "paper_days": days})
    return out


def run(switch_test="literal", max_days=365.0, progress=True, environment=None,
        settings=None, selection=None):
    """Run the cases (all, or those for which selection(case) is true); returns (rows,
    wall seconds, DeorbitResult)."""
    chosen = [c for c in cases() if selection is None or selection(c)]
    orbits = [InitialOrbit(inclination_deg=c["inclination_deg"]) for c in chosen]
    controls = [DirectStrategy(c["kind"], 0.1, c["chi_deg"], switch_test) for c in chosen]
    sim = Simulator(orbit=orbits, environment=environment or Environment(),
                    settings=settings or Settings())
    start = time.perf_counter()
    result = sim.run_deorbit(controls, max_days=max_days, progress=progress)
    wall = time.perf_counter() - start
    rows = []
    for i, c in enumerate(chosen):
        s = result.summary(i)
        stable_paper = c["paper_days"] is not None
        row = dict(c, switch_test=switch_test, **s)
        row["paper_stable"] = stable_paper
        row["verdict_matches"] = (not s["tumbled"]) == stable_paper
        if stable_paper and not s["tumbled"]:
            row["error_percent"] = 100.0 * (s["days_goal_osculating"] / c["paper_days"] - 1.0)
        else:
            row["error_percent"] = None
        rows.append(row)
    return rows, wall, result


def fmt(x, spec=".2f"):
    """A number for a table; '-' for None or NaN."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x, spec)


def table(rows) -> str:
    """The markdown table of the rows, beside the paper's days."""
    head = ("| inc | strategy | chi | paper days | ours (osc.) | error | ours (mean a) | "
            "tumbled (day) | max theta | max phi | on-time |")
    lines = [head, "|" + "---|" * 11]
    for r in rows:
        tumble = f"yes ({r['days_tumble']:.2f})" if r["tumbled"] else "no"
        err = "-" if r["error_percent"] is None else f"{r['error_percent']:+.1f} %"
        paper = "unstable" if r["paper_days"] is None else f"{r['paper_days']:.2f}"
        lines.append(
            f"| {r['inclination_deg']:.0f} | {STRATEGY_NAMES[r['kind']]} | {r['chi_deg']:.0f} | "
            f"{paper} | {fmt(r['days_goal_osculating'] if not r['tumbled'] else None)} | "
            f"{err} | {fmt(r['days_goal_mean'] if not r['tumbled'] else None)} | {tumble} | "
            f"{r['max_abs_theta_deg']:.1f} | {r['max_abs_phi_deg']:.1f} | "
            f"{100 * r['on_fraction']:.0f} % |")
    return "\n".join(lines)


def figure(rows, path: Path):
    """Deorbit time against chi, ours beside the paper's, per inclination."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=False)
    for ax, inc in zip(axes, (44.0, 65.0)):
        for kind, colour in (("constant", "tab:blue"), ("signed", "tab:red")):
            sel = [r for r in rows if r["inclination_deg"] == inc and r["kind"] == kind]
            chi = [r["chi_deg"] for r in sel]
            ours = [r["days_goal_osculating"] if not r["tumbled"] else np.nan for r in sel]
            paper = [r["paper_days"] if r["paper_days"] is not None else np.nan for r in sel]
            ax.plot(chi, ours, "o-", color=colour, label=f"{STRATEGY_NAMES[kind]} (ours)")
            ax.plot(chi, paper, "s--", color=colour, mfc="none",
                    label=f"{STRATEGY_NAMES[kind]} (paper)")
            for r in sel:
                if r["tumbled"]:
                    ax.axvline(r["chi_deg"], color=colour, alpha=0.15, lw=6)
        ax.set_title(f"i = {inc:.0f} deg (shaded: ours tumbled)")
        ax.set_xlabel("libration limit chi [deg]")
        ax.set_ylabel("deorbit time, 500 -> 450 km [days]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
