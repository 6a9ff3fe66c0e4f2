"""An exploration after round 36 (chooses nothing; no held-out or test design flown): how
much Lorentz work a day the polar planner does at a given peak, against generalist31
behind the round's caps, on the three validation explorations where strategy 2 flies widest
(8, 12 and 14: best chi 25, p95 peaks 36.1, 39.0 and 41.1 deg), seed 5's starts 0-3, 3
days. A student can only learn both halves of 07's aim from a teacher that does more work
than strategy 2 at a lower peak. From the repository root, single-threaded:

    python results/campaigns/caps_r36/explorations/teacher_front.py LANE   # 1 or 2
    python results/campaigns/caps_r36/explorations/teacher_front.py capped LANE

``capped`` flies the planner behind the design's round-36 cap (P + 2) instead of its own
switch's cap at 45: bound 32 and target 27 on lane 1, 35 and 30 on lane 2.
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
flights = load_round_script(HERE.parent / "flights.py", "flights36")
DESIGNS = ("exploration 8", "exploration 12", "exploration 14")
PLANNERS = {1: ["planner:35:30", "planner:32:27"], 2: ["planner:38:33"]}
CAPPED = {1: "planner:32:27", 2: "planner:35:30"}

capped = len(sys.argv) == 3 and sys.argv[1] == "capped"
if not (len(sys.argv) == 2 or capped) or sys.argv[-1] not in ("1", "2"):
    sys.exit("usage: teacher_front.py [capped] LANE; LANE 1 or 2")
lane = int(sys.argv[-1])
for case, peak in flights.validation_cases():
    if case.name not in DESIGNS:
        continue
    if capped:
        policies = [f"cap:{round(peak + 2.0, 1):g}:{CAPPED[lane]}"]
    else:
        policies = list(PLANNERS[lane])
    if lane == 2 and not capped:
        policies += ["strategy2:25"] + [flights.cap_spec(round(peak + d, 1)) for d in (2, 6)]
    prefix = "front_capped" if capped else "front"
    spec = CampaignSpec(policies, [case], starts=4, seed=5, max_days=3.0, chunk_size=4,
                        name=f"{prefix}_{case.name.replace(' ', '')}_{lane}")
    print(spec.name, flush=True)
    run_campaign(spec, HERE / spec.name, executor="inline", progress=False, figures=False,
                 resume=True)
