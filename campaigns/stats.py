"""The statistics of a campaign, computed with scipy.stats.

- ``wilson_interval``: the Wilson score interval of a proportion (tumble probability);
- ``paired_bootstrap``: a statistic of paired samples with its bootstrap confidence
  interval (``scipy.stats.bootstrap(..., paired=True)``, BCa);
- ``median_interval``: the distribution-free interval of a median from order statistics
  (``scipy.stats.quantile_test``), for quantities whose starts are not paired with
  another policy's (strategy 2's off-time at its best chi);
- ``interquartile_mean`` and ``stratified_bootstrap_iqm``: rliable's aggregate across
  training seeds (Agarwal et al., NeurIPS 2021);
- ``summarize``: per case and policy, the distribution of deorbit days, peak libration,
  tumbles and J, and the paired ratio and difference against a reference policy.

Deorbit days of a run that tumbled (or never reached the goal) count as infinite in the
quantiles: a policy that tumbles in more than half of its starts has an infinite median.
The paired statistics use the starts where both policies reached the goal.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from scipy import stats

CONFIDENCE = 0.95


def wilson_interval(successes: int, n: int, confidence: float = CONFIDENCE):
    """(low, high) Wilson score interval of successes / n (scipy's binomtest)."""
    if n <= 0:
        return (math.nan, math.nan)
    ci = stats.binomtest(int(successes), int(n)).proportion_ci(confidence, method="wilson")
    return (float(ci.low), float(ci.high))


def paired_bootstrap(a, b, statistic, confidence: float = CONFIDENCE, n_resamples: int = 9999,
                     seed: int = 0):
    """(value, low, high) of statistic(a, b, axis) over paired samples a, b, with the
    bootstrap interval; the interval is NaN with fewer than 3 pairs or no spread."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    value = float(statistic(a, b, axis=-1)) if a.size else math.nan
    if a.size < 3:
        return (value, math.nan, math.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # degenerate samples give NaN, said below
        res = stats.bootstrap((a, b), statistic, paired=True, vectorized=True,
                              confidence_level=confidence, n_resamples=n_resamples,
                              random_state=np.random.default_rng(seed))
    low, high = float(res.confidence_interval.low), float(res.confidence_interval.high)
    return (value, low, high)


def mean_ratio(a, b, axis=-1):
    """The mean of the paired ratios a / b."""
    return np.mean(a / b, axis=axis)


def mean_difference(a, b, axis=-1):
    """The mean of the paired differences a - b."""
    return np.mean(a - b, axis=axis)


def median_interval(x, confidence: float = CONFIDENCE):
    """(low, high): the exact distribution-free interval of the median of x, two order
    statistics whose binomial coverage is at least ``confidence`` (scipy's
    ``quantile_test``); NaN where there are too few samples for that coverage (fewer than 6
    at 95 %). Raises on a non-finite sample, which has no place in such an interval."""
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ValueError("median_interval: x has a non-finite entry")
    if x.size == 0:
        return (math.nan, math.nan)
    ci = stats.quantile_test(x, q=float(np.median(x)), p=0.5).confidence_interval(confidence)
    return (float(ci.low), float(ci.high))


def interquartile_mean(x, axis=-1):
    """The mean of the middle 50 % (scipy.stats.trim_mean with 25 % cut at each end)."""
    return stats.trim_mean(x, 0.25, axis=axis)


def stratified_bootstrap_iqm(scores, confidence: float = CONFIDENCE, n_resamples: int = 9999,
                             seed: int = 0):
    """(IQM, low, high) of scores (n_seeds, n_tasks) with rliable's stratified bootstrap:
    seeds are resampled with replacement within each task, the IQM taken over all."""
    scores = np.asarray(scores, dtype=float)
    if scores.ndim == 1:
        scores = scores[:, None]
    value = float(interquartile_mean(scores.ravel()))
    n_seeds = scores.shape[0]
    if n_seeds < 2:
        return (value, math.nan, math.nan)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, n_seeds, size=(n_resamples, n_seeds, scores.shape[1]))
    resampled = np.take_along_axis(scores[None, :, :].repeat(n_resamples, 0), idx, axis=1)
    iqms = interquartile_mean(resampled.reshape(n_resamples, -1), axis=1)
    alpha = (1.0 - confidence) / 2.0
    return (value, float(np.quantile(iqms, alpha)), float(np.quantile(iqms, 1.0 - alpha)))


def quantile(x, q):
    """Quantile with infinities allowed (None when undefined)."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return None
    value = float(np.quantile(x, q, method="linear")) if np.all(np.isfinite(x)) else \
        float(np.quantile(np.sort(x), q, method="lower" if q < 0.5 else "higher"))
    return value if math.isfinite(value) else None


def _days(rows, key):
    """Deorbit days with runs that did not reach the goal as infinite."""
    return np.array([r[key] if r[key] == r[key] else math.inf for r in rows], dtype=float)


def policy_summary(rows: list[dict]) -> dict:
    """The distribution of one policy's runs in one case (failed rows excluded)."""
    ok = [r for r in rows if r["status"] == "ok"]
    n = len(ok)
    tumbles = sum(bool(r["tumbled"]) for r in ok)
    days = _days(ok, "days_goal_osculating")
    days_mean = _days(ok, "days_goal_mean")
    peak = np.array([r["peak_libration_deg"] for r in ok], dtype=float)
    lo, hi = wilson_interval(tumbles, n)
    return {
        "runs": n, "failed": len(rows) - n, "tumbles": tumbles,
        "tumble_probability": tumbles / n if n else None,
        "tumble_probability_ci": [lo, hi],
        "not_reached": int(np.sum(~np.isfinite(days))),
        "days_osculating_median": quantile(days, 0.5),
        "days_osculating_p05": quantile(days, 0.05), "days_osculating_p95": quantile(days, 0.95),
        "days_mean_median": quantile(days_mean, 0.5),
        "days_mean_p05": quantile(days_mean, 0.05), "days_mean_p95": quantile(days_mean, 0.95),
        "peak_libration_median": quantile(peak, 0.5), "peak_libration_p95": quantile(peak, 0.95),
        "peak_libration_max": quantile(peak, 1.0),
        "J_median": quantile([r["J"] for r in ok], 0.5),
        "on_fraction_median": quantile([r["on_fraction"] for r in ok], 0.5),
        "wall_seconds_per_run": float(np.mean([r["wall_seconds"] for r in ok])) if ok else None,
    }


def paired_against(rows: list[dict], reference: list[dict], key="days_goal_osculating") -> dict:
    """Paired ratio and difference of deorbit days against the reference's runs on the
    same starts, where both reached the goal."""
    ref = {r["start"]: r for r in reference if r["status"] == "ok"}
    pairs = [(r[key], ref[r["start"]][key]) for r in rows
             if r["status"] == "ok" and r["start"] in ref
             and r[key] == r[key] and ref[r["start"]][key] == ref[r["start"]][key]]
    a = np.array([p[0] for p in pairs])
    b = np.array([p[1] for p in pairs])
    ratio = paired_bootstrap(a, b, mean_ratio)
    diff = paired_bootstrap(a, b, mean_difference)
    return {"pairs": len(pairs), "ratio": ratio[0], "ratio_ci": [ratio[1], ratio[2]],
            "difference_days": diff[0], "difference_ci": [diff[1], diff[2]],
            "faster_fraction": float(np.mean(a < b)) if len(pairs) else None}


def summarize(rows: list[dict], reference: str | None = None) -> dict:
    """{case: {policy: summary (+ "paired" against the reference policy spec)}}."""
    out: dict = {}
    for case in dict.fromkeys(r["case"] for r in rows):
        in_case = [r for r in rows if r["case"] == case]
        policies = list(dict.fromkeys(r["policy"] for r in in_case))
        ref_rows = [r for r in in_case if r["policy"] == reference] if reference else []
        out[case] = {}
        for p in policies:
            mine = [r for r in in_case if r["policy"] == p]
            s = policy_summary(mine)
            s.update(label=mine[0]["label"], family=mine[0]["family"],
                     parameter=mine[0]["parameter"])
            if ref_rows and p != reference:
                s["paired"] = paired_against(mine, ref_rows)
            out[case][p] = s
    return out
