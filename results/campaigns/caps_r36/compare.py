"""Writes results.md: round 36's cap at strategy 2's peak for generalist31 on the polar
class (PROTOCOL.md's rule), its test designs and held-out 07, paired. From the repository
root:

    python results/campaigns/caps_r36/compare.py

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

import math
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent


r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")  # runs_of, line, header
flights = load_round_script(HERE / "flights.py")  # the designs, offsets and caps flown
HORIZON = 200.0
CAPS34 = CAMPAIGNS / "caps_r34" / "heldout"


def offset_of(policy: str, peak: float) -> float | None:
    """The offset D of a cap:P+D spec on a design whose strategy 2 peak is P; None for the
    shipped cap 35."""
    for d in flights.OFFSETS_DEG:
        if policy == flights.cap_spec(round(peak + d, 1)):
            return d
    return None


def validation() -> tuple[list[str], float | None]:
    cases = flights.validation_cases()
    rows = r30.runs_of(*flights.ROUND26, *sorted((HERE / "validation").glob("val36_*")))
    flown = [c.name for c, _ in cases if any(r["policy"].startswith("cap:") and r["case"] == c.name
                                        for r in rows)]
    if not flown:
        return [], None
    out = ["## Validation: round 26's explorations 7-14 (K = 8, seed 5, 200 d)", "",
           "P: strategy 2's p95 peak at its fastest stable chi; the flights are "
           "generalist31 behind cap P + D and behind the shipped cap 35.", ""]
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to cap 35"))
    per_offset = {d: {"tumbles": 0, "runs": 0, "below": 0, "logs": [], "designs": 0}
                  for d in (*flights.OFFSETS_DEG, None)}
    s2_logs = []
    for case, peak in cases:
        if case.name not in flown:
            continue
        best = best_stable_chi(rows, case.name)["best"]
        shipped = flights.cap_spec(flights.SHIPPED_CAP_DEG)
        s2 = policy_summary([r for r in rows if r["case"] == case.name and r["policy"] == best])
        s2_logs.append(math.log(min(s2["days_osculating_median"] or HORIZON, HORIZON)))
        out.append(r30.line(rows, case.name, best, ("-", "-"),
                            first=f"{best} (P = {peak:.1f})"))
        mine = sorted({r["policy"] for r in rows if r["case"] == case.name and
                       r["policy"].startswith("cap:")},
                      key=lambda p: (offset_of(p, peak) is None, offset_of(p, peak) or 0))
        for policy in mine:
            d = offset_of(policy, peak)
            s = policy_summary([r for r in rows if r["case"] == case.name and
                                r["policy"] == policy])
            tally = per_offset[d]
            tally["tumbles"] += s["tumbles"]
            tally["runs"] += s["runs"]
            tally["below"] += s["peak_libration_p95"] < peak
            tally["designs"] += 1
            tally["logs"].append(math.log(min(s["days_osculating_median"] or HORIZON, HORIZON)))
            label = "cap 35 (shipped)" if d is None else f"cap P + {d:g} = {policy.split(':')[1]}"
            out.append(r30.line(rows, case.name, policy,
                                (best, "-" if d is None else shipped), first=label))
    g_s2 = math.exp(sum(s2_logs) / len(s2_logs))
    out += ["", f"Per offset over the {len(flown)} designs flown (strategy 2's geometric mean "
            f"of median days {g_s2:.1f} d):", "",
            "| cap | tumbles | designs with p95 peak below P | geometric mean [d] | share of "
            "strategy 2's | qualifies |", "|---|---|---|---|---|---|"]
    qualifying = []
    for d, t in per_offset.items():
        if not t["designs"]:
            continue
        g = math.exp(sum(t["logs"]) / len(t["logs"]))
        ok = d is not None and t["tumbles"] == 0 and t["below"] == t["designs"] == len(cases)
        if ok:
            qualifying.append(d)
        out.append(f"| {'35 (shipped)' if d is None else f'P + {d:g}'} | {t['tumbles']} / "
                   f"{t['runs']} | {t['below']} / {t['designs']} | {g:.1f} | {g / g_s2:.3f} | "
                   f"{'-' if d is None else ('yes' if ok else 'no')} |")
    out.append("")
    if len(flown) < len(cases):
        return out + ["Not every design is flown yet; no choice.", ""], None
    chosen = max(qualifying, default=None)
    verdict = "none qualifies; cap 35 stays" if chosen is None else f"{chosen:g} deg"
    out += [f"**The offset: {verdict}** (the largest qualifying).", ""]
    return out, chosen


def aims(rows, case, policy, best) -> str:
    """The aims' two verdicts on a design: no later than 1 % after strategy 2 at its best
    chi (the median of the paired ratio), and where the switch binds 10 % sooner with a
    lower p95 peak."""
    if best is None:
        return "- | -"
    s = policy_summary([r for r in rows if r["case"] == case and r["policy"] == policy])
    ref = policy_summary([r for r in rows if r["case"] == case and r["policy"] == best])
    ratio = s["days_osculating_median"] / ref["days_osculating_median"] \
        if s["days_osculating_median"] and ref["days_osculating_median"] else math.inf
    binds = best_stable_chi(rows, case)["switch_binds"]
    second = "-" if not binds else (
        "yes" if ratio <= 0.90 and s["peak_libration_p95"] < ref["peak_libration_p95"]
        else "no")
    return f"{'yes' if ratio <= 1.01 else 'no'} | {second}"


def tested(title, rows, flown_policies_of, cases) -> list[str]:
    out = [title, ""] + r30.header(("ratio to strategy 2 at best chi",
                                    "strategy 2's best stable chi",
                                    "no later than 1 % after strategy 2 (medians)",
                                    "switch binds: 10 % sooner and a lower p95 peak"))
    for case in cases:
        best = best_stable_chi(rows, case)["best"]
        for policy in flown_policies_of(case):
            text = r30.line(rows, case, policy, (best,))
            out.append(text[:-1] + f"| {r30.best_chi_text(rows, case)} | "
                       f"{aims(rows, case, policy, best)} |")
    return out + [""]


def design_lines(designs) -> list[str]:
    """A bullet per drawn design: its inclination, control authority, sub-satellite and
    rigid-tether estimate."""
    return [f"- {d['name']}: inclination {d['inclination_deg']:.1f} deg, C_u I_max "
            f"{d['control_authority']:.3f}, sub-satellite {d['sub_mass']:.1f} kg, "
            f"rigid-tether estimate {d['estimated_rigid_days']:.1f} d" for d in designs]


def sweep_table(rows, cases) -> list[str]:
    """Strategy 2's sweep on the cases, per chi: median d, p95 peak, tumbles."""
    sweep = sorted({r["policy"] for r in rows if r["policy"].startswith("strategy2:")},
                   key=lambda p: float(p.split(":")[1]))
    out = ["Strategy 2's sweep (median d, p95 peak [deg], tumbles):", "",
           "| case | " + " | ".join(sweep) + " |", "|" + "---|" * (1 + len(sweep))]
    for case in cases:
        cells = []
        for p in sweep:
            s = policy_summary([r for r in rows if r["case"] == case and r["policy"] == p])
            days = s["days_osculating_median"]
            cells.append(f"{'-' if days is None else f'{days:.1f}'}, "
                         f"{s['peak_libration_p95']:.1f}, {s['tumbles']}")
        out.append(f"| {case} | " + " | ".join(cells) + " |")
    return out + [""]


def test_designs() -> list[str]:
    designs = flights.test_designs()
    names = [d["name"].replace(" ", "") for d in designs]
    rows = r30.runs_of(*(HERE / "test" / f"{kind}36_{n}" for kind in ("sweep", "test")
                         for n in names))
    if not rows:
        return []
    cases = [d["name"] for d in designs if any(r["case"] == d["name"] for r in rows)]
    out = ["## Test designs (seed 2045; seed 6's 16 starts, 365 d)", ""]
    out += design_lines(designs) + [""] + sweep_table(rows, cases)
    return out + tested("### generalist31 on the test designs", rows, lambda c: sorted(
        {r["policy"] for r in rows if r["case"] == c and r["policy"].startswith("cap:")},
        key=lambda p: p == flights.cap_spec(flights.SHIPPED_CAP_DEG)), cases)


def heldout07() -> list[str]:
    out = []
    for seed in (0, 1):
        flown = r30.runs_of(HERE / "heldout" / f"heldout_s{seed}_07")
        if not flown:
            continue
        shipped = r30.runs_of(CAPS34 / f"heldout_s{seed}_cap35_07")
        sweeps = [r for r in r30.runs_of(*r30.SWEEP_FOLDERS) if r["case"] == "design 07"] \
            if seed == 0 else []
        rows = flown + shipped + sweeps
        policies = [flown[0]["policy"], shipped[0]["policy"]]
        if seed == 0:
            out += tested(f"## Held-out 07, seed {seed}'s 32 starts (365 d)", rows,
                          lambda c, flown_here=policies: flown_here, ["design 07"])
        else:
            out += [f"## Held-out 07, seed {seed}'s 32 starts (365 d)", ""] + \
                r30.header(("ratio to cap 35 (shipped)",))
            out += [r30.line(rows, "design 07", p, (policies[1] if p != policies[1] else "-",))
                    for p in policies] + [""]
    return out


def main():
    out = ["# Round 36: the polar class's cap at strategy 2's peak", "",
           "Written by compare.py from the committed run tables.", ""]
    table, _ = validation()
    out += table + test_designs() + heldout07()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
