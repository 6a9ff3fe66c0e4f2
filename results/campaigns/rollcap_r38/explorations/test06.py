"""Exploration after round 38 (chooses nothing): why generalist31 is slow on polar test 06
(1.25 of strategy 2's time behind the roll cap, 1.17 behind P + 2). The same 16 starts
(seed 7, 365 d) without a cap (round 31's flight of the class), and with the rigid tether.

    python results/campaigns/rollcap_r38/explorations/test06.py
"""
from pathlib import Path

from campaigns.designs import design_case
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
flights = load_round_script(HERE.parent / "flights.py")

if __name__ == "__main__":
    (d06,) = [d for d in flights.test_designs() if d["name"] == "polar test 06"]
    flights.r36.fly([f"shield:45:{flights.r36.AGENT}", "rigid"], [design_case(d06)], 16, 7,
                    365.0, HERE / "test06")
