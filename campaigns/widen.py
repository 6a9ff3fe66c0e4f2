"""A direct strategy's sweep over chi, widened until its fastest stable chi is bracketed.

``analysis.best_stable_chi`` can only pick among the chi flown. Where its pick is the
widest swept, a wider chi may be faster still: on held-out 01 the baseline sweep (8-25)
picked 25, and chi 40, flown after, is 2.5 % faster. ``widen_sweep`` flies the next wider
chi from the same starts, case by case, until the fastest stable chi has a wider one
flown beside it (one that tumbled, or one that is slower) or the range's top is reached.
``edt-gym widen`` is its command line.
"""

from __future__ import annotations

from pathlib import Path

from campaigns.analysis import best_stable_chi, off_time
from campaigns.engine import CampaignSpec, run_campaign
from campaigns.policies import DIRECT
from campaigns.report import load_campaign
from campaigns.starts import Case
from edt_gym.io import json_safe, prepare_output_dir, write_json

FAMILIES = {family: head for head, (family, _) in DIRECT.items()}
"""The swept families and their spec heads ('strategy 2' -> 'strategy2')."""


def _member_spec(rows, family: str, case: str, chi: float) -> str:
    """The spec of the family at chi, with the switch test its members in the case fly."""
    tests = set()
    for r in rows:
        if r["case"] == case and r["family"] == family:
            parts = str(r["policy"]).split(":")
            tests.add(parts[2] if len(parts) > 2 else "literal")
    if len(tests) != 1:
        raise ValueError(f"{case}: {family}'s members fly the switch tests {sorted(tests)}; "
                         "widen a sweep of one test")
    test = tests.pop()
    return f"{FAMILIES[family]}:{chi:g}" + ("" if test == "literal" else f":{test}")


def next_chi(rows, case: str, family: str = "strategy 2", step: float = 5.0,
             high: float = 70.0) -> float | None:
    """The chi to fly next on case: the widest swept plus step (at most high) where the
    fastest stable chi is the widest swept and below high; None where the sweep is done:
    bracketed, at the top, or with no stable chi. Without one it is not widened: where every
    chi tumbles, a wider one holds the current on longer and pumps the libration more; where
    the untumbled never arrive (held-out 06), neither does the rigid tether, always on."""
    best = best_stable_chi(rows, case, family)
    if best["best"] is None or best["bracketed"] or best["widest_chi_deg"] >= high:
        return None
    return min(best["widest_chi_deg"] + step, high)


def _case_slug(name: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in name).strip("_")


def widen_sweep(folders, out_dir, step: float = 5.0, high: float = 70.0,
                family: str = "strategy 2", executor: str = "inline",
                address: str | None = None, progress: bool = True, run=run_campaign,
                say=print) -> dict:
    """Widen the family's sweep in the finished campaign folders (one start distribution,
    seed, K and day limit): on every case whose fastest stable chi is the widest swept,
    fly the next chi (``next_chi``) from the same starts as a campaign folder of its own in
    out_dir, and again, until none is left. A folder already there resumes. Writes and
    returns out_dir/widen.json: per case, the chi flown, the fastest stable, whether it is
    bracketed and the folders added. ``run`` is ``run_campaign``'s signature (tests pass
    their own)."""
    if family not in FAMILIES:
        raise ValueError(f"family = {family!r}; valid: {sorted(FAMILIES)}")
    if not (isinstance(step, (int, float)) and step > 0):
        raise ValueError(f"step = {step!r} [deg]; valid: > 0")
    if not 0 < high < 90:
        raise ValueError(f"high = {high!r} [deg]; valid: (0, 90)")
    rows, specs = [], []
    for folder in folders:
        r, spec = load_campaign(folder)
        rows += r
        specs.append(spec)
    if not specs:
        raise ValueError("widen_sweep needs at least one campaign folder")
    keys = {(s["distribution"], s["seed"], s["starts"], float(s["max_days"])) for s in specs}
    if len(keys) != 1:
        raise ValueError("the folders are not of one start distribution, seed, K and day "
                         f"limit, so their runs do not pair: {sorted(keys)}")
    distribution, seed, starts, max_days = keys.pop()
    cases = {c["name"]: Case.from_dict(c) for s in specs for c in s["cases"]}
    swept = sorted({r["case"] for r in rows if r["family"] == family})
    if not swept:
        raise ValueError(f"no {family} run in the folders: fly {FAMILIES[family]}:CHI,... "
                         "first")
    out_dir = prepare_output_dir(out_dir)
    added = {case: [] for case in swept}
    while True:
        todo = {c: chi for c in swept
                if (chi := next_chi(rows, c, family, step, high)) is not None}
        if not todo:
            break
        for case, chi in todo.items():
            policy = _member_spec(rows, family, case, chi)
            name = f"{_case_slug(case)}_chi{chi:g}"
            spec = CampaignSpec([policy], [cases[case]], starts, distribution, seed, None,
                                max_days, name=name)
            say(f"{case}: the fastest stable chi is the widest swept; flying {policy} "
                f"(K = {starts}) -> {out_dir / name}")
            result = run(spec, out_dir / name, executor=executor, address=address,
                         progress=progress, figures=False, resume=True)
            if result.failed:
                raise RuntimeError(f"{result.failed} run(s) of {policy} on {case} failed: "
                                   f"see the 'error' column of {out_dir / name}/runs.parquet")
            rows += result.rows
            added[case].append(name)
    report = {"family": family, "step_deg": float(step), "high_deg": float(high),
              "distribution": distribution, "seed": seed, "starts": starts,
              "max_days": max_days, "sources": [str(f) for f in folders], "cases": []}
    for case in swept:
        best = best_stable_chi(rows, case, family)
        flown = sorted({float(r["parameter"]) for r in rows
                        if r["case"] == case and r["family"] == family})
        report["cases"].append({
            "case": case, "chi_flown": flown, "best": best["best"],
            "chi_deg": best.get("chi_deg"), "median_days": best.get("median_days"),
            **off_time(rows, case, best),
            "bracketed": best.get("bracketed", False), "added": added[case],
            "at_top": best["best"] is not None and best["widest_chi_deg"] >= high})
    write_json(Path(out_dir) / "widen.json", json_safe(report))
    return report

