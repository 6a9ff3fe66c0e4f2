"""Bad input: every invalid parameter raises ValueError naming it (and its valid range)."""

import math

import numpy as np
import pytest

from baselines.direct import strategy_2
from edt_gym import Environment, InitialLibration, InitialOrbit, Settings, Simulator, TetherSystem

INVALID = [
    (TetherSystem, {"main_mass": 0.0}, "main_mass"),
    (TetherSystem, {"sub_mass": -1.0}, "sub_mass"),
    (TetherSystem, {"tether_length": math.nan}, "tether_length"),
    (TetherSystem, {"tether_linear_density": -1e-3}, "tether_linear_density"),
    (TetherSystem, {"tether_diameter": 0.0}, "tether_diameter"),
    (TetherSystem, {"main_area": -1.0}, "main_area"),
    (TetherSystem, {"sub_area": math.inf}, "sub_area"),
    (TetherSystem, {"drag_coefficient": -2.2}, "drag_coefficient"),
    (TetherSystem, {"main_mass": "heavy"}, "main_mass"),
    (InitialOrbit, {"altitude": -5.0}, "altitude"),
    (InitialOrbit, {"semi_major_axis": 6.0e6}, "semi_major_axis"),
    (InitialOrbit, {"altitude": None, "semi_major_axis": None}, "altitude or semi_major_axis"),
    (InitialOrbit, {"eccentricity": 1.0}, "eccentricity"),
    (InitialOrbit, {"eccentricity": -0.1}, "eccentricity"),
    (InitialOrbit, {"inclination_deg": 181.0}, "inclination_deg"),
    (InitialOrbit, {"inclination_deg": -1.0}, "inclination_deg"),
    (InitialOrbit, {"raan_deg": math.nan}, "raan_deg"),
    (InitialOrbit, {"arg_perigee_deg": math.inf}, "arg_perigee_deg"),
    (InitialOrbit, {"true_anomaly_deg": math.nan}, "true_anomaly_deg"),
    (InitialLibration, {"pitch_deg": 90.0}, "pitch_deg"),
    (InitialLibration, {"roll_deg": -85.0}, "roll_deg"),
    (InitialLibration, {"pitch_rate": 1.0}, "pitch_rate"),
    (InitialLibration, {"roll_rate": math.nan}, "roll_rate"),
    (Environment, {"field_model": "igrf12"}, "field_model"),
    (Environment, {"atmosphere": "jacchia"}, "atmosphere"),
    (Environment, {"epoch": "yesterday"}, "epoch"),
    (Environment, {"f107": 0.0}, "f107"),
    (Environment, {"f107a": 1000.0}, "f107a"),
    (Environment, {"ap": -1.0}, "ap"),
    (Environment, {"j2": "yes"}, "j2"),
    (Environment, {"greenwich_angle_deg": math.nan}, "greenwich_angle_deg"),
    (Environment, {"dipole_tilt_deg": 200.0}, "dipole_tilt_deg"),
    (Environment, {"dipole_moment": 0.0}, "dipole_moment"),
    (Environment, {"dipole_pole_longitude_deg": math.inf}, "dipole_pole_longitude_deg"),
    (Settings, {"step": 0.0}, "step"),
    (Settings, {"control_period": 65.0}, "control_period"),
    (Settings, {"control_period": -60.0}, "control_period"),
    (Settings, {"goal_altitude": -1.0}, "goal_altitude"),
    (Settings, {"tumble_angle_deg": 90.0}, "tumble_angle_deg"),
    # Found by trying the public API with bad values (issue 8, section 5):
    (Environment, {"epoch": 2024}, "epoch"),  # numpy would read microseconds after 1970
    (Environment, {"epoch": 2024.5}, "epoch"),
    (InitialOrbit, {"inclination_deg": 180.0}, "inclination_deg"),  # singular elements
    (InitialOrbit, {"inclination_deg": True}, "inclination_deg"),  # not 1 deg
    (TetherSystem, {"main_mass": "600"}, "main_mass"),  # not coerced
    (TetherSystem, {"max_current": "0.1"}, "max_current"),
    (TetherSystem, {"max_current": math.inf}, "max_current"),
    (TetherSystem, {"tether_length": 1e-6}, "tether_length"),
    (TetherSystem, {"tether_length": 1e6}, "tether_length"),
    (Settings, {"step": 1e-6}, "step"),
    (Settings, {"rigid_tether": 1}, "rigid_tether"),
    (Settings, {"deorbit_weight": -0.1}, "deorbit_weight"),
]


@pytest.mark.parametrize("cls,kwargs,name", INVALID, ids=[f"{c.__name__}-{n}" for c, _, n in
                                                          INVALID])
def test_invalid_parameter_names_itself(cls, kwargs, name):
    with pytest.raises(ValueError, match=name):
        cls(**kwargs)


def test_range_is_stated():
    with pytest.raises(ValueError, match=r"inclination_deg = 200.0 is outside the valid range "
                                         r"\[0.0, 175.0\]"):
        InitialOrbit(inclination_deg=200.0)


def test_numbers_are_stored_as_floats_and_epochs_as_iso_strings():
    import datetime

    assert TetherSystem(main_mass=600).main_mass == 600.0
    assert isinstance(TetherSystem(main_mass=np.int64(600)).main_mass, float)
    assert Environment(epoch=datetime.datetime(2024, 3, 1, 12)).epoch == \
        "2024-03-01T12:00:00.000000"
    assert Environment(epoch=np.datetime64("2024-03-01")).epoch == "2024-03-01T00:00:00.000000"


def test_retrograde_orbit_runs():
    """Up to 175 deg the elements stay regular: a step is finite."""
    sim = Simulator(orbit=InitialOrbit(inclination_deg=175.0))
    sim.step(0.05)
    assert np.all(np.isfinite(sim.states)) and abs(math.degrees(sim.inclination[0]) - 175) < 0.1


def test_cross_parameter_checks():
    with pytest.raises(ValueError, match="perigee altitude"):
        Simulator(orbit=InitialOrbit(altitude=500e3, eccentricity=0.06))
    with pytest.raises(ValueError, match="epoch"):
        Simulator(environment=Environment(epoch="2026-01-01T00:00:00", field_model="igrf13"))
    with pytest.raises(ValueError, match="epoch"):
        Simulator(environment=Environment(epoch="1899-06-01T00:00:00", field_model="igrf14"))
    with pytest.raises(ValueError, match="goal_altitude"):
        Simulator(settings=Settings(goal_altitude=600e3))
    with pytest.raises(ValueError, match="field_model must be the same"):
        Simulator(environment=[Environment(), Environment(field_model="igrf14")])
    with pytest.raises(ValueError, match="differ in length"):
        Simulator(orbit=[InitialOrbit()] * 2, libration=[InitialLibration()] * 3)
    with pytest.raises(ValueError, match="n_systems"):
        Simulator(n_systems=0)
    # A tether whose end would reach below the atmosphere model's floor at perigee.
    with pytest.raises(ValueError, match="tether_length.*floor"):
        Simulator(system=TetherSystem(tether_length=90e3),
                  orbit=InitialOrbit(altitude=200e3))


def test_reset_systems_checks_everything_before_changing_anything():
    sim = Simulator(n_systems=3)
    sim.step(0.05)
    before = sim.snapshot()
    good = InitialOrbit(inclination_deg=50.0)
    bad = InitialOrbit(altitude=500e3, eccentricity=0.06)  # perigee below the floor
    with pytest.raises(ValueError, match="perigee"):
        sim.reset_systems([0, 1], orbits=[good, bad])
    np.testing.assert_array_equal(sim.states, before.states)
    np.testing.assert_array_equal(sim.time, before.run[:, 0])
    assert sim.orbits[0] == InitialOrbit()


def test_run_and_step_errors():
    sim = Simulator()
    with pytest.raises(ValueError, match="currents"):
        sim.step([0.1, 0.2])
    with pytest.raises(ValueError, match=r"currents\[0\]"):
        sim.step(math.nan)
    with pytest.raises(ValueError, match=r"currents\[0\] = 0.2.*max_current = 0.1"):
        sim.step(0.2)
    weak = Simulator(system=TetherSystem(max_current=0.05))
    with pytest.raises(ValueError, match="exceeds TetherSystem.max_current = 0.05"):
        weak.run_deorbit(strategy_2(18, current=0.1), max_days=1.0, progress=False)
    with pytest.raises(ValueError, match="max_days"):
        sim.run_deorbit(strategy_2(), max_days=-1.0)
    # IGRF-13 ends at 2025.0: 2024 is a leap year, so at most 366 days from the epoch.
    with pytest.raises(ValueError, match="max_days"):
        sim.run_deorbit(strategy_2(), max_days=367.0)
    with pytest.raises(ValueError, match="control_row"):
        sim.run_deorbit(object())
    late = Simulator(environment=Environment(epoch="2024-12-31T23:58:30"))
    late.step(0.0)
    with pytest.raises(ValueError, match="span"):
        late.step(0.0)


def test_nonfinite_state_is_reported():
    """A state pushed to the roll singularity goes non-finite and the error names the
    system and the time."""
    sim = Simulator(n_systems=2)
    states = sim.states.copy()
    states[1, 7] = math.pi / 2  # phi = 90 deg: tan(phi), 1/cos^2(phi) blow up
    sim.reset(states)
    with pytest.raises(FloatingPointError, match=r"system 1 went non-finite by t = 60.0 s"):
        sim.step(0.0)


def test_run_deorbit_refuses_a_finished_run_and_accepts_a_python_policy():
    sim = Simulator(orbit=InitialOrbit(inclination_deg=65.0))
    from baselines.direct import strategy_1

    res = sim.run_deorbit(strategy_1(18), max_days=2.0, progress=False)
    assert res.tumbled[0]
    with pytest.raises(ValueError, match="reset"):
        sim.run_deorbit(strategy_1(18), max_days=2.0, progress=False)
    # A Python policy through the same loop gives the compiled strategy's result.
    compiled = Simulator()
    rc = compiled.run_deorbit(strategy_2(18), max_days=0.5, progress=False)
    strategy = strategy_2(18)
    python = Simulator()

    def policy(s):
        sw = s.switch_terms
        lib = s.libration
        return np.array([strategy.current_from(*lib[0], s.emf[0], *sw[0])])

    rp = python.run_deorbit(policy, max_days=0.5, progress=False)
    np.testing.assert_allclose(python.states, compiled.states, rtol=1e-12)
    np.testing.assert_array_equal(rp.history[0]["current"], rc.history[0]["current"])
