#!/usr/bin/env python
"""Evaluate trained agents and the paper's strategies through one harness on the same full
deorbits (EDTDeorbit-v0 with full_deorbit=True, the paper's system and start, 44 and
65 deg): a table (deorbit time by both definitions, maximum |theta| and |phi|, the paper's
index J, tumbled or not, current on-time), comparison figures and the numbers as JSON.

Policies (positional): strategy1:CHI, strategy2:CHI (literal switch test; append
:physical for the other), strategy3 (baselines.optimal, slow: one IPOPT solve per orbit),
a training run folder or model .zip (append @best for the best evaluation model). With
none given: the shipped agents (results/agents/ppo, results/agents/ppo_hinge and
results/agents/sac@best) and strategies 1 (chi 18) and 2 (chi 18 and 25).

    python scripts/evaluate.py                                   # shipped agents vs baselines
    python scripts/evaluate.py results/agents/ppo strategy2:25 --inclinations 44
    python scripts/evaluate.py strategy3 --inclinations 44 65 --workers 2
    python scripts/evaluate.py results/agents/ppo --random-starts 4   # + randomised starts
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SHIPPED = ("results/agents/ppo", "results/agents/ppo_hinge", "results/agents/sac@best")
DEFAULT_BASELINES = ("strategy1:18", "strategy2:18", "strategy2:25")


def default_policies() -> list[str]:
    agents = [str(ROOT / p) for p in SHIPPED
              if (ROOT / p.split("@")[0] / "model.zip").exists()]
    return agents + list(DEFAULT_BASELINES)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("policies", nargs="*", help="policy specs (see above)")
    ap.add_argument("--inclinations", nargs="+", type=float, default=[44.0, 65.0])
    ap.add_argument("--random-starts", type=int, default=0, metavar="K",
                    help="also K full deorbits per trained agent and inclination from "
                         "randomised starts (10 deg, 0.2 rate, any u, Earth phase, epoch "
                         "+0-100 d, F10.7 70-150), seeds 0..K-1")
    ap.add_argument("--random-baselines", action="store_true",
                    help="run the randomised starts for the strategies too")
    ap.add_argument("--only-random", action="store_true",
                    help="skip the default-start cases (with --random-starts)")
    ap.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE",
                    help="EDTDeorbit-v0 arguments for every case (values as YAML)")
    ap.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "agents" / "evaluation")
    args = ap.parse_args(argv)

    from agents.config import parse_kwargs, write_json
    from agents.evaluation import figures, random_table, run_cases, table

    specs = args.policies or default_policies()
    kwargs = parse_kwargs(args.env_kwargs)
    jobs = [] if args.only_random else \
        [{"spec": s, "inclination_deg": inc, "env_kwargs": kwargs, "seed": 0}
         for inc in args.inclinations for s in specs]
    jobs += [{"spec": s, "inclination_deg": inc, "env_kwargs": kwargs, "seed": k,
              "random": True}
             for inc in args.inclinations for s in specs for k in range(args.random_starts)
             if args.random_baselines or not s.startswith("strategy")]
    print(f"{len(jobs)} full deorbits of {len(specs)} policies on {args.workers} worker(s)")
    start = time.perf_counter()
    results = run_cases(jobs, args.workers)
    wall = time.perf_counter() - start
    text = table(results)
    rtext = random_table(results)
    print()
    print(text)
    if rtext:
        print("\nrandomised starts:\n")
        print(rtext)
    print(f"\nJ = integral of f_F d nu to the osculating goal = -(sum of the libration and "
          f"deorbit_work reward terms); wall time {wall:.0f} s")
    args.out.mkdir(parents=True, exist_ok=True)
    write_json(args.out / "evaluation.json",
               {"policies": specs, "inclinations": args.inclinations, "env_kwargs": kwargs,
                "random_starts": args.random_starts, "wall_seconds": wall,
                "table": text, "random_table": rtext, "results": results})
    paths = figures(results, args.out)
    print(f"wrote {args.out / 'evaluation.json'} and " + ", ".join(str(p) for p in paths))


if __name__ == "__main__":
    main()
