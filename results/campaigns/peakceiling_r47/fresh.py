"""A follow-up of rounds 46-47 (chooses nothing: the rules were fixed before it): round 43's
fresh designs whose flight the caps at strategy 2's peak change, fresh 02 (C_u I_max 1.89)
and fresh 05 (3.08), flown behind round 47's flight (read from round 43's sweep from each
seed's starts), from the same 16 starts of seeds 0 and 1 as round 43's flights, 365 d,
against strategy 2 at its best stable chi, the rigid tether and round 43's flight, paired.
From the repository root, single-threaded:

    python results/campaigns/peakceiling_r47/fresh.py fly SEED    # SEED 0 or 1
    python results/campaigns/peakceiling_r47/fresh.py compare     # writes fresh/results.md
"""
import sys
from pathlib import Path

from campaigns.engine import read_runs
from campaigns.flights import sweep_flight
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
r45 = load_round_script(HERE.parent / "midcurrent_r45" / "fresh02.py")  # its tables
NAMES = ("fresh 02", "fresh 05")
r45.TITLE = ("# A follow-up of rounds 46-47: round 43's fresh 02 and 05 behind round 47's "
             "flight")
r45.SCRIPT, r45.OUT = "fresh.py", HERE / "fresh"


def designs() -> list[dict]:
    return [d for d in r45.r43.fresh_designs() if d["name"] in NAMES]


def folder(d, seed: int) -> Path:
    return r45.OUT / f"fresh47_s{seed}_{d['name'].split()[-1]}"


def flight(d, seed: int) -> str:
    """Round 47's flight on the design, from its sweep from seed's starts."""
    return sweep_flight(d, read_runs(r45.r43.folder("sweep", d, seed) / "runs.parquet"),
                        rules_round=47)


r45.designs, r45.folder, r45.flight = designs, folder, flight

if __name__ == "__main__":
    r45.main(sys.argv)
