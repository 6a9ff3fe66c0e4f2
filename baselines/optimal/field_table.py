"""The simulator's own field along a horizon's frozen orbit, tabulated for a plan (round 52).

The planner's model (:mod:`baselines.optimal.model`) holds the orbit frozen over a
horizon: circular at the semi-major axis a, inclination i and RAAN of its start, the
argument of latitude u = u0 + s and the time t = t0 + s / n, n = sqrt(mu / a^3). Its field
is the centred dipole of eq. (20), which along round 51's exploration flights is 5.7-7.5 deg
off the simulator's IGRF field a median (up to 32 deg) and 0.78-1.51 times its magnitude
(``results/campaigns/igrfplan_r52/field_error.py``). Here the simulator's field model itself
(:meth:`edt_gym.simulator.Simulator.field_eci_at`: its epoch, secular variation and the
Earth's rotation) is evaluated at the frozen orbit's positions, in the frozen orbit's frame
(x radial, y along track, z normal), and scaled as the model scales the dipole's:
Bhat = B a^3 / mu_m.

A plan's RK4 (:func:`baselines.optimal.periodic.parametric_work_step` with
``field="table"``) evaluates the field at NODES_PER_SEGMENT (its FIELD_NODES) points of
each segment, h / (2 RK4_SUBSTEPS) apart; :func:`segment_table` arranges the field at those
nodes one segment a row.
"""

from __future__ import annotations

import math

import numpy as np

from baselines.optimal.periodic import FIELD_NODES as NODES_PER_SEGMENT
from edt_gym.constants import MU_EARTH

TABLE_WIDTH = 3 * NODES_PER_SEGMENT
"""One segment's row of :func:`segment_table`: Bhat's three components at each node."""


def frozen_orbit_frames(a: float, inclination: float, raan: float, u):
    """ECI positions (K, 3) [m] of the circular orbit of radius a [m] at the arguments of
    latitude u (K,) [rad], and its radial, along-track and normal unit vectors (K, 3)."""
    u = np.asarray(u, dtype=float)
    cu, su = np.cos(u), np.sin(u)
    ci, si = math.cos(inclination), math.sin(inclination)
    co, so = math.cos(raan), math.sin(raan)
    radial = np.stack((cu * co - su * ci * so, cu * so + su * ci * co, su * si), axis=-1)
    along = np.stack((-su * co - cu * ci * so, -su * so + cu * ci * co, cu * si), axis=-1)
    normal = np.broadcast_to(np.array([si * so, -si * co, ci]), radial.shape)
    return a * radial, radial, along, normal


def horizon_field_hat(sim, i: int, moment: float, s) -> np.ndarray:
    """(K, 3) Bhat = B a^3 / mu_m in the frozen orbit's frame at s (K,) [rad] along the
    horizon that starts at system i's current state (a, i, RAAN, u0, t0 its own), with
    ``moment`` mu_m [T m^3] the plan's dipole moment (the scale of its C_u)."""
    a = float(sim.semi_major_axis[i])
    inc, raan = float(sim.inclination[i]), float(sim.raan[i])
    u0, t0 = float(sim.argument_of_latitude[i]), float(sim.time[i])
    s = np.asarray(s, dtype=float)
    positions, radial, along, normal = frozen_orbit_frames(a, inc, raan, u0 + s)
    b = sim.field_eci_at(i, t0 + s * math.sqrt(a**3 / MU_EARTH), positions)
    return (a**3 / moment) * orbital_components(b, radial, along, normal)


def orbital_components(vectors, radial, along, normal) -> np.ndarray:
    """(K, 3) ECI vectors (K, 3) in the frames of :func:`frozen_orbit_frames`."""
    return np.stack((np.sum(vectors * radial, axis=-1), np.sum(vectors * along, axis=-1),
                     np.sum(vectors * normal, axis=-1)), axis=-1)


def node_clock(segments: int, h: float) -> np.ndarray:
    """s [rad] of every node of ``segments`` segments of length h, shared ends once:
    segments (NODES_PER_SEGMENT - 1) + 1 points h / (2 RK4_SUBSTEPS) apart from 0."""
    per = NODES_PER_SEGMENT - 1
    return np.arange(segments * per + 1) * (h / per)


def segment_table(nodes: np.ndarray) -> np.ndarray:
    """(segments, TABLE_WIDTH): the field at the nodes of :func:`node_clock` (its rows
    (segments (NODES_PER_SEGMENT - 1) + 1, 3)), each segment's NODES_PER_SEGMENT nodes in
    order, node-major (x, y, z of the first node, then of the second, ...)."""
    nodes = np.asarray(nodes, dtype=float)
    per = NODES_PER_SEGMENT - 1
    segments, rest = divmod(nodes.shape[0] - 1, per)
    if rest or segments < 1 or nodes.shape[1:] != (3,):
        raise ValueError(f"nodes has shape {nodes.shape}; valid: (k {per} + 1, 3), k >= 1")
    index = np.arange(segments)[:, None] * per + np.arange(NODES_PER_SEGMENT)[None, :]
    return nodes[index].reshape(segments, TABLE_WIDTH)


__all__ = ["NODES_PER_SEGMENT", "TABLE_WIDTH", "frozen_orbit_frames", "horizon_field_hat",
           "node_clock", "orbital_components", "segment_table"]
