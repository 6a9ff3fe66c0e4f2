"""Loading one round's committed script from another's (results/campaigns is a folder of
rounds, not a package): a later round reuses an earlier round's rule, tables or flights by
loading its script as a module and setting the module-level names it documents."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType


def load_round_script(path, name: str | None = None) -> ModuleType:
    """The script at path run as a fresh module (its ``__main__`` block not run), named
    name (default: the round folder and the script's stem, e.g. "imitation_r39.compare")."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"round script {path} does not exist")
    spec = importlib.util.spec_from_file_location(
        name or f"{path.parent.name}.{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def lane_command(argv, lanes: dict, designs, script: str) -> tuple[str, list[dict]] | None:
    """A round script's ``sweep LANE``, ``fly LANE`` or ``compare`` command line (rounds
    44-49): ('sweep' or 'fly', the designs of that lane, in ``lanes[LANE]``'s order of
    design numbers, the last two characters of each name that ``designs()`` gives), or
    None for compare. Any other command line exits with the usage of ``script``."""
    if argv[1:] == ["compare"]:
        return None
    if len(argv) == 3 and argv[1] in ("sweep", "fly") and argv[2] in ("1", "2"):
        by_number = {d["name"][-2:]: d for d in designs()}
        return argv[1], [by_number[n] for n in lanes[int(argv[2])]]
    sys.exit(f"usage: {script} sweep|fly LANE (1 or 2), or {script} compare")


def run_round_test(argv, explore: ModuleType, verdict) -> str | None:
    """A round test's command line (rounds 44-47): ``explore.main(argv)`` (sweep LANE, fly
    LANE or compare, into ``explore.HERE``); after compare, the lines of ``verdict()``
    appended to the results.md that compare wrote, and returned as one text to print."""
    Path(explore.HERE).mkdir(exist_ok=True)
    explore.main(argv)
    if argv[1:] != ["compare"]:
        return None
    text = "\n".join(verdict())
    with open(Path(explore.HERE) / "results.md", "a") as f:
        f.write("\n" + text + "\n")
    return text
