"""Writes results.md: a candidate of round 30's line (generalist25 taught planner:35:30 on
near-polar designs) on the exploration, the rule's validation (PROTOCOL.md (a) and (b)) and
the held-out designs, paired. From the repository root:

    python results/campaigns/imitation_r30/compare.py          # round 30
    python results/campaigns/imitation_r30/compare.py 31       # round 31 (imitation_r31/)

A round's folder holds its candidate's flights only (sources/val<R>_*, heldout/,
explorations/explore); the references are the committed folders named below.

- Exploration (seed 2052's near-polar designs, seed 1's starts 0-3, 3 days): the median
  Lorentz work a day [MJ] and the peak of each flight.
- (a) Polar validation 10-13 (K = 8, seed 1, 200 d): the candidate behind chi 45 against
  strategy 2 at its fastest stable chi (round 26's `val26_s2`) and generalist25's shipped
  flight (round 26's `val26_g25_chi*`), with round 26's geometric mean of median days.
- (b) Round 22's eleven cases: `agents.validation.validation_scores` over round 25's
  generalist25 flights (`val25_d25r0s0_*`) and the candidate's.
- Held-out (K = 32, 365 d): seed 0's starts against strategy 2 at the design's best stable
  chi (designs32's sweeps, 07's fine grid included, as rounds 26-29 did), the rigid tether,
  generalist25's shipped flight (round 25's `heldout/`, 01's behind 40) and, on 07, round
  29's planner:35:30; seed 1's against generalist25's.

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

import math
import sys
from pathlib import Path

import numpy as np

from agents.validation import load_validation_runs, validation_scores
from campaigns.analysis import best_stable_chi, ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

CAMPAIGNS = Path(__file__).parent.parent
ROUND = sys.argv[1] if len(sys.argv) > 1 else "30"  # 30, 31 or 31b
HERE = CAMPAIGNS / f"imitation_r{ROUND}"
SOURCES = HERE / "sources"
EXPLORATION = CAMPAIGNS / "imitation_r30" / "explorations" / "explore"
ROUND26 = CAMPAIGNS / "roll_r26" / "sources"
ROUND25 = CAMPAIGNS / "imitation_r25"
SWEEPS = CAMPAIGNS / "designs32" / "sources"
SWEEP_FOLDERS = (SWEEPS / "designs32_baselines", SWEEPS / "designs32_s2wide",
                 SWEEPS / "designs32_s2fine07", SWEEPS / "designs32_s2fine10")
PLANNER07 = CAMPAIGNS / "planner_r29" / "heldout" / "planner07_s0"
HORIZON = 200.0
"""[d] the validation campaigns' max_days: a median that does not arrive counts as it."""
GENERALIST25_GEOMETRIC_MEAN = 100.6
"""[d] generalist25's geometric mean over round 22's eleven cases (round 25's ranking.md),
the bar of (b); recomputed below from the same runs."""
TOLERANCE_B = 1.005


def runs_of(*folders) -> list[dict]:
    """The runs of the folders whose campaign finished (summary.json is written at its end;
    designs32's baseline sweep was committed without one, so a folder named *_baselines is
    read as it is)."""
    return [r for f in folders if (Path(f) / "summary.json").exists()
            or Path(f).name.endswith("_baselines")
            for r in read_runs(Path(f) / "runs.parquet")]


def short(policy: str) -> str:
    head, _, run = policy.rpartition(":")
    return f"{head}:{run.rsplit('/', 1)[-1]}" if "/" in run else policy


def cell(rows, policy, reference, case) -> str:
    if reference is None:
        return "none stable"
    if reference == "-":
        return "-"
    if not any(r["policy"] == reference and r["case"] == case for r in rows):
        return "not flown"
    return ratio_cell(rows, policy, reference, case)


def line(rows, case, policy, references, first=None) -> str:
    s = policy_summary([r for r in rows if r["case"] == case and r["policy"] == policy])
    days = s["days_osculating_median"]
    head = f"| {case} | {first or short(policy)} | "
    return (head + f"{s['tumbles']} / {s['runs']} | {'-' if days is None else f'{days:.1f}'} "
            f"| {s['peak_libration_p95']:.1f} | " +
            " | ".join(cell(rows, policy, ref, case) for ref in references) + " |")


def header(columns) -> list[str]:
    return ["| case | flight | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
            " |", "|" + "---|" * (5 + len(columns))]


def best_chi_text(rows, case) -> str:
    best = best_stable_chi(rows, case)
    if best["best"] is None:
        return "none stable"
    return f"{best['chi_deg']:g} (off {100 * best['off_fraction']:.0f} %)"


def by_design(cases):
    return sorted(cases, key=lambda c: (len(c), c))


def exploration() -> list[str]:
    mine = runs_of(HERE / "explorations" / "explore") if ROUND != "30" else []
    rows = runs_of(EXPLORATION) + mine
    if not rows:
        return []
    order = [f"dagger{ROUND}", "dagger30", "generalist25"]
    policies = sorted({r["policy"] for r in rows}, key=lambda p: (
        [name not in p for name in order], p))
    cases = by_design({r["case"] for r in rows})
    out = ["## Exploration (seed 2052's near-polar designs, seed 1's starts 0-3, 3 days)", "",
           "Median Lorentz work a day [MJ] (the peak's largest over the 4 starts [deg]).", "",
           "| flight | " + " | ".join(cases) + " |", "|" + "---|" * (1 + len(cases))]
    for p in policies:
        cells = []
        for c in cases:
            mine = [r for r in rows if r["policy"] == p and r["case"] == c]
            work = np.median([-r["lorentz_work"] / r["days_simulated"] for r in mine]) / 1e6
            peak = max(r["peak_libration_deg"] for r in mine)
            tumbles = sum(bool(r["tumbled"]) for r in mine)
            cells.append(f"{work:.3f} ({peak:.1f}{', tumbled ' + str(tumbles) if tumbles else ''})")
        out.append(f"| {short(p)} | " + " | ".join(cells) + " |")
    return out + [""]


def geometric_mean_days(rows, policy_of) -> tuple[float, int, int]:
    """Round 26's statistic: (geometric mean of the median days, HORIZON where the median
    does not arrive; tumbles; runs) of the flight policy_of(case) names on each case."""
    logs, tumbles, runs = [], 0, 0
    for case in sorted({r["case"] for r in rows}):
        s = policy_summary([r for r in rows if r["case"] == case and r["policy"] ==
                            policy_of(case)])
        d = s["days_osculating_median"]
        logs.append(math.log(HORIZON if d is None else min(d, HORIZON)))
        tumbles += s["tumbles"]
        runs += s["runs"]
    return math.exp(sum(logs) / len(logs)), tumbles, runs


def validation_polar() -> tuple[list[str], bool | None]:
    flown = runs_of(SOURCES / f"val{ROUND}_polar")
    if not flown:
        return [], None
    rows = runs_of(*sorted(ROUND26.glob("val26_s2")), *sorted(ROUND26.glob("val26_g25_*"))) \
        + flown
    candidate = flown[0]["policy"]
    shipped = {r["case"]: r["policy"] for r in rows if "generalist25" in r["policy"]}
    cases = by_design({r["case"] for r in flown})
    out = ["## (a) Polar validation designs 10-13 (K = 8, seed 1, 200 d)", ""]
    out += [f"- {c}: strategy 2's fastest stable chi {best_chi_text(rows, c)}" for c in cases]
    out += [""] + header(("ratio to strategy 2 at best chi", "ratio to the shipped flight"))
    for c in cases:
        refs = (best_stable_chi(rows, c)["best"], shipped[c])
        out += [line(rows, c, candidate, refs), line(rows, c, shipped[c], refs)]
    g_new, t_new, n_new = geometric_mean_days(rows, lambda c: candidate)
    g_old, t_old, n_old = geometric_mean_days(rows, lambda c: shipped[c])
    passed = t_new == 0 and g_new < g_old
    out += ["", f"(a): the candidate {t_new} / {n_new} tumbles, geometric mean {g_new:.1f} d; "
            f"the shipped flight {t_old} / {n_old}, {g_old:.1f} d: "
            + ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


def eleven_cases(reference_folders, mine, reference, is_candidate) -> tuple[list[str], bool]:
    """(b): the candidate's flights (folders mine) against reference's (reference_folders)
    on round 22's eleven cases: no more tumbles and a geometric mean at most TOLERANCE_B
    times the reference's. is_candidate(policy) tells the two apart."""
    rows, max_days = load_validation_runs(list(reference_folders) + list(mine))
    scores = {("candidate" if is_candidate(s["policy"]) else reference): s
              for s in validation_scores(rows, max_days)}
    cases = sorted(scores["candidate"]["median_days"])
    out = ["## (b) Round 22's eleven cases (K = 8, seed 1, 200 d; round 25's configuration)",
           "", "| flight | tumbles | not arrived | geometric mean [d] | " +
           " | ".join(cases) + " |", "|" + "---|" * (4 + len(cases))]
    for name in ("candidate", reference):
        s = scores[name]
        out.append(f"| {name} | {s['tumbles']} / {s['runs']} | {s['not_arrived']} | "
                   f"{s['geometric_mean_days']:.1f} | " +
                   " | ".join(f"{s['median_days'][c]:.1f}" for c in cases) + " |")
    new, old = scores["candidate"], scores[reference]
    passed = new["tumbles"] <= old["tumbles"] and \
        new["geometric_mean_days"] <= TOLERANCE_B * old["geometric_mean_days"]
    out += ["", f"(b): the candidate {new['tumbles']} tumbles against {old['tumbles']}, "
            f"geometric mean {new['geometric_mean_days']:.2f} d against "
            f"{TOLERANCE_B} x {old['geometric_mean_days']:.2f} = "
            f"{TOLERANCE_B * old['geometric_mean_days']:.2f}: "
            + ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


def other_validation_folders(sources: Path, name: str) -> list[Path]:
    """The finished validation campaigns val{name}_* of sources but the polar one."""
    return [f for f in sorted(sources.glob(f"val{name}_*")) if not f.name.endswith("_polar")
            and (f / "summary.json").exists()]


def validation_others() -> tuple[list[str], bool | None]:
    mine = other_validation_folders(SOURCES, ROUND)
    if len(mine) < 5:
        return [], None
    return eleven_cases(sorted((ROUND25 / "sources").glob("val25_d25r0s0_*")), mine,
                        "generalist25", lambda policy: "dagger25" not in policy)


def rule_verdict(passed_a: bool, passed_b: bool, chooses: bool = True) -> list[str]:
    """The rule's line: (a) and (b), and whether the candidate is chosen (or, for a round
    that chooses nothing, would pass)."""
    chosen = passed_a and passed_b
    verdict = (f"the candidate is {'chosen' if chosen else 'not chosen'}" if chooses else
               f"it {'would pass' if chosen else 'would fail'} round 31's rule (round "
               "31b chooses nothing)")
    return [f"**The rule: (a) {'passes' if passed_a else 'fails'}, (b) "
            f"{'passes' if passed_b else 'fails'}; {verdict}.**", ""]


def shipped_folder(seed: int, number: str) -> Path:
    if number == "01":
        return ROUND25 / "heldout_chi40" / f"heldout_s{seed}_d25r0s0_01_chi40"
    return ROUND25 / "heldout" / f"heldout_s{seed}_d25r0s0_{number}"


def heldout() -> list[str]:
    out = []
    for seed in (0, 1):
        folders = sorted(HERE.glob(f"heldout/heldout_s{seed}_*"))
        flown = runs_of(*folders)
        if not flown:
            continue
        numbers = sorted({r["case"].split()[-1] for r in flown})
        references = runs_of(*(shipped_folder(seed, n) for n in numbers))
        if seed == 0:
            references += [r for r in runs_of(*SWEEP_FOLDERS, PLANNER07)
                           if r["case"].split()[-1] in numbers]
        rows = references + flown
        columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
                   "ratio to generalist25's shipped flight", "ratio to planner:35:30",
                   "strategy 2's best stable chi") \
            if seed == 0 else ("ratio to generalist25's shipped flight",)
        out += [f"## Held-out designs, seed {seed}'s 32 starts (365 d)", ""] + header(columns)
        for case in by_design({r["case"] for r in flown}):
            policy = next(r["policy"] for r in flown if r["case"] == case)
            g25 = next(r["policy"] for r in references if r["case"] == case and
                       "dagger25" in r["policy"])
            if seed == 0:
                planner = "planner:35:30" if case == "design 07" else "-"
                text = line(rows, case, policy,
                            (best_stable_chi(rows, case)["best"], "rigid", g25, planner))
                text = text[:-1] + f"| {best_chi_text(rows, case)} |"
            else:
                text = line(rows, case, policy, (g25,))
            out.append(text)
        out.append("")
    return out


def main():
    out = [f"# Round {ROUND}: generalist25 taught planner:35:30 on near-polar designs", "",
           "Written by compare.py from the committed run tables.", ""]
    out += exploration()
    polar, passed_a = validation_polar()
    others, passed_b = validation_others()
    out += polar + others
    if passed_a is not None and passed_b is not None:
        out += rule_verdict(passed_a, passed_b, chooses=not ROUND.startswith("31b"))
    out += heldout()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
