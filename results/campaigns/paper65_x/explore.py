"""Exploration (chooses nothing): generalist31 on the paper's system at 65 deg behind wider
energy caps than its own 60 there, against the hinge-30 and hinge-40 specialists, from the
paper validation case's starts (seed 1, K = 8, 200 d, as rounds 14-37 flew it).

    python results/campaigns/paper65_x/explore.py LANE     # LANE 1 or 2
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, Case, run_campaign
from campaigns.designs import paper_validation_name

HERE = Path(__file__).parent
AGENT = "results/agents/generalist31"
LANES = {1: [f"equator:45:shield:45:{AGENT}", f"cap:65:shield:45:{AGENT}",
             "results/agents/ppo_hinge40"],
         2: [f"cap:70:shield:45:{AGENT}", f"cap:75:shield:45:{AGENT}",
             "results/agents/ppo_hinge30"]}

if __name__ == "__main__":
    lane = int(sys.argv[1])
    case = Case(name=paper_validation_name(65.0), inclination_deg=65.0)
    spec = CampaignSpec(LANES[lane], [case], starts=8, seed=1, max_days=200.0, chunk_size=8,
                        name=f"paper65_x{lane}")
    run_campaign(spec, HERE / f"paper65_x{lane}", executor="inline", progress=False,
                 figures=False, resume=True)
