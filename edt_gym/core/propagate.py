"""Fixed-step propagation of a batch of systems over control periods.

Scheme (the approximations that buy speed, all covered by the accuracy tests):
- classical RK4 with step h (default 10 s);
- the environment is sampled per segment of at most SEGMENT_SECONDS (one control period
  by default): the geomagnetic field is synthesised at four equally spaced instants of
  the segment, at the positions predicted by the f and g series plus J2 from the
  segment's start (exact at the start, well under a metre off at its end), and
  interpolated by a cubic in time at the RK4 stages; the field, seen as a function of
  time along the orbit, is then exact to about 1e-7 relative, while the synthesis costs
  4 instead of 24 evaluations per period;
- the density is evaluated once per segment, at its predicted midpoint, and held
  (midpoint rule, second order);
- field coefficients (secular variation) are interpolated once per control period;
- the current is decided at the start of each period from the state there and held.

The direct strategies of MODEL.md section 8 run inside the loop, so a full deorbit
never leaves compiled code; the same ``direct_current`` serves the Python policies.

The loop also integrates the paper's performance index over the nu clock (the trapezoid
rule over each control period, ``edt_gym.performance``): a period is opened at its start
with the integrands there and closed at the next period's start (the same state, so the
same numbers) or, for the last one, by ``closed_integrals`` when something reads it.

The kernels take their arrays bundled: ``Batch`` (states, params, ctrl, run) and
``FieldModel`` (the coefficient table), both plain named tuples of arrays.
"""

import math
from typing import NamedTuple

import numba as nb
import numpy as np

from edt_gym.constants import DIPOLE_MOMENT_PAPER, MU_EARTH
from edt_gym.core.dynamics import (
    density_eci,
    field_eci,
    j2_acceleration_eci,
    kinematics,
    lorentz_power,
    motional_emf,
    predicted_position,
    rhs,
    switch_terms,
)
from edt_gym.core.elements import mee_to_rv
from edt_gym.core.igrf import igrf_coefficients_at
from edt_gym.core.layout import (
    C_CHI,
    C_CURRENT,
    C_KIND,
    C_SWITCH_TEST,
    H_A_MEAN,
    H_A_OSC,
    H_CURRENT,
    H_EMF,
    H_PHI,
    H_THETA,
    H_TIME,
    KIND_CONSTANT,
    KIND_CONSTANT_SWITCHED,
    KIND_GIVEN,
    KIND_SIGNED,
    N_STATE,
    P_DEORBIT_WEIGHT,
    P_EPOCH_YEAR,
    P_FIELD_FIXED,
    P_GOAL_A,
    P_HINGE_LIMIT,
    P_LENGTH,
    P_MAX_CURRENT,
    P_TUMBLE_ANGLE,
    P_YEARS_PER_SECOND,
    R_A_MEAN,
    R_CURRENT,
    R_GOAL_J_DEORBIT,
    R_GOAL_J_HINGE,
    R_GOAL_J_LIBRATION,
    R_GOAL_OPEN,
    R_J_DEORBIT,
    R_J_HINGE,
    R_J_LIBRATION,
    R_MAX_PHI,
    R_MAX_THETA,
    R_NU,
    R_ON_TIME,
    R_OPEN_DEORBIT,
    R_OPEN_HINGE,
    R_OPEN_LIBRATION,
    R_OPEN_OMEGA,
    R_OPEN_T,
    R_REV_INDEX,
    R_REV_START,
    R_REV_SUM,
    R_REV_TIME,
    R_STATUS,
    R_T_END,
    R_T_GOAL_MEAN,
    R_T_GOAL_OSC,
    R_T_TUMBLE,
    R_TIME,
    R_WORK,
    STATUS_DONE,
    STATUS_NONFINITE,
    STATUS_RUNNING,
    STATUS_TUMBLED,
    TEST_LITERAL,
)
from edt_gym.performance import libration_hinge, performance_integrand, reference_emf

TWO_PI = 2.0 * math.pi
SEGMENT_SECONDS = 60.0  # [s] longest stretch the environment sampling spans


class Batch(NamedTuple):
    """The per-system arrays of a batch (layouts in edt_gym.core.layout)."""

    states: np.ndarray
    """(N, N_STATE) states."""
    params: np.ndarray
    """(N, N_PARAM) parameters."""
    ctrl: np.ndarray
    """(N, N_CONTROL) control laws."""
    run: np.ndarray
    """(N, N_RUN) run bookkeeping."""


class FieldModel(NamedTuple):
    """Gauss coefficient table the kernels interpolate in time."""

    epochs: np.ndarray
    """(K,) decimal years."""
    g: np.ndarray
    """(K, 14, 14) [nT]."""
    h: np.ndarray
    """(K, 14, 14) [nT]."""
    nmax: int
    """Degree of the synthesis."""


@nb.njit(cache=True)
def direct_current(kind, i0, chi, test, theta, phi, theta_dot, phi_dot, emf, b_theta,
                   b_phi):
    """The current of a direct strategy (MODEL.md section 8) [A].

    kind: KIND_GIVEN or KIND_CONSTANT return i0 as it is, KIND_SIGNED |i0| sgn(E_m)
    with no switch (the rigid-tether reference); KIND_CONSTANT_SWITCHED
    (strategy 1, I_c = I_0) and KIND_SIGNED_SWITCHED (strategy 2, I_c = |I_0| sgn E_m)
    let I_c through when |theta| <= chi and |phi| <= chi, or when the libration loses
    energy: test TEST_LITERAL uses the paper's E_m (b_theta theta_dot + b_phi phi_dot)
    < 0, TEST_PHYSICAL the sign of the candidate current instead of E_m.
    """
    if kind == KIND_GIVEN or kind == KIND_CONSTANT:
        return i0
    if kind == KIND_SIGNED:
        if emf > 0.0:
            return abs(i0)
        if emf < 0.0:
            return -abs(i0)
        return 0.0
    if kind == KIND_CONSTANT_SWITCHED:
        ic = i0
    elif emf > 0.0:
        ic = abs(i0)
    elif emf < 0.0:
        ic = -abs(i0)
    else:
        return 0.0
    if abs(theta) <= chi and abs(phi) <= chi:
        return ic
    rate = b_theta * theta_dot + b_phi * phi_dot
    if test == TEST_LITERAL:
        power = emf * rate
    else:
        power = ic * rate
    if power < 0.0:
        return ic
    return 0.0


@nb.njit(cache=True)
def sample_segment(t, y, seg, gc, hc, nmax, prm, bn):
    """Field at tau = 0, seg/3, 2 seg/3, seg into bn (4, 3), and the density at seg/2."""
    r, v = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
    acc = j2_acceleration_eci(y, r, v, prm)
    if prm[P_FIELD_FIXED] == 0.0:
        for j in range(4):
            tau = j * seg / 3.0
            rj = r if j == 0 else predicted_position(r, v, acc, tau)
            b = field_eci(t + tau, rj[0], rj[1], rj[2], gc, hc, nmax, prm)
            bn[j, 0] = b[0]
            bn[j, 1] = b[1]
            bn[j, 2] = b[2]
    rm = predicted_position(r, v, acc, 0.5 * seg)
    return density_eci(t + 0.5 * seg, rm[0], rm[1], rm[2], prm)


@nb.njit(cache=True)
def field_at(bn, tau, seg):
    """Cubic Lagrange interpolation of the field nodes at tau in [0, seg]."""
    s = 3.0 * tau / seg
    l0 = -(s - 1.0) * (s - 2.0) * (s - 3.0) / 6.0
    l1 = s * (s - 2.0) * (s - 3.0) / 2.0
    l2 = -s * (s - 1.0) * (s - 3.0) / 2.0
    l3 = s * (s - 1.0) * (s - 2.0) / 6.0
    return (l0 * bn[0, 0] + l1 * bn[1, 0] + l2 * bn[2, 0] + l3 * bn[3, 0],
            l0 * bn[0, 1] + l1 * bn[1, 1] + l2 * bn[2, 1] + l3 * bn[3, 1],
            l0 * bn[0, 2] + l1 * bn[1, 2] + l2 * bn[2, 2] + l3 * bn[3, 2])


@nb.njit(cache=True)
def segment_steps(h):
    """RK4 steps of h in one environment-sampling segment."""
    return max(1, int(SEGMENT_SECONDS / h + 1e-9))


@nb.njit(cache=True)
def rk4_period(t, y, current, prm, h, nsteps, gc, hc, nmax, work, bn, rho_first):
    """Advance y in place by nsteps RK4 steps of h; returns the new time.

    bn must already hold the first segment's field nodes and rho_first its density
    (the caller sampled them to decide the current).
    """
    k1 = work[0]
    k2 = work[1]
    k3 = work[2]
    k4 = work[3]
    yt = work[4]
    m_max = segment_steps(h)
    step = 0
    rho = rho_first
    while step < nsteps:
        m = min(m_max, nsteps - step)
        seg = m * h
        if step > 0:
            rho = sample_segment(t, y, seg, gc, hc, nmax, prm, bn)
        for s in range(m):
            tau = s * h
            b1 = field_at(bn, tau, seg)
            b2 = field_at(bn, tau + 0.5 * h, seg)
            b4 = field_at(bn, tau + h, seg)
            rhs(y, current, rho, b1, prm, k1)
            for j in range(N_STATE):
                yt[j] = y[j] + 0.5 * h * k1[j]
            rhs(yt, current, rho, b2, prm, k2)
            for j in range(N_STATE):
                yt[j] = y[j] + 0.5 * h * k2[j]
            rhs(yt, current, rho, b2, prm, k3)
            for j in range(N_STATE):
                yt[j] = y[j] + h * k3[j]
            rhs(yt, current, rho, b4, prm, k4)
            for j in range(N_STATE):
                y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            t += h
        step += m
    return t


@nb.njit(cache=True)
def coefficients_at(t, prm, field, gc, hc):
    """The Gauss coefficients at time t into gc, hc (linear secular variation)."""
    year = prm[P_EPOCH_YEAR] + t * prm[P_YEARS_PER_SECOND]
    igrf_coefficients_at(year, field.epochs, field.g, field.h, gc, hc)


@nb.njit(cache=True)
def osculating_a(y):
    """a = p / (1 - f^2 - g^2) [m]."""
    return y[0] / (1.0 - y[1] * y[1] - y[2] * y[2])


@nb.njit(cache=True)
def argument_of_latitude(y):
    """u = L - RAAN wrapped to [0, 2 pi)."""
    u = (y[5] - math.atan2(y[4], y[3])) % TWO_PI
    return u


@nb.njit(cache=True)
def orbit_rate(y):
    """omega_O = sqrt(mu p) (w / p)^2 [rad/s], the Keplerian part of L_dot."""
    w = 1.0 + y[1] * math.cos(y[5]) + y[2] * math.sin(y[5])
    return math.sqrt(MU_EARTH * y[0]) * (w / y[0]) ** 2


@nb.njit(cache=True)
def integrands(theta, phi, current, emf, e0, prm):
    """(libration, deorbit, hinge) integrands at a state: the two parts of the paper's f_F
    (``performance_integrand`` at zero current, and at zero angles) and the hinge's
    libration excess."""
    imax = prm[P_MAX_CURRENT]
    w = prm[P_DEORBIT_WEIGHT]
    lib = performance_integrand(theta, phi, 0.0, imax, emf, e0, w)
    dep = performance_integrand(0.0, 0.0, current, imax, emf, e0, w)
    return lib, dep, libration_hinge(theta, phi, prm[P_HINGE_LIMIT])


@nb.njit(cache=True)
def closed_integrals(run, prm, theta, phi, emf, e0, omega, t):
    """(J_libration, J_deorbit, J_hinge, nu) with the open period, if any, closed by the
    trapezoid rule at this state (its end): the open period's current is run[R_CURRENT]."""
    jl = run[R_J_LIBRATION]
    jd = run[R_J_DEORBIT]
    jh = run[R_J_HINGE]
    nu = run[R_NU]
    t0 = run[R_OPEN_T]
    if not math.isnan(t0):
        lib, dep, hinge = integrands(theta, phi, run[R_CURRENT], emf, e0, prm)
        dnu = 0.5 * (run[R_OPEN_OMEGA] + omega) * (t - t0)
        jl += 0.5 * dnu * (run[R_OPEN_LIBRATION] + lib)
        jd += 0.5 * dnu * (run[R_OPEN_DEORBIT] + dep)
        jh += 0.5 * dnu * (run[R_OPEN_HINGE] + hinge)
        nu += dnu
    return jl, jd, jh, nu


@nb.njit(cache=True)
def close_period(run, prm, theta, phi, emf, e0, omega, t):
    """Close the open period at this state, and stamp the integrals at the osculating goal
    if it was reached at the period's end."""
    jl, jd, jh, nu = closed_integrals(run, prm, theta, phi, emf, e0, omega, t)
    run[R_J_LIBRATION] = jl
    run[R_J_DEORBIT] = jd
    run[R_J_HINGE] = jh
    run[R_NU] = nu
    run[R_OPEN_T] = math.nan
    if run[R_GOAL_OPEN] != 0.0:
        run[R_GOAL_J_LIBRATION] = jl
        run[R_GOAL_J_DEORBIT] = jd
        run[R_GOAL_J_HINGE] = jh
        run[R_GOAL_OPEN] = 0.0


@nb.njit(cache=True)
def open_period(run, prm, theta, phi, current, emf, e0, omega, t):
    """Open a control period at its start state, with its current."""
    lib, dep, hinge = integrands(theta, phi, current, emf, e0, prm)
    run[R_OPEN_LIBRATION] = lib
    run[R_OPEN_DEORBIT] = dep
    run[R_OPEN_HINGE] = hinge
    run[R_OPEN_OMEGA] = omega
    run[R_OPEN_T] = t


@nb.njit(cache=True)
def reference_emf_at(r, vrel):
    """E_0 of the performance index at position r with relative velocity vrel."""
    radius = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    speed = math.sqrt(vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2])
    return reference_emf(radius, speed, DIPOLE_MOMENT_PAPER)


@nb.njit(cache=True)
def bookkeep(y, run, prm, dt):
    """Goal, tumble, maxima and revolution-mean bookkeeping on the state at run[R_TIME].

    The revolution mean of a is the time average of the period-end samples over one
    revolution of the argument of latitude, stamped at the revolution's middle. dt = 0
    marks the initial state.
    """
    t = run[R_TIME]
    a = osculating_a(y)
    goal = prm[P_GOAL_A]
    if a <= goal and math.isnan(run[R_T_GOAL_OSC]):
        run[R_T_GOAL_OSC] = t
        run[R_GOAL_OPEN] = 1.0
    u = argument_of_latitude(y)
    if dt == 0.0:
        # A start at u = 0 (the paper's) is a revolution boundary; otherwise the first
        # partial revolution is not averaged.
        run[R_REV_START] = t if (u < 1e-9 or TWO_PI - u < 1e-9) else math.nan
    else:
        run[R_REV_SUM] += a * dt
        run[R_REV_TIME] += dt
        if u < run[R_REV_INDEX] - math.pi:
            # u wrapped past 2 pi during the last period: a revolution ended.
            if not math.isnan(run[R_REV_START]):
                mean = run[R_REV_SUM] / run[R_REV_TIME]
                run[R_A_MEAN] = mean
                if mean <= goal and math.isnan(run[R_T_GOAL_MEAN]):
                    run[R_T_GOAL_MEAN] = 0.5 * (run[R_REV_START] + t)
            run[R_REV_START] = t
            run[R_REV_SUM] = 0.0
            run[R_REV_TIME] = 0.0
    run[R_REV_INDEX] = u
    th = abs(y[6])
    ph = abs(y[7])
    if th > run[R_MAX_THETA]:
        run[R_MAX_THETA] = th
    if ph > run[R_MAX_PHI]:
        run[R_MAX_PHI] = ph
    tumble = prm[P_TUMBLE_ANGLE]
    if (th > tumble or ph > tumble) and math.isnan(run[R_T_TUMBLE]):
        run[R_T_TUMBLE] = t


@nb.njit(cache=True)
def _advance_one(i, batch, field, h, nsteps, n_periods, stop_when_done, record_every, hist):
    """Advance system i by up to n_periods control periods; returns records written."""
    y = batch.states[i]
    prm = batch.params[i]
    ctrl = batch.ctrl[i]
    run = batch.run[i]
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    work = np.empty((5, N_STATE))
    bn = np.zeros((4, 3))
    first_seg = min(segment_steps(h), nsteps) * h
    period = h * nsteps
    length = prm[P_LENGTH]
    n_rec = 0
    kind = int(ctrl[C_KIND])
    for step in range(n_periods):
        if stop_when_done and run[R_STATUS] != STATUS_RUNNING:
            break
        t = run[R_TIME]
        coefficients_at(t, prm, field, gc, hc)
        rho = sample_segment(t, y, first_seg, gc, hc, field.nmax, prm, bn)
        r, _, b_orb, vrel = kinematics(y, (bn[0, 0], bn[0, 1], bn[0, 2]), prm)
        emf = motional_emf(y[6], y[7], b_orb, vrel)
        e0 = reference_emf_at(r, vrel)
        omega = orbit_rate(y)
        close_period(run, prm, y[6], y[7], emf, e0, omega, t)
        if kind == KIND_GIVEN or kind == KIND_CONSTANT:
            current = ctrl[C_CURRENT]
        else:
            b_theta, b_phi, _ = switch_terms(y[6], y[7], b_orb)
            current = direct_current(kind, ctrl[C_CURRENT], ctrl[C_CHI],
                                     int(ctrl[C_SWITCH_TEST]), y[6], y[7], y[8], y[9],
                                     emf, b_theta, b_phi)
        run[R_CURRENT] = current
        open_period(run, prm, y[6], y[7], current, emf, e0, omega, t)
        if record_every > 0 and step % record_every == 0 and n_rec < hist.shape[1]:
            rec = hist[i, n_rec]
            rec[H_TIME] = t
            rec[H_A_OSC] = osculating_a(y)
            rec[H_A_MEAN] = run[R_A_MEAN]
            rec[H_THETA] = y[6]
            rec[H_PHI] = y[7]
            rec[H_CURRENT] = current
            rec[H_EMF] = emf
            n_rec += 1
        t_new = rk4_period(t, y, current, prm, h, nsteps, gc, hc, field.nmax, work, bn, rho)
        run[R_TIME] = t_new
        finite = True
        for j in range(N_STATE):
            if not math.isfinite(y[j]):
                finite = False
        if not finite:
            run[R_STATUS] = STATUS_NONFINITE
            break
        if current != 0.0:
            run[R_ON_TIME] += period
        run[R_WORK] += lorentz_power(current, length, emf) * period
        bookkeep(y, run, prm, period)
        if run[R_STATUS] == STATUS_RUNNING:
            if not math.isnan(run[R_T_TUMBLE]):
                run[R_STATUS] = STATUS_TUMBLED
            elif (not math.isnan(run[R_T_GOAL_OSC]) and not math.isnan(run[R_T_GOAL_MEAN])):
                run[R_STATUS] = STATUS_DONE
            elif t_new >= run[R_T_END]:
                run[R_STATUS] = STATUS_DONE
    return n_rec


@nb.njit(cache=True)
def _first_problem(states, run):
    """0 if all is well, i+1 if system i's state went non-finite (the advance kernels
    return -(i+1) for a bad current of system i, from _bad_current)."""
    for i in range(states.shape[0]):
        if run[i, R_STATUS] == STATUS_NONFINITE:
            return i + 1
    return 0


@nb.njit(cache=True)
def _bad_current(batch):
    """-(i+1) for the first system whose given current is not finite or exceeds its
    I_max (a compiled control law's I_0 is checked before the run), else 0."""
    for i in range(batch.ctrl.shape[0]):
        current = batch.ctrl[i, C_CURRENT]
        if not math.isfinite(current):
            return -(i + 1)
        if abs(current) > batch.params[i, P_MAX_CURRENT] * (1.0 + 1e-12):
            return -(i + 1)
    return 0


@nb.njit(cache=True)
def advance_serial(batch, field, h, nsteps, n_periods, stop_when_done, record_every, hist,
                   n_rec):
    """Advance a batch one system after the other; returns a problem code (see
    _first_problem), bad currents being refused before anything moves."""
    bad = _bad_current(batch)
    if bad != 0:
        return bad
    for i in range(batch.states.shape[0]):
        n_rec[i] = _advance_one(i, batch, field, h, nsteps, n_periods, stop_when_done,
                                record_every, hist)
    return _first_problem(batch.states, batch.run)


@nb.njit(cache=True, parallel=True)
def advance_parallel(batch, field, h, nsteps, n_periods, stop_when_done, record_every, hist,
                     n_rec):
    """advance_serial with the systems spread over the cores."""
    bad = _bad_current(batch)
    if bad != 0:
        return bad
    for i in nb.prange(batch.states.shape[0]):
        n_rec[i] = _advance_one(i, batch, field, h, nsteps, n_periods, stop_when_done,
                                record_every, hist)
    return _first_problem(batch.states, batch.run)


@nb.njit(cache=True)
def init_run(states, prm, run):
    """Bookkeeping of the initial states (run[:, R_TIME] already set)."""
    for i in range(states.shape[0]):
        bookkeep(states[i], run[i], prm[i], 0.0)
