"""campaigns.widen: a chi sweep widened until its fastest stable chi is bracketed, on
hand-made sweeps (a made-up runner whose days and tumbles are known functions of chi) and
on the paper's strategy 1 boundary (Table 3)."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from campaigns import CampaignSpec, Case, run_campaign
from campaigns.engine import write_parquet
from campaigns.widen import next_chi, widen_sweep
from edt_gym.io import write_json

K = 4


def _rows(policy, case, chi, tumble_above, test=""):
    """K runs of strategy 2 at chi: 100 - chi days (faster with chi), tumbling above
    ``tumble_above`` in start 1 only."""
    return [{"policy": policy + test, "family": "strategy 2", "label": policy,
             "parameter": float(chi), "case": case, "start": k, "status": "ok",
             "days_goal_osculating": 100.0 - chi + 0.1 * k, "days_goal_mean": 100.0 - chi,
             "peak_libration_deg": 20.0 + chi, "tumbled": chi > tumble_above and k == 1,
             "J": 0.0, "on_fraction": 0.9, "wall_seconds": 1.0} for k in range(K)]


BOUNDARY = {"design 01": 32.0, "design 02": 14.0, "design 03": 1.0}
"""Per case, the chi above which a start tumbles."""


def _source(tmp_path, chis, test=""):
    """A finished campaign folder: strategy 2 at chis on three designs, K starts."""
    cases = [Case(44.0, name=name) for name in BOUNDARY]
    spec = CampaignSpec([f"strategy2:{c:g}{test}" for c in chis], cases, starts=K,
                        max_days=200.0, name="sweep")
    rows = [r for name, top in BOUNDARY.items() for c in chis
            for r in _rows(f"strategy2:{c:g}", name, c, top, test)]
    folder = tmp_path / "sweep"
    folder.mkdir()
    write_json(folder / "campaign.json", spec.as_dict())
    write_parquet(folder / "runs.parquet", rows)
    return folder


def _fake_run(flown):
    """run_campaign's stand-in: the made-up sweep's rows for the spec's one chi."""
    def run(spec, out_dir, **kwargs):
        assert kwargs["resume"] and spec.starts == K and spec.max_days == 200.0
        (policy,), (case,) = spec.policies, spec.cases
        chi = float(policy.split(":")[1])
        flown.append((case.label, policy))
        return SimpleNamespace(rows=_rows(f"strategy2:{chi:g}", case.label, chi,
                                          BOUNDARY[case.label],
                                          policy[len(f"strategy2:{chi:g}"):]),
                               failed=0)
    return run


def test_widening_flies_wider_chi_until_the_fastest_stable_is_bracketed(tmp_path):
    """From a sweep at 10 and 20 (each faster than the last): design 01 (tumbling above 32)
    gets 25, 30 and 35, and 35 tumbles, so 30 is the fastest stable, bracketed; design 02
    (tumbling above 14) is bracketed already (20 tumbled), best 10, nothing flown; design 03
    tumbles at every chi, and a wider chi is not flown. widen.json says so, strictly."""
    flown = []
    report = widen_sweep([_source(tmp_path, [10, 20])], tmp_path / "w", step=5.0, high=70.0,
                         run=_fake_run(flown), say=lambda _: None)
    assert flown == [("design 01", "strategy2:25"), ("design 01", "strategy2:30"),
                     ("design 01", "strategy2:35")]
    by_case = {c["case"]: c for c in report["cases"]}
    assert by_case["design 01"]["chi_flown"] == [10.0, 20.0, 25.0, 30.0, 35.0]
    assert by_case["design 01"]["chi_deg"] == 30.0 and by_case["design 01"]["bracketed"]
    assert by_case["design 01"]["added"] == ["design_01_chi25", "design_01_chi30",
                                             "design_01_chi35"]
    assert by_case["design 02"]["chi_deg"] == 10.0 and by_case["design 02"]["added"] == []
    assert by_case["design 03"]["best"] is None and by_case["design 03"]["added"] == []
    # Off 10 % in every start; K = 4 is too few for a 95 % interval of the median.
    assert by_case["design 01"]["off_fraction"] == pytest.approx(0.1)
    assert by_case["design 01"]["off_fraction_ci"] is None
    assert by_case["design 01"]["switch_binds_settled"] is None
    assert by_case["design 03"]["off_fraction"] is None
    written = json.loads((tmp_path / "w" / "widen.json").read_text())
    assert written["cases"] == json.loads(json.dumps(report["cases"]))


def test_widening_stops_at_the_top_and_keeps_the_switch_test(tmp_path):
    """With the top at 28 and steps of 5: 25, then 28 (not 30), where the sweep stops
    unbracketed, at the top; the added chi fly the sources' switch test (physical)."""
    flown = []
    report = widen_sweep([_source(tmp_path, [10, 20], ":physical")], tmp_path / "w",
                         step=5.0, high=28.0, run=_fake_run(flown), say=lambda _: None)
    assert flown == [("design 01", "strategy2:25:physical"),
                     ("design 01", "strategy2:28:physical")]
    one = report["cases"][0]
    assert one["chi_deg"] == 28.0 and not one["bracketed"] and one["at_top"]


def test_next_chi_and_bad_input():
    """next_chi: the widest plus the step where the fastest stable is the widest, None
    where bracketed or at the top. Bad steps, tops and families are refused by name."""
    rows = _rows("strategy2:10", "d", 10, 32) + _rows("strategy2:20", "d", 20, 32)
    assert next_chi(rows, "d", step=5.0, high=70.0) == 25.0
    assert next_chi(rows, "d", step=5.0, high=22.0) == 22.0
    assert next_chi(rows, "d", step=5.0, high=20.0) is None
    assert next_chi(rows + _rows("strategy2:40", "d", 40, 32), "d") is None  # 40 tumbled
    with pytest.raises(ValueError, match="step"):
        widen_sweep([], "unused", step=0.0)
    with pytest.raises(ValueError, match="high"):
        widen_sweep([], "unused", high=90.0)
    with pytest.raises(ValueError, match="family"):
        widen_sweep([], "unused", family="rigid tether")
    with pytest.raises(ValueError, match="at least one"):
        widen_sweep([], "unused")


def test_widening_refuses_folders_that_do_not_pair(tmp_path):
    """Sources of another seed (other starts) are refused before anything flies."""
    a = _source(tmp_path, [10, 20])
    spec = json.loads((a / "campaign.json").read_text())
    b = tmp_path / "other"
    b.mkdir()
    write_json(b / "campaign.json", dict(spec, seed=7))
    (b / "runs.parquet").write_bytes((a / "runs.parquet").read_bytes())
    with pytest.raises(ValueError, match="do not pair"):
        widen_sweep([a, b], tmp_path / "w", run=_fake_run([]))


@pytest.mark.slow
def test_widening_finds_the_papers_boundary_for_strategy_1(tmp_path):
    """On a case whose boundary is known: strategy 1 at 44 deg from the paper's start is
    stable up to chi = 18 deg and tumbles at 21 deg (Table 3; here it tumbles on day 4.2,
    and chi 18 deorbits in 130 days). Widened from chi 15 in steps of 3, the sweep flies 18
    (faster, so still the widest) and 21 (tumbles), and stops: 18 is the fastest stable,
    bracketed, with the switch binding (strategy 1 at chi 18 is on about 76 % of the
    time)."""
    from campaigns.analysis import best_stable_chi

    spec = CampaignSpec(["strategy1:15"], [Case(44.0)], starts=1, distribution="paper",
                        max_days=200.0, name="boundary")
    run_campaign(spec, tmp_path / "s1", executor="inline", progress=False, figures=False)
    report = widen_sweep([tmp_path / "s1"], tmp_path / "w", step=3.0, high=30.0,
                         family="strategy 1", progress=False, say=lambda _: None)
    (case,) = report["cases"]
    assert case["chi_flown"] == [15.0, 18.0, 21.0] and case["added"] == ["44_deg_chi18",
                                                                         "44_deg_chi21"]
    assert case["chi_deg"] == 18.0 and case["bracketed"]
    from campaigns.report import load_campaign
    rows = [r for f in ("s1", "w/44_deg_chi18", "w/44_deg_chi21")
            for r in load_campaign(tmp_path / f)[0]]
    assert {r["parameter"]: r["tumbled"] for r in rows} == {15.0: False, 18.0: False,
                                                             21.0: True}
    best = best_stable_chi(rows, "44 deg", family="strategy 1")
    assert best["stable"] == ["strategy1:15", "strategy1:18"] and best["switch_binds"]


def test_edt_gym_widen_on_the_committed_held_out_sweeps(tmp_path, capsys):
    """The held-out baseline sweep (8-25) with its correction (30-70 on 01 and 07) is
    bracketed everywhere strategy 2 has a stable chi, so nothing flies: 01's fastest
    stable is 40 (48.6 d osculating median, as committed), 07's 25 (off 6.0 % [5.9, 6.1]),
    10's 8."""
    from pathlib import Path

    from edt_gym.cli import main

    sources = Path(__file__).resolve().parents[1] / "results/campaigns/designs32/sources"
    assert main(["widen", str(sources / "designs32_baselines"),
                 str(sources / "designs32_s2wide"), "--out", str(tmp_path), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "flying" not in out
    lines = {ln.split(":")[0]: ln for ln in out.splitlines()}
    assert "fastest stable chi 40 (48.6 d" in lines["design 01"]
    assert "bracketed" in lines["design 01"]
    # The off-time's 95 % interval over the 32 starts: 07's 6.0 % is clear of 5 %.
    assert "fastest stable chi 25 (32.8 d, off 6.0 % [5.9, 6.1])" in lines["design 07"]
    assert "fastest stable chi 8 " in lines["design 10"]
    assert "no stable chi" in lines["design 05"]
    assert json.loads((tmp_path / "widen.json").read_text())["starts"] == 32
