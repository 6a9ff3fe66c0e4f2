"""Problem (23)-(28) on one horizon, LG-transcribed (:mod:`baselines.optimal.lg`) and solved
by IPOPT through CasADi.

Find x(s), I(s) on the horizon minimising J = integral of f_F ds subject to the
non-dimensional libration model (:mod:`baselines.optimal.model`), |I| <= I_max and
|theta|, |phi| <= angle_bound at the nodes. The cost integrand is
:func:`edt_gym.performance.performance_integrand`, the function the env's reward shares.
The initial state is a parameter (not a variable); a mesh of K intervals of M nodes has
5 K M + 4 (K - 1) variables and 4 K M + 4 (K - 1) equality constraints.

Two solvers, one class:

- ``fast=False``, the solver strategy 3 was first run with: the paper's single-interval
  LG method (K = 1, N = 50), the model's constants folded into CasADi's expression graph,
  evaluated by CasADi's virtual machine, IPOPT at tol 1e-8. Its KKT matrix is dense
  (the differentiation matrix couples all 50 nodes), so each IPOPT iteration factorises a
  dense 450 x 450 system: 0.06-0.1 s a solve.
- ``fast=True``: the same 50 nodes as K = 25 intervals of 2 (the KKT matrix becomes
  block-sparse), the NLP's functions compiled to C (:mod:`baselines.optimal.codegen`) with
  the model constants, the horizon and I_max as parameters (so one library serves every
  dipole, system and horizon of that mesh shape), and IPOPT at tol 1e-5 for a cold solve
  and 1e-4 for a warm one, warm-started 1e-3 off the bounds. The tolerance is what the
  tracking law can use: 1e-4 rad is far below its errors of degrees.
"""

from __future__ import annotations

import ctypes
import logging
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np

from baselines.optimal import codegen
from baselines.optimal.dipole import Dipole
from baselines.optimal.lg import Mesh, lagrange_eval
from baselines.optimal.model import N_CTX, control_coefficient, model_terms, model_terms_sc
from edt_gym.params import Environment, TetherSystem

log = logging.getLogger(__name__)

TWO_PI = 2.0 * math.pi
DEFAULT_NODES = 50
SUCCESS_STATUSES = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
FAST_NODES_PER_INTERVAL = 2
"""The fast solver's default mesh: as many intervals as leave at least this many nodes each
(50 nodes: 25 x 2). Measured against the legacy solver over 16 random starts at 44 deg
(w_E = 0.25): 25 x 2 deorbits 0.57 % sooner on average (sd 0.19 %), 10 x 5 0.80 % later
(sd 0.32 %), and 25 x 2 solves 14 % faster (6.3 against 7.1 ms); both re-integrate to
within 0.25 deg of their collocated angles, as the legacy mesh does."""

# IPOPT settings. LEGACY_* are the ones strategy 3's first results were made with.
LEGACY_OPTIONS = {"tol": 1e-8, "mu_strategy": "adaptive"}
LEGACY_WARM = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-6,
               "warm_start_mult_bound_push": 1e-6, "warm_start_slack_bound_push": 1e-6,
               "mu_init": 1e-4}
# MUMPS's scaling is left out: on recorded closed-loop problems the iterates are the same
# to 1e-8 without it, and each solve about 10 % cheaper.
FAST_OPTIONS = {"tol": 1e-5, "mu_strategy": "adaptive", "mumps_permuting_scaling": 0,
                "mumps_scaling": 0}
# A push of 1e-3 keeps the warm start off the bounds the bang-bang current sits on, which
# IPOPT leaves faster than from 1e-6 (8-9 iterations against 13 on recorded solves).
# Warm solves stop at tol 1e-4: collocation residuals and the other KKT errors below
# 1e-4 (rad, rad per rad of u), far below the tracking law's errors of degrees; 8.2
# iterations on average against 9.6 at 1e-5 on recorded closed-loop problems, costs the
# same within 1e-4 (median). Cold solves (a run's first) keep 1e-5.
FAST_WARM = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-3,
             "warm_start_mult_bound_push": 1e-3, "warm_start_slack_bound_push": 1e-3,
             "mu_init": 1e-4, "tol": 1e-4}

N_MODEL = 5  # parametric problems: sin(beta_m), cos(beta_m), C_u, I_max, horizon


def default_intervals(n_nodes: int, fast: bool) -> int:
    """K for N nodes: 1 for the legacy solver; for the fast one the largest divisor of N
    that leaves at least FAST_NODES_PER_INTERVAL nodes per interval (1 if none)."""
    if not fast:
        return 1
    for k in range(n_nodes // FAST_NODES_PER_INTERVAL, 0, -1):
        if n_nodes % k == 0:
            return k
    return 1


def limit_blas_threads(n: int = 1) -> bool:
    """Set the thread count of the OpenBLAS bundled with CasADi (MUMPS's BLAS).

    On these small KKT systems threads cost more than they give (measured: 0.096 s a
    solve with two threads against 0.076 s with one), and campaign workers already fill
    the cores. Returns False if the library or its symbol is not found.
    """
    import casadi as ca

    path = os.path.join(os.path.dirname(ca.__file__), "libcasadi-tp-openblas.so")
    try:
        ctypes.CDLL(path).openblas_set_num_threads(int(n))
    except (OSError, AttributeError):
        return False
    return True


@dataclass
class OCPSolution:
    """One horizon's solution. ``states`` (N+1, 4): the initial state, then the states at
    the N LG nodes in order; ``currents`` (N,) [A] at the nodes; ``interval_states``
    (K, M+1, 4): each interval's initial state and its M nodes (the collocation
    polynomials' data)."""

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
    interval_states: np.ndarray = field(repr=False, default=None)
    primal: np.ndarray = field(repr=False, default=None)
    lam_x: np.ndarray = field(repr=False, default=None)
    lam_g: np.ndarray = field(repr=False, default=None)


# Solvers of parametric problems, shared by every LibrationOCP of the same shape and
# options in this process: building one costs about a second.
_SHARED: dict = {}


class LibrationOCP:
    """Problem (23)-(28) on one horizon, LG-transcribed, solved by IPOPT.

    n_nodes: N, the LG nodes over the horizon; horizon: its length in argument of latitude
    [rad]; max_current: I_max [A]; dipole and system fix the model; angle_bound [rad]
    bounds theta and phi at the nodes (away from the roll singularity); time_limit [s] is
    IPOPT's limit per solve, on CPU time for the fast solver and on wall-clock time for the
    legacy one. w_E and the frozen orbit are parameters of
    :meth:`solve` (through ``context``), so one problem serves a whole run.

    fast: the fast solver (module docstring); False is the legacy one. n_intervals: K
    (default :func:`default_intervals`); compiled: generate and compile C for the NLP's
    functions (default: fast). tol (both solves), ipopt_options (both) and warm_options
    (warm solves) override IPOPT settings.
    """

    def __init__(self, n_nodes: int = DEFAULT_NODES, horizon: float = TWO_PI,
                 max_current: float = 0.1, dipole: Dipole | None = None,
                 system: TetherSystem | None = None, angle_bound: float = 1.4,
                 time_limit: float = 2.0, max_iter: int = 300, tol: float | None = None,
                 ipopt_options: dict | None = None, *, fast: bool = True,
                 n_intervals: int | None = None, compiled: bool | None = None,
                 warm_options: dict | None = None):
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
        self.fast = bool(fast)
        k = default_intervals(self.n, self.fast) if n_intervals is None else int(n_intervals)
        if k < 1 or self.n % k:
            raise ValueError(f"n_intervals = {n_intervals!r} does not divide n_nodes = "
                             f"{self.n}; valid: a divisor of n_nodes")
        self.mesh = Mesh(k, self.n // k, self.horizon)
        self.compiled = self.fast if compiled is None else bool(compiled)
        self.parametric = self.compiled
        # The mesh's arrays under the names the single-interval code used.
        self.tau, self.weights, self.dmat = self.mesh.tau, self.mesh.weights, self.mesh.dmat
        self.edges, self.points, self.bary = self.mesh.edges, self.mesh.points, self.mesh.bary
        self.s_nodes = self.mesh.s_nodes
        self._model = np.array([math.sin(self.tilt), math.cos(self.tilt), self.c_u,
                                self.max_current, self.horizon])
        limit_blas_threads(1)

        # The fast solver's limit is on CPU time: on a loaded machine a wall-clock limit
        # trips on other processes' work and sends orbits to the fallback, so that the
        # results would depend on the load. The legacy solver keeps its wall-clock limit.
        clock = "max_cpu_time" if self.fast else "max_wall_time"
        base = {"print_level": 0, "sb": "yes", "max_iter": int(max_iter),
                clock: self.time_limit, **(FAST_OPTIONS if self.fast else LEGACY_OPTIONS)}
        base.update(ipopt_options or {})
        warm = {**base, **(FAST_WARM if self.fast else LEGACY_WARM), **(ipopt_options or {}),
                **(warm_options or {})}
        if tol is not None:  # the caller's tolerance holds for cold and warm solves alike
            base["tol"] = warm["tol"] = float(tol)
        self.ipopt_options, self.ipopt_warm_options = base, warm
        key = None
        if self.parametric:
            key = (self.mesh.shape, self.compiled, repr(sorted(base.items())),
                   repr(sorted(warm.items())))
        if key is not None and key in _SHARED:
            self._nlp, self._g_fun, self._f_fun, self._solver_cold, self._solver_warm_fn = \
                _SHARED[key]
        else:
            self._build(ca)
            self._make_solvers(ca, base, warm)
            if key is not None:
                _SHARED[key] = (self._nlp, self._g_fun, self._f_fun, self._solver_cold,
                                self._solver_warm_fn)
        self._bounds()

    # ------------------------------------------------------------------ build

    def _build(self, ca):
        mesh = self.mesh
        n_int, m = mesh.shape
        n = self.n
        xs = ca.SX.sym("x", 4, n)          # states at the LG nodes
        us = ca.SX.sym("u", n)             # I / I_max at the nodes
        bs = ca.SX.sym("b", 4, n_int - 1)  # initial states of intervals 2..K
        if self.parametric:
            p = ca.SX.sym("p", 4 + N_CTX + N_MODEL)
            sin_b, cos_b, c_u, i_max, horizon = (p[4 + N_CTX + k] for k in range(N_MODEL))
            h = horizon / n_int
            half = h / 2.0
            s_nodes = [h * float(j + (t + 1.0) / 2.0) for j in range(n_int) for t in mesh.tau]
        else:
            p = ca.SX.sym("p", 4 + N_CTX)
            sin_b, cos_b = math.sin(self.tilt), math.cos(self.tilt)
            c_u, i_max = self.c_u, self.max_current
            half = mesh.interval_length / 2.0
            s_nodes = [float(s) for s in mesh.s_nodes]
        x0 = p[:4]
        ctx = [p[4 + k] for k in range(N_CTX)]
        dmat_t = ca.DM(self.dmat.T)
        g_list, cost = [], 0
        for j in range(n_int):
            start = x0 if j == 0 else bs[:, j - 1]
            xall = ca.horzcat(start, xs[:, j * m:(j + 1) * m])   # 4 x (M+1)
            dx = ca.mtimes(xall, dmat_t)                         # 4 x M: sum_i D_ki X_i
            quad = 0
            for k in range(m):
                q = j * m + k
                if self.parametric:
                    f, f_f = model_terms_sc([xs[0, q], xs[1, q], xs[2, q], xs[3, q]],
                                            us[q] * i_max, s_nodes[q], ctx, sin_b, cos_b,
                                            c_u, i_max, ca)
                else:
                    f, f_f = model_terms([xs[0, q], xs[1, q], xs[2, q], xs[3, q]],
                                         us[q] * i_max, s_nodes[q], ctx, self.tilt, c_u,
                                         i_max, ca)
                g_list.append(dx[:, k] - half * ca.vertcat(*f))
                cost = cost + half * float(self.weights[k]) * f_f
                if j < n_int - 1:
                    quad = quad + float(self.weights[k]) * ca.vertcat(*f)
            if j < n_int - 1:
                # The interval's quadrature end state is the next one's initial state.
                g_list.append(bs[:, j] - (start + half * quad))
        z = ca.vertcat(ca.vec(xs), us, ca.vec(bs))
        g = ca.vertcat(*g_list)
        self._nlp = {"x": z, "p": p, "f": cost, "g": g}
        self._g_fun = ca.Function("g", [z, p], [g])
        self._f_fun = ca.Function("f", [z, p], [cost])

    def _make_solvers(self, ca, base, warm):
        opts = {"ipopt": base, "print_time": False, "expand": True}
        warm_opts = {"ipopt": warm, "print_time": False, "expand": True}
        if self.compiled:
            try:
                source = ca.nlpsol("ocp_source", "ipopt", self._nlp, opts)
                library = str(codegen.compiled_library(source))
                lib_opts = {"ipopt": base, "print_time": False}
                self._solver_cold = ca.nlpsol("ocp_cold", "ipopt", library, lib_opts)
                self._solver_warm_fn = ca.nlpsol("ocp_warm", "ipopt", library,
                                                 {"ipopt": warm, "print_time": False})
                return
            except codegen.CompileError as exc:
                log.warning("strategy 3: %s; solving with CasADi's virtual machine instead "
                            "(slower, same problem)", exc)
                self.compiled = False
        self._solver_cold = ca.nlpsol("ocp_cold", "ipopt", self._nlp, opts)
        self._solver_warm_fn = None
        self._warm_opts = warm_opts

    @property
    def _solver_warm(self):
        # Built on the first warm solve (building costs about a second).
        if self._solver_warm_fn is None:
            import casadi as ca

            self._solver_warm_fn = ca.nlpsol("ocp_warm", "ipopt", self._nlp, self._warm_opts)
        return self._solver_warm_fn

    def _bounds(self):
        n, n_int = self.n, self.mesh.n_intervals
        size = 5 * n + 4 * (n_int - 1)
        lbx = np.full(size, -np.inf)
        ubx = np.full(size, np.inf)
        xb = np.reshape(np.arange(4 * n), (n, 4))  # column-major vec: index 4k + row
        bb = 5 * n + np.reshape(np.arange(4 * (n_int - 1)), (n_int - 1, 4))
        for row in (0, 1):
            for idx in (xb[:, row], bb[:, row]):
                lbx[idx] = -self.angle_bound
                ubx[idx] = self.angle_bound
        lbx[4 * n:5 * n] = -1.0
        ubx[4 * n:5 * n] = 1.0
        self._lbx, self._ubx = lbx, ubx

    # ------------------------------------------------------------------ helpers

    @property
    def n_intervals(self) -> int:
        return self.mesh.n_intervals

    def parameters(self, x0, context) -> np.ndarray:
        """The NLP's parameter vector for an initial state and a context."""
        parts = (np.asarray(x0, dtype=float), np.asarray(context, dtype=float))
        if self.parametric:
            parts += (self._model,)
        return np.concatenate(parts)

    def cold_guess(self, x0) -> np.ndarray:
        n, n_int = self.n, self.mesh.n_intervals
        z = np.zeros(5 * n + 4 * (n_int - 1))
        x = np.asarray(x0, dtype=float).copy()
        x[:2] = np.clip(x[:2], -0.9 * self.angle_bound, 0.9 * self.angle_bound)
        z[:4 * n] = np.tile(x, n)
        z[5 * n:] = np.tile(x, n_int - 1)
        return z

    def unpack(self, z):
        """(node states (N, 4), node currents (N,) [A]) of a primal vector."""
        z = np.asarray(z, dtype=float).ravel()
        xs = z[:4 * self.n].reshape(self.n, 4)
        return xs, z[4 * self.n:5 * self.n] * self.max_current

    def interval_starts(self, z, x0) -> np.ndarray:
        """(K, 4) initial states of the intervals: x0, then the primal's boundary states."""
        z = np.asarray(z, dtype=float).ravel()
        rest = z[5 * self.n:].reshape(self.mesh.n_intervals - 1, 4)
        return np.vstack((np.asarray(x0, dtype=float)[None, :], rest))

    def residual(self, solution: OCPSolution) -> float:
        """max |collocation residual| of a solution (the NLP's equality constraints)."""
        p = self.parameters(solution.x0, solution.context)
        return float(np.max(np.abs(np.asarray(self._g_fun(solution.primal, p)))))

    def cost_of(self, z, x0, context) -> float:
        return float(self._f_fun(z, self.parameters(x0, context)))

    def cell_index(self, s: float) -> int:
        """The Gauss-weight cell (global node index) containing s (argument of latitude
        since the start)."""
        return self.mesh.locate(s)[2]

    # ------------------------------------------------------------------ solve

    def solve(self, x0, context, warm: OCPSolution | None = None,
              time_limit: float | None = None) -> OCPSolution:
        """Solve from the non-dimensional state x0 = (theta, phi, theta', phi') with the
        frozen orbit ``context`` (:func:`horizon_context`), warm-started from ``warm``
        (its primal and multipliers) when given."""
        x0 = np.asarray(x0, dtype=float)
        context = np.asarray(context, dtype=float)
        p = self.parameters(x0, context)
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
        n_int, m = self.mesh.shape
        starts = self.interval_starts(z, x0)
        last = slice((n_int - 1) * m, n_int * m)
        half = self.mesh.interval_length / 2.0
        fk, _ = model_terms(xs[last].T, cur[last], self.s_nodes[last], context, self.tilt,
                            self.c_u, self.max_current)
        end_state = starts[-1] + half * (np.asarray(fk) @ self.weights)
        interval_states = np.concatenate((starts[:, None, :], xs.reshape(n_int, m, 4)), axis=1)
        ok = status in SUCCESS_STATUSES and bool(np.all(np.isfinite(z)))
        return OCPSolution(states=np.vstack((x0, xs)), currents=cur, end_state=end_state,
                           cost=float(out["f"]), status=status, success=ok,
                           iterations=int(stats.get("iter_count", -1)), wall=wall,
                           context=context, x0=x0, interval_states=interval_states, primal=z,
                           lam_x=np.asarray(out["lam_x"]).ravel(),
                           lam_g=np.asarray(out["lam_g"]).ravel())

    # ------------------------------------------------------------------ reference

    def reference(self, solution: OCPSolution, s: float):
        """(I_ref [A], x_ref (4,)) at s in [0, horizon]: the current piecewise constant on
        the Gauss-weight cells, the states the interval's collocation polynomial."""
        j, tau, cell = self.mesh.locate(s)
        x = lagrange_eval(self.points, self.bary, solution.interval_states[j], tau)
        return float(solution.currents[cell]), x
