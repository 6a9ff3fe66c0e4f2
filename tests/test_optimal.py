"""Strategy 3 (baselines/optimal/): the LG pseudospectral OCP (fast and legacy solvers,
compiled and uncompiled), the tracking law, the fallback, the batched controller, argument
validation and short closed-loop runs.

Independent references: the simulator's own dipole field (its kernels' degree-1
synthesis), a libration right-hand side written here from MODEL.md (22)-(26) with numpy
vector products, scipy's DOP853 at rtol 1e-10, an analytic derivative for the
differentiation matrix, single-system runs for the batch, and the uncompiled problem for
the compiled one. Tolerances are stated at each assertion. Speed is never asserted here
(`edt-gym benchmark optimal` measures it).
"""

from __future__ import annotations

import math
import tempfile

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from baselines.direct import strategy_2
from baselines.optimal import (
    Dipole,
    LibrationOCP,
    OptimalStrategy,
    codegen,
    control_coefficient,
    dipole_field_hat,
    horizon_context,
    lg_points,
    sim_nondimensional_state,
    torque_terms,
    tracking_current,
)
from edt_gym import Environment, InitialLibration, InitialOrbit, Simulator, TetherSystem
from edt_gym.constants import OMEGA_EARTH, R_EARTH
from edt_gym.observation import observe

pytestmark = pytest.mark.optimal

W_E = 0.4
# The two solvers: the legacy one (single-interval LG, tol 1e-8) and the fast one (25 x 2
# mesh, tol 1e-5 cold and 1e-4 warm; compiled C unless said otherwise).
SOLVERS = {"legacy": {"fast": False}, "fast": {"fast": True}}


# ----------------------------------------------------------------- independent model


def _rhs_independent(s, x, current, ctx, dipole, c_u, w_e=W_E, i_max=0.1):
    """MODEL.md (22)-(26), e = 0, with numpy vector products; the 5th entry is f_F."""
    theta, phi, dth, dph = x[:4]
    inc, u0, lam0, lam_rate, corot = ctx[:5]
    bhat = np.array(dipole_field_hat(u0 + s, inc, lam0 + lam_rate * s,
                                     math.radians(dipole.tilt_deg)))
    et = np.array([math.cos(phi) * math.cos(theta), math.cos(phi) * math.sin(theta),
                   math.sin(phi)])
    d_th = np.array([-math.cos(phi) * math.sin(theta), math.cos(phi) * math.cos(theta), 0.0])
    d_ph = np.array([-math.sin(phi) * math.cos(theta), -math.sin(phi) * math.sin(theta),
                     math.cos(phi)])
    exb = np.cross(et, bhat)
    qth = c_u * current * exb.dot(d_th) / math.cos(phi) ** 2
    qph = c_u * current * exb.dot(d_ph)
    ddth = 2 * (dth + 1) * dph * math.tan(phi) - 3 * math.sin(theta) * math.cos(theta) + qth
    ddph = -((dth + 1) ** 2 + 3 * math.cos(theta) ** 2) * math.sin(phi) * math.cos(phi) + qph
    v = np.array([0.0, 1 - corot * math.cos(inc), corot * math.sin(inc) * math.cos(u0 + s)])
    ratio = np.cross(v / np.linalg.norm(v), bhat).dot(et)  # E_m / E_0
    cost = theta**2 + phi**2 + w_e * (current / i_max) * (-ratio)
    return [dth, dph, ddth, ddph, cost]


def _integrate_piecewise(x0, edges_s, currents, ctx, dipole, c_u, w_e=W_E):
    """DOP853 cell by cell under piecewise-constant currents; returns (states at the
    cell edges, total cost)."""
    y = np.concatenate((np.asarray(x0, float), [0.0]))
    out = [y[:4].copy()]
    for k, cur in enumerate(currents):
        sol = solve_ivp(_rhs_independent, (edges_s[k], edges_s[k + 1]), y,
                        args=(cur, ctx, dipole, c_u, w_e), method="DOP853", rtol=1e-10,
                        atol=1e-12)
        y = sol.y[:, -1]
        out.append(y[:4].copy())
    return np.array(out), float(y[4])


def _integrate_at(x0, edges_s, currents, ctx, dipole, c_u, s_eval):
    """States at s_eval (inside the cells) under the piecewise-constant currents."""
    y = np.concatenate((np.asarray(x0, float), [0.0]))
    res = np.empty((len(s_eval), 4))
    for k, cur in enumerate(currents):
        inside = (s_eval >= edges_s[k]) & (s_eval < edges_s[k + 1])
        sol = solve_ivp(_rhs_independent, (edges_s[k], edges_s[k + 1]), y,
                        args=(cur, ctx, dipole, c_u), method="DOP853", rtol=1e-10,
                        atol=1e-12, dense_output=True)
        if inside.any():
            res[inside] = sol.sol(s_eval[inside])[:4].T
        y = sol.y[:, -1]
    return res


@pytest.fixture(scope="module")
def sim44():
    return Simulator(orbit=InitialOrbit(inclination_deg=44.0))


@pytest.fixture(scope="module", params=sorted(SOLVERS))
def ocp_orbit(request):
    """One orbit, N = 50 (the strategy's defaults), with each solver; the fast one
    uncompiled (the compiled code is held to it by its own test), so that no test but
    the closed loop's pays the once-per-machine compile."""
    return LibrationOCP(n_nodes=50, compiled=False, **SOLVERS[request.param])


@pytest.fixture(scope="module")
def orbit_solution(ocp_orbit, sim44):
    ctx = horizon_context(sim44, ocp_orbit.dipole, W_E)
    x0 = np.array([math.radians(5.0), math.radians(-3.0), 0.05, -0.02])
    sol = ocp_orbit.solve(x0, ctx)
    assert sol.success, sol.status
    return sol


# ----------------------------------------------------------------- dipole


def test_dipole_formula_matches_the_simulators_dipole_field():
    """Eq. (20) against the kernels' synthesis of the same dipole (field_model='dipole'):
    relative difference below 1e-9 along a stretch of orbit with a nonzero RAAN."""
    env = Environment(field_model="dipole")
    sim = Simulator(orbit=InitialOrbit(inclination_deg=65.0, raan_deg=40.0), environment=env)
    dip = Dipole.from_environment(env)
    for k in range(40):
        sim.step(0.0)
        if k % 4:
            continue
        lam = (math.radians(dip.pole_longitude_deg) + OMEGA_EARTH * sim.time[0]
               - sim.raan[0])
        r = sim.altitude[0] + R_EARTH
        b = np.array(dipole_field_hat(sim.argument_of_latitude[0], sim.inclination[0], lam,
                                      math.radians(dip.tilt_deg))) * dip.moment / r**3
        got = sim.field_orbital[0]
        assert np.linalg.norm(b - got) <= 1e-9 * np.linalg.norm(got)


def test_igrf_dipole_at_the_epoch():
    """IGRF-13 degree 1 at 2024.0, by hand from the published 2020 coefficients and
    secular variation (g10 = -29404.8 + 4 * 5.7, g11 = -1450.9 + 4 * 7.4, h11 = 4652.5 -
    4 * 25.9 nT): tilt, pole longitude within 0.01 deg, mu_m = B0 (6371.2 km)^3 within
    1e-4 relative."""
    g10, g11, h11 = -29404.8 + 4 * 5.7, -1450.9 + 4 * 7.4, 4652.5 + 4 * -25.9
    b0 = math.sqrt(g10**2 + g11**2 + h11**2)
    dip = Dipole.from_environment(Environment())
    assert dip.tilt_deg == pytest.approx(math.degrees(math.acos(-g10 / b0)), abs=0.01)
    assert dip.pole_longitude_deg == pytest.approx(
        math.degrees(math.atan2(-h11, -g11)) % 360, abs=0.01)
    assert dip.moment == pytest.approx(b0 * 1e-9 * 6371.2e3**3, rel=1e-4)
    assert Dipole.paper() == Dipole(11.7, 256.0, 8.0e15)
    # C_u about 8.8 per ampere with the paper's moment (MODEL.md section 9).
    assert control_coefficient(TetherSystem(), 8.0e15) == pytest.approx(8.84, abs=0.05)


# ----------------------------------------------------------------- transcription


def test_differentiation_matrix_is_exact_on_polynomials():
    """D differentiates a degree-N polynomial exactly (to 1e-9) at the LG points."""
    n = 20
    tau, w, dmat, edges = lg_points(n)
    pts = np.concatenate(([-1.0], tau))
    poly = np.polynomial.Chebyshev.basis(n) + 0.3 * np.polynomial.Chebyshev.basis(3)
    assert np.max(np.abs(dmat @ poly(pts) - poly.deriv()(tau))) < 1e-9
    assert w.sum() == pytest.approx(2.0, abs=1e-13)
    assert np.all((edges[:-1] < tau) & (tau < edges[1:]))  # each node inside its cell


@pytest.mark.parametrize("solver", sorted(SOLVERS))
def test_short_horizon_converges_and_beats_constant_currents(sim44, solver):
    """A quarter orbit with N = 20 (fast: 10 intervals of 2, uncompiled): IPOPT converges;
    the collocation residual is below 1e-5 (the fast solver's tolerance; the legacy one
    reaches 1e-6); the optimal cost (collocated, and re-integrated by DOP853 under the
    piecewise constant current) is below that of zero current and of the best of 21
    constant currents in [-I_max, I_max], each integrated by DOP853. The start (25, 15
    deg) swings enough for the optimum to beat the best constant by about 0.006; from
    (10, 5 deg) a constant 0.1 A is within 2e-5 of it, below the meshes' discretisation
    error, and the comparison would test nothing."""
    ocp = LibrationOCP(n_nodes=20, horizon=math.pi / 2, compiled=False, **SOLVERS[solver])
    ctx = horizon_context(sim44, ocp.dipole, W_E)
    x0 = np.array([math.radians(25.0), math.radians(15.0), 0.0, 0.0])
    sol = ocp.solve(x0, ctx)
    assert sol.success, sol.status
    assert ocp.residual(sol) < (1e-6 if solver == "legacy" else 1e-5)
    edges_s = (ocp.edges + 1.0) * ocp.horizon / 2.0
    _, cost_reint = _integrate_piecewise(x0, edges_s, sol.currents, ctx, ocp.dipole, ocp.c_u)
    constant = []
    for cur in np.linspace(-0.1, 0.1, 21):
        _, c = _integrate_piecewise(x0, [0.0, ocp.horizon], [cur], ctx, ocp.dipole, ocp.c_u)
        constant.append(c)
    zero = constant[10]
    assert sol.cost < zero and sol.cost < min(constant) - 0.003
    assert cost_reint < min(constant) - 0.003
    # The collocated cost is the quadrature of the re-integrated one (within 2 %).
    assert sol.cost == pytest.approx(cost_reint, rel=0.02, abs=0.01)


def test_reference_reintegrates_to_the_collocated_states(ocp_orbit, orbit_solution):
    """One orbit, N = 50, each solver: DOP853 under the piecewise-constant current stays
    within 0.5 deg of the collocated angles at every LG node (MODEL.md: about 0.1-0.2 deg),
    and the end state within 0.5 deg of the quadrature's."""
    sol, ocp = orbit_solution, ocp_orbit
    assert ocp.residual(sol) < 1e-5
    edges_s = (ocp.edges + 1.0) * ocp.horizon / 2.0
    at_nodes = _integrate_at(sol.x0, edges_s, sol.currents, sol.context, ocp.dipole, ocp.c_u,
                             ocp.s_nodes)
    err = np.degrees(np.max(np.abs(at_nodes[:, :2] - sol.states[1:, :2])))
    assert err < 0.5, f"max angle error {err:.3f} deg"
    ends, _ = _integrate_piecewise(sol.x0, edges_s, sol.currents, sol.context, ocp.dipole,
                                   ocp.c_u)
    assert np.degrees(np.max(np.abs(ends[-1, :2] - sol.end_state[:2]))) < 0.5
    # The reference between nodes: the current is the node's cell value.
    for k in (0, 17, 49):
        i_ref, x_ref = ocp.reference(sol, float(ocp.s_nodes[k]))
        assert i_ref == sol.currents[k]
        np.testing.assert_allclose(x_ref, sol.states[k + 1], atol=1e-12)


# ----------------------------------------------------------------- tracking law


def _tracking_run(ocp, sol, x_start, gains, sign=1.0):
    """Zero-order hold every 2 pi / 95 (a 60 s period) on the OCP model, the tracking law
    with q from the same dipole model and no clipping (I_max = 10 A in the law), so that
    the test sees the law itself; returns the tracking errors at the hold instants."""
    n_hold = 95
    s_grid = np.linspace(0.0, ocp.horizon, n_hold + 1)
    x = np.asarray(x_start, float)
    errs = []
    tilt = math.radians(ocp.dipole.tilt_deg)
    inc, u0, lam0, lam_rate = sol.context[:4]
    for k in range(n_hold):
        s = s_grid[k]
        i_ref, x_ref = ocp.reference(sol, s)
        bhat = dipole_field_hat(u0 + s, inc, lam0 + lam_rate * s, tilt)
        b_th, b_ph = torque_terms(x[0], x[1], bhat)
        q = (ocp.c_u * b_th / math.cos(x[1]) ** 2, ocp.c_u * b_ph)
        cur = tracking_current(x, x_ref, i_ref, q, (sign * gains[0], sign * gains[1]), 10.0)
        errs.append(x - x_ref)
        y = solve_ivp(_rhs_independent, (s, s_grid[k + 1]), np.concatenate((x, [0.0])),
                      args=(cur, sol.context, ocp.dipole, ocp.c_u), method="DOP853",
                      rtol=1e-9, atol=1e-11).y[:, -1]
        x = y[:4]
    return np.array(errs)


def test_tracking_law_shrinks_a_perturbed_error(ocp_orbit, orbit_solution):
    """Start 3 deg off in pitch and roll; over one orbit the RMS tracking error of the
    last half orbit with the law (gains 0.5, negative feedback) is below 0.8 of that with
    the reference current alone, and the paper's printed sign (positive feedback) does
    worse than the negative one."""
    sol = orbit_solution
    x_pert = sol.x0 + np.array([math.radians(3.0), math.radians(3.0), 0.0, 0.0])
    open_loop = _tracking_run(ocp_orbit, sol, x_pert, (0.0, 0.0))
    closed = _tracking_run(ocp_orbit, sol, x_pert, (0.5, 0.5))
    wrong = _tracking_run(ocp_orbit, sol, x_pert, (0.5, 0.5), sign=-1.0)

    def rms(e):
        return float(np.sqrt(np.mean(e[len(e) // 2:, :2] ** 2)))

    assert rms(closed) < 0.8 * rms(open_loop), (rms(closed), rms(open_loop))
    assert rms(wrong) > rms(closed)


def test_tracking_current_formula():
    """Hand-computed values of (29)-(31): sign, the q cut-off and the clip."""
    x = np.array([0.1, -0.2, 0.0, 0.3])
    ref = np.zeros(4)
    # I_theta = -(0.1*0.1 + 0.1*0)/2 = -0.005; I_phi = -(0.1*-0.2 + 0.1*0.3)/4 = -0.0025
    assert tracking_current(x, ref, 0.05, (2.0, 4.0), (0.1, 0.1), 0.1) == pytest.approx(0.0425)
    # |q_phi| below the cut-off: only I_theta
    assert tracking_current(x, ref, 0.05, (2.0, 1e-3), (0.1, 0.1), 0.1) == pytest.approx(0.045)
    assert tracking_current(x, ref, 0.1, (-0.6, 4.0), (1.0, 1.0), 0.1) == 0.1


# ----------------------------------------------------------------- strategy


def test_forced_solver_failure_falls_back_and_the_run_continues(monkeypatch):
    """Every solve forced to fail (an exception, then IPOPT's time limit): the
    strategy uses strategy 2's switch for those orbits, counts them, and the run goes on;
    once the solver works again the reference is used."""
    sim = Simulator(orbit=InitialOrbit(inclination_deg=44.0))
    strat = OptimalStrategy(n_nodes=12, compiled=False)
    strat.attach(sim)

    def broken(*args, **kwargs):
        raise RuntimeError("forced failure")

    monkeypatch.setattr(strat.ocp, "solve", broken)
    s2 = strategy_2(18.0)
    for _ in range(120):  # more than one orbit: a second solve is attempted
        cur = strat(sim)[0]
        lib, b = sim.libration[0], sim.switch_terms[0]
        assert cur == s2.current_from(lib[0], lib[1], lib[2], lib[3], sim.emf[0], b[0], b[1])
        sim.step(cur)
    assert strat.n_failures == 2 and strat.n_fallback_periods == 120
    monkeypatch.undo()
    for _ in range(100):
        sim.step(strat(sim)[0])
    assert strat.n_solves == 3 and strat.n_failures == 2
    assert strat.plan is not None

    # A time limit no solve can meet: wall-clock for the legacy solver, CPU for the fast.
    for fast, clock in ((False, "WallTime"), (True, "CpuTime")):
        timed = OptimalStrategy(n_nodes=50, time_limit=1e-4, warm_start=False, fast=fast,
                                compiled=False)
        sim2 = Simulator(orbit=InitialOrbit(inclination_deg=44.0))
        res = sim2.run_deorbit(timed, max_days=0.1, progress=False)
        assert timed.n_failures >= 1 and timed.n_fallback_periods == timed.n_periods
        assert clock in timed.solves[0].status
        assert res.days_simulated[0] == pytest.approx(0.1, abs=1e-3)


@pytest.mark.slow
def test_two_day_closed_loop_is_stable_and_deorbits():
    """Two days at 44 deg with the defaults (w_E = 0.25, N = 50, the fast solver's
    compiled code, built here on first use: about 40 s once per machine): no tumble,
    libration below 60 deg, no solver failure, and the revolution-mean a falls by more
    than 0.3 km between the first and last completed revolutions (the paper's 50 km in
    126 days is 0.4 km/day)."""
    sim = Simulator(orbit=InitialOrbit(inclination_deg=44.0))
    # A generous solver time limit: on a loaded machine the default 2 s can trip, which
    # is the fallback's business (tested above), not this test's.
    strat = OptimalStrategy(time_limit=30.0)
    res = sim.run_deorbit(strat, max_days=2.0, progress=False)
    s = res.summary(0)
    assert not s["tumbled"]
    assert max(s["max_abs_theta_deg"], s["max_abs_phi_deg"]) < 60.0
    assert strat.n_failures == 0 and strat.n_solves >= 30
    a_mean = res.history[0]["a_mean"]
    a_mean = a_mean[np.isfinite(a_mean)]
    assert a_mean[0] - a_mean[-1] > 0.3e3


def test_predict_needs_attach_and_acts_like_the_policy():
    sim = Simulator(orbit=InitialOrbit(inclination_deg=65.0))
    strat = OptimalStrategy(n_nodes=12, compiled=False)
    with pytest.raises(RuntimeError, match="attach"):
        strat.predict(np.zeros(14, dtype=np.float32))
    strat.attach(sim)
    twin = OptimalStrategy(n_nodes=12, compiled=False)
    for _ in range(5):
        obs = observe(sim)[0]
        action, state = strat.predict(obs)
        assert action.shape == (1,) and action.dtype == np.float32 and state is None
        assert abs(action[0]) <= 1.0
        assert action[0] == pytest.approx(twin(sim)[0] / 0.1, abs=1e-6)
        sim.step(float(action[0]) * 0.1)
    assert sim_nondimensional_state(sim).shape == (4,)


# ----------------------------------------------------------------- compiled code


def test_compiled_and_uncompiled_solvers_give_the_same_optimum(tmp_path, monkeypatch, sim44):
    """The NLP's functions compiled to C (model constants, horizon and I_max as
    parameters) against CasADi's virtual machine on the constant-folded problem, same mesh
    (2 intervals of 4 nodes, half an orbit) and IPOPT options, on fixed inputs: a cold
    solve and a warm one from it. Both take the same IPOPT path, so the optimum agrees to
    far below the solver's tolerance: cost within 1e-8 (absolute; costs are about 0.1),
    currents within 1e-7 A, node states within 1e-8 rad. The library lands in the cache
    directory named by EDT_GYM_CACHE_DIR, and a second problem of the same shape with
    another dipole and horizon reuses it without compiling."""
    monkeypatch.setenv(codegen.CACHE_ENV, str(tmp_path))
    shape = {"n_nodes": 8, "n_intervals": 2, "horizon": math.pi, "fast": True}
    compiled = LibrationOCP(compiled=True, **shape)
    plain = LibrationOCP(compiled=False, **shape)
    assert compiled.compiled and not plain.compiled
    libraries = list((tmp_path / "casadi").glob("*.so"))
    assert len(libraries) == 1
    ctx = horizon_context(sim44, compiled.dipole, W_E)
    x0 = np.array([math.radians(8.0), math.radians(-4.0), 0.03, 0.05])
    first = [ocp.solve(x0, ctx) for ocp in (compiled, plain)]
    x1 = first[0].end_state
    ctx1 = ctx.copy()
    ctx1[2] += 0.2
    second = [ocp.solve(x1, ctx1, warm=sol) for ocp, sol in zip((compiled, plain), first)]
    for a, b in (first, second):
        assert a.success and b.success, (a.status, b.status)
        assert a.cost == pytest.approx(b.cost, abs=1e-8)
        np.testing.assert_allclose(a.currents, b.currents, atol=1e-7)
        np.testing.assert_allclose(a.states, b.states, atol=1e-8)
    stamp = libraries[0].stat().st_mtime_ns
    other = LibrationOCP(compiled=True, dipole=Dipole.paper(), **dict(shape, horizon=2.0))
    assert other.compiled
    assert list((tmp_path / "casadi").glob("*.so")) == libraries
    assert libraries[0].stat().st_mtime_ns == stamp


def test_cache_directory_falls_back_when_unwritable(tmp_path, monkeypatch):
    """A cache location that cannot be created (under a regular file) falls back to a
    directory of this user's under the system's temporary directory; the package
    directory is never used."""
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv(codegen.CACHE_ENV, str(blocker / "cache"))
    where = codegen.cache_dir()
    assert where.is_dir() and str(where).startswith(tempfile.gettempdir())
    assert "baselines" not in where.parts


# ----------------------------------------------------------------- batch


def _pair():
    return [InitialOrbit(inclination_deg=44.0), InitialOrbit(inclination_deg=65.0)]


def test_batch_matches_single_system_runs():
    """A simulator of two systems (44 and 65 deg, different starting libration) under one
    strategy flies, system by system, the currents of two single-system runs (within
    1e-9 A) over 130 control periods, which include each system's second solve."""
    libs = [InitialLibration(pitch_deg=3.0), InitialLibration(roll_deg=-4.0)]
    batch = Simulator(orbit=_pair(), libration=libs)
    singles = [Simulator(orbit=o, libration=lib) for o, lib in zip(_pair(), libs)]
    strat = OptimalStrategy(compiled=False)
    twins = [OptimalStrategy(compiled=False) for _ in singles]
    for _ in range(130):
        cur = strat(batch)
        assert cur.shape == (2,)
        for k, (sim, twin) in enumerate(zip(singles, twins)):
            one = twin(sim)
            assert one.shape == (1,)
            assert cur[k] == pytest.approx(one[0], abs=1e-9)
            sim.step(one)
        batch.step(cur)
    assert strat.n_solves == sum(t.n_solves for t in twins) == 4
    assert strat.summary()["systems"] == 2
    assert [p["n_solves"] for p in strat.summary()["per_system"]] == [2, 2]


def test_finished_systems_get_no_solve_and_no_current():
    """Of two systems, one starts 1 km above the goal (osculating a at u = 0, the top of
    its J2 swing of +-4.6 km, so its mean a is already below): it finishes after its first
    revolution (both goal definitions) and from then on gets no solve and zero current,
    while the other keeps being controlled."""
    orbits = [InitialOrbit(altitude=451.0e3, inclination_deg=44.0),
              InitialOrbit(inclination_deg=44.0)]
    sim = Simulator(orbit=orbits)
    strat = OptimalStrategy(compiled=False)
    seen = []

    def policy(s):
        cur = strat(s)
        seen.append((s.running.copy(), cur.copy()))
        return cur

    sim.run_deorbit(policy, max_days=0.3, progress=False)
    per = strat.summary()["per_system"]
    finished = [k for k, (running, _) in enumerate(seen) if not running[0]]
    assert finished, "the low system never finished"
    assert all(seen[k][1][0] == 0.0 for k in finished)
    assert per[0]["n_solves"] <= 2 < per[1]["n_solves"]
    assert per[0]["n_periods"] == finished[0]
    with pytest.raises(ValueError, match="one system"):
        strat.attach(sim).predict(np.zeros(14, dtype=np.float32))


# ----------------------------------------------------------------- validation


@pytest.mark.parametrize("name, value", [
    ("max_current", math.inf), ("max_current", 0.0), ("max_current", -0.1),
    ("max_current", math.nan), ("horizon", 0.0), ("horizon", -1.0), ("horizon", math.inf),
    ("max_periods", 0), ("max_periods", 1.5), ("max_periods", True),
    ("time_limit", 0.0), ("time_limit", -2.0), ("time_limit", math.nan),
    ("n_nodes", 3), ("n_nodes", 50.5), ("n_nodes", "50"),
    ("gains", (math.nan, 0.1)), ("gains", (0.1,)), ("gains", (0.1, math.inf)),
    ("gains", "ab"), ("fallback", "strategy2"), ("fallback", object()),
    ("dipole", "igrf"), ("dipole", 3), ("deorbit_weight", -0.1), ("deorbit_weight", 100.0),
    ("deorbit_weight", math.nan), ("n_intervals", 3), ("n_intervals", 0),
])
def test_arguments_are_validated(name, value):
    """Each bad argument raises ValueError naming the argument and its valid range,
    before anything is built."""
    with pytest.raises(ValueError, match=name) as info:
        OptimalStrategy(**{name: value})
    assert "valid" in str(info.value)


def test_valid_edge_arguments_are_accepted():
    OptimalStrategy(max_periods=1, n_nodes=4, gains=(0.0, 0.0), dipole="paper",
                    fallback=strategy_2(12.0), deorbit_weight=0.0, n_intervals=2,
                    time_limit=0.5, horizon=1.0)


def test_strategy_pickles_as_its_settings():
    """A used strategy pickles (e.g. into a Ray task) as its settings: the copy has no
    plan or counters, and from a fresh simulator flies the original's first currents."""
    import pickle

    strat = OptimalStrategy(deorbit_weight=0.3, compiled=False)
    first = strat(Simulator())
    copy = pickle.loads(pickle.dumps(strat))
    assert copy.deorbit_weight == 0.3 and copy.n_solves == 0 and copy.plan is None
    assert copy(Simulator())[0] == pytest.approx(first[0], abs=1e-12)
