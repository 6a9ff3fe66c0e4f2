"""Reinforcement-learning agents for EDTDeorbit-v0 (Stable-Baselines3 PPO and SAC).

- ``agents.config``: zoo-style hyperparameters (``agents/hyperparams/{ppo,sac}.yml``);
- ``agents.envs``: the training vector env (one batched simulator) with ``VecNormalize``;
- ``agents.callbacks``: TensorBoard scalars, periodic evaluation, checkpoints;
- ``agents.training``: ``build_config`` and ``train`` (run folders that resume);
- ``agents.policy``: ``TrainedAgent``, a trained model acting on raw observations;
- ``agents.evaluation``: the one harness for agents and baselines on full deorbits;
- ``agents.throughput``: ``ppo_throughput(seconds)``.

Needs the ``rl`` extra (torch, stable-baselines3, tensorboard).
"""

__all__ = ["callbacks", "config", "envs", "evaluation", "policy", "throughput", "training"]
