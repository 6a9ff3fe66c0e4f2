#!/usr/bin/env python
"""The w_E trade-off of strategy 3: deorbit time against maximum libration for several
weights of the Lorentz-power term of f_F, full deorbits at one inclination.

How the default w_E was chosen: the largest of these weights whose deorbit stays stable
with a maximum libration below strategy 2's at chi = 18 deg (the paper's claim for
strategy 3), among those that deorbit within 10 % of the paper's 125.92 days at 44 deg.
Runs two deorbits at a time (two processes). Writes ``results/wE_tradeoff.json`` and
``results/fig_wE_tradeoff.png``.

    python scripts/wE_tradeoff.py                          # 44 deg, w_E 0.2 ... 1.0
    python scripts/wE_tradeoff.py --weights 0.3 0.4 --max-days 30
    python scripts/wE_tradeoff.py --solver legacy          # the first results' solver
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import os
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

REPO = Path(__file__).resolve().parents[1]

from baselines.optimal.reproduction import PAPER_S3, run_strategy3  # noqa: E402
from edt_gym.io import json_safe  # noqa: E402

WEIGHTS = (0.2, 0.25, 0.3, 0.4, 0.6, 1.0)


def _one(args):
    inc, w, nodes, max_days, solver = args
    r = run_strategy3(inc, w, nodes, max_days, 600.0, solver=solver)
    r.pop("history")
    r["deorbit_weight"] = w
    return r


def figure(rows, s2_rows, inc, path, solver="fast"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for r in rows:
        s = r["summary"]
        lib = max(s["max_abs_theta_deg"], s["max_abs_phi_deg"])
        days = s["days_goal_osculating"] if not s["tumbled"] else s["days_tumble"]
        marker = "x" if s["tumbled"] else "o"
        colour = "tab:gray" if s["tumbled"] else "tab:green"
        if days is None or not math.isfinite(days):
            days = s["days_simulated"]
            marker = "^"
        ax.plot(lib, days, marker, color=colour, ms=8)
        note = f" (tumbled on day {s['days_tumble']:.1f})" if s["tumbled"] else ""
        ax.annotate(f"w_E = {r['deorbit_weight']:g}{note}", (lib, days),
                    textcoords="offset points", xytext=(6, 4), fontsize=8)
    for r in s2_rows:
        if r["tumbled"]:
            continue
        lib = max(r["max_abs_theta_deg"], r["max_abs_phi_deg"])
        ax.plot(lib, r["days_goal_osculating"], "s", color="tab:red", mfc="none")
        ax.annotate(f"S2 chi {r['chi_deg']:.0f}", (lib, r["days_goal_osculating"]),
                    textcoords="offset points", xytext=(6, -10), fontsize=7, color="tab:red")
    ax.axhline(PAPER_S3[inc], color="tab:green", ls="--", lw=0.8,
               label=f"paper, strategy 3 ({PAPER_S3[inc]:.2f} days)")
    ax.set_xlabel("maximum |theta|, |phi| over the deorbit [deg]")
    ax.set_ylabel("deorbit time, osculating a 500 -> 450 km [days]")
    ax.set_title(f"strategy 3, i = {inc:.0f} deg: the w_E trade-off (N = 50, warm start,\n"
                 f"{solver} solver; x: tumbled, at its tumble day)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weights", type=float, nargs="+", default=list(WEIGHTS))
    ap.add_argument("--inclination", type=float, default=44.0, choices=(44.0, 65.0))
    ap.add_argument("--nodes", type=int, default=50)
    ap.add_argument("--max-days", type=float, default=365.0)
    ap.add_argument("--processes", type=int, default=2)
    ap.add_argument("--solver", choices=("fast", "legacy"), default="fast",
                    help="strategy 3's solver (scripts/reproduce_optimal.py)")
    ap.add_argument("--out", type=Path, default=REPO / "results")
    args = ap.parse_args(argv)
    start = time.perf_counter()
    tasks = [(args.inclination, w, args.nodes, args.max_days, args.solver)
             for w in args.weights]
    with mp.get_context("spawn").Pool(args.processes) as pool:
        rows = sorted(pool.imap_unordered(_one, tasks), key=lambda r: r["deorbit_weight"])
    wall = time.perf_counter() - start
    s2_rows = []
    chi_json = args.out / "reproduction_literal.json"
    if chi_json.exists():
        s2_rows = [r for r in json.loads(chi_json.read_text())["rows"]
                   if r["inclination_deg"] == args.inclination and r["kind"] == "signed"]
    print("| w_E | days (osc.) | days (mean a) | tumbled | max theta | max phi | solves | "
          "failures | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        s, sv = r["summary"], r["strategy"]
        print(f"| {r['deorbit_weight']:g} | {s['days_goal_osculating']:.2f} | "
              f"{s['days_goal_mean']:.2f} | "
              f"{'yes (%.1f)' % s['days_tumble'] if s['tumbled'] else 'no'} | "  # noqa: UP031
              f"{s['max_abs_theta_deg']:.1f} | {s['max_abs_phi_deg']:.1f} | {sv['n_solves']} | "
              f"{sv['n_failures']} | {r['wall_seconds']:.0f} |")
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "wE_tradeoff.json", "w") as f:
        json.dump(json_safe({"inclination_deg": args.inclination, "n_nodes": args.nodes,
                          "warm_start": True, "max_days": args.max_days,
                          "solver": args.solver,
                          "current_representation": "piecewise constant on Gauss-weight "
                                                    "cells",
                          "wall_seconds": wall, "rows": rows}), f, indent=1)
    figure(rows, s2_rows, args.inclination, args.out / "fig_wE_tradeoff.png", args.solver)
    print(f"wrote {args.out / 'wE_tradeoff.json'} and fig_wE_tradeoff.png; wall {wall:.0f} s")


if __name__ == "__main__":
    main()
