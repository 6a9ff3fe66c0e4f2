"""`edt-gym benchmark` in its --quick smoke mode: it runs and writes every figure of the
simulator, env and campaign sections and the machine description. Speed is never asserted
here (the figures depend on the machine)."""

import json
import math
import subprocess
import sys

import pytest

FIGURES = ("rhs_ns", "step_us", "batch64_step_per_s", "batch64_step_1thread_per_s",
           "batch64_loop_per_s", "deorbit_s", "import_cold_s", "import_cached_s",
           "env_single_per_s", "env_vector64_per_s", "env_v1_tilt_vector64_per_s",
           "campaign_s2_64_s", "campaign_ray_overhead")
MACHINE = ("cpu_model", "cores", "python", "numpy", "numba", "date")


def _positive(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) \
        and x > 0


@pytest.mark.slow
def test_quick_benchmark_writes_every_figure(tmp_path):
    out = tmp_path / "b.json"
    proc = subprocess.run([sys.executable, "-m", "edt_gym.cli", "benchmark", "simulator",
                           "env", "campaign", "--quick", "--out", str(out)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert "import + compile, cached" in proc.stdout  # the table was printed
    data = json.loads(out.read_text())
    assert data["mode"] == "quick"

    machine = data["machine"]
    for key in MACHINE:
        assert machine.get(key), key
    assert isinstance(machine["cores"], int) and machine["cores"] >= 1

    figures = data["figures"]
    assert set(FIGURES) <= set(figures)
    for name in FIGURES:
        f = figures[name]
        if name == "import_cold_s" and f["value"] is None:
            assert f["reason"]  # skipped in quick mode, and says why
            continue
        assert _positive(f["value"]), (name, f["value"])
        assert isinstance(f["repeats"], int) and f["repeats"] >= 1, name
        assert len(f["samples"]) == f["repeats"], name
        assert all(_positive(s) for s in f["samples"]), name
        assert f["unit"], name
        assert len(f["load_average"]) == 3, name
    assert _positive(figures["deorbit_s"]["days_simulated"])
    assert not (tmp_path / "runs").exists()  # --out named the file; nothing else written
