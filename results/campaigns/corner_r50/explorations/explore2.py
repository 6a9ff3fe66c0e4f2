"""A second exploration after round 49 (chooses nothing; no held-out, test or fresh design
flown), on explore.py's designs and starts: explore.py found that behind the shield at
strategy 2's own chi generalist42 flies as strategy 2 there behind the same caps (the same
median days on round 36's first four corner designs) and gives up its gain at chi 45 (4-27 %
of today's time there). Where it still misses
the 1 % aim (pitchcap 03, round 36's exploration 13, round 49's test 02) it rides the roll at
the polar cap and its current is on less of the time than strategy 2's (0.88 against 0.95 on
pitchcap 03). So this asks whether a higher roll cap, or none, makes up the time:
- E1 and E3, the roll cap at strategy 2's p95 peak P plus 1 and 3 deg (today's is at P - 1):
  ``pitch:20:cap:C':shield:45:AGENT``, C' the pitch amplitude with a P + 1 or P + 3 deg
  roll's energy (``edt_gym.core.libration.pitch_amplitude_of_roll_deg``);
- F, no roll cap (the cap at 89 deg, which lifts the training's caps as on the paper's
  system), the pitch cap kept: ``pitch:20:cap:89:shield:45:AGENT``.

From the repository root, single-threaded:

    python results/campaigns/corner_r50/explorations/explore2.py fly LANE   # 1 or 2
    python results/campaigns/corner_r50/explorations/explore2.py compare
"""
import sys
from pathlib import Path

from campaigns.analysis import flight_limit
from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST
from campaigns.round_scripts import load_round_script
from edt_gym.core.libration import pitch_amplitude_of_roll_deg

HERE = Path(__file__).parent
explore = load_round_script(HERE / "explore.py")
ROLL_OFFSETS_DEG = (1, 3)


def flights(case, sweep_rows) -> list[str]:
    """Today's flight, E1, E3 and F."""
    peak = flight_limit(sweep_rows, case.name, *FLIGHT_LIMIT_RANGE_DEG)["peak_p95_deg"]
    today = explore_flights(case, sweep_rows)[0]
    return [today, *(f"pitch:20:cap:{round(pitch_amplitude_of_roll_deg(peak + m), 1):g}:"
                     f"shield:45:{SHIPPED_GENERALIST}" for m in ROLL_OFFSETS_DEG),
            f"pitch:20:cap:89:shield:45:{SHIPPED_GENERALIST}"]


explore_flights = explore.flights
explore.flights = flights
explore.folder = lambda case: HERE / "explore2" / f"fly50b_{case.name.replace(' ', '')}"
explore.HERE = HERE / "explore2"
explore.TITLE = ("# Exploration after round 49 (chooses nothing): a higher roll cap, or none, "
                 "in the polar class's low-current corner")
explore.NAMES = ["today's flight", "E1 (roll cap at P + 1)", "E3 (roll cap at P + 3)",
                 "F (no roll cap)"]

if __name__ == "__main__":
    explore.HERE.mkdir(exist_ok=True)
    explore.main(sys.argv)
