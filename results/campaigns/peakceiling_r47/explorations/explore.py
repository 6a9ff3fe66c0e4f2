"""An exploration after round 46 (chooses nothing; no held-out, test or fresh design flown):
on held-out 10 (strategy 2's p95 peak P = 69.7 deg) round 46's cap at P - 3 let the
libration run to 76.8 deg, past strategy 2's peak, and was no faster than round 42's flight
behind caps at 45; on two of round 46's explorations with P near 70 the caps from 57 to 68
gave the same days. Does a ceiling on the cap, ``cap:min(P - 3, CEILING):shield:45``, keep
the peak below strategy 2's where P is large without costing time where it is not? From
the repository root, single-threaded:

    python results/campaigns/peakceiling_r47/explorations/explore.py sweep LANE   # 1 or 2
    python results/campaigns/peakceiling_r47/explorations/explore.py fly LANE
    python results/campaigns/peakceiling_r47/explorations/explore.py compare

The designs: ``draw_designs(6, 2080)`` of the candidates with C_u I_max in [1, 4), named
"ceiling 01-06"; seed 11's 8 starts, 365 d; strategy 2 over chi 8-45 and the rigid tether
first, then generalist42 behind the shipped flight (``campaigns.flights.sweep_flight``) and,
where P - 3 is above a ceiling, behind the cap at that ceiling (round 46's exploration's
tables).
"""
import sys
from pathlib import Path

from campaigns.analysis import flight_limit
from campaigns.designs import draw_designs
from campaigns.engine import read_runs
from campaigns.flights import (
    FLIGHT_LIMIT_RANGE_DEG,
    SHIPPED_GENERALIST,
    peak_cap_deg,
    sweep_flight,
)
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
r46 = load_round_script(CAMPAIGNS / "peakcap_r46" / "explorations" / "explore.py")
r46.HERE = HERE
r46.SEED, r46.STARTS, r46.START_SEED = 2080, 8, 11
r46.r44.STARTS, r46.r44.START_SEED = r46.STARTS, r46.START_SEED  # its fly() reads them
r46.LANES = {1: ("02", "04"), 2: ("05", "01", "03", "06")}
r46.TITLE = ("# Exploration after round 46 (chooses nothing): a ceiling on the cap at "
             "strategy 2's peak")
CEILINGS_DEG = (50.0, 58.0)


def designs() -> list[dict]:
    drawn = draw_designs(6, r46.SEED, keep=lambda d: 1.0 <= d["control_authority"] < 4.0)
    for d in drawn:
        d["name"] = "ceiling " + d["name"].split()[-1]
    return drawn


def folder(kind, d) -> Path:
    return HERE / f"{kind}47_{d['name'].split()[-1]}"


def shipped(d, rows) -> str:
    """The flight shipped when round 47 ran: round 46's rules (the cap at P - 3, no
    ceiling), read from strategy 2's sweep rows on the design."""
    return sweep_flight(d, rows, rules_round=46)


def flights(d) -> list[str]:
    """The shipped flight, the strong-current one, and the ceilings below P - 3."""
    rows = read_runs(folder("sweep", d) / "runs.parquet")
    peak = flight_limit(rows, d["name"], *FLIGHT_LIMIT_RANGE_DEG)["peak_p95_deg"]
    ceilings = [] if peak is None else [c for c in CEILINGS_DEG
                                        if c < peak_cap_deg(peak, rules_round=46)]
    return sorted({shipped(d, rows), r46.STRONG,
                   *(f"cap:{c:g}:shield:45:{SHIPPED_GENERALIST}" for c in ceilings)})


r46.designs, r46.folder = designs, folder
r46.peak_caps = lambda d: [p for p in flights(d) if p != r46.STRONG]

if __name__ == "__main__":
    r46.main(sys.argv)
