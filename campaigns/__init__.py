"""Campaigns: every comparison between policies as a distribution over paired random
starts, run in batches on Ray (an embedded local instance, or a cluster by address).

A campaign is policies x cases x K starts drawn from a named start distribution with a
seed; every policy flies the same K starts of a case (common random numbers), so every
comparison is paired. ``run_campaign`` executes it and writes ``runs.parquet`` (one row
per run), ``summary.json`` and the figures; ``edt-gym evaluate`` is its command line.

- ``campaigns.starts``: the named start distributions and the draws;
- ``campaigns.policies``: policy specs (strategies, the rigid reference, agents) and
  their families;
- ``campaigns.execute``: one task, a batch of starts of one policy and case on one
  batched Simulator;
- ``campaigns.engine``: the executor (Ray or inline), streaming rows as tasks finish;
- ``campaigns.stats``: Wilson and bootstrap intervals, summaries per policy and case;
- ``campaigns.report``, ``campaigns.figures``: the markdown table and the figures.
"""

from campaigns.engine import CampaignSpec, run_campaign
from campaigns.starts import START_DISTRIBUTIONS, Case

__all__ = ["START_DISTRIBUTIONS", "CampaignSpec", "Case", "run_campaign"]
