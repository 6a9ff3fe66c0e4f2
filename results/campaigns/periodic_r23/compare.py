"""Writes estimate.md: the periodic-libration estimate (`baselines.optimal.periodic`,
`periodic_work.json` from `python scripts/periodic_work.py --designs 01 07 10`) beside what
the flights did on the three held-out designs where the switch binds: each flight's Lorentz
work a day (|lorentz_work| / days to the goal) over the rigid tether's from the same start,
the median over the 32 starts of seed 0 (365 d), from the committed run tables. From the
repository root:

    python results/campaigns/periodic_r23/compare.py
"""

import json
from functools import cache
from pathlib import Path

import numpy as np

from campaigns.analysis import best_stable_chi
from campaigns.engine import read_runs

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
DESIGNS = ("01", "07", "10")
LIMIT = {"01": 25, "07": 25, "10": 45}
"""The shipped generalist's limit on these designs (round 4's on 01 and 07, wide on 10)."""


@cache
def runs_of(folder: Path) -> list[dict]:
    """A committed run table, read once for all the designs."""
    return read_runs(folder / "runs.parquet")


def flights(design):
    """(label, runs) of each flight of the design, seed 0's starts."""
    case = f"design {design}"
    base = [r for r in runs_of(CAMPAIGNS / "designs32" / "sources" / "designs32_baselines")
            if r["case"] == case]
    best = best_stable_chi(base, case)
    g19 = (CAMPAIGNS / "validation_r19" / "explorations" / f"heldout_s0_g19wq45_{design}"
           if design == "10" else
           CAMPAIGNS / "validation_r14" / "explorations" / f"heldout_g19s4_{design}")
    tilt = [r for r in runs_of(CAMPAIGNS / "tilt_r20" / "sources" / "tilt20_heldout_s0_010710")
            if r["case"] == case]
    return base, [
        (f"strategy 2 at its best chi ({best['chi_deg']:g})",
         [r for r in base if r["policy"] == best["best"]]),
        ("tilt hold (round 20)", tilt),
        (f"generalist19 behind {LIMIT[design]} (shipped until round 22)",
         read_runs(g19 / "runs.parquet")),
        (f"generalist23 seed 0 behind {LIMIT[design]} (round 22's first)",
         read_runs(CAMPAIGNS / "validation_r22" / "heldout" / f"heldout_s0_g23wq45_{design}"
                   / "runs.parquet")),
    ]


def work_rate(r):
    days = r["days_goal_osculating"]
    if r["tumbled"] or days is None or not np.isfinite(days):
        return None
    return abs(r["lorentz_work"]) / days


def ratio_to_rigid(runs, rigid):
    by_start = {r["start"]: work_rate(r) for r in rigid}
    ratios = [work_rate(r) / by_start[r["start"]] for r in runs
              if work_rate(r) is not None and by_start.get(r["start"])]
    return float(np.median(ratios)), len(ratios)


def main():
    estimate = {d["name"]: d for d in
                json.loads((HERE / "periodic_work.json").read_text())["designs"]}
    out = ["# Where the switch binds: the periodic-libration estimate and the flights",
           "", "Lorentz work a day over the rigid tether's (median over seed 0's 32 starts, "
           "paired; estimate: averaged over 8 dipole longitudes, one-orbit period).", ""]
    for design in DESIGNS:
        case = f"design {design}"
        base, flown = flights(design)
        rigid = [r for r in base if r["policy"] == "rigid"]
        e = estimate[case]
        out += [f"## {case} (C_u I_max {e['control_authority']:.2f}, i "
                f"{e['inclination_deg']:.1f} deg)", "",
                "| | Lorentz work a day over the rigid tether's | p95 peak [deg] |",
                "|---|---|---|"]
        for label, runs in flown:
            ratio, n = ratio_to_rigid(runs, rigid)
            peaks = [r["peak_libration_deg"] for r in runs]
            out.append(f"| {label} | {ratio:.3f} ({n} starts) | "
                       f"{np.percentile(peaks, 95):.1f} |")
        for b in e["bounds"]:
            out.append(f"| estimate, angles within {b['angle_bound_deg']:g} deg | "
                       f"{b['ratio_to_rigid']:.3f} | - |")
        out.append("")
    (HERE / "estimate.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
