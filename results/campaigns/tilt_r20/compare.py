"""Writes tilt.md: round 20's flights of the tilt hold (`tilt`, `baselines.tilt.TiltHold`)
against strategy 2 at the case's best stable chi, the rigid tether and the shipped
generalist's flight, paired, from the committed run tables:

- validation designs and the paper's system (K = 8, seed 1, 200 d): the shipped flight
  (`equator:45:shield:...:generalist19`, validation rounds 18-19) and strategy 2's sweeps
  from the same starts (this round's `sources/val20_s2*`, flown for this table, and round
  18's `limits/val18_s2_sweep`);
- held-out designs (K = 32, seed 0, 365 d): strategy 2's sweep and the rigid tether
  (`designs32`), the shipped flight (round 19's on 04, 05, 08 and 10, round 14's per-design
  flight elsewhere).

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/tilt_r20/compare.py
"""

from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
round10 = load_round_script(CAMPAIGNS / "validation_g16" / "explorations" / "compare.py",
                            "round10_compare")

STRONG = ("04", "05", "08", "10")
"""Held-out designs with C_u I_max >= 2: the shipped generalist flies them wide (round 19)."""
SHIPPED_VALIDATION = (*sorted((CAMPAIGNS / "validation_r19" / "sources").glob("*")),
                      *sorted((CAMPAIGNS / "validation_r18" / "seeds_cap45").glob(
                          "val18_g19wq45s4_*")))
SHIPPED_HELDOUT = (*(CAMPAIGNS / "validation_r19" / "explorations" / f"heldout_s0_g19wq45_{d}"
                     for d in STRONG),
                   *(CAMPAIGNS / "validation_r14" / "explorations" / f"heldout_g19s4_{d:02d}"
                     for d in range(1, 13) if f"{d:02d}" not in STRONG))
STRATEGY2_VALIDATION = (HERE / "sources" / "val20_s2", HERE / "sources" / "val20_s2_paper",
                        CAMPAIGNS / "validation_r18" / "limits" / "val18_s2_sweep")


def shipped(rows, case):
    return next((r["policy"] for r in rows if r["case"] == case and
                 r["policy"].startswith(("equator:45:", "shield:")) and
                 "generalist19" in r["policy"]), None)


def references(rows, runs):
    case = runs[0]["case"]
    best = best_stable_chi(rows, case)["best"]
    rigid = "rigid" if any(r["policy"] == "rigid" and r["case"] == case for r in rows) \
        else "not flown"
    return best, rigid, shipped(rows, case) or "not flown"


def section(pattern, reference_folders, here=HERE, label="tilt hold") -> list[str]:
    """A table row per case of the folders of a flight (a glob under here, or a tuple of
    them; a folder may hold several cases), paired with the reference folders' runs."""
    patterns = (pattern,) if isinstance(pattern, str) else tuple(pattern)
    folders = sorted({f for p in patterns for f in here.glob(p)})
    flown = [r for f in folders for r in read_runs(f / "runs.parquet")]
    rows = round10.rows_of(*reference_folders) + flown
    cases = sorted({r["case"] for r in flown}, key=lambda c: (len(c), c))
    return [round10.line(rows, [r for r in flown if r["case"] == case],
                         references(rows, [r for r in flown if r["case"] == case]), label)
            for case in cases]


def main():
    columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
               "ratio to the shipped generalist's flight")
    head = ("| flight | case | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
            " |", "|" + "---|" * (5 + len(columns)))
    out = ["# Round 20: the tilt hold against strategy 2, the rigid tether and the shipped "
           "generalist (paired)", "",
           "## Validation designs and the paper's system (K = 8, seed 1, 200 d)", "", *head]
    out += section("sources/tilt20_validation*", (*STRATEGY2_VALIDATION, *SHIPPED_VALIDATION))
    out += section("sources/tilt20_paper", (*STRATEGY2_VALIDATION, *SHIPPED_VALIDATION))
    out += ["", "## Held-out designs (K = 32, seed 0, 365 d)", "", *head]
    out += section("sources/tilt20_heldout_s0_*",
                   (CAMPAIGNS / "designs32" / "sources" / "designs32_baselines",
                    *SHIPPED_HELDOUT))
    (HERE / "tilt.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
