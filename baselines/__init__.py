"""Analytic current-control strategies of the paper, as baselines."""

from baselines.direct import DirectStrategy, strategy_1, strategy_2

__all__ = ["DirectStrategy", "strategy_1", "strategy_2"]
