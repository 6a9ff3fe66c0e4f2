"""An exploration after round 36 (chooses nothing; no held-out or test design flown): how
much Lorentz work a day the polar planner does at a given peak, against generalist31
behind the round's caps, on the three validation explorations where strategy 2 flies widest
(8, 12 and 14: best chi 25, p95 peaks 36.1, 39.0 and 41.1 deg), seed 5's starts 0-3, 3
days. A student can only learn both halves of 07's aim from a teacher that does more work
than strategy 2 at a lower peak. From the repository root, single-threaded:

    python results/campaigns/caps_r36/explorations/teacher_front.py LANE   # 1 or 2
"""
import importlib.util
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("flights36", HERE.parent / "flights.py")
flights = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(flights)
DESIGNS = ("exploration 8", "exploration 12", "exploration 14")
PLANNERS = {1: ["planner:35:30", "planner:32:27"], 2: ["planner:38:33"]}

if len(sys.argv) != 2 or sys.argv[1] not in ("1", "2"):
    sys.exit("usage: teacher_front.py LANE; LANE 1 or 2")
lane = int(sys.argv[1])
for case, peak in flights.validation_cases():
    if case.name not in DESIGNS:
        continue
    policies = list(PLANNERS[lane])
    if lane == 2:
        policies += ["strategy2:25"] + [flights.cap_spec(round(peak + d, 1)) for d in (2, 6)]
    spec = CampaignSpec(policies, [case], starts=4, seed=5, max_days=3.0, chunk_size=4,
                        name=f"front_{case.name.replace(' ', '')}_{lane}")
    print(spec.name, flush=True)
    run_campaign(spec, HERE / spec.name, executor="inline", progress=False, figures=False,
                 resume=True)
