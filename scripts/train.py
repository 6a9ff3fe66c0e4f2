#!/usr/bin/env python
"""Train a PPO or SAC agent on EDTDeorbit-v0 (hyperparameters: agents/hyperparams/ALGO.yml).

The run folder gets config.json, model.zip + vecnormalize.pkl, best_model.zip +
best_vecnormalize.pkl, evaluations.json, summary.json, TensorBoard logs in tb/ and the
last checkpoint in checkpoints/. Run the same command again after a kill and it resumes
from the last checkpoint.

    python scripts/train.py --algo ppo --timesteps 3e6 --out results/agents/ppo
    python scripts/train.py --algo sac --n-envs 16 --env-kwargs inclination_deg=44 \\
        --hyperparams agents/hyperparams/sac.yml --out runs/sac44
    tensorboard --logdir results/agents
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--algo", choices=("ppo", "sac"), required=True)
    ap.add_argument("--timesteps", type=float, default=None,
                    help="total env steps (default: n_timesteps of the hyperparameter file)")
    ap.add_argument("--n-envs", type=int, default=None,
                    help="episodes stepped together (default: the file's n_envs)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE",
                    help="EDTDeorbit-v0 arguments over the file's, values as YAML, e.g. "
                         "inclination_deg=[40,70] max_episode_steps=1440")
    ap.add_argument("--hyperparams", type=Path, default=None,
                    help="zoo-style YAML keyed by env id (default agents/hyperparams/ALGO.yml)")
    ap.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                    help="override hyperparameters, e.g. learning_rate=1e-4 "
                         "reward={kind: hinge, limit_deg: 40}")
    ap.add_argument("--out", type=Path, required=True, help="the run folder")
    ap.add_argument("--threads", type=int, default=None, help="torch threads (default 1)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--fresh", action="store_true",
                    help="ignore an existing checkpoint (the folder must not hold another "
                         "configuration)")
    args = ap.parse_args(argv)

    import torch

    from agents.config import parse_kwargs
    from agents.training import build_config, train

    torch.set_num_threads(args.threads or int(os.environ.get("EDT_TORCH_THREADS", "1")))
    config = build_config(args.algo, args.hyperparams,
                          None if args.timesteps is None else int(args.timesteps),
                          args.n_envs, args.seed, parse_kwargs(args.env_kwargs),
                          parse_kwargs(args.set))
    summary = train(config, args.out, progress_bar=not args.no_progress, verbose=1,
                    resume=not args.fresh)
    ev = summary["final_evaluation"]
    print(f"{args.algo}: {summary['num_timesteps']} steps in "
          f"{summary['wall_seconds_total']:.0f} s "
          f"({summary['steps_per_second_this_session']:.0f} steps/s this session); "
          f"final evaluation: return {ev['mean_return_paper']:.3f}, tumbles "
          f"{ev['tumbles']}/{ev['episodes']}, max libration {ev['max_max_libration_deg']:.1f} "
          f"deg, deorbit {ev['mean_deorbit_rate_km_per_day']:.3f} km/day")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
