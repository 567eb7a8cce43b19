"""Equilibrium, time integration, energy conservation and failure handling.

Runs use the project's defaults (24 h as the thesis, N = 5 as the thesis, DOP853 with rtol 1e-9 and
atol 1e-4 m where the thesis used MATLAB's ode45) unless stated; each takes
0.1-0.3 s (assumed modes) or ~1 s (FEM, 40-50 elements).
"""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.analysis import metrics
from sepipe.physics import assumed_modes, fem, shooting
from sepipe.physics import integrate as integrate_mod
from sepipe.physics.integrate import integrate
from sepipe.physics.modal import linear_modes
from sepipe.physics.statics import force_scale, solve_equilibrium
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


def _cyrk():
    pytest.importorskip("CyRK")
    pytest.importorskip("numba")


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
    # not eq. 2.13. The static station offset is of order km (measured -3.67 km at N = 5, -3.79 km FEM 40).
    m = assumed_modes.build(p_thesis, 5)
    assert np.linalg.norm(m.generalized_force(np.zeros(m.n))) / force_scale(m) > 1e-4
    eq = solve_equilibrium(m)
    station = m.probes["station"] @ eq.q
    assert -10 * KM < station < -1 * KM
    assert station == pytest.approx(-3672.23, rel=1e-4)  # regression pin, N = 5
    mf = fem.build(p_thesis, 40)
    assert mf.probes["station"] @ solve_equilibrium(mf).q == pytest.approx(station, rel=0.05)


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


@pytest.mark.parametrize("overrides", ENERGY_CASES)
def test_rotating_frame_energy_conserved(overrides):
    # The rotating-frame energy T + V (Model.energy) has no explicit time dependence, so it is an exact
    # constant of the motion. scipy DOP853, rtol 1e-9: measured max |E - E0| / max T over 24 h (721
    # samples) 9.7e-7 (thesis, rest), 5.9e-9 (scale 0.95), 1.8e-7 (FEM 40). Bound: 1e-5. The kinetic
    # energy itself swings by O(1) of its maximum, so a wrong potential fails by orders of magnitude.
    m, _, tr = _run(overrides)
    E = np.array([m.energy(q, v) for q, v in zip(tr.q.T, tr.qdot.T)])
    T = np.array([0.5 * v @ (m.M @ v) for v in tr.qdot.T])
    assert T.max() > 1e3  # J: the system really moves
    assert np.max(np.abs(E - E[0])) / T.max() < 1e-5
    assert (T.max() - T.min()) / T.max() > 0.9


@pytest.mark.parametrize("overrides", ENERGY_CASES[:2])
def test_rotating_frame_energy_cyrk_backend(overrides):
    # The compiled backend (default for assumed modes) is the same DOP853 scheme with the same tolerances,
    # sampled from its dense output: measured max |E - E0| / max T = 9.7e-7 (rest) and 5.9e-9 (scale
    # 0.95), station motion within 1.8e-8 m of scipy's. Bounds: the scipy energy bound 1e-5, and 1e-4 m.
    _cyrk()
    m, _, tr = _run(overrides, backend="cyrk")
    _, _, ref = _run(overrides, backend="scipy")
    E = np.array([m.energy(q, v) for q, v in zip(tr.q.T, tr.qdot.T)])
    T = np.array([0.5 * v @ (m.M @ v) for v in tr.qdot.T])
    assert np.max(np.abs(E - E[0])) / T.max() < 1e-5
    assert np.max(np.abs(m.probes["station"] @ (tr.q - ref.q))) < 1e-4  # m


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
    assert m.probes["station"] @ q0 == pytest.approx(40 * KM, rel=1e-12)
    np.testing.assert_array_equal(v0, 0.0)
    shape = np.linalg.solve(m.stiffness(np.zeros(m.n)), m.probes["station"])
    np.testing.assert_allclose(q0, shape * (40 * KM / (m.probes["station"] @ shape)), rtol=1e-12)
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
    if backend == "cyrk":
        _cyrk()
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
    # solve_ivp reporting failure, returning NaN, or stopping early must all raise in integrate and simulate.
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
        with pytest.raises(RuntimeError, match="integration failed"):
            sepipe.simulate(sepipe.compose(["sim.duration_h=1", *extra]))


@pytest.mark.parametrize("mode", ["status", "nan"])
def test_reported_cyrk_failure_raises(monkeypatch, mode):
    _cyrk()
    import CyRK

    real = CyRK.pysolve_ivp

    class Res:
        def __init__(self, r):
            self.t, self.y, self.message = r.t, np.array(r.y), "forced failure"
            self.steps_taken = r.steps_taken
            self.success = mode != "status"
            if mode == "nan":
                self.y[0, -1] = np.nan

    monkeypatch.setattr(CyRK, "pysolve_ivp", lambda *a, **k: Res(real(*a, **k)))
    with pytest.raises(RuntimeError, match="integration failed"):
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
