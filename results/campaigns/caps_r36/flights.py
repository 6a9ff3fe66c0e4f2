"""Round 36's flights (PROTOCOL.md): generalist31 on the polar class behind an energy cap
that follows strategy 2's p95 peak on the design. From the repository root, single-threaded:

    python results/campaigns/caps_r36/flights.py validate LANE     # LANE 1 or 2
    python results/campaigns/caps_r36/flights.py sweep LANE        # strategy 2 on the test designs
    python results/campaigns/caps_r36/flights.py test LANE D       # the chosen offset D [deg]
    python results/campaigns/caps_r36/flights.py heldout LANE D    # held-out 07, seed LANE - 1

Validation: round 26's eight near-polar heavy-sub-satellite explorations (7-14, drawn from
seeds 2043 and 2044, read from their campaign.json), seed 5's 8 starts, 200 d, against
round 26's strategy 2 sweep of them. Test: four designs drawn the same way from seed 2045
(never drawn before), seed 6's 16 starts, 365 d.
"""
import json
import math
import sys
from pathlib import Path

from campaigns import CampaignSpec, Case, run_campaign
from campaigns.analysis import best_chi_peak, best_stable_chi
from campaigns.designs import design_case, draw_designs, heldout_designs, select_designs
from campaigns.engine import read_runs

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
AGENT = "results/agents/generalist31"
ROUND26 = [CAMPAIGNS / "roll_r26" / "explorations" / f for f in ("explore2", "explore3")]
OFFSETS_DEG = (0.0, 2.0, 4.0, 6.0, 8.0)
SHIPPED_CAP_DEG = 35.0
TEST_SEED = 2045
TEST_SWEEP = "strategy2:12,16,20,25,30,35"
SWEEP07 = CAMPAIGNS / "designs32" / "sources" / "designs32_s2fine07"


def keep(d):
    """Round 26's draw (roll_r26/explorations/explore_heavy_campaign.py): near-polar, a
    moderate current and a heavy sub-satellite, like held-out 07."""
    return (abs(d["inclination_deg"] - 90.0) <= 20.0 and 0.08 <= d["control_authority"] <= 0.25
            and d["sub_mass"] >= 5.0 and d["estimated_rigid_days"] <= 100.0)


def strategy2_peak(rows, case) -> tuple[str, float]:
    """Strategy 2's fastest stable chi on the case and its p95 peak libration [deg], to
    0.1 deg (the cap's base, ``campaigns.analysis.best_chi_peak``)."""
    best = best_stable_chi(rows, case)["best"]
    if best is None:
        raise ValueError(f"{case}: strategy 2 has no stable chi; the rule needs one")
    return best, best_chi_peak(rows, case)


def cap_spec(cap_deg: float) -> str:
    return f"cap:{cap_deg:g}:shield:45:{AGENT}"


def validation_cases():
    """(case, strategy 2's p95 peak at its best chi) of the eight explorations."""
    out = []
    for folder in ROUND26:
        rows = read_runs(folder / "runs.parquet")
        for raw in json.loads((folder / "campaign.json").read_text())["cases"]:
            case = Case.from_dict(raw)
            out.append((case, strategy2_peak(rows, case.name)[1]))
    return out


def test_designs():
    designs = draw_designs(4, TEST_SEED, keep)
    for d in designs:
        d["name"] = "polar test " + d["name"].split()[-1]
    return designs


def fly(policies, cases, starts, seed, max_days, out):
    spec = CampaignSpec(policies, cases, starts=starts, seed=seed, max_days=max_days,
                        chunk_size=8, name=out.name)
    print(out.name, flush=True)
    run_campaign(spec, out, executor="inline", progress=False, figures=False, resume=True)


def validate(lane):
    for k, (case, peak) in enumerate(validation_cases()):
        if k % 2 != lane - 1:
            continue
        policies = [cap_spec(round(peak + d, 1)) for d in OFFSETS_DEG] + \
            [cap_spec(SHIPPED_CAP_DEG)]
        fly(policies, [case], 8, 5, 200.0,
            HERE / "validation" / f"val36_{case.name.replace(' ', '')}")


def sweep(lane):
    for k, d in enumerate(test_designs()):
        if k % 2 == lane - 1:
            fly([TEST_SWEEP], [design_case(d)], 16, 6, 365.0,
                HERE / "test" / f"sweep36_{d['name'].replace(' ', '')}")


def test(lane, offset):
    for k, d in enumerate(test_designs()):
        if k % 2 != lane - 1:
            continue
        name = d["name"].replace(" ", "")
        rows = read_runs(HERE / "test" / f"sweep36_{name}" / "runs.parquet")
        _, peak = strategy2_peak(rows, d["name"])
        fly([cap_spec(round(peak + offset, 1)), cap_spec(SHIPPED_CAP_DEG)], [design_case(d)],
            16, 6, 365.0, HERE / "test" / f"test36_{name}")


def heldout(lane, offset):
    rows = read_runs(SWEEP07 / "runs.parquet")
    best, peak = strategy2_peak(rows, "design 07")
    (d07,) = select_designs(heldout_designs(), ["07"])
    seed = lane - 1
    fly([cap_spec(round(peak + offset, 1))], [design_case(d07)], 32, seed, 365.0,
        HERE / "heldout" / f"heldout_s{seed}_07")


if __name__ == "__main__":
    usage = "usage: flights.py validate|sweep LANE, or test|heldout LANE D; LANE 1 or 2"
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
