"""Round 39's held-out flights (PROTOCOL.md: flown only if the candidate is chosen), from
the repository root, single-threaded:

    python results/campaigns/imitation_r39/heldout.py LANE     # LANE 1 or 2

All 12 held-out designs, seed 0's and seed 1's 32 starts, 365 d, each behind the shipped
generalist's flight for it (campaigns.flights.generalist_flight, with strategy 2's limit
and p95 peak from the committed held-out sweeps, as `edt-gym limits --generalist` prints
them). Seed 0's flights first on both lanes; the lanes split the campaigns by round 31's
wall times (06 and 08, which do not arrive within 365 d, take most of it), 10 and 07
first.
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, heldout_designs
from campaigns.engine import read_runs
from campaigns.flights import sweep_flight

HERE = Path(__file__).parent
SWEEPS = HERE.parent / "designs32" / "sources"
CANDIDATE = "results/agents/candidates/ppo-dagger39r1-seed0"
"""The path the flights named; shipped, it is now results/agents/generalist39 (a byte copy):
point CANDIDATE there to fly them again."""
LANES = {lane: [(seed, n) for seed in (0, 1) for n in designs]
         for lane, designs in ((1, ("10", "07", "06", "05", "01", "11")),
                               (2, ("08", "04", "03", "09", "02", "12")))}


def sweep_rows() -> list[dict]:
    """Strategy 2's committed held-out sweeps: the first, the wide one and 07's fine one."""
    return [r for f in ("designs32_baselines", "designs32_s2wide", "designs32_s2fine07")
            for r in read_runs(SWEEPS / f / "runs.parquet")]


def flight(design, rows) -> str:
    """The flight its held-out campaigns flew: by the rules of round 42, the earliest that
    ``campaigns.flights`` keeps, which fly each held-out design as round 39's did."""
    return sweep_flight(design, rows, CANDIDATE, rules_round=42)


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in ("1", "2"):
        sys.exit("usage: heldout.py LANE; LANE 1 or 2")
    designs = {d["name"][-2:]: d for d in heldout_designs()}
    rows = sweep_rows()
    for seed, n in LANES[int(sys.argv[1])]:
        name = f"heldout_s{seed}_d39_{n}"
        spec = CampaignSpec([flight(designs[n], rows)], [design_case(designs[n])], starts=32,
                            seed=seed, max_days=365.0, chunk_size=8, name=name)
        print(name, spec.policies[0], flush=True)
        run_campaign(spec, HERE / "heldout" / name, executor="inline", progress=False,
                     figures=False, resume=True)
