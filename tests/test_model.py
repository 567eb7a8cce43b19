"""The discretized energy (sepipe.physics.discretization.model) in both bases, and parameter validation.

Independent reference: :class:`ContinuumEnergy` evaluates the energies of chapter 3 directly on the
continuous displacement field that a state q describes (sines of eqs. 3.3-3.4, or the FEM hat
interpolation), with the density and area written out from eqs. 2.3-2.5 and integrated by
``scipy.integrate.quad`` (adaptive Gauss-Kronrod). It shares no code with sepipe.physics (only the Params
fields): not the Gauss points, not J or D, not design.py.

    V(q) - V(0) = int rho [U(r0 + v) - U(r0)] dS + int 1/2 E A [(eps0 + v')^2 - eps0^2] dS
                  + sum_points m [U(r0 + v) - U(r0)],      U(r) = -mu/r - Omega^2 r^2 / 2,
    T(qdot)     = int 1/2 rho vdot^2 dS + sum_points 1/2 m vdot^2   (no climber unless its inertia is on),

r0 = R + (1 + eps0) S, S the unstretched coordinate (thesis 3.6-3.10). Plain float64 differences of U
leave ~4e-11 of V (measured); quad runs at epsrel 1e-10.

Tolerances (relative; measured on both presets, random q of 2 km, climber none / lower / upper, its
inertia on / off; Q on the thesis preset, where q = 0 is not an equilibrium):
* assumed modes (2N + 16 Gauss points, converged): V to 4.7e-12, T to 1.2e-15, T + V to 2.7e-11, Q against
  central differences (100 m step) of the continuum V to 2.6e-10. Bounds 1e-10, 1e-12, 1e-9, 1e-8.
* FEM (3 Gauss points per element, 20 elements per segment): V to 1.1e-8, T to 1.8e-8, T + V to 2.0e-8,
  Q to 9.0e-8: the model's own quadrature error on exp F and 1/r. Bounds 1e-7, 1e-7, 1e-6, 1e-6.
For scale (same states, measured): dropping the centrifugal or the gravity term changes V by 1.2e-2 ..
18 and Q by 1.9 .. 13 relative; dropping the 200 t station mass changes V by 1.5e-4 (FEM) .. 3.7e-3 (AM)
and Q by 2.7e-3 .. 4.0e-3: at least 1500x the bounds.

Self-consistency of the model's own functions: with a step of 10 m on coordinates of order km, central
differences of Model.potential match Q to ~3e-12 relative and of Q match H to ~6e-13 (both bases, climber
on either segment); we assert 1e-8.
"""
from __future__ import annotations

import bisect
import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal.integrate import integrate
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.statics import solve_equilibrium

KM = 1e3
STEP = 10.0  # m
FD_TOL = 1e-8

# (method, size): N = 4 modes (8 coordinates), 20 elements per segment (40 coordinates).
BASES = [("assumed_modes", 4), ("fem", 20)]
CLIMBER = {"lower": 20000 * KM, "upper": 60000 * KM}  # unstretched material coordinate d_e (L01 ~ 34600 km)
# relative bounds against ContinuumEnergy, per basis (see the module docstring)
TOL = {"assumed_modes": {"V": 1e-10, "T": 1e-12, "E": 1e-9, "Q": 1e-8},
       "fem": {"V": 1e-7, "T": 1e-7, "E": 1e-6, "Q": 1e-6}}


def _with_climber(p, where, inertia=False):
    return p.with_(m_e=1000.0, d_e=CLIMBER[where], climber_inertia=inertia)


class ContinuumEnergy:
    """Chapter 3 energies of the continuous field v(S) of a state q, independent of sepipe.physics.

    ``method`` is "assumed_modes" (N sines per segment, the upper ribbon riding on the station) or "fem"
    (nodal values at n uniform elements per segment, node 0 clamped); ``size`` is N or n.
    """

    def __init__(self, p, method, size):
        self.p, self.method, self.size = p, method, size
        self.one = 1.0 + p.eps0
        self.gamma = p.E * p.eps0 / (p.g * p.h)  # eq. 2.3 solved for gamma, sigma = E eps0
        self.pre = p.R**2 / (p.h * p.R_G * self.one)  # prefactor of eq. 2.5
        if method == "fem":
            self.nodes = np.concatenate([np.linspace(0.0, p.L01, size + 1),
                                         np.linspace(p.L01, p.L0, size + 1)[1:]]).tolist()
        else:
            self.k = (np.arange(1, size + 1) - 0.5) * np.pi  # phi_i = sin(k_i xi), eqs. 3.3-3.4
            self.end = np.sin(self.k)  # phi_i(1)

    def area(self, S):
        """A_m exp F(S), eq. 2.5 (m^2)."""
        p = self.p
        r = p.R + self.one * S
        return p.A_m * math.exp(self.pre * (1.5 - p.R_G / r - r * r / (2.0 * p.R_G**2)))

    def field(self, q):
        """S -> (v(S), dv/dS(S)) of the state q (m, -)."""
        p = self.p
        if self.method == "fem":
            nodes, vals = self.nodes, [0.0] + [float(x) for x in q]

            def v_fem(S):
                j = min(max(bisect.bisect_right(nodes, S) - 1, 0), len(nodes) - 2)
                slope = (vals[j + 1] - vals[j]) / (nodes[j + 1] - nodes[j])
                return vals[j] + slope * (S - nodes[j]), slope
            return v_fem
        N, k = self.size, self.k
        a, b = np.asarray(q[:N], float), np.asarray(q[N:], float)
        v_station = float(self.end @ a)

        def v_am(S):
            if S <= p.L01:  # lower ribbon, u1 - eps0 s1 (eq. 3.3)
                x = k * (S / p.L01)
                return float(np.sin(x) @ a), float((np.cos(x) * k) @ a) / p.L01
            x = k * ((S - p.L01) / p.L02)  # upper ribbon rides on the station (eqs. 3.4, 3.9)
            return v_station + float(np.sin(x) @ b), float((np.cos(x) * k) @ b) / p.L02
        return v_am

    def _integrate(self, f):
        p = self.p
        total = 0.0
        for lo, hi in ((0.0, p.L01), (p.L01, p.L0)):
            kinks = None if self.method != "fem" else [x for x in self.nodes if lo < x < hi]
            total += quad(f, lo, hi, points=kinks, limit=500, epsabs=0.0, epsrel=1e-10)[0]
        return total

    def U(self, r):
        """Gravity + centrifugal potential per unit mass, -mu/r - Omega^2 r^2 / 2 (J/kg)."""
        return -self.p.mu / r - 0.5 * self.p.Omega**2 * r * r

    def _points(self, kinetic=False):
        p = self.p
        pts = [(p.m_s, p.L01), (p.m_c, p.L0)]
        if p.m_e > 0.0 and (p.climber_inertia or not kinetic):
            pts.append((p.m_e, p.d_e))
        return pts

    def potential(self, q):
        """V(q) - V(0) (J)."""
        p = self.p
        v = self.field(q)

        def density(S):
            vS, dv = v(S)
            r0 = p.R + self.one * S
            A = self.area(S)
            return (self.gamma * A * (self.U(r0 + vS) - self.U(r0))
                    + 0.5 * p.E * A * ((p.eps0 + dv) ** 2 - p.eps0**2))
        V = self._integrate(density)
        for m, S in self._points():
            r0 = p.R + self.one * S
            V += m * (self.U(r0 + v(S)[0]) - self.U(r0))
        return V

    def kinetic(self, qdot):
        """Radial kinetic energy (J) of the velocity field qdot."""
        vdot = self.field(qdot)
        T = 0.5 * self._integrate(lambda S: self.gamma * self.area(S) * vdot(S)[0] ** 2)
        return T + sum(0.5 * m * vdot(S)[0] ** 2 for m, S in self._points(kinetic=True))


def _case(p, where, inertia=False):
    return p if where == "none" else _with_climber(p, where, inertia)


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["none", "lower", "upper"])
def test_potential_is_the_continuum_energy(p_thesis, build_model, method, size, where):
    # Replaces `potential(0) == 0`, true by construction (V(q) - V(0) computed from dr = J q).
    p = _case(p_thesis, where)
    m = build_model(p, method, size)
    ref = ContinuumEnergy(p, method, size)
    for seed in (1, 2):
        q = np.random.default_rng(seed).normal(size=m.n) * 2 * KM
        assert m.potential(q) == pytest.approx(ref.potential(q), rel=TOL[method]["V"])


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["none", "lower", "upper"])
def test_generalized_force_is_minus_gradient_of_the_continuum_energy(p_thesis, build_model, method, size,
                                                                     where):
    # Thesis preset: q = 0 is not an equilibrium, so every term of Q is exercised. Central differences of
    # the independent V with a 100 m step (truncation ~ 1e-10 relative at 100 m, 1.6e-8 at 1 km; quad
    # noise ~ 2e-9 at 10 m).
    p = _case(p_thesis, where)
    m = build_model(p, method, size)
    ref = ContinuumEnergy(p, method, size)
    q = np.random.default_rng(1).normal(size=m.n) * 2 * KM
    Q = m.generalized_force(q)
    h = 100.0
    grad = np.array([(ref.potential(q + h * e) - ref.potential(q - h * e)) / (2 * h) for e in np.eye(m.n)])
    assert np.max(np.abs(grad + Q)) <= TOL[method]["Q"] * np.max(np.abs(Q))


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where", ["none", "lower", "upper"])
@pytest.mark.parametrize("inertia", [False, True])
def test_generalized_force_is_minus_gradient(p_thesis, build_model, method, size, where, inertia):
    # Self-consistency of Model.potential and Model.generalized_force (coded separately).
    p = _case(p_thesis, where, inertia)
    m = build_model(p, method, size)
    rng = np.random.default_rng(1)
    q = rng.normal(size=m.n) * 2 * KM
    Q = m.generalized_force(q)
    grad = np.array([(m.potential(q + STEP * e) - m.potential(q - STEP * e)) / (2 * STEP)
                     for e in np.eye(m.n)])
    assert np.max(np.abs(grad + Q)) <= FD_TOL * np.max(np.abs(Q))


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
    # (H = H^T is not asserted: K - J^T diag(.) J is symmetric by construction, so it could not fail.)


@pytest.mark.parametrize("method,size", BASES)
@pytest.mark.parametrize("where,inertia",
                         [("none", False), ("lower", True), ("upper", True), ("upper", False)])
def test_mass_matrix_is_the_continuum_kinetic_energy(preset_params, build_model, to_dense, method, size,
                                                     where, inertia):
    # Replaces "M is symmetric positive definite": symmetry holds by construction (J^T diag(w) J).
    # 1/2 qdot^T M qdot against the kinetic energy of the continuous velocity field (independent quadrature),
    # for random qdot; with the climber's radial inertia on its point mass must be in, off it must not.
    p = _case(preset_params, where, inertia)
    m = build_model(p, method, size)
    ref = ContinuumEnergy(p, method, size)
    M = to_dense(m.M)
    for seed in (5, 6, 7):
        v = np.random.default_rng(seed).normal(size=m.n)
        assert 0.5 * v @ M @ v == pytest.approx(ref.kinetic(v), rel=TOL[method]["T"])
    assert np.linalg.eigvalsh(M).min() > 0  # no coordinate without inertia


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


@pytest.mark.parametrize("method,size", BASES)
def test_energy_is_the_continuum_energy(p_thesis, build_model, method, size):
    # Replaces a comparison of Model.energy with its own definition 1/2 v^T M v + potential(q).
    p = _with_climber(p_thesis, "lower", inertia=True)
    m = build_model(p, method, size)
    ref = ContinuumEnergy(p, method, size)
    rng = np.random.default_rng(5)
    for _ in range(2):
        q, v = rng.normal(size=m.n) * KM, rng.normal(size=m.n) * 10.0  # m, m/s
        E = ref.kinetic(v) + ref.potential(q)
        assert m.energy(q, v) == pytest.approx(E, rel=TOL[method]["E"])


def test_sparse_fem_equals_dense_fem(p_thesis):
    # Replaces a test that only checked the storage type. The same FEM model once with sparse J, D (sparse
    # M, K, H: splu right-hand side, shift-invert eigsh, spsolve Newton) and once densified (cho_solve
    # right-hand side, eigh, solve; and then also CyRK + the numba kernel). Thesis preset, which moves by km.
    # Measured: equilibria 8.8e-10 m apart (station at -3.78 km), periods 2.9e-13 relative, 6 h from rest
    # (DOP853, rtol 1e-10, atol 1e-6 m) 2.3e-9 m (scipy dense) and 3.1e-9 m (CyRK dense) apart, swing
    # 8.1 km. Bounds 1e-6 m, 1e-10, 1e-6 m. A transposed or mis-scaled sparse product is O(km).
    ms = fem.build(p_thesis, 20)
    md = dataclasses.replace(ms, J=ms.J.toarray(), D=ms.D.toarray())
    assert ms.sparse and not md.sparse
    eq_s, eq_d = solve_equilibrium(ms), solve_equilibrium(md)
    assert abs(ms.probes["station"] @ eq_s.q) > 1 * KM
    np.testing.assert_allclose(eq_s.q, eq_d.q, rtol=0, atol=1e-6)
    T_s = linear_modes(ms, eq_s.q, 6).period
    T_d = linear_modes(md, eq_d.q, 6).period
    np.testing.assert_allclose(T_s, T_d, rtol=1e-10)
    z = np.zeros(ms.n)
    runs = {name: integrate(model, z, z, 6 * 3600.0, 61, rtol=1e-10, atol_m=1e-6, backend=backend)
            for name, model, backend in (("sparse", ms, "scipy"), ("dense", md, "scipy"),
                                         ("cyrk", md, "cyrk"))}
    assert runs["cyrk"].integrator.startswith("CyRK")
    swing = np.ptp(ms.probes["station"] @ runs["sparse"].q)
    assert swing > 1 * KM
    for name in ("dense", "cyrk"):
        assert np.max(np.abs(runs[name].q - runs["sparse"].q)) < 1e-6, name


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
