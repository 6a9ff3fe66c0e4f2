"""An exploration after round 47 (chooses nothing; no held-out, test or fresh design flown):
does a cap on the pitch's own energy (``pitch:DEG:``,
``edt_gym.actions.pitch_capped_energy_switch``) make the polar class's flights faster? Over
10 days from 4 starts of four near-polar designs drawn for it (seed 2083) strategy 2 behind
the whole libration's cap let the pitch ride to the cap (38-45 deg) with the roll at 33-37,
and a pitch cap of 15 deg held it at about 20 with 12-30 % more work a day where C_u I_max
is 0.23-0.57; generalist42 behind its flight already held the pitch at 17-32 deg, and the
pitch cap changed its work a day by -3 to +2 %. This asks the same over full deorbits.
From the repository root, single-threaded:

    python results/campaigns/pitchcap_r49/explorations/explore.py sweep LANE   # 1 or 2
    python results/campaigns/pitchcap_r49/explorations/explore.py fly LANE
    python results/campaigns/pitchcap_r49/explorations/explore.py compare

The designs: ``draw_designs(4, 2083)`` of the near-polar moderate-current class
(``campaigns.designs.is_polar_moderate_current``), named "pitchcap 01-04"; seed 14's 8
starts, 365 d; strategy 2 over chi 8-45 and the rigid tether first, then generalist42
behind today's flight (``campaigns.flights.sweep_flight``: the roll cap C at strategy 2's
p95 peak less 1 deg) and behind it with pitch caps of 10, 15 and 20 deg (10 added after
the first flights), and strategy 2 at chi 45 behind the same cap C with and without those
pitch caps.
"""
import statistics
import sys
from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.designs import draw_designs, is_polar_moderate_current
from campaigns.engine import read_runs
from campaigns.flights import sweep_flight
from campaigns.policies import split_cap
from campaigns.round_scripts import lane_command, load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
r44 = load_round_script(CAMPAIGNS / "midcurrent_r44" / "explorations" / "explore.py")
SEED, STARTS, START_SEED = 2083, 8, 14
r44.STARTS, r44.START_SEED = STARTS, START_SEED  # its fly() reads them
PITCH_CAPS_DEG = (10, 15, 20)
LANES = {1: ("01", "04"), 2: ("02", "03")}
TITLE = ("# Exploration after round 47 (chooses nothing): a cap on the pitch's own energy "
         "on the polar class")


def designs() -> list[dict]:
    drawn = draw_designs(4, SEED, is_polar_moderate_current)
    for d in drawn:
        d["name"] = "pitchcap " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return HERE / f"{kind}49_{d['name'].split()[-1]}"


def flights(d) -> list[str]:
    """Today's flight of generalist42 and strategy 2 at chi 45 behind its cap, each alone
    and with the pitch caps."""
    today = sweep_flight(d, read_runs(folder("sweep", d) / "runs.parquet"), rules_round=47)
    law = f"cap:{split_cap(today)[0]}:strategy2:45"
    return [today, law, *(f"pitch:{q}:{p}" for p in (today, law) for q in PITCH_CAPS_DEG)]


def compare():
    r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
    r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
    drawn = designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))
    cases = [d["name"] for d in drawn if any(r["case"] == d["name"] for r in rows)]
    out = [TITLE, "", f"Seed {START_SEED}'s {STARTS} starts, {r44.MAX_DAYS:g} d.", ""]
    out += r36c.design_lines(drawn) + [""] + r36c.sweep_table(rows, cases)
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to today's flight",
                       "median peak pitch / roll [deg]", "strategy 2's best stable chi",
                       "no later than 1 % after strategy 2 (medians)",
                       "switch binds: 10 % sooner and a lower p95 peak"))
    for d in drawn:
        case = d["name"]
        if not (folder("fly", d) / "summary.json").exists():
            continue
        best = best_stable_chi(rows, case)["best"]
        flown = flights(d)
        for policy in flown:
            ref = "-" if policy == flown[0] else flown[0]
            mine = [r for r in rows if r["case"] == case and r["policy"] == policy]
            angles = (f"{statistics.median([r['max_abs_theta_deg'] for r in mine]):.1f} / "
                      f"{statistics.median([r['max_abs_phi_deg'] for r in mine]):.1f}")
            out.append(r30.line(rows, case, policy, (best, ref))[:-1] +
                       f"| {angles} | {r30.best_chi_text(rows, case)} | "
                       f"{r36c.aims(rows, case, policy, best)} |")
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


def main(argv):
    """sweep LANE, fly LANE or compare."""
    command = lane_command(argv, LANES, designs, "explore.py")
    if command is None:
        return compare()
    kind, drawn = command
    for d in drawn:
        r44.fly([r44.SWEEP, "rigid"] if kind == "sweep" else flights(d), d, folder(kind, d))


if __name__ == "__main__":
    main(sys.argv)
