"""Campaigns: a tiny campaign on local Ray writes its table, JSON and figures; the same seed
gives the same table; every policy flies the same starts; a separately started local
cluster gives the same table; the batched agent evaluation equals the single-env harness
step for step; failed tasks become failed rows; the statistics against hand-computed
cases."""

from __future__ import annotations

import json
import math
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from campaigns import CampaignSpec, Case, run_campaign
from campaigns.engine import read_runs
from campaigns.stats import (
    mean_ratio,
    median_interval,
    paired_bootstrap,
    stratified_bootstrap_iqm,
    wilson_interval,
)

pytestmark = pytest.mark.campaign

ROOT = Path(__file__).resolve().parents[1]
AGENT = ROOT / "results" / "agents" / "ppo_hinge"


def _tiny(name, **kw):
    return CampaignSpec(["strategy2:18", "rigid"], [Case(44.0), Case(65.0)], starts=4,
                        max_days=0.5, chunk_size=2, reference="strategy2:18", name=name, **kw)


def _table(rows):
    keys = ("policy", "case", "start", "days_simulated", "J", "peak_libration_deg",
            "pitch0_deg", "f107")
    return sorted(tuple(r[k] for k in keys) for r in rows)


@pytest.fixture(scope="module")
def embedded(tmp_path_factory):
    out = tmp_path_factory.mktemp("embedded")
    return run_campaign(_tiny("embedded"), out, executor="ray", progress=False), out


@pytest.mark.slow
def test_tiny_campaign_on_local_ray_writes_its_outputs(embedded):
    result, out = embedded
    assert result.failed == 0 and len(result.rows) == 2 * 2 * 4
    for name in ("runs.parquet", "runs.jsonl", "summary.json", "ecdf_days.png", "front.png",
                 "tumble_probability.png", "paired_ratios.png"):
        assert (out / name).exists(), name
    summary = json.loads((out / "summary.json").read_text(),
                         parse_constant=lambda c: pytest.fail(f"bare {c} in JSON"))
    stats = summary["statistics"]["44 deg"]
    assert stats["strategy2:18"]["runs"] == 4 and "paired" in stats["rigid"]
    assert summary["provenance"]["edt_gym"]
    rows = read_runs(out / "runs.parquet")
    assert _table(rows) == _table(result.rows)


@pytest.mark.slow
def test_starts_are_paired_and_the_seed_fixes_the_table(embedded, tmp_path):
    result, _ = embedded
    starts = {}
    for r in result.rows:
        key = (r["case"], r["start"])
        drawn = (r["pitch0_deg"], r["roll0_deg"], r["arg_latitude0_deg"],
                 r["greenwich_angle0_deg"], r["epoch_offset_days"], r["f107"])
        assert starts.setdefault(key, drawn) == drawn  # the same start for every policy
    assert len({v for v in starts.values()}) == 4  # and the 4 starts differ
    again = run_campaign(_tiny("again"), tmp_path / "a", executor="inline", progress=False,
                         figures=False)
    assert _table(again.rows) == _table(result.rows)
    other = run_campaign(_tiny("other", seed=1), tmp_path / "b", executor="inline",
                         progress=False, figures=False)
    assert _table(other.rows) != _table(result.rows)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow
def test_a_separately_started_local_cluster_gives_the_same_table(embedded, tmp_path):
    """`ray start --head` on 127.0.0.1 (a cluster of this machine), then --address; the
    cluster is stopped by its own process group at the end."""
    port = _free_port()
    env = dict(os.environ, RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER="0", NUMBA_NUM_THREADS="1")
    ray_bin = str(Path(sys.executable).with_name("ray"))
    head = subprocess.Popen([ray_bin, "start", "--head", "--node-ip-address=127.0.0.1",
                             f"--port={port}", "--num-cpus=2", "--include-dashboard=false",
                             "--disable-usage-stats", "--block"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    try:
        address = f"127.0.0.1:{port}"
        cmd = [sys.executable, "-m", "edt_gym.cli", "evaluate", "strategy2:18", "rigid",
               "--inclinations", "44", "65", "-k", "4", "--max-days", "0.5",
               "--chunk-size", "2", "--reference", "strategy2:18", "--address", address,
               "--out", str(tmp_path / "cluster"), "--quiet", "--no-figures"]
        deadline = time.time() + 60
        while True:
            probe = subprocess.run([ray_bin, "status", f"--address={address}"], env=env,
                                   capture_output=True, text=True)
            if probe.returncode == 0:
                break
            assert head.poll() is None and time.time() < deadline, "the head did not start"
            time.sleep(1.0)
        res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
        summary = json.loads((tmp_path / "cluster" / "summary.json").read_text())
        assert summary["address"] == address
    finally:
        os.killpg(head.pid, 15)
        head.wait(timeout=60)
    rows = read_runs(tmp_path / "cluster" / "runs.parquet")
    assert _table(rows) == _table(embedded[0].rows)


@pytest.mark.slow
def test_batched_agent_evaluation_equals_the_single_env_harness():
    """A trained agent on 3 starts in one batch (one predict on (3, 14) per period) against
    each start flown alone through gym.make('EDTDeorbitFull-v0') and predict: the same
    currents and states at every step over 6 hours, and the same J."""
    if not (AGENT / "model.zip").exists():
        pytest.skip("no shipped agent in this checkout")
    from campaigns.env_runner import run_in_env
    from campaigns.execute import PredictPolicy
    from campaigns.policies import build
    from campaigns.starts import draw_starts
    from edt_gym import Simulator

    case = Case(65.0)
    starts = draw_starts("random", 3, [0, 1, 2], case)
    sim = Simulator(orbit=[s.orbit for s in starts], libration=[s.libration for s in starts],
                    environment=[s.environment for s in starts])
    result = sim.run_deorbit(PredictPolicy(build(str(AGENT)), 3), max_days=0.25,
                             record_interval=60.0, progress=False)
    for j in range(3):
        ref = run_in_env(str(AGENT), case, "random", 3, j, 0.25)
        h = result.history[j]
        # The batch records each period's start state and the current decided there; the
        # env's info after a step carries that step's current.
        samples = ref["samples"][:-1]
        assert len(h["time_days"]) == len(samples) == 360
        np.testing.assert_allclose(h["current"], ref["samples"][1:, 4], rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(h["theta"], samples[:, 2], rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(h["a_osc"], samples[:, 1], rtol=1e-12)
        assert result.j_libration[j] == pytest.approx(ref["J_libration"], rel=1e-6)
        assert result.j_deorbit[j] == pytest.approx(ref["J_deorbit"], rel=1e-6)


@pytest.mark.slow
def test_a_failing_task_becomes_failed_rows(tmp_path):
    """A policy that fails in its worker (a run folder whose model is corrupt) is retried,
    then recorded as failed rows naming the error; the other policy's rows are there."""
    run = tmp_path / "broken"
    run.mkdir()
    (run / "config.json").write_text(json.dumps(
        {"algo": "ppo", "hyperparams": {"env_kwargs": {}}}))
    (run / "model.zip").write_bytes(b"not a zip")
    spec = CampaignSpec(["strategy2:18", str(run)], [Case(44.0)], starts=2, max_days=0.1,
                        name="failing")
    result = run_campaign(spec, tmp_path / "out", executor="ray", progress=False,
                          figures=False)
    failed = [r for r in result.rows if r["status"] == "failed"]
    assert len(failed) == 2 and all("cannot be read" in r["error"] for r in failed)
    assert sum(r["status"] == "ok" for r in result.rows) == 2
    res = subprocess.run([sys.executable, "-m", "edt_gym.cli", "evaluate", str(run),
                          "--inclinations", "44", "-k", "1", "--max-days", "0.05",
                          "--executor", "inline", "--out", str(tmp_path / "cli"), "--quiet",
                          "--no-figures"], capture_output=True, text=True, timeout=120)
    assert res.returncode == 1 and "failed" in res.stderr


def test_unwritable_output_is_refused_before_the_runs(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ValueError, match="not writable"):
        run_campaign(_tiny("x"), blocker / "sub", executor="inline", progress=False)


def test_wilson_interval_against_hand_computed_values():
    """p = k/n, z = 1.959964: center (p + z^2/2n)/(1 + z^2/n), half-width
    z sqrt(p(1-p)/n + z^2/4n^2)/(1 + z^2/n); 0 of 16 gives [0, 0.1936]."""
    z = 1.959963984540054
    for k, n in ((0, 16), (3, 20), (64, 64)):
        p = k / n
        center = (p + z * z / (2 * n)) / (1 + z * z / n)
        half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
        lo, hi = wilson_interval(k, n)
        assert lo == pytest.approx(center - half, abs=1e-12)
        assert hi == pytest.approx(center + half, abs=1e-12)
    assert wilson_interval(0, 16)[1] == pytest.approx(0.19361, abs=1e-5)


def test_paired_bootstrap_against_a_hand_computed_case():
    """Ratios a/b that are all 0.9 give 0.9 exactly; ratios 0.8, 0.9, 1.0, 1.1 (mean 0.95)
    give an interval that holds the mean and lies within the sample's range; with two pairs
    no interval is claimed."""
    b = np.array([100.0, 120.0, 140.0, 160.0])
    value, lo, hi = paired_bootstrap(0.9 * b, b, mean_ratio)
    assert value == pytest.approx(0.9)
    value, lo, hi = paired_bootstrap(np.array([0.8, 0.9, 1.0, 1.1]) * b, b, mean_ratio)
    assert value == pytest.approx(0.95) and 0.8 <= lo < 0.95 < hi <= 1.1
    value, lo, hi = paired_bootstrap(b[:2], b[:2], mean_ratio)
    assert value == 1.0 and math.isnan(lo) and math.isnan(hi)


def test_median_interval_against_the_binomial_order_statistics():
    """The interval [x_(r), x_(s)] holds the median with probability sum_{k=r}^{s-1}
    C(n, k) / 2^n: for n = 16, ranks 4 and 13 give 0.9787 and ranks 5 and 12 only 0.9232,
    so the 95 % interval of 16 shuffled values is their 4th and 13th smallest (computed here
    with math.comb, not scipy). Below 6 values no order statistics reach 95 %, and a
    non-finite value is refused."""
    n = 16

    def coverage(r, s):
        return sum(math.comb(n, k) for k in range(r, s)) / 2 ** n

    assert coverage(4, 13) == pytest.approx(0.97873, abs=1e-5) and coverage(5, 12) < 0.95
    values = np.random.default_rng(3).permutation(np.linspace(0.01, 0.16, n))
    ordered = np.sort(values)
    assert median_interval(values) == (pytest.approx(ordered[3], abs=1e-15),
                                       pytest.approx(ordered[12], abs=1e-15))
    assert all(math.isnan(x) for x in median_interval([0.1, 0.2, 0.3, 0.4, 0.5]))
    with pytest.raises(ValueError, match="non-finite"):
        median_interval([0.1, math.nan, 0.3, 0.4, 0.5, 0.6])


def test_interquartile_mean_and_its_stratified_bootstrap():
    """IQM of 1..8 is the mean of 3..6 = 4.5 (scipy's trim_mean at 25 %); the bootstrap over
    seeds within tasks keeps the interval inside the scores' range and around the IQM."""
    scores = np.arange(1.0, 9.0).reshape(4, 2)
    value, lo, hi = stratified_bootstrap_iqm(scores)
    assert value == pytest.approx(4.5) and 1.0 <= lo <= 4.5 <= hi <= 8.0


def test_heldout_designs_are_the_committed_draw():
    """The held-out set was drawn by campaigns.designs.draw_designs(12, 2026) before the
    generalist's training: the committed file is that draw, inside the training ranges of
    agents/hyperparams/ppo.yml's EDTDeorbit-v1 entry, and spread over the control
    authority (some designs where the switch must bind: C_u I_max > 2)."""
    from agents.config import load_hyperparams
    from campaigns.designs import DESIGN_RANGES, draw_designs, heldout_designs

    committed = heldout_designs()
    assert committed == json.loads(json.dumps(draw_designs(12, 2026)))
    hp, _ = load_hyperparams("ppo", env_id="EDTDeorbit-v1")
    train_ranges = hp["env_kwargs"]
    for d in committed:
        for key in ("main_mass", "sub_mass", "tether_length", "tether_linear_density",
                    "tether_diameter", "max_current", "initial_altitude", "goal_drop",
                    "eccentricity", "inclination_deg", "f107", "ap"):
            lo, hi = train_ranges[key]
            assert lo <= d[key] <= hi and DESIGN_RANGES[key][0] <= d[key], (d["name"], key)
    authority = [d["control_authority"] for d in committed]
    assert min(authority) < 0.1 and sum(a > 2 for a in authority) >= 3


def test_a_subset_of_the_heldout_designs_by_number():
    """--designs 07 2 'design 10': those three, in the file's order; none: all twelve; an
    unknown number is refused with the valid ones, also by the command line (exit 2)."""
    from campaigns.designs import heldout_designs, select_designs
    from edt_gym.cli import main

    designs = heldout_designs()
    picked = select_designs(designs, ["07", "2", "design 10"])
    assert [d["name"] for d in picked] == ["design 02", "design 07", "design 10"]
    assert select_designs(designs, []) == designs
    with pytest.raises(ValueError, match="valid: 01, 02"):
        select_designs(designs, ["13"])
    assert main(["evaluate", "rigid", "--designs", "13", "--quiet"]) == 2


@pytest.mark.slow
def test_the_embedded_ray_listens_on_loopback_only_and_its_tasks_use_one_thread():
    """Every listening socket of the embedded instance's processes is on 127.0.0.1; a task
    (num_cpus=1, as run_task is sent) sees one numba thread, so two tasks on two cores
    do not oversubscribe them with numba's parallel kernels."""
    import psutil
    import ray

    from campaigns.engine import start_ray

    assert start_ray(None)
    try:
        pids = {os.getpid()} | {p.pid for p in psutil.Process().children(recursive=True)}
        sockets = [c for c in psutil.net_connections("tcp")
                   if c.status == "LISTEN" and c.pid in pids]
        assert sockets
        assert all(c.laddr.ip in ("127.0.0.1", "::ffff:127.0.0.1") for c in sockets), sockets

        @ray.remote(num_cpus=1)
        def worker_threads():
            import numba
            return numba.get_num_threads(), os.environ.get("OMP_NUM_THREADS")

        assert ray.get([worker_threads.remote() for _ in range(2)]) == [(1, "1")] * 2
    finally:
        ray.shutdown()


def _row(policy, family, case, start, days, peak, on=1.0, tumbled=False, parameter=None):
    return {"policy": policy, "family": family, "label": policy, "parameter": parameter,
            "case": case, "start": start, "status": "ok", "days_goal_osculating": days,
            "days_goal_mean": days, "peak_libration_deg": peak, "tumbled": tumbled,
            "J": 0.0, "on_fraction": on, "wall_seconds": 1.0}


def test_report_questions_parse_and_refuse_bad_input():
    """CASE=SPEC references parse; anything else is refused with the expected form."""
    from campaigns.questions import parse_references

    assert parse_references(["44 deg=strategy2:25", "65 deg = strategy2:18"]) == {
        "44 deg": "strategy2:25", "65 deg": "strategy2:18"}
    for bad in ("44 deg", "=strategy2:18", "44 deg="):
        with pytest.raises(ValueError, match="CASE=SPEC"):
            parse_references([bad])


def test_analysis_against_hand_computed_cases():
    """Across seeds: seed ratios 0.8 and 0.9 in one case give an IQM of 0.85; the best
    stable chi skips the member that tumbled; dominance and the 65 deg aim on hand-made
    points."""
    from campaigns.analysis import across_seeds, aim_65, best_stable_chi, dominance
    from campaigns.stats import summarize

    rows = []
    for k in range(4):
        rows += [_row("s2", "strategy 2", "c", k, 100.0, 50.0, on=0.8, parameter=18.0),
                 _row("s2fast", "strategy 2", "c", k, 90.0, 60.0, parameter=25.0,
                      tumbled=k == 0),
                 _row("a0", "PPO hinge", "c", k, 80.0, 45.0),
                 _row("a1", "PPO hinge", "c", k, 90.0, 49.0)]
    seeds = across_seeds(rows, {"PPO hinge": ["a0", "a1"]}, {"c": "s2"})["PPO hinge"]
    assert seeds["per_seed_mean_ratio"] == [[0.8], [0.9]]
    assert seeds["iqm_ratio"] == pytest.approx(0.85) and seeds["tumbles"] == 0
    best = best_stable_chi(rows, "c")
    assert best["best"] == "s2" and best["chi_deg"] == 18.0 and best["switch_binds"]
    assert best["bracketed"] and best["widest_chi_deg"] == 25.0  # 25 tumbled: a boundary
    narrow = [r for r in rows if r["policy"] != "s2fast"]
    assert not best_stable_chi(narrow, "c")["bracketed"]  # 18 is the widest flown
    dom = dominance(summarize(rows))["c"]
    # s2 (100 d, 50 deg) is dominated by a0 and a1; s2fast (90 d, 60 deg) by both too.
    assert dom["all_dominated"] and set(dom["points"][0]["dominated_by"]) == {"a0", "a1"}
    aim = aim_65(rows, "a0", "s2", "c")
    assert aim["mean_ratio"] == pytest.approx(0.8) and aim["lower_peak_share"] == 1.0
    assert not aim["met"]  # 20 % sooner, not 25 %
    rows += [_row("a2", "PPO hinge", "c", k, 70.0, 40.0, tumbled=k == 3) for k in range(4)]
    fast_but_tumbling = aim_65(rows, "a2", "s2", "c")
    assert fast_but_tumbling["tumbles"] == 1 and not fast_but_tumbling["met"]


def test_mean_paired_ratio_over_the_starts_both_finished():
    """Ratios 0.8, 0.8, 1.0 on the starts both finished (start 3 tumbled for the policy and
    never arrived, so it is left out): mean 13/15 inside its bootstrap interval, which lies
    within the ratios' range; a reference never flown gives None."""
    from campaigns.analysis import mean_paired_ratio

    rows = []
    for k, days in enumerate((80.0, 80.0, 100.0, math.nan)):
        rows += [_row("s2", "strategy 2", "c", k, 100.0, 50.0, parameter=18.0),
                 _row("a", "PPO hinge", "c", k, days, 40.0, tumbled=k == 3)]
    mean, low, high = mean_paired_ratio(rows, "a", "s2", "c")
    assert mean == pytest.approx(13.0 / 15.0)
    assert 0.8 <= low <= mean <= high <= 1.0 and low < high
    assert mean_paired_ratio(rows, "a", "rigid", "c") is None
    # As a table cell: the interval where it is defined, the mean alone from one start.
    from campaigns.analysis import ratio_cell

    assert ratio_cell(rows, "a", "s2", "c") == f"{mean:.3f} [{low:.3f}, {high:.3f}]"
    assert ratio_cell(rows, "a", "rigid", "c") == "-"
    one = [r for r in rows if r["start"] == 2]
    assert ratio_cell(one, "a", "s2", "c") == "1.000"


def test_design_table_rows_from_hand_made_runs():
    """The per-design table: strategy 2's best stable chi (s2 at 18, the chi-25 member
    tumbled once), the first generalist with its mean paired ratio (80-86 over 100 days:
    0.830, its bootstrap interval inside the ratios' range) and
    the second's tumbles; a design where every start of the generalist tumbled reads
    "tumbles", one where most never arrived "> 365"."""
    from campaigns.analysis import design_report
    from campaigns.questions import design_table_markdown

    rows = []
    for k in range(4):
        rows += [_row("s2", "strategy 2", "design 01", k, 100.0, 50.0, on=0.8,
                      parameter=18.0),
                 _row("s2fast", "strategy 2", "design 01", k, 90.0, 60.0, parameter=25.0,
                      tumbled=k == 0),
                 _row("rigid", "rigid tether", "design 01", k, 70.0, 0.0),
                 _row("g0", "PPO hinge", "design 01", k, 80.0 + 2.0 * k, 45.0),
                 _row("g1", "PPO hinge", "design 01", k, math.nan if k == 1 else 85.0,
                      40.0, tumbled=k == 1),
                 _row("g0", "PPO hinge", "design 02", k, math.nan, 90.0, tumbled=True),
                 _row("g1", "PPO hinge", "design 02", k, math.nan, 20.0)]
    designs = design_report(rows, ["g0", "g1"], ["design 01", "design 02"])
    props = {"design 01": {"inclination_deg": 47.1, "sub_mass": 1.56,
                           "control_authority": 0.277}}
    table = design_table_markdown(designs, props, 365.0).splitlines()
    assert table[2].startswith("| 01 | 47 | 1.6 | 0.28 | 70.0 | 18, 100.0, 50.0, 20 % | "
                               "0 / 4, 83.0, 45.0, 0.830 [")
    lo, hi = (float(v) for v in table[2].split("0.830 [")[1].split("]")[0].split(", "))
    assert 0.80 <= lo < 0.83 < hi <= 0.86
    assert table[2].endswith("| 1 / 4, 85.0 |")
    assert "| 02 | - | - | - | - | none stable | 4 / 4, tumbles, 90.0, - |" in table[3]
    assert table[3].endswith("| 0 / 4, > 365 |")
    rows += [_row("s2", "strategy 2", "design 03", k, math.nan, 20.0, parameter=18.0)
             for k in range(4)]
    calm = design_table_markdown(design_report(rows, ["g0"], ["design 03"]), {}, 365.0)
    assert "| 1 chi without a tumble, but most starts do not arrive within 365 days |" in calm


def test_a_generalist_pattern_names_the_limit_flown_on_each_design():
    """'shield:*:g' picks, per design, the one spec flown there (behind 25 on design 01,
    behind 12 on design 02) and pairs it with that design's strategy 2 (ratios 0.9 and
    1.1); two matching specs in one design are refused."""
    from campaigns.analysis import design_report, spec_in_case

    rows = []
    for k in range(4):
        rows += [_row("s2", "strategy 2", "design 01", k, 100.0, 50.0, parameter=18.0),
                 _row("s2", "strategy 2", "design 02", k, 100.0, 50.0, parameter=18.0),
                 _row("shield:25:g", "PPO hinge (shield)", "design 01", k, 90.0, 45.0),
                 _row("shield:12:g", "PPO hinge (shield)", "design 02", k, 110.0, 30.0)]
    designs = design_report(rows, ["shield:*:g"], ["design 01", "design 02"])
    assert [d["generalists"][0]["policy"] for d in designs] == ["shield:25:g", "shield:12:g"]
    assert [d["generalists"][0]["ratio_vs_best_chi"] for d in designs] == \
        [pytest.approx(0.9), pytest.approx(1.1)]
    assert spec_in_case(rows, "shield:*:h", "design 01") == "shield:*:h"
    rows.append(_row("shield:20:g", "PPO hinge (shield)", "design 01", 0, 95.0, 40.0))
    with pytest.raises(ValueError, match="names one policy per case"):
        design_report(rows, ["shield:*:g"], ["design 01"])


def test_best_of_a_generalist_pattern_takes_its_fastest_stable_limit():
    """'best:shield:*:g' on a design flown behind three limits: behind 30 it is fastest
    (70 d) but tumbles once, so behind 20 (80 d, stable) is taken over 12 (90 d), and is
    paired with strategy 2 (ratio 0.8); on a design where every limit tumbled, the one with
    the fewest tumbles (behind 12: 1 against 4); the pattern without 'best:' still refuses
    three matches."""
    from campaigns.analysis import design_report, spec_in_case
    from campaigns.questions import answer
    from campaigns.stats import summarize

    rows = []
    for k in range(4):
        rows += [_row("s2", "strategy 2", "design 01", k, 100.0, 50.0, parameter=18.0),
                 _row("shield:12:g", "PPO hinge (shield)", "design 01", k, 90.0, 30.0),
                 _row("shield:20:g", "PPO hinge (shield)", "design 01", k, 80.0, 40.0),
                 _row("shield:30:g", "PPO hinge (shield)", "design 01", k, 70.0, 60.0,
                      tumbled=k == 2),
                 _row("shield:12:g", "PPO hinge (shield)", "design 02", k, 90.0, 70.0,
                      tumbled=k == 0),
                 _row("shield:20:g", "PPO hinge (shield)", "design 02", k, 80.0, 90.0,
                      tumbled=True)]
    assert spec_in_case(rows, "best:shield:*:g", "design 01") == "shield:20:g"
    assert spec_in_case(rows, "best:shield:*:g", "design 02") == "shield:12:g"
    designs = design_report(rows, ["best:shield:*:g"], ["design 01"])
    assert designs[0]["generalists"][0]["policy"] == "shield:20:g"
    assert designs[0]["generalists"][0]["ratio_vs_best_chi"] == pytest.approx(0.8)
    with pytest.raises(ValueError, match="best:shield"):
        spec_in_case(rows, "shield:*:g", "design 01")
    # The report accepts the prefixed pattern (it names policies among its rows).
    picked = answer(rows, summarize(rows), generalists=["best:shield:*:g"])["designs"]
    assert [d["generalists"][0]["policy"] for d in picked] == ["shield:20:g", "shield:12:g"]


def test_the_flight_limit_follows_strategy_2s_sweep():
    """Per design: strategy 2's fastest stable chi (design 01: 20 is faster than 12, 25
    tumbles once); where nothing arrives, the widest never-tumbling chi (design 02: 12,
    since 16 tumbles); the fallback where every chi tumbles (design 03); chi outside the
    training range is not considered (design 01 with range 8-15: 12, which is then the
    widest inside the range and so left open), a fastest stable chi that is the widest
    swept is marked open unless it is the range's top (design 04: 20), and a design
    without strategy 2 inside the range is refused."""
    from campaigns.analysis import flight_limit

    rows = []
    for k in range(4):
        rows += [_row("s2:12", "strategy 2", "design 01", k, 100.0, 20.0, parameter=12.0),
                 _row("s2:20", "strategy 2", "design 01", k, 90.0, 30.0, parameter=20.0),
                 _row("s2:25", "strategy 2", "design 01", k, 80.0, 40.0, parameter=25.0,
                      tumbled=k == 2),
                 _row("s2:8", "strategy 2", "design 02", k, math.nan, 20.0, parameter=8.0),
                 _row("s2:12", "strategy 2", "design 02", k, math.nan, 30.0, parameter=12.0),
                 _row("s2:16", "strategy 2", "design 02", k, math.nan, 80.0, parameter=16.0,
                      tumbled=k == 0),
                 _row("s2:12", "strategy 2", "design 03", k, math.nan, 90.0, parameter=12.0,
                      tumbled=True),
                 _row("s2:12", "strategy 2", "design 04", k, 100.0, 20.0, parameter=12.0),
                 _row("s2:20", "strategy 2", "design 04", k, 90.0, 30.0, parameter=20.0)]
    bracketed = flight_limit(rows, "design 01")
    assert bracketed["chi_deg"] == 20.0 and not bracketed["open"]
    assert bracketed["peak_p95_deg"] == 30.0  # chi 20's peak in every start
    inside = flight_limit(rows, "design 01", 8.0, 15.0)
    assert inside["chi_deg"] == 12.0 and inside["open"]
    widest_swept = flight_limit(rows, "design 04", 8.0, 45.0)
    assert widest_swept["chi_deg"] == 20.0 and widest_swept["open"]
    assert "sweep wider" in widest_swept["why"] and "up to 45" in widest_swept["why"]
    assert not flight_limit(rows, "design 04", 8.0, 20.0)["open"]  # the range's top
    widest = flight_limit(rows, "design 02")
    assert widest["chi_deg"] == 12.0 and widest["why"].startswith("widest")
    assert widest["peak_p95_deg"] is None  # no chi arrives, so no fastest stable one
    assert flight_limit(rows, "design 03", fallback=18.0)["chi_deg"] == 18.0
    with pytest.raises(ValueError, match=r"chi in \[30, 40\]"):
        flight_limit(rows, "design 01", 30.0, 40.0)


def test_the_flight_limit_says_whether_the_switch_binding_is_settled_over_the_starts():
    """The fastest stable chi's off-time (1 - on-time) over 16 starts: its median says
    whether the switch binds (> 5 %), and the median's 95 % interval (the 4th and 13th
    smallest off-times) whether that is settled. Off-times 6.0-7.5 % bind, settled; 2-9.5 %
    (median 5.75 %) bind, but 5 % is inside [3.5, 8] %; 3-4.5 % do not bind, settled. With
    4 starts there is no interval, so nothing is claimed settled."""
    from campaigns.analysis import flight_limit

    spreads = {"design 01": np.linspace(0.060, 0.075, 16),
               "design 02": np.linspace(0.02, 0.095, 16),
               "design 03": np.linspace(0.030, 0.045, 16), "design 04": np.full(4, 0.07)}
    rows = [_row("s2:20", "strategy 2", case, k, 90.0 + k, 30.0, on=1.0 - off, parameter=20.0)
            for case, offs in spreads.items() for k, off in enumerate(offs)]
    expected = {"design 01": (True, True), "design 02": (True, False),
                "design 03": (False, True), "design 04": (True, None)}
    for case, (binds, settled) in expected.items():
        limit = flight_limit(rows, case)
        offs = np.sort(spreads[case])
        assert limit["off_fraction"] == pytest.approx(np.median(offs), abs=1e-12), case
        assert limit["switch_binds"] is binds and limit["switch_binds_settled"] is settled, case
        if settled is None:
            assert limit["off_fraction_ci"] is None
        else:
            assert limit["off_fraction_ci"] == [pytest.approx(offs[3], abs=1e-12),
                                                pytest.approx(offs[12], abs=1e-12)], case
    assert flight_limit(rows, "design 02")["off_fraction_ci"] == [
        pytest.approx(0.035, abs=1e-12), pytest.approx(0.08, abs=1e-12)]


def test_a_killed_campaign_resumes(tmp_path):
    """Resumed, a campaign runs only the tasks not all recorded: here the table of a
    complete run with one task's rows removed from runs.jsonl gives the same table again,
    and another campaign in the same folder is refused."""
    spec = CampaignSpec(["strategy2:18", "rigid"], [Case(44.0)], starts=4, max_days=0.2,
                        chunk_size=2, name="r")
    full = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    lines = (tmp_path / "runs.jsonl").read_text().splitlines()
    dropped = [ln for ln in lines if '"policy": "rigid"' in ln and '"start": 3' in ln]
    assert len(dropped) == 1
    (tmp_path / "runs.jsonl").write_text("\n".join(ln for ln in lines if ln not in dropped))
    again = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False,
                         resume=True)
    assert _table(again.rows) == _table(full.rows)
    # A finished campaign as committed (runs.jsonl deleted) resumes from runs.parquet with
    # nothing to run: its rows are kept as they were, wall times included (a run again
    # would time itself anew).
    (tmp_path / "runs.jsonl").unlink()
    finished = run_campaign(spec, tmp_path, executor="inline", progress=False,
                            figures=False, resume=True)
    assert _table(finished.rows) == _table(full.rows)
    assert all(r["task_wall_seconds"] == o["task_wall_seconds"]
               for r, o in zip(finished.rows, again.rows))
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["runs"] == summary["kept_runs"] == 8  # its wall_seconds is this call's
    # Fewer policies: the kept runs serve; another day limit defines other runs.
    fewer = CampaignSpec(["rigid"], [Case(44.0)], starts=4, max_days=0.2, chunk_size=2,
                         name="r")
    kept = run_campaign(fewer, tmp_path, executor="inline", progress=False, figures=False,
                        resume=True)
    assert _table(kept.rows) == _table([r for r in full.rows if r["policy"] == "rigid"])
    other = CampaignSpec(["rigid"], [Case(44.0)], starts=4, max_days=0.3, name="r")
    with pytest.raises(ValueError, match="another campaign"):
        run_campaign(other, tmp_path, executor="inline", progress=False, resume=True)


def test_report_merges_campaigns_of_the_same_starts(tmp_path):
    """Two campaigns with the same distribution and seed pair in one report (the ratios of
    one's policy against the other's reference); another seed is refused."""
    from campaigns.report import merge_campaigns

    a = CampaignSpec(["strategy2:18"], [Case(44.0)], starts=3, max_days=0.2, name="a")
    b = CampaignSpec(["rigid"], [Case(44.0)], starts=3, max_days=0.2, name="b")
    run_campaign(a, tmp_path / "a", executor="inline", progress=False, figures=False)
    run_campaign(b, tmp_path / "b", executor="inline", progress=False, figures=False)
    merged = merge_campaigns([tmp_path / "a", tmp_path / "b"], tmp_path / "m",
                             reference="strategy2:18")
    assert merged.summary["44 deg"]["rigid"]["paired"]["pairs"] == 0  # none reached the goal
    assert (tmp_path / "m" / "table.md").exists() and (tmp_path / "m" / "front.png").exists()
    assert (tmp_path / "m" / "answers.md").exists()
    with pytest.raises(ValueError, match="not among the report's cases"):
        merge_campaigns([tmp_path / "a", tmp_path / "b"], tmp_path / "m",
                        seed_references={"65 deg": "strategy2:18"})
    c = CampaignSpec(["rigid"], [Case(44.0)], starts=3, max_days=0.2, seed=5, name="c")
    run_campaign(c, tmp_path / "c", executor="inline", progress=False, figures=False)
    with pytest.raises(ValueError, match="do not pair"):
        merge_campaigns([tmp_path / "a", tmp_path / "c"], tmp_path / "n")


def test_campaigns_fly_an_agent_in_its_action_frame():
    """PredictPolicy turns a policy's actions into currents in the policy's action frame:
    a constant 0.5 from a policy trained in the EMF frame gives 0.5 I_max sgn(E_m) at every
    period (E_m of the period's start, as recorded), over a retrograde orbit where E_m
    changes sign; a policy without a frame (the first agents) gives 0.5 I_max."""
    from campaigns.execute import PredictPolicy
    from edt_gym import InitialOrbit, Simulator

    class Constant:
        n_obs = 14

        def __init__(self, frame=None):
            if frame:
                self.action_frame = frame

        def predict(self, obs, *args):
            return np.full((len(obs), 1), 0.5, dtype=np.float32), None

    for frame, signed in (("emf", True), (None, False)):
        sim = Simulator(orbit=InitialOrbit(inclination_deg=97.0))
        h = sim.run_deorbit(PredictPolicy(Constant(frame), 1), max_days=0.2,
                            record_interval=60.0, progress=False).history[0]
        expected = 0.05 * (np.sign(h["emf"]) if signed else 1.0)
        np.testing.assert_allclose(h["current"], expected, rtol=1e-6)
        assert not signed or set(np.sign(h["emf"])) == {-1.0, 1.0}


def test_edt_gym_limits_reads_the_committed_held_out_sweep(capsys):
    """`edt-gym limits` over strategy 2's committed held-out sweep (32 starts of chi 5-25)
    names, within the range 8-30, the limits of the design table's best stable chi, the
    widest never-tumbling chi where nothing arrives (06: 25, 08: 8) and the fallback 20
    where every chi tumbles (04, 05). There 01's and 07's fastest stable chi (25) is the
    widest swept, and it says so; with round 25's wider sweep (chi 30-70) and the range
    8-45, 01's limit is 40 and 07's stays 25, neither open, each printed with its p95 peak
    libration."""
    from edt_gym.cli import REPO, main

    folder = REPO / "results/campaigns/designs32/sources/designs32_baselines"
    assert main(["limits", str(folder), "--agent", "A"]) == 0
    got = dict(line.split(": ", 1)[0:1] + [line.rsplit(":", 2)[1]]
               for line in capsys.readouterr().out.splitlines())
    assert got == {"design 01": "25", "design 02": "16", "design 03": "16",
                   "design 04": "20", "design 05": "20", "design 06": "25",
                   "design 07": "25", "design 08": "8", "design 09": "12",
                   "design 10": "8", "design 11": "12", "design 12": "12"}
    assert main(["limits", str(folder), "--range", "30", "40"]) == 2
    assert "no strategy 2 run with chi in [30, 40]" in capsys.readouterr().err
    assert main(["limits", str(folder)]) == 0
    open_ = {line.split(": ", 1)[0] for line in capsys.readouterr().out.splitlines()
             if "sweep wider" in line}
    assert open_ == {"design 01", "design 07"}
    wide = REPO / "results/campaigns/designs32/sources/designs32_s2wide"
    assert main(["limits", str(folder), str(wide), "--range", "8", "45"]) == 0
    lines = {line.split(": ", 1)[0]: line for line in capsys.readouterr().out.splitlines()}
    assert lines["design 01"].endswith("shield:40:RUN")
    assert lines["design 07"].endswith("shield:25:RUN")
    assert "sweep wider" not in lines["design 01"] + lines["design 07"]
    # The fastest stable chi's p95 peak, as the held-out table states it (58.9 and 38.2).
    assert "strategy 2's p95 peak there 58.9 deg" in lines["design 01"]
    assert "strategy 2's p95 peak there 38.2 deg" in lines["design 07"]
    # and the polar class's cap there: a roll of 38.2 - 1 deg has a 44.3 deg pitch's energy
    # (asin(sqrt(4/3) sin 37.2 deg) = 44.28 deg).
    assert "the polar class's cap 44.3" in lines["design 07"]
