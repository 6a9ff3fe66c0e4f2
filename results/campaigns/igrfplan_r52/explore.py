"""Round 52 (PROTOCOL.md; chooses nothing, changes no rule, teaches nothing): the planner's
model with the simulator's own IGRF field along its frozen orbit instead of eq. (20)'s
dipole, behind the polar class's roll cap, on round 51's two exploration designs and their
starts (round 49's test 04, seed 15, the first 8 starts, 365 d; round 36's exploration 11,
seed 5, the first 8, 200 d).

Flown here: ``cap:C:planner:35:30:2:igrf`` (C each design's roll cap, as round 51's).
Compared with round 51's committed rows on the same starts: strategy 2 at its best chi, T
(generalist42's flight) and ``cap:C:planner:35:30`` (the same plan on the dipole).

From the repository root, single-threaded:

    python results/campaigns/igrfplan_r52/explore.py fly LANE    # 1 (test 04) or 2
    python results/campaigns/igrfplan_r52/explore.py compare
"""
import sys
from pathlib import Path

import numpy as np

from campaigns import CampaignSpec, run_campaign
from campaigns.engine import read_runs
from campaigns.execute import _single_threaded
from campaigns.round_scripts import load_round_script
from campaigns.stats import mean_ratio, paired_bootstrap

HERE = Path(__file__).parent
EXPLORE51 = load_round_script(HERE.parent / "frontier_r51" / "explorations" / "explore.py")
COMPARED = ("strategy 2 at CHI", "T (today's flight)", "planner 35 / 30 behind the roll cap")
FLIGHT = "planner 35 / 30 on the IGRF field behind the roll cap (this round)"


def spec(design) -> str:
    return f"cap:{design.cap:g}:planner:35:30:2:igrf"


def folder(design) -> Path:
    return HERE / f"fly52_{design.case.name.replace(' ', '')}"


def fly(lane: int, executor: str = "inline", specs_of=None, folder_of=None):
    """Fly the lane's design: this round's spec, or ``specs_of(design)`` into
    ``folder_of(design)`` (round 53's flights)."""
    specs_of = specs_of or (lambda design: [spec(design)])
    folder_of = folder_of or folder
    _single_threaded()
    for design in EXPLORE51.designs():
        if design.lane != lane:
            continue
        campaign = CampaignSpec(specs_of(design), [design.case], starts=EXPLORE51.STARTS,
                                seed=design.seed, max_days=design.max_days, chunk_size=4,
                                name=folder_of(design).name)
        print(folder_of(design).name, campaign.policies, flush=True)
        run_campaign(campaign, folder_of(design), executor=executor, progress=False,
                     figures=False, resume=True)


def field_gain(runs, dipole_runs) -> str:
    days = {r["start"]: r["days_goal_osculating"] for r in dipole_runs}
    pairs = [(r["days_goal_osculating"], days[r["start"]]) for r in runs]
    mine, theirs = (np.array(v) for v in zip(*pairs))
    if not (np.all(np.isfinite(mine)) and np.all(np.isfinite(theirs))):
        return "not every start arrives in both"
    value, low, high = paired_bootstrap(mine, theirs, mean_ratio)
    return (f"{value:.3f} [{low:.3f}, {high:.3f}] over {len(pairs)} starts, sooner on "
            f"{int(np.sum(mine < theirs))}")


def wall_text(runs) -> str:
    walls = sorted({round(r["task_wall_seconds"]) for r in runs})
    return ", ".join(f"{w} s" for w in walls) + " (4 starts a task, single-threaded, " \
        "two lanes side by side)"


def design_rows(design, by: dict, label: str = "") -> list[str]:
    """The results table's rows of one design: its header, then round 51's ``line`` for
    each flight of ``by`` (name -> rows; strategy 2 and T among them)."""
    rows = [f"| **{design.case.name}** (CHI {design.chi:g}, C {design.cap:g}{label}) "
            "| | | | | | |"]
    return rows + [EXPLORE51.line(name, runs, by["strategy 2 at CHI"],
                                  by["T (today's flight)"]) for name, runs in by.items()]


def compare():
    out = ["# Round 52: the planner on the IGRF field behind the roll cap (chooses nothing)",
           "", f"Round 51's two exploration designs, the first {EXPLORE51.STARTS} starts of "
           "each sweep's seed; ratios are paired means over the starts (bootstrap 95 % "
           "interval against strategy 2 at its best chi, CHI). Every row but this round's is "
           "round 51's, on the same starts.", "",
           "| flight | tumbles | median d | p95 peak [deg] | on-time | ratio to strategy 2 "
           "at CHI [95 % CI] | ratio to T |", "|---|---|---|---|---|---|---|"]
    notes = []
    for design in EXPLORE51.designs():
        old = read_runs(design.folder() / "runs.parquet")
        specs = design.flights()
        by = {name: [r for r in old if r["policy"] == specs[name]] for name in COMPARED}
        by[FLIGHT] = [r for r in read_runs(folder(design) / "runs.parquet")
                      if r["policy"] == spec(design)]
        out += design_rows(design, by)
        notes.append(f"- {design.case.name}: the IGRF field's plan against the dipole's, "
                     f"{field_gain(by[FLIGHT], by[COMPARED[2]])}; its task walls "
                     f"{wall_text(by[FLIGHT])}.")
    out += ["", "Paired ratio of this round's flight to the same plan on the dipole "
            "(round 51's), start by start, with its bootstrap 95 % interval:", "", *notes]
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
