"""Round 45's test (PROTOCOL.md): round 44's question again, the strong-current flight
(equator:45:shield:45) against the shipped flight on designs with C_u I_max in [1, 2), on
six designs drawn for this round, seed 8's 16 starts, with a comparison that is defined
where nothing arrives. The flights are round 44's exploration's (its explore.py). From the
repository root, single-threaded:

    python results/campaigns/midcurrent_r45/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/midcurrent_r45/test.py fly LANE
    python results/campaigns/midcurrent_r45/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import load_round_script, run_round_test

HERE = Path(__file__).parent
explore = load_round_script(HERE.parent / "midcurrent_r44" / "explorations" / "explore.py")
explore.HERE = HERE / "test"
explore.SEED, explore.STARTS, explore.START_SEED = 2075, 16, 8
explore.LANES = {1: ("05", "01", "04"), 2: ("02", "03", "06")}
explore.TITLE = "# Round 45's test: the strong-current flight below C_u I_max 2, again"
DESIGNS = 6


def test_designs() -> list[dict]:
    drawn = draw_designs(DESIGNS, explore.SEED,
                         keep=lambda d: 1.0 <= d["control_authority"] < 2.0)
    for d in drawn:
        d["name"] = "round 45 test " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return explore.HERE / f"{kind}45_{d['name'].split()[-1]}"


explore.designs = test_designs
explore.folder = folder


def design_ratio(strong_rows, shipped_rows, max_days) -> tuple[float | None, str]:
    """PROTOCOL.md's ratio of the strong-current flight S to the shipped flight O on one
    design (below 1: S is better) and how it was formed. Both medians arrive: the ratio of
    median days. Neither arrives: the ratio of the median Lorentz work each removed within
    the day limit, O's over S's (the rate at which the tether deorbits, so the time
    analogue). Only S arrives: S's median over the day limit (a bound, since O's median is
    later). Only O arrives: None, and the rule fails."""
    import numpy as np

    from campaigns.stats import policy_summary

    s = policy_summary(strong_rows)["days_osculating_median"]
    o = policy_summary(shipped_rows)["days_osculating_median"]
    if s is not None and o is not None:
        return s / o, "median days"
    if s is None and o is None:
        def work(rows):
            return float(np.median([-r["lorentz_work"] for r in rows]))
        return work(shipped_rows) / work(strong_rows), "Lorentz work within the day limit"
    if o is None:
        return s / max_days, "only the strong-current flight arrives (bound)"
    return None, "only the shipped flight arrives"


def verdict() -> list[str]:
    """PROTOCOL.md's rule over the test designs: the strong-current flight (i) has no
    tumble, (ii) a geometric mean of design_ratio below 1 with no design where only the
    shipped flight arrives, and (iii) is no later than 1 % after strategy 2 at its best
    stable chi (ratio of medians) on every design that has one."""
    from scipy.stats import gmean

    from campaigns.analysis import best_stable_chi
    from campaigns.stats import policy_summary

    r30 = load_round_script(HERE.parent / "imitation_r30" / "compare.py")
    drawn = test_designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))

    def of(case, policy):
        return [r for r in rows if r["case"] == case and r["policy"] == policy]

    ratios, lines, late, only_shipped, tumbles = [], [], [], [], 0
    for d in drawn:
        case = d["name"]
        flown = {r["policy"] for r in rows if r["case"] == case and
                 r["policy"].endswith("generalist42")}
        other = explore.shipped(d)  # the strong-current flight itself where chi is 45
        if not {explore.STRONG, other} <= flown:
            return [f"{case}: its flights are not complete; no verdict yet"]
        strong = of(case, explore.STRONG)
        tumbles += policy_summary(strong)["tumbles"]
        ratio, how = design_ratio(strong, of(case, other), explore.MAX_DAYS)
        lines.append(f"- {case}: " + ("-" if ratio is None else f"{ratio:.3f}") + f" ({how})")
        if ratio is None:
            only_shipped.append(case)
        else:
            ratios.append(ratio)
        best = best_stable_chi(rows, case)["best"]
        if best is not None:
            s = policy_summary(strong)["days_osculating_median"] or float("inf")
            late_ratio = s / policy_summary(of(case, best))["days_osculating_median"]
            if late_ratio > 1.01:
                late.append(f"{case} {late_ratio:.3f}")
    g = gmean(ratios) if ratios else float("nan")
    passed = tumbles == 0 and not only_shipped and g < 1.0 and not late
    return ["## The rule", "", "The strong-current flight against the shipped flight, by "
            "design (below 1: the strong-current flight is better):", "", *lines, "",
            f"(i) tumbles behind the strong-current flight: {tumbles}; (ii) geometric mean "
            f"of the ratios {g:.3f}, designs where only the shipped flight arrives: "
            f"{', '.join(only_shipped) or 'none'}; (iii) later than 1 % after strategy 2 "
            f"at its best chi: {', '.join(late) or 'none'}. The rule is "
            + ("**adopted**." if passed else "**not adopted**."), ""]


if __name__ == "__main__":
    verdict_text = run_round_test(sys.argv, explore, verdict)
    if verdict_text:
        print(verdict_text)
