#!/usr/bin/env python
"""Reproduce the paper's Tables 3 and 4: strategies 1 and 2 over the libration limit chi.

Runs every case as one batch spread over the cores (numba threads), with a progress
bar; prints our deorbit times (osculating and revolution-mean definitions), stability
verdicts, maximum libration and on-time beside the paper's; writes the numbers as JSON
and a figure of deorbit time against chi.

    python scripts/reproduce_paper.py                 # the paper's literal switch test
    python scripts/reproduce_paper.py --switch-test physical
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

from baselines.direct import DirectStrategy
from edt_gym import Environment, InitialOrbit, Settings, Simulator

# The paper's Tables 3 and 4 (days, osculating a down to R_E + 450 km); None = unstable.
PAPER = {
    44.0: {"constant": {12: 144.91, 15: 135.87, 18: 128.24, 21: None, 25: None},
           "signed": {12: 144.68, 15: 135.90, 18: 127.03, 21: 120.96, 25: 116.65, 30: None}},
    65.0: {"constant": {12: 230.86, 15: None, 18: None, 21: None},
           "signed": {12: 174.24, 15: 158.29, 18: 150.61, 21: 153.68}},
}
STRATEGY_NAME = {"constant": "strategy 1", "signed": "strategy 2"}


def cases():
    out = []
    for inc, table in PAPER.items():
        for kind, row in table.items():
            for chi, days in row.items():
                out.append({"inclination_deg": inc, "kind": kind, "chi_deg": float(chi),
                            "paper_days": days})
    return out


def run(switch_test="literal", max_days=365.0, progress=True, environment=None,
        settings=None, selection=None):
    """Run the cases (all, or those for which selection(case) is true); returns rows."""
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


def _fmt(x, spec=".2f"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x, spec)


def table(rows) -> str:
    head = ("| inc | strategy | chi | paper days | ours (osc.) | error | ours (mean a) | "
            "tumbled (day) | max theta | max phi | on-time |")
    lines = [head, "|" + "---|" * 11]
    for r in rows:
        tumble = f"yes ({r['days_tumble']:.2f})" if r["tumbled"] else "no"
        err = "-" if r["error_percent"] is None else f"{r['error_percent']:+.1f} %"
        paper = "unstable" if r["paper_days"] is None else f"{r['paper_days']:.2f}"
        lines.append(
            f"| {r['inclination_deg']:.0f} | {STRATEGY_NAME[r['kind']]} | {r['chi_deg']:.0f} | "
            f"{paper} | {_fmt(r['days_goal_osculating'] if not r['tumbled'] else None)} | "
            f"{err} | {_fmt(r['days_goal_mean'] if not r['tumbled'] else None)} | {tumble} | "
            f"{r['max_abs_theta_deg']:.1f} | {r['max_abs_phi_deg']:.1f} | "
            f"{100 * r['on_fraction']:.0f} % |")
    return "\n".join(lines)


def figure(rows, path: Path):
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
            ax.plot(chi, ours, "o-", color=colour, label=f"{STRATEGY_NAME[kind]} (ours)")
            ax.plot(chi, paper, "s--", color=colour, mfc="none",
                    label=f"{STRATEGY_NAME[kind]} (paper)")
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--switch-test", choices=("literal", "physical"), default="literal")
    ap.add_argument("--max-days", type=float, default=365.0,
                    help="simulated days at most (the field model's span bounds it)")
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    rows, wall, _ = run(args.switch_test, args.max_days, not args.no_progress)
    print(table(rows))
    verdicts = sum(r["verdict_matches"] for r in rows)
    errors = [abs(r["error_percent"]) for r in rows if r["error_percent"] is not None]
    print(f"\nstability verdicts matching the paper: {verdicts}/{len(rows)}; "
          f"deorbit times within 3 %: {sum(e <= 3 for e in errors)}/{len(errors)} "
          f"(max {max(errors) if errors else float('nan'):.2f} %); wall time {wall:.1f} s")
    args.out.mkdir(parents=True, exist_ok=True)
    stem = f"reproduction_{args.switch_test}"
    with open(args.out / f"{stem}.json", "w") as f:
        json.dump({"switch_test": args.switch_test, "wall_seconds": wall, "rows": rows}, f,
                  indent=1)
    figure(rows, args.out / f"{stem}.png")
    print(f"wrote {args.out / (stem + '.json')} and {args.out / (stem + '.png')}")


if __name__ == "__main__":
    main()
