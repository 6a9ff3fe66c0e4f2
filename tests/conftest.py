"""Fixtures shared by the test modules."""

from __future__ import annotations

import json
import shutil

import pytest


@pytest.fixture
def generalist_run(tmp_path):
    """make(name, **env_kwargs): a copy of the shipped first generalist's run folder,
    named name, with its training env's arguments updated: a trained run of another
    training configuration (a switch, a range of limits) without training one."""
    from edt_gym.cli import REPO

    def make(name: str, **env_kwargs):
        run = tmp_path / name
        shutil.copytree(REPO / "results" / "agents" / "generalist", run)
        config = json.loads((run / "config.json").read_text())
        config["hyperparams"].setdefault("env_kwargs", {}).update(env_kwargs)
        (run / "config.json").write_text(json.dumps(config))
        return run

    return make
