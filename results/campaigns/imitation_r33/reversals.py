"""The share of control periods with a reversal (a drag fraction below zero) on round 33's
teacher designs (PROTOCOL.md, exploration): the planner's labels against the students'
actions on the same observations, from round 1's flights (round 0's student flying), in
the tilt_wide frame. The round files are under runs/ (not committed); from the
repository root:

    python results/campaigns/imitation_r33/reversals.py [runs/imitation/dagger33]
"""

import sys
from pathlib import Path

import numpy as np

from agents.policy import TrainedAgent
from edt_gym.actions import drag_fractions

OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/imitation/dagger33")


def main():
    z = np.load(OUT / "round_1.npz")
    teacher = z["kind"] == "teacher"
    obs, labels = z["observations"][teacher], z["labels"][teacher]
    planner = drag_fractions(labels, obs, "tilt_wide")
    print(f"round 1's teacher samples: {len(labels)}; the planner reverses in "
          f"{np.mean(planner < 0):.3f} of them")
    for name in ("ppo-dagger33r0-seed0", "ppo-dagger33r1-seed0", "base-wide"):
        agent = TrainedAgent.load(OUT / name)
        d = drag_fractions(agent.predict(obs)[0].reshape(-1), obs, agent.action_frame)
        both = np.mean((d < 0) & (planner < 0)) / max(np.mean(planner < 0), 1e-12)
        print(f"{name}: reverses in {np.mean(d < 0):.3f}; where the planner reverses, "
              f"{both:.3f}; mean |d - planner| {np.mean(np.abs(d - planner)):.3f}")


if __name__ == "__main__":
    main()
