"""An exploration after round 47 (chooses nothing; no held-out, test or fresh design flown):
on round 43's near-polar fresh 02 (94.8 deg, C_u I_max 1.89) round 47's pitch-energy cap at
P - 3 let the p95 peak run 10-13 deg past strategy 2's, as round 38 found for the polar
class, whose cap is a pure roll's energy at P - 1 (``campaigns.flights.polar_cap_deg``). Is
that roll cap better on near-polar strong-current designs? From the repository root,
single-threaded:

    python results/campaigns/polarstrong_r48/explorations/explore.py sweep LANE   # 1 or 2
    python results/campaigns/polarstrong_r48/explorations/explore.py fly LANE
    python results/campaigns/polarstrong_r48/explorations/explore.py compare

The designs: ``draw_designs(4, 2082)`` of the candidates with C_u I_max in [1, 4) within 20
deg of polar, named "polar strong 01-04"; seed 13's 8 starts, 365 d; strategy 2 over chi
8-45 and the rigid tether first, then generalist42 behind today's flight
(``campaigns.flights.sweep_flight``) and, where strategy 2 has a stable chi with a p95 peak
below 61 deg, behind the polar class's roll cap (round 46's exploration's tables).
"""
import sys
from pathlib import Path

from campaigns.analysis import flight_limit
from campaigns.designs import draw_designs
from campaigns.engine import read_runs
from campaigns.flights import (
    FLIGHT_LIMIT_RANGE_DEG,
    POLAR_PEAK_RANGE_DEG,
    SHIPPED_GENERALIST,
    polar_cap_deg,
    sweep_flight,
)
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
r46 = load_round_script(CAMPAIGNS / "peakcap_r46" / "explorations" / "explore.py")
r46.HERE = HERE
r46.SEED, r46.STARTS, r46.START_SEED = 2082, 8, 13
r46.r44.STARTS, r46.r44.START_SEED = r46.STARTS, r46.START_SEED  # its fly() reads them
r46.LANES = {1: ("04", "03"), 2: ("02", "01")}
r46.TITLE = ("# Exploration after round 47 (chooses nothing): the polar class's roll cap on "
             "near-polar strong-current designs")


def designs() -> list[dict]:
    drawn = draw_designs(4, r46.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 4.0
                         and abs(d["inclination_deg"] - 90.0) <= 20.0)
    for d in drawn:
        d["name"] = "polar strong " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return HERE / f"{kind}48_{d['name'].split()[-1]}"


def flights(d) -> list[str]:
    """Today's flight, the strong-current one, and the roll cap where it is defined."""
    rows = read_runs(folder("sweep", d) / "runs.parquet")
    peak = flight_limit(rows, d["name"], *FLIGHT_LIMIT_RANGE_DEG)["peak_p95_deg"]
    low, high = POLAR_PEAK_RANGE_DEG
    roll = [] if peak is None or not low <= peak < high else \
        [f"cap:{polar_cap_deg(peak):g}:shield:45:{SHIPPED_GENERALIST}"]
    return sorted({sweep_flight(d, rows, rules_round=47), r46.STRONG, *roll})


r46.designs, r46.folder = designs, folder
r46.peak_caps = lambda d: [p for p in flights(d) if p != r46.STRONG]

if __name__ == "__main__":
    r46.main(sys.argv)
