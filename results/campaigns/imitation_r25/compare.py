"""Writes heldout.md: round 25's first student on the 12 held-out designs from seed 0's and
seed 1's 32 starts (365 d), flown as the shipped generalist flies
(`equator:45:shield:CHI:RUN`: chi 45 on 04, 05, 08 and 10, round 4's limit elsewhere),
paired:

- seed 0's starts: against strategy 2 at the design's best stable chi and the rigid tether
  (`designs32`: its sweep of chi 5-25 and, on 01 and 07, `designs32_s2wide`'s chi 30-70,
  flown in round 25 because 25 was the widest chi swept and the fastest stable there),
  generalist23's same flight (round 22's `heldout_s0_g23wq45_*`) and, on 10, round 24's
  planner (its 16 starts);
- seed 1's starts: against generalist23's same flight (round 22's `heldout_s1_g23wq45_*`;
  no baseline was flown from them);
- held-out 01 behind chi 40 (`heldout_chi40/`), the limit rule (strategy 2's best stable
  chi, `campaigns.analysis.flight_limit`) on the corrected sweep, flown after the rule's
  flights and not part of the shipping rule: against the same references and the student's
  own flight behind 25 from the same starts.

Ratios as in `tilt_r20/compare.py` (mean paired ratio of days over the starts both reached,
95 % bootstrap). From the repository root:

    python results/campaigns/imitation_r25/compare.py
"""

from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
tilt_r20 = load_round_script(CAMPAIGNS / "tilt_r20" / "compare.py", "tilt_r20_compare")
round10 = tilt_r20.round10

SWEEPS = CAMPAIGNS / "designs32" / "sources"
BASELINES = (SWEEPS / "designs32_baselines", SWEEPS / "designs32_s2wide")
FINE = {"design 07": SWEEPS / "designs32_s2fine07", "design 10": SWEEPS / "designs32_s2fine10"}
"""Strategy 2 at every degree beside the best chi where the switch binds (07: 22-28, 10:
6-11), flown after the held-out flights as a check of the reference's robustness; the
held-out table keeps the reference the rule was written against (BASELINES)."""
GENERALIST23 = tuple(sorted((CAMPAIGNS / "validation_r22" / "heldout").glob(
    "heldout_s0_g23wq45_*")))
GENERALIST23_SEED1 = tuple(sorted((CAMPAIGNS / "validation_r22" / "heldout").glob(
    "heldout_s1_g23wq45_*")))
PLANNER = CAMPAIGNS / "planner_r24" / "heldout_s0_planner_10"


def references(rows, runs):
    case = runs[0]["case"]
    best = best_stable_chi(rows, case)["best"]
    rigid = "rigid" if any(r["policy"] == "rigid" and r["case"] == case for r in rows) \
        else "not flown"
    g23 = next((r["policy"] for r in rows if r["case"] == case and
                "generalist23" in r["policy"]), "not flown")
    planner = next((r["policy"] for r in rows if r["case"] == case and
                    r["policy"].startswith("planner")), "not flown")
    return best, rigid, g23, planner


def best_chi_cell(rows, runs) -> str:
    """Strategy 2's best stable chi on the case and whether its switch binds there."""
    best = best_stable_chi(rows, runs[0]["case"])
    if best["best"] is None:
        return "none stable"
    binds = "binds" if best["switch_binds"] else "does not bind"
    return f"{best['chi_deg']:.0f} (off {100 * best['off_fraction']:.0f} %: {binds})"


def flown_runs(seed: int, folder: str = "heldout") -> list[dict]:
    """The student's runs from a seed's starts (only the folders whose flights finished: a
    campaign writes summary.json at its end, runs.parquet after every task)."""
    folders = sorted(HERE.glob(f"{folder}/heldout_s{seed}_*"))
    return [r for f in folders if (f / "summary.json").exists()
            for r in read_runs(f / "runs.parquet")]


def seed_lines(flown, references_of, *reference_folders, extra=None) -> list[str]:
    """A row per case of the flown runs; extra(rows, runs), if given, adds a last cell."""
    rows = round10.rows_of(*reference_folders) + flown
    label = flown[0]["policy"].rsplit("/", 1)[-1] if flown else "student"
    out = []
    for case in sorted({r["case"] for r in flown}, key=lambda c: (len(c), c)):
        runs = [r for r in flown if r["case"] == case]
        line = round10.line(rows, runs, references_of(rows, runs), label)
        out.append(line if extra is None else f"{line} {extra(rows, runs)} |")
    return out


def generalist23_only(rows, runs):
    case = runs[0]["case"]
    return (next((r["policy"] for r in rows if r["case"] == case and
                  "generalist23" in r["policy"]), "not flown"),)


def behind_25(rows, runs):
    """The references of the chi-40 flight: strategy 2's best, the rigid tether, and the
    student's own flight behind 25 (the rule's) from the same starts."""
    case = runs[0]["case"]
    own = next((r["policy"] for r in rows if r["case"] == case and
                r["policy"].startswith("equator:45:shield:25:")), "not flown")
    if runs[0]["seed"] != 0:
        return (own,)
    best, rigid, _, _ = references(rows, runs)
    return best, rigid, own


def chi40_lines(seed: int) -> list[str]:
    flown = flown_runs(seed, "heldout_chi40")
    if not flown:
        return []
    rows = round10.rows_of(*(BASELINES if seed == 0 else ())) + flown_runs(seed) + flown
    label = flown[0]["policy"].rsplit("/", 1)[-1]
    return [round10.line(rows, flown, behind_25(rows, flown), f"{label} behind 40")]


def fine_lines() -> list[str]:
    """Per design with a finer sweep: the student's paired ratio to strategy 2 at each chi
    near the best (the finer sweep's and the baseline's), seed 0's starts."""
    flown = flown_runs(0)
    out = []
    for case, folder in FINE.items():
        if not (folder / "summary.json").exists():
            continue
        sweep = round10.rows_of(*BASELINES, folder)
        rows = sweep + flown
        runs = [r for r in flown if r["case"] == case]
        chis = sorted({r["parameter"] for r in round10.rows_of(folder)} |
                      {float(best_stable_chi(round10.rows_of(*BASELINES), case)["chi_deg"])})
        best = best_stable_chi(sweep, case)
        for chi in chis:
            spec = f"strategy2:{chi:g}"
            mine = [r for r in sweep if r["case"] == case and r["policy"] == spec]
            s = round10.policy_summary(mine)
            days = s["days_osculating_median"]
            mark = " (fastest stable)" if spec == best["best"] else ""
            out.append(f"| {case} | {chi:g}{mark} | {s['tumbles']} / {s['runs']} | "
                       f"{'-' if days is None else f'{days:.1f}'} | "
                       f"{100 * (1 - s['on_fraction_median']):.0f} % | "
                       f"{s['peak_libration_p95']:.1f} | "
                       f"{round10.cell(rows, runs[0]['policy'], spec, case)} |")
    return out


def main():
    columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
               "ratio to generalist23's flight", "ratio to the planner (16 starts)")
    out = ["# Round 25's first student on the 12 held-out designs (K = 32, 365 d, paired)",
           "", "## Seed 0's starts", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
           " | strategy 2's best stable chi |", "|" + "---|" * (6 + len(columns))]
    out += seed_lines(flown_runs(0), references, *BASELINES, *GENERALIST23, PLANNER,
                      extra=best_chi_cell)
    out += ["", "## Seed 1's starts", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to generalist23's "
            "flight |", "|---|---|---|---|---|---|"]
    out += seed_lines(flown_runs(1), generalist23_only, *GENERALIST23_SEED1)
    out += ["", "## Held-out 01 behind chi 40 (the limit rule on the corrected sweep; after "
            "the rule's flights)", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi | ratio to the rigid tether | ratio to its flight behind 25 |",
            "|---|---|---|---|---|---|---|---|"]
    out += chi40_lines(0)
    out += ["", "Seed 1's starts:", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to its flight "
            "behind 25 |", "|---|---|---|---|---|---|"]
    out += chi40_lines(1)
    out += ["", "## Strategy 2 on a finer grid beside its best chi (after the held-out "
            "flights, a check of the reference)", "",
            "| case | strategy 2's chi | tumbles | median d | off-time | p95 peak [deg] | "
            "the student's ratio to it |", "|---|---|---|---|---|---|---|"]
    out += fine_lines()
    (HERE / "heldout.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
