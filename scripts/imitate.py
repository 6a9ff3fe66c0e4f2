#!/usr/bin/env python
"""Teach the periodic planner's currents to a generalist (DAgger with a distillation
anchor, :mod:`agents.imitation`).

    python scripts/imitate.py                                 # round 0, then DAgger rounds
    python scripts/imitate.py --rounds 1 --teacher-designs 8 --days 1 --executor inline
    python scripts/imitate.py --teachers polar --base results/agents/generalist25 \
        --rounds 1 --name dagger30                            # round 30
    python scripts/imitate.py --teachers polar --keep equatorial --anchor-designs 48 \
        --anchor-weight 0.5 --base results/agents/generalist25 --rounds 1 --name dagger31
    python scripts/imitate.py --teachers polar --keep equatorial --anchor-designs 48 \
        --anchor-weight 0.5 --base results/agents/generalist31 --widen-base --rounds 2 \
        --name dagger33                                       # round 33
    python scripts/imitate.py --teachers paper40 --keep equatorial25 polar \
        --teacher-designs 16 --anchor-designs 48 --anchor-weight 0.5 \
        --base results/agents/generalist39 --rounds 2 --name dagger40   # round 40

Each round flies the teacher designs (the planner labels; 6 s a simulated day a system)
and the anchor designs (the base generalist labels itself), records every control
period's observation and label, and fits the student from the base on all rounds so far.
Round 0 flies the teachers; later rounds fly the student of the round before, the
teachers labelling the states it visits. Writes ``runs/imitation/NAME/`` (``--out``):
``round_K.npz`` and ``round_K.json`` (the samples and the flights), ``ppo-NAMErK-seedS/``
(round K's student fitted with seed S: a run folder that campaigns fly as
``equator:45:shield:45:runs/imitation/NAME/ppo-NAMErK-seedS``, and that the validation rule
groups by round) and ``imitation.json`` (the rounds' record). A later round flies seed 0's
student. ``--fit-only`` fits again from the rounds already flown (for more seeds).
``--widen-base`` first moves a tilt-frame base to the tilt_wide frame (``base-wide/``, its
flight unchanged wherever its residual is at least -1), so that the labels can hold the
planner's reversals.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from agents.imitation import (
    TEACHER_CLASSES,
    fit_student,
    flight_tasks,
    load_rounds,
    record_flight,
    save_round,
    widen_residual_frame,
)
from edt_gym.io import write_json


def run_tasks(tasks, executor: str):
    if executor == "inline":
        for task in tasks:
            yield record_flight(task)
        return
    import ray

    from campaigns.engine import start_ray

    started = start_ray()
    try:
        remote = ray.remote(record_flight).options(num_cpus=1)
        pending = [remote.remote(t) for t in tasks]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        if started:
            ray.shutdown()


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--base", default="results/agents/generalist23",
                   help="the generalist run folder the student starts from and that labels "
                        "the anchor designs")
    p.add_argument("--widen-base", action="store_true",
                   help="move the tilt-frame base to the tilt_wide frame first (OUT/base-wide),"
                        " which labels the planner's reversals exactly (round 33)")
    p.add_argument("--rounds", type=int, default=2, help="DAgger rounds (round 0 included)")
    p.add_argument("--teachers", choices=tuple(TEACHER_CLASSES), default="equatorial",
                   help="the designs a teacher teaches: round 25's equatorial strong-current "
                        "ones (round 24's planner; equatorial25: generalist25), round 30's "
                        "near-polar moderate-current ones (round 29's planner:35:30) or the "
                        "paper's system (paper40: the PPO hinge 40 specialist, whole "
                        "deorbits); the anchor designs are every other kind")
    p.add_argument("--keep", nargs="*", choices=tuple(TEACHER_CLASSES), default=[],
                   help="teacher classes an earlier round taught the base: their teacher "
                        "designs are flown by the base behind chi 45 as anchors, so that the "
                        "student keeps what they taught (round 31: --teachers polar --keep "
                        "equatorial)")
    p.add_argument("--kept-designs", type=int, default=48,
                   help="designs of each --keep class")
    p.add_argument("--teacher-designs", type=int, default=48)
    p.add_argument("--anchor-designs", type=int, default=24)
    p.add_argument("--starts", type=int, default=2, help="starts per design and round")
    p.add_argument("--days", type=float, default=3.0, help="days flown per start")
    p.add_argument("--beta", type=float, default=0.0,
                   help="after round 0, the share of control periods the teacher flies")
    p.add_argument("--epochs", type=int, default=40)
    p.add_argument("--learning-rate", type=float, default=1e-3)
    p.add_argument("--anchor-weight", type=float, default=0.3)
    p.add_argument("--fit-seeds", type=int, default=1,
                   help="students fitted per round (seeds 0 onwards; same data)")
    p.add_argument("--fit-only", action="store_true",
                   help="fly nothing: fit from the round files already in the output folder")
    p.add_argument("--from-round", type=int, default=0,
                   help="begin at this round (the earlier rounds' files kept); flown by "
                        "--student")
    p.add_argument("--student", default=None,
                   help="with --from-round > 0 and flights, the student that flies it")
    p.add_argument("--executor", choices=("ray", "inline"), default="ray")
    p.add_argument("--name", default="imitation")
    p.add_argument("--out", default=None, help="default runs/imitation/NAME")
    args = p.parse_args(argv)
    for name in ("rounds", "teacher_designs", "starts", "fit_seeds"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} = {getattr(args, name)}; valid: >= 1")
    if args.teachers in args.keep:
        p.error(f"--keep {args.teachers} is the class --teachers teaches; valid: the others")
    if args.keep and args.kept_designs < 1:
        p.error(f"--kept-designs = {args.kept_designs}; valid: >= 1 with --keep")
    if args.anchor_designs < 0:
        p.error(f"--anchor-designs = {args.anchor_designs}; valid: >= 0")
    if not 0.0 < args.days <= 365.0:
        p.error(f"--days = {args.days}; valid: (0, 365]")
    if not 0.0 <= args.beta <= 1.0:
        p.error(f"--beta = {args.beta}; valid: [0, 1]")
    if not 0.0 <= args.anchor_weight < 1.0:
        p.error(f"--anchor-weight = {args.anchor_weight}; valid: [0, 1)")
    if not 0 <= args.from_round < args.rounds:
        p.error(f"--from-round = {args.from_round}; valid: 0 to --rounds - 1")
    if args.from_round and not args.fit_only and not args.student:
        p.error("--from-round > 0 flies a student: give --student")
    args.out = Path(args.out or Path("runs/imitation") / args.name)
    needed = range(args.rounds if args.fit_only else args.from_round)
    missing = [f"round_{r}.npz" for r in needed if not (args.out / f"round_{r}.npz").exists()]
    if missing:
        p.error(f"{', '.join(missing)} not in {args.out} (--fit-only and --from-round fit "
                "from the rounds already flown)")
    return args


def fly_round(args, r: int, student) -> dict:
    """Round r's flights, saved; their record."""
    t0 = time.perf_counter()
    tasks = flight_tasks(args.teacher_designs, args.anchor_designs, args.base, args.starts,
                         args.days, r, student, 1.0 if student is None else args.beta,
                         args.teachers, tuple(args.keep), args.kept_designs)
    results = []
    for k, res in enumerate(run_tasks(tasks, args.executor)):
        results.append(res)
        print(f"round {r}: {k + 1}/{len(tasks)} {res['name']} ({res['kind']}): "
              f"{len(res['labels'])} samples, {-np.median(res['work_per_day']) / 1e6:.3f} "
              f"MJ/d of drag work, tumbled {sum(res['tumbled'])}, {res['wall']:.0f} s",
              flush=True)
    save_round(args.out / f"round_{r}.npz", results)

    def of(kind):
        return [x for x in results if x["kind"] == kind]

    return {"flights_wall_s": time.perf_counter() - t0,
            "median_drag_work_per_day_J": {
                kind: float(-np.median([w for x in of(kind) for w in x["work_per_day"]]
                                       or [np.nan])) for kind in ("teacher", "anchor")},
            "tumbles": {kind: int(sum(sum(x["tumbled"]) for x in of(kind)))
                        for kind in ("teacher", "anchor")}}


def fit_round(args, r: int) -> list[dict]:
    """Round r's students, fitted on rounds 0-r; their records."""
    datasets = load_rounds([args.out / f"round_{k}.npz" for k in range(r + 1)])
    fits = []
    for seed in range(args.fit_seeds):
        folder = args.out / f"ppo-{args.name}r{r}-seed{seed}"
        t1 = time.perf_counter()
        fit = fit_student(args.base, datasets, folder, args.epochs, args.learning_rate,
                          anchor_weight=args.anchor_weight, seed=seed,
                          variant=f"{args.name}r{r}",
                          free_altitude=TEACHER_CLASSES[args.teachers].free_altitude)
        fits.append({"student": str(folder), "wall_s": time.perf_counter() - t1,
                     "mse_first_last": [fit["mse_history"][0], fit["mse_history"][-1]],
                     "samples": fit["samples"]})
    return fits


def main(argv=None) -> int:
    args = parse(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.widen_base:
        wide = args.out / "base-wide"
        if not (wide / "config.json").exists():
            widen_residual_frame(args.base, wide)
        args.widened_from, args.base = args.base, str(wide)
    if not args.fit_only:
        # Compile the planner's NLP once here, not in every worker at once.
        from baselines.optimal.planner import PlanNLP

        PlanNLP()
    record_path = args.out / "imitation.json"
    resumed = args.fit_only or args.from_round > 0
    record = json.loads(record_path.read_text()) if resumed and record_path.exists() \
        else {"rounds": []}
    earlier = record.get("arguments", [])
    record["arguments"] = (earlier if isinstance(earlier, list) else [earlier]) + \
        [{k: str(v) if isinstance(v, Path) else v for k, v in vars(args).items()}]
    student = args.student
    for r in range(args.from_round, args.rounds):
        if args.fit_only:  # the round's flights as recorded, its fits new
            kept = [e for e in record["rounds"] if e["round"] == r]
            entry = kept[0] if kept else {"round": r}
        else:
            entry = {"round": r, "flown_by": "teachers" if r == 0 else student} | \
                fly_round(args, r, student)
        entry["fits"] = fit_round(args, r)
        student = entry["fits"][0]["student"]
        record["rounds"] = sorted([e for e in record["rounds"] if e["round"] != r] + [entry],
                                  key=lambda e: e["round"])
        write_json(record_path, record)
        print(f"round {r} done; students {[f['student'] for f in entry['fits']]}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
