"""The validation designs and the rule that chooses a generalist's seed on them: the
committed set is its seeded draw, apart from the held-out set; the rule ranks hand-made
paired runs as written (tumbles first, then the geometric mean of the per-design medians,
a non-arrival counted as max_days) and refuses held-out campaigns, unpaired starts and
failed runs, also through `edt-gym select`."""

from __future__ import annotations

import json
import math

import pytest

from agents.validation import select_on_validation, validation_scores
from campaigns.engine import write_parquet


def _assert_inside_training_ranges(designs):
    """Every design inside the generalist's training ranges (ppo.yml's EDTDeorbit-v1)."""
    from agents.config import load_hyperparams

    ranges = load_hyperparams("ppo", env_id="EDTDeorbit-v1")[0]["env_kwargs"]
    for d in designs:
        for key in ("main_mass", "sub_mass", "tether_length", "max_current",
                    "initial_altitude", "inclination_deg", "f107"):
            assert ranges[key][0] <= d[key] <= ranges[key][1], (d["name"], key)


def test_validation_designs_are_their_draw_inside_the_training_ranges_and_apart():
    """The committed file is draw_validation_designs() (draw_designs(6, 2027), renamed),
    every design inside the generalist's training ranges, none of them a held-out design,
    and some where the switch must bind (C_u I_max > 2)."""
    from campaigns.designs import (
        DESIGN_SETS,
        draw_validation_designs,
        heldout_designs,
        validation_designs,
    )

    committed = validation_designs()
    assert committed == json.loads(json.dumps(draw_validation_designs()))
    assert [d["name"] for d in committed] == [f"validation {k:02d}" for k in range(1, 7)]
    assert DESIGN_SETS["validation"]() == committed
    held = {d["main_mass"] for d in heldout_designs()}
    assert not held & {d["main_mass"] for d in committed}
    _assert_inside_training_ranges(committed)
    assert sum(d["control_authority"] > 2 for d in committed) >= 2


def test_equatorial_validation_designs_are_their_draw_strong_current_and_near_the_equator():
    """The committed file is draw_equatorial_validation_designs() (3 of seed 2028's
    candidates with C_u I_max >= 2 within 30 deg of the equatorial plane, farthest apart),
    named validation 07-09, inside the training ranges, and none of them a held-out or a
    validation design; a filter that too few candidates pass is refused."""
    from campaigns.designs import (
        DESIGN_SETS,
        draw_designs,
        draw_equatorial_validation_designs,
        equatorial_validation_designs,
        heldout_designs,
        validation_designs,
    )

    committed = equatorial_validation_designs()
    assert committed == json.loads(json.dumps(draw_equatorial_validation_designs()))
    assert [d["name"] for d in committed] == ["validation 07", "validation 08",
                                              "validation 09"]
    assert DESIGN_SETS["validation-equatorial"]() == committed
    others = {d["main_mass"] for d in heldout_designs() + validation_designs()}
    assert not others & {d["main_mass"] for d in committed}
    _assert_inside_training_ranges(committed)
    for d in committed:
        assert d["control_authority"] >= 2.0 and d["inclination_deg"] <= 30.0, d["name"]
    with pytest.raises(ValueError, match="candidates qualify"):
        draw_designs(3, 2028, keep=lambda d: d["control_authority"] > 1e6)


def test_polar_validation_designs_are_their_draw_near_polar_and_of_moderate_current():
    """The committed file is draw_polar_validation_designs() (4 of seed 2042's candidates
    within 20 deg of polar with C_u I_max 0.08-0.6), named validation 10-13, inside the
    training ranges, none of them a design of another set; of the held-out designs only 07
    is in the class (round 26's protocol)."""
    from campaigns.designs import (
        DESIGN_SETS,
        draw_polar_validation_designs,
        equatorial_validation_designs,
        heldout_designs,
        is_polar_moderate_current,
        polar_validation_designs,
        validation_designs,
    )

    committed = polar_validation_designs()
    assert committed == json.loads(json.dumps(draw_polar_validation_designs()))
    assert [d["name"] for d in committed] == [f"validation {k}" for k in (10, 11, 12, 13)]
    assert DESIGN_SETS["validation-polar"]() == committed
    others = heldout_designs() + validation_designs() + equatorial_validation_designs()
    assert not {d["main_mass"] for d in others} & {d["main_mass"] for d in committed}
    _assert_inside_training_ranges(committed)
    for d in committed:
        assert abs(d["inclination_deg"] - 90.0) <= 20.0, d["name"]
        assert 0.08 <= d["control_authority"] <= 0.6, d["name"]
    assert [d["name"] for d in heldout_designs() if is_polar_moderate_current(d)] == \
        ["design 07"]


def _row(policy, case, start, days, tumbled=False, status="ok"):
    return {"policy": policy, "case": case, "start": start, "status": status,
            "days_goal_osculating": days, "tumbled": tumbled}


RUN = "runs/sweeps/g/runs/ppo-generalist7-seed{}"


def _rows():
    """Seed 0: fastest, but one tumble. Seed 1: 40 and 100 days. Seed 2: 30 days on
    validation 01, and on 02 two starts that never arrive (counted as 200 d) of three."""
    rows = []
    for k in range(3):
        rows += [_row(RUN.format(0), "validation 01", k, 10.0, tumbled=False),
                 _row(RUN.format(0), "validation 02", k, math.nan if k == 0 else 20.0,
                      tumbled=k == 0),
                 _row(RUN.format(1), "validation 01", k, 40.0),
                 _row(RUN.format(1), "validation 02", k, 100.0),
                 _row(RUN.format(2), "validation 01", k, 30.0),
                 _row(RUN.format(2), "validation 02", k, 150.0 if k == 2 else math.nan)]
    return rows


def test_the_rule_ranks_tumbles_first_then_the_geometric_mean_of_medians():
    scores = validation_scores(_rows(), max_days=200.0)
    assert [s["seed"] for s in scores] == [1, 2, 0]
    one, two, zero = scores
    assert one["geometric_mean_days"] == pytest.approx(math.sqrt(40.0 * 100.0))
    assert two["median_days"] == {"validation 01": 30.0, "validation 02": 200.0}
    assert two["not_arrived"] == 2 and two["tumbles"] == 0
    assert zero["tumbles"] == 1 and zero["runs"] == 6
    chosen = select_on_validation(scores)
    assert list(chosen) == ["ppo-generalist7"] and chosen["ppo-generalist7"]["seed"] == 1
    # The same runs behind the shield at chi 10 are another configuration, ranked with it.
    shielded = [dict(r, policy=f"shield:10:{r['policy']}") for r in _rows()
                if r["policy"] == RUN.format(0)]
    both = validation_scores(_rows() + [dict(r, policy=r["policy"]) for r in shielded], 200.0)
    assert select_on_validation(both)["ppo-generalist7 shield 10"]["seed"] == 0


def test_the_rule_refuses_unpaired_starts_failed_runs_and_other_policies():
    rows = _rows()
    with pytest.raises(ValueError, match="same"):
        validation_scores(rows[:-1], 200.0)
    failed = [dict(r, status="error") if i == 0 else r for i, r in enumerate(rows)]
    with pytest.raises(ValueError, match="failed"):
        validation_scores(failed, 200.0)
    with pytest.raises(ValueError, match="seedN"):
        validation_scores([dict(r, policy="strategy2:18") for r in rows], 200.0)


def test_a_shipped_folder_is_named_by_its_configuration():
    """results/agents/generalist4 holds seed 1 of ppo generalist4 (its config.json)."""
    from agents.validation import _configuration
    from edt_gym.cli import REPO

    assert _configuration(str(REPO / "results/agents/generalist4")) == ("ppo-generalist4", 1)
    assert _configuration(f"shield:5:{REPO / 'results/agents/generalist4'}") == \
        ("ppo-generalist4 shield 5", 1)


def _campaign(folder, rows, names, max_days=200.0):
    folder.mkdir()
    (folder / "campaign.json").write_text(json.dumps(
        {"cases": [{"name": n} for n in names], "max_days": max_days}))
    write_parquet(folder / "runs.parquet", rows)
    return folder


def test_edt_gym_select_writes_the_ranking_and_refuses_held_out_campaigns(tmp_path, capsys):
    from edt_gym.cli import main

    names = ["validation 01", "validation 02"]
    rows = _rows()
    half = [r for r in rows if r["policy"] != RUN.format(2)]
    a = _campaign(tmp_path / "a", half, names)
    b = _campaign(tmp_path / "b", [r for r in rows if r["policy"] == RUN.format(2)], names)
    assert main(["select", str(a), str(b)]) == 0
    out = json.loads((a / "validation_selection.json").read_text())
    assert out["chosen"] == {"ppo-generalist7": RUN.format(1)}
    assert out["first"] == RUN.format(1)
    assert [s["seed"] for s in out["scores"]] == [1, 2, 0]
    assert "chosen for ppo-generalist7: seed 1" in capsys.readouterr().out
    held = _campaign(tmp_path / "held", half, ["design 04"])
    assert main(["select", str(held)]) == 2
    assert "not all validation designs" in capsys.readouterr().err
    other = _campaign(tmp_path / "other", half, names, max_days=365.0)
    assert main(["select", str(a), str(other)]) == 2


def test_evaluate_flies_the_validation_set_by_number(capsys):
    """--design-set validation numbers its six designs; a seventh is refused by name."""
    from campaigns.designs import select_designs, validation_designs
    from edt_gym.cli import main

    picked = select_designs(validation_designs(), ["3", "validation 05"])
    assert [d["name"] for d in picked] == ["validation 03", "validation 05"]
    assert main(["evaluate", "rigid", "--designs", "07", "--design-set", "validation",
                 "--quiet"]) == 2
    assert "valid: 01, 02, 03, 04, 05, 06" in capsys.readouterr().err


def test_an_agent_behind_a_limit_chosen_per_design_is_one_configuration(generalist_run):
    """A run trained over switch limits (8, 30), flown behind 25 on validation 01 and
    12 on validation 02, is one policy shield:*:RUN of the configuration '... shield per
    design', scored over both designs (geometric mean of 10 and 40 = 20); a fixed-limit
    agent's shields stay one configuration per chi; two limits on one design are
    refused."""
    run = generalist_run("ppo-generalist9-seed0", switch_chi_deg=[8.0, 30.0],
                         observe_switch_chi=True)
    rows = []
    for k in range(3):
        rows += [_row(f"shield:25:{run}", "validation 01", k, 10.0),
                 _row(f"shield:12:{run}", "validation 02", k, 40.0),
                 _row(RUN.format(1), "validation 01", k, 30.0),
                 _row(RUN.format(1), "validation 02", k, 30.0)]
    scores = validation_scores(rows, 200.0)
    assert [s["policy"] for s in scores] == [f"shield:*:{run}", RUN.format(1)]
    assert scores[0]["configuration"] == "ppo-generalist9 shield per design"
    assert scores[0]["geometric_mean_days"] == pytest.approx(20.0)
    assert scores[0]["runs"] == 6
    rows += [_row(f"shield:20:{run}", "validation 01", k, 12.0) for k in range(3)]
    with pytest.raises(ValueError, match="twice"):
        validation_scores(rows, 200.0)


def test_the_committed_sources_rank_as_round_8_did_without_the_run_folders(tmp_path,
                                                                          monkeypatch):
    """Rounds 1-8's committed campaign folders, with none of their training run folders on
    this machine, give round 8's committed ranking line for line: an agent flown behind
    one limit per design is recognised from its runs (each start flown once), and
    generalist7 behind 5, 10 and 20 stays three configurations."""
    import glob

    from agents.validation import (
        load_validation_runs,
        scores_markdown,
        select_on_validation,
        validation_scores,
    )
    from edt_gym.cli import REPO

    v = REPO / "results" / "campaigns"
    folders = [v / "validation_g7" / "sources" / n
               for n in ("val_g4", "val_g7_s01", "val_g7_s2", "val_g7_shield_s01")]
    folders += [v / "validation_g8" / "sources" / n for n in ("val_g8_s01", "val_g8_s2")]
    folders += [v / "validation_g9" / "sources" / "val_g9_amended"]
    folders += sorted(glob.glob(str(v / "validation_g1[01234]" / "sources" / "*")))
    # The specs' relative runs/sweeps/... folders are not here; results/agents/... is.
    (tmp_path / "results").symlink_to(REPO / "results")
    monkeypatch.chdir(tmp_path)
    rows, max_days = load_validation_runs(folders)
    scores = validation_scores(rows, max_days)
    table = scores_markdown(scores, select_on_validation(scores))
    committed = [line for line in (v / "validation_g14" / "ranking.md").read_text().splitlines()
                 if line.startswith("|")]
    assert table.strip().splitlines() == committed


def test_the_paper_system_flies_as_validation_cases_and_the_rule_takes_them(tmp_path,
                                                                            capsys):
    """--paper-validation names the paper's system at each inclination 'validation paper
    I deg' (round 14's cases), and the rule's loader takes that campaign; with --designs
    it is refused by name."""
    from agents.validation import load_validation_runs
    from edt_gym.cli import main

    out = tmp_path / "paper"
    assert main(["evaluate", "rigid", "--inclinations", "44", "65", "--paper-validation",
                 "-k", "1", "--max-days", "0.05", "--executor", "inline", "--quiet",
                 "--no-figures", "--out", str(out)]) == 0
    rows, max_days = load_validation_runs([out])
    assert sorted(r["case"] for r in rows) == ["validation paper 44 deg",
                                               "validation paper 65 deg"]
    assert max_days == 0.05
    assert main(["evaluate", "rigid", "--designs", "01", "--paper-validation",
                 "--quiet"]) == 2
    assert "--paper-validation" in capsys.readouterr().err
