"""Campaign figures: 64 starts of strategy 2 (chi 18) and of a shipped agent at 44 deg,
full deorbits (to both goals), on the embedded Ray; the same strategy-2 campaign run
in-process (numba's threads over each batch) for the cost of Ray's local executor."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from edt_gym.benchmark.harness import figure

PLAN = {"full": {"starts": 64, "max_days": 365.0, "repeats": 1},
        "quick": {"starts": 4, "max_days": 0.5, "repeats": 1}}


def _campaign(policy, plan, executor):
    from campaigns import CampaignSpec, Case, run_campaign

    spec = CampaignSpec([policy], [Case(44.0)], starts=plan["starts"],
                        max_days=plan["max_days"], chunk_size=max(1, plan["starts"] // 2),
                        name="benchmark")
    with tempfile.TemporaryDirectory(prefix="edt_bench_") as out:
        t = time.perf_counter()
        result = run_campaign(spec, out, executor=executor, progress=False, figures=False)
        wall = time.perf_counter() - t
    if result.failed:
        raise RuntimeError(f"the benchmark campaign of {policy} had failed runs")
    days = sum(r["days_simulated"] for r in result.rows)
    return wall, days


def shipped_agent() -> str | None:
    """The first shipped agent of the default campaign, if this tree has one."""
    from edt_gym.cli import SHIPPED_AGENTS, in_source_tree

    return next((a for a in map(in_source_tree, SHIPPED_AGENTS) if a is not None), None)


def run_campaign_figures(quick: bool, log) -> dict:
    """The campaign figures (wall seconds, Ray's start included)."""
    plan = PLAN["quick" if quick else "full"]
    k = plan["starts"]
    note = (f"K = {k} random starts at 44 deg, "
            + ("full deorbits to both goals" if not quick else
               f"QUICK MODE: {plan['max_days']} days, not full deorbits")
            + "; two tasks of K/2 on the embedded Ray (2 cores); wall time with Ray's start")
    figures = {}
    log(f"campaign: {k} starts of strategy 2 on Ray ...")
    ray_wall, days = _campaign("strategy2:18", plan, "ray")
    figures["campaign_s2_64_s"] = figure(f"campaign: {k} starts of strategy 2 (chi 18)",
                                         [ray_wall], "s", 1, target=None if quick else 60.0,
                                         note=note, days_simulated=days)
    log("campaign: the same in-process ...")
    inline_wall, _ = _campaign("strategy2:18", plan, "inline")
    figures["campaign_ray_overhead"] = figure(
        "campaign: Ray's local executor over in-process", [ray_wall / inline_wall], "ratio", 1,
        target=None if quick else 1.10,
        note=f"the same tasks run in this process one after the other (numba's threads "
             f"over each batch): {inline_wall:.1f} s")
    agent = shipped_agent()
    if agent is None:
        figures["campaign_agent_64_s"] = figure(f"campaign: {k} starts of a shipped agent", [],
                                                "s", 0, note="skipped: no shipped agent")
    else:
        log(f"campaign: {k} starts of {agent} on Ray ...")
        wall, days = _campaign(agent, plan, "ray")
        figures["campaign_agent_64_s"] = figure(
            f"campaign: {k} starts of a shipped agent", [wall], "s", 1,
            target=None if quick else 150.0, note=note + f"; {Path(agent).name}",
            days_simulated=days)
    return figures
