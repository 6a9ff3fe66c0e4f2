"""Exploration after round 26's held-out flight (not a rule's flight; the held-out set is
not flown): limits that follow the design's best chi, on near-polar designs with a heavy
sub-satellite like held-out 07's, drawn from seed 2043 (never a held-out, validation or
training seed). From the repository root:

    python results/campaigns/roll_r26/explorations/explore2_campaign.py
"""
from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, draw_designs


def keep(d):
    return (abs(d["inclination_deg"] - 90.0) <= 20.0 and 0.08 <= d["control_authority"] <= 0.25
            and d["sub_mass"] >= 5.0 and d["estimated_rigid_days"] <= 100.0)


designs = draw_designs(4, 2043, keep)
for d in designs:
    d["name"] = "exploration " + str(6 + int(d["name"].split()[-1]))
policies = ["strategy2:12,16,20,25,30", "roll:35:strategy2:10", "roll:35:strategy2:15",
            "roll:35:strategy2:20", "roll:45:strategy2:20", "roll:45:strategy2:25"]
spec = CampaignSpec(policies, [design_case(d) for d in designs], starts=8, seed=5,
                    max_days=200.0, chunk_size=8, name="roll_explore2")
run_campaign(spec, "results/campaigns/roll_r26/explorations/explore2", executor="inline",
             progress=False, figures=False, resume=True)
