"""Writes results.md: round 38's cap at a roll's energy for generalist31 on the polar class
(PROTOCOL.md's rule), its test designs and held-out 07, paired. From the repository root:

    python results/campaigns/rollcap_r38/compare.py

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

import math
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
R36 = CAMPAIGNS / "caps_r36"
HORIZON = 200.0


flights = load_round_script(HERE / "flights.py")  # margins, caps, designs
r36c = load_round_script(R36 / "compare.py")  # aims; its r30: runs_of, line, header
r30 = r36c.r30


ROUND36_TAG = "round 36|"
"""Round 36's flights are read under this prefix: a roll cap can be the same spec as a cap
P + D that round 36 flew from the same starts (exploration 13: P - 2 and P + 2 are both
27.7), and each round's flight is counted once, under its own rule."""


def round36_cap(peak: float) -> str:
    return ROUND36_TAG + flights.r36.cap_spec(round(peak + flights.ROUND36_OFFSET_DEG, 1))


def tagged(rows) -> list[dict]:
    return [{**r, "policy": ROUND36_TAG + r["policy"]} for r in rows
            if r["policy"].startswith("cap:")]


def label(policy: str, peak: float) -> str:
    for m in flights.MARGINS_DEG:
        if policy == flights.r36.cap_spec(flights.roll_cap_deg(peak, m)):
            return f"roll P - {m:g}: cap {policy.split(':')[1]}"
    if policy.removeprefix(ROUND36_TAG) == round36_cap(peak).removeprefix(ROUND36_TAG):
        return f"P + 2 (shipped): cap {policy.split(':')[1]}"
    return r30.short(policy)


def log_days(s) -> float:
    return math.log(min(s["days_osculating_median"] or HORIZON, HORIZON))


def validation() -> tuple[list[str], float | None, bool]:
    cases = flights.r36.validation_cases()
    rows = r30.runs_of(*flights.r36.ROUND26, *sorted((HERE / "validation").glob("val38_*"))) \
        + tagged(r30.runs_of(*sorted((R36 / "validation").glob("val36_*"))))
    flown = [c.name for c, peak in cases if any(
        r["case"] == c.name and
        r["policy"] == flights.r36.cap_spec(flights.roll_cap_deg(peak, flights.MARGINS_DEG[0]))
        for r in rows)]
    if not flown:
        return [], None, False
    out = ["## Validation: round 26's explorations 7-14 (K = 8, seed 5, 200 d)", "",
           "P: strategy 2's p95 peak at its fastest stable chi. The flights: generalist31 behind "
           "the cap at a pure roll's energy of amplitude P - delta (this round) and behind "
           "P + 2 (round 36's, shipped), from the same starts.", ""]
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to P + 2"))
    keys = (*flights.MARGINS_DEG, None)
    tally = {k: {"tumbles": 0, "runs": 0, "below": 0, "logs": []} for k in keys}
    s2_logs = []
    for case, peak in cases:
        if case.name not in flown:
            continue
        best = best_stable_chi(rows, case.name)["best"]
        here = [r for r in rows if r["case"] == case.name]
        s2_logs.append(log_days(policy_summary([r for r in here if r["policy"] == best])))
        out.append(r30.line(rows, case.name, best, ("-", "-"),
                            first=f"{best} (P = {peak:.1f})"))
        specs = {m: flights.r36.cap_spec(flights.roll_cap_deg(peak, m))
                 for m in flights.MARGINS_DEG}
        specs[None] = round36_cap(peak)
        for key in keys:
            s = policy_summary([r for r in here if r["policy"] == specs[key]])
            t = tally[key]
            t["tumbles"] += s["tumbles"]
            t["runs"] += s["runs"]
            t["below"] += s["peak_libration_p95"] < peak
            t["logs"].append(log_days(s))
            out.append(r30.line(rows, case.name, specs[key],
                                (best, "-" if key is None else specs[None]),
                                first=label(specs[key], peak)))
    g_s2 = math.exp(sum(s2_logs) / len(s2_logs))
    out += ["", f"Per flight over the {len(flown)} designs flown (strategy 2's geometric mean "
            f"of median days {g_s2:.1f} d):", "",
            "| cap | tumbles | designs with p95 peak below P | geometric mean [d] | share of "
            "strategy 2's | qualifies |", "|---|---|---|---|---|---|"]
    qualifying, means = [], {}
    for key, t in tally.items():
        means[key] = math.exp(sum(t["logs"]) / len(t["logs"]))
        ok = key is not None and t["tumbles"] == 0 and t["below"] == len(flown) == len(cases)
        if ok:
            qualifying.append(key)
        name = "P + 2 (round 36, shipped)" if key is None else f"roll P - {key:g}"
        out.append(f"| {name} | {t['tumbles']} / {t['runs']} | {t['below']} / {len(flown)} | "
                   f"{means[key]:.1f} | {means[key] / g_s2:.3f} | "
                   f"{'-' if key is None else ('yes' if ok else 'no')} |")
    out.append("")
    if len(flown) < len(cases):
        return out + ["Not every design is flown yet; no choice.", ""], None, False
    chosen = min(qualifying, default=None)
    if chosen is None:
        return out + ["**No margin qualifies; P + 2 stays.**", ""], None, False
    ships = means[chosen] < means[None]
    out += [f"**The margin: {chosen:g} deg** (the smallest qualifying). Its geometric mean is "
            f"{means[chosen] / means[None]:.3f} of P + 2's, so it "
            f"{'replaces P + 2 as the class flight' if ships else 'does not replace P + 2'}.",
            ""]
    return out, chosen, ships


def tested(title, rows, cases_peaks, policies_of, p2_of=round36_cap) -> list[str]:
    out = [title, ""] + r30.header(("ratio to strategy 2 at best chi", "ratio to P + 2",
                                    "strategy 2's best stable chi",
                                    "no later than 1 % after strategy 2 (medians)",
                                    "switch binds: 10 % sooner and a lower p95 peak"))
    for case, peak in cases_peaks:
        best = best_stable_chi(rows, case)["best"]
        for policy in policies_of(case, peak):
            ref = p2_of(peak) if policy != p2_of(peak) else "-"
            text = r30.line(rows, case, policy, (best, ref), first=label(policy, peak))
            out.append(text[:-1] + f"| {r30.best_chi_text(rows, case)} | "
                       f"{r36c.aims(rows, case, policy, best)} |")
    return out + [""]


def peaks_of(rows, cases):
    return [(c, flights.r36.strategy2_peak(rows, c)[1]) for c in cases
            if any(r["case"] == c for r in rows)]


def test_designs(margin) -> list[str]:
    if margin is None:
        return []
    out = []
    new = flights.test_designs()
    names = [d["name"].replace(" ", "") for d in new]
    rows = r30.runs_of(*(HERE / "test" / f"{kind}38_{n}" for kind in ("sweep", "test")
                         for n in names))
    if rows:
        out += ["## New test designs (seed 2046; seed 7's 16 starts, 365 d)", ""]
        cases = [d["name"] for d in new if any(r["case"] == d["name"] for r in rows)]
        out += r36c.design_lines(new) + [""] + r36c.sweep_table(rows, cases)
        flown = [d["name"] for d in new if any(
            r["case"] == d["name"] and r["policy"].startswith("cap:") for r in rows)]
        p2 = lambda p: round36_cap(p).removeprefix(ROUND36_TAG)  # flown in this round  # noqa: E731
        out += tested("### generalist31 on the new test designs", rows, peaks_of(rows, flown),
                      lambda c, p: list(dict.fromkeys(
                          [flights.r36.cap_spec(flights.roll_cap_deg(p, margin)), p2(p)])),
                      p2_of=p2)
    old = [d["name"].replace(" ", "") for d in flights.r36.test_designs()]
    rows = r30.runs_of(*(R36 / "test" / f"sweep36_{n}" for n in old),
                       *(HERE / "test" / f"test38_{n}" for n in old)) + \
        tagged(r30.runs_of(*(R36 / "test" / f"test36_{n}" for n in old)))
    peaks = peaks_of(rows, sorted({r["case"] for r in rows}))
    flown = [(case, peak) for case, peak in peaks if any(
        r["case"] == case and r["policy"] == flights.r36.cap_spec(
            flights.roll_cap_deg(peak, margin)) for r in rows)]
    if flown:
        out += tested("## Round 36's test designs (seed 6's 16 starts, 365 d)", rows, flown,
                      lambda c, p: [flights.r36.cap_spec(flights.roll_cap_deg(p, margin)),
                                    round36_cap(p)])
    return out


def heldout07(margin) -> list[str]:
    if margin is None:
        return []
    out = []
    peak = flights.r36.strategy2_peak(read_runs(flights.r36.SWEEP07 / "runs.parquet"),
                                      "design 07")[1]
    for seed in (0, 1):
        flown = r30.runs_of(HERE / "heldout" / f"heldout_s{seed}_07")
        if not flown:
            continue
        shipped = tagged(r30.runs_of(R36 / "heldout" / f"heldout_s{seed}_07"))
        sweeps = [r for r in r30.runs_of(*r30.SWEEP_FOLDERS) if r["case"] == "design 07"] \
            if seed == 0 else []
        rows = flown + shipped + sweeps
        policies = [flown[0]["policy"], shipped[0]["policy"]]
        title = f"## Held-out 07, seed {seed}'s 32 starts (365 d, P = {peak:.1f})"
        if seed == 0:
            out += tested(title, rows, [("design 07", peak)],
                          lambda c, p, flown_here=policies: flown_here)
        else:
            out += [title, ""] + r30.header(("ratio to P + 2",))
            out += [r30.line(rows, "design 07", p, (policies[1] if p != policies[1] else "-",),
                             first=label(p, peak)) for p in policies] + [""]
    return out


def main():
    out = ["# Round 38: the polar class's cap at a roll's energy", "",
           "Written by compare.py from the committed run tables.", ""]
    table, margin, _ = validation()
    out += table + test_designs(margin) + heldout07(margin)
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
