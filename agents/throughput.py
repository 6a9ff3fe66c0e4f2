"""Training throughput of PPO with the committed hyperparameters (for scripts/benchmark.py)."""

from __future__ import annotations

import time

from stable_baselines3.common.vec_env import VecEnvWrapper


class _Timed(VecEnvWrapper):
    """Accumulates the wall time spent inside the wrapped vector env."""

    def __init__(self, venv):
        super().__init__(venv)
        self.seconds = 0.0

    def reset(self):
        t = time.perf_counter()
        out = self.venv.reset()
        self.seconds += time.perf_counter() - t
        return out

    def step_async(self, actions):
        t = time.perf_counter()
        self.venv.step_async(actions)
        self.seconds += time.perf_counter() - t

    def step_wait(self):
        t = time.perf_counter()
        out = self.venv.step_wait()
        self.seconds += time.perf_counter() - t
        return out


def ppo_throughput(seconds: float = 30.0, n_envs: int | None = None, threads: int = 1,
                   seed: int = 0) -> dict:
    """Train PPO (agents/hyperparams/ppo.yml, EDTDeorbit-v0's SB3 vector env with
    VecNormalize) for about ``seconds`` of wall time, rollouts and updates included.

    Returns {"env_steps_per_s": env steps per second of training wall time,
    "env_time_share": share of that time inside the env (simulator + adapter),
    "steps", "seconds", "n_envs"}. The first call compiles nothing new (the simulator's
    kernels are cached) but builds the model; that set-up is outside the timing."""
    import torch
    from stable_baselines3.common.logger import Logger
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.callbacks import StopAfter
    from agents.config import normalize_kwargs, observation_indices
    from agents.envs import make_vec_env
    from agents.training import build_config, make_model

    torch.set_num_threads(int(threads))
    config = build_config("ppo", n_envs=n_envs, seed=seed)
    hp = config["hyperparams"]
    timed = _Timed(make_vec_env(hp["n_envs"], hp["env_kwargs"], seed,
                                observation_indices(hp)))
    env = VecNormalize(timed, **normalize_kwargs(hp))
    model = make_model(config, env)
    # A logger with no outputs: without one, SB3 makes a folder in the temp directory at
    # every learn() (a benchmark run would leave one behind each time).
    model.set_logger(Logger(None, []))
    timed.seconds = 0.0
    start = time.perf_counter()
    model.learn(total_timesteps=10**12, callback=StopAfter(seconds))
    wall = time.perf_counter() - start
    steps = int(model.num_timesteps)
    return {"env_steps_per_s": steps / wall, "env_time_share": timed.seconds / wall,
            "steps": steps, "seconds": wall, "n_envs": int(hp["n_envs"])}
