"""Writes results.md: round 35's equator cap for generalist31 on the strong-current
validation designs (PROTOCOL.md's rule). The rule kept cap 45, so the held-out flights it
would have led to were not flown. From the repository root:

    python results/campaigns/equator_r35/compare.py

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

import math
from pathlib import Path

from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py", "compare30")  # runs_of
CAPS = (45, 50, 55, 60)
SEEDS = (1, 3)
HORIZON = 200.0
"""[d] the validation flights' max_days: a median that does not arrive counts as it."""
TOLERANCE = 0.995
"""The chosen cap's score is at most this share of cap 45's."""
TIE = 0.001
"""A cap within this share of a lower qualifying cap's score loses to it."""
ROUND31 = CAMPAIGNS / "imitation_r31" / "sources"


def flights(cap: int, seed: int) -> list[dict]:
    return r30.runs_of(*(HERE / "validation" / f"val35_cap{cap}_s{seed}_{part}"
                         for part in ("03", "eq")))


def score(cap: int) -> dict | None:
    """Tumbles, runs, the 8 medians (case, seed) and their geometric mean; None until every
    flight of the cap is complete."""
    medians, peaks, tumbles, runs = {}, {}, 0, 0
    for seed in SEEDS:
        rows = flights(cap, seed)
        if len({r["case"] for r in rows}) < 4:
            return None
        for case in sorted({r["case"] for r in rows}):
            s = policy_summary([r for r in rows if r["case"] == case])
            d = s["days_osculating_median"]
            medians[(case, seed)] = HORIZON if d is None else min(d, HORIZON)
            peaks[(case, seed)] = s["peak_libration_p95"]
            tumbles += s["tumbles"]
            runs += s["runs"]
    g = math.exp(sum(math.log(v) for v in medians.values()) / len(medians))
    return {"medians": medians, "peaks": peaks, "tumbles": tumbles, "runs": runs,
            "geometric_mean": g}


def repeat_check() -> list[str]:
    """Cap 45 from seed 1's starts against round 31's flights of the same network."""
    mine = flights(45, 1)
    theirs = [r for r in r30.runs_of(ROUND31 / "val31_chi45", ROUND31 / "val31_chi45e")
              if r["case"] in {r["case"] for r in mine}]
    if not mine or not theirs:
        return []
    key = ("case", "start")
    old = {tuple(r[k] for k in key): r["days_goal_osculating"] for r in theirs}
    same = sum(old.get(tuple(r[k] for k in key)) == r["days_goal_osculating"] for r in mine)
    return [f"Cap 45 from seed 1's starts repeats round 31's flights of the same network "
            f"(`val31_chi45`, `val31_chi45e`) in {same} of {len(mine)} runs, day for day.",
            ""]


def validation() -> tuple[list[str], int | None]:
    scores = {cap: score(cap) for cap in CAPS}
    done = [cap for cap in CAPS if scores[cap] is not None]
    if not done:
        return [], None
    keys = sorted(scores[done[0]]["medians"], key=lambda k: (k[1], k[0]))
    out = ["## The equator cap on validation 03 and 07-09 (K = 8 from seeds 1 and 3, 200 d)",
           "", "Median days per case and start seed (a median that does not arrive counts "
           "as 200 d), p95 peak in brackets.", "",
           "| equator cap [deg] | tumbles | geometric mean [d] | share of cap 45's | " +
           " | ".join(f"{c} (seed {s})" for c, s in keys) + " | qualifies |",
           "|" + "---|" * (5 + len(keys))]
    base = scores[45]
    for cap in CAPS:
        s = scores[cap]
        if s is None:
            out.append(f"| {cap} | not flown | | | " + " | " * len(keys))
            continue
        share = "-" if base is None else f"{s['geometric_mean'] / base['geometric_mean']:.4f}"
        out.append(f"| {cap} | {s['tumbles']} / {s['runs']} | {s['geometric_mean']:.1f} | "
                   f"{share} | " + " | ".join(
                       f"{s['medians'][k]:.1f} ({s['peaks'][k]:.1f})" for k in keys) +
                   f" | {'yes' if s['tumbles'] == 0 else 'no'} |")
    out.append("")
    if len(done) < len(CAPS):
        return out + ["Not every cap is flown yet; no choice.", ""], None
    chosen = 45
    qualifying = [cap for cap in CAPS if scores[cap]["tumbles"] == 0 and cap != 45]
    best = min(qualifying, key=lambda c: (scores[c]["geometric_mean"], c), default=None)
    if best is not None and base["tumbles"] == 0 and \
            scores[best]["geometric_mean"] <= TOLERANCE * base["geometric_mean"]:
        lower = [c for c in qualifying if c < best and scores[c]["geometric_mean"] <=
                 (1 + TIE) * scores[best]["geometric_mean"]]
        chosen = min(lower, default=best)
    out += [f"**The equator cap: {chosen}** (the fastest qualifying cap if at most "
            f"{TOLERANCE} of cap 45's score, the lower of caps within {TIE:.1%} of each "
            "other).", ""]
    return out, chosen


def main():
    out = ["# Round 35: the equator cap for generalist31 on strong-current systems", "",
           "Written by compare.py from the committed run tables.", ""]
    table, _ = validation()
    out += table + repeat_check()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
