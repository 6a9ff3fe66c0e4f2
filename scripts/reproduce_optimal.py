#!/usr/bin/env python
"""Reproduce the paper's strategy 3 (the optimal reference with tracking) at 44 and 65 deg,
beside strategies 1 and 2 at chi = 18 deg, and draw the equivalents of its Figs. 4-18.

The two strategy-3 deorbits run in two processes (the Python-policy loop is
single-threaded); strategies 1 and 2 run afterwards in the compiled loop. Writes
``results/optimal.json`` and, under ``results/``:

- ``fig_semimajor.png``: semi-major axis (osculating and revolution mean) against days;
- ``fig_libration_s2_s3.png``: pitch and roll of strategies 2 and 3;
- ``fig_current.png``: current histories (a window of a few orbits, and the on-time);
- ``fig_deorbit_vs_chi.png``: deorbit time against chi (strategies 1, 2 from
  ``results/reproduction_literal.json`` when present, else run here), strategy 3 beside.

    python scripts/reproduce_optimal.py                  # full deorbits, ~1 minute
    python scripts/reproduce_optimal.py --max-days 5     # smoke run
    python scripts/reproduce_optimal.py --solver legacy  # the legacy solver, ~5 minutes

``--random-starts K`` instead compares solvers over K seeded random starts at one
inclination (libration angles uniform in +-10 deg, rates +-0.2 in units of the orbital
rate, argument of latitude and Greenwich angle uniform in 0-360 deg, epoch 2024-01-01 plus
0-100 days, F10.7 = F10.7a uniform in 70-150, Ap 5; the same starts for every solver)
and writes ``optimal_random_starts.json``:

    python scripts/reproduce_optimal.py --random-starts 16 --solvers fast legacy
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import os
import time
from pathlib import Path

# One thread per process for the BLAS under IPOPT: the two deorbits use the two cores.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

REPO = Path(__file__).resolve().parents[1]

from baselines.direct import DirectStrategy  # noqa: E402
from baselines.optimal import DEFAULT_NODES, OPTIMAL_DEORBIT_WEIGHT  # noqa: E402
from baselines.optimal.reproduction import (  # noqa: E402
    CHI,
    INCLINATIONS,
    PAPER_S1_CHI18,
    PAPER_S2_CHI18,
    PAPER_S3,
    RANDOM_SEED,
    SOLVERS,
    random_starts,
    run_strategy3,
)
from baselines.paper import DIRECT_TABLES as PAPER  # noqa: E402
from baselines.reproduction import run as run_chi_table  # noqa: E402
from edt_gym import InitialOrbit, Simulator  # noqa: E402
from edt_gym.io import json_safe  # noqa: E402


def _run_strategy3_args(args):
    return run_strategy3(*args)


def _run_random(args):
    k, inc, w_e, solver, max_days, start, n_intervals = args
    r = run_strategy3(inc, w_e, DEFAULT_NODES, max_days, 600.0, solver=solver, start=start,
                      n_intervals=n_intervals)
    r.pop("history")
    r["start_index"] = k
    return r


def compare_random(args):
    """Deorbit days and peak libration over seeded random starts, per solver."""
    starts = random_starts(args.random_starts)
    tasks = [(k, args.inclination, args.w_e, solver, args.max_days, st, args.intervals)
             for solver in args.solvers for k, st in enumerate(starts)]
    start = time.perf_counter()
    with mp.get_context("spawn").Pool(args.processes) as pool:
        rows = list(pool.imap_unordered(_run_random, tasks))
    rows.sort(key=lambda r: (r["solver"], r["start_index"]))
    out = {"inclination_deg": args.inclination, "deorbit_weight": args.w_e,
           "n_intervals": args.intervals,
           "seed": RANDOM_SEED, "n_starts": args.random_starts, "starts": starts,
           "wall_seconds": time.perf_counter() - start, "rows": rows, "medians": {}}
    print("| solver | start | days (osc.) | max theta | max phi | solves | failures | "
          "wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        s, sv = r["summary"], r["strategy"]
        print(f"| {r['solver']} | {r['start_index']} | {s['days_goal_osculating']:.2f} | "
              f"{s['max_abs_theta_deg']:.1f} | {s['max_abs_phi_deg']:.1f} | "
              f"{sv['n_solves']} | {sv['n_failures']} | {r['wall_seconds']:.0f} |")
    for solver in args.solvers:
        days = [r["summary"]["days_goal_osculating"] for r in rows if r["solver"] == solver]
        out["medians"][solver] = float(np.median(days))
        print(f"{solver}: median {np.median(days):.2f} days over {len(days)} starts")
    if len(args.solvers) == 2:
        a, b = (out["medians"][s] for s in args.solvers)
        out["median_ratio"] = a / b
        print(f"median ratio {args.solvers[0]} / {args.solvers[1]}: {a / b:.4f}")
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "optimal_random_starts.json", "w") as f:
        json.dump(json_safe(out), f, indent=1)
    print(f"wrote {args.out / 'optimal_random_starts.json'}")


def run_direct(max_days, record_interval=60.0):
    """Strategies 1 and 2 at chi = 18 deg at both inclinations, one compiled batch."""
    cases = [(inc, kind) for inc in INCLINATIONS for kind in ("constant", "signed")]
    sim = Simulator(orbit=[InitialOrbit(inclination_deg=inc) for inc, _ in cases])
    start = time.perf_counter()
    res = sim.run_deorbit([DirectStrategy(kind, 0.1, CHI, "literal") for _, kind in cases],
                          max_days=max_days, record_interval=record_interval, progress=False)
    wall = time.perf_counter() - start
    out = {}
    for i, (inc, kind) in enumerate(cases):
        out[(inc, kind)] = {"summary": res.summary(i),
                            "history": {k: np.asarray(v) for k, v in res.history[i].items()}}
    return out, wall


def _days(summary):
    d = summary["days_goal_osculating"]
    return None if summary["tumbled"] or not math.isfinite(d) else d


def _pct(ours, paper):
    if ours is None or paper is None or not math.isfinite(ours):
        return None
    return 100.0 * (ours / paper - 1.0)


def table(s3, direct) -> str:
    lines = ["| inc | strategy | paper days | ours (osc.) | error | ours (mean a) | tumbled | "
             "max theta | max phi | on-time |", "|" + "---|" * 10]
    for inc in INCLINATIONS:
        rows = [("strategy 1 (chi 18)", PAPER_S1_CHI18[inc], direct[(inc, "constant")]["summary"]),
                ("strategy 2 (chi 18)", PAPER_S2_CHI18[inc], direct[(inc, "signed")]["summary"]),
                ("strategy 3", PAPER_S3[inc], s3[inc]["summary"])]
        for name, paper, s in rows:
            ours = _days(s)
            err = _pct(ours, paper)
            mean = None if s["tumbled"] or not math.isfinite(s["days_goal_mean"]) \
                else s["days_goal_mean"]
            lines.append(
                f"| {inc:.0f} | {name} | {'unstable' if paper is None else f'{paper:.2f}'} | "
                f"{'-' if ours is None else f'{ours:.2f}'} | "
                f"{'-' if err is None else f'{err:+.1f} %'} | "
                f"{'-' if mean is None else f'{mean:.2f}'} | "
                f"{'yes (%.2f)' % s['days_tumble'] if s['tumbled'] else 'no'} | "  # noqa: UP031
                f"{s['max_abs_theta_deg']:.1f} | {s['max_abs_phi_deg']:.1f} | "
                f"{100 * s['on_fraction']:.0f} % |")
    return "\n".join(lines)


# ----------------------------------------------------------------------------- figures


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


COLOURS = {"constant": "tab:blue", "signed": "tab:red", "s3": "tab:green"}
LABELS = {"constant": "strategy 1 (chi 18)", "signed": "strategy 2 (chi 18)",
          "s3": "strategy 3"}


def _decimate(h, every):
    return {k: v[::every] for k, v in h.items()}


def fig_semimajor(s3, direct, path):
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, inc in zip(axes, INCLINATIONS):
        series = [("constant", direct[(inc, "constant")]), ("signed", direct[(inc, "signed")]),
                  ("s3", s3[inc])]
        for key, item in series:
            h = _decimate(item["history"], 10)
            ax.plot(h["time_days"], h["a_osc"] / 1e3 - 6378.137, color=COLOURS[key], lw=0.4,
                    alpha=0.35)
            ax.plot(h["time_days"], h["a_mean"] / 1e3 - 6378.137, color=COLOURS[key], lw=1.6,
                    label=LABELS[key] + (" (tumbled)" if item["summary"]["tumbled"] else ""))
        ax.axhline(450.0, color="k", lw=0.8, ls=":")
        ax.axvline(PAPER_S3[inc], color=COLOURS["s3"], lw=0.8, ls="--",
                   label="paper, strategy 3")
        ax.set_title(f"i = {inc:.0f} deg (thin: osculating, thick: revolution mean)")
        ax.set_xlabel("days")
        ax.set_ylabel("a - R_E [km]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_libration(s3, direct, path):
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(12, 6.5), sharex="col")
    for col, inc in enumerate(INCLINATIONS):
        for row, (key, name) in enumerate((("theta", "pitch theta"), ("phi", "roll phi"))):
            ax = axes[row, col]
            for label, item, colour in (("strategy 2 (chi 18)", direct[(inc, "signed")],
                                         COLOURS["signed"]),
                                        ("strategy 3", s3[inc], COLOURS["s3"])):
                h = _decimate(item["history"], 5)
                ax.plot(h["time_days"], np.degrees(h[key]), color=colour, lw=0.3,
                        alpha=0.7, label=label)
            ax.set_ylabel(f"{name} [deg]")
            ax.grid(alpha=0.3)
            if row == 0:
                ax.set_title(f"i = {inc:.0f} deg")
                ax.legend(fontsize=8, loc="upper right")
            else:
                ax.set_xlabel("days")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_current(s3, direct, path, window=(20.0, 20.4)):
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(12, 6))
    for col, inc in enumerate(INCLINATIONS):
        ax = axes[0, col]
        for key, item in (("signed", direct[(inc, "signed")]), ("s3", s3[inc])):
            h = item["history"]
            sel = (h["time_days"] >= window[0]) & (h["time_days"] <= window[1])
            ax.step(h["time_days"][sel], h["current"][sel], where="post", color=COLOURS[key],
                    lw=0.9, label=LABELS[key])
        ax.set_title(f"i = {inc:.0f} deg, days {window[0]:g}-{window[1]:g}")
        ax.set_xlabel("days")
        ax.set_ylabel("current [A]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax = axes[1, col]
        for key, item in (("signed", direct[(inc, "signed")]), ("s3", s3[inc])):
            h = item["history"]
            # Daily mean |I| over I_max: how much of the time the tether carries current.
            day = np.floor(h["time_days"]).astype(int)
            n = day.max() + 1 if day.size else 0
            sums = np.bincount(day, np.abs(h["current"]), n)
            counts = np.maximum(np.bincount(day, None, n), 1)
            ax.plot(np.arange(n) + 0.5, sums / counts / 0.1, color=COLOURS[key],
                    label=LABELS[key])
        ax.set_xlabel("days")
        ax.set_ylabel("daily mean |I| / I_max")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_deorbit_vs_chi(s3, rows, path):
    plt = _plt()

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, inc in zip(axes, INCLINATIONS):
        for kind in ("constant", "signed"):
            sel = sorted((r for r in rows if r["inclination_deg"] == inc and r["kind"] == kind),
                         key=lambda r: r["chi_deg"])
            chi = [r["chi_deg"] for r in sel]
            ours = [r["days_goal_osculating"] if not r["tumbled"] else np.nan for r in sel]
            ax.plot(chi, ours, "o-", color=COLOURS[kind], label=LABELS[kind][:10] + " (ours)")
            pchi = sorted(PAPER[inc][kind])
            ax.plot(pchi, [np.nan if PAPER[inc][kind][c] is None else PAPER[inc][kind][c]
                           for c in pchi], "s--", mfc="none", color=COLOURS[kind],
                    label=LABELS[kind][:10] + " (paper)")
        d3 = _days(s3[inc]["summary"])
        if d3 is not None:
            ax.axhline(d3, color=COLOURS["s3"], lw=1.6, label="strategy 3 (ours)")
        ax.axhline(PAPER_S3[inc], color=COLOURS["s3"], ls="--", lw=1.0,
                   label="strategy 3 (paper)")
        ax.set_title(f"i = {inc:.0f} deg")
        ax.set_xlabel("libration limit chi [deg] (strategies 1, 2)")
        ax.set_ylabel("deorbit time, 500 -> 450 km [days]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------- main


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-days", type=float, default=365.0)
    ap.add_argument("--w-e", type=float, default=OPTIMAL_DEORBIT_WEIGHT, help="w_E of f_F")
    ap.add_argument("--nodes", type=int, default=DEFAULT_NODES, help="LG nodes N")
    ap.add_argument("--dipole", choices=("simulation", "paper"), default="simulation",
                    help="the OCP's dipole: IGRF degree 1 at the epoch (default) or the "
                         "paper's (alpha_m = 256, beta_m = 11.7 deg)")
    ap.add_argument("--solver", choices=sorted(SOLVERS), default="fast",
                    help="strategy 3's solver: fast (compiled, 25 x 2 mesh, default) or "
                         "legacy (single-interval LG, the first results' solver)")
    ap.add_argument("--intervals", type=int, default=None, metavar="K",
                    help="LG intervals per horizon (default: the solver's)")
    ap.add_argument("--random-starts", type=int, default=0, metavar="K",
                    help="compare solvers over K seeded random starts instead")
    ap.add_argument("--solvers", nargs="+", choices=sorted(SOLVERS), default=["fast"],
                    help="with --random-starts: the solvers to run")
    ap.add_argument("--inclination", type=float, default=44.0,
                    help="with --random-starts: the inclination [deg]")
    ap.add_argument("--processes", type=int, default=2)
    ap.add_argument("--out", type=Path, default=REPO / "results")
    args = ap.parse_args(argv)
    if args.random_starts:
        return compare_random(args)
    dipole = None if args.dipole == "simulation" else "paper"
    args.out.mkdir(parents=True, exist_ok=True)

    start = time.perf_counter()
    tasks = [(inc, args.w_e, args.nodes, args.max_days, 60.0, dipole, True, args.solver, None,
              args.intervals) for inc in INCLINATIONS]
    ctx = mp.get_context("spawn")
    with ctx.Pool(args.processes) as pool:
        results = pool.map(_run_strategy3_args, tasks)
    s3 = {r["inclination_deg"]: r for r in results}
    direct, wall_direct = run_direct(args.max_days)

    chi_json = args.out / "reproduction_literal.json"
    if chi_json.exists() and args.max_days >= 365.0:
        rows = json.loads(chi_json.read_text())["rows"]
        chi_source = str(chi_json.relative_to(REPO)) if chi_json.is_relative_to(REPO) \
            else str(chi_json)
    else:
        rows, _, _ = run_chi_table("literal", args.max_days, progress=False)
        chi_source = "run here"
    wall = time.perf_counter() - start

    print(table(s3, direct))
    out = {"configuration": {
        "deorbit_weight": args.w_e, "n_nodes": args.nodes, "warm_start": True,
        "solver": args.solver,
        "n_intervals": s3[INCLINATIONS[0]]["strategy"]["n_intervals"],
        "ipopt_tol": s3[INCLINATIONS[0]]["strategy"]["ipopt_tol"],
        "current_representation": "piecewise constant on Gauss-weight cells",
        "state_reference": "collocation polynomial (barycentric Lagrange)",
        "clock": "argument of latitude since the start of the horizon",
        "horizon": "one orbit (2 pi of u), re-solved when u wraps", "gains": [0.1, 0.1],
        "dipole": args.dipole, "max_days": args.max_days, "control_period_s": 60.0,
        "fallback": "strategy 2, chi = 18 deg, literal test"},
        "wall_seconds_total": wall, "wall_seconds_direct": wall_direct,
        "strategy3": {}, "direct_chi18": {}, "chi_source": chi_source}
    for inc in INCLINATIONS:
        r = s3[inc]
        ours = _days(r["summary"])
        out["strategy3"][f"{inc:.0f}"] = {
            "paper_days": PAPER_S3[inc], **r["summary"],
            "error_percent_osculating": _pct(ours, PAPER_S3[inc]),
            "error_percent_mean": _pct(None if r["summary"]["tumbled"]
                                       else r["summary"]["days_goal_mean"], PAPER_S3[inc]),
            "solver": r["strategy"], "wall_seconds": r["wall_seconds"],
            "load_average_start": r["load_average_start"],
            "load_average_end": r["load_average_end"]}
        for kind, paper in (("constant", PAPER_S1_CHI18[inc]), ("signed", PAPER_S2_CHI18[inc])):
            s = direct[(inc, kind)]["summary"]
            out["direct_chi18"][f"{inc:.0f}_{kind}"] = {
                "paper_days": paper, **s, "error_percent_osculating": _pct(_days(s), paper)}
        s2 = direct[(inc, "signed")]["summary"]
        lib3 = max(r["summary"]["max_abs_theta_deg"], r["summary"]["max_abs_phi_deg"])
        lib2 = max(s2["max_abs_theta_deg"], s2["max_abs_phi_deg"])
        out["strategy3"][f"{inc:.0f}"]["max_libration_deg"] = lib3
        out["strategy3"][f"{inc:.0f}"]["strategy2_chi18_max_libration_deg"] = lib2
        err = out["strategy3"][f"{inc:.0f}"]["error_percent_osculating"]
        out["strategy3"][f"{inc:.0f}"]["acceptance"] = {
            "within_10_percent": err is not None and abs(err) <= 10.0,
            "smaller_libration_than_strategy2": lib3 < lib2}
        sv = r["strategy"]
        print(f"i = {inc:.0f}: strategy 3 max libration {lib3:.1f} deg vs strategy 2 "
              f"{lib2:.1f} deg; {sv['n_solves']} solves, {sv['n_failures']} failures, "
              f"{sv['n_fallback_periods']} fallback periods; solve median "
              f"{sv['solve_wall_median']:.3f} s; wall {r['wall_seconds']:.0f} s")
    with open(args.out / "optimal.json", "w") as f:
        json.dump(json_safe(out), f, indent=1)
    fig_semimajor(s3, direct, args.out / "fig_semimajor.png")
    fig_libration(s3, direct, args.out / "fig_libration_s2_s3.png")
    fig_current(s3, direct, args.out / "fig_current.png",
                window=(min(20.0, 0.5 * args.max_days), min(20.0, 0.5 * args.max_days) + 0.4))
    fig_deorbit_vs_chi(s3, rows, args.out / "fig_deorbit_vs_chi.png")
    print(f"wrote {args.out / 'optimal.json'} and four figures; total wall {wall:.0f} s")


if __name__ == "__main__":
    main()
