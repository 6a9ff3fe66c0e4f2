"""Round 44's test (PROTOCOL.md): the exploration's flights (explorations/explore.py) on
four test designs drawn for the round, seed 6's 16 starts. From the repository root,
single-threaded:

    python results/campaigns/midcurrent_r44/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/midcurrent_r44/test.py fly LANE
    python results/campaigns/midcurrent_r44/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import load_round_script, run_round_test

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explorations" / "explore.py")
explore.HERE = HERE / "test"
explore.SEED, explore.STARTS, explore.START_SEED = 2074, 16, 6
explore.LANES = {1: ("01", "04"), 2: ("02", "03")}
explore.TITLE = "# Round 44's test: the strong-current flight below C_u I_max 2"


def test_designs() -> list[dict]:
    drawn = draw_designs(4, explore.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 2.0)
    for d in drawn:
        d["name"] = "midcurrent test " + d["name"].split()[-1]
    return drawn


explore.designs = test_designs


def verdict() -> list[str]:
    """PROTOCOL.md's rule over the test designs: the strong-current flight (i) has no
    tumble, (ii) a geometric mean of median days below the shipped flight's, and (iii) is
    no later than 1 % after strategy 2 at its best stable chi (ratio of medians) on every
    design that has one."""
    from scipy.stats import gmean

    from campaigns.analysis import best_stable_chi
    from campaigns.stats import policy_summary

    r30 = load_round_script(HERE.parent / "imitation_r30" / "compare.py")
    drawn = test_designs()
    rows = r30.runs_of(*(explore.folder(k, d) for k in ("sweep", "fly") for d in drawn))

    def summary(case, policy):
        return policy_summary([r for r in rows if r["case"] == case and r["policy"] == policy])

    strong, shipped, late, tumbles = [], [], [], 0
    for d in drawn:
        case = d["name"]
        flown = {r["policy"] for r in rows if r["case"] == case and
                 r["policy"].endswith("generalist42")}
        other = explore.shipped(d)  # the strong-current flight itself where chi is 45
        if not {explore.STRONG, other} <= flown:
            return [f"{case}: its flights are not complete; no verdict yet"]
        s, o = summary(case, explore.STRONG), summary(case, other)
        tumbles += s["tumbles"]
        strong.append(s["days_osculating_median"] or float("inf"))
        shipped.append(o["days_osculating_median"] or float("inf"))
        best = best_stable_chi(rows, case)["best"]
        if best is not None:
            ratio = strong[-1] / summary(case, best)["days_osculating_median"]
            if ratio > 1.01:
                late.append(f"{case} {ratio:.3f}")
    g_strong, g_shipped = gmean(strong), gmean(shipped)
    passed = tumbles == 0 and g_strong < g_shipped and not late
    return ["## The rule", "",
            f"(i) tumbles behind the strong-current flight: {tumbles}; (ii) geometric mean of "
            f"median days {g_strong:.2f} against the shipped flight's {g_shipped:.2f}; (iii) "
            "later than 1 % after strategy 2 at its best chi: "
            f"{', '.join(late) or 'none'}. The rule is "
            + ("**adopted**." if passed else "**not adopted**."), ""]


if __name__ == "__main__":
    verdict_text = run_round_test(sys.argv, explore, verdict)
    if verdict_text:
        print(verdict_text)
