"""Questions asked of campaign tables: across training seeds (rliable's way), dominance of
a family's front, the 65 deg aim, and each design's best stable strategy-2 limit.

Every function takes run rows (``campaigns.engine.read_runs`` or a ``CampaignResult``'s)
and returns plain dicts, so the reports are JSON.
"""

from __future__ import annotations

import fnmatch
import math

import numpy as np

from campaigns.stats import (
    mean_ratio,
    median_interval,
    paired_bootstrap,
    policy_summary,
    stratified_bootstrap_iqm,
)

SWITCH_BINDS_OFF_FRACTION = 0.05
"""The off-time above which strategy 2's switch binds (the issue's 5 %)."""
_NO_OFF_TIME = {"off_fraction": None, "off_fraction_ci": None, "switch_binds_settled": None}


def _ok(rows, policy, case):
    return {r["start"]: r for r in rows
            if r["policy"] == policy and r["case"] == case and r["status"] == "ok"}


def paired_ratios(rows, policy, reference, case, key="days_goal_osculating") -> np.ndarray:
    """Per shared start (both reached the goal), the policy's deorbit days over the
    reference's."""
    mine, ref = _ok(rows, policy, case), _ok(rows, reference, case)
    out = [mine[k][key] / ref[k][key] for k in sorted(set(mine) & set(ref))
           if mine[k][key] == mine[k][key] and ref[k][key] == ref[k][key]]
    return np.array(out)


def mean_paired_ratio(rows, policy, reference, case) -> tuple[float, float, float] | None:
    """(mean, low, high): the mean over the shared starts of the policy's deorbit days over
    the reference's (``paired_ratios``), with its 95 % paired bootstrap interval; None
    without a shared start that both finished."""
    ratios = paired_ratios(rows, policy, reference, case)
    if not len(ratios):
        return None
    return paired_bootstrap(ratios, np.ones_like(ratios), mean_ratio)


def ratio_cell(rows, policy, reference, case) -> str:
    """``mean_paired_ratio`` as a table cell: 'mean [low, high]', the mean alone where the
    interval is undefined (one shared start), '-' without a shared start."""
    ratio = mean_paired_ratio(rows, policy, reference, case)
    if ratio is None:
        return "-"
    if ratio[1] != ratio[1]:
        return f"{ratio[0]:.3f}"
    return "{:.3f} [{:.3f}, {:.3f}]".format(*ratio)


def across_seeds(rows, groups: dict, references: dict, taus=None) -> dict:
    """Per configuration, across its seeds: each seed's mean paired ratio of deorbit days
    against the case's reference, their interquartile mean with a stratified bootstrap 95 %
    interval (cases are the tasks), and a performance profile (the fraction of all the
    seeds' runs with a ratio at most tau).

    groups: {configuration name: [policy spec of each seed]}; references: {case: spec}.
    """
    taus = np.linspace(0.6, 1.2, 25) if taus is None else np.asarray(taus)
    out = {}
    for name, specs in groups.items():
        per_seed = np.full((len(specs), len(references)), np.nan)
        profile_runs = []
        tumbles = runs = 0
        for i, spec in enumerate(specs):
            for j, (case, ref) in enumerate(references.items()):
                ratios = paired_ratios(rows, spec, ref, case)
                if ratios.size:
                    per_seed[i, j] = float(np.mean(ratios))
                profile_runs += ratios.tolist()
                mine = [r for r in rows if r["policy"] == spec and r["case"] == case
                        and r["status"] == "ok"]
                tumbles += sum(bool(r["tumbled"]) for r in mine)
                runs += len(mine)
        iqm = stratified_bootstrap_iqm(per_seed) if np.all(np.isfinite(per_seed)) \
            else (math.nan, math.nan, math.nan)
        profile = np.array(profile_runs)
        out[name] = {
            "seeds": len(specs), "per_seed_mean_ratio": per_seed.tolist(),
            "cases": list(references), "iqm_ratio": iqm[0], "iqm_ratio_ci": [iqm[1], iqm[2]],
            "tumbles": tumbles, "runs": runs,
            "profile_tau": taus.tolist(),
            "profile_fraction": [float(np.mean(profile <= t)) if profile.size else None
                                 for t in taus]}
    return out


def dominance(summary: dict, baselines=("strategy 2", "strategy 3"), agents=None) -> dict:
    """Per case, for each baseline point (median deorbit days, 95th percentile of peak
    libration): the agent points that are at least as fast with a lower p95 peak.
    agents: the agent families (default every family not a baseline nor the reference)."""
    out = {}
    for case, policies in summary.items():
        points = list(policies.items())
        agent_points = [(p, s) for p, s in points
                        if (agents is None and s["family"] not in (*baselines, "strategy 1",
                                                                    "rigid tether"))
                        or (agents is not None and s["family"] in agents)]
        rows = []
        for p, s in points:
            if s["family"] not in baselines or s["days_osculating_median"] is None:
                continue
            better = [q for q, a in agent_points
                      if a["days_osculating_median"] is not None
                      and a["days_osculating_median"] <= s["days_osculating_median"]
                      and a["peak_libration_p95"] < s["peak_libration_p95"]]
            rows.append({"baseline": p, "label": s["label"],
                         "days": s["days_osculating_median"],
                         "peak_p95": s["peak_libration_p95"], "dominated_by": better})
        out[case] = {"points": rows, "all_dominated": all(r["dominated_by"] for r in rows)}
    return out


def aim_65(rows, agent: str, reference: str, case: str, speedup: float = 0.25,
           lower_peak_share: float = 0.9) -> dict:
    """Issue 11's 65 deg aim for one agent: deorbit at least ``speedup`` sooner than the
    reference (the mean paired ratio at most 1 - speedup, with its interval) and a lower
    peak libration in at least ``lower_peak_share`` of the paired starts, with no tumble
    (a tumbled run is never sooner; the ratio is over the runs that arrived)."""
    mine, ref = _ok(rows, agent, case), _ok(rows, reference, case)
    shared = sorted(set(mine) & set(ref))
    lower = [mine[k]["peak_libration_deg"] < ref[k]["peak_libration_deg"] for k in shared]
    ratios = paired_ratios(rows, agent, reference, case)
    b = np.ones_like(ratios)
    value, lo, hi = paired_bootstrap(ratios, b, mean_ratio)
    share = float(np.mean(lower)) if lower else math.nan
    tumbles = sum(bool(mine[k]["tumbled"]) for k in shared)
    return {"agent": agent, "reference": reference, "case": case, "pairs": len(shared),
            "mean_ratio": value, "ratio_ci": [lo, hi], "lower_peak_share": share,
            "tumbles": tumbles,
            "met": bool(value <= 1.0 - speedup and share >= lower_peak_share
                        and tumbles == 0)}


def _fastest_stable(members: dict) -> tuple:
    """Of members ({spec: its rows}): (median days, spec, summary) of the fastest with no
    tumble and a median start that arrived, or None; the specs that never tumbled; and
    those of them whose median start arrived (both sorted)."""
    stable, untumbled = [], []
    for spec, mine in members.items():
        s = policy_summary(mine)
        if s["runs"] and s["tumbles"] == 0:
            untumbled.append(spec)
            if s["days_osculating_median"] is not None:
                stable.append((s["days_osculating_median"], spec, s))
    return (min(stable) if stable else None), sorted(untumbled), sorted(p for _, p, _ in stable)


def best_stable_chi(rows, case: str, family: str = "strategy 2") -> dict:
    """The family's fastest member (median deorbit days) with no tumble over the case's
    starts; its current's off fraction says whether the switch binds (> 5 %). With none,
    the members that never tumbled but did not arrive in most starts (``untumbled``).
    ``bracketed`` says whether a wider chi than the best was flown: where the best is the
    sweep's widest, a wider one may be faster still, and the sweep has not found the
    boundary."""
    members = {}
    for r in rows:
        if r["case"] == case and r["family"] == family:
            members.setdefault(r["policy"], []).append(r)
    fastest, untumbled, stable = _fastest_stable(members)
    if fastest is None:
        # untumbled: members that never tumbled but whose median start never arrived.
        return {"case": case, "best": None, "stable": [], "untumbled": untumbled}
    days, spec, s = fastest
    off = 1.0 - s["on_fraction_median"]
    chi = members[spec][0]["parameter"]
    flown = [m[0]["parameter"] for m in members.values() if m[0]["parameter"] is not None]
    widest = max(flown, default=chi)
    return {"case": case, "best": spec, "chi_deg": chi, "median_days": days,
            "off_fraction": off, "switch_binds": off > SWITCH_BINDS_OFF_FRACTION,
            "stable": stable, "widest_chi_deg": widest,
            "bracketed": chi is not None and chi < widest}


def best_chi_peak(rows, case: str, family: str = "strategy 2") -> float | None:
    """The p95 peak libration [deg, to 0.1] over the case's starts of the family's fastest
    stable member (``best_stable_chi``); None without one. The shipped generalist's cap on
    the polar class is set from it (``campaigns.flights``, round 36)."""
    return _p95_peak(rows, case, best_stable_chi(rows, case, family)["best"])


def _p95_peak(rows, case: str, policy: str | None) -> float | None:
    """The policy's p95 peak libration [deg, to 0.1] over the case's starts; None for no
    policy."""
    if policy is None:
        return None
    mine = [r for r in rows if r["case"] == case and r["policy"] == policy]
    return round(policy_summary(mine)["peak_libration_p95"], 1)


FALLBACK_LIMIT_DEG = 20.0
"""[deg] the switch limit for a design where strategy 2 tumbles at every chi."""


def flight_limit(rows, case: str, low: float = 0.0, high: float = 90.0,
                 fallback: float = FALLBACK_LIMIT_DEG) -> dict:
    """The switch limit to fly an agent behind on a design, from strategy 2's sweep there
    (the chi in [low, high], an agent's training range): its fastest stable chi
    (``best_stable_chi``); where no chi arrives in most starts but some never tumble, the
    widest of those; ``fallback`` where it tumbles at every chi. Returns {"case",
    "chi_deg", "why", "open", "peak_p95_deg", "switch_binds", "off_fraction",
    "off_fraction_ci", "switch_binds_settled"}: ``peak_p95_deg`` the fastest stable chi's
    p95 peak libration (``best_chi_peak``; None without one), ``switch_binds`` whether its
    current is off more than 5 % of the time (the median over the starts; None without
    one), ``off_fraction_ci`` that median's 95 % interval over the starts
    (``campaigns.stats.median_interval``) and ``switch_binds_settled`` whether the
    interval lies on one side of 5 % (False: another set of starts may well decide the
    binding the other way, and with it the polar corner's flight; ``off_time``), ``open``
    where the fastest stable chi is the widest swept and below ``high``, so that a wider
    chi inside the range may be faster still (on held-out 01, chi 25 was so, and chi 40 is
    2.5 % faster); the limit is then the sweep's widest, and the sweep should go wider."""
    inside = [r for r in rows if r["case"] == case and r["family"] == "strategy 2"
              and r["parameter"] is not None and low <= r["parameter"] <= high]
    if not inside:
        raise ValueError(f"{case}: no strategy 2 run with chi in [{low:g}, {high:g}] deg; "
                         "fly strategy2:CHI,... on the design first")
    best = best_stable_chi(inside, case)
    chi_of = {r["policy"]: float(r["parameter"]) for r in inside}
    if best["best"] is not None:
        found = {"case": case, "chi_deg": best["chi_deg"],
                 # best_chi_peak without a second sweep
                 "peak_p95_deg": _p95_peak(inside, case, best["best"]),
                 "switch_binds": best["switch_binds"], **off_time(inside, case, best)}
        if not best["bracketed"] and best["chi_deg"] < high:
            return {**found, "open": True,
                    "why": f"fastest stable but the widest swept; a wider chi up to "
                           f"{high:g} may be faster, sweep wider"}
        return {**found, "why": "fastest stable", "open": False}
    if best["untumbled"]:
        return {"case": case, "chi_deg": max(chi_of[p] for p in best["untumbled"]),
                "why": "widest never tumbling (none arrives in most starts)", "open": False,
                "peak_p95_deg": None, "switch_binds": None, **_NO_OFF_TIME}
    return {"case": case, "chi_deg": float(fallback), "why": "tumbles at every chi",
            "open": False, "peak_p95_deg": None, "switch_binds": None, **_NO_OFF_TIME}


def off_time(rows, case: str, best: dict) -> dict:
    """{"off_fraction", "off_fraction_ci", "switch_binds_settled"} of ``best_stable_chi``'s
    result ``best`` on the case's rows: its median off-time, that median's 95 % interval
    over the starts (``campaigns.stats.median_interval``; None with too few starts), and
    whether the interval lies on one side of the binding threshold (None without one)."""
    if best.get("best") is None:
        return dict(_NO_OFF_TIME)
    on = [r["on_fraction"] for r in rows if r["case"] == case and r["policy"] == best["best"]
          and r["status"] == "ok"]
    low, high = median_interval([1.0 - x for x in on])
    settled = None if math.isnan(low) else bool(
        low > SWITCH_BINDS_OFF_FRACTION or high <= SWITCH_BINDS_OFF_FRACTION)
    return {"off_fraction": best["off_fraction"],
            "off_fraction_ci": None if math.isnan(low) else [low, high],
            "switch_binds_settled": settled}


def seed_groups(rows) -> dict:
    """{configuration label (family and parameter): [policy specs of its seeds]} of the
    agents among the rows (trained agents: their families are not the baselines')."""
    baselines = ("strategy 1", "strategy 2", "strategy 3", "rigid tether")
    groups: dict = {}
    for r in rows:
        if r["family"] in baselines or r["family"].startswith(baselines):
            continue
        name = r["family"] + (f" {r['parameter']:g}" if r["parameter"] == r["parameter"]
                              and r["parameter"] is not None else "")
        groups.setdefault(name, [])
        if r["policy"] not in groups[name]:
            groups[name].append(r["policy"])
    return groups


BEST_OF = "best:"
"""A generalist pattern's prefix: of the specs it matches in a case, the fastest stable one."""


def generalist_pattern(pattern: str) -> str:
    """The policy pattern of a report's generalist entry (without ``best:``)."""
    return pattern.removeprefix(BEST_OF)


def spec_in_case(rows, pattern: str, case: str) -> str:
    """The policy spec that a generalist's pattern names in a case: the spec itself, or,
    for a pattern with a wildcard (``shield:*:RUN``, the agent flown behind a limit chosen
    per design), the one spec of the case's rows that matches it (the pattern when none
    does). Two matching specs in one case raise ``ValueError``, unless the pattern starts
    with ``best:`` (``best:shield:*:RUN``, the agent behind each limit it was flown at):
    then the fastest with no tumble over the case's starts, by strategy 2's best-chi rule
    (``best_stable_chi``), or, where every one tumbled or none arrived, the one with the
    fewest tumbles and then the smallest median."""
    best_of = pattern.startswith(BEST_OF)
    pattern = generalist_pattern(pattern)
    if not any(c in pattern for c in "*?["):
        return pattern
    members: dict = {}
    for r in rows:
        if r["case"] == case and fnmatch.fnmatchcase(r["policy"], pattern):
            members.setdefault(r["policy"], []).append(r)
    if len(members) > 1 and not best_of:
        raise ValueError(f"generalist {pattern!r} matches {sorted(members)} in {case}; "
                         "valid: a pattern that names one policy per case, or "
                         f"'{BEST_OF}{pattern}' for the fastest stable one")
    if not members:
        return pattern
    fastest, _, _ = _fastest_stable(members)
    if fastest is not None:
        return fastest[1]

    def least_bad(spec):
        s = policy_summary(members[spec])
        days = s["days_osculating_median"]
        return (s["tumbles"], math.inf if days is None else days, spec)
    return min(members, key=least_bad)


def design_report(rows, generalists, cases) -> list[dict]:
    """Per design: strategy 2's best stable chi, whether the switch binds there, and each
    generalist (policy spec, or a pattern naming one spec per design, or ``best:`` and a
    pattern for the fastest stable of those it names: ``spec_in_case``)
    against it and against the rigid tether, paired: tumbles, median days, the mean
    paired ratio with its interval, the 95th percentile of peak libration."""
    out = []
    for case in cases:
        best = best_stable_chi(rows, case)
        entry = {"case": case, **best, "generalists": []}
        ref = best["best"]
        rigid = policy_summary([r for r in rows if r["case"] == case
                                and r["policy"] == "rigid"])
        entry["rigid_median_days"] = rigid["days_osculating_median"]
        if ref is not None:
            entry["best_p95_peak"] = policy_summary(
                [r for r in rows if r["case"] == case and r["policy"] == ref]
            )["peak_libration_p95"]
        for pattern in generalists:
            g = spec_in_case(rows, pattern, case)
            mine = [r for r in rows if r["case"] == case and r["policy"] == g]
            s = policy_summary(mine)
            item = {"policy": g, "runs": s["runs"], "tumbles": s["tumbles"],
                    "median_days": s["days_osculating_median"],
                    "p95_peak": s["peak_libration_p95"]}
            for name, against in (("best_chi", ref), ("rigid", "rigid")):
                if against is None:
                    continue
                ratios = paired_ratios(rows, g, against, case)
                value, lo, hi = paired_bootstrap(ratios, np.ones_like(ratios), mean_ratio)
                item[f"ratio_vs_{name}"] = value
                item[f"ratio_vs_{name}_ci"] = [lo, hi]
            entry["generalists"].append(item)
        out.append(entry)
    return out
