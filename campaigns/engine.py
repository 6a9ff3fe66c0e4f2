"""The campaign executor: tasks of chunks of starts, run on Ray (an embedded local
instance bound to loopback, or a cluster by address) or inline in this process, with the
rows streamed to the output as tasks finish.

On Ray a failed task is retried once; if it fails again its runs are recorded as failed
rows with the error, never dropped. The outputs under the campaign's folder:

- ``runs.jsonl`` (one row per run, appended as tasks finish) and ``runs.parquet`` (the
  same table, rewritten as they do);
- ``summary.json`` (the campaign, the statistics per case and policy, provenance);
- the figures of ``campaigns.figures``.
"""

from __future__ import annotations

import json
import logging
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from campaigns.execute import failed_rows, run_task
from campaigns.policies import describe, expand
from campaigns.starts import Case, check_distribution
from edt_gym.io import json_safe, prepare_output_dir, provenance, write_json

log = logging.getLogger(__name__)

WORKER_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "OPENBLAS_NUM_THREADS": "1"}
"""Each task runs on one core: its numba kernels and torch use one thread."""


@dataclass
class CampaignSpec:
    """Policies x cases x K starts of a named distribution drawn with a seed."""

    policies: list
    """Policy specs (``campaigns.policies``)."""
    cases: list
    """``Case`` objects (inclination, system, env arguments)."""
    starts: int = 16
    """K: starts per policy and case (the same K for every policy)."""
    distribution: str = "random"
    seed: int = 0
    reference: str | None = None
    """The policy spec the paired ratios are taken against."""
    max_days: float = 365.0
    chunk_size: int = 16
    """Starts per task (one batched Simulator each)."""
    name: str = "campaign"

    def __post_init__(self):
        self.policies = expand(self.policies)
        if not self.policies:
            raise ValueError("a campaign needs at least one policy")
        for spec in self.policies:
            describe(spec)  # a bad spec fails now, not in a worker
        self.cases = [c if isinstance(c, Case) else Case.from_dict(c) for c in self.cases]
        if not self.cases:
            raise ValueError("a campaign needs at least one case")
        check_distribution(self.distribution)
        for name in ("starts", "chunk_size"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} = {value!r} must be an integer >= 1")
        if self.distribution == "paper" and self.starts != 1:
            raise ValueError("the 'paper' start distribution has one start: use starts=1")
        if self.reference is not None and self.reference not in self.policies:
            raise ValueError(f"reference = {self.reference!r} is not one of the policies")
        if not 0 < float(self.max_days) <= 3650:
            raise ValueError(f"max_days = {self.max_days!r}; valid: (0, 3650]")

    def tasks(self) -> list[dict]:
        """Every (policy, case, chunk of starts), the slow policies first."""
        out = []
        for case in self.cases:
            for spec in self.policies:
                for lo in range(0, self.starts, self.chunk_size):
                    out.append({"policy": spec, "case": case.as_dict(),
                                "distribution": self.distribution, "seed": self.seed,
                                "indices": list(range(lo, min(lo + self.chunk_size,
                                                              self.starts))),
                                "max_days": float(self.max_days)})
        # Python-policy tasks (strategy 3, agents) take longest: start them first.
        return sorted(out, key=lambda t: describe(t["policy"]).family.startswith(
            ("strategy 1", "strategy 2", "rigid")))

    def as_dict(self) -> dict:
        d = asdict(self)
        d["cases"] = [c.as_dict() for c in self.cases]
        return d


@dataclass
class CampaignResult:
    """A finished campaign: its spec, every run's row, the statistics and the folder."""

    spec: CampaignSpec
    rows: list = field(default_factory=list)
    summary: dict = field(default_factory=dict)
    out_dir: Path | None = None
    wall_seconds: float = 0.0

    @property
    def failed(self) -> int:
        return sum(r["status"] != "ok" for r in self.rows)


class _Output:
    """The rows as they come: appended to runs.jsonl, runs.parquet rewritten. With
    ``kept`` (a resumed campaign's rows), the file starts with them."""

    def __init__(self, out_dir: Path, kept=()):
        self.dir = out_dir
        self.rows: list[dict] = list(kept)
        self.jsonl = out_dir / "runs.jsonl"
        self.jsonl.write_text("".join(json.dumps(json_safe(r), allow_nan=False) + "\n"
                                      for r in self.rows))

    def add(self, rows):
        self.rows += rows
        with open(self.jsonl, "a") as f:
            for r in rows:
                f.write(json.dumps(json_safe(r), allow_nan=False) + "\n")
        write_parquet(self.dir / "runs.parquet", self.rows)


def write_parquet(path: Path, rows: list[dict]):
    """The run table as Parquet (pyarrow), written to a temporary name and renamed."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pylist([json_safe(r) for r in rows])
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def read_runs(path) -> list[dict]:
    """The rows of a campaign's runs.parquet (None read back as NaN for metrics)."""
    import pyarrow.parquet as pq

    return [_nan_for_null(r) for r in pq.read_table(path).to_pylist()]


def _nan_for_null(row: dict) -> dict:
    """A stored row with its metrics' nulls read back as NaN (the text fields keep None)."""
    return {k: (float("nan") if v is None and k not in ("error", "policy_summary",
                                                        "parameter") else v)
            for k, v in row.items()}


def start_ray(address: str | None = None):
    """ray.init: with no address (and no RAY_ADDRESS) an embedded local instance bound to
    127.0.0.1 that stops with this process; else the cluster at that address. Returns
    True if this call started Ray."""
    import ray
    from ray._private import ray_constants

    if ray.is_initialized():
        return False
    if ray_constants.ENABLE_RAY_CLUSTER and not (address or os.environ.get("RAY_ADDRESS")):
        raise RuntimeError("ray was imported before campaigns and would listen on every "
                           "network interface; set RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0 before "
                           "importing ray (importing campaigns first does it)")
    # With no address ray.init() would join any cluster `ray start` left registered on
    # this machine (even a dead one); "local" always starts the embedded instance.
    address = address or os.environ.get("RAY_ADDRESS") or "local"
    env = dict(WORKER_ENV)
    if "PYTHONPATH" in os.environ:  # a source tree the driver runs from, not the installed one
        env["PYTHONPATH"] = os.environ["PYTHONPATH"]
    ray.init(address=address, include_dashboard=False, log_to_driver=False,
             runtime_env={"env_vars": env}, configure_logging=False)
    return True


def _resumable(out_dir: Path, spec: CampaignSpec, tasks: list[dict]):
    """(rows to keep, tasks still to run) of a campaign folder killed part-way: the tasks
    whose every run is recorded as ok are not run again. The folder's campaign may differ
    in its policies and cases (a run is kept where this campaign has the same one), not in
    what defines a run otherwise: the start distribution, the seed, the day limit. The rows
    are runs.jsonl's, or runs.parquet's where runs.jsonl is gone (a finished campaign as
    committed: its folder resumes with nothing to run)."""
    from edt_gym.io import read_json

    saved = out_dir / "campaign.json"
    jsonl, parquet = out_dir / "runs.jsonl", out_dir / "runs.parquet"
    if not saved.exists() or not (jsonl.exists() or parquet.exists()):
        return [], tasks
    old = read_json(saved, "campaign description")
    new = json_safe(spec.as_dict())
    same = ("distribution", "seed", "max_days")
    old_cases = {c["name"]: c for c in old["cases"]}
    if any(old[k] != new[k] for k in same) or any(
            c["name"] in old_cases and old_cases[c["name"]] != c for c in new["cases"]):
        raise ValueError(f"{out_dir} holds another campaign (another start distribution, "
                         "seed, day limit or case definition); use a new --out (or --name) "
                         "or delete it")
    if jsonl.exists():
        rows = [_nan_for_null(json.loads(line))
                for line in jsonl.read_text().splitlines() if line.strip()]
    else:
        rows = read_runs(parquet)
    done = {(r["policy"], r["case"], r["start"]) for r in rows if r["status"] == "ok"}
    todo, keep_keys = [], set()
    for t in tasks:
        keys = {(t["policy"], Case.from_dict(t["case"]).label, k) for k in t["indices"]}
        if keys <= done:
            keep_keys |= keys
        else:
            todo.append(t)
    return [r for r in rows if (r["policy"], r["case"], r["start"]) in keep_keys], todo


def run_campaign(spec: CampaignSpec, out_dir, executor: str = "ray",
                 address: str | None = None, progress: bool = True,
                 figures: bool = True, resume: bool = False) -> CampaignResult:
    """Run a campaign; write its outputs into out_dir (checked writable first). resume:
    keep the finished tasks of a campaign killed part-way in out_dir, run the rest."""
    from campaigns.stats import summarize

    if executor not in ("ray", "inline"):
        raise ValueError(f"executor = {executor!r}; valid: 'ray', 'inline'")
    out_dir = prepare_output_dir(out_dir)
    tasks = spec.tasks()
    kept, tasks = _resumable(out_dir, spec, tasks) if resume else ([], tasks)
    write_json(out_dir / "campaign.json", spec.as_dict())
    output = _Output(out_dir, kept)
    n_runs = sum(len(t["indices"]) for t in tasks)
    bar = _progress(progress, n_runs, spec.name)
    t0 = time.perf_counter()
    try:
        if executor == "inline":
            for task in tasks:
                try:
                    rows = run_task(task)
                except Exception as exc:  # noqa: BLE001 - recorded as failed rows
                    rows = failed_rows(task, f"{type(exc).__name__}: {exc}")
                output.add(rows)
                _tick(bar, rows)
        else:
            _run_on_ray(tasks, output, bar, address)
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t0
    rows = sorted(output.rows, key=lambda r: (r["case"], spec.policies.index(r["policy"]),
                                              r["start"]))
    write_parquet(out_dir / "runs.parquet", rows)
    result = CampaignResult(spec, rows, summarize(rows, spec.reference), out_dir, wall)
    write_json(out_dir / "summary.json",
               {"campaign": spec.as_dict(), "executor": executor,
                "address": address or os.environ.get("RAY_ADDRESS"), "wall_seconds": wall,
                "runs": len(rows), "kept_runs": len(kept), "failed": result.failed,
                "provenance": provenance(),
                "statistics": result.summary})
    if figures:
        from campaigns.figures import campaign_figures

        campaign_figures(result, out_dir)
    return result


def _run_on_ray(tasks, output, bar, address):
    import ray

    started = start_ray(address)
    try:
        remote = ray.remote(run_task).options(num_cpus=1, max_retries=1,
                                              retry_exceptions=True)
        pending = {remote.remote(task): task for task in tasks}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            ref = done[0]
            task = pending.pop(ref)
            try:
                rows = ray.get(ref)
            except Exception as exc:  # noqa: BLE001 - failed twice: recorded, not dropped
                cause = getattr(exc, "cause", None) or exc
                rows = failed_rows(task, f"{type(cause).__name__}: {cause}")
                log.warning("task %s (%s, starts %s) failed twice: %s", task["policy"],
                            task["case"]["name"], task["indices"], cause)
            output.add(rows)
            _tick(bar, rows)
    finally:
        if started:
            ray.shutdown()


def _progress(enabled, total, name):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="run", file=sys.stderr, desc=name)


def _tick(bar, rows):
    if bar is not None:
        bar.update(len(rows))
        failed = sum(r["status"] != "ok" for r in rows)
        if failed:
            bar.set_postfix(failed=failed)
