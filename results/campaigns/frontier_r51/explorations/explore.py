"""An exploration after round 50 (chooses nothing; no held-out, test or fresh design flown):
where strategy 2's switch binds in the polar class's low-current corner and generalist42's
flight misses "10 % sooner at a lower p95 peak", is the miss the policy's, or is it where
the roll cap leaves every current law we have? And where does the policy's lead over
strategy 2 behind the same caps come from?

Two designs like held-out 07 (strategy 2's switch binds; C_u I_max 0.10-0.14; a roll of
33-36 deg carries the EMF), each on the first 8 starts of its sweep's seed:
- round 49's test 04 (97.1 deg, C_u I_max 0.099; strategy 2 at chi 25 off 6 %), where
  today's flight is 0.969 of strategy 2's time (round 50's exploration of it, seed 15,
  365 d);
- round 36's exploration 11 (chi 20 off 8 %), where today's flight is 0.733 (seed 5,
  200 d).

The flights, with CHI strategy 2's fastest stable chi and C the polar roll cap at its p95
peak less 1 deg (``campaigns.flights.polar_cap_deg``), all in the campaign engine:
- strategy 2 at CHI, and today's flight T = ``pitch:20:cap:C:shield:45:AGENT``;
- S, strategy 2's full drag current behind T's switch: ``pitch:20:cap:C:strategy2:45``;
- the periodic planner without the repeat behind the same roll cap, at round 29's bound 35
  with its end energy at a 30 deg roll (``cap:C:planner:35:30``) and at 33 / 29, and on
  test 04 as round 29 flew it on held-out 07, behind the switch's cap at 45
  (``planner:35:30``), and over three orbits instead of two behind the roll cap
  (``cap:C:planner:35:30:3``, round 51's longer horizon; flown on two Ray workers, ``fly 1
  ray``, in tasks of 4 starts).
And two of T's own currents changed before the switch (``transformed``, flown directly):
every drag current the agent asks for at full current, and each at 1.25 times (to full at
most).

What it found (results.md, currents.md): behind the roll cap the planner is where T is on
test 04 (0.966 and 0.970 of strategy 2's time against 0.965, all at a p95 peak of 35.3 deg)
and 3-5 % later than T on exploration 11; uncapped, it is 0.907 on test 04 at 38.0 deg,
above strategy 2's 36.4. S is 10 % later than strategy 2 on test 04 and 25 % later than T on
exploration 11, and T with every drag current at full is within 1 % of S: T's own partial
currents carry its lead. Scaled up 1.25 times they are 14 % later on test 04 and 3 % sooner
on exploration 11. Over three orbits instead of two, the planner behind the roll cap is
0.973 on test 04 (at 35.3 deg): the longer horizon does not move it. The two planner
flights behind the roll cap on test 04 were first flown
by a scratch script as the same campaign (case, seed, starts, horizon); their rows were
copied here and ``fly 1`` resumed from them.

``currents`` records how T's currents differ from strategy 2's on test 04 (its first 2
starts, 20 d, every control period): the share of periods at less than full current, the
mean current, the mean drag fraction where the drag current would add energy to the roll
and where it would take it out, by the EMF's quartile, and the mean |sin phi|.

From the repository root, single-threaded:

    python results/campaigns/frontier_r51/explorations/explore.py fly LANE   # 1 or 2
    python results/campaigns/frontier_r51/explorations/explore.py compare
    python results/campaigns/frontier_r51/explorations/explore.py currents
"""
import json
import statistics
import sys
from pathlib import Path

import numpy as np

from campaigns import CampaignSpec, run_campaign
from campaigns.analysis import flight_limit
from campaigns.designs import design_case
from campaigns.engine import read_runs
from campaigns.execute import PredictPolicy, _single_threaded
from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST, polar_cap_deg
from campaigns.policies import build
from campaigns.round_scripts import load_round_script
from campaigns.starts import draw_starts, simulator_of
from campaigns.stats import mean_ratio, paired_bootstrap, quantile
from edt_gym.actions import drag_fractions
from edt_gym.observation import ANGLE_SCALE, N_OBS

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
STARTS = 8
TRANSFORMS = {"T, every drag current at full": lambda d: np.where(d > 0, 1.0, d),
              "T, every drag current at 1.25 times": lambda d: np.where(
                  d > 0, np.minimum(1.0, 1.25 * d), d)}


class Design:
    """A case, its strategy 2 sweep's rows, the sweep's seed and horizon, its lane."""

    def __init__(self, case, sweep_rows, seed, max_days, lane, uncapped_planner):
        self.case, self.seed, self.max_days, self.lane = case, seed, max_days, lane
        self.uncapped_planner = uncapped_planner
        limit = flight_limit(sweep_rows, case.name, *FLIGHT_LIMIT_RANGE_DEG)
        self.chi, self.cap = limit["chi_deg"], polar_cap_deg(limit["peak_p95_deg"])

    def flights(self) -> dict:
        c = f"{self.cap:g}"
        flights = {
            "strategy 2 at CHI": f"strategy2:{self.chi:g}",
            "T (today's flight)": f"pitch:20:cap:{c}:shield:45:{SHIPPED_GENERALIST}",
            "S (strategy 2's current behind T's switch)": f"pitch:20:cap:{c}:strategy2:45",
            "planner 35 / 30 behind the roll cap": f"cap:{c}:planner:35:30",
            "planner 33 / 29 behind the roll cap": f"cap:{c}:planner:33:29"}
        if self.uncapped_planner:
            flights["planner 35 / 30 behind the switch's cap at 45 (round 29's)"] = \
                "planner:35:30"
            flights["planner 35 / 30 over three orbits behind the roll cap"] = \
                f"cap:{c}:planner:35:30:3"
        return flights

    def folder(self) -> Path:
        return HERE / f"fly51_{self.case.name.replace(' ', '')}"


def designs() -> list[Design]:
    test49 = load_round_script(CAMPAIGNS / "pitchcap_r49" / "test.py")
    (d04,) = [d for d in test49.explore.designs() if d["name"].endswith("04")]
    r36 = load_round_script(CAMPAIGNS / "caps_r36" / "flights.py")
    (e11,) = [c for c, _ in r36.validation_cases() if c.name == "exploration 11"]
    r36_rows = [r for f in r36.ROUND26 for r in read_runs(f / "runs.parquet")]
    return [Design(design_case(d04), read_runs(test49.folder("sweep", d04) / "runs.parquet"),
                   15, 365.0, 1, True),
            Design(e11, r36_rows, 5, 200.0, 2, False)]


def transformed(shield, transform):
    """The shielded agent with its drag fractions changed before its switch decides (the
    shield itself, its agent replaced)."""
    inner, frame = shield.agent, shield.agent_frame

    class Agent:
        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            a, state = inner.predict(obs, state, episode_start, deterministic)
            batch = np.atleast_2d(np.asarray(obs, dtype=np.float32))
            a = np.array(a, dtype=np.float32).reshape(batch.shape[0], -1)
            a[:, 0] = transform(drag_fractions(a[:, 0], batch, frame))
            return a, state

    shield.agent, shield.agent_frame = Agent(), "emf"
    return shield


def fly_transformed(design: Design, transform) -> list[dict]:
    starts = draw_starts("random", design.seed, list(range(STARTS)), design.case)
    sim = simulator_of(starts)
    shield = build(design.flights()["T (today's flight)"], design.case.max_current)
    policy = transformed(shield, transform)
    control = PredictPolicy(policy, sim.n, sim, [s.drop for s in starts])
    result = sim.run_deorbit(control, max_days=design.max_days, progress=False,
                             until_field_end=True)
    out = []
    for j, s in enumerate(starts):
        m = result.summary(j)
        out.append({"start": s.index, "days_goal_osculating": m["days_goal_osculating"],
                    "tumbled": bool(m["tumbled"]), "on_fraction": m["on_fraction"],
                    "peak_libration_deg": max(m["max_abs_theta_deg"], m["max_abs_phi_deg"])})
    return out


def fly(lane: int, executor: str = "inline"):
    _single_threaded()
    for design in designs():
        if design.lane != lane:
            continue
        specs = list(design.flights().values())
        spec = CampaignSpec(specs, [design.case], starts=STARTS, seed=design.seed,
                            max_days=design.max_days, chunk_size=4, name=design.folder().name)
        print(design.folder().name, specs, flush=True)
        run_campaign(spec, design.folder(), executor=executor, progress=False, figures=False,
                     resume=True)
        path = design.folder() / "transformed.json"
        done = json.loads(path.read_text()) if path.exists() else {}
        for name, transform in TRANSFORMS.items():
            if name not in done:
                done[name] = fly_transformed(design, transform)
                path.write_text(json.dumps(done, indent=1) + "\n")


def line(name, runs, reference, today) -> str:
    def days(rs):
        return {r["start"]: r["days_goal_osculating"] for r in rs}

    mine, ref, t = days(runs), days(reference), days(today)
    ratio = "-"
    if runs is not reference:
        pairs = [(mine[k], ref[k]) for k in mine if np.isfinite(mine[k]) and np.isfinite(ref[k])]
        ratio = "{:.3f} [{:.3f}, {:.3f}]".format(
            *paired_bootstrap(*map(np.array, zip(*pairs)), mean_ratio))
    to_t = [mine[k] / t[k] for k in mine if np.isfinite(mine[k]) and np.isfinite(t[k])]
    peak = quantile([r["peak_libration_deg"] for r in runs], 0.95)
    return (f"| {name} | {sum(r['tumbled'] for r in runs)} / {len(runs)} | "
            f"{quantile(list(mine.values()), 0.5):.1f} | {peak:.1f} | "
            f"{100 * statistics.mean(r['on_fraction'] for r in runs):.0f} % | "
            f"{ratio} | {statistics.mean(to_t):.3f} |")


def compare():
    out = ["# Exploration after round 50 (chooses nothing): the roll cap's frontier where "
           "the switch binds in the polar corner", "",
           f"The first {STARTS} starts of each design's sweep seed; ratios are paired means "
           "over the starts (bootstrap 95 % interval against strategy 2).", "",
           "| flight | tumbles | median d | p95 peak [deg] | on-time | ratio to strategy 2 "
           "at CHI [95 % CI] | ratio to T |", "|---|---|---|---|---|---|---|"]
    for design in designs():
        rows = read_runs(design.folder() / "runs.parquet")
        by = {name: [r for r in rows if r["policy"] == spec]
              for name, spec in design.flights().items()}
        by.update(json.loads((design.folder() / "transformed.json").read_text()))
        out.append(f"| **{design.case.name}** (CHI {design.chi:g}, C {design.cap:g}) "
                   "| | | | | | |")
        for name, runs in by.items():
            out.append(line(name, runs, by["strategy 2 at CHI"], by["T (today's flight)"]))
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


class Recorder:
    """A policy's observations and currents (drag fractions after its switch), every period."""

    def __init__(self, policy):
        self.policy, self.n_obs, self.action_frame = policy, policy.n_obs, policy.action_frame
        self.obs, self.fractions = [], []

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        a, state = self.policy.predict(obs, state, episode_start, deterministic)
        self.obs.append(np.array(obs, dtype=np.float64))
        self.fractions.append(np.array(a, dtype=np.float64).reshape(len(obs), -1)[:, 0])
        return a, state


CURRENT_STARTS, CURRENT_DAYS = 2, 20.0


def currents():
    _single_threaded()
    design = designs()[0]
    out = ["# T's currents against strategy 2's on round 49's test 04", "",
           f"Seed {design.seed}'s first {CURRENT_STARTS} starts, {CURRENT_DAYS:g} d, every "
           "control period of both starts (written by explore.py currents). The drag "
           "fraction is the current over I_max sgn(E_m) after the switch; 'pumps the roll': "
           "the drag current's torque adds energy to the roll (sgn(E_m) b_phi phi' > 0).", "",
           "| flight | periods below full current | mean fraction | where it pumps the roll | "
           "where it damps it | by the EMF's quartile, smallest first | mean abs(sin phi) |",
           "|---|---|---|---|---|---|---|"]
    for name in ("T (today's flight)", "strategy 2 at CHI"):
        starts = draw_starts("random", design.seed, list(range(CURRENT_STARTS)), design.case)
        sim = simulator_of(starts)
        policy = build(design.flights()[name], design.case.max_current)
        if hasattr(policy, "control_row"):  # strategy 2: its full current, switched
            policy = StrategyAsPredict(policy)
        recorder = Recorder(policy)
        control = PredictPolicy(recorder, sim.n, sim, [s.drop for s in starts])
        sim.run_deorbit(control, max_days=CURRENT_DAYS, progress=False, until_field_end=True)
        obs = np.concatenate(recorder.obs)
        d = np.concatenate(recorder.fractions)
        emf = obs[:, 7]
        pumps = np.sign(emf) * obs[:, 9] * obs[:, 3] > 0
        edges = np.quantile(np.abs(emf), [0.25, 0.5, 0.75])
        quartile = np.digitize(np.abs(emf), edges)
        by_emf = ", ".join(f"{d[quartile == q].mean():.2f}" for q in range(4))
        out.append(f"| {name} | {100 * np.mean((d > 0) & (d < 0.999)):.0f} % | {d.mean():.3f} "
                   f"| {d[pumps].mean():.3f} | {d[~pumps].mean():.3f} | {by_emf} | "
                   f"{np.mean(np.abs(np.sin(obs[:, 1] * ANGLE_SCALE))):.3f} |")
        print(out[-1], flush=True)
    (HERE / "currents.md").write_text("\n".join(out) + "\n")


class StrategyAsPredict:
    """Strategy 2 (a compiled-loop law) asked period by period through predict, for the
    recorder: its switched full drag current as a drag fraction (the EMF frame)."""

    action_frame = "emf"
    n_obs = N_OBS

    def __init__(self, strategy):
        self.strategy = strategy

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        action, _ = self.strategy.predict(obs)
        return np.abs(action), state


if __name__ == "__main__":
    {"fly": lambda: fly(int(sys.argv[2]), *sys.argv[3:]), "compare": compare,
     "currents": currents}[sys.argv[1]]()
