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
"""

import math

import numba as nb
import numpy as np

from edt_gym.constants import MU_EARTH, R_EARTH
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
from edt_gym.core.elements import mee_to_classical, mee_to_rv
from edt_gym.core.igrf import igrf_coefficients_at
from edt_gym.core.layout import (
    C_CHI,
    C_CURRENT,
    C_KIND,
    C_SWITCH_TEST,
    D_A,
    D_ALTITUDE,
    D_ARGLAT,
    D_B_PHI,
    D_B_THETA,
    D_BX,
    D_BY,
    D_BZ,
    D_DENSITY,
    D_ECC,
    D_EMF,
    D_INC,
    D_LORENTZ_POWER,
    D_OMEGA_ORBIT,
    D_RAAN,
    D_VREL,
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
    N_STATE,
    P_EPOCH_YEAR,
    P_FIELD_FIXED,
    P_GOAL_A,
    P_LENGTH,
    P_TUMBLE_ANGLE,
    P_YEARS_PER_SECOND,
    R_A_MEAN,
    R_CURRENT,
    R_MAX_PHI,
    R_MAX_THETA,
    R_ON_TIME,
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

TWO_PI = 2.0 * math.pi
SEGMENT_SECONDS = 60.0  # [s] longest stretch the environment sampling spans


@nb.njit(cache=True)
def direct_current(kind, i0, chi, test, theta, phi, theta_dot, phi_dot, emf, b_theta,
                   b_phi):
    """The current of a direct strategy (MODEL.md section 8) [A].

    kind: KIND_GIVEN or KIND_CONSTANT return i0 as it is; KIND_CONSTANT_SWITCHED
    (strategy 1, I_c = I_0) and KIND_SIGNED_SWITCHED (strategy 2, I_c = |I_0| sgn E_m)
    let I_c through when |theta| <= chi and |phi| <= chi, or when the libration loses
    energy: test TEST_LITERAL uses the paper's E_m (b_theta theta_dot + b_phi phi_dot)
    < 0, TEST_PHYSICAL the sign of the candidate current instead of E_m.
    """
    if kind == KIND_GIVEN or kind == KIND_CONSTANT:
        return i0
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
def coefficients_at(t, prm, epochs, g_all, h_all, gc, hc):
    year = prm[P_EPOCH_YEAR] + t * prm[P_YEARS_PER_SECOND]
    igrf_coefficients_at(year, epochs, g_all, h_all, gc, hc)


@nb.njit(cache=True)
def osculating_a(y):
    return y[0] / (1.0 - y[1] * y[1] - y[2] * y[2])


@nb.njit(cache=True)
def argument_of_latitude(y):
    """u = L - RAAN wrapped to [0, 2 pi)."""
    u = (y[5] - math.atan2(y[4], y[3])) % TWO_PI
    return u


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
def _advance_one(i, states, prm_all, ctrl_all, run_all, epochs, g_all, h_all, nmax, h,
                 nsteps, n_periods, stop_when_done, record_every, hist):
    """Advance system i by up to n_periods control periods; returns records written."""
    y = states[i]
    prm = prm_all[i]
    ctrl = ctrl_all[i]
    run = run_all[i]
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
        coefficients_at(t, prm, epochs, g_all, h_all, gc, hc)
        rho = sample_segment(t, y, first_seg, gc, hc, nmax, prm, bn)
        _, _, b_orb, vrel = kinematics(y, (bn[0, 0], bn[0, 1], bn[0, 2]), prm)
        emf = motional_emf(y[6], y[7], b_orb, vrel)
        if kind == KIND_GIVEN or kind == KIND_CONSTANT:
            current = ctrl[C_CURRENT]
        else:
            b_theta, b_phi, _ = switch_terms(y[6], y[7], b_orb)
            current = direct_current(kind, ctrl[C_CURRENT], ctrl[C_CHI],
                                     int(ctrl[C_SWITCH_TEST]), y[6], y[7], y[8], y[9],
                                     emf, b_theta, b_phi)
        run[R_CURRENT] = current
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
        t_new = rk4_period(t, y, current, prm, h, nsteps, gc, hc, nmax, work, bn, rho)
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
    return -(i+1) for a non-finite current of system i, from _bad_current)."""
    for i in range(states.shape[0]):
        if run[i, R_STATUS] == STATUS_NONFINITE:
            return i + 1
    return 0


@nb.njit(cache=True)
def _bad_current(ctrl):
    for i in range(ctrl.shape[0]):
        if not math.isfinite(ctrl[i, C_CURRENT]):
            return -(i + 1)
    return 0


@nb.njit(cache=True)
def advance_serial(states, prm, ctrl, run, epochs, g_all, h_all, nmax, h, nsteps, n_periods,
                   stop_when_done, record_every, hist, n_rec):
    """Advance a batch one system after the other; returns a problem code (see
    _first_problem), non-finite currents being refused before anything moves."""
    bad = _bad_current(ctrl)
    if bad != 0:
        return bad
    for i in range(states.shape[0]):
        n_rec[i] = _advance_one(i, states, prm, ctrl, run, epochs, g_all, h_all, nmax, h,
                                nsteps, n_periods, stop_when_done, record_every, hist)
    return _first_problem(states, run)


@nb.njit(cache=True, parallel=True)
def advance_parallel(states, prm, ctrl, run, epochs, g_all, h_all, nmax, h, nsteps,
                     n_periods, stop_when_done, record_every, hist, n_rec):
    """advance_serial with the systems spread over the cores."""
    bad = _bad_current(ctrl)
    if bad != 0:
        return bad
    for i in nb.prange(states.shape[0]):
        n_rec[i] = _advance_one(i, states, prm, ctrl, run, epochs, g_all, h_all, nmax, h,
                                nsteps, n_periods, stop_when_done, record_every, hist)
    return _first_problem(states, run)


@nb.njit(cache=True)
def init_run(states, prm, run):
    """Bookkeeping of the initial states (run[:, R_TIME] already set)."""
    for i in range(states.shape[0]):
        bookkeep(states[i], run[i], prm[i], 0.0)


@nb.njit(cache=True)
def diagnose_one(y, prm, t, current, epochs, g_all, h_all, nmax, gc, hc, with_density, d):
    """The quantities of one system's state into d (N_DIAG,); gc, hc are scratch. The
    density (the costliest entry) is NaN unless with_density."""
    coefficients_at(t, prm, epochs, g_all, h_all, gc, hc)
    r, v = mee_to_rv(y[0], y[1], y[2], y[3], y[4], y[5], MU_EARTH)
    _, _, b_orb, vrel = kinematics(y, field_eci(t, r[0], r[1], r[2], gc, hc, nmax, prm), prm)
    a, e, inc, raan, _, _ = mee_to_classical(y[0], y[1], y[2], y[3], y[4], y[5])
    d[D_A] = a
    rmag = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    d[D_ALTITUDE] = rmag - R_EARTH
    d[D_ECC] = e
    d[D_INC] = inc
    d[D_RAAN] = raan % TWO_PI
    d[D_ARGLAT] = argument_of_latitude(y)
    d[D_BX] = b_orb[0]
    d[D_BY] = b_orb[1]
    d[D_BZ] = b_orb[2]
    emf = motional_emf(y[6], y[7], b_orb, vrel)
    d[D_EMF] = emf
    b_theta, b_phi, _ = switch_terms(y[6], y[7], b_orb)
    d[D_B_THETA] = b_theta
    d[D_B_PHI] = b_phi
    d[D_LORENTZ_POWER] = lorentz_power(current, prm[P_LENGTH], emf)
    d[D_DENSITY] = density_eci(t, r[0], r[1], r[2], prm) if with_density else math.nan
    d[D_VREL] = math.sqrt(vrel[0] ** 2 + vrel[1] ** 2 + vrel[2] ** 2)
    w = 1.0 + y[1] * math.cos(y[5]) + y[2] * math.sin(y[5])
    d[D_OMEGA_ORBIT] = math.sqrt(MU_EARTH * y[0]) * (w / y[0]) ** 2


@nb.njit(cache=True)
def diagnostics(states, prm_all, run, epochs, g_all, h_all, nmax, out):
    """Per-system quantities at the current state into out (N, N_DIAG)."""
    gc = np.zeros((14, 14))
    hc = np.zeros((14, 14))
    for i in range(states.shape[0]):
        diagnose_one(states[i], prm_all[i], run[i, R_TIME], run[i, R_CURRENT], epochs, g_all,
                     h_all, nmax, gc, hc, True, out[i])
