"""Writes heldout.md: round 22's first, generalist23's seed 0, flown as the shipped
generalist flies (`equator:45:shield:CHI:RUN`: wide, chi 45, on the strong-current designs
04, 05, 08 and 10; round 4's limit elsewhere), on all 12 held-out designs from seed 0's and
seed 1's 32 starts (365 d), paired:

- seed 0's starts: against strategy 2 at the design's best stable chi and the rigid tether
  (`designs32`) and generalist19's same flight (rounds 14 and 19);
- seed 1's starts: against generalist19's same flight (no baseline was flown from them).

Ratios as in `tilt_r20/compare.py` (mean paired ratio of days, 95 % bootstrap). From the
repository root:

    python results/campaigns/validation_r22/heldout/compare.py
"""

from pathlib import Path

from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
tilt_r20 = load_round_script(CAMPAIGNS / "tilt_r20" / "compare.py", "tilt_r20_compare")
round10 = tilt_r20.round10

G19_SEED1 = (*(CAMPAIGNS / "validation_r19" / "explorations" / f"heldout_s1_g19wq45_{d}"
               for d in tilt_r20.STRONG),
             *(CAMPAIGNS / "validation_r14" / "explorations" / f"heldout_s1_g19s4_{d:02d}"
               for d in range(1, 13) if f"{d:02d}" not in tilt_r20.STRONG))
LABEL = "generalist23 seed 0"


def seed1_lines() -> list[str]:
    flown = [read_runs(f / "runs.parquet") for f in sorted(HERE.glob("heldout_s1_g23wq45_*"))]
    rows = round10.rows_of(*G19_SEED1) + [r for runs in flown for r in runs]
    out = []
    for runs in flown:
        g19 = tilt_r20.shipped(rows, runs[0]["case"]) or "not flown"
        out.append(round10.line(rows, runs, (g19,), LABEL))
    return out


def main():
    columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
               "ratio to generalist19's flight")
    out = ["# Round 22's first, generalist23 seed 0, on the 12 held-out designs (K = 32, "
           "365 d, paired)", "", "## Seed 0's starts", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
           " |", "|" + "---|" * (5 + len(columns))]
    out += tilt_r20.section("heldout_s0_g23wq45_*",
                            (CAMPAIGNS / "designs32" / "sources" / "designs32_baselines",
                             *tilt_r20.SHIPPED_HELDOUT), HERE, LABEL)
    out += ["", "## Seed 1's starts", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to generalist19's "
            "flight |", "|---|---|---|---|---|---|"]
    out += seed1_lines()
    (HERE / "heldout.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
