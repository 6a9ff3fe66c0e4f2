"""The benchmark's harness: a figure is the median of timed samples (after compilation)
beside its target; the machine description; the table; the JSON output."""

from __future__ import annotations

import datetime
import os
import platform
import statistics

import numba as nb
import numpy as np

# Variables that change how the parallel kernels behave (recorded when set).
THREAD_VARIABLES = ("NUMBA_NUM_THREADS", "NUMBA_THREADING_LAYER", "OMP_NUM_THREADS",
                    "OMP_WAIT_POLICY", "NUMBA_CACHE_DIR")


def cpu_model() -> str:
    """The CPU's model name."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine() -> dict:
    """The machine: CPU, cores, versions, the date and the load average at the start."""
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        usable = os.cpu_count()
    return {
        "cpu_model": cpu_model(), "cores": os.cpu_count(), "cores_usable": usable,
        "numba_threads": nb.get_num_threads(), "python": platform.python_version(),
        "numpy": np.__version__, "numba": nb.__version__, "platform": platform.platform(),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "load_average_start": list(os.getloadavg()),
        "environment": {k: os.environ[k] for k in THREAD_VARIABLES if k in os.environ},
    }


def figure(label, samples, unit, repeats, target=None, better="lower", note="", **extra):
    """A figure: the median of samples, compared with its target (None = no target); the
    load average when it was taken is recorded with it."""
    value = statistics.median(samples) if samples else None
    met = None
    if target is not None and value is not None:
        met = value <= target if better == "lower" else value >= target
    out = {"label": label, "value": value, "unit": unit, "repeats": repeats,
           "samples": list(samples), "target": target,
           "target_is": "max" if better == "lower" else "min", "met": met, "note": note,
           "load_average": list(os.getloadavg())}
    out.update(extra)
    return out


def _fmt(v):
    if v is None:
        return "-"
    if abs(v) >= 1e4:
        return f"{v:,.0f}"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.3g}"


def table(figures) -> str:
    """The figures as a text table: median, unit, target, met, repeats."""
    rows = [("figure", "median", "unit", "target", "met", "n")]
    for f in figures.values():
        target = "-" if f["target"] is None else \
            ("<= " if f["target_is"] == "max" else ">= ") + _fmt(f["target"])
        met = {True: "yes", False: "NO", None: "-"}[f["met"]]
        rows.append((f["label"], _fmt(f["value"]), f["unit"], target, met, str(f["repeats"])))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = []
    for j, r in enumerate(rows):
        lines.append("  ".join(c.ljust(w) if i in (0, 2) else c.rjust(w)
                               for i, (c, w) in enumerate(zip(r, widths))))
        if j == 0:
            lines.append("-" * len(lines[0]))
    return "\n".join(lines)


def timed(fn, repeats):
    """Wall seconds of repeats calls of fn (after one untimed call that compiles)."""
    import time

    fn()
    out = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out
