"""A generalist taught by the periodic planner: DAgger with a distillation anchor.

Where strategy 2's switch binds (C_u I_max >= 2 near the equator), the receding-horizon
planner (:mod:`baselines.optimal.planner`) does more Lorentz work than any trained policy
(round 24: 0.903 of strategy 2's time on held-out 10, generalist23 0.972), but it reads
the orbit, the epoch and the field model beyond the observation and costs 6 s a simulated
day. This module teaches its currents to a generalist network acting on the v1
observation, so that the policy is an agent (a few microseconds an action) again:

- **teacher designs**: equatorial strong-current designs drawn as the validation ones,
  from ``TEACHER_SEED`` (never a held-out or validation seed), flown behind the planner's
  own switch (chi 45, cap 45). Each control period the planner's current is the label;
- **anchor designs**: every other kind of design, from ``ANCHOR_SEED``, flown by the base
  generalist behind its shipped switch; its own action is the label, so that the student
  keeps what the base does where the planner has nothing to teach (distillation);
- **DAgger**: in round 0 the teachers fly; in later rounds the student flies (with
  probability 1 - beta per control period) and the teachers label the states it visits.
  The planner can label any state because it re-plans from the measured one.

A teacher class (``TEACHER_CLASSES``) names the designs, the teacher and how it flies: the
planners, a generalist (round 39), or a v0 specialist of the paper's system
(``V0Teacher``, round 40), flown behind the generalist's own switch over whole deorbits.
``relabel_round`` labels a saved round again in another frame (round 41).

Labels are in the student's action frame, a residual frame of the base generalist
(``edt_gym.actions``): in the tilt frame a = clip(d - f, -1, 1) for the planner's drag
fraction d and the tilt hold's f on the same observation, which cannot label a reversal
(d < 0) wherever f > 0; in the tilt_wide frame a = (d - f) / 2, exact
(``widen_residual_frame`` moves a tilt-frame base there, its flight unchanged wherever its
residual is at least -1). The student is the base network, fine-tuned by
least squares on the labels (its ``VecNormalize`` statistics kept), written as a run
folder that :class:`agents.policy.TrainedAgent` loads like any other.
"""

from __future__ import annotations

import json
import math
import shutil
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np

from agents.shield import SwitchShield
from edt_gym import observation as obs_layout
from edt_gym.actions import RESIDUAL_SCALES, drag_fractions, residual_labels

TEACHER_SEED = 2030
"""The draw of the teacher designs (campaigns.designs.draw_designs)."""
ANCHOR_SEED = 2031
"""The draw of the anchor designs."""
START_SEED = 2032
"""The start seed of the recorded flights (the campaigns' 'random' distribution)."""
PLANNER_SPEC = "planner"
"""The teacher's flight: the planner at its default bound behind chi 45 with the cap at 45,
as round 24 flew it on held-out 10."""
POLAR_TEACHER_SEED = 2050
"""The draw of the polar teacher designs (round 30)."""
POLAR_ANCHOR_SEED = 2051
"""The draw of round 30's anchor designs."""
POLAR_PLANNER_SPEC = "planner:35:30"
"""The polar teacher's flight: the planner without the repeat (bound 35, the end's energy
at most a 30 deg roll's) behind chi 45 with the cap at 45, as round 29 flew it on
held-out 07."""


class TeacherClass(NamedTuple):
    """Where a teacher teaches: the designs it labels (drawn from seed with keep, or by
    draw(n, seed, prefix) where given), its spec, and the seed of the anchor designs (every design
    keep refuses). A teacher that is an agent without a switch of its own (a v0
    specialist) is flown behind switch (a shield spec without the agent: the base's is
    appended); days: its flights' length where they are not the round's; record_every: the
    control periods per recorded sample; free_altitude: whether its label is free of the
    altitude to go (a planner's: the fit then gives its samples every altitude to go)."""

    seed: int
    keep: Callable[[dict], bool]
    spec: str
    anchor_seed: int
    draw: Callable[[int, int, str], list[dict]] | None = None
    switch: str | None = None
    days: float | None = None
    record_every: int = 1
    free_altitude: bool = True


def _is_equatorial(design: dict) -> bool:
    from campaigns.designs import is_equatorial_strong_current

    return is_equatorial_strong_current(design)


def _is_polar(design: dict) -> bool:
    from campaigns.designs import is_polar_moderate_current

    return is_polar_moderate_current(design)


def _is_paper(design: dict) -> bool:
    from campaigns.flights import is_paper_system

    return is_paper_system(design)


def _paper_designs(n: int, seed: int, prefix: str) -> list[dict]:
    from campaigns.designs import paper_system_designs

    return paper_system_designs(n, seed, prefix)


PAPER_TEACHER_SEED = 2060
"""The draw of the paper's system's teacher designs (round 40)."""
PAPER_ANCHOR_SEED = 2061
"""The draw of round 40's anchor designs."""
HINGE40_SPEC = "results/agents/ppo_hinge40"
"""The shipped PPO hinge 40 specialist of the paper's system (an EDTDeorbit-v0 agent)."""
PAPER_TEACHER_DAYS = 200.0
"""[d] its flights: whole deorbits (the paper's system takes 100-150 days behind it), so
that its labels span the altitude to go, on which its current depends."""
GENERALIST25_SPEC = "equator:45:shield:45:results/agents/generalist25"
"""generalist25's flight on the equatorial strong-current class: round 25's student of
round 24's planner, 0.895 of strategy 2's time on held-out 10 (round 39's teacher)."""
TEACHER_CLASSES = {
    "equatorial": TeacherClass(TEACHER_SEED, _is_equatorial, PLANNER_SPEC, ANCHOR_SEED),
    "polar": TeacherClass(POLAR_TEACHER_SEED, _is_polar, POLAR_PLANNER_SPEC,
                          POLAR_ANCHOR_SEED),
    "equatorial25": TeacherClass(TEACHER_SEED, _is_equatorial, GENERALIST25_SPEC,
                                 ANCHOR_SEED),
    "paper40": TeacherClass(PAPER_TEACHER_SEED, _is_paper, HINGE40_SPEC, PAPER_ANCHOR_SEED,
                            draw=_paper_designs, switch="equator:45:shield:45",
                            days=PAPER_TEACHER_DAYS, record_every=4, free_altitude=False)}
"""round 25's equatorial strong-current designs taught by round 24's planner, round 30's
near-polar moderate-current designs taught by round 29's, round 25's designs taught by
round 25's own student (generalist25, whose labels the tilt frame holds exactly), and the
paper's system taught by the shipped PPO hinge 40 specialist (round 40) over whole
deorbits behind generalist39's flight there (round 40's; generalist42 flies the paper's
system behind the switch alone), a sample every fourth control period."""
ALTITUDE_TO_GO = obs_layout.INDEX["altitude_to_go"]
ALTITUDE_TO_GO_SPAN = (0.0, 1.05)
"""The altitude to go (over the drop) that a teacher sample is given in a fit: a deorbit's
whole span, from a little above the start to the goal."""
ANCHOR_CHIS = (12.0, 20.0, 30.0, 45.0)
"""[deg] the switch limits the anchor designs are flown behind, one per design in turn:
the shipped flight's limits span 8-45."""


def base_flight(base_run: str, chi_deg: float) -> str:
    """The campaign spec of the base generalist's shipped kind of flight at chi_deg."""
    return f"equator:45:shield:{chi_deg:g}:{base_run}"


class V0Teacher:
    """An EDTDeorbit-v0 agent (the paper's specialists) as a teacher on the v1 observation:
    it is given v0's entries, the altitude to go rescaled from over the drop to over v0's
    100 km, and its current (the current frame) is answered as a drag fraction (the EMF
    frame), as the planner answers. drop [m]: the flight's drop from the start to the goal
    (one design a flight)."""

    action_frame = "emf"
    n_obs = obs_layout.N_OBS_V1

    def __init__(self, agent, drop: float):
        if getattr(agent, "n_obs", None) != obs_layout.N_OBS or \
                getattr(agent, "action_frame", "current") != "current":
            raise ValueError(f"V0Teacher: {getattr(agent, 'name', agent)!r} is not an "
                             f"EDTDeorbit-v0 agent ({obs_layout.N_OBS} entries, the current "
                             "frame)")
        if not (math.isfinite(drop) and drop > 0.0):
            raise ValueError(f"drop = {drop!r}; valid: a drop to the goal > 0 m")
        self.agent = agent
        self.name = getattr(agent, "name", "v0 agent")
        self.altitude_factor = float(drop) / obs_layout.ALTITUDE_SCALE

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.atleast_2d(np.asarray(observation, dtype=np.float32))
        v0 = obs[:, :obs_layout.N_OBS].copy()
        v0[:, ALTITUDE_TO_GO] = obs[:, ALTITUDE_TO_GO] * self.altitude_factor
        a, _ = self.agent.predict(v0, None, None, True)
        a = np.asarray(a, dtype=np.float64).reshape(-1)
        return (a * np.sign(obs[:, obs_layout.INDEX["emf"]])).astype(np.float32), state


class Pilot:
    """A ``predict`` policy for :class:`agents.shield.SwitchShield` that flies either its
    teacher or a student and records the teacher's label on every observation it is given.

    The shield tells it the limit (it observes the switch's chi, as the student does), and
    it answers in the EMF frame. teacher: the planner (EMF frame, 21 entries) or a
    residual-frame generalist (22 entries). student: None or a residual-frame generalist;
    beta: the share of control periods, per system, in which the teacher's action is flown;
    label_frame: the residual frame of the labels (the student's)."""

    action_frame = "emf"
    observes_switch_chi = True
    n_obs = obs_layout.N_OBS_V1 + 1

    def __init__(self, teacher, student=None, beta: float = 1.0, seed: int = 0,
                 label_frame: str = "tilt", record_every: int = 1):
        if int(record_every) != record_every or record_every < 1:
            raise ValueError(f"record_every = {record_every!r}; valid: an integer >= 1")
        self.record_every = int(record_every)
        self._calls = 0
        if not 0.0 <= beta <= 1.0:
            raise ValueError(f"beta = {beta!r}; valid: a share in [0, 1]")
        if student is None and beta < 1.0:
            raise ValueError("beta < 1 flies a student: give one")
        self.teacher = teacher
        self.teacher_frame = getattr(teacher, "action_frame", "current")
        if self.teacher_frame != "emf" and self.teacher_frame not in RESIDUAL_SCALES:
            raise ValueError(f"teacher frame {self.teacher_frame!r}; valid: emf, "
                             f"{', '.join(RESIDUAL_SCALES)}")
        if label_frame not in RESIDUAL_SCALES:
            raise ValueError(f"label_frame = {label_frame!r}; valid: "
                             f"{', '.join(RESIDUAL_SCALES)}")
        if student is not None and student.action_frame != label_frame:
            raise ValueError(f"the student acts in the {student.action_frame} frame, the "
                             f"labels are in label_frame = {label_frame!r}: give the same")
        self.label_frame = label_frame
        self.student = student
        self.beta = float(beta)
        self._rng = np.random.default_rng(seed)
        self.name = f"pilot ({getattr(teacher, 'name', 'teacher')})"
        self.observations: list[np.ndarray] = []
        self.labels: list[np.ndarray] = []
        self.teacher_fractions: list[np.ndarray] = []
        """The teacher's drag fractions (EMF frame) on the same observations."""
        self.flown_teacher = 0
        self.flown_student = 0

    def attach(self, simulator):
        if hasattr(self.teacher, "attach"):
            self.teacher.attach(simulator)
        return self

    def _teacher_fractions(self, obs) -> tuple[np.ndarray, np.ndarray]:
        """(drag fractions, labels in the label frame)."""
        if self.teacher_frame in RESIDUAL_SCALES:
            a, _ = self.teacher.predict(obs, None, None, True)
            a = np.asarray(a, dtype=np.float64).reshape(-1)
            d = drag_fractions(a, obs, self.teacher_frame)
            if self.teacher_frame == self.label_frame:
                return d, a
            return d, residual_labels(d, obs, self.label_frame)
        d, _ = self.teacher.predict(obs[:, :obs_layout.N_OBS_V1], None, None, True)
        d = np.asarray(d, dtype=np.float64).reshape(-1)
        return d, residual_labels(d, obs, self.label_frame)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.atleast_2d(np.asarray(observation, dtype=np.float32))
        d, label = self._teacher_fractions(obs)
        if self._calls % self.record_every == 0:
            self.observations.append(obs.copy())
            self.labels.append(label.astype(np.float32))
            self.teacher_fractions.append(d.astype(np.float32))
        self._calls += 1
        out = d
        if self.beta < 1.0:
            a, _ = self.student.predict(obs, None, None, True)
            d_student = drag_fractions(np.asarray(a, dtype=np.float64).reshape(-1), obs,
                                       self.label_frame)
            flies_student = self._rng.random(len(d)) >= self.beta
            out = np.where(flies_student, d_student, d)
            self.flown_student += int(flies_student.sum())
            self.flown_teacher += int((~flies_student).sum())
        else:
            self.flown_teacher += len(d)
        return out.astype(np.float32)[:, None], state

    def summary(self) -> dict:
        inner = dict(self.teacher.summary()) if hasattr(self.teacher, "summary") else {}
        return inner | {"flown_teacher": self.flown_teacher,
                        "flown_student": self.flown_student}


def record_flight(task: dict) -> dict:
    """One recorded flight: task {"design": design dict, "teacher": spec, "student": run
    folder or None, "beta", "starts": indices, "days"} and optionally "switch" (the
    shield spec flown, when the teacher is an agent without a switch: a v0 agent then
    teaches through V0Teacher) and "record_every". Returns the observations (n, 22)
    float32, the labels (n,) float32, and the flight's Lorentz work a day per start."""
    from campaigns.designs import design_case
    from campaigns.execute import PredictPolicy, _single_threaded
    from campaigns.policies import build
    from campaigns.starts import draw_starts, simulator_of

    _single_threaded()
    start_wall = time.perf_counter()
    case = design_case(task["design"])
    starts = draw_starts("random", START_SEED, task["starts"], case)
    if task.get("switch"):
        shield = build(task["switch"], case.max_current)
        teacher = build(task["teacher"], case.max_current)
        if getattr(teacher, "n_obs", None) == obs_layout.N_OBS:
            teacher = V0Teacher(teacher, starts[0].drop)
    else:
        shield = build(task["teacher"], case.max_current)
        teacher = shield.agent
    student = None
    if task.get("student"):
        from agents.policy import TrainedAgent

        student = TrainedAgent.load(task["student"])
    pilot = Pilot(teacher, student, float(task.get("beta", 1.0)),
                  seed=int(task.get("pilot_seed", 0)),
                  label_frame=task.get("label_frame", "tilt"),
                  record_every=int(task.get("record_every", 1)))
    flown = SwitchShield(pilot, shield.chi_deg, pilot.name, shield.energy_cap_deg,
                         shield.cap_high_authority, shield.low_authority_cap_deg,
                         shield.low_inclination_cap_deg)
    sim = simulator_of(starts)
    flown.attach(sim)
    control = PredictPolicy(flown, sim.n, sim, [s.drop for s in starts])
    result = sim.run_deorbit(control, max_days=float(task["days"]), progress=False)
    work = [result.summary(j)["lorentz_work"] / max(result.summary(j)["days_simulated"], 1e-9)
            for j in range(sim.n)]
    obs = np.concatenate(pilot.observations) if pilot.observations else \
        np.zeros((0, Pilot.n_obs), np.float32)
    labels = np.concatenate(pilot.labels) if pilot.labels else np.zeros(0, np.float32)
    fractions = np.concatenate(pilot.teacher_fractions) if pilot.teacher_fractions else \
        np.zeros(0, np.float32)
    return {"name": task["design"]["name"], "kind": task["kind"], "observations": obs,
            "labels": labels, "teacher_fractions": fractions, "work_per_day": work,
            "tumbled": [bool(result.summary(j)["tumbled"]) for j in range(sim.n)],
            "summary": flown.summary(), "wall": time.perf_counter() - start_wall}


def fit_student(base_run, datasets: list[dict], out_dir, epochs: int = 20,
                learning_rate: float = 1e-4, batch_size: int = 4096,
                anchor_weight: float = 0.5, seed: int = 0, variant: str | None = None,
                log=print, free_altitude: bool = True) -> dict:
    """Fine-tune the base run's actor on the recorded labels by least squares (the
    Gaussian mean against the label); the anchor designs' samples weigh anchor_weight of
    the loss, the teacher designs' the rest. Writes out_dir as a run folder (the base's
    config with an "imitation" record, the model and the base's normalisation); returns
    the fit's record. variant: the config's variant name (default the base's); its seed
    is the fit's. free_altitude: the teacher's label does not depend on the altitude to
    go (a planner's), so each teacher sample is given one drawn over a deorbit's span."""
    import torch

    from agents.policy import TrainedAgent

    base_run = Path(base_run)
    base = TrainedAgent.load(base_run, fast=False)
    policy = base.model.policy
    teach = [d for d in datasets if d["kind"] == "teacher" and len(d["labels"])]
    anchor = [d for d in datasets if d["kind"] == "anchor" and len(d["labels"])]
    if not teach:
        raise ValueError("fit_student: no teacher samples")
    groups = [(teach, 1.0 - anchor_weight if anchor else 1.0)]
    if anchor:
        groups.append((anchor, anchor_weight))
    tensors = []
    for sets, weight in groups:
        raw = np.concatenate([d["observations"] for d in sets])
        y = np.concatenate([d["labels"] for d in sets])
        tensors.append((torch.as_tensor(base.normalize(raw)), torch.as_tensor(y), weight,
                        raw if sets is teach and free_altitude else None))
    torch.manual_seed(seed)
    generator = np.random.default_rng(seed)

    def batch(x, y, raw, k):
        if raw is None:
            return x[k], y[k]
        # The planner's current does not depend on the goal: its samples teach every
        # altitude to go, not only the first days' (ALTITUDE_TO_GO_SPAN).
        o = raw[k].copy()
        o[:, ALTITUDE_TO_GO] = generator.uniform(*ALTITUDE_TO_GO_SPAN, len(k))
        return torch.as_tensor(base.normalize(o)), y[k]
    params = list(policy.mlp_extractor.policy_net.parameters()) + \
        list(policy.action_net.parameters())
    optimiser = torch.optim.Adam(params, lr=learning_rate)

    def mean_action(x):
        return policy.action_net(policy.mlp_extractor.forward_actor(x)).squeeze(-1)

    def losses():
        with torch.no_grad():
            return [float(torch.mean((torch.clamp(mean_action(t[0]), -1, 1) - t[1]) ** 2))
                    for t in tensors]

    history = [losses()]
    log(f"fit: samples {[len(t[1]) for t in tensors]}, initial mse {history[0]}")
    steps = max(len(t[1]) for t in tensors) // batch_size
    for epoch in range(epochs):
        for _ in range(max(steps, 1)):
            optimiser.zero_grad()
            loss = 0.0
            for x, y, weight, raw in tensors:
                xb, yb = batch(x, y, raw, generator.integers(0, len(y), batch_size))
                loss = loss + weight * torch.mean((mean_action(xb) - yb) ** 2)
            loss.backward()
            optimiser.step()
        history.append(losses())
        log(f"fit: epoch {epoch + 1}/{epochs}, mse {history[-1]}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    base.model.save(out_dir / "model.zip")
    shutil.copy(base_run / "vecnormalize.pkl", out_dir / "vecnormalize.pkl")
    config = json.loads((base_run / "config.json").read_text())
    record = {"base_run": str(base_run), "epochs": epochs, "learning_rate": learning_rate,
              "batch_size": batch_size, "anchor_weight": anchor_weight, "seed": seed,
              "free_altitude": bool(free_altitude),
              "samples": {"teacher": int(sum(len(d["labels"]) for d in teach)),
                          "anchor": int(sum(len(d["labels"]) for d in anchor))},
              "mse_history": history}
    config["imitation"] = config.get("imitation", []) + [record]
    config["seed"] = seed
    if variant:
        config["variant"] = variant
    (out_dir / "config.json").write_text(json.dumps(config, indent=1))
    return record


DRAW_SIZE = 16
"""Designs per draw: a draw's candidates hold about 20 equatorial strong-current designs,
so more come from further draws (seeds SEED + 1000 k)."""


def _designs(n: int, seed: int, keep, prefix: str) -> list[dict]:
    from campaigns.designs import draw_designs

    designs = []
    for k in range(math.ceil(n / DRAW_SIZE)):
        designs += draw_designs(min(DRAW_SIZE, n - len(designs)), seed + 1000 * k, keep)
    for k, d in enumerate(designs):
        d["name"] = f"{prefix} {k + 1:02d}"
    return designs


def _teacher_class(kind: str) -> TeacherClass:
    if kind not in TEACHER_CLASSES:
        raise ValueError(f"teachers = {kind!r}; valid: {', '.join(TEACHER_CLASSES)}")
    return TEACHER_CLASSES[kind]


def teacher_designs(n: int, kind: str = "equatorial") -> list[dict]:
    """n designs of the teacher class kind (TEACHER_CLASSES), drawn as the validation ones
    from its seed onwards."""
    teacher = _teacher_class(kind)
    if teacher.draw is not None:
        return teacher.draw(n, teacher.seed, "teacher")
    return _designs(n, teacher.seed, teacher.keep, "teacher")


def anchor_designs(n: int, kind: str = "equatorial") -> list[dict]:
    """n designs of every kind the teacher class kind does not teach, from its anchor
    seed onwards."""
    teacher = _teacher_class(kind)
    return _designs(n, teacher.anchor_seed, lambda d: not teacher.keep(d), "anchor")


KEPT_CHI = 45.0
"""[deg] the switch limit a kept class's designs are flown behind: their planner's own."""


def kept_designs(n: int, kind: str) -> list[dict]:
    """The first n teacher designs of the class kind that an earlier round taught the base,
    named "kept NN": the base flies them as anchors, so that the student keeps what that
    round taught (round 31)."""
    designs = teacher_designs(n, kind)
    for k, d in enumerate(designs):
        d["name"] = f"kept {k + 1:02d}"
    return designs


def residual_frame_of(run) -> str:
    """The residual action frame a generalist run folder acts in (its training env's)."""
    config = json.loads((Path(run) / "config.json").read_text())
    frame = (config["hyperparams"].get("env_kwargs") or {}).get("action_frame", "current")
    if frame not in RESIDUAL_SCALES:
        raise ValueError(f"{run} acts in the {frame!r} frame; valid bases: a residual frame "
                         f"({', '.join(RESIDUAL_SCALES)})")
    return frame


def widen_residual_frame(base_run, out_dir) -> Path:
    """Write out_dir: the tilt-frame run base_run moved to the tilt_wide frame, its action
    layer halved. Its drag fractions are the base's wherever the base's unclipped action is
    at least -1 (where it is below, the wide frame gives the lower current the base's clip
    withheld); its labels can then hold a reversal (``edt_gym.actions``). Returns out_dir."""
    import torch

    from agents.policy import TrainedAgent

    base_run, out_dir = Path(base_run), Path(out_dir)
    if residual_frame_of(base_run) != "tilt":
        raise ValueError(f"widen_residual_frame: {base_run} is not in the tilt frame")
    base = TrainedAgent.load(base_run, fast=False)
    layer = base.model.policy.action_net
    scale = RESIDUAL_SCALES["tilt"] / RESIDUAL_SCALES["tilt_wide"]
    with torch.no_grad():
        layer.weight.mul_(scale)
        layer.bias.mul_(scale)
    out_dir.mkdir(parents=True, exist_ok=True)
    base.model.save(out_dir / "model.zip")
    shutil.copy(base_run / "vecnormalize.pkl", out_dir / "vecnormalize.pkl")
    config = json.loads((base_run / "config.json").read_text())
    config["hyperparams"]["env_kwargs"]["action_frame"] = "tilt_wide"
    config["frame_widened_from"] = str(base_run)
    (out_dir / "config.json").write_text(json.dumps(config, indent=1))
    return out_dir


def flight_tasks(n_teacher: int, n_anchor: int, base_run: str, starts_per_design: int,
                 days: float, round_index: int = 0, student: str | None = None,
                 beta: float = 1.0, kind: str = "equatorial", kept: tuple[str, ...] = (),
                 n_kept: int = 0) -> list[dict]:
    """The recorded flights of one DAgger round: each design's starts are drawn afresh per
    round (start indices round * starts_per_design onwards). kept: teacher classes an
    earlier round taught the base; n_kept of each class's teacher designs are anchors,
    flown by the base behind KEPT_CHI."""
    first = round_index * starts_per_design
    indices = list(range(first, first + starts_per_design))
    teacher = _teacher_class(kind)
    frame = residual_frame_of(base_run)
    switch = {} if teacher.switch is None else {"switch": f"{teacher.switch}:{base_run}"}
    if kind in kept:
        raise ValueError(f"kept = {kept!r} holds the taught class {kind!r}; valid: the "
                         "other classes")
    tasks = [{"design": d, "kind": "teacher", "teacher": teacher.spec, "student": student,
              "beta": beta, "starts": indices, "days": teacher.days or days, "pilot_seed": k,
              "label_frame": frame, "record_every": teacher.record_every, **switch}
             for k, d in enumerate(teacher_designs(n_teacher, kind))]
    tasks += [{"design": d, "kind": "anchor",
               "teacher": base_flight(base_run, ANCHOR_CHIS[k % len(ANCHOR_CHIS)]),
               "student": student, "beta": beta, "starts": indices, "days": days,
               "pilot_seed": 1000 + k, "label_frame": frame}
              for k, d in enumerate(anchor_designs(n_anchor, kind))]
    for c, other in enumerate(kept):
        tasks += [{"design": d, "kind": "anchor", "teacher": base_flight(base_run, KEPT_CHI),
                   "student": student, "beta": beta, "starts": indices, "days": days,
                   "pilot_seed": 2000 + 1000 * c + k, "label_frame": frame}
                  for k, d in enumerate(kept_designs(n_kept, other))]
    return tasks


def save_round(path, results: list[dict]):
    """The round's samples as one .npz (observations, labels, kind and design per
    sample) and its flights' record as JSON beside it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(
        path, observations=np.concatenate([r["observations"] for r in results]),
        labels=np.concatenate([r["labels"] for r in results]),
        kind=np.concatenate([[r["kind"]] * len(r["labels"]) for r in results]),
        design=np.concatenate([[r["name"]] * len(r["labels"]) for r in results]))
    flights = [{k: r[k] for k in ("name", "kind", "work_per_day", "tumbled", "wall")} |
               {"samples": len(r["labels"]), "summary": r["summary"]} for r in results]
    path.with_suffix(".json").write_text(json.dumps(flights, indent=1, default=float))


def relabel_round(path, out, anchor_run, teacher_fractions, label_frame: str):
    """Write the saved round path again at out with its labels in label_frame, the
    observations kept: each anchor sample's label is anchor_run's action (a run acting in
    label_frame: the base the anchors were flown by, moved to it), each teacher sample's
    residual_labels(teacher_fractions(observations)) (a deterministic teacher's drag
    fractions, e.g. a V0Teacher's). The flights' record is copied beside it. Returns out."""
    from agents.policy import TrainedAgent

    path, out = Path(path), Path(out)
    anchor = TrainedAgent.load(anchor_run)
    if anchor.action_frame != label_frame:
        raise ValueError(f"anchor_run acts in the {anchor.action_frame} frame; valid: a run "
                         f"in label_frame = {label_frame!r}")
    z = np.load(path)
    obs, kind = z["observations"], z["kind"]
    labels = np.empty(len(obs), np.float32)
    chunk = 200_000
    for first in range(0, len(obs), chunk):
        o, taught = obs[first:first + chunk], kind[first:first + chunk] == "teacher"
        part = np.empty(len(o), np.float32)
        if (~taught).any():
            part[~taught] = np.asarray(anchor.predict(o[~taught])[0]).reshape(-1)
        if taught.any():
            d = np.asarray(teacher_fractions(o[taught]), dtype=np.float64).reshape(-1)
            part[taught] = residual_labels(d, o[taught], label_frame)
        labels[first:first + chunk] = part
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, observations=obs, labels=labels, kind=kind, design=z["design"])
    shutil.copy(path.with_suffix(".json"), out.with_suffix(".json"))
    return out


def load_rounds(paths) -> list[dict]:
    """Datasets (one per kind and round) from saved rounds."""
    out = []
    for p in paths:
        z = np.load(p)
        for kind in ("teacher", "anchor"):
            m = z["kind"] == kind
            out.append({"kind": kind, "observations": z["observations"][m],
                        "labels": z["labels"][m]})
    return out


__all__ = ["ANCHOR_SEED", "GENERALIST25_SPEC", "HINGE40_SPEC", "KEPT_CHI", "PAPER_ANCHOR_SEED",
           "PAPER_TEACHER_DAYS", "PAPER_TEACHER_SEED", "PLANNER_SPEC", "POLAR_ANCHOR_SEED",
           "POLAR_PLANNER_SPEC", "POLAR_TEACHER_SEED", "Pilot", "START_SEED", "TEACHER_CLASSES",
           "TEACHER_SEED", "TeacherClass", "V0Teacher", "anchor_designs", "base_flight",
           "fit_student", "flight_tasks", "kept_designs", "load_rounds", "record_flight",
           "relabel_round", "residual_frame_of", "save_round", "teacher_designs",
           "widen_residual_frame"]
