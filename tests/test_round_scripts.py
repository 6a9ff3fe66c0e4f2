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


def test_a_round_test_appends_its_verdict_to_the_results_compare_wrote(tmp_path):
    """run_round_test: the exploration's main runs on every command; only after compare
    are the verdict's lines appended to results.md (after a blank line) and returned."""
    from types import SimpleNamespace

    from campaigns.round_scripts import run_round_test

    calls = []

    def main(argv):
        calls.append(argv[1:])
        if argv[1:] == ["compare"]:
            (explore.HERE / "results.md").write_text("# table\n")

    explore = SimpleNamespace(HERE=tmp_path / "test", main=main)
    assert run_round_test(["test.py", "sweep", "1"], explore, lambda: ["never"]) is None
    assert (tmp_path / "test").is_dir() and not (tmp_path / "test" / "results.md").exists()
    text = run_round_test(["test.py", "compare"], explore, lambda: ["## The rule", "adopted"])
    assert text == "## The rule\nadopted"
    assert (tmp_path / "test" / "results.md").read_text() == "# table\n\n## The rule\nadopted\n"
    assert calls == [["sweep", "1"], ["compare"]]


def test_a_lane_command_gives_the_lanes_designs_in_order_or_none_for_compare():
    """lane_command: `sweep LANE` and `fly LANE` give the kind and the lane's designs in the
    lane's order (by the last two characters of their names); `compare` gives None; any
    other command line exits with the script's usage."""
    from campaigns.round_scripts import lane_command

    drawn = [{"name": f"test {k:02d}"} for k in (1, 2, 3)]
    lanes = {1: ("03", "01"), 2: ("02",)}
    assert lane_command(["t.py", "sweep", "1"], lanes, lambda: drawn, "t.py") == \
        ("sweep", [drawn[2], drawn[0]])
    assert lane_command(["t.py", "fly", "2"], lanes, lambda: drawn, "t.py") == \
        ("fly", [drawn[1]])
    assert lane_command(["t.py", "compare"], lanes, lambda: drawn, "t.py") is None
    for bad in (["t.py"], ["t.py", "fly", "3"], ["t.py", "run", "1"], ["t.py", "fly"]):
        with pytest.raises(SystemExit, match=r"usage: t.py sweep\|fly LANE \(1 or 2\), or "
                                             r"t.py compare"):
            lane_command(bad, lanes, lambda: drawn, "t.py")
