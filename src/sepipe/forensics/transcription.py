"""The thesis' nondimensional matrix equation (3.57) transcribed AS PRINTED, with one switch per typo.

Forensic companion of :mod:`sepipe.physics.discretization.model`: instead of deriving the equations from the energies, this module
types in section 3.3 of the thesis term by term,

    M q'' + K q + F(q) = B                                                           (3.57)

with M from (3.61)-(3.68), K from (3.69)-(3.76), the gravity vector F(q) from (3.77)-(3.81) and the constant
vector B from (3.82)-(3.86), in the nondimensional variables (3.39)-(3.52):

    xi_1 = s_1/L01, xi_2 = s_2/L02, M_c = m_c/m_s, M_e = m_e/m_s, Lambda = E A_m/(m_s Omega^2 L01),
    lambda = mu/(R^3 Omega^2), L_1R = L01/R, L_2R = L02/R, D_e = d_e/L01 (see typo ``De_over_R``),
    r = L02/L01, tau = Omega t, q = q_dimensional/R, rho_hat_m = rho_m L01/m_s, q'' = d^2 q / d tau^2,

rho_m = gamma A_m, gamma = sigma/(g h), sigma = E eps0, and the tapers F_1, F_2 of (3.55)-(3.56). In (3.57)
``K q`` collects the linear -Omega^2 (centrifugal) terms and the elastic terms, ``F(q)`` all of gravity and
``B`` the constant centrifugal and pre-strain terms.

Every place where the print is wrong or ambiguous is a named switch in :data:`TYPOS`; modelling choices
and mistakes that are not in the print (mass terms dropped, ...) are in :data:`VARIANTS`. With no switch on,
the equations are the correct ones and reproduce :mod:`sepipe.physics.discretization.model` to round-off (tests/test_printed.py).
:data:`PRINTED` is the set of wrong symbols in single formulas (3.47, 3.66, 3.74, 3.84). The upper-block
index ranges are a separate ambiguity: the print gives j = N+1..2N for the upper coordinates and writes
phi_j(xi_2), (-1)^(j+1), pi^2 (i-1/2)(j-1/2) with that j; no switch means the intended local index j - N,
``upper_index_literal`` the literal j (upper basis sin((j-1/2) pi xi_2), j = N+1..2N). That literal
reading is the one that reproduces Tables 4.1 and 4.4 (docs/printed_equations.md).

The switch names are defined in :mod:`sepipe.forensics.switches`; the time integration and the linearization
of the assembled system are in :mod:`sepipe.forensics.dynamics`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable

import numpy as np

from ..physics.discretization.assumed_modes import default_quadrature
from ..physics.discretization.model import gauss_points
from ..physics.params import Params
from .switches import _check_switches


# --------------------------------------------------------------------------------------------------------
# nondimensional parameters (3.39)-(3.52) and tapers (3.55)-(3.56)
# --------------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Nondim:
    """Nondimensional parameters of eqs. (3.41)-(3.51) (all dimensionless)."""

    M_c: float  # (3.41) m_c / m_s
    M_e: float  # (3.42) m_e / m_s
    Lam: float  # (3.43) E A_m / (m_s Omega^2 L01)
    lam: float  # (3.44) mu / (R^3 Omega^2)
    L1R: float  # (3.45) L01 / R
    L2R: float  # (3.46) L02 / R
    D_e: float  # (3.47) climber position, d_e / L01 (or d_e / R with ``De_over_R``)
    r: float  # (3.48) L02 / L01
    rho_hat: float  # (3.51) rho_m L01 / m_s
    eps0: float


def nondim(p: Params, typos: Iterable[str] = ()) -> Nondim:
    """Parameters (3.41)-(3.51) from SI :class:`Params`; ``typos`` may alter D_e, Lambda, rho_hat."""
    s = _check_switches(typos)
    rho_m = p.gamma * p.A_m  # kg/m, rho_m = gamma A_m, gamma = sigma / (g h)   (2.3, 2.4)
    lam_len = p.R if "lambda_R" in s else p.L01
    return Nondim(
        M_c=p.m_c / p.m_s,
        M_e=p.m_e / p.m_s,
        Lam=p.E * p.A_m / (p.m_s * p.Omega**2 * lam_len),
        lam=p.mu / (p.R**3 * p.Omega**2),
        L1R=p.L01 / p.R,
        L2R=p.L02 / p.R,
        D_e=p.d_e / (p.R if "De_over_R" in s else p.L01),
        r=p.L02 / p.L01,
        rho_hat=rho_m * p.L01 / p.m_s * (0.5 if "rho_hat_half" in s else 1.0),
        eps0=p.eps0,
    )


def taper_lower(p: Params, xi1):
    """F_1(xi_1) of eq. (3.55) (-)."""
    x = p.R + p.L01 * np.asarray(xi1, float) * (1.0 + p.eps0)
    return p.R**2 / (p.h * p.R_G * (1.0 + p.eps0)) * (1.5 - p.R_G / x - x**2 / (2.0 * p.R_G**2))


def taper_upper(p: Params, xi2):
    """F_2(xi_2) of eq. (3.56) (-)."""
    x = p.R + (p.L01 + p.L02 * np.asarray(xi2, float)) * (1.0 + p.eps0)
    return p.R**2 / (p.h * p.R_G * (1.0 + p.eps0)) * (1.5 - p.R_G / x - x**2 / (2.0 * p.R_G**2))


# --------------------------------------------------------------------------------------------------------
# the printed system
# --------------------------------------------------------------------------------------------------------

@dataclass
class PrintedSystem:
    """Matrices of (3.57) for one parameter set, N and switch set (all dimensionless).

    ``M`` (2N, 2N) eqs. (3.61)-(3.68); ``K`` (2N, 2N) eqs. (3.69)-(3.76); ``B`` (2N,) eqs. (3.82)-(3.86);
    :meth:`F` is eqs. (3.77)-(3.81). ``station``, ``upper`` are the rows that give u_1(L01) - eps0 L01 and
    u_2(L02) - eps0 L02 in units of R from q.
    """

    params: Params
    n_modes: int
    typos: frozenset[str]
    nd: Nondim
    M: np.ndarray
    K: np.ndarray
    B: np.ndarray
    station: np.ndarray
    upper: np.ndarray
    _grav: dict = field(repr=False, default_factory=dict)

    @property
    def n(self) -> int:
        return 2 * self.n_modes

    def F(self, q):
        """Gravity vector F(q) of eqs. (3.77)-(3.81); works with complex q (complex-step derivatives)."""
        g = self._grav
        N = self.n_modes
        a, b = q[:N], q[N:]
        sa = g["e1"] @ a  # sum_j (-1)^(j+1) q_j, j = 1..N
        sb = g["su"] @ b  # sum_j (-1)^(j+1) q_j, j = N+1..2N
        f = np.zeros(self.n, dtype=np.result_type(q, float))
        # 3.79, term 2 (lower ribbon) and the denominators of terms 3 (station), 5 (counterweight)
        den1 = g["x1"] + g["P1"] @ a
        f[:N] += g["P1"].T @ (g["c1"] / den1**2)
        f[:N] += g["lam"] * g["e1"] / (g["xs"] + sa) ** 2
        den_c = g["xc"] + sa + sb
        f[:N] += g["lam"] * g["Mc"] * g["e1"] / den_c**2
        f[N:] += g["lam"] * g["Mc"] * g["su"] / den_c**2  # 3.81, term 2
        if g["upper_gravity"]:
            den2 = g["x2"] + sa + g["P2"] @ b
            w2 = g["c2"] / den2**2
            f[:N] += g["e1"] * np.sum(w2)  # 3.79, term 4
            f[N:] += g["P2"].T @ w2  # 3.81, term 1
        if g["Me"] != 0.0:  # 3.79, term 1 (climber)
            f[:N] += g["lam"] * g["Me"] * g["pe"] / (g["xe"] + g["pe"] @ a) ** 2
        return f

    def dF(self, q, h: float = 1e-30):
        """Jacobian dF/dq by complex steps (exact to round-off) (2N, 2N)."""
        q = np.asarray(q, float)
        J = np.empty((self.n, self.n))
        for j in range(self.n):
            dq = q.astype(complex)
            dq[j] += 1j * h
            J[:, j] = self.F(dq).imag / h
        return J

    def residual(self, q):
        """B - K q - F(q): the nondimensional generalized force (= M q'')."""
        return self.B - self.K @ q - self.F(q)

    def equilibrium(self, tol: float = 1e-14, max_iter: int = 50) -> np.ndarray:
        """Static solution K q + F(q) = B by Newton's method; raises RuntimeError if it fails."""
        q = np.zeros(self.n)
        scale = max(np.linalg.norm(self.B), 1.0)
        for _ in range(max_iter):
            res = self.residual(q)
            if np.linalg.norm(res) <= tol * scale:
                return q
            q = q + np.linalg.solve(self.K + self.dF(q), res)
        raise RuntimeError(f"printed equilibrium: Newton did not converge (|res| = {np.linalg.norm(res):.3e})")


def assemble(p: Params, n_modes: int = 5, typos: Iterable[str] = (), n_quad: int | None = None) -> PrintedSystem:
    """Build M, K, B and F(q) of eq. (3.57) as printed in section 3.3, with the given switches on.

    Parameters
    ----------
    p : Params
        SI parameters (see :func:`sepipe.pipeline.parameters.to_params`). The climber must be on the lower ribbon.
    n_modes : int
        N, modes per ribbon segment (2N coordinates).
    typos : iterable of str
        Names from :data:`TYPOS` and :data:`VARIANTS`; empty = the corrected equations.
    n_quad : int, optional
        Gauss points per segment (default: as :mod:`sepipe.physics.discretization.assumed_modes`, for the largest wave number).
    """
    s = _check_switches(typos)
    if p.m_e > 0.0 and p.d_e > p.L01:
        raise ValueError("printed equations: the climber must be on the lower ribbon (d_e <= L01)")
    nd = nondim(p, s)
    N = n_modes
    i = np.arange(1, N + 1)
    lit = "upper_index_literal" in s
    nu = i + N if (lit or "upper_basis_literal" in s) else i  # upper wave indices in phi_j(xi_2), pi (j - 1/2)
    su_idx = i + N if (lit or "upper_sign_literal" in s) else i  # indices in (-1)^(j+1) of the upper block
    kl = (i - 0.5) * np.pi
    ku = (nu - 0.5) * np.pi
    e1 = (-1.0) ** (i + 1)  # phi_i(1), lower
    su = (-1.0) ** (su_idx + 1)  # (-1)^(j+1), upper j as the print is read

    nq = default_quadrature(int(nu.max())) if n_quad is None else n_quad
    order = min(nq, 32)
    xg, wg = gauss_points(0.0, 1.0, int(np.ceil(nq / order)), order)
    P1, D1 = np.sin(np.outer(xg, kl)), np.cos(np.outer(xg, kl)) * kl  # phi_i(xi_1), d phi_i / d xi_1
    P2, D2 = np.sin(np.outer(xg, ku)), np.cos(np.outer(xg, ku)) * ku
    F1, F2 = taper_lower(p, xg), taper_upper(p, xg)
    E1, E2 = np.exp(F1), np.exp(F2)
    ope = 1.0 + nd.eps0
    rho, r, Mc, Me, Lam, lam = nd.rho_hat, nd.r, nd.M_c, nd.M_e, nd.Lam, nd.lam
    L1R, L2R = nd.L1R, nd.L2R
    pe = np.sin(kl * nd.D_e) if Me != 0.0 else np.zeros(N)  # phi_i(D_e)

    int_E2 = float(wg @ E2)  # int_0^1 exp F_2 d xi_2
    c2 = P2.T @ (wg * E2)  # int phi_j(xi_2) exp F_2 d xi_2
    c2_F = P2.T @ (wg * F2)  # the same with F_2 in place of exp F_2 (typo k21_F2)
    G1 = (P1.T * (wg * E1)) @ P1  # int phi_i phi_j exp F_1 d xi_1
    G2 = (P2.T * (wg * E2)) @ P2
    S1 = (D1.T * (wg * E1)) @ D1  # int exp F_1 pi^2 (i-1/2)(j-1/2) cos cos d xi_1
    S2 = (D2.T * (wg * E2)) @ D2
    EE = np.outer(e1, e1)  # (-1)^(i+j), lower-lower
    EU = np.outer(e1, su)  # (-1)^(i+j), lower i - upper j
    UU = np.outer(su, su)  # (-1)^(i+j), upper-upper
    station_coef = Me if "ks_me" in s else 1.0  # the "1" of (1 + M_c): station mass / m_s (3.18)

    # --- mass matrix (3.61)-(3.68)
    M11 = rho * G1 + (station_coef + Mc) * EE + EE * rho * r * int_E2  # (3.62)
    if "no_upper_rigid_mass" in s:
        M11 -= EE * rho * r * int_E2
    if "no_station_mass" in s:
        M11 -= station_coef * EE
    if "climber_inertia" in s:
        M11 += Me * np.outer(pe, pe)
    M12 = Mc * EU + np.outer(e1, rho * r * c2)  # (3.64): M_c (-1)^(i+j) + (-1)^(i+1) rho r int phi_j e^F2
    if "m21_sign" in s:  # (3.66) as printed: (-1)^(i+1) with i the (upper) row
        M21 = np.outer(su * rho * r * c2, np.ones(N)) + Mc * EU.T
    else:
        M21 = np.outer(rho * r * c2, e1) + Mc * EU.T  # (-1)^(j+1)
    M22 = rho * r * G2 + Mc * UU  # (3.68)
    if "no_cw_mass" in s:
        M11 -= Mc * EE
        M12 -= Mc * EU
        M21 -= Mc * EU.T
        M22 -= Mc * UU
    M = np.block([[M11, M12], [M21, M22]])

    # --- stiffness matrix (3.69)-(3.76): centrifugal (-Omega^2) part + elastic part
    C11 = -Me * np.outer(pe, pe) - rho * G1 - (station_coef + Mc) * EE - rho * r * int_E2 * EE  # (3.70)
    C12 = -np.outer(e1, rho * r * c2) - Mc * EU  # (3.72)
    C21 = -np.outer(rho * r * (c2_F if "k21_F2" in s else c2), e1) - Mc * EU.T  # (3.74)
    C22 = -rho * r * G2 - Mc * UU  # (3.76)
    C = np.block([[C11, C12], [C21, C22]])
    if "no_centrifugal_K" in s:
        C[:] = 0.0
    elif "centrifugal_K_flipped" in s:
        C = -C
    if "u2s_L01" in s:
        lam_up = Lam
    elif "u2s_L01_both" in s:
        lam_up = Lam * r
    else:
        lam_up = Lam / r  # (3.76) as printed
    K = C + np.block([[Lam * S1, np.zeros((N, N))], [np.zeros((N, N)), lam_up * S2]])

    # --- constant vector (3.82)-(3.86)
    if "b1_xi1" in s:
        xi1_up = xg  # xi_1 read as the integration variable
    elif "b1_xi1_zero" in s:
        xi1_up = np.zeros_like(xg)
    else:
        xi1_up = np.ones_like(xg)  # the station: s_1 = L01
    b1 = (Me * (1.0 + L1R * nd.D_e) * pe + Me * L1R * nd.eps0 * nd.D_e * pe  # (3.84) climber
          + rho * (P1.T @ (wg * E1 * (1.0 + L1R * xg * ope)))  # lower ribbon
          + station_coef * (1.0 + L1R * ope) * e1  # station
          + e1 * r * rho * float(wg @ (E2 * (1.0 + L1R * xi1_up * ope + L2R * xg * ope)))  # upper ribbon
          + Mc * (1.0 + (L1R + L2R) * ope) * e1  # counterweight
          - Lam * L1R * nd.eps0 * (D1.T @ (wg * E1)))  # pre-strain of the lower ribbon
    b2_el = Lam * L1R * nd.eps0 * (D2.T @ (wg * E2)) * (r if "u2s_L01_both" in s else 1.0)
    b2 = (r * rho * (P2.T @ (wg * E2 * (1.0 + L1R * ope + L2R * xg * ope)))  # (3.86)
          + Mc * (1.0 + (L1R + L2R) * ope) * su
          - b2_el)
    B = np.concatenate([b1, b2])

    grav = dict(
        e1=e1, su=su, lam=lam, Mc=Mc, Me=Me, pe=pe, P1=P1, P2=P2,
        c1=lam * rho * wg * E1, x1=1.0 + ope * L1R * xg,  # 3.79 term 2
        xs=1.0 + ope * L1R,  # 3.79 term 3 (station, weight lambda * 1)
        c2=lam * r * rho * wg * E2, x2=1.0 + L1R * ope + L2R * xg * ope,  # 3.79 term 4, 3.81 term 1
        xc=1.0 + ope * L1R + ope * L2R,  # counterweight
        xe=1.0 + L1R * nd.D_e + nd.eps0 * L1R * nd.D_e,  # 3.79 term 1 (climber)
        upper_gravity="no_upper_gravity" not in s,
    )
    zeros = np.zeros(N)
    return PrintedSystem(params=p, n_modes=N, typos=s, nd=nd, M=M, K=K, B=B,
                         station=np.concatenate([e1, zeros]), upper=np.concatenate([zeros, np.sin(ku)]),
                         _grav=grav)
