"""The most Lorentz work any attitude within a libration bound can do: an upper bound.

At a state, the Lorentz force's power on the orbit is F_L . v = -I l e_t . (v x B)
(section 7 of MODEL.md with the inertial velocity, which is what changes the orbit's
energy), so with |I| <= I_max no current law and no libration can take energy out
faster than

    I_max l max |e_t(theta, phi) . w|,   w = v x B,   over |theta| <= a and |phi| <= a,

where a is the bound on both libration angles (the campaigns' peak libration is
max(|theta|, |phi|), so "a peak below a" is exactly this square). The rigid tether
(theta = phi = 0) gets I_max l |w_x|. The bound ignores the attitude dynamics: the
tether may point anywhere in the square at every instant. So it is loose, and it is a
bound: a controller whose libration stays within a cannot do more Lorentz work at the
same orbital states.

The maximum over the square is exact, not searched. A linear function on the sphere has
only two critical points, e_t = +-w/|w|; so the maximum of |e_t . w| over the square
is |w| when one of them lies inside, and otherwise it lies on an edge. On each edge the
maximum has a closed form (``_edge_theta``, ``_edge_phi``).
"""

from __future__ import annotations

import numpy as np


def _wrap(angle):
    """Angles to (-pi, pi]."""
    return np.pi - np.mod(np.pi - angle, 2.0 * np.pi)


def _distance_to_band(angle, bound):
    """Distance on the circle from an angle to [-bound, bound] (bound <= pi/2)."""
    return np.maximum(0.0, np.abs(_wrap(angle)) - bound)


def _edge_theta(w, theta, bound):
    """max over |phi| <= bound of |A cos(phi) + w_z sin(phi)| at a fixed theta,
    A = w_x cos(theta) + w_y sin(theta): R |cos(phi - psi)|, psi = atan(w_z / A), is
    largest at the phi of the band nearest psi."""
    a = w[:, 0] * np.cos(theta) + w[:, 1] * np.sin(theta)
    psi = np.arctan2(w[:, 2] * np.where(a < 0.0, -1.0, 1.0), np.abs(a))
    return np.hypot(a, w[:, 2]) * np.cos(np.maximum(0.0, np.abs(psi) - bound))


def _edge_phi(w, phi, bound):
    """max over |theta| <= bound of |C + D cos(theta - beta)| at a fixed phi,
    C = w_z sin(phi), D = cos(phi) |(w_x, w_y)|: the extremes of cos(theta - beta) over
    the band, at its points nearest beta and beta + pi."""
    c = w[:, 2] * np.sin(phi)
    d = np.cos(phi) * np.hypot(w[:, 0], w[:, 1])
    beta = np.arctan2(w[:, 1], w[:, 0])
    highest = np.cos(_distance_to_band(beta, bound))
    lowest = -np.cos(_distance_to_band(beta + np.pi, bound))
    return np.maximum(np.abs(c + d * highest), np.abs(c + d * lowest))


def max_emf_within(w, bound: float) -> np.ndarray:
    """(N,) max of |e_t . w| over |theta|, |phi| <= bound [rad], e_t of ``tether_vectors``
    ((cos phi cos theta, cos phi sin theta, sin phi) in the orbital frame), for w (N, 3)
    in the orbital frame. The bound is in (0, pi/2]; at pi/2 every direction is allowed
    and the maximum is |w|."""
    bound = float(bound)
    if not 0.0 < bound <= np.pi / 2 + 1e-12:
        raise ValueError(f"bound = {bound!r} rad must be in (0, pi/2]")
    w = np.atleast_2d(np.asarray(w, dtype=float))
    if w.ndim != 2 or w.shape[1] != 3:
        raise ValueError(f"w must have shape (N, 3), got {w.shape}")
    norm = np.linalg.norm(w, axis=1)
    best = np.zeros(len(w))
    for edge in (bound, -bound):
        best = np.maximum(best, _edge_theta(w, edge, bound))
        best = np.maximum(best, _edge_phi(w, edge, bound))
    # The interior critical points +-w/|w|, where their angles lie inside the square.
    with np.errstate(invalid="ignore", divide="ignore"):
        phi_w = np.arcsin(np.clip(w[:, 2] / norm, -1.0, 1.0))
    theta_w = np.arctan2(w[:, 1], w[:, 0])
    inside = (np.abs(phi_w) <= bound) & ((np.abs(_wrap(theta_w)) <= bound)
                                        | (np.abs(_wrap(theta_w + np.pi)) <= bound))
    return np.where(inside & (norm > 0), norm, best)


def orbital_velocities(states: np.ndarray, inclination: np.ndarray, arg_latitude: np.ndarray):
    """(v, v_rel), each (N, 3) in the orbital frame [m/s], of modified equinoctial states
    (N, >= 6): v = sqrt(mu/p) (f sin L - g cos L, 1 + f cos L + g sin L, 0), and
    v_rel = v - omega_E Z x r with Z = (sin i sin u, sin i cos u, cos i) in that frame."""
    from edt_gym.constants import MU_EARTH, OMEGA_EARTH

    p, f, g, L = states[:, 0], states[:, 1], states[:, 2], states[:, 5]
    scale = np.sqrt(MU_EARTH / p)
    w = 1.0 + f * np.cos(L) + g * np.sin(L)
    v = np.stack([scale * (f * np.sin(L) - g * np.cos(L)), scale * w, np.zeros(len(p))], 1)
    r = p / w
    spin = OMEGA_EARTH * r
    v_rel = v - np.stack([np.zeros(len(p)), spin * np.cos(inclination),
                          -spin * np.sin(inclination) * np.cos(arg_latitude)], 1)
    return v, v_rel


class WorkLedger:
    """Per system, the Lorentz work on the orbit [J] (with the inertial velocity) that a
    flight did, that the rigid tether at full current would have done at the same states,
    and that the bound allows for each libration bound; sampled at the end of every
    control period with the current held over it (``relative``, the same with v_rel,
    is the simulator's Lorentz work sampled so, a check on the sampling)."""

    def __init__(self, sim, bounds_deg=(20.0, 30.0, 45.0, 60.0, 90.0)):
        self.bounds_deg = tuple(float(b) for b in bounds_deg)
        for b in self.bounds_deg:
            if not 0.0 < b <= 90.0:
                raise ValueError(f"bounds_deg: {b!r} must be in (0, 90]")
        n = sim.n
        self.length = np.array([s.tether_length for s in sim.systems])
        self.flown = np.zeros(n)
        self.rigid = np.zeros(n)
        self.bound = np.zeros((n, len(self.bounds_deg)))
        self.relative = np.zeros(n)
        self.seconds = np.zeros(n)

    def record(self, sim, dt: float, was_running: np.ndarray):
        """Adds one control period of length dt [s] for the systems that ran through it."""
        from edt_gym.core import layout as L

        out = sim.readout()
        rows = np.flatnonzero(was_running)
        if rows.size == 0:
            return
        o = out[rows]
        v, _ = orbital_velocities(sim.states[rows], o[:, L.O_INC], o[:, L.O_ARGLAT])
        w = np.cross(v, o[:, L.O_BX:L.O_BZ + 1])
        theta, phi = o[:, L.O_THETA], o[:, L.O_PHI]
        e_t = np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta),
                        np.sin(phi)], 1)
        scale = o[:, L.O_MAX_CURRENT] * self.length[rows] * dt
        # The energy the current takes out of the orbit: -F_L . v dt = I l e_t . w dt.
        flown = o[:, L.O_CURRENT] * self.length[rows] * np.sum(e_t * w, 1) * dt
        self.flown[rows] += flown
        self.relative[rows] -= o[:, L.O_LORENTZ_POWER] * dt
        self.rigid[rows] += scale * np.abs(w[:, 0])
        for j, b in enumerate(self.bounds_deg):
            self.bound[rows, j] += scale * max_emf_within(w, np.radians(b))
        self.seconds[rows] += dt


def fly(sim, control, ledger: WorkLedger, max_days: float, progress=None):
    """Fly a control on the simulator period by period until every system stops (goal
    by both definitions, tumble, or max_days), recording each period in the ledger.
    control: an object with ``control_row()`` (the compiled direct laws) or a Python
    policy ``policy(sim) -> currents``."""
    from edt_gym.constants import SECONDS_PER_DAY

    if not np.isfinite(max_days) or max_days <= 0:
        raise ValueError(f"max_days = {max_days!r} must be finite and > 0")
    period = sim.settings.control_period
    t_end = sim.time + max_days * SECONDS_PER_DAY
    sim.check_field_span(t_end, "max_days")
    compiled = hasattr(control, "control_row")
    sim.set_control(np.array([control.control_row()] * sim.n) if compiled else None)
    sim.set_end_time(t_end)
    periods = 0
    try:
        while np.any(sim.running):
            was_running = sim.running.copy()
            if compiled:
                sim.advance(1)
            else:
                sim.advance(1, currents=np.asarray(control(sim), dtype=float))
            ledger.record(sim, period, was_running)
            periods += 1
            if progress is not None and periods % 1440 == 0:
                progress(periods * period / SECONDS_PER_DAY, int(sim.running.sum()))
    finally:
        sim.set_control(None)
        sim.set_end_time(np.inf)
