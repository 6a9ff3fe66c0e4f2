"""Output files: strict JSON written atomically, output folders checked before long runs,
and the provenance (package version, git commit) every output records."""

from __future__ import annotations

import json
import math
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np


def json_safe(x):
    """x with numpy scalars and arrays as Python values, tuples as lists and NaN or
    infinities as None, so that strict JSON parsers read it."""
    if isinstance(x, dict):
        return {str(k): json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    if isinstance(x, np.ndarray):
        return [json_safe(v) for v in x.tolist()]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, Path):
        return str(x)
    return x


def write_json(path, data, indent: int | None = 1) -> Path:
    """Write strict JSON (NaN as null) atomically: into a temporary file of its own in the
    same folder, then renamed, so a kill mid-write keeps the previous file and two writers
    never share a temporary name."""
    path = Path(path)
    text = json.dumps(json_safe(data), indent=indent, allow_nan=False)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def read_json(path, what: str = "file"):
    """JSON from path; a missing or corrupt file raises ``ValueError`` naming it."""
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"{what} {path} does not exist") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{what} {path} is not valid JSON ({exc})") from None


def prepare_output_dir(path) -> Path:
    """Create the folder and check that it is writable now, before a long run."""
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".write-test.", dir=path)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise ValueError(f"output folder {path} is not writable: {exc}") from None
    return path


def provenance() -> dict:
    """The package version and the git commit of the source tree (None outside a git
    checkout; ``dirty`` when it has uncommitted changes)."""
    from edt_gym import __version__

    root = Path(__file__).resolve().parents[1]
    commit = dirty = None
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                                text=True, timeout=10, check=True).stdout.strip() or None
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                                cwd=root, capture_output=True, text=True, timeout=10,
                                check=True).stdout
        dirty = bool(status.strip())
    except (OSError, subprocess.SubprocessError):
        pass
    return {"edt_gym": __version__, "git_commit": commit, "git_dirty": dirty}
