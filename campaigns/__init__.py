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

import os

# Ray reads this when it is imported: 0 makes a local instance bind to 127.0.0.1 only (on
# Linux it would otherwise listen on every interface). Set before any import of ray; a
# program that imports ray before campaigns must set it itself.
os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")

from campaigns.engine import CampaignSpec, run_campaign  # noqa: E402
from campaigns.starts import START_DISTRIBUTIONS, Case  # noqa: E402

__all__ = ["START_DISTRIBUTIONS", "CampaignSpec", "Case", "run_campaign"]
