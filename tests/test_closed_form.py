"""Closed-form case: a uniform ribbon without gravity or rotation is a fixed-free elastic rod.

With mu = 0 and Omega = 0 the model has no gravity and no centrifugal term, and with a characteristic height
h = 1e30 m the taper exponent of eq. 2.5 is |F| <= R^2 / (h R_G) * O(10) ~ 1e-23, so exp F rounds to exactly
1.0: the area is A_m and the mass per unstretched length rho = gamma A_m everywhere, gamma = E eps0 / (g h)
set to GAMMA by the choice g = E eps0 / (GAMMA h). Nothing in design.py, model.py, fem.py, assumed_modes.py,
modal.py or integrate.py divides by mu or Omega (checked: they only multiply by them), so both are exactly 0
and no hook in design.py is needed. The rod is fixed at the ground (v(0) = 0) and free at the top; the
station and the counterweight are point masses m_s, m_c (0 unless stated). Its modes are
sin(kappa_k S), kappa_k = (2k - 1) pi / (2 L0), with periods

    T_k = 4 L0 / ((2k - 1) c),    c = sqrt(E A / rho) = sqrt(E / GAMMA),    L0 = L01 + L02 unstretched,

(e.g. Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, longitudinal vibration of prismatic
bars). L0, not the stretched length, because the model measures strain and mass per unstretched length. The
pre-strain eps0 only shifts the static equilibrium (the rod relaxes to v = -eps0 S); the model is linear, so
the periods about any state are the same.

What is exact, and to which precision:

* FEM, uniform mesh (L01 = L02): the consistent-mass linear-element eigenproblem has exactly the nodal sines
  sin(kappa_k S_n) as eigenvectors (the free-end row is half an interior row), with the discrete dispersion
  relation omega_h^2 = (6 c^2 / h^2) (1 - cos kappa h) / (2 + cos kappa h) (mass integrand quadratic, so
  3 Gauss points are exact). Periods match it to round-off, and the continuum to
  T_h / T - 1 = -(kappa h)^2 / 24 + O((kappa h)^4).
* FEM, the thesis' unequal segments: error between -(kappa h_max)^2/24 and -(kappa h_min)^2/24, O(h^2).
* Assumed modes: the sine basis is *not* exact here, contrary to the naive expectation. sin((i - 1/2) pi xi)
  are the modes of a single fixed-free rod, but the thesis basis puts one such family on each segment, and
  every lower-segment function has zero slope at the station (xi_1 = 1), while the rod's mode has slope
  kappa cos(kappa L01) != 0 there (for mode 1, kappa L01 < pi / 2 always). So the AM periods converge
  algebraically, ~ 1/N (the slow convergence docs/derivation.md describes for the real ribbon). What is exact:
  the AM matrices equal the analytic Ritz matrices of the sine basis (integrals of sin/cos products in closed
  form), so the AM periods equal the Ritz eigenvalues to round-off; Rayleigh-Ritz makes them lower bounds of
  T_k, approaching it as 1/N.
* Shooting (sepipe.physics.longitudinal.shooting) refuses the case: its precondition is that v = 0 be a static
  equilibrium of the taper (it divides by mu) and of the counterweight (m_c = 0 cannot hold the pre-tension).
  Its linearised operator (S4)-(S5) does not involve the equilibrium when mu = Omega = 0, so with the check
  bypassed it must, and does, reproduce T_k to round-off.
* With point masses m_s (station at S = L01) and m_c (top) the frequencies are the roots of the closed-form
  frequency equation of a two-segment rod (derived in :func:`frequency_equation`), checked against FEM and
  shooting.
"""
from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.optimize import brentq

from sepipe.physics.discretization import assumed_modes
from sepipe.physics import design
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal import shooting
from sepipe.physics.longitudinal.integrate import integrate
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.params import Params
from sepipe.physics.longitudinal.statics import solve_equilibrium

KM = 1e3
R = 6378.0 * KM
E = 1000e9  # Pa, the presets' Young's modulus
EPS0 = 0.035  # the presets' pre-strain
GAMMA = 1300.0  # kg/m^3, about the consistent preset's sigma / (g h) = 1298.9
A_M = 10e-6  # m^2
H = 1e30  # m: makes the taper exponent ~ 1e-23, i.e. exp F == 1.0 in double precision
C = np.sqrt(E / GAMMA)  # m/s, bar wave speed
THESIS_LENGTHS = (34617 * KM, 62001 * KM)  # thesis 2.2.2, unequal segments
EQUAL_LENGTHS = (50000 * KM, 50000 * KM)  # uniform FEM mesh


def rod(L01, L02, m_s=0.0, m_c=0.0, eps0=EPS0) -> Params:
    """Params of the uniform, non-gravitating, non-rotating ribbon (SI); gamma = E eps0 / (g h) = GAMMA."""
    return Params(R=R, mu=0.0, Omega=0.0, R_G=R + (1 + eps0) * L01, g=E * eps0 / (GAMMA * H), h=H, A_m=A_M,
                  E=E, eps0=eps0, L01=L01, L02=L02, m_s=m_s, m_c=m_c)


def closed_form_periods(p, n):
    """T_k = 4 L0 / ((2k - 1) c), k = 1..n (s)."""
    return 4 * p.L0 / ((2 * np.arange(1, n + 1) - 1) * C)


def wavenumbers(p, n):
    """kappa_k = (2k - 1) pi / (2 L0) (1/m)."""
    return (2 * np.arange(1, n + 1) - 1) * np.pi / (2 * p.L0)


def discrete_omega(kappa, h):
    """Consistent-mass linear-element dispersion relation, omega_h^2 = (6 c^2/h^2)(1 - cos kh)/(2 + cos kh).

    Written with 1 - cos x = 2 sin^2(x/2): at kappa h = pi/800 the difference 1 - cos loses 1e-11.
    """
    return np.sqrt(12 * C**2 / h**2 * np.sin(kappa * h / 2) ** 2 / (2 + np.cos(kappa * h)))


def frequency_equation(p, kappa):
    """Closed-form frequency equation of the rod with m_s at S = L01 and m_c at S = L0 (zero at each mode).

    Lower segment V = sin(kappa S); upper V = B cos(kappa (L0 - S)) + C' sin(kappa (L0 - S)). With
    lengths l_s = m_s / rho, l_c = m_c / rho (rho = GAMMA A_M; E A = rho c^2, omega = c kappa): the top,
    E A V'(L0) = m_c omega^2 V(L0), gives C' = -l_c kappa B; continuity at the station gives
    sin(a) = B [cos(b) - l_c kappa sin(b)] and the station jump E A [V'] = -m_s omega^2 V gives
    B [sin(b) + l_c kappa cos(b)] - cos(a) + l_s kappa sin(a) = 0, a = kappa L01, b = kappa L02. Eliminating
    B without dividing:
        f = sin(a) [sin(b) + l_c kappa cos(b)] + [l_s kappa sin(a) - cos(a)] [cos(b) - l_c kappa sin(b)].
    Checks: l_s = l_c = 0 gives -cos(kappa L0) (the fixed-free rod); l_s = 0 gives
    l_c kappa sin(kappa L0) - cos(kappa L0), i.e. beta tan beta = rho L0 / m_c, the textbook rod with a tip
    mass.
    """
    rho = GAMMA * A_M
    ls, lc = p.m_s / rho, p.m_c / rho
    a, b = kappa * p.L01, kappa * p.L02
    return (np.sin(a) * (np.sin(b) + lc * kappa * np.cos(b))
            + (ls * kappa * np.sin(a) - np.cos(a)) * (np.cos(b) - lc * kappa * np.sin(b)))


def frequency_equation_periods(p, n):
    """First n roots of :func:`frequency_equation` as periods (s): sign changes on a grid, then brentq."""
    # point masses only lower the frequencies (Rayleigh), so the first n roots lie below kappa_{n+1}
    k = np.linspace(0.0, (2 * n + 1) * np.pi / (2 * p.L0), 20001)[1:]
    f = frequency_equation(p, k)
    idx = np.nonzero(np.sign(f[1:]) != np.sign(f[:-1]))[0][:n]
    roots = np.array([brentq(lambda x: frequency_equation(p, x), k[i], k[i + 1], xtol=1e-30, rtol=1e-15)
                      for i in idx])
    assert roots.size == n
    return 2 * np.pi / (C * roots)


def test_the_rod_is_uniform_and_linear():
    # The preconditions of the closed form, checked on the code that builds the model.
    p = rod(*THESIS_LENGTHS)
    S = np.linspace(0.0, p.L0, 1001)
    assert np.all(design.area(p, S) == A_M)  # exp F == 1.0 exactly
    np.testing.assert_allclose(design.linear_density(p, S), GAMMA * A_M, rtol=1e-15)
    assert design.ribbon_mass(p) == pytest.approx(GAMMA * A_M * p.L0, rel=1e-13)
    m = fem.build(p, 20)
    q = np.random.default_rng(0).normal(size=m.n) * KM
    # mu = Omega = 0: Q(q) = -g - K q exactly, and the Hessian is K at every q
    np.testing.assert_allclose(m.generalized_force(q), -m.g_el - m.K @ q, rtol=0,
                               atol=1e-9 * np.abs(m.g_el).max())
    np.testing.assert_array_equal(m.stiffness(q).toarray(), m.K.toarray())


def test_fem_uniform_mesh_is_the_discrete_closed_form():
    # L01 = L02 and n elements per segment: uniform h = L0 / (2 n). Measured: periods equal the discrete
    # dispersion relation to 1.7e-13 (mode 1) and <= 2e-14 (modes 2-5) (bound 1e-11), and differ from T_k
    # by -6.4e-7 (mode 1) .. -5.2e-5 (mode 5), which is -(kappa h)^2/24 to 7e-7 .. 3.6e-5 of itself (bound
    # 1e-3; the rest is the (kappa h)^4 term).
    p = rod(*EQUAL_LENGTHS)
    n_el, n = 200, 5
    h = p.L0 / (2 * n_el)
    k = wavenumbers(p, n)
    omega_h = discrete_omega(k, h)
    T = linear_modes(fem.build(p, n_el), None, n).period
    np.testing.assert_allclose(T, 2 * np.pi / omega_h, rtol=1e-11)
    err = T / closed_form_periods(p, n) - 1
    np.testing.assert_allclose(err, -(k * h) ** 2 / 24, rtol=1e-3)
    assert np.all(err < 0)  # consistent mass: frequencies from above, periods from below


def test_fem_unequal_segments_converge_as_h_squared():
    # Thesis lengths: element sizes h1 = L01 / n, h2 = L02 / n. The relative period error lies between the
    # uniform-mesh errors -(kappa h_max)^2/24 and -(kappa h_min)^2/24, and quarters when n doubles.
    # Measured at n = 200: -1.0e-6 (mode 1) .. -6.3e-5 (mode 5); ratio n = 100 -> 200: 4.000 .. 4.00.
    p = rod(*THESIS_LENGTHS)
    n = 5
    k = wavenumbers(p, n)
    exact = closed_form_periods(p, n)
    errs = {}
    for n_el in (100, 200):
        errs[n_el] = linear_modes(fem.build(p, n_el), None, n).period / exact - 1
        h_min, h_max = sorted((p.L01 / n_el, p.L02 / n_el))
        assert np.all(errs[n_el] < -(k * h_min) ** 2 / 24)
        assert np.all(errs[n_el] > -(k * h_max) ** 2 / 24)
    np.testing.assert_allclose(errs[100] / errs[200], 4.0, rtol=2e-3)


def _sine_ritz_matrices(p, N):
    """Analytic Ritz matrices of the thesis sine basis for the uniform rod (no point masses), q = [a, b].

    v = sum a_i phi_i(S / L01) on the lower segment, v = sum a_i phi_i(1) + sum b_j phi_j(s2 / L02) on the
    upper, phi_i = sin(k_i xi), k_i = (i - 1/2) pi, phi_i(1) = e_i = (-1)^(i+1). With int_0^1 sin k_i sin k_j
    = int_0^1 cos k_i cos k_j = delta_ij / 2 and int_0^1 sin k_j = 1 / k_j (cos k_j = 0):
        M_aa = rho (L01 / 2 I + L02 e e^T),  M_ab = rho L02 e (1/k)^T,  M_bb = rho L02 / 2 I,
        K_aa = E A / L01 diag(k^2) / 2,       K_bb = E A / L02 diag(k^2) / 2,  K_ab = 0,
        g = E A eps0 [e, e]   (the pre-tension term int E A eps0 v' dS).
    """
    rho, EA = GAMMA * A_M, E * A_M
    k = (np.arange(1, N + 1) - 0.5) * np.pi
    e = (-1.0) ** np.arange(N)
    I = np.eye(N)
    M = rho * np.block([[p.L01 / 2 * I + p.L02 * np.outer(e, e), p.L02 * np.outer(e, 1 / k)],
                        [p.L02 * np.outer(1 / k, e), p.L02 / 2 * I]])
    K = EA / 2 * np.block([[np.diag(k**2) / p.L01, 0 * I], [0 * I, np.diag(k**2) / p.L02]])
    return M, K, EA * p.eps0 * np.concatenate([e, e])


@pytest.mark.parametrize("N", [5, 20])
def test_assumed_modes_are_the_analytic_ritz_problem(N):
    # Assembly (Gauss quadrature, end values, the upper ribbon riding on the station) against the closed-form
    # integrals above. Measured (largest entry error / largest entry): M 4e-16 / 6.5e-13, K 4e-16 / 1.4e-12,
    # g 7e-15 / 6e-14 at N = 5 / 20 (the 2N + 16 Gauss points of the model); periods 1.3e-15 / 1.4e-14.
    # Bounds 1e-11 and 1e-12.
    p = rod(*THESIS_LENGTHS)
    m = assumed_modes.build(p, N)
    M, K, g = _sine_ritz_matrices(p, N)
    np.testing.assert_allclose(m.M, M, rtol=0, atol=1e-11 * np.abs(M).max())
    np.testing.assert_allclose(m.K, K, rtol=0, atol=1e-11 * np.abs(K).max())
    np.testing.assert_allclose(m.g_el, g, rtol=0, atol=1e-11 * np.abs(g).max())
    ritz = 2 * np.pi / np.sqrt(sla.eigh(K, M, eigvals_only=True)[:5])
    np.testing.assert_allclose(linear_modes(m, None, 5).period, ritz, rtol=1e-12)


def test_assumed_modes_converge_to_the_rod_from_below():
    # Rayleigh-Ritz: AM frequencies are upper bounds, so the periods lie below T_k; the zero slope of every
    # lower-segment sine at the station (module docstring) makes the error O(1/N). Measured T_AM / T_k - 1 for
    # mode 1: -1.040e-2 (N = 5), -5.199e-3 (10), -2.598e-3 (20), -1.299e-3 (40): halves with each doubling
    # of N (ratios 2.000, 2.001, 2.001). Bounds: below T_k, ratio 2 within 2 %, and |error| < 1.1e-2 at N = 5.
    p = rod(*THESIS_LENGTHS)
    exact = closed_form_periods(p, 1)[0]
    err = np.array([linear_modes(assumed_modes.build(p, N), None, 1).period[0] / exact - 1
                    for N in (5, 10, 20, 40)])
    assert np.all(err < 0)
    assert abs(err[0]) < 1.1e-2
    np.testing.assert_allclose(err[:-1] / err[1:], 2.0, rtol=0.02)


def test_shooting_refuses_the_rod_but_its_ode_reproduces_it(monkeypatch):
    # The shooting check linearises about v = 0 and requires it to be a static equilibrium; with mu = 0 and a
    # free (massless) top it is not, and shooting must say so. Bypassing only that precondition, the
    # shooting ODE (S4)-(S5) with kappa = omega^2 is the rod: measured |T / T_k - 1| = 6e-14..7e-14
    # (3 modes); bound 1e-11 (its solve_ivp rtol is 1e-12).
    p = rod(*THESIS_LENGTHS)
    with pytest.raises(ValueError, match="taper|counterweight"), np.errstate(divide="ignore"):
        shooting.shooting_periods(p, 3)  # its taper defect divides by mu: inf
    monkeypatch.setattr(shooting, "_check", lambda p: None)
    np.testing.assert_allclose(shooting.shooting_periods(p, 3), closed_form_periods(p, 3), rtol=1e-11)


@pytest.mark.parametrize("m_s,m_c", [(0.0, 330e3), (200e3, 0.0), (200e3, 330e3)])
def test_point_masses_against_the_frequency_equation(monkeypatch, m_s, m_c):
    # Thesis masses on the rod (rod mass rho L0 = 1256 t). The frequency equation is closed form; its roots
    # by brentq. FEM 400 elements per segment, h^2 error, periods from below: measured -9e-8 .. -5.2e-6
    # relative (3 modes, all three mass cases); bound 1e-5. Shooting (precondition bypassed as above):
    # measured <= 7.1e-14; bound 1e-11.
    p = rod(*THESIS_LENGTHS, m_s=m_s, m_c=m_c)
    exact = frequency_equation_periods(p, 3)
    fe = linear_modes(fem.build(p, 400), None, 3).period
    np.testing.assert_allclose(fe, exact, rtol=1e-5)
    assert np.all(fe < exact)
    monkeypatch.setattr(shooting, "_check", lambda p: None)
    np.testing.assert_allclose(shooting.shooting_periods(p, 3), exact, rtol=1e-11)


def test_frequency_equation_limits():
    # The frequency equation itself against the two textbook limits (no masses; a tip mass only).
    p = rod(*THESIS_LENGTHS)
    np.testing.assert_allclose(frequency_equation_periods(p, 4), closed_form_periods(p, 4), rtol=1e-13)
    pc = rod(*THESIS_LENGTHS, m_c=330e3)
    beta = 2 * np.pi / (C * frequency_equation_periods(pc, 3)) * pc.L0
    np.testing.assert_allclose(beta * np.tan(beta), GAMMA * A_M * pc.L0 / pc.m_c, rtol=1e-9)


def test_fem_statics_is_closed_form():
    # With no body force the pre-strained rod relaxes to zero strain, v = -eps0 S, which linear elements
    # represent exactly (K q = -g for the nodal values of -eps0 S). Measured error 4.8e-8 m on
    # displacements up to 3.4e6 m; bound 1e-6 m.
    p = rod(*THESIS_LENGTHS)
    m = fem.build(p, 50)
    S = fem.nodes(p, 50)[1:]
    eq = solve_equilibrium(m)
    np.testing.assert_allclose(eq.q, -p.eps0 * S, rtol=0, atol=1e-6)
    assert m.probes["counterweight"] @ eq.q == pytest.approx(-p.eps0 * p.L0, rel=1e-13)


# Trajectories: a pre-strain of 1e-9 keeps the static offset eps0 S below 0.1 m, so that the integrators'
# relative tolerance acts on the 1 km oscillation and not on a 1e6 m static offset.
TINY_EPS0 = 1e-9


def test_fem_mode_trajectory_is_closed_form():
    # Started at v = -eps0 S + A sin(kappa_1 S) at rest, the exact solution of the uniform-mesh FEM is
    # v_n(t) = -eps0 S_n + A sin(kappa_1 S_n) cos(omega_h t) (the nodal sine is an eigenvector, see above).
    # scipy DOP853 through the sparse path at rtol 1e-12, 2 periods: measured max error 2.5e-9 m for
    # A = 1 km; bound 1e-7 m. The absolute tolerance must be small too: the highest FEM mode (omega_max /
    # omega_1 ~ 2 sqrt(3) n_el / pi) limits the explicit step, and at that stability edge DOP853 lets its
    # amplitude drift to ~ 1e3 atol (measured 1.7e-7 m at atol 1e-9 m, 2.5e-9 m at 1e-12 m).
    p = rod(*EQUAL_LENGTHS, eps0=TINY_EPS0)
    n_el = 25
    m = fem.build(p, n_el)
    S = fem.nodes(p, n_el)[1:]
    q_eq = -p.eps0 * S
    h = p.L0 / (2 * n_el)
    k = wavenumbers(p, 1)[0]
    omega_h = discrete_omega(k, h)
    shape = 1 * KM * np.sin(k * S)
    tr = integrate(m, q_eq + shape, np.zeros(m.n), 2 * 2 * np.pi / omega_h, 41, rtol=1e-12, atol_m=1e-12,
                   backend="scipy")
    exact = q_eq[:, None] + shape[:, None] * np.cos(omega_h * tr.t)[None, :]
    assert tr.integrator.startswith("scipy")
    assert np.max(np.abs(tr.q - exact)) < 1e-7


@pytest.mark.parametrize("backend", ["scipy", "cyrk"])
def test_assumed_modes_mode_trajectory_is_closed_form(backend):
    # The AM rod is a linear system M q'' = -g - K q: started at q* + phi_1 (phi_1 the first eigenvector of
    # (K, M), scaled to move the station 1 km), its exact solution is q* + phi_1 cos(omega_1 t). Both
    # integrators at rtol 1e-12, atol 1e-12 m over 2 periods: measured max error 1.75e-9 m (scipy) and
    # 1.73e-9 m (cyrk); bound 1e-7 m. A sign slip in the compiled kernel or a wrong M^-1 K would be O(1 km).
    p = rod(*THESIS_LENGTHS, eps0=TINY_EPS0)
    m = assumed_modes.build(p, 5)
    q_eq = -np.linalg.solve(m.K, m.g_el)
    lam, vec = sla.eigh(m.K, m.M)
    phi = vec[:, 0] * KM / (m.probes["station"] @ vec[:, 0])
    omega = np.sqrt(lam[0])
    tr = integrate(m, q_eq + phi, np.zeros(m.n), 2 * 2 * np.pi / omega, 41, rtol=1e-12, atol_m=1e-12,
                   backend=backend)
    exact = q_eq[:, None] + phi[:, None] * np.cos(omega * tr.t)[None, :]
    assert tr.integrator.startswith("CyRK" if backend == "cyrk" else "scipy")
    assert np.max(np.abs(tr.q - exact)) < 1e-7
