"""The plan model's tabulated field (baselines.optimal.field_table, round 52) and the
simulator's field at given positions (Simulator.field_eci_at).

- field_eci_at at a circular start's own position and time, in the frozen orbit's frame, is
  the field the propagation reads out (Simulator.field_orbital), to 1e-9 relative: the
  same synthesis, at the epoch and half a day later. So is horizon_field_hat at s = 0; a
  quarter orbit on, it is the field the simulator reaches
  there with no current to 1e-4 relative (1.1e-5 measured: the frozen orbit leaves out J2
  and drag, which move the real one by some 50 m in radius over a quarter orbit).
- A plan on a table filled with eq. (20)'s dipole at the nodes is the dipole plan: the
  same transcription, to IPOPT's tolerance (work to 1e-7, states to 1e-6).
- The planner on the IGRF table flies a batch and says so in its summary; bad fields,
  tables and specs are refused by name.
"""

import math
import pickle

import numpy as np
import pytest
from test_periodic import ALTITUDE, UNTILTED, system_with_authority

from baselines.optimal.dipole import Dipole
from baselines.optimal.field_table import (
    NODES_PER_SEGMENT,
    TABLE_WIDTH,
    frozen_orbit_frames,
    horizon_field_hat,
    node_clock,
    orbital_components,
    segment_table,
)
from baselines.optimal.model import context_dipole_hat, control_coefficient
from baselines.optimal.periodic import model_constants, orbit_context
from baselines.optimal.planner import PeriodicPlanner, PlanNLP
from edt_gym.params import InitialLibration, InitialOrbit, TetherSystem
from edt_gym.simulator import Simulator

SEGMENTS = 32


def circular_simulator(n=1):
    orbits = [InitialOrbit(altitude=700e3, inclination_deg=97.0 - 30.0 * k, raan_deg=40.0 * k,
                           true_anomaly_deg=25.0) for k in range(n)]
    return Simulator(system=[TetherSystem()] * n, orbit=orbits,
                     libration=[InitialLibration(pitch_deg=5.0, roll_deg=3.0)] * n)


@pytest.mark.parametrize("time", [0.0, 5.0e4])
def test_field_at_the_systems_own_position_is_the_readouts(time):
    # Circular starts: the frozen orbit's position and frame at s = 0 are the real ones. A
    # start at a later time checks the Earth's rotation and the secular variation too.
    sim = circular_simulator(2)
    sim.reset(time=time)
    for i in range(2):
        a, inc, raan = (float(v[i]) for v in (sim.semi_major_axis, sim.inclination,
                                                 sim.raan))
        positions, radial, along, normal = frozen_orbit_frames(
            a, inc, raan, [float(sim.argument_of_latitude[i])])
        b = sim.field_eci_at(i, [float(sim.time[i])], positions)
        np.testing.assert_allclose(orbital_components(b, radial, along, normal)[0],
                                   sim.field_orbital[i], rtol=0,
                                   atol=1e-9 * np.linalg.norm(b))


def test_the_frozen_orbits_field_follows_the_simulated_orbit():
    sim = circular_simulator()
    moment = Dipole.from_environment(sim.environments[0]).moment
    a = float(sim.semi_major_axis[0])
    scale = a**3 / moment
    quarter = 0.5 * math.pi
    # The start is circular (e = 0, r = a): at s = 0 the frozen orbit is the real one.
    first = horizon_field_hat(sim, 0, moment, [0.0, quarter])
    np.testing.assert_allclose(first[0], scale * sim.field_orbital[0], rtol=1e-9,
                               atol=1e-9 * np.linalg.norm(first[0]))
    u0 = float(sim.argument_of_latitude[0])
    while (float(sim.argument_of_latitude[0]) - u0) % (2 * math.pi) < quarter - 1e-3:
        sim.step(np.zeros(1))
    # The simulator stops on a control period: compare at the u it reached.
    s = (float(sim.argument_of_latitude[0]) - u0) % (2 * math.pi)
    sim_copy = circular_simulator()
    ahead = horizon_field_hat(sim_copy, 0, moment, [s])[0]
    reached = scale * sim.field_orbital[0]
    assert np.linalg.norm(ahead - reached) <= 1e-4 * np.linalg.norm(reached)


def test_segment_table_orders_each_segments_nodes():
    clock = node_clock(3, 0.4)
    per = NODES_PER_SEGMENT - 1
    assert clock.shape == (3 * per + 1,)
    np.testing.assert_allclose(np.diff(clock), 0.4 / per)
    nodes = np.column_stack((clock, 10 + clock, 20 + clock))
    table = segment_table(nodes)
    assert table.shape == (3, TABLE_WIDTH)
    # Segment 1 starts where segment 0 ends, its nodes node-major.
    np.testing.assert_allclose(table[1, :3], nodes[per])
    np.testing.assert_allclose(table[0, -3:], nodes[per])
    np.testing.assert_allclose(table[2, 3::3], clock[2 * per + 1:])
    for bad in (nodes[:-1], nodes[:, :2], nodes[:1]):
        with pytest.raises(ValueError, match="nodes"):
            segment_table(bad)


def dipole_table(ctx, tilt, segments, h):
    """Eq. (20)'s dipole at every node of the frozen orbit ctx, as a table."""
    s = node_clock(segments, h)
    nodes = np.column_stack(context_dipole_hat(ctx, s, math.sin(tilt), math.cos(tilt)))
    return segment_table(nodes)


@pytest.mark.parametrize("terminal", ["repeat", "energy"])
def test_a_plan_on_the_dipoles_table_is_the_dipole_plan(terminal):
    system = system_with_authority(2.0)
    tilt = math.radians(11.0)
    dipole = Dipole(11.0, 0.0, UNTILTED.moment)
    ctx = orbit_context(system, dipole, 60.0, ALTITUDE, 30.0)
    ctx[3] = 0.06  # the dipole turns under the orbit, as in a horizon's context
    model = model_constants(tilt, control_coefficient(system, dipole.moment),
                            system.max_current)
    x0 = np.array([0.3, 0.1, 0.05, -0.1])
    bound = math.radians(35.0)
    cap = 0.2 if terminal == "energy" else None
    plain = PlanNLP(SEGMENTS, time_limit=20.0, terminal=terminal)
    tabled = PlanNLP(SEGMENTS, time_limit=20.0, terminal=terminal, field="table")
    table = dipole_table(ctx, tilt, tabled.n, tabled.h)
    p1 = plain.solve(x0, ctx, model, bound, bound, energy_cap=cap)
    p2 = tabled.solve(x0, ctx, model, bound, bound, energy_cap=cap, field_table=table)
    assert p1.success and p2.success, (p1.status, p2.status)
    assert p2.work == pytest.approx(p1.work, abs=1e-7)
    np.testing.assert_allclose(p2.states, p1.states, atol=1e-6)
    with pytest.raises(ValueError, match="field_table"):
        tabled.solve(x0, ctx, model, bound, bound, energy_cap=cap)
    with pytest.raises(ValueError, match="field_table"):
        tabled.solve(x0, ctx, model, bound, bound, energy_cap=cap, field_table=table[1:])
    bad = table.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="field_table"):
        tabled.solve(x0, ctx, model, bound, bound, energy_cap=cap, field_table=bad)


def test_the_igrf_planner_flies_and_says_so():
    sim = Simulator(system=[TetherSystem(main_mass=1000.0, sub_mass=0.5, max_current=0.2)] * 2,
                    orbit=[InitialOrbit(inclination_deg=80.0 + 10 * k) for k in range(2)],
                    libration=[InitialLibration(pitch_deg=10.0 * k, roll_deg=5.0)
                               for k in range(2)])
    planner = PeriodicPlanner(35.0, energy_target_deg=30.0, field="igrf")
    res = sim.run_deorbit(planner, max_days=0.1, progress=False)
    summary = planner.summary()
    assert summary["field"] == "igrf" and summary["n_solves"] >= 16
    assert summary["n_failures"] <= summary["n_solves"] // 4
    assert "igrf field" in planner.name
    for j in range(2):
        assert np.isfinite(res.summary(j)["lorentz_work"]) and not res.summary(j)["tumbled"]
    assert pickle.loads(pickle.dumps(planner)).field == "igrf"


def test_bad_fields_and_fixed_fields_are_refused_by_name():
    from campaigns.policies import build, describe

    with pytest.raises(ValueError, match="field"):
        PeriodicPlanner(field="table")
    with pytest.raises(ValueError, match="field"):
        PlanNLP(SEGMENTS, field="igrf")
    with pytest.raises(ValueError, match="planner field"):
        describe("planner:35:30:2:quadrupole")
    assert describe("planner:35:30:2:igrf").family == "planner (end energy, igrf field)"
    assert describe("planner:35:30:3:igrf").family == \
        "planner (end energy, 3 orbits, igrf field)"
    assert describe("planner:35:30:2:dipole").family == "planner (end energy)"
    capped = build("cap:41.6:planner:35:30:2:igrf")
    assert (capped.agent.field, capped.energy_cap_deg) == ("igrf", 41.6)
    fixed = Simulator(fixed_field_orbital=(0.0, 0.0, 3e-5))
    with pytest.raises(ValueError, match="fixed_field_orbital"):
        fixed.field_eci_at(0, [0.0], [[7e6, 0.0, 0.0]])
    sim = circular_simulator()
    with pytest.raises(ValueError, match="index"):
        sim.field_eci_at(1, [0.0], [[7e6, 0.0, 0.0]])
    with pytest.raises(ValueError, match="positions"):
        sim.field_eci_at(0, [0.0, 1.0], [[7e6, 0.0, 0.0]])
    with pytest.raises(ValueError, match="finite"):
        sim.field_eci_at(0, [np.nan], [[7e6, 0.0, 0.0]])
