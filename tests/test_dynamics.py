"""Equilibrium, time integration, energy conservation and failure handling.

Runs use the project's defaults (24 h as the thesis, N = 5 as the thesis, DOP853 with rtol 1e-9 and
atol 1e-4 m where the thesis used MATLAB's ode45) unless stated; each takes
0.1-0.3 s (assumed modes) or ~1 s (FEM, 40-50 elements). The compiled backend (CyRK + numba) is a core
dependency and is tested unconditionally.

Independent references: :func:`continuum_static` (the static equilibrium of the continuum, by shooting on
its ODE) and ``test_model.ContinuumEnergy`` (the energies of chapter 3 on the continuous field, by quad).
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from test_model import ContinuumEnergy  # tests/ is on sys.path (rootdir conftest)

import sepipe
from sepipe.analysis import metrics
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal import shooting
from sepipe.physics.longitudinal import integrate as integrate_mod
from sepipe.physics.longitudinal.integrate import integrate
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.statics import force_scale, solve_equilibrium
from sepipe.pipeline.api import build_model, initial_state

KM = 1e3
HOUR = 3600.0
DAY = 24 * HOUR


def _run(overrides, n_out=721, backend="scipy"):
    """(model, equilibrium, trajectory) of a 24 h run from the config's initial state (q = 0 at rest)."""
    cfg = sepipe.compose(overrides)
    m = build_model(cfg)
    eq = solve_equilibrium(m)
    mo = linear_modes(m, eq.q, 3)
    q0, v0 = initial_state(cfg, m, eq.q, mo)
    tr = integrate(m, q0, v0, cfg.sim.duration_h * HOUR, n_out, method=cfg.sim.solver, rtol=cfg.sim.rtol,
                   atol_m=cfg.sim.atol_m, backend=backend)
    return m, eq, tr


def continuum_static(p):
    """Station and counterweight displacement (m) of the continuum's static equilibrium, by shooting.

    Independent of sepipe.physics (only the Params fields). Unstretched coordinate S, tension N, radius
    r = R + (1 + eps0) S + v, U'(r) = mu/r^2 - Omega^2 r; the static form of the continuum equations
    (S1)-(S3) of sepipe.physics.longitudinal.shooting, i.e. the balance of a ribbon element and of the two point masses:
        v' = N / (E A) - eps0,   N' = rho U'(r),   v(0) = 0,
        N(L01+) = N(L01-) + m_s U'(r_S),   N(L0) + m_c U'(r_C) = 0,
    with rho = gamma A, A = A_m exp F (eqs. 2.3-2.5). The ground tension N(0) is found with brentq.
    """
    one = 1.0 + p.eps0
    gamma = p.E * p.eps0 / (p.g * p.h)

    def area(S):
        r = p.R + one * S
        return p.A_m * np.exp(p.R**2 / (p.h * p.R_G * one) * (1.5 - p.R_G / r - r**2 / (2 * p.R_G**2)))

    def dU(r):
        return p.mu / r**2 - p.Omega**2 * r

    def rhs(S, y):
        v, N = y
        A = area(S)
        return [N / (p.E * A) - p.eps0, gamma * A * dU(p.R + one * S + v)]

    def shoot(N0):
        kw = {"method": "DOP853", "rtol": 1e-13, "atol": [1e-9, 1e-9]}
        vS, N = solve_ivp(rhs, (0.0, p.L01), [0.0, N0], **kw).y[:, -1]
        N = N + p.m_s * dU(p.R + one * p.L01 + vS)
        vC, NC = solve_ivp(rhs, (p.L01, p.L0), [vS, N], **kw).y[:, -1]
        return NC + p.m_c * dU(p.R + one * p.L0 + vC), vS, vC

    N0 = p.E * p.eps0 * area(0.0)  # design tension at the ground
    root = brentq(lambda N: shoot(N)[0], 0.8 * N0, 1.2 * N0, xtol=1e-9, rtol=1e-15)
    return shoot(root)[1:]


# --- equilibrium ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("method,size", [("assumed_modes", 5), ("assumed_modes", 20), ("fem", 200)])
def test_consistent_preset_q0_is_equilibrium(p_consistent, build_model, method, size):
    # Eqs. 2.5, 2.13, 2.15 make every static force balance at q = 0; what is left is quadrature and
    # round-off: measured |Q(0)| / |g_el| = 3.6e-15 (AM, N = 5) and 3.0e-14 (FEM, 200 elements).
    m = build_model(p_consistent, method, size)
    assert np.linalg.norm(m.generalized_force(np.zeros(m.n))) / force_scale(m) < 1e-12
    eq = solve_equilibrium(m)
    assert abs(m.probes["station"] @ eq.q) < 1e-6  # m


def test_consistent_preset_stays_at_rest():
    # From rest at q = 0 nothing should move: the integrator's own noise (atol 1e-4 m) gives 0.30 mm (AM, N = 5)
    # and 0.06 mm (FEM) over 24 h. A 1 ppm force imbalance would move the station by ~km.
    for overrides in (["constants=consistent"], ["constants=consistent", "model.method=fem",
                                                  "model.n_elements=50"]):
        ds = sepipe.simulate(sepipe.compose(overrides))
        assert np.max(np.abs(ds["station_displacement"].values)) * KM < 1e-3  # < 1 mm
        assert np.max(np.abs(ds["counterweight_displacement"].values)) * KM < 1e-3


def test_thesis_preset_is_not_at_equilibrium(p_thesis):
    # Printed constants: L01 puts the station 42.6 km above R_G, R_G is not (mu/Omega^2)^(1/3), m_c is
    # not eq. 2.13. The static station offset is of order km.
    # Independent reference: continuum_static, station -3791.92 m, counterweight -1025.45 m (measured).
    # FEM converges to it as h^2: station -1.0e-3 (40) and -4.2e-5 (200 elements per segment) relative,
    # counterweight -1.3e-4 at 200; bounds 2e-3, 1e-4, 5e-4. The N = 5 assumed modes are 3.2 % short
    # (-3672.23 m; -1.5 % at N = 10): the slow sine convergence; bound 5 %.
    m = assumed_modes.build(p_thesis, 5)
    assert np.linalg.norm(m.generalized_force(np.zeros(m.n))) / force_scale(m) > 1e-4
    eq = solve_equilibrium(m)
    station = m.probes["station"] @ eq.q
    assert -10 * KM < station < -1 * KM
    ref_station, ref_cw = continuum_static(p_thesis)
    assert station == pytest.approx(ref_station, rel=0.05)
    assert abs(station) < abs(ref_station)
    # regression pin of this code's own N = 5 value (the thesis' N), checked against the continuum above
    assert station == pytest.approx(-3672.23, rel=1e-4)
    mf = fem.build(p_thesis, 40)
    assert mf.probes["station"] @ solve_equilibrium(mf).q == pytest.approx(ref_station, rel=2e-3)
    mf = fem.build(p_thesis, 200)
    q_fem = solve_equilibrium(mf).q
    assert mf.probes["station"] @ q_fem == pytest.approx(ref_station, rel=1e-4)
    assert mf.probes["counterweight"] @ q_fem == pytest.approx(ref_cw, rel=5e-4)


def test_thesis_preset_from_rest_oscillates():
    # Thesis 4.1-4.3: from rest the station oscillates by kilometres (2.65 km amplitude at m_s = 200 t in
    # the thesis; we get 4.0 km). Starting at rest a distance |q*| from equilibrium, a linear system swings
    # to about twice the static offset: min = -7.87 km vs 2 q*_S = -7.34 km (within 25%, higher modes
    # are not in phase with the first).
    m, eq, tr = _run(["constants=thesis"])
    s = m.probes["station"] @ tr.q
    amp = 0.5 * (s.max() - s.min())
    assert amp > 1 * KM
    q_s = m.probes["station"] @ eq.q
    assert s.min() == pytest.approx(2 * q_s, rel=0.25)


def test_counterweight_scale_shifts_equilibrium_earthward(compose_params):
    # Thesis 4.4: a lighter counterweight sends the oscillation toward the Earth, a heavier one toward space.
    low = assumed_modes.build(compose_params(["counterweight.scale=0.95"]), 5)
    high = assumed_modes.build(compose_params(["counterweight.scale=1.05"]), 5)
    assert low.probes["station"] @ solve_equilibrium(low).q < -10 * KM
    assert high.probes["station"] @ solve_equilibrium(high).q > 10 * KM


# --- energy --------------------------------------------------------------------------------------------

ENERGY_CASES = [["constants=thesis"], ["constants=thesis", "counterweight.scale=0.95"],
                ["constants=thesis", "model.method=fem", "model.n_elements=40"]]


def _continuum_energy(m, cfg, tr, every=24):
    """T + V of test_model.ContinuumEnergy (independent of sepipe.physics), every ``every``-th sample (J)."""
    size = cfg.model.n_elements if m.method == "fem" else cfg.model.n_modes
    ref = ContinuumEnergy(m.params, m.method, size)
    return np.array([ref.kinetic(tr.qdot[:, i]) + ref.potential(tr.q[:, i])
                     for i in range(0, tr.t.size, every)])


@pytest.mark.parametrize("overrides", ENERGY_CASES)
def test_rotating_frame_energy_conserved(overrides):
    # The rotating-frame energy T + V has no explicit time dependence, so it is an exact constant of the
    # motion. Evaluated twice: Model.energy on all 721 samples, and the independent continuum energy
    # (chapter 3 on the continuous field, scipy quad) on every 24th. scipy DOP853, rtol 1e-9, 24 h:
    # measured max |E - E0| / max T = 9.7e-7 / 9.5e-7 (thesis, rest), 5.9e-9 / 5.8e-9 (scale 0.95),
    # 1.8e-7 / 2.0e-7 (FEM 40) (model / continuum). Bound: 1e-5. The kinetic energy itself swings by O(1)
    # of its maximum, so a wrong potential or force fails by orders of magnitude; with the continuum
    # energy even a force and potential that are wrong in the same way (consistent with each other) fail.
    cfg = sepipe.compose(overrides)
    m, _, tr = _run(overrides)
    E = np.array([m.energy(q, v) for q, v in zip(tr.q.T, tr.qdot.T)])
    T = np.array([0.5 * v @ (m.M @ v) for v in tr.qdot.T])
    assert T.max() > 1e3  # J: the system really moves
    assert np.max(np.abs(E - E[0])) / T.max() < 1e-5
    assert (T.max() - T.min()) / T.max() > 0.9
    E_ref = _continuum_energy(m, cfg, tr)
    assert np.max(np.abs(E_ref - E_ref[0])) / T.max() < 1e-5


@pytest.mark.parametrize("overrides", ENERGY_CASES[:2])
def test_rotating_frame_energy_cyrk_backend(overrides):
    # The compiled backend (default for assumed modes: CyRK DOP853 calling the numba kernel, which is
    # separate code from Model.generalized_force) at the default tolerances: measured max |E - E0| / max T =
    # 9.7e-7 (rest) and 5.9e-9 (scale 0.95), both for Model.energy and the continuum energy; station within
    # 2.4e-8 m of scipy's. Bounds: the scipy energy bound 1e-5, and 1e-4 m (the same DOP853 scheme at the
    # same loose tolerance; see test_cyrk_matches_scipy_at_tight_tolerance for the real comparison).
    cfg = sepipe.compose(overrides)
    m, _, tr = _run(overrides, backend="cyrk")
    assert tr.integrator.startswith("CyRK")
    _, _, ref = _run(overrides, backend="scipy")
    E = np.array([m.energy(q, v) for q, v in zip(tr.q.T, tr.qdot.T)])
    T = np.array([0.5 * v @ (m.M @ v) for v in tr.qdot.T])
    assert np.max(np.abs(E - E[0])) / T.max() < 1e-5
    E_ref = _continuum_energy(m, cfg, tr)
    assert np.max(np.abs(E_ref - E_ref[0])) / T.max() < 1e-5
    assert np.max(np.abs(m.probes["station"] @ (tr.q - ref.q))) < 1e-4  # m


@pytest.mark.parametrize("overrides", [["constants=thesis"], ["constants=thesis", "case=station_offset"]])
def test_cyrk_matches_scipy_at_tight_tolerance(overrides):
    # Both backends at sim.rtol = 1e-12, sim.atol_m = 1e-9 m (velocities 1e-11 m/s), 24 h, N = 5: the
    # difference is then the integration error of both, not the shared step sequence of one scheme (at the
    # default rtol 1e-9 they differ by only 2.6e-8 m because both are DOP853 with almost the same steps).
    # Measured max |q_cyrk - q_scipy| over 721 samples and all coordinates: 1.12e-8 m (from rest, station
    # swing 8.0 km: 1.4e-12 of it) and 2.25e-8 m (40 km offset, swing 85 km: 2.6e-13); velocities 6.9e-11
    # and 8.1e-11 m/s. Bounds: 1e-11 of the swing (7x and 38x margin) and 1e-9 m/s (14x, 12x).
    # Independent accuracy of both: test_closed_form.test_assumed_modes_mode_trajectory_is_closed_form.
    cfg = sepipe.compose([*overrides, "sim.rtol=1e-12", "sim.atol_m=1e-9"])
    m = build_model(cfg)
    eq = solve_equilibrium(m)
    q0, v0 = initial_state(cfg, m, eq.q, linear_modes(m, eq.q, 3))
    runs = {b: integrate(m, q0, v0, cfg.sim.duration_h * HOUR, 721, rtol=cfg.sim.rtol, atol_m=cfg.sim.atol_m,
                         backend=b) for b in ("scipy", "cyrk")}
    assert runs["cyrk"].integrator.startswith("CyRK") and runs["scipy"].integrator.startswith("scipy")
    swing = np.ptp(m.probes["station"] @ runs["scipy"].q)
    assert swing > 1 * KM
    assert np.max(np.abs(runs["cyrk"].q - runs["scipy"].q)) < 1e-11 * swing
    assert np.max(np.abs(runs["cyrk"].qdot - runs["scipy"].qdot)) < 1e-9


def test_linear_period_matches_small_nonlinear_oscillation():
    # A 1 km first-mode oscillation about the exact equilibrium (consistent preset) must have the first
    # linear period: measured from upward mean crossings, 5.660884 h vs 5.660884 h (5e-9 relative).
    ds = sepipe.simulate(sepipe.compose(["constants=consistent", "sim.initial=equilibrium",
                                         "sim.initial_station_offset_km=1", "sim.initial_shape=first_mode"]))
    t = ds["time"].values
    s = ds["station_displacement"].values
    assert s[0] == pytest.approx(1.0, rel=1e-12)
    assert metrics.period_from_crossings(t, s) == pytest.approx(float(ds["period"].values[0]), rel=1e-5)
    assert 0.5 * (s.max() - s.min()) == pytest.approx(1.0, rel=1e-3)  # a pure mode keeps its amplitude


def test_station_offset_initial_shape(cfg_thesis):
    # Thesis 4.7: the station starts 40 km above its reference position, all velocities zero. The shape is
    # the static response to a radial point load at the station, H(q0)^-1 e_S, scaled to 40 km.
    cfg = sepipe.compose(["constants=thesis", "case=station_offset"])
    m = build_model(cfg)
    eq = solve_equilibrium(m)
    q0, v0 = initial_state(cfg, m, eq.q, None)
    e = m.probes["station"]
    assert e @ q0 == pytest.approx(40 * KM, rel=1e-12)
    np.testing.assert_array_equal(v0, 0.0)
    # Checked through its defining property instead of re-deriving H^-1 e_S (the implementation's formula):
    # a point load at the station does no virtual work on displacements that keep the station in place, so
    # q0^T H d = 0 for every d with e_S . d = 0, and q0 minimises 1/2 q^T H q at a 40 km station offset.
    # Measured |q0^T H d| / sqrt(q0^T H q0 d^T H d) <= 6e-17; bound 1e-10.
    H = m.stiffness(np.zeros(m.n))
    rng = np.random.default_rng(8)
    for _ in range(5):
        d = rng.normal(size=m.n) * KM
        d -= e * (e @ d) / (e @ e)
        assert abs(q0 @ H @ d) <= 1e-10 * np.sqrt((q0 @ H @ q0) * (d @ H @ d))
        assert (q0 + d) @ H @ (q0 + d) > q0 @ H @ q0
    # Thesis 4.7 / Fig. 4.14: the oscillation then crosses the start's mirror image, 42 km up and 50 km
    # down. We measure +40 / -45.2 km (thesis preset, N = 5); require a swing below -20 km and a max of 40.
    ds = sepipe.simulate(cfg)
    s = ds["station_displacement"].values
    assert s.min() < -20.0 and s.max() == pytest.approx(40.0, rel=1e-3)  # km


# --- failures -------------------------------------------------------------------------------------------

def test_genuine_solver_failure_raises(p_consistent):
    # A 10 MN inward point load at the station (30 x the design tension) drags the ribbon through the
    # Earth's centre, where mu/r^2 diverges; DOP853 stops ("step size ... less than spacing") and integrate
    # must raise instead of returning a partial or NaN trajectory.
    for m in (assumed_modes.build(p_consistent, 5), fem.build(p_consistent, 20)):
        e = m.probes["station"]
        with pytest.raises(RuntimeError, match="integration failed"):
            integrate(m, np.zeros(m.n), np.zeros(m.n), DAY, 10, loads=(lambda t, q: -1e7 * e,))


@pytest.mark.parametrize("backend", ["scipy", "cyrk"])
def test_collapse_raises_on_both_backends(p_consistent, backend):
    # No loads (so the compiled backend applies): a 10 km/s inward kick in the static-load shape sends the
    # ribbon into r = 0. A 1 km/s kick is survivable (checked to return finite radii > R).
    m = assumed_modes.build(p_consistent, 5)
    shape = np.linalg.solve(m.stiffness(np.zeros(m.n)), m.probes["station"])
    shape /= m.probes["station"] @ shape
    tr = integrate(m, np.zeros(m.n), -1e3 * shape, DAY, 10, backend=backend)
    assert np.all(np.isfinite(tr.q)) and m.radii(tr.q[:, -1]).min() > 0.99 * p_consistent.R
    with pytest.raises(RuntimeError, match="integration failed"):
        integrate(m, np.zeros(m.n), -1e4 * shape, DAY, 10, backend=backend)


def test_non_finite_load_raises(p_consistent):
    # A load that turns NaN mid-run: the dense path fails in cho_solve (ValueError, "infs or NaNs"), the
    # sparse path in the step-size control (RuntimeError). Either way nothing is returned.
    for m in (assumed_modes.build(p_consistent, 5), fem.build(p_consistent, 10)):
        def load(t, q, n=m.n):
            return np.full(n, np.nan) if t > HOUR else np.zeros(n)
        with pytest.raises((RuntimeError, ValueError)):
            integrate(m, np.zeros(m.n), np.zeros(m.n), 2 * HOUR, 5, loads=(load,))


class _Failed:
    def __init__(self, sol, status=-1, nan=False):
        self.t, self.y, self.nfev = sol.t, sol.y.copy(), sol.nfev
        self.status, self.message = status, "forced failure"
        if nan:
            self.y[0, -1] = np.nan


@pytest.mark.parametrize("mode", ["status", "nan", "short"])
def test_reported_solver_failure_raises(monkeypatch, mode):
    # solve_ivp reporting failure, returning NaN, or stopping early must all raise in integrate and simulate;
    # simulate's diagnosis may turn the failure into a ValueError naming the changed keys (here the probe on the
    # case's own keys takes the compiled path, which the fake does not reach), its message keeping the solver's.
    real = integrate_mod.solve_ivp

    def fake(*args, **kwargs):
        sol = real(*args, **kwargs)
        if mode == "status":
            return _Failed(sol)
        if mode == "nan":
            return _Failed(sol, status=0, nan=True)
        f = _Failed(sol, status=0)
        f.t, f.y = f.t[:-1], f.y[:, :-1]
        return f

    monkeypatch.setattr(integrate_mod, "solve_ivp", fake)
    for extra in (["sim.backend=scipy"], ["model.method=fem", "model.n_elements=10"]):
        with pytest.raises((RuntimeError, ValueError), match="integration failed"):
            sepipe.simulate(sepipe.compose(["sim.duration_h=1", *extra]))


@pytest.mark.parametrize("mode", ["status", "nan"])
def test_reported_cyrk_failure_raises(monkeypatch, mode):
    from sepipe.physics.runtime import cyrk_c

    real = cyrk_c.solve

    class Res:
        def __init__(self, r):
            self.y, self.message = np.array(r.y), "forced failure"
            self.steps_taken = r.steps_taken
            self.success = mode != "status"
            if mode == "nan":
                self.y[0, -1] = np.nan

    monkeypatch.setattr(cyrk_c, "solve", lambda *a, **k: Res(real(*a, **k)))
    with pytest.raises((RuntimeError, ValueError), match="integration failed"):  # ValueError: the diagnosis'
        sepipe.simulate(sepipe.compose(["sim.duration_h=1", "sim.backend=cyrk"]))


def test_shooting_integration_failure_raises(monkeypatch, p_consistent):
    real = shooting.solve_ivp
    monkeypatch.setattr(shooting, "solve_ivp", lambda *a, **k: _Failed(real(*a, **k)))
    with pytest.raises(RuntimeError, match="shooting"):
        shooting.shooting_periods(p_consistent, 1)


def test_equilibrium_failure_raises(p_thesis):
    # Newton with no iterations allowed must raise, not return an unconverged state.
    m = assumed_modes.build(p_thesis, 5)
    with pytest.raises(RuntimeError, match="Newton"):
        solve_equilibrium(m, max_iter=0)


def test_unstable_equilibrium_raises(compose_params):
    # E = 1 GPa at the same pre-strain and h: the ribbon is 1000x less stiff (and, through
    # gamma = E eps0 / (g h), 1000x lighter, as is the eq. 2.13 counterweight). E A / L01 ~ 3e-4 N/m cannot hold the 200 t station
    # against its destabilising m_s (Omega^2 + 2 mu / R_G^3) = 3e-3 N/m: omega_1^2 < 0.
    p = compose_params(["constants.youngs_modulus_gpa=1"])
    m = assumed_modes.build(p, 5)
    with pytest.raises(RuntimeError, match="unstable"):
        linear_modes(m)
