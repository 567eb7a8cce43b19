"""The discretized energy (sepipe.model) in both bases, and parameter validation.

Finite-difference tolerances: with a step of 10 m on coordinates of order km, central differences of
the potential match Q to ~3e-12 relative and of Q match H to ~6e-13 (measured, both bases, climber on
either segment); we assert 1e-8, three orders of margin, while a missing term or a sign slip is O(1e-2)
or larger (a 1000 kg climber alone contributes ~430 N of net force).
"""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

import sepipe
from sepipe.physics import assumed_modes, fem

KM = 1e3
STEP = 10.0  # m
FD_TOL = 1e-8

# (method, size): N = 4 modes (8 coordinates), 20 elements per segment (40 coordinates).
BASES = [("assumed_modes", 4), ("fem", 20)]
CLIMBER = {"lower": 20000 * KM, "upper": 60000 * KM}  # unstretched material coordinate d_e (L01 ~ 34600 km)


def _with_climber(p, where, inertia=False):
    return p.with_(m_e=1000.0, d_e=CLIMBER[where], climber_inertia=inertia)


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["none", "lower", "upper"])
@pytest.mark.parametrize("inertia", [False, True])
def test_generalized_force_is_minus_gradient(p_thesis, build_model, method, size, where, inertia):
    # Thesis preset: q = 0 is not an equilibrium, so every term of Q is exercised.
    p = p_thesis if where == "none" else _with_climber(p_thesis, where, inertia)
    m = build_model(p, method, size)
    rng = np.random.default_rng(1)
    q = rng.normal(size=m.n) * 2 * KM
    Q = m.generalized_force(q)
    grad = np.array([(m.potential(q + STEP * e) - m.potential(q - STEP * e)) / (2 * STEP)
                     for e in np.eye(m.n)])
    assert np.max(np.abs(grad + Q)) <= FD_TOL * np.max(np.abs(Q))
    assert m.potential(np.zeros(m.n)) == 0.0


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["none", "lower", "upper"])
def test_stiffness_is_minus_jacobian(p_thesis, build_model, to_dense, method, size, where):
    p = p_thesis if where == "none" else _with_climber(p_thesis, where)
    m = build_model(p, method, size)
    q = np.random.default_rng(2).normal(size=m.n) * 2 * KM
    H = to_dense(m.stiffness(q))
    Q = m.generalized_force
    fd = -np.column_stack([(Q(q + STEP * e) - Q(q - STEP * e)) / (2 * STEP) for e in np.eye(m.n)])
    assert np.max(np.abs(fd - H)) <= FD_TOL * np.max(np.abs(H))
    np.testing.assert_allclose(H, H.T, rtol=0, atol=1e-13 * np.max(np.abs(H)))


@pytest.mark.parametrize("method,size", BASES)
def test_mass_matrix_spd(preset_params, build_model, to_dense, method, size):
    M = to_dense(build_model(preset_params, method, size).M)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-14 * np.max(np.abs(M)))
    assert np.linalg.eigvalsh(M).min() > 0


def test_fem_mass_is_total_mass(p_consistent):
    # All nodal values = 1 is the rigid unit lift of the whole system except inside the first element
    # (v rises linearly from the clamped ground node), so 1^T M 1 = total mass minus the first element's
    # share int rho (1 - (S/h)^2) dS < rho(0) h; relative 3e-4 at 200 elements. A lost point mass is 1e-1.
    from sepipe.physics.design import ribbon_mass
    p = p_consistent
    m = fem.build(p, 200)
    one = np.ones(m.n)
    total = ribbon_mass(p) + p.m_s + p.m_c
    assert one @ (m.M @ one) == pytest.approx(total, rel=1e-3)
    assert one @ (m.M @ one) < total


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["lower", "upper"])
def test_climber_radial_inertia_switch(p_consistent, build_model, to_dense, method, size, where):
    # Thesis eq. 3.11 gives the climber no radial velocity: its mass must not enter M. With the switch on it
    # adds exactly m_e j j^T, j = the climber's row of J. Its potential is the same either way.
    base = to_dense(build_model(p_consistent, method, size).M)
    off = build_model(_with_climber(p_consistent, where, False), method, size)
    on = build_model(_with_climber(p_consistent, where, True), method, size)
    np.testing.assert_array_equal(to_dense(off.M), base)
    j = on.probes["climber"]
    np.testing.assert_allclose(to_dense(on.M) - base, 1000.0 * np.outer(j, j), rtol=0,
                               atol=1e-12 * np.max(np.abs(base)))
    assert np.max(np.abs(to_dense(on.M) - base)) > 0
    q = np.random.default_rng(3).normal(size=on.n) * KM
    assert on.potential(q) == off.potential(q)


def test_climber_position_is_material_coordinate(p_consistent):
    # Eq. 3.6: r_E = R + d_e + u1(d_e) with u1 = eps0 s1 + ..., i.e. the reference radius is
    # R + (1 + eps0) d_e and the basis is evaluated at xi = d_e / L01 (the printed D_e = d_e / R is a typo).
    p = _with_climber(p_consistent, "lower")
    m = assumed_modes.build(p, 5)
    assert m.r0[-1] == pytest.approx(p.R + (1 + p.eps0) * p.d_e, rel=1e-15)
    xi = p.d_e / p.L01
    expect = np.sin((np.arange(1, 6) - 0.5) * np.pi * xi)
    np.testing.assert_allclose(m.probes["climber"][:5], expect, rtol=1e-14)
    np.testing.assert_array_equal(m.probes["climber"][5:], 0.0)
    # Above the station it rides on u1(L01) plus the upper ribbon at xi2 = (d_e - L01) / L02.
    p = _with_climber(p_consistent, "upper")
    m = assumed_modes.build(p, 5)
    np.testing.assert_allclose(m.probes["climber"][:5], (-1.0) ** np.arange(5), rtol=1e-14)
    xi2 = (p.d_e - p.L01) / p.L02
    np.testing.assert_allclose(m.probes["climber"][5:], np.sin((np.arange(1, 6) - 0.5) * np.pi * xi2),
                               rtol=1e-14)
    mf = fem.build(p, 50)
    assert mf.r0[-1] == pytest.approx(p.R + (1 + p.eps0) * p.d_e, rel=1e-15)


def test_probes_agree_between_bases(p_consistent):
    # The same physical displacement field evaluated through both bases' probes: take an AM state, sample
    # its displacement at the FEM nodes; the FEM probes must return the AM station / counterweight values.
    p = p_consistent
    am = assumed_modes.build(p, 5)
    fe = fem.build(p, 40)
    a = np.random.default_rng(4).normal(size=am.n) * KM
    S = fem.nodes(p, 40)[1:]
    xi1, xi2 = np.clip(S / p.L01, 0, 1), np.clip((S - p.L01) / p.L02, 0, 1)
    k = (np.arange(1, 6) - 0.5) * np.pi
    v = np.sin(np.outer(xi1, k)) @ a[:5] + np.sin(np.outer(xi2, k)) @ a[5:]
    for name in ("station", "counterweight", "upper"):
        assert fe.probes[name] @ v == pytest.approx(am.probes[name] @ a, rel=1e-12, abs=1e-9)


def test_energy_is_kinetic_plus_potential(p_thesis):
    m = assumed_modes.build(p_thesis, 4)
    rng = np.random.default_rng(5)
    q, v = rng.normal(size=m.n) * KM, rng.normal(size=m.n)
    assert m.energy(q, v) == pytest.approx(0.5 * v @ m.M @ v + m.potential(q), rel=1e-14)


def test_fem_is_sparse_and_am_dense(p_consistent):
    assert sp.issparse(fem.build(p_consistent, 10).M)
    assert not sp.issparse(assumed_modes.build(p_consistent, 3).M)


# --- parameter validation: ValueError naming the key ----------------------------------------------------

@pytest.mark.parametrize("overrides,key", [
    (["station.mass_t=-1"], "station.mass_t"),
    (["counterweight.mass_t=-5"], "counterweight.mass_t"),
    (["climber.mass_kg=-500"], "climber.mass_kg"),
    (["ribbon.length_km=30000"], "ribbon.length_km"),  # GEO altitude is 35863 km: cannot reach GEO
    (["model.n_modes=0"], "model.n_modes"),
    (["climber.mass_kg=500", "climber.position_km=-10"], "climber.position_km"),
    (["climber.mass_kg=500", "climber.position_km=1e6"], "climber.position_km"),
    (["constants=thesis", "station.mass_t=-1"], "station.mass_t"),
    (["counterweight.scale=-0.5"], "counterweight.scale"),
    (["constants.prestrain=0"], "constants.prestrain"),
    (["sim.solver=Euler"], "sim.solver"),
])
def test_bad_parameters_raise(overrides, key):
    with pytest.raises(ValueError) as excinfo:
        sepipe.compose(overrides)
    assert key in str(excinfo.value)


def test_good_edge_parameters_pass():
    # the boundaries themselves are valid: a massless station, one mode, a climber just above the ground
    sepipe.compose(["station.mass_t=0", "model.n_modes=1", "climber.mass_kg=500", "climber.position_km=1"])
