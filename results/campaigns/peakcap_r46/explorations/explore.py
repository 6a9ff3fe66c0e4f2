"""An exploration after round 45 (chooses nothing; no held-out, test or fresh design flown):
on strong-current designs (C_u I_max >= 1), behind the strong-current flight
(equator:45:shield:45) generalist42's p95 peak sits far below strategy 2's on some designs
(round 43's fresh 05: 45.7 against 68.0 deg, 7 % sooner) and above it on others (round
45's test 03 and 04: 58 against 53-55, 8 % sooner), and the aim where the switch binds asks
for 10 % sooner at a lower peak. Does an energy cap tied to strategy 2's p95 peak P on the
design, ``cap:P-M:shield:45`` (the cap everywhere, not only near the equator), do better?
From the repository root, single-threaded:

    python results/campaigns/peakcap_r46/explorations/explore.py sweep LANE   # 1 or 2
    python results/campaigns/peakcap_r46/explorations/explore.py fly LANE
    python results/campaigns/peakcap_r46/explorations/explore.py compare

The designs: ``draw_designs(4, 2076)`` of the candidates with C_u I_max >= 1, named
"peakcap 01-04"; seed 9's 8 starts, 365 d; strategy 2 over chi 8-45 and the rigid tether
first (round 44's exploration's flights and tables).
"""
import sys
from pathlib import Path

from campaigns.analysis import best_stable_chi, flight_limit
from campaigns.designs import draw_designs
from campaigns.engine import read_runs
from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST
from campaigns.round_scripts import lane_command, load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
r44 = load_round_script(CAMPAIGNS / "midcurrent_r44" / "explorations" / "explore.py")
SEED, STARTS, START_SEED = 2076, 8, 9
r44.STARTS, r44.START_SEED = STARTS, START_SEED  # its fly() reads them
MARGINS_DEG = (3.0, 12.0)
"""[deg] the caps flown, below strategy 2's p95 peak on the design."""
STRONG = r44.STRONG
LANES = {1: ("01", "02"), 2: ("03", "04")}
RESULTS = "results.md"
TITLE = ("# Exploration after round 45 (chooses nothing): a cap at strategy 2's peak on "
         "strong-current designs")


def designs() -> list[dict]:
    drawn = draw_designs(4, SEED, keep=lambda d: d["control_authority"] >= 1.0)
    for d in drawn:
        d["name"] = "peakcap " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return HERE / f"{kind}46_{d['name'].split()[-1]}"


def peak_caps(d) -> list[str]:
    """The capped flights on the design: the cap M below strategy 2's p95 peak at its
    fastest stable chi in the training range (none where it has none)."""
    rows = read_runs(folder("sweep", d) / "runs.parquet")
    peak = flight_limit(rows, d["name"], *FLIGHT_LIMIT_RANGE_DEG)["peak_p95_deg"]
    if peak is None:
        return []
    return [f"cap:{round(peak - m, 1):g}:shield:45:{SHIPPED_GENERALIST}" for m in MARGINS_DEG]


def compare():
    r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
    r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
    drawn = designs()
    rows = r30.runs_of(*(folder(k, d) for k in ("sweep", "fly") for d in drawn))
    cases = [d["name"] for d in drawn if any(r["case"] == d["name"] for r in rows)]
    out = [TITLE, "", f"Seed {START_SEED}'s {STARTS} starts, {r44.MAX_DAYS:g} d.", ""]
    out += r36c.design_lines(drawn) + [""] + r36c.sweep_table(rows, cases)
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to the strong-current flight",
                       "strategy 2's best stable chi",
                       "no later than 1 % after strategy 2 (medians)",
                       "switch binds: 10 % sooner and a lower p95 peak"))
    for case in cases:
        best = best_stable_chi(rows, case)["best"]
        flown = sorted({r["policy"] for r in rows if r["case"] == case and
                        r["policy"].endswith("generalist42")}, key=lambda p: (p != STRONG, p))
        for policy in flown:
            ref = "-" if policy == STRONG else STRONG
            out.append(r30.line(rows, case, policy, (best, ref))[:-1] +
                       f"| {r30.best_chi_text(rows, case)} | "
                       f"{r36c.aims(rows, case, policy, best)} |")
    (HERE / RESULTS).write_text("\n".join(out) + "\n")
    print("\n".join(out))


def main(argv):
    """sweep LANE, fly LANE or compare."""
    command = lane_command(argv, LANES, designs, "explore.py")
    if command is None:
        return compare()
    kind, drawn = command
    for d in drawn:
        r44.fly([r44.SWEEP, "rigid"] if kind == "sweep" else [STRONG, *peak_caps(d)], d,
                folder(kind, d))


if __name__ == "__main__":
    main(sys.argv)
