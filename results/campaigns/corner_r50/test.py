"""Round 50's test (PROTOCOL.md): on the polar class's low-current corner (C_u I_max below
0.15) where strategy 2's switch does not bind at its fastest stable chi, generalist42 flies
without the roll cap, ``pitch:20:cap:89:shield:45:AGENT`` (R), against today's (round 49's)
``pitch:20:cap:C:shield:45:AGENT`` (T), on eight corner designs drawn for this round
(``draw_designs(8, 2086)``, named "round 50 test 01-08"), seed 16's 16 starts, 365 d.
Strategy 2 over chi 8-45 and the rigid tether first (``sweep``), then T and R on every design
(``fly``; where the switch binds the rule keeps T, and R there is a reference that chooses
nothing). From the repository root, single-threaded:

    python results/campaigns/corner_r50/test.py sweep LANE    # LANE 1 or 2
    python results/campaigns/corner_r50/test.py fly LANE
    python results/campaigns/corner_r50/test.py compare       # writes test/results.md
"""
import statistics
import sys
from pathlib import Path

from campaigns.analysis import best_chi_peak, best_stable_chi, flight_limit
from campaigns.designs import draw_designs, is_polar_moderate_current
from campaigns.engine import read_runs
from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST, sweep_flight
from campaigns.round_scripts import lane_command, load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r44 = load_round_script(CAMPAIGNS / "midcurrent_r44" / "explorations" / "explore.py")
SEED, STARTS, START_SEED = 2086, 16, 16
r44.STARTS, r44.START_SEED = STARTS, START_SEED  # its fly() reads them
CORNER_AUTHORITY = 0.15
RULE = f"pitch:20:cap:89:shield:45:{SHIPPED_GENERALIST}"
PEAK_BOUND_DEG = 60.0
"""[deg] (vi): R's p95 peak libration stays below a roll whose energy is a pitch's at the
separatrix (``edt_gym.core.libration.ROLL_OF_PITCH_SEPARATRIX_DEG``)."""
LANES = {1: ("04", "03", "02", "07"), 2: ("06", "08", "01", "05")}
TEST = HERE / "test"


def is_corner(d: dict) -> bool:
    return is_polar_moderate_current(d) and d["control_authority"] < CORNER_AUTHORITY


def designs() -> list[dict]:
    drawn = draw_designs(8, SEED, is_corner)
    for d in drawn:
        d["name"] = "round 50 test " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return TEST / f"{kind}50_{d['name'].split()[-1]}"


def sweep_rows(d) -> list[dict]:
    return read_runs(folder("sweep", d) / "runs.parquet")


def binds(d, rows) -> bool:
    """Whether strategy 2's switch binds at its fastest stable chi in the training range of
    limits (taken as binding where it has none: the rule keeps T)."""
    return flight_limit(rows, d["name"], *FLIGHT_LIMIT_RANGE_DEG)["switch_binds"] is not False


def flights(d) -> list[str]:
    """T and R. Where the switch binds R is flown as a reference that chooses nothing (the
    rule keeps T there)."""
    return [sweep_flight(d, sweep_rows(d), rules_round=49), RULE]


def compare() -> str:
    r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
    r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
    r45 = load_round_script(CAMPAIGNS / "midcurrent_r45" / "test.py")
    drawn = designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))
    out = ["# Round 50's test: no roll cap in the polar class's low-current corner where the "
           "switch does not bind", "", f"Seed {START_SEED}'s {STARTS} starts, "
           f"{r44.MAX_DAYS:g} d.", ""]
    out += r36c.design_lines(drawn) + [""] + r36c.sweep_table(
        rows, [d["name"] for d in drawn if (folder("sweep", d) / "summary.json").exists()])
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to the rigid tether",
                       "ratio to today's flight", "median peak pitch / roll [deg]",
                       "strategy 2's best stable chi",
                       "no later than 1 % after strategy 2 (medians)",
                       "switch binds: 10 % sooner and a lower p95 peak"))
    ratios, lines, failed, tumbles, late, high, complete = [], [], [], 0, [], [], True
    for d in drawn:
        case = d["name"]
        if not (folder("fly", d) / "summary.json").exists():
            complete = False
            continue
        best = best_stable_chi(rows, case)["best"]
        flown = flights(d)
        for policy in flown:
            mine = [r for r in rows if r["case"] == case and r["policy"] == policy]
            angles = (f"{statistics.median(r['max_abs_theta_deg'] for r in mine):.1f} / "
                      f"{statistics.median(r['max_abs_phi_deg'] for r in mine):.1f}")
            out.append(r30.line(rows, case, policy,
                                (best, "rigid", "-" if policy == flown[0] else flown[0]))[:-1]
                       + f"| {angles} | {r30.best_chi_text(rows, case)} | "
                       f"{r36c.aims(rows, case, policy, best)} |")
        if binds(d, rows):
            lines.append(f"- {case}: the switch binds; the rule keeps T (R flown as a "
                         "reference)")
            continue
        of = {p: [r for r in rows if r["case"] == case and r["policy"] == p] for p in flown}
        today, rule = flown
        ratio, how = r45.design_ratio(of[rule], of[today], r44.MAX_DAYS)
        s = policy_summary(of[rule])
        tumbles += s["tumbles"]
        on_time = {p: r36c.aims(rows, case, p, best).split(" | ")[0] for p in flown}
        if on_time[rule] == "no" and on_time[today] == "yes":
            late.append(case)
        if s["peak_libration_p95"] >= PEAK_BOUND_DEG:
            high.append(case)
        lines.append(f"- {case}: " + ("-" if ratio is None else f"{ratio:.3f}") + f" ({how}); "
                     f"R's p95 peak {s['peak_libration_p95']:.1f} deg against strategy 2's "
                     f"{best_chi_peak(rows, case):.1f}")
        (failed if ratio is None else ratios).append(case if ratio is None else ratio)
    out += ["", "## The rule", "", "R against T by design (below 1: R is better; round 45's "
            "ratio):", "", *lines, ""]
    if not complete:
        out += ["The flights are not complete; no verdict yet.", ""]
    else:
        from scipy.stats import gmean
        g = gmean(ratios) if ratios else float("nan")
        passed = (len(ratios) + len(failed) >= 2 and tumbles == 0 and not failed
                  and g <= 0.99 and not late and not high)
        out += [f"(i) designs where R differs from T: {len(ratios) + len(failed)} (at least 2 "
                f"needed); (ii) tumbles behind R: {tumbles}; (iii) geometric mean of the "
                f"ratios {g:.3f} (at most 0.99), designs where only T arrives: "
                f"{', '.join(failed) or 'none'}; (iv) R later than 1 % after strategy 2 at "
                f"its best chi where T is not: {', '.join(late) or 'none'}; (v) R's p95 peak "
                f"at or above {PEAK_BOUND_DEG:g} deg: {', '.join(high) or 'none'}. The rule is "
                + ("**adopted**." if passed else "**not adopted**."), ""]
    text = "\n".join(out) + "\n"
    (TEST / "results.md").write_text(text)
    return text


def main(argv):
    """sweep LANE, fly LANE or compare."""
    TEST.mkdir(exist_ok=True)
    command = lane_command(argv, LANES, designs, "test.py")
    if command is None:
        print(compare())
        return
    kind, drawn = command
    for d in drawn:
        r44.fly([r44.SWEEP, "rigid"] if kind == "sweep" else flights(d), d, folder(kind, d))


if __name__ == "__main__":
    main(sys.argv)
