"""How much Lorentz work a sustained libration allows: the periodic-libration estimate of
what a current law can reach on a system, in strategy 3's frozen-orbit dipole model.

The question it helps answer: where the switch binds, is "10 % sooner than strategy 2" out
of reach of any controller, or are the controllers flown short of what the physics allows?

On one frozen circular orbit (:mod:`baselines.optimal.model`), with the dipole's longitude
lambda_m held (the Earth turns 24 deg an orbit), find a libration
x(s) = (theta, phi, theta', phi') and a current fraction f(s) in [-1, 1] that

- obey the libration model under the current I = f I_max,
- are periodic over ``orbits`` orbits (so the libration is sustained, not spent),
- keep |theta|, |phi| <= ``angle_bound_deg`` at the segment ends,

and maximise the mean Lorentz work per radian, (I / I_max)(E_m / E_0) with the drag sign
positive: the deorbit term of the performance index f_F. The rigid tether's (theta = phi =
0, the full drag current) on the same orbit is its scale. Averaged over lambda_m, the ratio
of the two estimates how much Lorentz work a controller can do relative to the rigid
tether.

It is an estimate, not a bound: the solution is a local optimum (IPOPT from a few initial
guesses, the best kept), the orbit is frozen and circular, the field a dipole, drag and the
changes between orbits are left out, and librations that never repeat are not searched.
Flights can exceed it (held-out 07: strategy 2 at chi 25 does 1.96 times the rigid
tether's work a day, the estimate says 1.72). A periodic libration may also be unstable,
so that a controller has to spend part of the current holding it.

Transcription: multiple shooting, ``segments_per_orbit`` segments an orbit with the fraction
constant on each, RK4 with two substeps a segment.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from baselines.optimal.dipole import Dipole
from baselines.optimal.model import (
    N_CTX,
    _context,
    control_coefficient,
    field_model_terms,
    model_terms,
    model_terms_sc,
)
from baselines.optimal.ocp import SUCCESS_STATUSES
from edt_gym.constants import R_EARTH
from edt_gym.params import TetherSystem, check_range

TWO_PI = 2.0 * math.pi
DEFAULT_LONGITUDES_DEG = (0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0)
RK4_SUBSTEPS = 2


@dataclass
class PeriodicWork:
    """One orbit's most sustained Lorentz work.

    work and rigid_work: mean (I / I_max)(E_m / E_0) per radian (drag positive) of the
    periodic solution and of the rigid tether; states (N + 1, 4) at the segment ends, the
    first equal to the last; fractions (N,) the current over I_max on each segment; guess
    the initial guess IPOPT started the kept solution from; status IPOPT's.
    """

    work: float
    rigid_work: float
    states: np.ndarray = field(repr=False)
    fractions: np.ndarray = field(repr=False)
    guess: str
    status: str

    @property
    def success(self) -> bool:
        return self.status in SUCCESS_STATUSES

    @property
    def ratio(self) -> float:
        return self.work / self.rigid_work


def _guesses(n, orbits):
    """Initial librations: a pitch tilt either way, a roll swinging twice an orbit (its
    small-amplitude frequency) in two phases, and none."""
    s = np.linspace(0.0, TWO_PI * orbits, n + 1)
    z = np.zeros_like(s)
    tilt = math.radians(30.0)
    roll = math.radians(25.0)
    return {
        "pitch +30": (z + tilt, z, z, z),
        "pitch -30": (z - tilt, z, z, z),
        "roll sin 2s": (z, roll * np.sin(2 * s), z, 2 * roll * np.cos(2 * s)),
        "roll cos 2s": (z, roll * np.cos(2 * s), z, -2 * roll * np.sin(2 * s)),
        "none": (z, z, z, z),
    }


def orbit_context(system: TetherSystem, dipole: Dipole, inclination_deg: float,
                  altitude: float, longitude_deg: float) -> np.ndarray:
    """The frozen orbit of :func:`baselines.optimal.model.horizon_context` with lambda_m
    held at ``longitude_deg`` (its rate zero) and the clock starting at the ascending node."""
    ctx = _context(R_EARTH + altitude, math.radians(inclination_deg), 0.0, 0.0, 0.0, 0.0,
                   dipole, 1.0)
    ctx[2] = math.radians(longitude_deg)
    ctx[3] = 0.0
    return ctx


N_MODEL = 4
"""The model constants of :func:`parametric_work_step`: sin(beta_m), cos(beta_m), C_u [1/A],
I_max [A]."""


def model_constants(tilt: float, c_u: float, max_current: float) -> np.ndarray:
    """The model vector of :func:`parametric_work_step` for a tilt [rad], C_u [1/A] and
    I_max [A]."""
    return np.array([math.sin(tilt), math.cos(tilt), c_u, max_current])


FIELDS = ("dipole", "table")
"""The plan model's field: the dipole of eq. (20), or tabulated at the RK4 nodes
(:mod:`baselines.optimal.field_table`, round 52)."""
FIELD_NODES = 2 * RK4_SUBSTEPS + 1
"""A tabulated field's nodes in one segment: each RK4 substep's start, middle and end."""


def parametric_work_step(h: float, field: str = "dipole"):
    """A CasADi Function (x, f, s, ctx, model) -> (x after h, the Lorentz work over it):
    RK4 with RK4_SUBSTEPS substeps of the libration model under the current f I_max, held
    over the segment, and the work (I / I_max)(E_m / E_0) (drag positive) integrated
    alongside, on the frozen orbit ctx (:func:`orbit_context`, or a horizon's context),
    with the model constants as an input (:func:`model_constants`), so that one compiled
    function serves every system and dipole.

    field "table": the Function takes a sixth input, Bhat = B a^3 / mu_m at the segment's
    FIELD_NODES nodes h / (2 RK4_SUBSTEPS) apart (3 FIELD_NODES values, node-major), in
    place of the dipole (whose tilt in ``model`` is then unused)."""
    import casadi as ca

    if field not in FIELDS:
        raise ValueError(f"field = {field!r}; valid: {', '.join(FIELDS)}")
    context, model = ca.SX.sym("c", N_CTX), ca.SX.sym("m", N_MODEL)
    sin_b, cos_b, c_u, max_current = (model[k] for k in range(N_MODEL))
    table = ca.SX.sym("b", 3 * FIELD_NODES) if field == "table" else None

    def rhs(x, frac, s, node):
        if table is None:
            d, f_f = model_terms_sc(x, frac * max_current, s, context, sin_b, cos_b, c_u,
                                    max_current, m=ca)
        else:
            bhat = (table[3 * node], table[3 * node + 1], table[3 * node + 2])
            d, f_f = field_model_terms(x, frac * max_current, s, context, bhat, c_u,
                                       max_current, m=ca)
        # f_F at w_E = 1 less its libration part is (I / I_max)(-E_m / E_0), negative
        # while the current drags; the work is its opposite.
        return ca.vertcat(*d), -(f_f - x[0] ** 2 - x[1] ** 2)

    xs, fs, ss = ca.SX.sym("x", 4), ca.SX.sym("f"), ca.SX.sym("s")
    x, w, hh = xs, 0.0, h / RK4_SUBSTEPS
    for q in range(RK4_SUBSTEPS):
        s0 = ss + q * hh
        k1, w1 = rhs(x, fs, s0, 2 * q)
        k2, w2 = rhs(x + hh / 2 * k1, fs, s0 + hh / 2, 2 * q + 1)
        k3, w3 = rhs(x + hh / 2 * k2, fs, s0 + hh / 2, 2 * q + 1)
        k4, w4 = rhs(x + hh * k3, fs, s0 + hh, 2 * q + 2)
        x = x + hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        w = w + hh / 6 * (w1 + 2 * w2 + 2 * w3 + w4)
    inputs = [xs, fs, ss, context, model] + ([table] if table is not None else [])
    return ca.Function("work_step", inputs, [x, w])


def work_step(h: float, tilt: float, c_u: float, max_current: float):
    """:func:`parametric_work_step` with the model constants bound: a CasADi Function
    (x, f, s, ctx) -> (x after h, the work over it). tilt [rad], c_u [1/A], max_current [A]."""
    import casadi as ca

    step = parametric_work_step(h)
    xs, fs, ss, context = ca.SX.sym("x", 4), ca.SX.sym("f"), ca.SX.sym("s"), \
        ca.SX.sym("c", N_CTX)
    x, w = step(xs, fs, ss, context, ca.DM(model_constants(tilt, c_u, max_current)))
    return ca.Function("work_step", [xs, fs, ss, context], [x, w])


def periodic_work(system: TetherSystem, dipole: Dipole, inclination_deg: float,
                  altitude: float, longitude_deg: float, *, angle_bound_deg: float = 45.0,
                  orbits: int = 1, segments_per_orbit: int = 96,
                  max_iter: int = 3000) -> PeriodicWork:
    """The periodic libration of most Lorentz work on one frozen orbit (module docstring).

    inclination_deg in [0, 180]; altitude [m] in (0, 5000 km]; angle_bound_deg in (0, 80]
    (the roll equation is singular at 90 deg); orbits >= 1; segments_per_orbit >= 8.
    """
    import casadi as ca

    check_range("inclination_deg", inclination_deg, 0.0, 180.0)
    check_range("altitude", altitude, 0.0, 5.0e6, low_open=True)
    check_range("angle_bound_deg", angle_bound_deg, 0.0, 80.0, low_open=True)
    if int(orbits) != orbits or orbits < 1:
        raise ValueError(f"orbits = {orbits!r}; valid: an integer >= 1")
    if int(segments_per_orbit) != segments_per_orbit or segments_per_orbit < 8:
        raise ValueError(f"segments_per_orbit = {segments_per_orbit!r}; valid: an integer >= 8")
    orbits, segments_per_orbit = int(orbits), int(segments_per_orbit)

    ctx = orbit_context(system, dipole, inclination_deg, altitude, longitude_deg)
    tilt = math.radians(dipole.tilt_deg)
    c_u = control_coefficient(system, dipole.moment)
    i_max = system.max_current

    n = orbits * segments_per_orbit
    h = TWO_PI * orbits / n
    step = work_step(h, tilt, c_u, i_max)

    opti = ca.Opti()
    states = opti.variable(4, n + 1)
    fractions = opti.variable(1, n)
    total = 0.0
    for j in range(n):
        x_end, w_j = step(states[:, j], fractions[j], j * h, ctx)
        opti.subject_to(states[:, j + 1] == x_end)
        total = total + w_j
    opti.subject_to(states[:, 0] == states[:, n])
    bound = math.radians(angle_bound_deg)
    opti.subject_to(opti.bounded(-bound, states[0, :], bound))
    opti.subject_to(opti.bounded(-bound, states[1, :], bound))
    opti.subject_to(opti.bounded(-1.0, fractions, 1.0))
    opti.minimize(-total / (TWO_PI * orbits))
    opti.solver("ipopt", {"print_time": False},
                {"print_level": 0, "sb": "yes", "max_iter": int(max_iter), "tol": 1e-7})

    best = None
    for name, guess in _guesses(n, orbits).items():
        clipped = [np.clip(g, -0.9 * bound, 0.9 * bound) if k < 2 else g
                   for k, g in enumerate(guess)]
        opti.set_initial(states, np.vstack(clipped))
        opti.set_initial(fractions, 0.5)
        try:
            sol = opti.solve()
        except RuntimeError:  # this guess failed; the others may not
            continue
        work = -float(sol.value(opti.f))
        if best is None or work > best[0]:
            best = (work, np.asarray(sol.value(states)).T,
                    np.atleast_1d(np.asarray(sol.value(fractions))).ravel(), name,
                    sol.stats()["return_status"])
    if best is None:
        raise RuntimeError(f"periodic_work: IPOPT failed from every initial guess "
                           f"(inclination {inclination_deg} deg, lambda_m {longitude_deg} deg)")
    return PeriodicWork(best[0], rigid_work(system, dipole, ctx, orbits), *best[1:])


def rigid_work(system: TetherSystem, dipole: Dipole, ctx: np.ndarray, orbits: int = 1,
               samples_per_orbit: int = 2000) -> float:
    """Mean |E_m / E_0| of the tether held along the local vertical with the full drag
    current, over ``orbits`` orbits of the frozen orbit ``ctx`` (midpoint rule)."""
    tilt = math.radians(dipole.tilt_deg)
    c_u = control_coefficient(system, dipole.moment)
    i_max = system.max_current
    n = samples_per_orbit * orbits
    s = TWO_PI * orbits * (np.arange(n) + 0.5) / n
    zero = np.zeros(n)
    _, f_f = model_terms((zero, zero, zero, zero), i_max, s, ctx, tilt, c_u, i_max)
    return float(np.mean(np.abs(f_f)))


@dataclass
class WorkEstimate:
    """periodic_work over lambda_m: ``ratio`` = the mean of the periodic solutions' work
    over the mean of the rigid tether's (both averaged over the longitudes, as a day of the
    Earth's rotation averages them)."""

    longitudes_deg: tuple
    orbits: list[PeriodicWork]

    @property
    def ratio(self) -> float:
        return sum(o.work for o in self.orbits) / sum(o.rigid_work for o in self.orbits)


def work_estimate(system: TetherSystem, dipole: Dipole, inclination_deg: float, altitude: float,
                  *, longitudes_deg=DEFAULT_LONGITUDES_DEG, **kwargs) -> WorkEstimate:
    """:func:`periodic_work` at each dipole longitude; kwargs as periodic_work's."""
    lons = tuple(float(x) for x in longitudes_deg)
    if not lons:
        raise ValueError("longitudes_deg is empty; valid: one longitude or more [deg]")
    return WorkEstimate(lons, [periodic_work(system, dipole, inclination_deg, altitude, lon,
                                             **kwargs) for lon in lons])
