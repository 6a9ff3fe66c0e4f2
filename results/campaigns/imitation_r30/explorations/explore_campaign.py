"""Round 30's exploration (not a rule's flight; no held-out or validation design flown):
three days on 4 near-polar moderate-current designs drawn from seed 2052 (never taught,
never a held-out or validation seed), seed 1's starts 0-3. The candidate and generalist25
behind chi 45, generalist25 behind 20, the planner it was taught (planner:35:30) and
strategy 2 at 16 and 24, compared by their Lorentz work a day. From the repository root:

    python results/campaigns/imitation_r30/explorations/explore_campaign.py [STUDENT [OUT]]

With OUT (a later round's folder), only the student is flown there: the other flights are
this folder's, from the same starts.
"""
import sys

from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, draw_designs, is_polar_moderate_current

STUDENT = sys.argv[1] if len(sys.argv) > 1 else "runs/imitation/dagger30/ppo-dagger30r0-seed0"
designs = draw_designs(4, 2052, is_polar_moderate_current)
for d in designs:
    d["name"] = "exploration " + d["name"].split()[-1]
policies = [f"equator:45:shield:45:{STUDENT}", "equator:45:shield:45:results/agents/generalist25",
            "equator:45:shield:20:results/agents/generalist25", "planner:35:30",
            "strategy2:16", "strategy2:24"]
out = "results/campaigns/imitation_r30/explorations/explore"
if len(sys.argv) > 2:
    policies, out = policies[:1], sys.argv[2]
spec = CampaignSpec(policies, [design_case(d) for d in designs], starts=4, seed=1,
                    max_days=3.0, chunk_size=4, name="explore30")
run_campaign(spec, out, executor="inline",
             progress=False, figures=False, resume=True)
