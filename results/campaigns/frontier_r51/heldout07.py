"""A reference on held-out 07 (chooses nothing, changes no rule): the periodic planner
without the repeat (round 29's ``planner:35:30``, 0.903 of strategy 2's time at chi 24 and a
p95 peak of 38.2 deg against 37.1) flown behind the polar class's roll cap at strategy 2's
p95 peak less 1 deg (``cap:42.9:``, the cap generalist42's flight there has had since round
38). Does the strongest current law in the project, a plan of the most work over two orbits
on a frozen-orbit model with a dipole field, reach "10 % sooner at a lower p95 peak" behind
the same cap, where generalist42's flight is 5.8 % sooner? Round 29 flew 07 the same way as
a reference, on the same starts (seed 0's 32, 365 d).

From the repository root, single-threaded workers (an embedded Ray instance on 127.0.0.1
with the machine's cores, stopped at the end):

    python results/campaigns/frontier_r51/heldout07.py fly
    python results/campaigns/frontier_r51/heldout07.py compare
"""
import sys
from pathlib import Path

import numpy as np

from campaigns import CampaignSpec, run_campaign
from campaigns.analysis import paired_ratios, ratio_cell
from campaigns.designs import design_case, heldout_designs, select_designs
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
SPEC = "cap:42.9:planner:35:30"
FOLDER = HERE / "heldout" / "planner07_cap_s0"
SEED, STARTS, DAYS = 0, 32, 365.0
REFERENCE = "strategy2:24"
COMMITTED = {
    "strategy 2 at chi 24 (its fastest stable; round 29's rows)":
        (CAMPAIGNS / "planner_r29" / "heldout" / "planner07_s0", REFERENCE),
    "planner 35 / 30 behind the switch's cap at 45 (round 29)":
        (CAMPAIGNS / "planner_r29" / "heldout" / "planner07_s0", "planner:35:30"),
    "generalist42's flight (round 49's, today's)":
        (CAMPAIGNS / "pitchcap_r49" / "heldout" / "heldout_s0_d49_07",
         "pitch:20:cap:42.9:shield:45:results/agents/generalist42"),
}


def case():
    (d07,) = select_designs(heldout_designs(), ["07"])
    return design_case(d07)


def fly():
    spec = CampaignSpec([SPEC], [case()], starts=STARTS, seed=SEED, max_days=DAYS,
                        chunk_size=8, name=FOLDER.name)
    run_campaign(spec, FOLDER, executor="ray", progress=False, figures=False, resume=True)


def compare():
    """results.md: every flight on seed 0's starts against strategy 2 at chi 24, paired."""
    flights = {**COMMITTED, "planner 35 / 30 behind the roll cap (this round)": (FOLDER, SPEC)}
    rows = []
    for folder, spec in flights.values():
        rows += [r for r in read_runs(folder / "runs.parquet") if r["policy"] == spec]
    case = rows[0]["case"]
    out = ["# Round 51's reference on held-out 07: the planner behind the roll cap", "",
           f"Written by heldout07.py from the committed run tables (seed {SEED}'s {STARTS} "
           f"starts, {DAYS:g} d); ratios are the mean paired ratio of days with its 95 % "
           "bootstrap interval, then the median and range of the pairs.", "",
           "| flight | spec | tumbles | median d | p95 peak [deg] | on-time | ratio to "
           "strategy 2 at chi 24 [95 % CI] | median ratio, range |", "|" + "---|" * 8]
    for name, (_, spec) in flights.items():
        s = policy_summary([r for r in rows if r["policy"] == spec])
        ratio, spread = "-", "-"
        if spec != REFERENCE:
            ratio = ratio_cell(rows, spec, REFERENCE, case)
            pairs = paired_ratios(rows, spec, REFERENCE, case)
            spread = f"{np.median(pairs):.3f}, {pairs.min():.3f}-{pairs.max():.3f}"
        out.append(f"| {name} | `{spec}` | {s['tumbles']} / {s['runs']} | "
                   f"{s['days_osculating_median']:.1f} | {s['peak_libration_p95']:.1f} | "
                   f"{100 * s['on_fraction_median']:.0f} % | {ratio} | {spread} |")
    out.append("")
    (HERE / "heldout" / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    {"fly": fly, "compare": compare}[sys.argv[1]]()
