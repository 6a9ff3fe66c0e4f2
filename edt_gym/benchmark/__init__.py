"""``edt-gym benchmark``: speed figures, each the median of timed repeats after JIT
compilation, beside its target, with the machine and its load average.

Sections (``edt-gym benchmark SECTION ...``; default ``simulator env agents``):

- ``simulator``: the right-hand side, one step, batches of 64, a full deorbit, import and
  compile time (``edt_gym.benchmark.simulator``);
- ``env``: EDTDeorbit-v0 single and vectorised;
- ``agents``: PPO's training throughput;
- ``campaign``: 64-start campaigns of strategy 2 and of a shipped agent on Ray, and Ray's
  cost over in-process (``edt_gym.benchmark.campaign``);
- ``optimal``: strategy 3's solves and full deorbits (``edt_gym.benchmark.optimal``);
- ``all``: every section.

``--quick`` is a smoke mode (short runs, no cold compile); results go to
``runs/benchmark.json`` unless ``--out`` names another file.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

SECTIONS = ("simulator", "env", "agents", "campaign", "optimal")
DEFAULT = ("simulator", "env", "agents")


def _section(name):
    if name in ("simulator", "env", "agents"):
        from edt_gym.benchmark import simulator as module

        return {"simulator": module.run_simulator, "env": module.run_env,
                "agents": module.run_agents}[name]
    if name == "campaign":
        from edt_gym.benchmark.campaign import run_campaign_figures

        return run_campaign_figures
    from edt_gym.benchmark.optimal import run_optimal

    return run_optimal


def add_arguments(p: argparse.ArgumentParser):
    """The benchmark's command-line arguments."""
    p.description = __doc__
    p.formatter_class = argparse.RawDescriptionHelpFormatter
    p.add_argument("sections", nargs="*", choices=(*SECTIONS, "all"), default=list(DEFAULT),
                   metavar="SECTION", help=f"{', '.join(SECTIONS)} or all")
    p.add_argument("--quick", action="store_true", help="smoke mode: short runs")
    p.add_argument("--out", type=Path, default=Path("runs") / "benchmark.json")
    p.add_argument("--solver", choices=("fast", "legacy"), default="fast",
                   help="strategy 3's solver for the optimal section (default fast)")


def run(args) -> int:
    """Run the sections, print the table, write the JSON."""
    import numba as nb

    from edt_gym.benchmark.harness import machine, table
    from edt_gym.io import prepare_output_dir, provenance, write_json

    sections = list(SECTIONS) if "all" in args.sections else list(dict.fromkeys(args.sections))
    prepare_output_dir(Path(args.out).parent)
    mode = "quick" if args.quick else "full"
    info = machine()

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    log(f"benchmark ({mode} mode: {', '.join(sections)}) on {info['cpu_model']}, "
        f"{info['cores']} cores")
    figures = {}
    for name in sections:
        if name == "optimal":
            figures.update(_section(name)(args.quick, log, solver=args.solver))
        else:
            figures.update(_section(name)(args.quick, log))
    info["load_average_end"] = list(os.getloadavg())
    try:
        info["numba_threading_layer"] = nb.threading_layer()
    except ValueError:  # no parallel kernel ran
        info["numba_threading_layer"] = None
    print(f"\nedt-gym benchmark, {mode} mode, {info['date']}")
    print(f"{info['cpu_model']}, {info['cores']} cores ({info['cores_usable']} usable, "
          f"{info['numba_threads']} numba threads, {info['numba_threading_layer']}), "
          f"Python {info['python']}, numpy {info['numpy']}, numba {info['numba']}")
    print("load average at start / end: "
          + " / ".join(", ".join(f"{x:.2f}" for x in info[k])
                       for k in ("load_average_start", "load_average_end")))
    print("medians over n repeats, after JIT compilation\n")
    print(table(figures))
    for key, f in figures.items():
        if f["note"]:
            print(f"  {key}: {f['note']}")
    write_json(args.out, {"benchmark": "edt_gym", "mode": mode, "sections": sections,
                          "machine": info, "provenance": provenance(), "figures": figures})
    print(f"\nwrote {args.out}")
    return 0
