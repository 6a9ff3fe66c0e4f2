"""Round 43's flights (PROTOCOL.md): the shipped generalist42 on six designs drawn after it
shipped, against strategy 2 swept on each and the rigid tether. From the repository root,
single-threaded:

    python results/campaigns/fresh_r43/flights.py designs       # writes designs.json
    python results/campaigns/fresh_r43/flights.py sweep LANE [SEED]    # LANE 1 or 2
    python results/campaigns/fresh_r43/flights.py generalist LANE [SEED]

The designs are ``campaigns.designs.draw_designs(6, FRESH_SEED)`` (the held-out set's
draw, a seed never drawn before), named "fresh 01-06". Each design is flown from seed 0's
16 starts (SEED 1: seed 1's 16, the protocol's addendum) for 365 d: strategy 2 at chi 8-45
(the generalist's training limits) and the rigid tether first, then generalist42 behind
``campaigns.flights.generalist_flight``'s flight for it, read from that sweep as ``edt-gym
limits --generalist`` reads it (``flight_limit`` over 8-45 deg).
"""
import json
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.designs import design_case, draw_designs
from campaigns.engine import read_runs
from campaigns.flights import sweep_flight

HERE = Path(__file__).parent
FRESH_SEED = 2072
COUNT = 6
STARTS, START_SEED, MAX_DAYS = 16, 0, 365.0
SWEEP = "strategy2:8,12,16,20,25,30,35,40,45"
LANES = {1: ("01", "02", "06"), 2: ("03", "04", "05")}
"""Two lanes of about equal work: 02 and 04 are the long deorbits (rigid estimates 147 and
136 d)."""


def fresh_designs() -> list[dict]:
    designs = draw_designs(COUNT, FRESH_SEED)
    for d in designs:
        d["name"] = "fresh " + d["name"].split()[-1]
    return designs


def folder(kind: str, design: dict, seed: int = START_SEED) -> Path:
    """The campaign folder of a design's sweep or generalist flight from seed's starts."""
    tag = "" if seed == START_SEED else f"s{seed}_"
    return HERE / kind / f"{kind}43_{tag}{design['name'].split()[-1]}"


def fly(policies, design, out, seed):
    spec = CampaignSpec(policies, [design_case(design)], starts=STARTS, seed=seed,
                        max_days=MAX_DAYS, chunk_size=8, name=out.name)
    print(out.name, policies, flush=True)
    run_campaign(spec, out, executor="inline", progress=False, figures=False, resume=True)


def flight(design, seed: int = START_SEED) -> str:
    """The flight shipped when round 43 ran (its rules), read from the design's sweep from
    seed's starts."""
    return sweep_flight(design, read_runs(folder("sweep", design, seed) / "runs.parquet"),
                        rules_round=43)


def main(argv):
    if argv[1:] == ["designs"]:
        (HERE / "designs.json").write_text(json.dumps(fresh_designs(), indent=1) + "\n")
        return
    if len(argv) not in (3, 4) or argv[1] not in ("sweep", "generalist") or \
            argv[2] not in ("1", "2") or argv[3:] not in ([], ["0"], ["1"]):
        sys.exit("usage: flights.py designs, or flights.py sweep|generalist LANE [SEED]; "
                 "LANE 1 or 2, SEED 0 (the default) or 1")
    seed = int(argv[3]) if argv[3:] else START_SEED
    designs = {d["name"][-2:]: d for d in fresh_designs()}
    for n in LANES[int(argv[2])]:
        d = designs[n]
        if argv[1] == "sweep":
            fly([SWEEP, "rigid"], d, folder("sweep", d, seed), seed)
        else:
            fly([flight(d, seed)], d, folder("generalist", d, seed), seed)


if __name__ == "__main__":
    main(sys.argv)
