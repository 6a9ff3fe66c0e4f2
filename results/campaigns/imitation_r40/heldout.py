"""Round 40's shipping flights (PROTOCOL.md: flown only if the candidate is chosen; it was
not, and round 41 flies its own with this script's main), from the repository root,
single-threaded:

    python results/campaigns/imitation_r40/heldout.py LANE     # LANE 1 or 2

All 12 held-out designs, seed 0's and seed 1's 32 starts, 365 d, each behind the shipped
generalist's flight for it, as round 39's heldout.py flies them (its flight and lanes),
and, first on lane 2, the default campaign's cases on the paper's system (K = 16, seed 0,
365 d; paired with the default campaign's references, `edt-gym evaluate`).
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, heldout_designs
from campaigns.round_scripts import load_round_script
from campaigns.starts import Case

HERE = Path(__file__).parent
r39 = load_round_script(HERE.parent / "imitation_r39" / "heldout.py")


PAPER_FLIGHT = "equator:45:shield:45"
"""The generalist's flight on the paper's system (campaigns.flights.generalist_flight's)."""


def paper_campaign(candidate: str, round_name: str, here: Path,
                   paper_flight: str = PAPER_FLIGHT):
    """The default campaign's cases and starts (edt-gym evaluate) for the candidate behind
    paper_flight."""
    spec = CampaignSpec([f"{paper_flight}:{candidate}"],
                        [Case(44.0, name="44 deg"), Case(65.0, name="65 deg")], starts=16,
                        seed=0, max_days=365.0, chunk_size=16, name=f"paper{round_name}")
    run_campaign(spec, here / "paper" / f"paper{round_name}", executor="inline",
                 progress=False, figures=False, resume=True)


def main(argv, candidate: str, round_name: str, here: Path,
         paper_flight: str = PAPER_FLIGHT):
    """Fly lane argv[1] of the round's shipping flights into here/heldout and here/paper
    (the paper's system behind paper_flight)."""
    if len(argv) != 2 or argv[1] not in ("1", "2"):
        sys.exit("usage: heldout.py LANE; LANE 1 or 2")
    lane = int(argv[1])
    r39.CANDIDATE = candidate
    if lane == 2:
        paper_campaign(candidate, round_name, here, paper_flight)
    designs = {d["name"][-2:]: d for d in heldout_designs()}
    rows = r39.sweep_rows()
    for seed, n in r39.LANES[lane]:
        name = f"heldout_s{seed}_d{round_name}_{n}"
        spec = CampaignSpec([r39.flight(designs[n], rows)], [design_case(designs[n])],
                            starts=32, seed=seed, max_days=365.0, chunk_size=8, name=name)
        print(name, spec.policies[0], flush=True)
        run_campaign(spec, here / "heldout" / name, executor="inline", progress=False,
                     figures=False, resume=True)


if __name__ == "__main__":
    main(sys.argv, "results/agents/candidates/ppo-dagger40r1-seed0", "40", HERE)
