"""An exploration after round 43 (chooses nothing; no held-out, test or fresh design flown):
on four designs drawn for it with C_u I_max in [1, 2), just below the strong-current rule's
threshold (fresh 02, at 1.89, flew behind strategy 2's own chi 8 and only matched it), is
generalist42 faster behind the strong-current flight (equator:45:shield:45) than behind its
shipped flight there (the switch at strategy 2's fastest stable chi)? From the repository
root, single-threaded:

    python results/campaigns/midcurrent_r44/explorations/explore.py sweep LANE   # 1 or 2
    python results/campaigns/midcurrent_r44/explorations/explore.py fly LANE
    python results/campaigns/midcurrent_r44/explorations/explore.py compare

The designs: ``draw_designs(4, 2073)`` of the candidates with C_u I_max in [1, 2), named
"midcurrent 01-04"; seed 5's 8 starts, 365 d; strategy 2 over chi 8-45 and the rigid
tether first.
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.analysis import best_stable_chi
from campaigns.designs import design_case, draw_designs
from campaigns.engine import read_runs
from campaigns.flights import SHIPPED_GENERALIST, sweep_flight
from campaigns.round_scripts import lane_command, load_round_script

HERE = Path(__file__).parent
SEED, STARTS, START_SEED, MAX_DAYS = 2073, 8, 5, 365.0
SWEEP = "strategy2:8,12,16,20,25,30,35,40,45"
STRONG = f"equator:45:shield:45:{SHIPPED_GENERALIST}"
LANES = {1: ("01", "04"), 2: ("02", "03")}
TITLE = ("# Exploration after round 43 (chooses nothing): generalist42 just below the "
         "strong-current rule")


def designs() -> list[dict]:
    drawn = draw_designs(4, SEED, keep=lambda d: 1.0 <= d["control_authority"] < 2.0)
    for d in drawn:
        d["name"] = "midcurrent " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return HERE / f"{kind}44_{d['name'].split()[-1]}"


def fly(policies, d, out):
    spec = CampaignSpec(policies, [design_case(d)], starts=STARTS, seed=START_SEED,
                        max_days=MAX_DAYS, chunk_size=8, name=out.name)
    print(out.name, policies, flush=True)
    run_campaign(spec, out, executor="inline", progress=False, figures=False, resume=True)


def shipped(d) -> str:
    """The flight shipped when rounds 44 and 45 ran (round 44's rules: the strong-current
    flight from C_u I_max 2), read from the design's sweep."""
    return sweep_flight(d, read_runs(folder("sweep", d) / "runs.parquet"), rules_round=44)


def compare():
    r30 = load_round_script(HERE.parents[1] / "imitation_r30" / "compare.py")
    r36c = load_round_script(HERE.parents[1] / "caps_r36" / "compare.py")
    drawn = designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))
    cases = [d["name"] for d in drawn if any(r["case"] == d["name"] for r in rows)]
    out = [TITLE, "", f"Seed {START_SEED}'s {STARTS} starts, {MAX_DAYS:g} d.", ""]
    out += r36c.design_lines(drawn) + [""] + r36c.sweep_table(rows, cases)
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to the shipped flight",
                       "strategy 2's best stable chi"))
    for case in cases:
        best = best_stable_chi(rows, case)["best"]
        flown = sorted({r["policy"] for r in rows if r["case"] == case and
                        r["policy"].endswith("generalist42")}, key=lambda p: p == STRONG)
        for policy in flown:
            ref = "-" if policy == flown[0] else flown[0]
            out.append(r30.line(rows, case, policy, (best, ref))[:-1] +
                       f"| {r30.best_chi_text(rows, case)} |")
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


def main(argv):
    """sweep LANE, fly LANE or compare (round 44's test.py sets this module's designs,
    seeds and folder first)."""
    command = lane_command(argv, LANES, designs, "explore.py")
    if command is None:
        return compare()
    kind, drawn = command
    for d in drawn:
        fly([SWEEP, "rigid"] if kind == "sweep" else sorted({shipped(d), STRONG}), d,
            folder(kind, d))


if __name__ == "__main__":
    main(sys.argv)
