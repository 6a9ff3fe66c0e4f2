"""Round 47's test (PROTOCOL.md): round 46's cap at strategy 2's p95 peak less 3 deg against
the same cap under a ceiling, ``cap:min(P - 3, CEILING_DEG):shield:45``, on eight designs
drawn for this round with C_u I_max in [1, 4), seed 12's 16 starts, 365 d (the
exploration's flights and tables, explorations/explore.py). From the repository root,
single-threaded:

    python results/campaigns/peakceiling_r47/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/peakceiling_r47/test.py fly LANE
    python results/campaigns/peakceiling_r47/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs
from campaigns.round_scripts import lane_command, load_round_script, run_round_test

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explorations" / "explore.py")
r46 = explore.r46
CEILING_DEG = 58.0
"""[deg] the candidate ceiling on the cap (PROTOCOL.md)."""
explore.CEILINGS_DEG = (CEILING_DEG,)
r46.HERE = HERE / "test"
r46.SEED, r46.STARTS, r46.START_SEED = 2081, 16, 12
r46.r44.STARTS, r46.r44.START_SEED = r46.STARTS, r46.START_SEED
r46.LANES = {1: ("05", "04", "01", "02"), 2: ("07", "08", "03", "06")}
r46.TITLE = "# Round 47's test: a ceiling on the cap at strategy 2's peak"


def test_designs() -> list[dict]:
    drawn = draw_designs(8, r46.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 4.0)
    for d in drawn:
        d["name"] = "round 47 test " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return r46.HERE / f"{kind}47_{d['name'].split()[-1]}"


def flights(d) -> list[str]:
    """Round 46's flight and, where P - 3 is above the ceiling, the cap at the ceiling (the
    strong-current flight is not flown: neither rule flies it where strategy 2 has a
    stable chi, and both fly it, alone, where it has none)."""
    flown = explore.flights(d)
    return [p for p in flown if p != r46.STRONG] or flown


explore.designs = r46.designs = test_designs
explore.folder = r46.folder = folder


def main(argv):
    """sweep LANE, fly LANE (the flights of ``flights``) or compare (round 46's tables)."""
    command = lane_command(argv, r46.LANES, test_designs, "test.py")
    if command is None:
        return r46.compare()
    kind, drawn = command
    for d in drawn:
        r46.r44.fly([r46.r44.SWEEP, "rigid"] if kind == "sweep" else flights(d), d,
                    folder(kind, d))


r46.main = main


def verdict() -> list[str]:
    """PROTOCOL.md's rule over the test designs where the two flights differ (P - 3 above
    the ceiling): the ceiling's flight C against round 46's O, (i) no tumble behind C; (ii)
    a geometric mean of round 45's design ratio of C to O at most 1.01, with no design
    where only O arrives; (iii) C no later than 1 % after strategy 2 at its best stable chi
    (ratio of medians) on each; (iv) the switch-binding aim met behind C on at least as
    many as behind O."""
    from scipy.stats import gmean

    from campaigns.analysis import best_stable_chi
    from campaigns.stats import policy_summary

    r30 = load_round_script(HERE.parent / "imitation_r30" / "compare.py")
    r36c = load_round_script(HERE.parent / "caps_r36" / "compare.py")
    r45 = load_round_script(HERE.parent / "midcurrent_r45" / "test.py")
    drawn = test_designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))

    def of(case, policy):
        return [r for r in rows if r["case"] == case and r["policy"] == policy]

    ratios, lines, late, failed, tumbles, met = [], [], [], [], 0, {"C": 0, "O": 0}
    for d in drawn:
        case = d["name"]
        flown = {r["policy"] for r in rows if r["case"] == case}
        if not flown or not set(flights(d)) <= flown:
            return [f"{case}: its flights are not complete; no verdict yet"]
        old = explore.shipped(d, explore.read_runs(folder("sweep", d) / "runs.parquet"))
        (capped,) = [p for p in flights(d) if p != old] or [None]
        if capped is None:
            lines.append(f"- {case}: the rules fly the same ({old.rsplit(':', 1)[0]})")
            continue
        best = best_stable_chi(rows, case)["best"]
        tumbles += policy_summary(of(case, capped))["tumbles"]
        ratio, how = r45.design_ratio(of(case, capped), of(case, old), r46.r44.MAX_DAYS)
        lines.append(f"- {case}: {capped.rsplit(':', 1)[0]} against {old.rsplit(':', 1)[0]}"
                     f" (tumbles {policy_summary(of(case, old))['tumbles']}), " +
                     ("-" if ratio is None else f"{ratio:.3f}") + f" ({how})")
        if ratio is None:
            failed.append(case)
        else:
            ratios.append(ratio)
        for key, policy in (("C", capped), ("O", old)):
            on_time, binds = r36c.aims(rows, case, policy, best).split(" | ")
            met[key] += binds == "yes"
            if key == "C" and on_time != "yes":
                late.append(case)
    if not ratios and not failed:
        return ["## The rule", "", *lines, "", "On no test design do the two rules differ: "
                "no verdict, and the rule is **not adopted**.", ""]
    g = gmean(ratios) if ratios else float("nan")
    passed = tumbles == 0 and not failed and g <= 1.01 and not late and met["C"] >= met["O"]
    return ["## The rule", "", "The ceiling's flight C against round 46's O, by design "
            "(below 1: C is better; round 45's ratio):", "", *lines, "",
            f"(i) tumbles behind C: {tumbles}; (ii) geometric mean of the ratios {g:.3f} over "
            f"{len(ratios)} designs, designs where only O arrives: "
            f"{', '.join(failed) or 'none'}; (iii) C later than 1 % after strategy 2 at its "
            f"best chi: {', '.join(late) or 'none'}; (iv) the switch-binding aim met behind C "
            f"on {met['C']}, behind O on {met['O']}. The rule is "
            + ("**adopted**." if passed else "**not adopted**."), ""]


if __name__ == "__main__":
    verdict_text = run_round_test(sys.argv, r46, verdict)
    if verdict_text:
        print(verdict_text)
