"""Round 40's teacher: a v0 specialist (the PPO hinge 40 agent) labelling the v1
observation through agents.imitation.V0Teacher, the paper's system's teacher designs, and
the recorded flights' sampling and altitude handling."""

import numpy as np
import pytest

from agents.imitation import (
    ALTITUDE_TO_GO,
    HINGE40_SPEC,
    PAPER_TEACHER_DAYS,
    TEACHER_CLASSES,
    V0Teacher,
    anchor_designs,
    base_flight,
    fit_student,
    flight_tasks,
    record_flight,
    teacher_designs,
)
from agents.policy import TrainedAgent
from campaigns.designs import PAPER_DESIGN_RANGES, design_case, paper_system_designs
from campaigns.execute import PredictPolicy
from campaigns.flights import generalist_flight, is_paper_system
from campaigns.starts import draw_starts, simulator_of

BASE = "results/agents/generalist39"

@pytest.fixture(scope="module")
def hinge40():
    return TrainedAgent.load(HINGE40_SPEC)

def test_v0_teacher_gives_the_specialists_currents_from_the_v1_observation(hinge40):
    # The harness flies hinge 40 on v0's observation; V0Teacher reads the v1 one of the
    # same states (its altitude to go over a 45 km drop, v0's over 100 km): the currents
    # must agree to float32 rounding at every control period of a flight.
    design = paper_system_designs(1, 7)[0] | {"goal_drop": 45.0e3}
    starts = draw_starts("random", 3, [0, 1], design_case(design))
    sim = simulator_of(starts)
    drops = [s.drop for s in starts]
    direct = PredictPolicy(hinge40, sim.n, sim, drops)
    taught = PredictPolicy(V0Teacher(hinge40, drops[0]), sim.n, sim, drops)
    gaps, calls = [], []

    def control(s):
        currents = direct(s)
        gaps.append(np.max(np.abs(taught(s) - currents)))
        calls.append(np.mean(currents != 0.0))
        return currents

    sim.run_deorbit(control, max_days=0.1, progress=False)
    assert len(gaps) >= 100 and np.mean(calls) > 0.5
    assert max(gaps) <= 1e-5 * 0.1  # [A], I_max 0.1 A
    assert not np.array_equal(taught.obs[:, ALTITUDE_TO_GO], direct.obs[:, ALTITUDE_TO_GO])

def test_v0_teacher_refuses_agents_and_drops_it_cannot_serve(hinge40):
    with pytest.raises(ValueError, match="not an EDTDeorbit-v0 agent"):
        V0Teacher(TrainedAgent.load(BASE), 50e3)
    with pytest.raises(ValueError, match="drop"):
        V0Teacher(hinge40, 0.0)

def test_paper_designs_are_the_papers_system_over_the_specialists_ranges():
    designs = paper_system_designs(16, 2060)
    assert designs == paper_system_designs(16, 2060)  # drawn from the seed alone
    assert designs != paper_system_designs(16, 2061)
    assert all(is_paper_system(d) for d in designs)
    for key, (low, high) in PAPER_DESIGN_RANGES.items():
        values = [d[key] for d in designs]
        assert low <= min(values) and max(values) <= high and max(values) - min(values) > \
            0.5 * (high - low)
    assert {(d["initial_altitude"], d["goal_drop"], d["eccentricity"]) for d in designs} == \
        {(500e3, 50e3, 0.0)}
    assert design_case(designs[0]).env["epoch"] == "2024-01-01T00:00:00"
    with pytest.raises(ValueError, match="n = 0"):
        paper_system_designs(0, 1)

def test_round_40s_teacher_flies_hinge40_behind_the_generalists_paper_flight():
    tasks = flight_tasks(2, 2, BASE, 2, 3.0, kind="paper40", kept=("equatorial25", "polar"),
                         n_kept=1)
    teach = [t for t in tasks if t["kind"] == "teacher"]
    assert [t["design"]["name"] for t in teach] == ["teacher 01", "teacher 02"]
    assert all(t["teacher"] == HINGE40_SPEC and t["days"] == PAPER_TEACHER_DAYS and
               t["record_every"] == 4 for t in teach)
    # Round 40 flew hinge 40 behind generalist39's flight on the paper's system as it then
    # was; since round 42 the shipped generalist flies it behind the switch alone.
    assert {t["switch"] for t in teach} == {f"equator:45:shield:45:{BASE}"}
    assert generalist_flight(teach[0]["design"], agent=BASE) == f"cap:89:shield:45:{BASE}"
    anchors = [t for t in tasks if t["kind"] == "anchor"]
    assert len(anchors) == 4 and all("switch" not in t and t["days"] == 3.0 for t in anchors)
    assert not any(is_paper_system(d) for d in anchor_designs(8, "paper40"))
    assert TEACHER_CLASSES["paper40"].free_altitude is False
    assert [d["inclination_deg"] for d in teacher_designs(2, "paper40")] == \
        [d["inclination_deg"] for d in paper_system_designs(2, 2060)]

def test_a_recorded_flight_samples_every_kth_control_period():
    # The same flight (the base labels itself, beta = 1, so the record does not change
    # what is flown) recorded every period and every fourth: the latter's samples are
    # every fourth of the former's.
    design = anchor_designs(1)[0]
    task = {"design": design, "kind": "anchor", "teacher": base_flight(BASE, 45.0),
            "student": None, "beta": 1.0, "starts": [0], "days": 0.05}
    every = record_flight(task)
    fourth = record_flight(task | {"record_every": 4})
    assert fourth["work_per_day"] == every["work_per_day"]
    np.testing.assert_array_equal(fourth["observations"], every["observations"][::4])
    np.testing.assert_array_equal(fourth["labels"], every["labels"][::4])
    assert fourth["summary"]["flown_teacher"] == every["summary"]["flown_teacher"] == 72

def test_a_fit_keeps_the_altitude_to_go_of_a_teacher_that_reads_it(tmp_path):
    # Labels that depend on the altitude to go (+0.6 near the start, -0.6 near the goal)
    # are learnt when the fit keeps each sample's altitude (free_altitude=False); when it
    # draws them afresh (a planner's teacher) the two labels fall on the same inputs and
    # cannot both be met (mse near 0.36).
    design = anchor_designs(1)[0]
    out = record_flight({"design": design, "kind": "anchor", "teacher": base_flight(BASE, 45.0),
                         "student": None, "beta": 1.0, "starts": [0], "days": 0.05})
    high = out["observations"]
    low = high.copy()
    low[:, ALTITUDE_TO_GO] = 0.1
    data = [{"kind": "teacher", "observations": np.concatenate([high, low]),
             "labels": np.concatenate([np.full(len(high), 0.6), np.full(len(low), -0.6)]
                                      ).astype(np.float32)}]
    mse = {}
    for free in (True, False):
        record = fit_student(BASE, data, tmp_path / f"ppo-{free}-seed0", epochs=60,
                             learning_rate=1e-3, batch_size=64, log=lambda _: None,
                             free_altitude=free)
        assert record["free_altitude"] is free
        student = TrainedAgent.load(tmp_path / f"ppo-{free}-seed0")
        a, _ = student.predict(data[0]["observations"])
        mse[free] = float(np.mean((a.reshape(-1) - data[0]["labels"]) ** 2))
    assert mse[False] < 0.05 and mse[True] > 0.15, mse


def test_a_round_relabelled_in_its_own_frame_is_unchanged_and_the_wide_frame_holds_reversals(
        tmp_path, hinge40):
    # Round 40's teacher flight on a paper design and an anchor flight, saved as a round.
    # Relabelled in the tilt frame by the same base and the teacher's recorded fractions,
    # the labels are the recorded ones; relabelled in the tilt_wide frame by the widened
    # base and hinge 40 (V0Teacher), the teacher labels give back hinge 40's currents,
    # reversals included, and the anchors' are the widened base's actions.
    from agents.imitation import relabel_round, save_round, widen_residual_frame
    from edt_gym.actions import drag_fractions

    task = flight_tasks(1, 1, BASE, 1, 0.05, kind="paper40")
    flights = [record_flight(t | {"days": 0.3}) for t in task]
    save_round(tmp_path / "round_0.npz", flights)
    recorded = np.concatenate([f["teacher_fractions"] for f in flights])
    again = relabel_round(tmp_path / "round_0.npz", tmp_path / "same" / "round_0.npz", BASE,
                          lambda o: recorded[:len(o)], "tilt")
    z0, z1 = np.load(tmp_path / "round_0.npz"), np.load(again)
    np.testing.assert_array_equal(z1["labels"], z0["labels"])
    assert (tmp_path / "same" / "round_0.json").read_text() == \
        (tmp_path / "round_0.json").read_text()
    wide = widen_residual_frame(BASE, tmp_path / "wide")
    teacher = V0Teacher(hinge40, 50e3)
    out = np.load(relabel_round(tmp_path / "round_0.npz", tmp_path / "w" / "round_0.npz",
                                wide, lambda o: teacher.predict(o[:, :21])[0], "tilt_wide"))
    taught = out["kind"] == "teacher"
    obs = out["observations"]
    d = teacher.predict(obs[taught][:, :21])[0]
    assert (d < 0).any()  # reversals, which the tilt frame's labels clip where f > 0
    np.testing.assert_allclose(drag_fractions(out["labels"][taught], obs[taught],
                                              "tilt_wide"), d, atol=1e-6)
    a, _ = TrainedAgent.load(wide).predict(obs[~taught])
    np.testing.assert_array_equal(out["labels"][~taught], a.reshape(-1))
    with pytest.raises(ValueError, match="label_frame"):
        relabel_round(tmp_path / "round_0.npz", tmp_path / "x.npz", BASE, teacher.predict,
                      "tilt_wide")
