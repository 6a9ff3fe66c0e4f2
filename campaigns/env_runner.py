"""The single-env reference harness: one start of a campaign flown step by step through
``gym.make("EDTDeorbitFull-v0", goal="mean")`` and the policy's ``predict``, the way a
Gymnasium user would. The batched engine is tested against it."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

import edt_gym  # noqa: F401  (registers the envs)
from campaigns.policies import build
from campaigns.starts import START_DISTRIBUTIONS, Case
from edt_gym.envs.core import STEPS_PER_DAY


def run_in_env(spec: str, case: Case, distribution: str, seed: int, index: int,
               max_days: float) -> dict:
    """Fly start ``index`` of (distribution, seed) for at most max_days; returns the run's
    J terms, goal days and per-step samples (time_days, a, theta, phi, current)."""
    policy = build(spec, case.max_current)
    v1 = getattr(policy, "n_obs", 14) == 21
    kwargs = {**START_DISTRIBUTIONS[distribution], **case.env,
              "inclination_deg": case.inclination_deg, "goal": "mean"}
    kwargs.update(case.system if v1 else {"max_current": case.max_current})
    if v1:
        kwargs["action_frame"] = getattr(policy, "action_frame", "current")
    env = gym.make("EDTDeorbitFull-v1" if v1 else "EDTDeorbitFull-v0",
                   max_episode_steps=int(round(max_days * STEPS_PER_DAY)), **kwargs)
    # The campaign's own generator for this start, so the env draws the same start.
    env.unwrapped.np_random = np.random.default_rng([int(seed), int(index)])
    obs, info = env.reset()
    if hasattr(policy, "attach"):
        policy.attach(env.unwrapped.simulator)
    samples = [(info["time_days"], info["semi_major_axis"], info["theta"], info["phi"],
                info["current"])]
    j_lib = j_dep = 0.0
    days_osc = math.nan
    while True:
        action, _ = policy.predict(obs, None, None, True)
        obs, _, terminated, truncated, info = env.step(np.asarray(action, np.float32))
        j_lib -= info["libration"]
        j_dep -= info["deorbit_work"]
        samples.append((info["time_days"], info["semi_major_axis"], info["theta"],
                        info["phi"], info["current"]))
        if math.isnan(days_osc) and info["goal_osculating"]:
            days_osc = info["time_days"]
        if terminated or truncated:
            break
    env.close()
    return {"J_libration": j_lib, "J_deorbit": j_dep, "days_goal_osculating": days_osc,
            "tumbled": info["tumble_penalty"] < 0, "samples": np.array(samples)}
