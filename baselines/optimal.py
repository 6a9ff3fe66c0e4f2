"""The paper's optimal strategy (MODEL.md section 9): a Legendre-Gauss pseudospectral
reference on the frozen-orbit libration model, re-solved every orbit and tracked by
feedback in the full simulation.

Three layers:

- :class:`Dipole` and :func:`dipole_field_hat`: the tilted dipole of eq. (20) in the
  orbital frame. By default the dipole is the one of the simulation's own field model
  (IGRF's degree-1 Gauss coefficients at the epoch); the paper's alpha_m = 256 deg,
  beta_m = 11.7 deg, mu_m = 8e15 T m^3 is ``Dipole.paper()``.
- :class:`LibrationOCP`: problem (23)-(28) over a horizon of argument of latitude,
  transcribed with the Legendre-Gauss (LG) pseudospectral method and solved by IPOPT
  through CasADi. The cost integrand is :func:`edt_gym.performance.performance_integrand`,
  the function that the env's reward shares.
- :class:`OptimalStrategy`: the receding-horizon controller. A Python policy for
  ``Simulator.run_deorbit`` (``strategy(sim) -> currents``) and an SB3-style ``predict``
  once :meth:`OptimalStrategy.attach` has given it the simulator.

Non-dimensional model (MODEL.md (22)-(26)) with e = 0 and ' = d/ds, s = u - u_start the
argument of latitude travelled since the start of the horizon (the clock of the
reference, MODEL.md's practical points), x = (theta, phi, theta', phi'):

    theta'' = 2 (theta' + 1) phi' tan(phi) - 3 sin(theta) cos(theta)
              + C_u I bhat_theta / cos^2(phi)
    phi''   = -[(theta' + 1)^2 + 3 cos^2(theta)] sin(phi) cos(phi) + C_u I bhat_phi
    bhat_q  = (e_t x Bhat) . de_t/dq,   B = (mu_m / R^3) Bhat,
    C_u     = mu_m (m_M - m_S) / (2 m m* mu)

Derivation of C_u: Q_q = C_m (e_t x B) . de_t/dq with C_m = (m_M - m_S) l^2 I / (2m), and
Qbar = Q / (m* l^2 nu_dot^2) with nu_dot^2 = mu / R^3 on a circular orbit, so
Qbar_q = I (m_M - m_S) mu_m / (2 m m* mu) bhat_q (over cos^2 phi for theta).

The frozen orbit: inclination i, RAAN and semi-major axis a held at their values at the
start of the horizon; the Greenwich angle advances along the horizon at omega_E per mean
motion n = sqrt(mu / a^3), so lambda_m = alpha_m + theta_g - RAAN grows by omega_E / n per
radian of s. The EMF uses v_rel = v - omega_E Z x r of the circular orbit, in the orbital
frame (0, V - omega_E R cos i, omega_E R sin i cos u), V = sqrt(mu / R).

Transcription (Benson et al. 2006; Garg et al. 2010, GPOPS's LG method): on tau in
[-1, 1], s = (tau + 1) h / 2, the states are a Lagrange polynomial through the initial
point tau_0 = -1 and the N Legendre-Gauss points tau_1..tau_N; the N collocation
equations are sum_j D_kj X_j = (h/2) F(X_k, I_k, tau_k), k = 1..N, the cost is
(h/2) sum_k w_k f_F(X_k, I_k), and the end state is X_0 + (h/2) sum_k w_k F_k. The initial
state is a parameter (not a variable), so a problem has 5N variables and 4N equality
constraints; the controls are bounded by |I| <= I_max and the angles by +-angle_bound.

The cost is linear in I, so the optimal current is bang-bang with short dips; between
nodes the reference current is piecewise constant on the Gauss-weight cells (cell k is
[-1 + sum_{j<k} w_j, -1 + sum_{j<=k} w_j], which contains tau_k), and the reference
states are the collocation polynomial (barycentric Lagrange interpolation).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from baselines.direct import DirectStrategy, strategy_2
from edt_gym import observation as obs_layout
from edt_gym.constants import IGRF_REFERENCE_RADIUS, MU_EARTH, OMEGA_EARTH
from edt_gym.params import Environment, TetherSystem
from edt_gym.performance import performance_integrand, reference_emf

log = logging.getLogger(__name__)

TWO_PI = 2.0 * math.pi
DEFAULT_NODES = 50
DEFAULT_GAINS = (0.1, 0.1)
SUCCESS_STATUSES = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
OPTIMAL_DEORBIT_WEIGHT = 0.25
"""Strategy 3's default w_E, chosen by scripts/wE_tradeoff.py's rule: the largest w_E whose
full deorbit is stable, within 10 % of the paper's time and with a smaller maximum
libration than strategy 2 at chi = 18 deg. At 44 deg: 129.96 days (+3.2 %), 50.9 deg
against 51.2 deg; at 65 deg: 178.82 days (+3.5 %), 36.6 deg against 54.2 deg
(results/optimal.json). The env's reward keeps edt_gym.performance's 0.4 (MODEL.md)."""
Q_MIN = 0.5
"""[1/A] |q_H| below which the tracking law does not divide (I_H = 0)."""


# --------------------------------------------------------------------------- dipole


@dataclass(frozen=True)
class Dipole:
    """A centred tilted dipole, eq. (20).

    tilt_deg is beta_m (colatitude of the northern geomagnetic pole), pole_longitude_deg
    alpha_m (its east longitude, which is its right ascension when theta_g = 0), moment
    mu_m [T m^3].
    """

    tilt_deg: float
    pole_longitude_deg: float
    moment: float

    @classmethod
    def paper(cls) -> Dipole:
        """The paper's (21): alpha_m = 256 deg, beta_m = 11.7 deg, mu_m = 8e15 T m^3."""
        return cls(11.7, 256.0, 8.0e15)

    @classmethod
    def from_environment(cls, environment: Environment) -> Dipole:
        """The dipole of the simulation's field model at its epoch.

        For an IGRF model: the degree-1 Gauss coefficients g10, g11, h11 interpolated to
        the epoch (the same linear secular variation as the kernels). The moment points
        to the southern pole, so with B0 = sqrt(g10^2 + g11^2 + h11^2):
        cos(beta_m) = -g10 / B0, alpha_m = atan2(-h11, -g11), mu_m = B0 a^3 with
        a = 6371.2 km. For field_model = 'dipole', the environment's own dipole.
        """
        if environment.field_model == "dipole":
            return cls(environment.dipole_tilt_deg, environment.dipole_pole_longitude_deg,
                       environment.dipole_moment)
        from edt_gym.core.igrf import decimal_year, load_igrf

        model = load_igrf(environment.field_model)
        year = decimal_year(environment.epoch_datetime64)
        epochs = np.asarray(model.epochs, dtype=float)
        k = int(np.clip(np.searchsorted(epochs, year, side="right") - 1, 0, len(epochs) - 2))
        w = (year - epochs[k]) / (epochs[k + 1] - epochs[k])
        g = (1 - w) * np.asarray(model.g[k]) + w * np.asarray(model.g[k + 1])
        h = (1 - w) * np.asarray(model.h[k]) + w * np.asarray(model.h[k + 1])
        g10, g11, h11 = float(g[1, 0]), float(g[1, 1]), float(h[1, 1])
        b0 = math.sqrt(g10 * g10 + g11 * g11 + h11 * h11)  # [nT]
        tilt = math.degrees(math.acos(-g10 / b0))
        lon = math.degrees(math.atan2(-h11, -g11)) % 360.0
        return cls(tilt, lon, b0 * 1e-9 * IGRF_REFERENCE_RADIUS**3)


def dipole_field_hat(u, inclination, lam, tilt, m=np):
    """Bhat = B R^3 / mu_m of eq. (20) in the orbital frame (x radial, y along track).

    u: argument of latitude, lam = alpha_m + theta_g - RAAN, tilt = beta_m [rad];
    ``m`` is the math namespace (numpy or casadi).
    """
    su, cu = m.sin(u), m.cos(u)
    si, ci = m.sin(inclination), m.cos(inclination)
    sl, cl = m.sin(lam), m.cos(lam)
    sb, cb = math.sin(tilt), math.cos(tilt)
    bx = -2.0 * (su * si * cb + sb * (cl * cu + sl * su * ci))
    by = cu * si * cb - sb * (cl * su - sl * cu * ci)
    bz = ci * cb - sb * si * sl
    return bx, by, bz


def _unit_vectors(theta, phi, m=np):
    ct, st, cp, sp = m.cos(theta), m.sin(theta), m.cos(phi), m.sin(phi)
    et = (cp * ct, cp * st, sp)
    dth = (-cp * st, cp * ct, 0.0 * sp)
    dph = (-sp * ct, -sp * st, cp)
    return et, dth, dph


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def torque_terms(theta, phi, bhat, m=np):
    """bhat_theta, bhat_phi = (e_t x Bhat) . de_t/dq."""
    et, dth, dph = _unit_vectors(theta, phi, m)
    exb = _cross(et, bhat)
    return _dot(exb, dth), _dot(exb, dph)


def control_coefficient(system: TetherSystem, moment: float) -> float:
    """C_u = mu_m (m_M - m_S) / (2 m m* mu) [1/A] of (26)."""
    return moment * (system.main_mass - system.sub_mass) / (
        2.0 * system.total_mass * system.reduced_mass * MU_EARTH)


# --------------------------------------------------------------------------- context

# The NLP's parameter vector after the initial state: the frozen orbit of one horizon.
CTX_NAMES = ("inclination", "u0", "lam0", "lam_rate", "corot", "e0", "deorbit_weight")
N_CTX = len(CTX_NAMES)


def horizon_context(sim, dipole: Dipole, deorbit_weight: float, i: int = 0) -> np.ndarray:
    """The frozen orbit of a horizon starting at the simulator's current state.

    (inclination, u0, lambda_m at s = 0, d lambda_m / ds = omega_E / n, omega_E R / V,
    E_0 = reference_emf(R, |v_rel|, mu_m) at u0, w_E), with R = a (frozen, circular).
    """
    env = sim.environments[i]
    a = float(sim.semi_major_axis[i])
    inc = float(sim.inclination[i])
    raan = float(sim.raan[i])
    u0 = float(sim.argument_of_latitude[i])
    t = float(sim.time[i])
    theta_g = math.radians(env.greenwich_angle_deg) + OMEGA_EARTH * t
    n = math.sqrt(MU_EARTH / a**3)
    v = math.sqrt(MU_EARTH / a)
    corot = OMEGA_EARTH * a / v
    lam0 = math.radians(dipole.pole_longitude_deg) + theta_g - raan
    vrel = v * math.hypot(1.0 - corot * math.cos(inc), corot * math.sin(inc) * math.cos(u0))
    e0 = reference_emf(a, vrel, dipole.moment)
    return np.array([inc, u0, lam0, OMEGA_EARTH / n, corot, e0, deorbit_weight])


def model_terms(x, current, s, ctx, tilt, c_u, max_current, m=np):
    """Right-hand side F(x, I, s) and cost integrand f_F of the non-dimensional model.

    x = (theta, phi, theta', phi') with ' = d/ds; ctx as :func:`horizon_context`.
    """
    theta, phi, dtheta, dphi = x[0], x[1], x[2], x[3]
    inc, u0, lam0, lam_rate, corot, e0, w_e = (ctx[k] for k in range(N_CTX))
    u = u0 + s
    bhat = dipole_field_hat(u, inc, lam0 + lam_rate * s, tilt, m)
    b_th, b_ph = torque_terms(theta, phi, bhat, m)
    cp = m.cos(phi)
    sp = m.sin(phi)
    ddtheta = (2.0 * (dtheta + 1.0) * dphi * sp / cp - 3.0 * m.sin(theta) * m.cos(theta)
               + c_u * current * b_th / (cp * cp))
    ddphi = (-((dtheta + 1.0) ** 2 + 3.0 * m.cos(theta) ** 2) * sp * cp + c_u * current * b_ph)
    # E_m / E_0 = (vhat_rel x Bhat) . e_t; E_m is scaled back by E_0 for the shared f_F.
    vy = 1.0 - corot * m.cos(inc)
    vz = corot * m.sin(inc) * m.cos(u)
    vn = m.sqrt(vy * vy + vz * vz)
    et, _, _ = _unit_vectors(theta, phi, m)
    ehat = _dot(_cross((0.0 * vy, vy / vn, vz / vn), bhat), et)
    # py_func: the compiled integrand's own body, on CasADi symbols and numpy arrays.
    f_f = performance_integrand.py_func(theta, phi, current, max_current, e0 * ehat, e0, w_e)
    return (dtheta, dphi, ddtheta, ddphi), f_f


# --------------------------------------------------------------------------- LG method


def lg_points(n: int):
    """Legendre-Gauss points tau_1..tau_N, weights w, the N x (N+1) differentiation
    matrix D on (tau_0 = -1, tau_1..tau_N), and the Gauss-weight cell edges (N+1,)."""
    tau, w = np.polynomial.legendre.leggauss(n)
    pts = np.concatenate(([-1.0], tau))
    bary = barycentric_weights(pts)
    diff = pts[:, None] - pts[None, :]
    np.fill_diagonal(diff, 1.0)
    dfull = (bary[None, :] / bary[:, None]) / diff
    np.fill_diagonal(dfull, 0.0)
    np.fill_diagonal(dfull, -dfull.sum(axis=1))
    edges = np.concatenate(([-1.0], -1.0 + np.cumsum(w)))
    edges[-1] = 1.0
    return tau, w, dfull[1:, :], edges


def barycentric_weights(pts):
    diff = pts[:, None] - pts[None, :]
    np.fill_diagonal(diff, 1.0)
    # Scaled to avoid overflow; the scale cancels in the barycentric formula.
    logs = np.sum(np.log(np.abs(diff)), axis=1)
    sign = np.prod(np.sign(diff), axis=1)
    return sign * np.exp(-(logs - logs.mean()))


def lagrange_eval(pts, bary, values, t):
    """Barycentric interpolation of values (n+1, k) at scalar t."""
    d = t - pts
    hit = np.flatnonzero(np.abs(d) < 1e-14)
    if hit.size:
        return values[hit[0]].copy()
    c = bary / d
    return c @ values / c.sum()


@dataclass
class OCPSolution:
    """One horizon's solution. ``states`` (N+1, 4) at tau_0..tau_N (the first row is the
    initial state), ``currents`` (N,) [A] at the LG points."""

    states: np.ndarray
    currents: np.ndarray
    end_state: np.ndarray
    cost: float
    status: str
    success: bool
    iterations: int
    wall: float
    context: np.ndarray
    x0: np.ndarray
    primal: np.ndarray = field(repr=False, default=None)
    lam_x: np.ndarray = field(repr=False, default=None)
    lam_g: np.ndarray = field(repr=False, default=None)


class LibrationOCP:
    """Problem (23)-(28) on one horizon, LG-transcribed, solved by IPOPT.

    n_nodes: N; horizon: the length of the horizon in argument of latitude [rad];
    max_current: I_max [A]; dipole and system fix the model; angle_bound [rad] bounds
    theta and phi at the nodes (away from the roll singularity); time_limit [s] is
    IPOPT's wall-clock limit per solve. w_E and the frozen orbit are parameters of
    :meth:`solve` (through ``context``), so one compiled problem serves a whole run.
    """

    def __init__(self, n_nodes: int = DEFAULT_NODES, horizon: float = TWO_PI,
                 max_current: float = 0.1, dipole: Dipole | None = None,
                 system: TetherSystem | None = None, angle_bound: float = 1.4,
                 time_limit: float = 2.0, max_iter: int = 300, tol: float = 1e-8,
                 ipopt_options: dict | None = None):
        import casadi as ca

        self.n = int(n_nodes)
        self.horizon = float(horizon)
        self.max_current = float(max_current)
        self.dipole = dipole if dipole is not None else Dipole.from_environment(Environment())
        self.system = system if system is not None else TetherSystem()
        self.c_u = control_coefficient(self.system, self.dipole.moment)
        self.tilt = math.radians(self.dipole.tilt_deg)
        self.angle_bound = float(angle_bound)
        self.time_limit = float(time_limit)
        self.tau, self.weights, self.dmat, self.edges = lg_points(self.n)
        self.points = np.concatenate(([-1.0], self.tau))
        self.bary = barycentric_weights(self.points)
        self.s_nodes = (self.tau + 1.0) * self.horizon / 2.0

        n = self.n
        xs = ca.SX.sym("x", 4, n)          # states at tau_1..tau_N
        us = ca.SX.sym("u", n)             # I / I_max at tau_1..tau_N
        p = ca.SX.sym("p", 4 + N_CTX)      # initial state, context
        x0 = p[:4]
        ctx = [p[4 + k] for k in range(N_CTX)]
        half = self.horizon / 2.0
        g_list, cost = [], 0
        xall = ca.horzcat(x0, xs)          # 4 x (N+1)
        dx = ca.mtimes(xall, ca.DM(self.dmat.T))   # 4 x N: sum_j D_kj X_j
        for k in range(n):
            f, f_f = model_terms([xs[0, k], xs[1, k], xs[2, k], xs[3, k]],
                                 us[k] * self.max_current, float(self.s_nodes[k]), ctx,
                                 self.tilt, self.c_u, self.max_current, ca)
            g_list.append(dx[:, k] - half * ca.vertcat(*f))
            cost = cost + half * float(self.weights[k]) * f_f
        z = ca.vertcat(ca.vec(xs), us)
        g = ca.vertcat(*g_list)
        self._nlp = {"x": z, "p": p, "f": cost, "g": g}
        self._g_fun = ca.Function("g", [z, p], [g])
        self._f_fun = ca.Function("f", [z, p], [cost])
        lbx = np.full(5 * n, -np.inf)
        ubx = np.full(5 * n, np.inf)
        xb = np.reshape(np.arange(4 * n), (n, 4))  # column-major vec: index 4k + row
        for row in (0, 1):
            lbx[xb[:, row]] = -self.angle_bound
            ubx[xb[:, row]] = self.angle_bound
        lbx[4 * n:] = -1.0
        ubx[4 * n:] = 1.0
        self._lbx, self._ubx = lbx, ubx
        base = {"print_level": 0, "sb": "yes", "tol": tol, "max_iter": int(max_iter),
                "max_wall_time": self.time_limit, "mu_strategy": "adaptive",
                **(ipopt_options or {})}
        opts = {"ipopt": base, "print_time": False, "expand": True}
        self._solver_cold = ca.nlpsol("ocp_cold", "ipopt", self._nlp, opts)
        self._warm_opts = {"ipopt": dict(base, warm_start_init_point="yes",
                                         warm_start_bound_push=1e-6,
                                         warm_start_mult_bound_push=1e-6,
                                         warm_start_slack_bound_push=1e-6, mu_init=1e-4),
                           "print_time": False, "expand": True}
        self._solver_warm_fn = None

    @property
    def _solver_warm(self):
        # Built on the first warm solve (building costs about a second).
        if self._solver_warm_fn is None:
            import casadi as ca

            self._solver_warm_fn = ca.nlpsol("ocp_warm", "ipopt", self._nlp, self._warm_opts)
        return self._solver_warm_fn

    # ------------------------------------------------------------------ helpers

    def cold_guess(self, x0) -> np.ndarray:
        z = np.zeros(5 * self.n)
        x = np.asarray(x0, dtype=float).copy()
        x[:2] = np.clip(x[:2], -0.9 * self.angle_bound, 0.9 * self.angle_bound)
        z[:4 * self.n] = np.tile(x, self.n)
        return z

    def unpack(self, z):
        z = np.asarray(z, dtype=float).ravel()
        xs = z[:4 * self.n].reshape(self.n, 4)
        return xs, z[4 * self.n:] * self.max_current

    def residual(self, solution: OCPSolution) -> float:
        """max |collocation residual| of a solution (the NLP's equality constraints)."""
        p = np.concatenate((solution.x0, solution.context))
        return float(np.max(np.abs(np.asarray(self._g_fun(solution.primal, p)))))

    def cost_of(self, z, x0, context) -> float:
        return float(self._f_fun(z, np.concatenate((x0, context))))

    def cell_index(self, s: float) -> int:
        """The Gauss-weight cell containing s (argument of latitude since the start)."""
        tau = 2.0 * s / self.horizon - 1.0
        return int(np.clip(np.searchsorted(self.edges, tau, side="right") - 1, 0, self.n - 1))

    # ------------------------------------------------------------------ solve

    def solve(self, x0, context, warm: OCPSolution | None = None,
              time_limit: float | None = None) -> OCPSolution:
        """Solve from the non-dimensional state x0 = (theta, phi, theta', phi') with the
        frozen orbit ``context`` (:func:`horizon_context`), warm-started from ``warm``
        (its primal and multipliers) when given."""
        x0 = np.asarray(x0, dtype=float)
        context = np.asarray(context, dtype=float)
        p = np.concatenate((x0, context))
        args = {"p": p, "lbx": self._lbx, "ubx": self._ubx, "lbg": 0.0, "ubg": 0.0}
        if warm is not None and warm.primal is not None:
            solver = self._solver_warm
            args.update(x0=warm.primal, lam_x0=warm.lam_x, lam_g0=warm.lam_g)
        else:
            solver = self._solver_cold
            args["x0"] = self.cold_guess(x0)
        if time_limit is not None and time_limit != self.time_limit:
            raise ValueError("time_limit is fixed when the problem is built")
        start = time.perf_counter()
        out = solver(**args)
        wall = time.perf_counter() - start
        stats = solver.stats()
        status = str(stats.get("return_status", "unknown"))
        z = np.asarray(out["x"]).ravel()
        xs, cur = self.unpack(z)
        half = self.horizon / 2.0
        fk, _ = model_terms(xs.T, cur, self.s_nodes, context, self.tilt, self.c_u,
                            self.max_current)
        end_state = x0 + half * (np.asarray(fk) @ self.weights)
        ok = status in SUCCESS_STATUSES and bool(np.all(np.isfinite(z)))
        return OCPSolution(states=np.vstack((x0, xs)), currents=cur, end_state=end_state,
                           cost=float(out["f"]), status=status, success=ok,
                           iterations=int(stats.get("iter_count", -1)), wall=wall,
                           context=context, x0=x0, primal=z,
                           lam_x=np.asarray(out["lam_x"]).ravel(),
                           lam_g=np.asarray(out["lam_g"]).ravel())

    # ------------------------------------------------------------------ reference

    def reference(self, solution: OCPSolution, s: float):
        """(I_ref [A], x_ref (4,)) at s in [0, horizon]: the current piecewise constant on
        the Gauss-weight cells, the states the collocation polynomial."""
        tau = min(max(2.0 * s / self.horizon - 1.0, -1.0), 1.0)
        x = lagrange_eval(self.points, self.bary, solution.states, tau)
        return float(solution.currents[self.cell_index(s)]), x


# --------------------------------------------------------------------------- tracking


def tracking_current(x, x_ref, current_ref, q, gains=DEFAULT_GAINS, max_current=0.1,
                     q_min=Q_MIN):
    """The tracking law (29)-(31), negative feedback, non-dimensional:

        I_H = -[k_H (H - H_ref) + k_Hdot (H' - H'_ref)] / q_H,  H in {theta, phi}
        I_H = 0 where |q_H| < q_min;  I = clip(I_ref + I_theta + I_phi, -I_max, I_max)

    x, x_ref: (theta, phi, theta', phi'); q = (q_theta, q_phi) [1/A], the generalised
    acceleration per ampere; gains = (k_H, k_Hdot).
    """
    k_h, k_hd = gains
    total = float(current_ref)
    for j in (0, 1):
        if abs(q[j]) >= q_min:
            total -= (k_h * (x[j] - x_ref[j]) + k_hd * (x[j + 2] - x_ref[j + 2])) / q[j]
    return float(np.clip(total, -max_current, max_current))


def sim_nondimensional_state(sim, i=0):
    """(theta, phi, theta', phi') of system i, rates over the orbital rate omega_O."""
    lib = sim.libration[i]
    omega = float(sim.orbit_rate[i])
    return np.array([lib[0], lib[1], lib[2] / omega, lib[3] / omega])


def sim_control_gain(sim, system: TetherSystem, i=0):
    """(q_theta, q_phi) [1/A]: Qbar_H / I from the full simulation's field at its state,
    (m_M - m_S) b_q / (2 m m* omega_O^2), over cos^2(phi) for theta."""
    b = sim.switch_terms[i]
    omega = float(sim.orbit_rate[i])
    phi = float(sim.libration[i, 1])
    k = (system.main_mass - system.sub_mass) / (2.0 * system.total_mass * system.reduced_mass
                                                * omega * omega)
    return np.array([k * b[0] / math.cos(phi) ** 2, k * b[1]])


# --------------------------------------------------------------------------- strategy


@dataclass
class SolveRecord:
    time_days: float
    status: str
    success: bool
    wall: float
    iterations: int
    cost: float


class OptimalStrategy:
    """Strategy 3: receding-horizon LG reference, re-solved every orbit, tracked by (29)-(31).

    As a Python policy: ``sim.run_deorbit(OptimalStrategy(), max_days=365)`` (one system
    per simulator). As an SB3-style policy: ``strategy.attach(sim)`` once (the accessor:
    the reference needs the orbit, the epoch's Greenwich angle and the field model, which
    the observation does not carry), then ``strategy.predict(obs)`` at every control
    period returns the current over I_max.

    deorbit_weight: w_E of f_F. n_nodes: N. dipole: None (the simulation's field model's
    degree-1 dipole at the epoch), 'paper', or a :class:`Dipole`. gains: (k_H, k_Hdot).
    warm_start: start each solve from the previous solution (primal and multipliers).
    time_limit [s]: IPOPT's wall-clock limit per solve. fallback: the safe law used for an
    orbit whose solve failed or timed out (default strategy 2 at chi = 18 deg).
    max_periods: re-solve after this many control periods even if u has not wrapped.
    """

    def __init__(self, deorbit_weight: float = OPTIMAL_DEORBIT_WEIGHT,
                 n_nodes: int = DEFAULT_NODES, max_current: float = 0.1, dipole=None,
                 gains=DEFAULT_GAINS, warm_start: bool = True, time_limit: float = 2.0,
                 fallback: DirectStrategy | None = None, max_periods: int = 110,
                 horizon: float = TWO_PI):
        if not (0.0 <= float(deorbit_weight) < 100.0):
            raise ValueError(f"deorbit_weight = {deorbit_weight!r}; valid: [0, 100)")
        if int(n_nodes) < 4:
            raise ValueError(f"n_nodes = {n_nodes!r}; valid: an integer >= 4")
        if not (float(max_current) > 0):
            raise ValueError(f"max_current = {max_current!r}; valid: > 0 [A]")
        self.deorbit_weight = float(deorbit_weight)
        self.n_nodes = int(n_nodes)
        self.max_current = float(max_current)
        self.dipole_choice = dipole
        self.gains = tuple(float(g) for g in gains)
        self.warm_start = bool(warm_start)
        self.time_limit = float(time_limit)
        self.fallback = fallback if fallback is not None else strategy_2(18.0)
        self.max_periods = int(max_periods)
        self.horizon = float(horizon)
        self.ocp: LibrationOCP | None = None
        self._key = None
        self._sim = None
        self.reset()

    # ------------------------------------------------------------------ bookkeeping

    def reset(self):
        """Forget the plan and the counters (a new run)."""
        self.plan: OCPSolution | None = None
        self._last_good: OCPSolution | None = None
        self._s = 0.0
        self._u_last = None
        self._periods = 0
        self._fallback_orbit = False
        self.n_solves = 0
        self.n_failures = 0
        self.n_fallback_periods = 0
        self.n_periods = 0
        self.solves: list[SolveRecord] = []

    @property
    def name(self) -> str:
        return f"strategy 3 (w_E={self.deorbit_weight:g}, N={self.n_nodes})"

    def summary(self) -> dict:
        walls = [r.wall for r in self.solves]
        return {"deorbit_weight": self.deorbit_weight, "n_nodes": self.n_nodes,
                "gains": list(self.gains), "warm_start": self.warm_start,
                "current_representation": "piecewise constant on Gauss-weight cells",
                "dipole": None if self.ocp is None else vars(self.ocp.dipole),
                "n_solves": self.n_solves, "n_failures": self.n_failures,
                "n_fallback_periods": self.n_fallback_periods, "n_periods": self.n_periods,
                "solve_wall_median": float(np.median(walls)) if walls else None,
                "solve_wall_max": float(np.max(walls)) if walls else None,
                "solve_wall_total": float(np.sum(walls)) if walls else 0.0}

    def _dipole_for(self, env: Environment) -> Dipole:
        if self.dipole_choice is None:
            return Dipole.from_environment(env)
        if isinstance(self.dipole_choice, str):
            if self.dipole_choice != "paper":
                raise ValueError(f"dipole = {self.dipole_choice!r}; valid: None, 'paper' "
                                 "or a Dipole")
            return Dipole.paper()
        return self.dipole_choice

    def _ensure_problem(self, sim):
        if sim.n != 1:
            raise ValueError(f"OptimalStrategy drives one system; the simulator has {sim.n} "
                             "(use one Simulator per system)")
        env, system = sim.environments[0], sim.systems[0]
        key = (env, system)
        if self.ocp is None or self._key != key:
            self.ocp = LibrationOCP(self.n_nodes, self.horizon, self.max_current,
                                    self._dipole_for(env), system, time_limit=self.time_limit)
            self._key = key

    def attach(self, simulator):
        """Give ``predict`` the simulator whose state it controls (the documented accessor:
        the OCP needs the orbit elements, the time and the field model beyond the
        observation). Returns self."""
        self._ensure_problem(simulator)
        self._sim = simulator
        return self

    # ------------------------------------------------------------------ control

    def _solve(self, sim):
        x0 = sim_nondimensional_state(sim)
        ctx = horizon_context(sim, self.ocp.dipole, self.deorbit_weight)
        warm = self._last_good if self.warm_start else None
        try:
            sol = self.ocp.solve(x0, ctx, warm=warm)
            ok, status, wall = sol.success, sol.status, sol.wall
            iters, cost = sol.iterations, sol.cost
        except Exception as exc:  # noqa: BLE001 - any solver error falls back
            sol, ok, status, wall, iters, cost = None, False, f"error: {exc!r}", math.nan, -1, \
                math.nan
        self.n_solves += 1
        day = float(sim.time[0]) / 86400.0
        self.solves.append(SolveRecord(day, status, ok, wall, iters, cost))
        if ok:
            self.plan = sol
            self._last_good = sol
            self._fallback_orbit = False
        else:
            self.n_failures += 1
            self.plan = None
            self._fallback_orbit = True
            log.warning("strategy 3: solve failed at day %.3f (%s); falling back to %s for "
                        "this orbit (%d failures so far)", day, status, self.fallback.name,
                        self.n_failures)

    def __call__(self, sim) -> np.ndarray:
        """The current [A] for the next control period, shape (1,)."""
        self._ensure_problem(sim)
        u = float(sim.argument_of_latitude[0])
        if self._u_last is not None:
            du = (u - self._u_last + math.pi) % TWO_PI - math.pi
            self._s += du
        self._u_last = u
        self._periods += 1
        self.n_periods += 1
        if (self.plan is None and not self._fallback_orbit) or self._s >= self.horizon \
                or self._periods > self.max_periods:
            self._s = 0.0
            self._periods = 1
            self._solve(sim)
        if self.plan is None:
            self.n_fallback_periods += 1
            lib = sim.libration[0]
            b = sim.switch_terms[0]
            cur = self.fallback.current_from(lib[0], lib[1], lib[2], lib[3],
                                             float(sim.emf[0]), b[0], b[1])
            return np.array([float(np.clip(cur, -self.max_current, self.max_current))])
        i_ref, x_ref = self.ocp.reference(self.plan, self._s)
        x = sim_nondimensional_state(sim)
        q = sim_control_gain(sim, sim.systems[0])
        return np.array([tracking_current(x, x_ref, i_ref, q, self.gains, self.max_current)])

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        """SB3-style: observation (n_obs,) or (1, n_obs) -> (action, state).

        The action is the current over I_max, in [-1, 1]. Needs :meth:`attach` first;
        the state is read from the attached simulator (the observation's angles are
        checked against it, to catch a policy attached to the wrong simulator).
        """
        if self._sim is None:
            raise RuntimeError("OptimalStrategy.predict needs the simulator: call "
                               "strategy.attach(simulator) first")
        o = np.asarray(observation, dtype=np.float64)
        batch = np.atleast_2d(o)
        if batch.shape[0] != 1:
            raise ValueError(f"OptimalStrategy.predict takes one observation, got "
                             f"{batch.shape[0]}")
        theta = batch[0, obs_layout.INDEX["theta"]] * obs_layout.ANGLE_SCALE
        if abs(theta - float(self._sim.libration[0, 0])) > 1e-3:
            raise ValueError("the observation does not match the attached simulator's state")
        current = float(self(self._sim)[0])
        action = np.array([current / self.max_current], dtype=np.float32)
        return (action if o.ndim == 1 else action[None, :]), state
