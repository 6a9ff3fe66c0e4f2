"""Round 46's test (PROTOCOL.md): the strong-current flight against the cap at strategy 2's
p95 peak less MARGIN_DEG, ``cap:P-M:shield:45``, on six designs drawn for this round, seed
10's 16 starts, 365 d (the exploration's flights and tables, explorations/explore.py). From
the repository root, single-threaded:

    python results/campaigns/peakcap_r46/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/peakcap_r46/test.py fly LANE
    python results/campaigns/peakcap_r46/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import load_round_script, run_round_test

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explorations" / "explore.py")
MARGIN_DEG = 3.0
"""[deg] the candidate cap below strategy 2's p95 peak (PROTOCOL.md)."""
explore.HERE = HERE / "test"
explore.SEED, explore.STARTS, explore.START_SEED = 2079, 16, 10
explore.r44.STARTS, explore.r44.START_SEED = explore.STARTS, explore.START_SEED
explore.MARGINS_DEG = (MARGIN_DEG,)
explore.LANES = {1: ("03", "01", "02"), 2: ("05", "06", "04")}
explore.TITLE = "# Round 46's test: a cap at strategy 2's peak on strong-current designs"


def test_designs() -> list[dict]:
    drawn = draw_designs(6, explore.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 4.0)
    for d in drawn:
        d["name"] = "round 46 test " + d["name"].split()[-1]
    return drawn


explore.designs = test_designs


def verdict() -> list[str]:
    """PROTOCOL.md's rule over the test designs where strategy 2 has a stable chi (where
    the two flights differ): the capped flight C (i) has no tumble, (ii) a geometric mean
    of round 45's design ratio (C against the strong-current flight S) below 1, (iii) is no
    later than 1 % after strategy 2 at its best stable chi (ratio of medians) on each, and
    (iv) meets the switch-binding aim (10 % sooner than strategy 2 at a lower p95 peak) on
    at least as many as S."""
    from scipy.stats import gmean

    from campaigns.analysis import best_stable_chi
    from campaigns.stats import policy_summary

    r30 = load_round_script(HERE.parent / "imitation_r30" / "compare.py")
    r36c = load_round_script(HERE.parent / "caps_r36" / "compare.py")
    r45 = load_round_script(HERE.parent / "midcurrent_r45" / "test.py")
    drawn = test_designs()
    rows = r30.runs_of(*(explore.folder(k, d) for k in ("sweep", "fly") for d in drawn))

    def of(case, policy):
        return [r for r in rows if r["case"] == case and r["policy"] == policy]

    ratios, lines, late, failed, tumbles, met = [], [], [], [], 0, {"C": 0, "S": 0}
    for d in drawn:
        case = d["name"]
        if not any(r["case"] == case for r in rows):
            return [f"{case}: its flights are not complete; no verdict yet"]
        best = best_stable_chi(rows, case)["best"]
        if best is None:
            lines.append(f"- {case}: strategy 2 has no stable chi; the rule flies S there")
            continue
        (capped,) = explore.peak_caps(d)
        if not {capped, explore.STRONG} <= {r["policy"] for r in rows if r["case"] == case}:
            return [f"{case}: its flights are not complete; no verdict yet"]
        tumbles += policy_summary(of(case, capped))["tumbles"]
        ratio, how = r45.design_ratio(of(case, capped), of(case, explore.STRONG),
                                      explore.r44.MAX_DAYS)
        lines.append(f"- {case}: {capped.rsplit(':', 1)[0]}, " +
                     ("-" if ratio is None else f"{ratio:.3f}") + f" ({how})")
        if ratio is None:
            failed.append(case)
        else:
            ratios.append(ratio)
        for key, policy in (("C", capped), ("S", explore.STRONG)):
            on_time, binds = r36c.aims(rows, case, policy, best).split(" | ")
            met[key] += binds == "yes"
            if key == "C" and on_time != "yes":
                late.append(case)
    g = gmean(ratios) if ratios else float("nan")
    passed = (tumbles == 0 and not failed and bool(ratios) and g < 1.0 and not late
              and met["C"] >= met["S"])
    return ["## The rule", "", "The capped flight C against the strong-current flight S, by "
            "design (below 1: C is better; round 45's ratio):", "", *lines, "",
            f"(i) tumbles behind C: {tumbles}; (ii) geometric mean of the ratios {g:.3f} "
            f"over {len(ratios)} designs, designs where only S arrives: "
            f"{', '.join(failed) or 'none'}; (iii) C later than 1 % after strategy 2 at its "
            f"best chi: {', '.join(late) or 'none'}; (iv) the switch-binding aim met behind "
            f"C on {met['C']}, behind S on {met['S']}. The rule is "
            + ("**adopted**." if passed else "**not adopted**."), ""]


if __name__ == "__main__":
    verdict_text = run_round_test(sys.argv, explore, verdict)
    if verdict_text:
        print(verdict_text)
