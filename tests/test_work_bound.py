"""The bound on Lorentz work within a libration bound (baselines.work_bound).

The closed-form maximum over the square |theta|, |phi| <= a is compared with a brute-force
search over an 801 x 801 grid of the square (never below it, above it by less than the
grid's resolution allows); the orbital-frame velocities with vis-viva and with the
simulator's own E_m; and a short strategy-2 flight's ledger with the simulator's Lorentz
work and with the bound it must respect.
"""

import math

import numpy as np
import pytest

from baselines import strategy_2
from baselines.work_bound import WorkLedger, fly, max_emf_within, orbital_velocities
from edt_gym import InitialLibration, InitialOrbit, Simulator
from edt_gym.constants import MU_EARTH
from edt_gym.core import layout as L
from edt_gym.simulator import READOUT_COLUMNS as COL


def _tether_directions(bound, n=801):
    grid = np.linspace(-bound, bound, n)
    theta, phi = np.meshgrid(grid, grid, indexing="ij")
    return np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta),
                     np.sin(phi)], -1).reshape(-1, 3)


@pytest.mark.parametrize("bound_deg", [3.0, 17.0, 38.0, 70.0, 90.0])
def test_the_closed_form_maximum_matches_a_search_of_the_square(bound_deg):
    w = np.random.default_rng(4).normal(size=(400, 3))
    w[:50, 2] = 0.0  # fields in the orbit plane and along one axis: the edge cases
    w[50:60, :2] = 0.0
    bound = math.radians(bound_deg)
    searched = np.abs(w @ _tether_directions(bound).T).max(axis=1)
    exact = max_emf_within(w, bound)
    assert np.all(exact >= searched - 1e-12)
    # A grid step of 2a/800 misses the maximum by at most |w| (step)^2 / 2 per angle.
    step = 2 * bound / 800
    assert np.all(exact - searched <= np.linalg.norm(w, axis=1) * step ** 2)


def test_the_bound_runs_from_the_rigid_tether_to_every_direction():
    w = np.random.default_rng(5).normal(size=(100, 3))
    assert np.allclose(max_emf_within(w, 1e-9), np.abs(w[:, 0]), rtol=0, atol=1e-8)
    assert np.allclose(max_emf_within(w, math.pi / 2), np.linalg.norm(w, axis=1))
    values = [max_emf_within(w, math.radians(b)) for b in (5, 15, 30, 45, 60, 89)]
    assert all(np.all(hi >= lo - 1e-15) for lo, hi in zip(values, values[1:]))
    for bad in (0.0, -0.1, 2.0, math.nan):
        with pytest.raises(ValueError, match="bound"):
            max_emf_within(w, bad)
    with pytest.raises(ValueError, match="shape"):
        max_emf_within(np.ones((3, 2)), 0.3)


def _simulator():
    orbits = [InitialOrbit(altitude=500e3 + 50e3 * j, eccentricity=0.01 * j,
                           inclination_deg=20.0 + 30.0 * j, true_anomaly_deg=40.0 * j)
              for j in range(3)]
    librations = [InitialLibration(pitch_deg=10.0 * j, roll_deg=-8.0 * j) for j in range(3)]
    return Simulator(orbit=orbits, libration=librations)


def test_orbital_velocities_obey_vis_viva_and_give_the_simulators_emf():
    sim = _simulator()
    sim.advance(7)
    out = sim.readout()
    v, v_rel = orbital_velocities(sim.states, out[:, COL["inc"]],
                                  out[:, COL["arglat"]])
    r = out[:, COL["radius"]]
    a = sim.semi_major_axis
    assert np.allclose(np.sum(v * v, 1), MU_EARTH * (2 / r - 1 / a), rtol=1e-12)
    assert np.allclose(np.linalg.norm(v_rel, axis=1), out[:, COL["vrel"]],
                       rtol=1e-12)
    theta, phi = out[:, COL["theta"]], out[:, COL["phi"]]
    e_t = np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta),
                    np.sin(phi)], 1)
    field = out[:, [COL["bx"], COL["by"], COL["bz"]]]
    assert np.allclose(np.sum(np.cross(v_rel, field) * e_t, 1), out[:, COL["emf"]],
                       rtol=1e-10, atol=1e-12)


def test_a_flights_ledger_is_the_simulators_work_and_stays_under_its_own_peaks_bound():
    first = _simulator()
    fly(first, strategy_2(chi_deg=25.0), WorkLedger(first, (90.0,)), max_days=0.3)
    run = np.array(first.run_record)
    peak = np.degrees(np.maximum(run[:, L.R_MAX_THETA], run[:, L.R_MAX_PHI])).max()
    assert 5.0 < peak < 60.0
    # The same flight again (deterministic), its ledger bounded just above its own peak.
    sim = _simulator()
    ledger = WorkLedger(sim, (1.0, peak + 0.5, 90.0))
    fly(sim, strategy_2(chi_deg=25.0), ledger, max_days=0.3)
    assert np.array_equal(np.array(sim.run_record), run, equal_nan=True)
    # Sampled at the end of each 60 s period, against the simulator's integral.
    assert np.allclose(ledger.relative, -run[:, L.R_WORK], rtol=0.02)
    assert np.allclose(ledger.seconds, 0.3 * 86400)
    assert np.all(ledger.flown > 0)
    assert np.all(ledger.rigid <= ledger.bound[:, 0] * (1 + 1e-9))
    assert np.all(np.diff(ledger.bound, axis=1) >= 0)
    assert np.all(ledger.flown <= ledger.bound[:, 1])
    with pytest.raises(ValueError, match="bounds_deg"):
        WorkLedger(sim, (0.0,))
    with pytest.raises(ValueError, match="max_days"):
        fly(sim, strategy_2(chi_deg=25.0), ledger, max_days=-1.0)


def test_the_script_writes_strict_json_for_a_held_out_design(tmp_path):
    import json
    import runpy
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "scripts" / "work_bound.py"
    main = runpy.run_path(str(script))["main"]
    out = tmp_path / "bound.json"
    assert main(["--designs", "07", "-k", "2", "--max-days", "0.05", "--bounds", "20", "90",
                 "--out", str(out)]) == 0
    report = json.loads(out.read_text())
    (design,) = report["designs"]
    assert design["name"] == "design 07" and design["policy"] == "strategy2:24"
    low, high = design["bound_over_flown_median"]["20"], design["bound_over_flown_median"]["90"]
    assert 0 < low <= high
    assert abs(design["sampling_check_median"] - 1) < 0.05
