"""Three independent computations of the linear periods, and the thesis' matrix form (3.57)-(3.86).

* assumed modes (global sines, eqs. 3.3-3.4) and linear FEM share :class:`sepipe.physics.discretization.model.Model`;
* :mod:`sepipe.physics.longitudinal.shooting` integrates the linearised continuum ODE and shares nothing but Params.

Measured (consistent preset, m_s = 200 t, command in docs/derivation.md "Verification"):
shooting 5.758440 / 2.122251 / 1.024164 h; FEM 800 elements lower by 1.35e-6 / 7.8e-7 / 1.02e-6
(relative), converging as h^2 (error ratio 200 -> 800 elements = 15.99); the Richardson extrapolation of
FEM 200/800 matches shooting to 1e-9. Assumed modes: T_shoot - T_AM = 0.0976 / 0.0452 / 0.0183 h (mode 1)
at N = 5 / 10 / 20: slow, algebraic convergence (every sine has zero slope at xi = 1, see docs).
"""
from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from sepipe.physics.discretization import assumed_modes
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.shooting import equilibrium_defects, shooting_periods

HOUR = 3600.0
KM = 1e3
N_LIST = (5, 10, 20)


@pytest.fixture(scope="module")
def periods(p_consistent):
    """First three periods (s): shooting, FEM at 200/800/3200 elements, AM at N = 5/10/20."""
    p = p_consistent
    out = {"shoot": shooting_periods(p, 3)}
    for ne in (200, 800, 3200):
        out[f"fem{ne}"] = linear_modes(fem.build(p, ne), None, 3).period[:3]
    for N in N_LIST:
        out[f"am{N}"] = linear_modes(assumed_modes.build(p, N), None, 3).period[:3]
    return out


def test_shooting_periods_regression(periods):
    # Regression pin of this code's own shooting output (rtol 1e-6, 1000x the shooting's own rtol
    # sensitivity of 5e-12). Independent sources for the same numbers: the FEM (a second discretization,
    # h^2-extrapolated to 1e-9 in test_shooting_agrees_with_fem), the closed-form 2-DOF limit
    # (test_shooting_massless_ribbon_limit) and the fixed-free rod (test_closed_form, to 1e-13).
    np.testing.assert_allclose(periods["shoot"] / HOUR, [5.758440, 2.122251, 1.024164], rtol=1e-6)
    assert np.all(np.diff(periods["shoot"]) < 0)


def test_assumed_modes_converge_toward_fem(periods):
    # |T_AM(N) - T_FEM| must shrink with N for each of the first three modes (FEM 800 elements is 1e-6
    # from the continuum, far below the AM gaps of 1e-2..1e-3). Rayleigh-Ritz: the AM frequencies are
    # upper bounds, so the AM periods lie below and rise toward the limit.
    ref = periods["fem800"]
    gaps = np.array([ref - periods[f"am{N}"] for N in N_LIST])  # (3 N-values, 3 modes), s
    assert np.all(gaps > 0)
    assert np.all(np.diff(gaps, axis=0) < 0)
    # measured gaps of mode 1 (h): 0.0975, 0.0452, 0.0183 -> at least a factor 1.8 per doubling of N
    assert np.all(gaps[:-1, 0] / gaps[1:, 0] > 1.8)
    # Regression pin of the AM's own gaps; their reference, FEM 800, is a second method (1e-6 from the
    # shooting continuum), and the same gaps measured against shooting differ by 7.8e-6 h, the FEM 800
    # error (bound 3e-5 h).
    np.testing.assert_allclose(gaps[:, 0] / HOUR, [0.09754, 0.04518, 0.01833], rtol=2e-3)
    gaps_shoot = np.array([periods["shoot"][0] - periods[f"am{N}"][0] for N in N_LIST])
    np.testing.assert_allclose(gaps_shoot, gaps[:, 0], rtol=0, atol=3e-5 * HOUR)


def test_fem_converges_second_order(periods):
    s = periods["shoot"]
    e200, e800, e3200 = (s - periods[f"fem{n}"] for n in (200, 800, 3200))
    assert np.all(e200 > 0) and np.all(e800 > 0)  # consistent-mass FEM: periods from below
    assert np.max(np.abs(periods["fem200"] / periods["fem800"] - 1)) < 5e-5  # measured 2.2e-5
    # linear elements: error ~ h^2, so 4x the elements -> 16x smaller error (measured 15.99 for all three)
    np.testing.assert_allclose(e200 / e800, 16.0, rtol=0.02)
    np.testing.assert_allclose(e800 / e3200, 16.0, rtol=0.05)


def test_shooting_agrees_with_fem(periods):
    s = periods["shoot"]
    # FEM 800: measured 1.35e-6 max relative; bound 3e-6
    assert np.max(np.abs(periods["fem800"] / s - 1)) < 3e-6
    # FEM 3200: measured 8.4e-8; bound 2e-7
    assert np.max(np.abs(periods["fem3200"] / s - 1)) < 2e-7
    # Richardson extrapolation of FEM 200/800 removes the h^2 term: measured 1e-9; bound 5e-9
    rich = periods["fem800"] + (periods["fem800"] - periods["fem200"]) / 15.0
    assert np.max(np.abs(rich / s - 1)) < 5e-9


@pytest.mark.parametrize("m_s", [50.0, 500.0])
def test_shooting_agrees_with_fem_other_station_masses(compose_params, m_s):
    # Same agreement at the ends of the thesis' station-mass range (measured 1.25e-6 and 1.51e-6).
    p = compose_params([f"station.mass_t={m_s}"])
    s = shooting_periods(p, 3)
    f = linear_modes(fem.build(p, 800), None, 3).period[:3]
    assert np.max(np.abs(f / s - 1)) < 3e-6


@pytest.mark.parametrize("m_s", [0.0, 200.0])
def test_shooting_massless_ribbon_limit(compose_params, m_s):
    # h -> infinity (1e12 km): F -> 0 and gamma = sigma/(g h) -> 0, the ribbon mass drops to 4 g while
    # the eq. 2.13 counterweight stays finite (664 t). What remains is two springs E A_m / L01, E A_m / L02
    # with the station and the counterweight, each softened by m (Omega^2 + 2 mu / r^3): a 2-DOF system
    # with an exact answer. Ribbon mass / total ~ 7e-9 sets the agreement (measured 1.3e-9); bound 3e-8.
    p = compose_params(["constants.char_height_km=1e12", f"station.mass_t={m_s}"])
    k1, k2 = p.E * p.A_m / p.L01, p.E * p.A_m / p.L02
    rS, rC = p.R + (1 + p.eps0) * p.L01, p.R + (1 + p.eps0) * p.L0
    soft = lambda r: p.Omega**2 + 2 * p.mu / r**3  # noqa: E731
    if m_s == 0.0:  # springs in series, counterweight alone
        exact = np.array([2 * np.pi / np.sqrt((k1 * k2 / (k1 + k2) - p.m_c * soft(rC)) / p.m_c)])
    else:
        H = np.array([[k1 + k2 - p.m_s * soft(rS), -k2], [-k2, k2 - p.m_c * soft(rC)]])
        exact = 2 * np.pi / np.sqrt(sla.eigh(H, np.diag([p.m_s, p.m_c]), eigvals_only=True))
    got = shooting_periods(p, exact.size)
    np.testing.assert_allclose(got, exact, rtol=3e-8)


def test_shooting_refuses_non_equilibrium(p_thesis, p_consistent, compose_params):
    # The linearisation is about v = 0, which must be an exact equilibrium.
    d = equilibrium_defects(p_consistent)
    assert max(d.values()) < 1e-13  # measured 3.3e-15
    with pytest.raises(ValueError, match="taper|station|counterweight"):
        shooting_periods(p_thesis)
    with pytest.raises(ValueError, match="counterweight"):
        shooting_periods(compose_params(["counterweight.scale=0.95"]))
    with pytest.raises(ValueError, match="m_e"):
        shooting_periods(p_consistent.with_(m_e=500.0, d_e=20000 * KM))
    with pytest.raises(ValueError, match="n"):
        shooting_periods(p_consistent, 0)


# --- the thesis' nondimensional matrix form, with the typos corrected --------------------------------------

def _thesis_form(p, N, n_gauss=200, printed=()):
    """Eqs. 3.39-3.86 as printed, corrected where docs/derivation.md says so (local indices i, j = 1..N):

    3.66 (-1)^(j+1) not (-1)^(i+1); 3.74 exp F2 not F2; 3.47 D_e = d_e / L01; 3.84 xi_1 -> 1 in the upper
    integral. ``printed`` lists equations to keep as printed instead ("3.47", "3.66", "3.74", "3.84"; for
    3.84 the stray xi_1 is read as the integration variable xi_2).
    Returns (Mhat, Khat, Fhat(qhat), Bhat) so that Mhat q'' + Khat q + Fhat(q) = Bhat (3.57).
    """
    x, w = np.polynomial.legendre.leggauss(n_gauss)
    xi, w = 0.5 * (x + 1), 0.5 * w
    one = 1 + p.eps0
    k = (np.arange(1, N + 1) - 0.5) * np.pi
    phi = np.sin(np.outer(xi, k))  # (G, N), eqs. 3.53-3.54
    dphi = np.cos(np.outer(xi, k)) * k
    e = (-1.0) ** np.arange(N)  # (-1)^(i+1)

    def Fhat(r):  # eqs. 3.55-3.56 with r = R + (stretched distance)
        return p.R**2 / (p.h * p.R_G * one) * (1.5 - p.R_G / r - r**2 / (2 * p.R_G**2))

    E1 = np.exp(Fhat(p.R + p.L01 * xi * one))
    E2 = np.exp(Fhat(p.R + (p.L01 + p.L02 * xi) * one))
    gamma = p.E * p.eps0 / (p.g * p.h)
    rho_hat = gamma * p.A_m * p.L01 / p.m_s  # 3.51
    Mc, Me = p.m_c / p.m_s, p.m_e / p.m_s  # 3.41-3.42
    Lam = p.E * p.A_m / (p.m_s * p.Omega**2 * p.L01)  # 3.43
    lam = p.mu / (p.R**3 * p.Omega**2)  # 3.44
    L1R, L2R, De, rr = p.L01 / p.R, p.L02 / p.R, p.d_e / p.L01, p.L02 / p.L01  # 3.45-3.48 (D_e fixed)
    if "3.47" in printed:
        De = p.d_e / p.R
    phiD = np.sin(k * De)
    ee = np.outer(e, e)
    I2 = w @ E2
    I2phi = (w * E2) @ phi

    M11 = rho_hat * (phi.T * (w * E1)) @ phi + (1 + Mc) * ee + ee * rho_hat * rr * I2  # 3.62
    M12 = Mc * ee + np.outer(e, rho_hat * rr * I2phi)  # 3.64
    M22 = rho_hat * rr * (phi.T * (w * E2)) @ phi + Mc * ee  # 3.68
    M21 = np.outer(rho_hat * rr * I2phi, e) + Mc * ee  # 3.66 corrected: (-1)^(j+1)
    if "3.66" in printed:
        M21 = np.outer(rho_hat * rr * I2phi * e, np.ones(N)) + Mc * ee
    M = np.block([[M11, M12], [M21, M22]])

    K11 = (-Me * np.outer(phiD, phiD) - rho_hat * (phi.T * (w * E1)) @ phi - (1 + Mc) * ee
           - rho_hat * rr * I2 * ee + Lam * (dphi.T * (w * E1)) @ dphi)  # 3.70
    K12 = -np.outer(e, rho_hat * rr * I2phi) - Mc * ee  # 3.72
    K22 = (-rho_hat * rr * (phi.T * (w * E2)) @ phi - Mc * ee
           + Lam / rr * (dphi.T * (w * E2)) @ dphi)  # 3.76
    K21 = -np.outer(rho_hat * rr * I2phi, e) - Mc * ee  # 3.74 with the exp restored
    if "3.74" in printed:
        K21 = -np.outer(rho_hat * rr * ((w * Fhat(p.R + (p.L01 + p.L02 * xi) * one)) @ phi), e) - Mc * ee
    K = np.block([[K11, K12], [K21, K22]])

    def F(q):  # 3.79, 3.81
        a, b = q[:N], q[N:]
        den_e = 1 + one * L1R * De + phiD @ a
        den_1 = 1 + one * L1R * xi + phi @ a
        den_s = 1 + one * L1R + e @ a
        den_2 = 1 + one * (L1R + L2R * xi) + e @ a + phi @ b
        den_c = 1 + one * (L1R + L2R) + e @ a + e @ b
        up = lam * rr * rho_hat * (w * E2 / den_2**2)
        f1 = (lam * Me * phiD / den_e**2 + lam * rho_hat * ((w * E1 / den_1**2) @ phi)
              + lam * e / den_s**2 + e * up.sum() + lam * Mc * e / den_c**2)
        f2 = up @ phi + lam * Mc * e / den_c**2
        return np.concatenate([f1, f2])

    x1 = xi if "3.84" in printed else 1.0  # the stray xi_1 of 3.84 (upper-ribbon integrand)
    B1 = (Me * (1 + L1R * De * one) * phiD + rho_hat * ((w * E1 * (1 + L1R * xi * one)) @ phi)
          + (1 + L1R * one) * e + rr * rho_hat * e * (w @ (E2 * (1 + (L1R * x1 + L2R * xi) * one)))
          + Mc * (1 + (L1R + L2R) * one) * e - Lam * L1R * p.eps0 * ((w * E1) @ dphi))  # 3.84
    B2 = (rr * rho_hat * ((w * E2 * (1 + (L1R + L2R * xi) * one)) @ phi) + Mc * (1 + (L1R + L2R) * one) * e
          - Lam * L1R * p.eps0 * ((w * E2) @ dphi))  # 3.86
    return M, K, F, np.concatenate([B1, B2])


@pytest.mark.parametrize("preset", ["consistent", "thesis"])
def test_code_matches_corrected_thesis_matrix_form(compose_params, preset):
    # Our SI model maps to (3.57) by q = R qhat, t = tau / Omega, forces / (m_s R Omega^2):
    #   Mhat = M / m_s,   Bhat - Khat qhat - Fhat(qhat) = Q(R qhat) / (m_s R Omega^2).
    # B, K q and F are each ~10..100 and cancel to the small Q, so the comparison is relative to |Bhat|;
    # both sides use converged Gauss quadrature (rtol 1e-11 is ~100x the measured 1e-13).
    N = 5
    p = compose_params([f"constants={preset}"]).with_(m_e=1000.0, d_e=20000 * KM)  # thesis 2.2.4 climber
    m = assumed_modes.build(p, N)
    Mh, Kh, Fh, Bh = _thesis_form(p, N)
    np.testing.assert_allclose(m.M / p.m_s, Mh, rtol=0, atol=1e-12 * np.abs(Mh).max())
    scale = np.abs(Bh).max()
    for q_hat in (np.zeros(2 * N), np.random.default_rng(7).normal(size=2 * N) * 1e-3):
        lhs = m.generalized_force(p.R * q_hat) / (p.m_s * p.R * p.Omega**2)
        rhs = Bh - Kh @ q_hat - Fh(q_hat)
        np.testing.assert_allclose(lhs, rhs, rtol=0, atol=1e-11 * scale)


@pytest.mark.parametrize("typo", ["3.47", "3.66", "3.74", "3.84"])
def test_thesis_typos_matter(compose_params, typo):
    # The corrected form is not a tautology: keeping any one printed variant breaks the agreement of the
    # test above by > 1e3 x its tolerance (3.66 in Mhat; 3.74, 3.84, 3.47 in the force balance).
    N = 5
    p = compose_params(["constants=thesis"]).with_(m_e=1000.0, d_e=20000 * KM)
    m = assumed_modes.build(p, N)
    Mh, Kh, Fh, Bh = _thesis_form(p, N, printed=(typo,))
    q_hat = np.random.default_rng(7).normal(size=2 * N) * 1e-3
    lhs = m.generalized_force(p.R * q_hat) / (p.m_s * p.R * p.Omega**2)
    err_force = np.abs(lhs - (Bh - Kh @ q_hat - Fh(q_hat))).max() / np.abs(Bh).max()
    err_mass = np.abs(m.M / p.m_s - Mh).max() / np.abs(Mh).max()
    assert max(err_force / 1e-11, err_mass / 1e-12) > 1e3
