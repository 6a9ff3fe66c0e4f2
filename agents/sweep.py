"""Training sweeps on Ray Tune: algorithm x reward variant x seed, each trial one of
``agents.training``'s replayable run folders, local by default (the embedded Ray bound to
127.0.0.1) or on a cluster by address.

Layout of a sweep folder (``runs/sweeps/NAME`` by default):

- ``runs/ALGO-VARIANT-seedN/``: the trials' run folders (``tensorboard --logdir
  runs/sweeps/NAME/runs`` shows them side by side);
- ``tune/``: Ray Tune's experiment state, from which a killed sweep resumes (the same
  command again): finished trials are kept, unfinished ones resume from their last
  checkpoint;
- ``sweep.json``: the grid, the step budget and the selection rule.

The shipped model of each configuration is chosen by a rule fixed before training
(``SELECTION_RULE``), from the training evaluations only, never from a held-out campaign.
"""

from __future__ import annotations

import logging
from pathlib import Path

import campaigns  # noqa: F401  (before any import of ray: local Ray on loopback)
from edt_gym import ENV_ID
from edt_gym.io import read_json, write_json

log = logging.getLogger(__name__)

SELECTION_RULE = ("median seed: of a configuration's seeds, the one whose final training "
                  "evaluation (mean reward over the fixed evaluation episodes) is the median "
                  "(the lower median for an even count); its final model is shipped")


def trial_name(algo: str, variant: str | None, seed: int) -> str:
    """The run folder's name of a trial."""
    return f"{algo}-{variant or 'default'}-seed{seed}"


def _trainable(cfg: dict):
    """One trial: build the run configuration and train (resuming its folder)."""
    import torch
    from ray import tune

    from agents.training import build_config, train

    torch.set_num_threads(1)
    config = build_config(cfg["algo"], cfg.get("hyperparams_file"), cfg.get("variant"),
                          cfg.get("n_timesteps"), None, cfg["seed"],
                          overrides=cfg.get("overrides"), env_id=cfg.get("env_id", ENV_ID))
    run_dir = Path(cfg["sweep_dir"]) / "runs" / trial_name(cfg["algo"], cfg.get("variant"),
                                                           cfg["seed"])

    def report(entry):
        tune.report({k: v for k, v in entry.items() if isinstance(v, (int, float))})

    summary = train(config, run_dir, report=report)
    final = summary["final_evaluation"]
    tune.report({"done_timesteps": summary["num_timesteps"],
                 **{k: v for k, v in final.items() if isinstance(v, (int, float))}})


def run_sweep(sweep_dir, configurations, seeds, n_timesteps=None, overrides=None,
              address=None, max_concurrent: int | None = None,
              env_id: str = ENV_ID) -> list[dict]:
    """Train every (algo, variant) of ``configurations`` with every seed; a killed sweep
    resumes when called again with the same folder. Returns the trials' summaries."""
    from ray import tune

    from campaigns.engine import start_ray

    sweep_dir = Path(sweep_dir).resolve()
    sweep_dir.mkdir(parents=True, exist_ok=True)
    grid = [{"algo": algo, "variant": variant} for algo, variant in configurations]
    meta = {"configurations": grid, "seeds": list(seeds), "n_timesteps": n_timesteps,
            "overrides": overrides or {}, "env_id": env_id, "selection_rule": SELECTION_RULE}
    meta_path = sweep_dir / "sweep.json"
    if meta_path.exists():
        old = read_json(meta_path, "sweep description")
        old.setdefault("env_id", ENV_ID)  # sweeps described before v1 existed
        if {k: old.get(k) for k in meta} != meta:
            raise ValueError(f"{sweep_dir} holds another sweep ({old['configurations']}, "
                             f"seeds {old['seeds']}); use a new folder")
    write_json(meta_path, meta)
    started = start_ray(address)
    try:
        space = {"config": tune.grid_search(grid), "seed": tune.grid_search(list(seeds)),
                 "sweep_dir": str(sweep_dir), "n_timesteps": n_timesteps,
                 "overrides": overrides or {}, "env_id": env_id}
        trainable = tune.with_resources(_flat, {"cpu": 1})
        storage = sweep_dir / "tune"
        if (storage / "sweep").exists() and tune.Tuner.can_restore(str(storage / "sweep")):
            log.info("resuming the sweep in %s", storage / "sweep")
            tuner = tune.Tuner.restore(str(storage / "sweep"), trainable,
                                       resume_unfinished=True, resume_errored=True)
        else:
            tuner = tune.Tuner(
                trainable, param_space=space,
                tune_config=tune.TuneConfig(max_concurrent_trials=max_concurrent),
                run_config=tune.RunConfig(name="sweep", storage_path=str(storage),
                                          verbose=1,
                                          failure_config=tune.FailureConfig(max_failures=1)))
        results = tuner.fit()
        errors = [r.error for r in results if r.error is not None]
        if errors:
            raise RuntimeError(f"{len(errors)} trial(s) failed; first: {errors[0]}")
    finally:
        if started:
            import ray

            ray.shutdown()
    return collect(sweep_dir)


def _flat(cfg):
    """Tune's grid holds (algo, variant) together; flatten it for the trial."""
    return _trainable(dict(cfg, **cfg["config"]))


def collect(sweep_dir) -> list[dict]:
    """The trials' summaries (algo, variant, seed, final evaluation) of a sweep folder."""
    sweep_dir = Path(sweep_dir)
    out = []
    for run in sorted((sweep_dir / "runs").glob("*-seed*")):
        if not (run / "summary.json").exists():
            continue
        config = read_json(run / "config.json", "run configuration")
        summary = read_json(run / "summary.json", "run summary")
        out.append({"run": str(run), "algo": config["algo"], "variant": config["variant"],
                    "seed": config["seed"], "num_timesteps": summary["num_timesteps"],
                    "wall_seconds": summary["wall_seconds_total"],
                    "final_evaluation": summary["final_evaluation"]})
    return out


def select_shipped(trials: list[dict]) -> dict:
    """{(algo, variant): the trial chosen by SELECTION_RULE} from the training
    evaluations alone."""
    groups: dict = {}
    for t in trials:
        groups.setdefault((t["algo"], t["variant"]), []).append(t)
    chosen = {}
    for key, members in groups.items():
        ranked = sorted(members, key=lambda t: (t["final_evaluation"]["mean_reward"], t["seed"]))
        chosen[key] = ranked[(len(ranked) - 1) // 2]
    return chosen


def tensorboard_hint(sweep_dir) -> str:
    """The command that shows every trial's TensorBoard logs side by side."""
    return f"tensorboard --logdir {Path(sweep_dir) / 'runs'}"


__all__ = ["SELECTION_RULE", "collect", "run_sweep", "select_shipped", "trial_name"]
