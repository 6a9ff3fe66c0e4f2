"""Round 49's test (PROTOCOL.md): the polar class's flight behind a cap on the pitch's own
energy, ``pitch:Q:cap:C:shield:45``, against today's ``cap:C:shield:45`` (C the roll cap
at strategy 2's p95 peak less 1 deg), on six near-polar moderate-current designs drawn for
this round, seed 15's 16 starts, 365 d (the exploration's flights and tables,
explorations/explore.py). From the repository root, single-threaded:

    python results/campaigns/pitchcap_r49/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/pitchcap_r49/test.py fly LANE
    python results/campaigns/pitchcap_r49/test.py compare       # writes test/results.md
"""
import sys
from pathlib import Path

from campaigns.designs import draw_designs, is_polar_moderate_current
from campaigns.round_scripts import load_round_script, run_round_test

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explorations" / "explore.py")
PITCH_CAP_DEG = 20
"""[deg] the candidate pitch cap (PROTOCOL.md)."""
explore.PITCH_CAPS_DEG = (PITCH_CAP_DEG,)
explore.HERE = HERE / "test"
explore.SEED, explore.STARTS, explore.START_SEED = 2084, 16, 15
explore.r44.STARTS, explore.r44.START_SEED = explore.STARTS, explore.START_SEED
explore.LANES = {1: ("02", "06", "01"), 2: ("04", "03", "05")}
explore.TITLE = "# Round 49's test: a cap on the pitch's own energy on the polar class"


def test_designs() -> list[dict]:
    drawn = draw_designs(6, explore.SEED, is_polar_moderate_current)
    for d in drawn:
        d["name"] = "round 49 test " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return explore.HERE / f"{kind}49_{d['name'].split()[-1]}"


def flights(d) -> list[str]:
    """Today's flight, the rule's, and strategy 2 at chi 45 behind both caps (a
    reference that chooses nothing)."""
    today, law, *capped = explore_flights(d)
    return [today, *capped]


explore_flights = explore.flights
explore.designs, explore.folder, explore.flights = test_designs, folder, flights


def verdict() -> list[str]:
    """PROTOCOL.md's rule: the rule's flight R against today's T over the six test designs,
    (i) no tumble behind R; (ii) a geometric mean of round 45's design ratio of R to T
    (median days; the Lorentz work where neither arrives) at most 1.01, with no design
    where only T arrives; (iii) no design where R is later than 1 % after strategy 2 at its
    best stable chi and T is not; (iv) R's p95 peak below strategy 2's on at least as many
    designs as T's, and the switch-binding aim met behind R on at least as many; and (v)
    R differs from T on at least one design (a ratio off 1 by 0.5 % or more, or another
    verdict in (iii) or (iv))."""
    from scipy.stats import gmean

    from campaigns.analysis import best_chi_peak, best_stable_chi
    from campaigns.stats import policy_summary

    r30 = load_round_script(HERE.parent / "imitation_r30" / "compare.py")
    r36c = load_round_script(HERE.parent / "caps_r36" / "compare.py")
    r45 = load_round_script(HERE.parent / "midcurrent_r45" / "test.py")
    drawn = test_designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))

    def of(case, policy):
        return [r for r in rows if r["case"] == case and r["policy"] == policy]

    ratios, lines, failed, tumbles, differs = [], [], [], 0, False
    late = {"R": [], "T": []}
    lower = {"R": 0, "T": 0}
    met = {"R": 0, "T": 0}
    for d in drawn:
        case = d["name"]
        flown = {r["policy"] for r in rows if r["case"] == case}
        if not flown or not set(flights(d)) <= flown:
            return [f"{case}: its flights are not complete; no verdict yet"]
        today, rule = flights(d)[:2]
        best = best_stable_chi(rows, case)["best"]
        tumbles += policy_summary(of(case, rule))["tumbles"]
        ratio, how = r45.design_ratio(of(case, rule), of(case, today), explore.r44.MAX_DAYS)
        verdicts = {}
        for key, policy in (("R", rule), ("T", today)):
            peak = policy_summary(of(case, policy))["peak_libration_p95"]
            below = best is not None and peak < best_chi_peak(rows, case)
            on_time, binds = r36c.aims(rows, case, policy, best).split(" | ")
            lower[key] += below
            met[key] += binds == "yes"
            if on_time == "no":
                late[key].append(case)
            verdicts[key] = (below, on_time, binds)
        differs |= verdicts["R"] != verdicts["T"] or ratio is None or abs(ratio - 1) >= 0.005
        lines.append(f"- {case}: " + ("-" if ratio is None else f"{ratio:.3f}") + f" ({how}); "
                     f"p95 peak below strategy 2's behind R / T: {verdicts['R'][0]} / "
                     f"{verdicts['T'][0]}")
        if ratio is None:
            failed.append(case)
        else:
            ratios.append(ratio)
    g = gmean(ratios) if ratios else float("nan")
    newly_late = [c for c in late["R"] if c not in late["T"]]
    passed = (tumbles == 0 and not failed and g <= 1.01 and not newly_late and
              lower["R"] >= lower["T"] and met["R"] >= met["T"] and differs)
    return ["## The rule", "", "The rule's flight R against today's T, by design (below 1: R "
            "is better; round 45's ratio):", "", *lines, "",
            f"(i) tumbles behind R: {tumbles}; (ii) geometric mean of the ratios {g:.3f} over "
            f"{len(ratios)} designs, designs where only T arrives: "
            f"{', '.join(failed) or 'none'}; (iii) R later than 1 % after strategy 2 at its "
            f"best chi where T is not: {', '.join(newly_late) or 'none'}; (iv) p95 peak below "
            f"strategy 2's behind R on {lower['R']}, behind T on {lower['T']}; the "
            f"switch-binding aim met behind R on {met['R']}, behind T on {met['T']}; (v) R "
            f"differs from T: {'yes' if differs else 'no'}. The rule is "
            + ("**adopted**." if passed else "**not adopted**."), ""]


if __name__ == "__main__":
    verdict_text = run_round_test(sys.argv, explore, verdict)
    if verdict_text:
        print(verdict_text)
