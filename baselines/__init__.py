"""Analytic current-control strategies of the paper, as baselines, and the rigid-tether
reference. Every policy here (and every trained agent) acts through the same interface:
``predict(observation)`` on the env's observation; the direct strategies and the
reference also give ``control_row()`` for the simulator's compiled loop."""

from baselines.direct import DirectStrategy, strategy_1, strategy_2
from baselines.reference import RigidTetherReference

__all__ = ["DirectStrategy", "RigidTetherReference", "strategy_1", "strategy_2"]
