"""A third exploration after round 49 (chooses nothing; no held-out, test or fresh design
flown), on explore.py's designs and starts: explore2.py found that without the roll cap
(``pitch:20:cap:89:shield:45:AGENT``) generalist42 flies round 36's corner designs in
0.40-0.84 of strategy 2's time at its best chi, with no tumble and the roll at 45-49 deg.
This flies the same without the pitch cap too, ``cap:89:shield:45:AGENT`` (the paper
system's flight, ``campaigns.flights.PAPER_SYSTEM_FLIGHT``), against today's flight and F.
F' flew as F does (its design ratio to today's flight within 0.98-1.01 of F's) with a p95
peak 0.2-6.4 deg higher on the eight designs flown first, and the lanes were stopped
before round 49's test 02 and 06. From the repository root, single-threaded:

    python results/campaigns/corner_r50/explorations/explore3.py fly LANE   # 1 or 2
    python results/campaigns/corner_r50/explorations/explore3.py compare
"""
import sys
from pathlib import Path

from campaigns.flights import PAPER_SYSTEM_FLIGHT, SHIPPED_GENERALIST
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explore.py")
explore2 = load_round_script(HERE / "explore2.py")


def flights(case, sweep_rows) -> list[str]:
    """Today's flight, F' (no roll or pitch cap) and F (explore2.py's, flown there)."""
    today, *_, capped = explore2.flights(case, sweep_rows)
    return [today, f"{PAPER_SYSTEM_FLIGHT}:{SHIPPED_GENERALIST}", capped]


def fly(lane: int):
    """F' alone (today's flight and F are flown)."""
    explore.flights = lambda case, rows: flights(case, rows)[:2]
    explore.fly(lane)


def compare():
    """explore.py's table over today's flight, F' and F (read from explore2.py's folders)."""
    runs_of = explore.runs_of
    capped = [explore2.explore.folder(c) for _, c in explore.flown_cases()]
    explore.flights = flights
    explore.runs_of = lambda *folders: runs_of(*folders, *capped)
    explore.compare()


explore.folder = lambda case: HERE / "explore3" / f"fly50c_{case.name.replace(' ', '')}"
explore.HERE = HERE / "explore3"
explore.TITLE = ("# Exploration after round 49 (chooses nothing): no roll cap, with and "
                 "without the pitch cap, in the polar class's low-current corner")
explore.NAMES = ["today's flight", "F' (neither cap)", "F (no roll cap, pitch cap 20)"]

if __name__ == "__main__":
    explore.HERE.mkdir(exist_ok=True)
    if sys.argv[1:] == ["compare"]:
        compare()
    elif len(sys.argv) == 3 and sys.argv[1] == "fly" and sys.argv[2] in ("1", "2"):
        fly(int(sys.argv[2]))
    else:
        sys.exit("usage: explore3.py fly LANE (1 or 2), or explore3.py compare")
