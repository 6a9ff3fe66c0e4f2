"""campaigns.round_scripts: a round's committed script loaded from another as a module."""

import pytest

from campaigns.round_scripts import load_round_script


def test_a_round_script_loads_as_a_module_without_running_its_main(tmp_path):
    round_dir = tmp_path / "imitation_r99"
    round_dir.mkdir()
    script = round_dir / "compare.py"
    script.write_text('ROUND = "99"\nran = []\nif __name__ == "__main__":\n'
                      '    ran.append(1)\n')
    first, second = load_round_script(script), load_round_script(script)
    assert first.__name__ == "imitation_r99.compare" and first.ROUND == "99"
    assert first.ran == []
    first.ROUND = "100"  # each load is a fresh module, whose names a later round sets
    assert second.ROUND == "99"
    assert load_round_script(script, "other").__name__ == "other"
    with pytest.raises(ValueError, match="round script .*missing.py does not exist"):
        load_round_script(round_dir / "missing.py")
