"""Round 31b's reproduction check (PROTOCOL.md): the largest absolute difference between the
parameters of each round-1 student of `runs/imitation/dagger31b` and those of
`results/agents/generalist31` (round 31's seed-0 fit), and between their observation
normalisers. From the repository root:

    python results/campaigns/imitation_r31b/reproduce.py [runs/imitation/dagger31b]
"""

import sys
from pathlib import Path

import numpy as np

from agents.policy import TrainedAgent

OUT = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/imitation/dagger31b")
SHIPPED = Path("results/agents/generalist31")


def parameters(run: Path) -> tuple[dict, np.ndarray, np.ndarray]:
    from stable_baselines3 import PPO

    model = PPO.load(run / "model.zip", device="cpu")
    state = {k: v.detach().numpy() for k, v in model.policy.state_dict().items()}
    norm = TrainedAgent.load(run).obs_rms
    return state, norm.mean, norm.var


def main():
    shipped, mean, var = parameters(SHIPPED)
    for run in sorted(OUT.glob("ppo-dagger31br1-seed*")):
        state, m, v = parameters(run)
        worst = max(float(np.max(np.abs(state[k] - shipped[k]))) for k in shipped)
        scale = max(float(np.max(np.abs(shipped[k]))) for k in shipped)
        print(f"{run.name}: largest parameter difference from generalist31 {worst:.3g} "
              f"(largest parameter {scale:.3g}); normaliser mean {np.max(np.abs(m - mean)):.3g}, "
              f"variance {np.max(np.abs(v - var)):.3g}")


if __name__ == "__main__":
    main()
