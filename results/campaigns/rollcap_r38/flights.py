"""Round 38's flights (PROTOCOL.md): generalist31 on the polar class behind an energy cap at
a pure roll's energy of amplitude P - delta, P strategy 2's p95 peak on the design. From
the repository root, single-threaded:

    python results/campaigns/rollcap_r38/flights.py validate LANE       # LANE 1 or 2
    python results/campaigns/rollcap_r38/flights.py sweep LANE          # strategy 2, tests 05-08
    python results/campaigns/rollcap_r38/flights.py test LANE DELTA     # the chosen margin [deg]
    python results/campaigns/rollcap_r38/flights.py heldout LANE DELTA  # held-out 07, seed LANE - 1

Validation and round 36's test designs as in round 36 (its flights.py); the new test
designs are drawn with round 36's `keep` from seed 2046 (never drawn before), seed 7's 16
starts, 365 d.
"""
import math
import sys
from pathlib import Path

from campaigns.designs import design_case, draw_designs, heldout_designs, select_designs
from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script
from edt_gym.core.libration import pitch_amplitude_of_roll_deg

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent


r36 = load_round_script(CAMPAIGNS / "caps_r36" / "flights.py")  # keep, fly, cases, sweeps
MARGINS_DEG = (0.5, 1.0, 1.5, 2.0)
ROUND36_OFFSET_DEG = 2.0
TEST_SEED = 2046


def roll_cap_deg(peak_deg: float, margin_deg: float) -> float:
    """[deg, to 0.1] the pitch amplitude whose energy (1.5 sin^2) is a pure roll's (2 sin^2)
    of amplitude peak - margin."""
    return round(pitch_amplitude_of_roll_deg(peak_deg - margin_deg), 1)


def validate(lane):
    for k, (case, peak) in enumerate(r36.validation_cases()):
        if k % 2 == lane - 1:
            r36.fly([r36.cap_spec(roll_cap_deg(peak, m)) for m in MARGINS_DEG], [case], 8, 5,
                    200.0, HERE / "validation" / f"val38_{case.name.replace(' ', '')}")


def test_designs():
    designs = draw_designs(4, TEST_SEED, r36.keep)
    for k, d in enumerate(designs):
        d["name"] = f"polar test {k + 5:02d}"
    return designs


def sweep(lane):
    for k, d in enumerate(test_designs()):
        if k % 2 == lane - 1:
            r36.fly([r36.TEST_SWEEP], [design_case(d)], 16, 7, 365.0,
                    HERE / "test" / f"sweep38_{d['name'].replace(' ', '')}")


def test(lane, margin):
    for k, d in enumerate(test_designs()):
        if k % 2 != lane - 1:
            continue
        name = d["name"].replace(" ", "")
        rows = read_runs(HERE / "test" / f"sweep38_{name}" / "runs.parquet")
        _, peak = r36.strategy2_peak(rows, d["name"])
        policies = dict.fromkeys([r36.cap_spec(roll_cap_deg(peak, margin)),  # once if equal
                                  r36.cap_spec(round(peak + ROUND36_OFFSET_DEG, 1))])
        r36.fly(list(policies), [design_case(d)], 16, 7, 365.0,
                HERE / "test" / f"test38_{name}")
    for k, d in enumerate(r36.test_designs()):
        if k % 2 != lane - 1:
            continue
        name = d["name"].replace(" ", "")
        rows = read_runs(CAMPAIGNS / "caps_r36" / "test" / f"sweep36_{name}" / "runs.parquet")
        _, peak = r36.strategy2_peak(rows, d["name"])
        r36.fly([r36.cap_spec(roll_cap_deg(peak, margin))], [design_case(d)], 16, 6, 365.0,
                HERE / "test" / f"test38_{name}")


def heldout(lane, margin):
    rows = read_runs(r36.SWEEP07 / "runs.parquet")
    _, peak = r36.strategy2_peak(rows, "design 07")
    (d07,) = select_designs(heldout_designs(), ["07"])
    seed = lane - 1
    r36.fly([r36.cap_spec(roll_cap_deg(peak, margin))], [design_case(d07)], 32, seed, 365.0,
            HERE / "heldout" / f"heldout_s{seed}_07")


if __name__ == "__main__":
    usage = "usage: flights.py validate|sweep LANE, or test|heldout LANE DELTA; LANE 1 or 2"
    if len(sys.argv) < 3 or sys.argv[1] not in ("validate", "sweep", "test", "heldout") \
            or sys.argv[2] not in ("1", "2"):
        sys.exit(usage)
    lane = int(sys.argv[2])
    if sys.argv[1] in ("validate", "sweep"):
        {"validate": validate, "sweep": sweep}[sys.argv[1]](lane)
    else:
        if len(sys.argv) < 4 or not math.isfinite(float(sys.argv[3])):
            sys.exit(usage)
        {"test": test, "heldout": heldout}[sys.argv[1]](lane, float(sys.argv[3]))
