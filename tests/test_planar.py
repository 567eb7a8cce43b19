"""Planar model (physics/planar/model.py, planar_modes.py; docs/derivation.md section 11): the longitudinal special
case, the Jacobi integral, the angular-momentum budget, and the linear modes against an independent
continuum solver (tests/independent/planar_string_shooting.py, written without access to this code)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import sepipe
from sepipe.physics.planar import modes as pmod
from sepipe.physics.longitudinal.integrate import make_rhs
from sepipe.physics.planar.model import PlanarModel
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.api import build_model

HOUR = 3600.0
REF = json.loads((Path(__file__).parent / "independent" / "planar_string_shooting.json").read_text())


def _model(*overrides):
    cfg = sepipe.compose(["constants=consistent", *overrides])
    m = build_model(cfg)
    return m, solve_equilibrium(m).q


@pytest.fixture(scope="module")
def legendre4():
    return _model("model.method=assumed_modes", "model.basis=legendre", "model.n_modes=4")


@pytest.mark.parametrize("overrides", [("model.method=fem", "model.n_elements=20"),
                                       ("model.method=assumed_modes", "model.basis=legendre_log", "model.n_modes=6")])
def test_zero_lateral_displacement_is_the_longitudinal_model(overrides):
    """(P3) at qy = qz = 0 is (C1): same forces, no lateral force, same potential."""
    m, q_eq = _model(*overrides)
    pm = PlanarModel(m, out_of_plane=True)
    rng = np.random.default_rng(3)
    for _ in range(3):
        qx = q_eq + rng.normal(size=m.n) * 500.0
        Q = pm.generalized_force(pm.embed(qx))
        Qx = m.generalized_force(qx)
        scale = np.linalg.norm(m.g_el)
        assert np.max(np.abs(Q[:m.n] - Qx)) <= 1e-12 * scale
        assert np.all(Q[m.n:] == 0.0)
        # V - V(0) is a small difference of gravity, centrifugal and elastic sums of about 1e13 J each; the
        # two formulas round differently there (measured 1.6e-9 relative)
        assert pm.potential(pm.embed(qx)) == pytest.approx(m.potential(qx), rel=1e-8)


def test_longitudinal_trajectory_reproduced(legendre4):
    """With the lateral displacement held at zero the planar run follows the longitudinal run to 1e-9 of its
    peak (same integrator, solve_ivp DOP853, on both right-hand sides). Left free, the Coriolis force of the
    radial motion drives the along-track field: the free planar run departs by kilometres."""
    m, q_eq = legendre4
    pm = PlanarModel(m, constrain_lateral=True)
    q0 = q_eq + 20e3 * m.probes["station"] / (m.probes["station"] @ m.probes["station"])
    T, te = 6 * HOUR, np.linspace(0.0, 6 * HOUR, 61)
    tol = dict(method="DOP853", rtol=1e-10, atol=1e-6, t_eval=te)
    lon = solve_ivp(make_rhs(m), (0, T), np.r_[q0, np.zeros(m.n)], **tol)
    pl = solve_ivp(pm.rhs, (0, T), np.r_[pm.embed(q0), np.zeros(pm.n)], **tol)
    st_lon = m.probes["station"] @ lon.y[:m.n]
    st_pl = m.probes["station"] @ pl.y[:m.n]
    peak = np.max(np.abs(st_lon - st_lon[0]))
    assert peak > 1e3
    assert np.max(np.abs(st_pl - st_lon)) <= 1e-9 * peak
    assert np.max(np.abs(pl.y[m.n:pm.n])) == 0.0
    free = solve_ivp(PlanarModel(m).rhs, (0, T), np.r_[pm.embed(q0), np.zeros(pm.n)], **tol)
    assert np.max(np.abs(m.probes["station"] @ free.y[m.n:pm.n])) > 1e3  # along-track, m


def test_jacobi_integral_and_angular_momentum_budget(legendre4):
    """Free motion with all three components excited: E (P4) is conserved; dH/dt equals the anchor's torque
    R F_y (P5), checked by integrating the torque beside the state (the Legendre span contains y = S)."""
    m, q_eq = legendre4
    pm = PlanarModel(m, out_of_plane=True)
    rng = np.random.default_rng(1)
    q0 = pm.embed(q_eq) + rng.normal(size=pm.n) * 2e3
    v0 = rng.normal(size=pm.n) * 0.1
    R = m.params.R

    def rhs(t, y):
        q, v = y[:pm.n], y[pm.n:2 * pm.n]
        a = pm.acceleration(q, v)
        return np.concatenate([v, a, [R * pm.anchor_force(q, v, a)[1]]])

    T = 12 * HOUR
    sol = solve_ivp(rhs, (0, T), np.r_[q0, v0, 0.0], method="DOP853", rtol=1e-11, atol=1e-7,
                    t_eval=np.linspace(0, T, 13))
    assert sol.success
    E = np.array([pm.energy(y[:pm.n], y[pm.n:2 * pm.n]) for y in sol.y.T])
    H = np.array([pm.angular_momentum(y[:pm.n], y[pm.n:2 * pm.n]) for y in sol.y.T])
    kinetic0 = pm.kinetic(v0)
    assert np.ptp(E) <= 1e-6 * abs(E[0])
    assert np.ptp(E) <= 1e-3 * kinetic0
    torque_int = sol.y[-1]
    assert np.max(np.abs(torque_int)) > 1e-6 * abs(H[0])  # the anchor's torque is not negligible here
    assert np.max(np.abs(H - H[0] - torque_int)) <= 1e-7 * np.max(np.abs(torque_int))


@pytest.mark.parametrize("overrides, tol", [
    (("model.method=assumed_modes", "model.basis=legendre_log", "model.n_modes=12"), 1e-5),
    (("model.method=fem", "model.n_elements=400"), 1e-4),
])
def test_periods_against_the_independent_continuum_solver(overrides, tol):
    """In-plane (gyroscopic, 10 longest) and out-of-plane (8 longest) periods and the along-track kinetic
    energy fractions against the continuum shooting of tests/independent/planar_string_shooting.py
    (measured: 1.0e-6 / 3.9e-5 relative for legendre_log N = 12 / FEM 400 elements)."""
    m, q_eq = _model(*overrides)
    w_in, _ = pmod.in_plane_modes(m, q_eq, 10)
    w_out, _ = pmod.out_of_plane_modes(m, q_eq, 8)
    np.testing.assert_allclose(2 * np.pi / w_in / HOUR, REF["in_plane_periods_h"], rtol=tol)
    np.testing.assert_allclose(2 * np.pi / w_out / HOUR, REF["out_of_plane_periods_h"], rtol=tol)
    modes = pmod.planar_modes(m, q_eq, 10)
    frac = modes.fraction[modes.plane == "in"][:, 1]
    np.testing.assert_allclose(frac, REF["in_plane_along_track_fraction"], atol=10 * tol)
    w_nc, _ = pmod.in_plane_modes(m, q_eq, 10, coriolis=False)
    lateral_nc = pmod.pendulum_estimates(m, q_eq)["lateral_no_coriolis"] / HOUR
    assert lateral_nc == pytest.approx(REF["lateral_no_coriolis_periods_h"][0], rel=tol)


def test_labels_and_shapes():
    """Longest first; the pendulum is the longest mode, the out-of-plane pendulum near a day; each shape is
    real with x ~ cos and y ~ sin (P8): the residual of (P8) vanishes."""
    m, q_eq = _model("model.method=assumed_modes", "model.basis=legendre_log", "model.n_modes=8")
    modes = pmod.planar_modes(m, q_eq, 6)
    assert np.all(np.diff(modes.period) <= 0)
    assert modes.label[0] == "pendulum" and modes.plane[0] == "in"
    assert list(modes.label).count("pendulum") == 1
    assert list(modes.label).count("out_of_plane_pendulum") == 1
    assert "longitudinal" in modes.label
    K = pmod.stiffness_blocks(m, q_eq)
    M = m.M
    for j in np.nonzero(modes.plane == "in")[0]:
        X, Y, w = modes.shapes[0, :, j], modes.shapes[1, :, j], modes.omega[j]
        Om = m.params.Omega
        r1 = (K["xx"] - w**2 * M) @ X - 2 * Om * w * M @ Y
        r2 = (K["yy"] - w**2 * M) @ Y - 2 * Om * w * M @ X
        scale = np.linalg.norm(K["xx"] @ X) + np.linalg.norm(K["yy"] @ Y)
        assert np.linalg.norm(r1) + np.linalg.norm(r2) <= 1e-8 * scale


def test_rigid_pendulum_is_the_rayleigh_quotient_of_the_straight_shape():
    """(P9): the rigid-body estimate equals K_yy's Rayleigh quotient for Y = r* - R (FEM: exactly in the span),
    and bounds the lateral mode without Coriolis from above; the Coriolis coupling lengthens it further.
    Measured (consistent preset, 200 t station): rigid 132.49 h, lateral without Coriolis 154.18 h,
    pendulum 170.70 h (the independent solver: 154.179 / 170.700 h)."""
    m, q_eq = _model("model.method=fem", "model.n_elements=60")
    K = pmod.stiffness_blocks(m, q_eq)["yy"]
    # nodal values of d(S) = r*(S) - R: the hats interpolate the linear reference exactly
    from sepipe.physics.discretization import fem
    grid = fem.nodes(m.params, 60)
    Y = (1.0 + m.params.eps0) * grid[1:] + q_eq
    rq = (Y @ (K @ Y)) / (Y @ (m.M @ Y))
    w_rigid = pmod.rigid_pendulum_omega(m, q_eq)
    assert rq == pytest.approx(w_rigid**2, rel=1e-10)
    est = pmod.pendulum_estimates(m, q_eq)
    assert est["rigid"] < est["lateral_no_coriolis"] < est["pendulum"]
    assert est["rigid"] / HOUR == pytest.approx(132.49, rel=1e-3)
