"""Writes explorations.md: validation round 22's first, generalist23's seed 0 (wide with the
equator cap at 45 on 04, 05, 08 and 10; behind round 4's limit 25 on 01 and 07), from seed
0's 32 starts (365 d), against strategy 2 at the design's best chi, the rigid tether and
the shipped generalist's flight, paired, from the committed run tables (round 20's
comparison, `tilt_r20/compare.py`). The run tables are in `../heldout/`, among the
shipping flights they became part of. From the repository root:

    python results/campaigns/validation_r22/explorations/compare.py
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
FLOWN = HERE.parent / "heldout"
DESIGNS = ("01", "04", "05", "07", "08", "10")
tilt_r20 = load_round_script(CAMPAIGNS / "tilt_r20" / "compare.py", "tilt_r20_compare")


def main():
    columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
               "ratio to the shipped generalist's flight")
    out = ["# Round 22's first, generalist23 seed 0, on held-out designs (K = 32, seed 0, "
           "365 d, paired)", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
           " |", "|" + "---|" * (5 + len(columns))]
    out += tilt_r20.section(tuple(f"heldout_s0_g23wq45_{d}" for d in DESIGNS),
                            (CAMPAIGNS / "designs32" / "sources" / "designs32_baselines",
                             *tilt_r20.SHIPPED_HELDOUT), FLOWN, "generalist23 seed 0")
    (HERE / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()
