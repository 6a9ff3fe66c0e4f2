"""Writes results.md: round 33's candidate (round 31's in the tilt_wide frame) on the
exploration and the rule's validation (PROTOCOL.md (a) and (b)), paired with round 31's
candidate. From the repository root:

    python results/campaigns/imitation_r33/compare.py

- Exploration (seed 2052's near-polar designs, seed 1's starts 0-3, 3 days): the median
  Lorentz work a day [MJ] and the peak of each flight, beside rounds 30 and 31's.
- (a) Polar validation 10-13 (K = 8, seed 1, 200 d): the candidate behind chi 45 against
  strategy 2 at its fastest stable chi (round 26's `val26_s2`) and round 31's candidate
  (`imitation_r31/sources/val31_polar`).
- (b) Round 22's eleven cases: `agents.validation.validation_scores` over round 31's
  candidate's flights (`val31_*`) and this one's.

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

from pathlib import Path

import numpy as np

from campaigns.analysis import best_stable_chi
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
# round 30's tables and statistics, its ROUND 30 unused here
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py", "compare30")
SOURCES = HERE / "sources"
ROUND31 = CAMPAIGNS / "imitation_r31"
SHARE_OF_STRATEGY2 = 0.90
PEAK_DESIGNS = ("validation 10", "validation 11", "validation 13")


def exploration() -> list[str]:
    rows = r30.runs_of(r30.EXPLORATION, ROUND31 / "explorations" / "explore",
                       HERE / "explorations" / "explore")
    order = ["dagger33", "dagger31", "dagger30", "planner", "generalist25"]
    policies = sorted({r["policy"] for r in rows}, key=lambda p: (
        [name not in p for name in order], p))
    cases = r30.by_design({r["case"] for r in rows})
    out = ["## Exploration (seed 2052's near-polar designs, seed 1's starts 0-3, 3 days)", "",
           "Median Lorentz work a day [MJ] (the peak's largest over the 4 starts [deg]).", "",
           "| flight | " + " | ".join(cases) + " |", "|" + "---|" * (1 + len(cases))]
    for p in policies:
        cells = []
        for c in cases:
            mine = [r for r in rows if r["policy"] == p and r["case"] == c]
            work = np.median([-r["lorentz_work"] / r["days_simulated"] for r in mine]) / 1e6
            peak = max(r["peak_libration_deg"] for r in mine)
            cells.append(f"{work:.3f} ({peak:.1f})")
        out.append(f"| {r30.short(p)} | " + " | ".join(cells) + " |")
    return out + [""]


def validation_polar() -> tuple[list[str], bool | None]:
    flown = r30.runs_of(SOURCES / "val33_polar")
    if not flown:
        return [], None
    previous = r30.runs_of(ROUND31 / "sources" / "val31_polar")
    rows = r30.runs_of(r30.ROUND26 / "val26_s2") + previous + flown
    candidate, before = flown[0]["policy"], previous[0]["policy"]
    cases = r30.by_design({r["case"] for r in flown})
    out = ["## (a) Polar validation designs 10-13 (K = 8, seed 1, 200 d)", ""]
    out += [f"- {c}: strategy 2's fastest stable chi {r30.best_chi_text(rows, c)}"
            for c in cases]
    out += [""] + r30.header(("ratio to strategy 2 at best chi",
                              "ratio to round 31's candidate"))
    best = {c: best_stable_chi(rows, c)["best"] for c in cases}
    for c in cases:
        refs = (best[c], before)
        out += [r30.line(rows, c, candidate, refs), r30.line(rows, c, before, refs)]
        if best[c]:
            out.append(r30.line(rows, c, best[c], refs))
    stable = [c for c in cases if best[c]]
    within = [r for r in rows if r["case"] in stable]
    g_new, _, _ = r30.geometric_mean_days(within, lambda c: candidate)
    g_s2, _, _ = r30.geometric_mean_days(within, lambda c: best[c])
    tumbles = sum(bool(r["tumbled"]) for r in flown)

    def peak(policy, case):
        return policy_summary([r for r in rows if r["policy"] == policy and
                               r["case"] == case])["peak_libration_p95"]

    lower = {c: peak(candidate, c) < peak(before, c) for c in PEAK_DESIGNS}
    passed = tumbles == 0 and g_new <= SHARE_OF_STRATEGY2 * g_s2 and all(lower.values())
    out += ["", f"(a): the candidate {tumbles} / {len(flown)} tumbles; geometric mean over "
            f"{', '.join(stable)} {g_new:.1f} d against {SHARE_OF_STRATEGY2} x strategy 2's "
            f"{g_s2:.1f} = {SHARE_OF_STRATEGY2 * g_s2:.1f}; p95 peak below round 31's on " +
            ", ".join(f"{c.split()[-1]} {'yes' if v else 'no'} ({peak(candidate, c):.1f} "
                      f"against {peak(before, c):.1f})" for c, v in lower.items()) + ": " +
            ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


def validation_others() -> tuple[list[str], bool | None]:
    mine = r30.other_validation_folders(SOURCES, "33")
    if len(mine) < 5:
        return [], None
    return r30.eleven_cases(r30.other_validation_folders(ROUND31 / "sources", "31"), mine,
                            "round 31", lambda policy: "dagger33" in policy)


def main():
    out = ["# Round 33: round 31's candidate taught again in the tilt_wide frame", "",
           "Written by compare.py from the committed run tables.", ""]
    if (HERE / "explorations" / "explore").exists():
        out += exploration()
    polar, passed_a = validation_polar()
    others, passed_b = validation_others()
    out += polar + others
    if passed_a is not None and passed_b is not None:
        out += r30.rule_verdict(passed_a, passed_b)
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
