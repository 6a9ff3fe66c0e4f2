"""Explorations after round 26's held-out flight (not a rule's flight; the held-out set is
not flown): limits that follow the design's best chi, on near-polar designs with a heavy
sub-satellite like held-out 07's, drawn from seed 2043 (into explore2/, exploration 7-10)
or 2044 (explore3/, exploration 11-14), never a held-out, validation or training seed.
From the repository root:

    python results/campaigns/roll_r26/explorations/explore_heavy_campaign.py 2043
    python results/campaigns/roll_r26/explorations/explore_heavy_campaign.py 2044
"""
import sys

from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, draw_designs

DRAWS = {2043: ("explore2", 6), 2044: ("explore3", 10)}
"""seed: (its folder, the number before its first exploration design)."""


def keep(d):
    return (abs(d["inclination_deg"] - 90.0) <= 20.0 and 0.08 <= d["control_authority"] <= 0.25
            and d["sub_mass"] >= 5.0 and d["estimated_rigid_days"] <= 100.0)


seed = int(sys.argv[1])
if seed not in DRAWS:
    sys.exit(f"seed = {seed}; valid: {', '.join(map(str, DRAWS))}")
folder, offset = DRAWS[seed]
designs = draw_designs(4, seed, keep)
for d in designs:
    d["name"] = "exploration " + str(offset + int(d["name"].split()[-1]))
policies = ["strategy2:12,16,20,25,30", "roll:35:strategy2:10", "roll:35:strategy2:15",
            "roll:35:strategy2:20", "roll:45:strategy2:20", "roll:45:strategy2:25"]
spec = CampaignSpec(policies, [design_case(d) for d in designs], starts=8, seed=5,
                    max_days=200.0, chunk_size=8, name=f"roll_{folder}")
run_campaign(spec, f"results/campaigns/roll_r26/explorations/{folder}", executor="inline",
             progress=False, figures=False, resume=True)
