"""The planner's imitation (agents.imitation): the pilot flies its teacher or its student
exactly as the campaign harness flies them, its labels in the student's tilt frame give
back the teacher's currents, the fit moves the network towards its labels and writes a run
folder the campaigns load, and the command runs end to end on a tiny round."""

import json

import numpy as np
import pytest

from agents.imitation import (
    ALTITUDE_TO_GO,
    ANCHOR_SEED,
    GENERALIST25_SPEC,
    PLANNER_SPEC,
    POLAR_ANCHOR_SEED,
    POLAR_PLANNER_SPEC,
    POLAR_TEACHER_SEED,
    START_SEED,
    TEACHER_SEED,
    Pilot,
    anchor_designs,
    base_flight,
    fit_student,
    flight_tasks,
    kept_designs,
    record_flight,
    residual_frame_of,
    teacher_designs,
    widen_residual_frame,
)
from agents.policy import TrainedAgent
from campaigns.designs import (
    EQUATORIAL_SEED,
    HELDOUT_SEED,
    POLAR_SEED,
    VALIDATION_SEED,
    design_case,
    heldout_designs,
    is_equatorial_strong_current,
    is_polar_moderate_current,
    polar_validation_designs,
)
from campaigns.execute import run_task
from edt_gym.actions import drag_fractions, tilt_fraction

BASE = "results/agents/generalist23"
DAYS = 0.05  # 72 control periods


@pytest.fixture(scope="module")
def teacher_design():
    return teacher_designs(1)[0]


@pytest.fixture(scope="module")
def anchor_design():
    return anchor_designs(1)[0]


def _task(design, kind, teacher, student=None, beta=1.0):
    return {"design": design, "kind": kind, "teacher": teacher, "student": student,
            "beta": beta, "starts": [0], "days": DAYS}


def _campaign_work(spec, design):
    """Lorentz work a day of the same start flown by the campaign harness."""
    rows = run_task({"policy": spec, "case": design_case(design).as_dict(),
                     "distribution": "random", "seed": START_SEED, "indices": [0],
                     "max_days": DAYS})
    return rows[0]["lorentz_work"] / rows[0]["days_simulated"]


def test_designs_are_drawn_apart_from_the_heldout_and_validation_ones(teacher_design):
    seeds = {TEACHER_SEED + 1000 * k for k in range(3)} | {ANCHOR_SEED + 1000 * k
                                                           for k in range(2)}
    assert not seeds & {HELDOUT_SEED, VALIDATION_SEED, EQUATORIAL_SEED}
    teachers, anchors = teacher_designs(20), anchor_designs(20)
    assert all(is_equatorial_strong_current(d) for d in teachers)
    assert not any(is_equatorial_strong_current(d) for d in anchors)
    assert len({d["name"] for d in teachers}) == 20
    assert teachers[0] == teacher_design  # reproducible


def test_polar_teachers_are_round_30s_class_and_fly_round_29s_planner():
    """The polar class: its designs are near-polar moderate-current ones drawn from seeds
    no held-out or validation set uses, none of them a held-out or validation design, its
    anchors are every other kind, and its tasks fly planner:35:30 on the teachers and the
    base behind the shield on the anchors."""
    seeds = {POLAR_TEACHER_SEED + 1000 * k for k in range(3)} | \
        {POLAR_ANCHOR_SEED + 1000 * k for k in range(2)}
    assert not seeds & {HELDOUT_SEED, VALIDATION_SEED, EQUATORIAL_SEED, POLAR_SEED,
                        TEACHER_SEED, ANCHOR_SEED}
    teachers, anchors = teacher_designs(20, "polar"), anchor_designs(20, "polar")
    assert all(is_polar_moderate_current(d) for d in teachers)
    assert not any(is_polar_moderate_current(d) for d in anchors)
    assert any(is_equatorial_strong_current(d) for d in anchors)  # round 25's kept too
    known = [(d["inclination_deg"], d["main_mass"])
             for d in heldout_designs() + polar_validation_designs()]
    assert not {(d["inclination_deg"], d["main_mass"]) for d in teachers} & set(known)
    tasks = flight_tasks(2, 2, BASE, 2, 3.0, kind="polar")
    assert [t["teacher"] for t in tasks[:2]] == [POLAR_PLANNER_SPEC] * 2
    assert [t["teacher"] for t in tasks[2:]] == [base_flight(BASE, 12.0),
                                                  base_flight(BASE, 20.0)]
    assert [t["design"] for t in tasks[:2]] == teachers[:2]
    assert flight_tasks(1, 0, BASE, 1, 1.0)[0]["teacher"] == PLANNER_SPEC
    with pytest.raises(ValueError,
                       match="teachers = 'arctic'; valid: equatorial, polar, equatorial25"):
        teacher_designs(1, "arctic")


def test_round_39s_teacher_is_generalist25_on_round_25s_designs():
    """The equatorial25 class: round 25's teacher designs and anchors, labelled by
    generalist25 behind its own flight (a network in the student's frame, so its labels are
    its actions), with round 30's polar designs kept as anchors."""
    tasks = flight_tasks(2, 1, BASE, 2, 3.0, kind="equatorial25", kept=("polar",), n_kept=1)
    assert [t["teacher"] for t in tasks[:2]] == [GENERALIST25_SPEC] * 2
    assert [t["design"] for t in tasks[:2]] == teacher_designs(2)
    assert [t["kind"] for t in tasks] == ["teacher", "teacher", "anchor", "anchor"]
    assert tasks[3]["design"]["inclination_deg"] == teacher_designs(1, "polar")[0][
        "inclination_deg"]
    assert anchor_designs(3, "equatorial25") == anchor_designs(3)


def test_kept_classes_are_round_25s_teacher_designs_flown_by_the_base():
    """Round 31's kept anchors: the designs an earlier round taught (round 25's equatorial
    teacher designs, the same draws), named apart, flown by the base behind chi 45 and
    labelled by it; the class being taught cannot also be kept."""
    kept = kept_designs(3, "equatorial")
    assert [d["name"] for d in kept] == ["kept 01", "kept 02", "kept 03"]
    assert [{k: v for k, v in d.items() if k != "name"} for d in kept] == \
        [{k: v for k, v in d.items() if k != "name"} for d in teacher_designs(3)]
    tasks = flight_tasks(1, 1, BASE, 2, 3.0, kind="polar", kept=("equatorial",), n_kept=3)
    assert [t["kind"] for t in tasks] == ["teacher", "anchor", "anchor", "anchor", "anchor"]
    assert [t["design"]["name"] for t in tasks[2:]] == ["kept 01", "kept 02", "kept 03"]
    assert {t["teacher"] for t in tasks[2:]} == {base_flight(BASE, 45.0)}
    assert len({t["pilot_seed"] for t in tasks}) == len(tasks)
    with pytest.raises(ValueError, match="holds the taught class 'polar'"):
        flight_tasks(1, 1, BASE, 1, 1.0, kind="polar", kept=("polar",), n_kept=1)


def test_pilot_flies_its_teacher_as_the_campaign_does(anchor_design):
    # The base generalist as the teacher (beta = 1): the same work a day, to rounding,
    # as the harness's own flight of its spec; its labels are its own actions.
    spec = base_flight(BASE, 30.0)
    out = record_flight(_task(anchor_design, "anchor", spec))
    assert out["work_per_day"][0] == pytest.approx(_campaign_work(spec, anchor_design),
                                                   rel=1e-9)
    agent = TrainedAgent.load(BASE)
    a, _ = agent.predict(out["observations"])
    np.testing.assert_array_equal(out["labels"], a.reshape(-1))
    assert len(out["labels"]) == 72 and out["observations"].shape == (72, 22)
    np.testing.assert_allclose(out["observations"][:, -1], 1.0)  # chi 30 deg over 30


def test_planner_labels_give_back_its_currents_in_the_tilt_frame(teacher_design):
    out = record_flight(_task(teacher_design, "teacher", PLANNER_SPEC))
    obs, labels, d = out["observations"], out["labels"], out["teacher_fractions"]
    assert out["summary"]["n_solves"] > 0 and out["summary"]["n_failures"] == 0
    reachable = np.abs(d - tilt_fraction(obs)) <= 1.0
    assert reachable.mean() > 0.5
    np.testing.assert_allclose(drag_fractions(labels, obs, "tilt")[reachable], d[reachable],
                               atol=1e-6)
    assert np.all(np.abs(labels) <= 1.0)


def test_dagger_flies_the_student_and_keeps_the_teachers_labels(teacher_design):
    # beta = 0: generalist23 flies (with the planner's switch, which on an equatorial
    # strong-current design is its own: chi 45, cap 45), the planner labels.
    out = record_flight(_task(teacher_design, "teacher", PLANNER_SPEC, BASE, beta=0.0))
    assert out["summary"]["flown_teacher"] == 0 and out["summary"]["flown_student"] == 72
    assert out["work_per_day"][0] == pytest.approx(
        _campaign_work(base_flight(BASE, 45.0), teacher_design), rel=1e-9)
    a, _ = TrainedAgent.load(BASE).predict(out["observations"])
    assert np.mean(np.abs(out["labels"] - a.reshape(-1))) > 0.05


def test_pilot_refuses_bad_arguments():
    with pytest.raises(ValueError, match="beta"):
        Pilot(object(), None, beta=1.5)
    with pytest.raises(ValueError, match="student"):
        Pilot(object(), None, beta=0.5)


def test_fit_moves_the_network_to_its_labels_and_writes_a_run(tmp_path, anchor_design):
    out = record_flight(_task(anchor_design, "anchor", base_flight(BASE, 45.0)))
    obs = out["observations"]
    target = np.full(len(obs), -0.5, np.float32)
    data = [{"kind": "teacher", "observations": obs, "labels": target},
            {"kind": "anchor", "observations": obs, "labels": out["labels"]}]
    record = fit_student(BASE, data, tmp_path / "ppo-x-seed0", epochs=30,
                         learning_rate=1e-3, batch_size=64, anchor_weight=0.0,
                         log=lambda _: None)
    first, last = record["mse_history"][0][0], record["mse_history"][-1][0]
    assert last < 0.5 * first
    student = TrainedAgent.load(tmp_path / "ppo-x-seed0")
    a, _ = student.predict(obs)
    assert np.mean((a.reshape(-1) - target) ** 2) == pytest.approx(last, rel=1e-3)
    config = json.loads((tmp_path / "ppo-x-seed0" / "config.json").read_text())
    assert config["imitation"][-1]["samples"] == {"teacher": len(obs), "anchor": len(obs)}
    assert student.action_frame == "tilt" and student.observes_switch_chi


def test_teacher_samples_learn_every_altitude_to_go(tmp_path, anchor_design):
    # Recorded at the first days only (altitude to go near 1), the teacher's samples are
    # given others in the fit: the student then answers the same at the goal.
    out = record_flight(_task(anchor_design, "anchor", base_flight(BASE, 45.0)))
    obs = out["observations"]
    assert np.all(obs[:, ALTITUDE_TO_GO] > 0.9)
    data = [{"kind": "teacher", "observations": obs,
             "labels": np.full(len(obs), 0.7, np.float32)}]
    fit_student(BASE, data, tmp_path / "ppo-y-seed0", epochs=40, learning_rate=1e-3,
                batch_size=64, log=lambda _: None)
    student = TrainedAgent.load(tmp_path / "ppo-y-seed0")
    low = obs.copy()
    low[:, ALTITUDE_TO_GO] = 0.05
    a_low, _ = student.predict(low)
    assert np.mean(np.abs(a_low.reshape(-1) - 0.7)) < 0.1


def test_command_runs_two_tiny_rounds(tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location("imitate", "scripts/imitate.py")
    imitate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(imitate)
    out = tmp_path / "tiny"
    assert imitate.main(["--rounds", "2", "--teacher-designs", "1", "--anchor-designs", "1",
                         "--starts", "1", "--days", "0.02", "--epochs", "1",
                         "--executor", "inline", "--out", str(out)]) == 0
    record = json.loads((out / "imitation.json").read_text())
    assert [r["flown_by"] for r in record["rounds"]] == ["teachers",
                                                          str(out / "ppo-imitationr0-seed0")]
    for r in (0, 1):
        z = np.load(out / f"round_{r}.npz")
        assert set(z["kind"]) == {"teacher", "anchor"} and z["observations"].shape[1] == 22
    TrainedAgent.load(out / "ppo-imitationr1-seed0")
    assert imitate.main(["--rounds", "1", "--fit-seeds", "2", "--fit-only", "--epochs", "1",
                         "--out", str(out)]) == 0
    config = json.loads((out / "ppo-imitationr0-seed1" / "config.json").read_text())
    assert config["variant"] == "imitationr0" and config["seed"] == 1
    with pytest.raises(SystemExit):
        imitate.main(["--beta", "2"])


def test_a_widened_base_flies_as_before_and_its_labels_hold_the_reversals(tmp_path,
                                                                          teacher_design):
    # widen_residual_frame halves the action layer: the drag fractions equal the base's
    # (to float32 rounding) wherever the base's action is above -1. The planner's labels in
    # the tilt_wide frame give back every one of its currents (reversals included), where
    # the tilt frame's are clipped.
    wide = widen_residual_frame(BASE, tmp_path / "wide")
    base, widened = TrainedAgent.load(BASE), TrainedAgent.load(wide)
    assert widened.action_frame == "tilt_wide" and residual_frame_of(wide) == "tilt_wide"
    out = record_flight(_task(teacher_design, "teacher", PLANNER_SPEC) |
                        {"label_frame": "tilt_wide"})
    obs, labels, d = out["observations"], out["labels"], out["teacher_fractions"]
    a_base = base.predict(obs)[0].reshape(-1)
    a_wide = widened.predict(obs)[0].reshape(-1)
    above = a_base > -1.0
    assert above.mean() > 0.5
    np.testing.assert_allclose(drag_fractions(a_wide, obs, "tilt_wide")[above],
                               drag_fractions(a_base, obs, "tilt")[above], atol=1e-6)
    np.testing.assert_allclose(drag_fractions(labels, obs, "tilt_wide"), d, atol=1e-6)
    tilt = record_flight(_task(teacher_design, "teacher", PLANNER_SPEC))
    np.testing.assert_array_equal(tilt["teacher_fractions"], d)
    clipped = np.abs(d - tilt_fraction(obs)) > 1.0
    assert clipped.sum() >= 5 and np.all(d[clipped] < 0.0)  # 11 of 72 here
    missed = np.abs(drag_fractions(tilt["labels"], obs, "tilt") - d)[clipped]
    assert np.all(missed > 0.0) and missed.max() > 0.1
    with pytest.raises(ValueError, match="not in the tilt frame"):
        widen_residual_frame(wide, tmp_path / "twice")
    with pytest.raises(ValueError, match="label_frame"):
        Pilot(type("Planner", (), {"action_frame": "emf"})(), None, label_frame="emf")
