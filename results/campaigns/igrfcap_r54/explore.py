"""Round 54 (PROTOCOL.md; chooses nothing, changes no rule, teaches nothing): round 52's
planner on the IGRF field behind the roll cap at strategy 2's p95 peak P
instead of P - 1 (the cap at P: 42.9 on test 04, 40.4 on exploration 11),
on round 51's two exploration designs and their starts. Compared with
round 51's strategy 2 and T and round 52's planner behind the cap at C.

From the repository root, single-threaded:

    python results/campaigns/igrfcap_r54/explore.py fly LANE    # 1 (test 04) or 2
    python results/campaigns/igrfcap_r54/explore.py compare
"""
import math
import sys
from pathlib import Path

from campaigns.engine import read_runs
from campaigns.flights import POLAR_CAP_MARGIN_DEG
from campaigns.round_scripts import load_round_script
from edt_gym.core.libration import pitch_amplitude_of_roll_deg

HERE = Path(__file__).parent
ROUND52 = load_round_script(HERE.parent / "igrfplan_r52" / "explore.py")
EXPLORE51 = ROUND52.EXPLORE51
FLIGHT = "planner 35 / 30 on the IGRF field behind the roll cap at P (this round)"
CAPPED52 = "planner 35 / 30 on the IGRF field behind the roll cap at P - 1 (round 52)"


def cap_at_peak(design) -> float:
    """[deg, to 0.1] the roll cap at strategy 2's p95 peak P itself, P recovered from the
    design's cap C = pitch_amplitude_of_roll_deg(P - POLAR_CAP_MARGIN_DEG)."""
    roll = math.degrees(math.asin(math.sin(math.radians(design.cap)) / math.sqrt(4.0 / 3.0)))
    return round(pitch_amplitude_of_roll_deg(roll + POLAR_CAP_MARGIN_DEG), 1)


def spec(design) -> str:
    return f"cap:{cap_at_peak(design):g}:planner:35:30:2:igrf"


def folder(design) -> Path:
    return HERE / f"fly54_{design.case.name.replace(' ', '')}"


def fly(lane: int, executor: str = "inline"):
    ROUND52.fly(lane, executor, lambda design: [spec(design)], folder)


def compare():
    out = ["# Round 54: the IGRF planner behind the roll cap at strategy 2's peak (chooses "
           "nothing)", "", f"Round 51's two exploration designs, the first "
           f"{EXPLORE51.STARTS} starts of each sweep's seed; ratios are paired means over the "
           "starts (bootstrap 95 % interval against strategy 2 at its best chi, CHI). P is "
           "strategy 2's p95 peak on its sweep, C = P - 1 the roll cap of the polar class.",
           "", "| flight | tumbles | median d | p95 peak [deg] | on-time | ratio to strategy 2 "
           "at CHI [95 % CI] | ratio to T |", "|---|---|---|---|---|---|---|"]
    for design in EXPLORE51.designs():
        old = read_runs(design.folder() / "runs.parquet")
        specs = design.flights()
        by = {name: [r for r in old if r["policy"] == specs[name]]
              for name in ("strategy 2 at CHI", "T (today's flight)")}
        by[CAPPED52] = [r for r in read_runs(ROUND52.folder(design) / "runs.parquet")
                        if r["policy"] == ROUND52.spec(design)]
        by[FLIGHT] = [r for r in read_runs(folder(design) / "runs.parquet")
                      if r["policy"] == spec(design)]
        out += ROUND52.design_rows(design, by, f", cap at P {cap_at_peak(design):g}")
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else ""
    if command == "fly" and len(sys.argv) in (3, 4):
        fly(int(sys.argv[2]), *sys.argv[3:])
    elif command == "compare":
        compare()
    else:
        sys.exit(__doc__)
