"""Round 26's exploration (tuning, not a rule's flight): the switch split by angle on
near-polar designs drawn from seed 2040 (never a held-out, validation or training seed).
Flown into runs/ and copied to explore/; from the repository root this flies it again
there (resuming what is present):

    python results/campaigns/roll_r26/explorations/explore_campaign.py
"""
from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, draw_designs


def keep(d):
    return (d["inclination_deg"] >= 70.0 and 0.03 <= d["control_authority"] <= 0.6
            and d["estimated_rigid_days"] <= 120.0)


designs = draw_designs(6, 2040, keep)
for d in designs:
    d["name"] = "exploration " + d["name"].split()[-1]
    print(d["name"], f"i={d['inclination_deg']:.1f} Cu={d['control_authority']:.3f}",
          flush=True)
G = "results/agents/generalist25"
policies = ["strategy2:8,12,16,20,25,30", "roll:35:strategy2:10", "roll:35:strategy2:15",
            "roll:50:strategy2:10", "roll:50:strategy2:15",
            f"roll:35:equator:45:shield:10:{G}"]
spec = CampaignSpec(policies, [design_case(d) for d in designs], starts=8, seed=5,
                    max_days=200.0, chunk_size=8, name="roll_explore")
run_campaign(spec, "results/campaigns/roll_r26/explorations/explore", executor="ray",
             progress=False, figures=False, resume=True)
