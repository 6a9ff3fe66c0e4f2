"""Every JSON file committed under results/ and tests/data/ parses as strict JSON: no bare
NaN or Infinity, which strict parsers reject (the project writes null)."""

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FILES = sorted(p for d in ("results", "tests/data") for p in (ROOT / d).rglob("*.json"))


def _refuse(constant):
    raise ValueError(f"bare {constant}")


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(ROOT)) for p in FILES])
def test_committed_json_is_strict(path):
    json.loads(path.read_text(), parse_constant=_refuse)
