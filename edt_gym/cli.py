"""``edt-gym``: the commands users run, thin over the packages' functions.

    edt-gym evaluate [POLICY ...]     a campaign: policies x inclinations x K paired starts
    edt-gym report FOLDER ...         one report over campaigns of the same starts
    edt-gym train --algo ppo          one training run (a resumable run folder)
    edt-gym sweep ppo:hinge40 ...     training sweeps on Ray Tune (algo x variant x seed)
    edt-gym widen FOLDER ...          a strategy 2 sweep widened until its best chi is bracketed
    edt-gym limits FOLDER ...         the switch limit per design from strategy 2's sweep
    edt-gym reproduce                 the paper's Tables 3 and 4
    edt-gym benchmark [SECTION ...]   speed figures (medians after compilation)

Every command writes under ``runs/`` (relative to the current folder, ignored by git) unless
``--out`` names another folder; committed results are written only when asked for by path.
``edt-gym COMMAND --help`` lists each command's options.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

SHIPPED_AGENTS = ("results/agents/ppo_hinge20", "results/agents/ppo_hinge30",
                  "results/agents/ppo_hinge40",
                  "cap:89:shield:45:results/agents/generalist42")
"""The shipped agents the default campaign evaluates (relative to the source tree; a spec
may be ``shield:CHI:PATH``): of each specialist configuration, the seed that
agents.sweep.SELECTION_RULE chose from the training evaluations; the generalist, the one
the latest imitation round's rule chose and shipped: round 41's student ppo-dagger41r1-seed0
with round 42's flight on the paper's system (results/campaigns/imitation_r42/PROTOCOL.md),
after rounds 14, 19, 22, 25, 31 and 39 had put generalist19, 23, 25, 31 and 39 first.
generalist42 is generalist39's network moved to the tilt_wide frame and fitted to the hinge
40 specialist's currents on the paper's system (reversals included) in a DAgger round, the
other classes kept as anchors (agents.imitation); it keeps generalist23's training switch
(limits of 8-45 deg), and flies the paper's system behind 45 with the training's caps lifted
(campaigns.flights.PAPER_SYSTEM_FLIGHT), as it was chosen there."""
DEFAULT_AGENTS = ("results/agents/ppo_hinge30", "results/agents/ppo_hinge40",
                  "cap:89:shield:45:results/agents/generalist42")
"""The shipped agents of the default campaign: all but hinge 20, the slowest (it is in the
README's campaigns). With the others the default took 3.7-4.6 minutes on 2 cores with
generalist19 (220 and 274 s wall, nothing else running); with generalist23, 377 s on a day
the same machine took 310 s with generalist19; with generalist25 (generalist23's network
shape), 391 s on 2026-12-22, nothing else running; with generalist31 (the same shape), 282 s
on 2026-12-23, nothing else running (README, Speed); with generalist42 (the same shape), 436
s on 2026-12-24, nothing else running, a day the baselines' runs took 1.6 times as long."""
DEFAULT_BASELINES = ("strategy1:18", "strategy2:18", "strategy2:25", "rigid")


def in_source_tree(spec: str) -> str | None:
    """An agent spec relative to the source tree (a run folder, ``PATH@best``,
    ``shield:CHI:PATH``, or either behind ``cap:DEG:`` or ``equator:DEG:``) with its path
    made absolute; None if its model is not there."""
    from campaigns.policies import split_shield, unwrap

    prefix, inner = unwrap(spec)
    shield = split_shield(inner)
    chi, path = shield if shield else (None, inner)
    if not (REPO / path.split("@")[0] / "model.zip").exists():
        return None
    return prefix + (f"shield:{chi}:" if shield else "") + str(REPO / path)


def default_policies() -> list[str]:
    """The default campaign's policies: the default agents present and the baselines."""
    agents = [a for a in map(in_source_tree, DEFAULT_AGENTS) if a is not None]
    return agents + list(DEFAULT_BASELINES)


# ---------------------------------------------------------------- evaluate


def _add_evaluate(sub):
    p = sub.add_parser("evaluate", help="a campaign over paired random starts",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="""\
Evaluate policies as distributions over paired starts: every policy flies the same K
starts of each inclination, in batches on Ray (an embedded local instance bound to
127.0.0.1; --address or RAY_ADDRESS for a cluster). Writes runs.parquet, summary.json and
figures into runs/NAME/ (or --out) and prints the table. Exits 1 if any run failed.

Policies: strategy1:CHI, strategy2:CHI (comma lists sweep chi: strategy2:12,15,18),
strategy3[:W_E], rigid (the rigid-tether reference), tilt[:DEG] (the tilt hold at DEG,
default 35.26, behind the switch at chi 45, cap 45), a training run folder (PATH@best
for its best evaluation model; an agent trained behind the energy switch flies behind it),
shield:CHI:RUN (that agent behind the paper's energy switch at chi), or cap:DEG:SHIELDED
(a shielded agent with the switch's energy cap at a DEG pitch libration's). With none: the
shipped agents but hinge 20, strategies 1 (chi 18) and 2 (chi 18, 25) and the rigid
reference, at 44 and 65 deg, K = 16 random starts.""")
    p.add_argument("policies", nargs="*", help="policy specs (see above)")
    p.add_argument("--inclinations", nargs="+", type=float, default=[44.0, 65.0])
    p.add_argument("--designs", nargs="*", default=None, metavar="NN",
                   help="fly the held-out designs (campaigns/heldout_designs.json) instead "
                        "of the paper's system at --inclinations: all of them, or those "
                        "numbered (--designs 02 07)")
    p.add_argument("--design-set", choices=("heldout", "validation", "validation-equatorial",
                                             "validation-polar"),
                   default="heldout",
                   help="which designs --designs flies: the held-out set (the default), "
                        "the validation set a generalist's seed is chosen on "
                        "(campaigns/validation_designs.json) or the equatorial validation "
                        "set beside it (campaigns/validation_equatorial_designs.json, "
                        "validation 07-09) or the polar one "
                        "(campaigns/validation_polar_designs.json, validation 10-13)")
    p.add_argument("--paper-validation", action="store_true",
                   help="name the paper's system at --inclinations as validation cases "
                        "('validation paper 44 deg'), which edt-gym select chooses on "
                        "beside the validation designs (round 14's protocol)")
    p.add_argument("--starts", choices=("random", "paper"), default="random",
                   help="the start distribution (paper: the paper's single start)")
    p.add_argument("-k", "--count", type=int, default=None,
                   help="K starts per policy and inclination (16; 1 for --starts paper)")
    p.add_argument("--seed", type=int, default=0, help="the starts' seed")
    p.add_argument("--reference", default=None,
                   help="the policy the paired ratios are against (default: strategy2:18 "
                        "if it is among the policies)")
    p.add_argument("--name", default="evaluation", help="the campaign's name (runs/NAME)")
    p.add_argument("--out", type=Path, default=None, help="output folder (runs/NAME)")
    p.add_argument("--address", default=None, help="a Ray cluster's address")
    p.add_argument("--executor", choices=("ray", "inline"), default="ray",
                   help="inline: in this process, one task after the other (no Ray)")
    p.add_argument("--chunk-size", type=int, default=16, help="starts per task")
    p.add_argument("--max-days", type=float, default=365.0)
    p.add_argument("--field-model", default=None, help="igrf13 (default), igrf14, dipole")
    p.add_argument("--no-figures", action="store_true")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--resume", action="store_true",
                   help="keep the finished tasks of this campaign's folder, run the rest")
    p.set_defaults(run=_run_evaluate)


def _run_evaluate(args) -> int:
    from campaigns import CampaignSpec, Case, run_campaign
    from campaigns.designs import DESIGN_SETS, design_case, paper_validation_name, select_designs
    from campaigns.report import markdown_table

    policies = args.policies or default_policies()
    count = args.count if args.count is not None else (1 if args.starts == "paper" else 16)
    env = {"field_model": args.field_model} if args.field_model else {}
    if args.designs is not None and args.paper_validation:
        print("edt-gym evaluate: --paper-validation names the paper's system at "
              "--inclinations; it cannot go with --designs", file=sys.stderr)
        return 2
    if args.designs is not None:
        try:
            cases = [design_case(d) for d in select_designs(DESIGN_SETS[args.design_set](),
                                                              args.designs)]
        except ValueError as exc:
            print(f"edt-gym evaluate: {exc}", file=sys.stderr)
            return 2
    else:
        cases = [Case(inc, env=env, name=paper_validation_name(inc) if args.paper_validation
                      else "") for inc in args.inclinations]
    spec = CampaignSpec(policies, cases, count, args.starts, args.seed, None, args.max_days,
                        args.chunk_size, args.name)
    spec.reference = args.reference or ("strategy2:18" if "strategy2:18" in spec.policies
                                        else None)
    spec.__post_init__()
    out = args.out or Path("runs") / args.name
    n = len(spec.policies) * len(spec.cases) * spec.starts
    print(f"{args.name}: {len(spec.policies)} policies x {len(spec.cases)} cases x "
          f"K = {spec.starts} starts = {n} full deorbits ({args.executor}) -> {out}")
    result = run_campaign(spec, out, args.executor, args.address, not args.quiet,
                          not args.no_figures, args.resume)
    print()
    print(markdown_table(result.summary, spec.starts, spec.reference))
    print(f"wall time {result.wall_seconds:.0f} s; wrote {out}/runs.parquet, summary.json"
          + ("" if args.no_figures else " and figures"))
    if result.failed:
        print(f"{result.failed} run(s) failed: see the 'error' column of runs.parquet",
              file=sys.stderr)
        return 1
    return 0


def _add_report(sub):
    p = sub.add_parser("report", help="one report over campaign folders (same starts)",
                       description="Merge campaigns of the same start distribution and seed "
                       "(their runs pair) into one summary, table and set of figures.")
    p.add_argument("folders", nargs="+", type=Path)
    p.add_argument("--reference", default=None, help="the policy the paired ratios are against")
    p.add_argument("--name", default="report")
    p.add_argument("--out", type=Path, default=None, help="output folder (runs/NAME)")
    p.add_argument("--seed-reference", nargs="*", default=[], metavar="CASE=SPEC",
                   help="agents across their training seeds against SPEC in CASE, e.g. "
                   "'44 deg=strategy2:25' '65 deg=strategy2:18' (IQM, profiles)")
    p.add_argument("--aim-reference", default=None, metavar="SPEC",
                   help="the 65 deg aim of every agent against SPEC (e.g. strategy2:18)")
    p.add_argument("--generalists", nargs="*", default=[], metavar="SPEC",
                   help="per held-out design: these policies against strategy 2 at its "
                   "best stable chi and the rigid tether; a pattern such as "
                   "'shield:*:RUN' names the one spec flown on each design, and "
                   "'best:shield:*:RUN' the fastest stable of the limits it was flown "
                   "at there (strategy 2's best-chi rule)")
    p.set_defaults(run=_run_report)


def _run_report(args) -> int:
    from campaigns.questions import parse_references
    from campaigns.report import markdown_table, merge_campaigns

    out = args.out or Path("runs") / args.name
    try:
        refs = parse_references(args.seed_reference)
        result = merge_campaigns(args.folders, out, args.reference, args.name,
                                 seed_references=refs, generalists=args.generalists,
                                 aim_reference=args.aim_reference)
    except ValueError as exc:
        print(f"edt-gym report: {exc}", file=sys.stderr)
        return 2
    print(markdown_table(result.summary, result.spec.starts, args.reference))
    print((out / "answers.md").read_text())
    print(f"wrote {out}/summary.json, table.md, answers.md and figures")
    return 1 if result.failed else 0


# ---------------------------------------------------------------- train


def _add_train(sub):
    p = sub.add_parser("train", help="train a PPO or SAC agent (a resumable run folder)",
                       description="Train an agent on EDTDeorbit-v0's batched simulator with "
                       "a zoo-format hyperparameter file (agents/hyperparams/ALGO.yml); run "
                       "the same command after a kill and it resumes from the last "
                       "checkpoint.")
    p.add_argument("--algo", choices=("ppo", "sac"), required=True)
    p.add_argument("--env-id", default="EDTDeorbit-v0",
                   help="EDTDeorbit-v0 (the paper's system) or EDTDeorbit-v1 (any system)")
    p.add_argument("--variant", default=None,
                   help="a variant of the file's edt-gym section (e.g. hinge45)")
    p.add_argument("--timesteps", type=float, default=None,
                   help="total env steps (default: the file's n_timesteps)")
    p.add_argument("--n-envs", type=int, default=None)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE",
                   help="EDTDeorbit-v0 arguments over the file's, values as YAML")
    p.add_argument("--hyperparams", type=Path, default=None)
    p.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                   help="override hyperparameters, e.g. learning_rate=1e-4")
    p.add_argument("--out", type=Path, default=None,
                   help="the run folder (default runs/train/ALGO-VARIANT-seedN)")
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--fresh", action="store_true",
                   help="start over: the folder's checkpoints, evaluations and models go")
    p.set_defaults(run=_run_train)


def _run_train(args) -> int:
    import torch

    from agents.config import parse_kwargs
    from agents.training import build_config, train

    torch.set_num_threads(args.threads)
    config = build_config(args.algo, args.hyperparams, args.variant,
                          None if args.timesteps is None else int(args.timesteps),
                          args.n_envs, args.seed, parse_kwargs(args.env_kwargs),
                          parse_kwargs(args.set), args.env_id)
    out = args.out or Path("runs") / "train" / \
        f"{args.algo}-{args.variant or 'default'}-seed{args.seed}"
    summary = train(config, out, progress_bar=not args.no_progress, resume=not args.fresh)
    ev = summary["final_evaluation"]
    print(f"{args.algo}: {summary['num_timesteps']} steps in "
          f"{summary['wall_seconds_total']:.0f} s; final evaluation: reward "
          f"{ev['mean_reward']:.3f}, tumbles {ev['tumbles']}/{ev['episodes']}, max libration "
          f"{ev['max_max_libration_deg']} deg; wrote {out}")
    return 0


# ---------------------------------------------------------------- sweep


def _add_sweep(sub):
    p = sub.add_parser("sweep", help="training sweeps on Ray Tune (algo x variant x seed)",
                       description="Train every ALGO:VARIANT with every seed on Ray Tune "
                       "(embedded local Ray, or --address); the same command resumes a "
                       "killed sweep. Each trial is a run folder under runs/sweeps/NAME/runs.")
    p.add_argument("configurations", nargs="+", metavar="ALGO:VARIANT",
                   help="e.g. ppo:hinge40 sac:hinge40 (variants of agents/hyperparams)")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--env-id", default="EDTDeorbit-v0", help="EDTDeorbit-v0 or EDTDeorbit-v1")
    p.add_argument("--timesteps", type=float, default=None,
                   help="env steps per trial (default: the files' n_timesteps)")
    p.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                   help="override hyperparameters of every trial")
    p.add_argument("--name", default="sweep")
    p.add_argument("--out", type=Path, default=None, help="sweep folder (runs/sweeps/NAME)")
    p.add_argument("--address", default=None, help="a Ray cluster's address")
    p.add_argument("--max-concurrent", type=int, default=None)
    p.set_defaults(run=_run_sweep)


def _run_sweep(args) -> int:
    from agents.config import parse_kwargs
    from agents.sweep import run_sweep, select_shipped, tensorboard_hint

    configs = []
    for item in args.configurations:
        algo, _, variant = item.partition(":")
        configs.append((algo, variant or None))
    out = args.out or Path("runs") / "sweeps" / args.name
    trials = run_sweep(out, configs, args.seeds,
                       None if args.timesteps is None else int(args.timesteps),
                       parse_kwargs(args.set), args.address, args.max_concurrent,
                       args.env_id)
    for t in trials:
        ev = t["final_evaluation"]
        print(f"{t['algo']} {t['variant']} seed {t['seed']}: {t['num_timesteps']} steps, "
              f"{t['wall_seconds']:.0f} s, final evaluation reward {ev['mean_reward']:.3f}, "
              f"tumbles {ev['tumbles']}/{ev['episodes']}")
    for (algo, variant), t in select_shipped(trials).items():
        print(f"selected for {algo} {variant}: seed {t['seed']} ({t['run']})")
    print(tensorboard_hint(out))
    return 0


def _add_select(sub):
    p = sub.add_parser("select", help="choose a generalist's seed on the validation designs",
                       description="Rank the seeds of each training configuration by their "
                       "campaign over the validation designs (edt-gym evaluate RUN... "
                       "--designs --design-set validation) and name the one the rule "
                       "(agents.validation.VALIDATION_RULE) ships. Campaigns over held-out "
                       "designs are refused.")
    p.add_argument("folders", nargs="+", type=Path, help="validation campaign folders")
    p.add_argument("--out", type=Path, default=None,
                   help="the ranking's JSON (FOLDER/validation_selection.json of the first)")
    p.set_defaults(run=_run_select)


def _run_select(args) -> int:
    from agents.validation import (
        VALIDATION_RULE,
        load_validation_runs,
        scores_markdown,
        select_on_validation,
        validation_scores,
    )
    from edt_gym.io import write_json

    rows, max_days = load_validation_runs(args.folders)
    scores = validation_scores(rows, max_days)
    chosen = select_on_validation(scores)
    print(f"rule: {VALIDATION_RULE} (max_days {max_days:g})\n")
    print(scores_markdown(scores, chosen))
    for config, s in chosen.items():
        print(f"chosen for {config}: seed {s['seed']} ({s['policy']})")
    out = args.out or args.folders[0] / "validation_selection.json"
    write_json(out, {"rule": VALIDATION_RULE, "max_days": max_days,
                     "campaigns": [str(f) for f in args.folders], "scores": scores,
                     "chosen": {c: s["policy"] for c, s in chosen.items()},
                     "first": scores[0]["policy"] if scores else None})
    if scores:
        print(f"first of all configurations: {scores[0]['policy']}")
    print(f"wrote {out}")
    return 0


def _add_limits(sub):
    p = sub.add_parser("limits", help="the switch limit per design from strategy 2's sweep",
                       description="Per design of a campaign with strategy 2 over several "
                       "chi: the limit to fly an agent trained over switch limits behind "
                       "(campaigns.analysis.flight_limit): strategy 2's fastest stable chi; "
                       "where none arrives but some never tumble, the widest of those; "
                       "else the fallback. Prints the shield specs to fly and the fastest stable "
                       "chi's p95 peak libration (the polar class's cap is set from it, "
                       "campaigns.flights), and says where the fastest stable chi is the "
                       "widest swept (sweep wider there).")
    p.add_argument("folders", nargs="+", type=Path, help="campaign folders")
    p.add_argument("--range", nargs=2, type=float, default=None, metavar=("LOW", "HIGH"),
                   help="the agent's training range of limits [deg] (8 30; with "
                   "--generalist, the generalist's 8 45)")
    p.add_argument("--agent", default=None, help="the agent's run folder, for the specs (RUN; "
                   "with --generalist, the shipped generalist)")
    p.add_argument("--generalist", action="store_true",
                   help="also print the shipped generalist's whole flight per design "
                   "(campaigns.flights.generalist_flight: the strong-current, polar and "
                   "elsewhere rules), from the case's system and inclination")
    p.set_defaults(run=_run_limits)


def _run_limits(args) -> int:
    from campaigns.analysis import flight_limit
    from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST, polar_cap_deg
    from campaigns.report import load_campaign
    from campaigns.starts import Case

    if args.generalist and args.range is not None and \
            tuple(args.range) != FLIGHT_LIMIT_RANGE_DEG:
        low, high = FLIGHT_LIMIT_RANGE_DEG
        print(f"edt-gym limits: --generalist reads the limits in the generalist's training "
              f"range, --range {low:g} {high:g}; got --range {args.range[0]:g} "
              f"{args.range[1]:g}", file=sys.stderr)
        return 2
    limit_range = args.range or (FLIGHT_LIMIT_RANGE_DEG if args.generalist else (8.0, 30.0))
    agent = args.agent or (SHIPPED_GENERALIST if args.generalist else "RUN")
    rows, cases = [], {}
    for folder in args.folders:
        folder_rows, spec = load_campaign(folder)
        rows += folder_rows
        cases.update({c.label: c for c in map(Case.from_dict, spec.get("cases", []))})
    try:
        limits = [flight_limit(rows, c, *limit_range)
                  for c in sorted({r["case"] for r in rows})]
    except ValueError as exc:
        print(f"edt-gym limits: {exc}", file=sys.stderr)
        return 2
    for lim in limits:
        peak = "" if lim["peak_p95_deg"] is None else \
            f"; strategy 2's p95 peak there {lim['peak_p95_deg']:g} deg"
        if lim["peak_p95_deg"] is not None:
            try:
                peak += f", the polar class's cap {polar_cap_deg(lim['peak_p95_deg']):g}"
            except ValueError:  # a peak the cap is not defined for (polar_cap_deg's range)
                pass
            peak += "; its switch " + _binding(lim)
        print(f"{lim['case']}: chi {lim['chi_deg']:g} ({lim['why']}{peak}): "
              f"shield:{lim['chi_deg']:g}:{agent}")
        if args.generalist:
            print(f"{lim['case']}: generalist flight "
                  f"{_generalist_flight(cases.get(lim['case']), lim, agent)}")
    return 0


def _off_time_text(entry: dict) -> str:
    """'off X %', with its 95 % interval over the starts where there is one, of a
    ``flight_limit`` or ``widen.json`` entry."""
    off = f"off {100 * entry['off_fraction']:.1f} %"
    if entry["off_fraction_ci"] is not None:
        low, high = entry["off_fraction_ci"]
        off += f" [{100 * low:.1f}, {100 * high:.1f}]"
    return off


def _binding(lim: dict) -> str:
    """Whether strategy 2's switch binds at the limit, with its off-time's interval over
    the starts, and a warning where 5 % is inside it."""
    off = _off_time_text(lim)
    text = (f"binds ({off}, more than 5 %)" if lim["switch_binds"]
            else f"does not bind ({off}, at most 5 %)")
    if lim["switch_binds_settled"] is False:
        text += ("; 5 % is inside the off-time's interval, so another set of starts may "
                 "decide it the other way")
    return text


def _generalist_flight(case, lim: dict, agent: str) -> str:
    """The shipped generalist's spec on a campaign case, or why there is none."""
    from dataclasses import asdict

    from campaigns.flights import generalist_flight
    from edt_gym.params import TetherSystem

    if case is None:
        return "none (the case is not in the folders' campaign.json)"
    design = {**asdict(TetherSystem(**case.system)), "inclination_deg": case.inclination_deg}
    try:
        return generalist_flight(design, lim["chi_deg"], agent, lim["peak_p95_deg"],
                                 strategy2_switch_binds=lim["switch_binds"])
    except ValueError as exc:
        return f"none ({exc})"


def _add_widen(sub):
    p = sub.add_parser("widen", help="widen a chi sweep until its fastest stable chi is bracketed",
                       description="Of finished campaign folders with strategy 2 (or 1) over "
                       "several chi, from the same starts: on every case whose fastest stable "
                       "chi is the widest swept, fly the next wider chi (widest + --step, at "
                       "most --high) from the same starts, and again, until a wider chi than "
                       "the fastest stable has been flown (it tumbled or was slower) or --high "
                       "is reached (campaigns.widen). Each added chi is a campaign folder in "
                       "--out; widen.json lists per case the chi flown and the fastest stable. "
                       "Feed the folders with the sources to edt-gym limits or report.")
    p.add_argument("folders", nargs="+", type=Path, help="campaign folders (one start set)")
    p.add_argument("--step", type=float, default=5.0, help="[deg] between added chi (5)")
    p.add_argument("--high", type=float, default=70.0, help="[deg] the widest chi to fly (70)")
    p.add_argument("--family", choices=("strategy2", "strategy1"), default="strategy2")
    p.add_argument("--out", type=Path, default=Path("runs") / "widen",
                   help="folder of the added campaigns (runs/widen)")
    p.add_argument("--address", default=None, help="a Ray cluster's address")
    p.add_argument("--executor", choices=("ray", "inline"), default="inline",
                   help="inline (the default): in this process; ray: each added chi's "
                        "starts in batches on Ray")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_run_widen)


def _run_widen(args) -> int:
    from campaigns.policies import DIRECT
    from campaigns.widen import widen_sweep

    report = widen_sweep(args.folders, args.out, args.step, args.high,
                         DIRECT[args.family][0], args.executor, args.address,
                         not args.quiet)
    for c in report["cases"]:
        flown = ", ".join(f"{x:g}" for x in c["chi_flown"])
        if c["best"] is None:
            verdict = "no stable chi (not widened)"
        else:
            verdict = (f"fastest stable chi {c['chi_deg']:g} "
                       f"({c['median_days']:.1f} d, {_off_time_text(c)}), "
                       + ("bracketed" if c["bracketed"] else f"at the top ({args.high:g})"))
        added = f"; added {len(c['added'])}" if c["added"] else ""
        print(f"{c['case']}: chi {flown}: {verdict}{added}")
    print(f"wrote {args.out / 'widen.json'}")
    return 0


# ---------------------------------------------------------------- reproduce


def _add_reproduce(sub):
    p = sub.add_parser("reproduce", help="the paper's Tables 3 and 4",
                       description="Strategies 1 and 2 over chi at 44 and 65 deg from the "
                       "paper's start, beside the paper's deorbit days.")
    p.add_argument("--switch-test", choices=("literal", "physical"), default="literal")
    p.add_argument("--max-days", type=float, default=365.0)
    p.add_argument("--out", type=Path, default=Path("runs") / "reproduction")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(run=_run_reproduce)


def _run_reproduce(args) -> int:
    from baselines.reproduction import figure, run, table
    from edt_gym.io import prepare_output_dir, provenance, write_json

    out = prepare_output_dir(args.out)
    rows, wall, _ = run(args.switch_test, args.max_days, not args.no_progress)
    print(table(rows))
    verdicts = sum(r["verdict_matches"] for r in rows)
    errors = [abs(r["error_percent"]) for r in rows if r["error_percent"] is not None]
    print(f"\nstability verdicts matching the paper: {verdicts}/{len(rows)}; "
          f"deorbit times within 3 %: {sum(e <= 3 for e in errors)}/{len(errors)} "
          f"(max {max(errors) if errors else float('nan'):.2f} %); wall time {wall:.1f} s")
    stem = f"reproduction_{args.switch_test}"
    write_json(out / f"{stem}.json", {"switch_test": args.switch_test, "wall_seconds": wall,
                                      "provenance": provenance(), "rows": rows})
    figure(rows, out / f"{stem}.png")
    print(f"wrote {out / (stem + '.json')} and {out / (stem + '.png')}")
    return 0


# ---------------------------------------------------------------- benchmark


def _add_benchmark(sub):
    from edt_gym.benchmark import add_arguments

    p = sub.add_parser("benchmark", help="speed figures (medians after JIT compilation)")
    add_arguments(p)
    p.set_defaults(run=_run_benchmark)


def _run_benchmark(args) -> int:
    from edt_gym.benchmark import run

    return run(args)


def parser() -> argparse.ArgumentParser:
    """The command line of edt-gym and its subcommands."""
    ap = argparse.ArgumentParser(prog="edt-gym", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-v", "--verbose", action="store_true", help="log at INFO level")
    sub = ap.add_subparsers(dest="command", required=True)
    for add in (_add_evaluate, _add_report, _add_train, _add_sweep, _add_select, _add_widen,
                _add_limits, _add_reproduce, _add_benchmark):
        add(sub)
    return ap


def main(argv=None) -> int:
    """Run one edt-gym command; returns its exit status (2 for bad input)."""
    args = parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
        return args.run(args)
    except ValueError as exc:
        print(f"edt-gym {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
