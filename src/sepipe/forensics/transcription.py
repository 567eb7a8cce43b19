"""The thesis' nondimensional matrix equation (3.57) transcribed AS PRINTED, with one switch per typo.

Forensic companion of :mod:`sepipe.model`: instead of deriving the equations from the energies, this module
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
the equations are the correct ones and reproduce :mod:`sepipe.model` to round-off (tests/test_printed.py).
:data:`PRINTED` is the set of wrong symbols in single formulas (3.47, 3.66, 3.74, 3.84). The upper-block
index ranges are a separate ambiguity: the print gives j = N+1..2N for the upper coordinates and writes
phi_j(xi_2), (-1)^(j+1), pi^2 (i-1/2)(j-1/2) with that j; no switch means the intended local index j - N,
``upper_index_literal`` the literal j (upper basis sin((j-1/2) pi xi_2), j = N+1..2N). That literal
reading is the one that reproduces Tables 4.1 and 4.4 (docs/printed_equations.md).

Usage::

    p = sepipe.params_config.to_params(sepipe.compose(["constants=thesis", "station.mass_t=50"]))
    run = simulate_printed(p, 5, {"k21_F2"})          # dict: t_h, station_km, ...
    linear_period_printed(p, 5, {"k21_F2"})            # first period (h)

``python -m sepipe.printed`` measures every hypothesis against Tables 4.1, 4.2 and 4.4 and prints the
markdown of docs/printed_equations.md.
"""
from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass, field
from typing import Iterable

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from ..physics.assumed_modes import default_quadrature
from ..physics.model import gauss_points
from ..physics.params import HOUR, KM, TONNE, Params

# --------------------------------------------------------------------------------------------------------
# switches
# --------------------------------------------------------------------------------------------------------

#: Typos and ambiguities of the printed text: switch name -> what turning it on does.
TYPOS: dict[str, str] = {
    "k21_F2": "3.74: K21 integrand F_2(xi_2) instead of exp[F_2(xi_2)]",
    "m21_sign": "3.66: M21 sign (-1)^(i+1) (row index) instead of (-1)^(j+1) (column index)",
    "b1_xi1": "3.84: xi_1 inside the upper-ribbon integral read as the integration variable xi_2 "
              "(correct: the station, xi_1 = 1)",
    "b1_xi1_zero": "3.84: xi_1 inside the upper-ribbon integral taken as 0",
    "De_over_R": "3.47: D_e = d_e/R in phi_i(D_e) and in 1 + L_1R D_e (1+eps0) (3.70, 3.79, 3.84); "
                 "the equations need D_e = d_e/L01",
    "u2s_L01": "3.37: L01 in the upper strain, derivative 3.38 with L02: K22 elastic Lambda instead of "
               "Lambda/r (the printed 3.76 has Lambda/r)",
    "u2s_L01_both": "3.37 and 3.38 both with L01 (energy-consistent): K22 elastic Lambda r, B2 "
                    "pre-strain term times r",
    "ks_me": "3.18: station kinetic energy with m_e instead of m_s: M11, K11 and B1 station terms "
             "1 -> M_e (the printed 3.62, 3.70, 3.84 have 1)",
    "upper_index_literal": "3.64-3.81: upper indices j = N+1..2N used literally, i.e. upper basis "
                           "sin((j-1/2) pi xi_2) with j = N+1..2N (signs consistent)",
    "upper_sign_literal": "3.64-3.81: only the signs (-1)^(j+1), (-1)^(i+j) of the upper block use the "
                          "literal j = N+1..2N (basis stays j - N)",
    "upper_basis_literal": "3.64-3.81: only the upper basis sin((j-1/2) pi xi_2), pi (j-1/2) uses the "
                           "literal j = N+1..2N (signs stay (-1)^(j-N+1))",
    "lambda_R": "3.43 read with R: Lambda = E A_m/(m_s Omega^2 R) in K and B",
    "rho_hat_half": "3.51/2.3: rho_m = gamma A_m with gamma from sigma = 70 GPa (strength without the "
                    "safety factor 2): rho_hat_m halved",
}

#: Hypotheses that are not typos of the print.
VARIANTS: dict[str, str] = {
    "no_upper_rigid_mass": "M11 without (-1)^(i+j) rho_hat r int exp F_2 (upper ribbon riding on the station)",
    "no_station_mass": "M11 without the station term 1 (m_s missing from the mass matrix)",
    "no_cw_mass": "M without the counterweight terms M_c (-1)^(i+j)",
    "no_upper_gravity": "F without the upper-ribbon gravity integrals (3.79 4th term, 3.81 1st term)",
    "no_centrifugal_K": "K without the linear centrifugal terms (elastic only)",
    "centrifugal_K_flipped": "K centrifugal terms with + sign",
    "climber_inertia": "M11 + M_e phi_i(D_e) phi_j(D_e) (the climber's radial inertia, absent in 3.11)",
}

#: The switches that the printed equations (3.57)-(3.86) literally contain.
PRINTED = frozenset({"k21_F2", "m21_sign", "b1_xi1", "De_over_R"})

SIDEREAL_DAY_H = 23.9344696
OMEGA_SIDEREAL = 2.0 * math.pi / (SIDEREAL_DAY_H * HOUR)


def _check_switches(typos: Iterable[str]) -> frozenset[str]:
    s = frozenset(typos)
    unknown = s - set(TYPOS) - set(VARIANTS)
    if unknown:
        raise ValueError(f"unknown typo/variant switch(es): {sorted(unknown)}; "
                         f"known: {sorted(TYPOS) + sorted(VARIANTS)}")
    if {"b1_xi1", "b1_xi1_zero"} <= s:
        raise ValueError("b1_xi1 and b1_xi1_zero are alternatives")
    if {"u2s_L01", "u2s_L01_both"} <= s:
        raise ValueError("u2s_L01 and u2s_L01_both are alternatives")
    if "upper_index_literal" in s and s & {"upper_sign_literal", "upper_basis_literal"} or \
            {"upper_sign_literal", "upper_basis_literal"} <= s:
        raise ValueError("upper_sign_literal + upper_basis_literal are alternatives to upper_index_literal "
                         "(which is both)")
    return s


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
        SI parameters (see :func:`sepipe.params_config.to_params`). The climber must be on the lower ribbon.
    n_modes : int
        N, modes per ribbon segment (2N coordinates).
    typos : iterable of str
        Names from :data:`TYPOS` and :data:`VARIANTS`; empty = the corrected equations.
    n_quad : int, optional
        Gauss points per segment (default: as :mod:`sepipe.assumed_modes`, for the largest wave number).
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


# --------------------------------------------------------------------------------------------------------
# time integration and linear periods
# --------------------------------------------------------------------------------------------------------

def simulate_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = (), duration_h: float = 24.0,
                     *, output_step_min: float = 2.0, method: str = "DOP853", rtol: float = 1e-9,
                     atol_m: float = 1e-4, q0=None, system: PrintedSystem | None = None) -> dict:
    """Integrate eq. (3.57) in tau = Omega t from rest (q = 0, thesis 4.1) with scipy's ``solve_ivp``.

    Parameters
    ----------
    params : Params
        SI parameters.
    n_modes : int
        N (2N generalized coordinates).
    typos : set of str
        Switches from :data:`TYPOS` / :data:`VARIANTS`.
    duration_h : float
        Simulated time (h); 24 h is tau = 0..2 pi for Omega = 2 pi / 24 h.
    output_step_min : float
        Output sampling (min).
    method, rtol, atol_m : str, float, float
        ``solve_ivp`` method and tolerances; ``atol_m`` is the absolute tolerance of a displacement in metres
        (q tolerance atol_m / R; velocities atol_m 1e-2 s^-1 / (R Omega)), as in :func:`sepipe.integrate`.
    q0 : array, optional
        Initial nondimensional coordinates (default 0); the initial velocity is zero.

    Returns
    -------
    dict
        ``t_h`` (h), ``station_km`` (u_1(L01) - eps0 L01, km), ``u1_km`` (absolute u_1(L01), km),
        ``upper_km`` (u_2(L02) - eps0 L02, km), ``counterweight_km`` (km), ``q`` (2N, nt, nondimensional),
        ``tau``, ``nfev``, ``typos``, ``system``.
    """
    p = params
    sysm = assemble(p, n_modes, typos) if system is None else system
    n = sysm.n
    Minv = np.linalg.inv(sysm.M)
    MB, MK = Minv @ sysm.B, Minv @ sysm.K
    F = sysm.F

    def rhs(tau, y):
        q = y[:n]
        return np.concatenate([y[n:], MB - MK @ q - Minv @ F(q)])

    tau_end = p.Omega * duration_h * HOUR
    n_out = int(round(duration_h * 60.0 / output_step_min)) + 1
    tau_eval = np.linspace(0.0, tau_end, n_out)
    y0 = np.zeros(2 * n)
    if q0 is not None:
        y0[:n] = q0
    atol = np.concatenate([np.full(n, atol_m / p.R), np.full(n, atol_m * 1e-2 / (p.R * p.Omega))])
    sol = solve_ivp(rhs, (0.0, tau_end), y0, method=method, t_eval=tau_eval, rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)):
        raise RuntimeError(f"printed integration failed: {sol.message}")
    q = sol.y[:n]
    station = p.R * (sysm.station @ q) / KM
    upper = p.R * (sysm.upper @ q) / KM
    return dict(t_h=sol.t / p.Omega / HOUR, tau=sol.t, station_km=station, u1_km=station + p.eps0 * p.L01 / KM,
                upper_km=upper, counterweight_km=station + upper, q=q, nfev=int(sol.nfev),
                typos=sysm.typos, system=sysm)


@dataclass(frozen=True)
class Linear:
    """Linearization of eq. (3.57) about its static solution (see :func:`linearize`).

    ``periods`` (h, longest first; NaN where omega^2 <= 0), ``status``: ``ok``, ``unstable`` (some
    omega^2 <= 0), ``flutter`` (complex omega^2 from non-symmetric M or K) or ``no equilibrium``;
    ``station_eq_km`` static station offset u_1H (km); ``t_h``, ``station_km``, ``upper_km``: the linear
    response from rest at q = 0 (km), superposed from the modes (a cheap stand-in for the nonlinear run).
    """

    periods: np.ndarray
    status: str
    station_eq_km: float
    t_h: np.ndarray
    station_km: np.ndarray
    upper_km: np.ndarray

    @property
    def first_period(self) -> float:
        return float(self.periods[0]) if self.status == "ok" else float("nan")


def linearize(params: Params, n_modes: int = 5, typos: Iterable[str] = (), duration_h: float = 24.0,
              output_step_min: float = 2.0, system: PrintedSystem | None = None) -> Linear:
    """Static solution of eq. (3.57), its linear modes and the linear from-rest response.

    M x'' + H x = 0 with H = K + dF/dq at the static q*, x = q - q*, x(0) = -q*, x'(0) = 0:
    x(tau) = V cos(sqrt(W) tau) V^-1 x(0) with M^-1 H = V W V^-1 (general eigenproblem, M and H may be
    non-symmetric under some switches).
    """
    p = params
    sysm = assemble(p, n_modes, typos) if system is None else system
    n_out = int(round(duration_h * 60.0 / output_step_min)) + 1
    t_h = np.linspace(0.0, duration_h, n_out)
    nan = np.full(n_out, np.nan)
    try:
        q_eq = sysm.equilibrium()
    except (RuntimeError, np.linalg.LinAlgError):
        return Linear(np.full(sysm.n, np.nan), "no equilibrium", float("nan"), t_h, nan, nan)
    w2, V = np.linalg.eig(np.linalg.solve(sysm.M, sysm.K + sysm.dF(q_eq)))  # (omega / Omega)^2
    order = np.argsort(w2.real)
    w2, V = w2[order], V[:, order]
    if np.any(np.abs(w2.imag) > 1e-9 * np.abs(w2.real)):
        status = "flutter"
    elif np.any(w2.real <= 0):
        status = "unstable"
    else:
        status = "ok"
    wr = w2.real
    with np.errstate(invalid="ignore", divide="ignore"):
        periods = np.where(wr > 0, 2.0 * np.pi / (np.sqrt(np.abs(wr)) * p.Omega) / HOUR, np.nan)
    station_eq = float(p.R * (sysm.station @ q_eq) / KM)
    if status != "ok":
        return Linear(periods, status, station_eq, t_h, nan, nan)
    alpha = np.linalg.solve(V, -q_eq)  # modal amplitudes of x(0)
    tau = p.Omega * t_h * HOUR
    x = (V * alpha) @ np.cos(np.outer(np.sqrt(wr), tau))
    q = (q_eq[:, None] + x).real
    return Linear(periods, status, station_eq, t_h, p.R * (sysm.station @ q) / KM, p.R * (sysm.upper @ q) / KM)


def linear_periods_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> np.ndarray:
    """Periods (h) of eq. (3.57) linearized about its static solution, longest first (NaN if omega^2 <= 0)."""
    return linearize(params, n_modes, typos).periods


def linear_period_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> float:
    """First (longest) linear period of eq. (3.57) about its static solution (h).

    NaN when that equilibrium is unstable, flutters (complex omega^2) or does not exist.
    """
    return linearize(params, n_modes, typos).first_period


def station_equilibrium_km(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> float:
    """Static station displacement u_1H = u_1(L01) - eps0 L01 of eq. (3.57) (km)."""
    sysm = assemble(params, n_modes, typos)
    return float(params.R * (sysm.station @ sysm.equilibrium()) / KM)


# --------------------------------------------------------------------------------------------------------
# hypotheses against the published tables
# --------------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Hypothesis:
    """One way the thesis could have produced its numbers.

    ``typos``: switches of :data:`TYPOS` / :data:`VARIANTS`; ``changes``: SI :class:`Params` fields replaced in
    every case (``("R_G", None)`` means (mu/Omega^2)^(1/3)); ``dm_c``: kg added to every counterweight
    mass; ``n_modes``; ``method``/``rtol``/``atol_m``: solver; ``signal``: ``station`` (u_1H) or ``u1``
    (absolute u_1(L01) of Figs. 4.3-4.4); ``time_scale``: factor on the time axis (a wrong time unit).
    """

    label: str
    group: str
    typos: frozenset = frozenset()
    changes: tuple = ()
    dm_c: float = 0.0
    n_modes: int = 5
    method: str = "DOP853"
    rtol: float = 1e-9
    atol_m: float = 1e-4
    signal: str = "station"
    time_scale: float = 1.0

    def params(self, base: Params, m_s: float, m_c: float) -> Params:
        """Case parameters (SI): ``base`` with m_s, m_c + dm_c (kg) and this hypothesis' changes."""
        from ..physics.params import geo_radius

        ch = dict(self.changes)
        if "R_G" in ch and ch["R_G"] is None:
            ch["R_G"] = geo_radius(ch.get("mu", base.mu), ch.get("Omega", base.Omega))
        return base.with_(m_s=m_s, m_c=m_c + self.dm_c, **ch)


def thesis_params() -> Params:
    """The thesis preset (``constants=thesis``): m_s = 200 t, m_c = 330 t, no climber (SI)."""
    from ..pipeline.compose import compose
    from ..pipeline.parameters import to_params

    return to_params(compose(["constants=thesis"]))


LIT = "upper_index_literal"
PRINTED_NO_XI1 = PRINTED - {"b1_xi1"}
CLIMBER_100 = (("m_e", 100.0), ("d_e", 20000e3))
ODE45 = dict(method="RK45", rtol=1e-3, atol_m=1e-6 * 6378e3)  # ode45 RelTol 1e-3, AbsTol 1e-6 on q = a/R


def default_hypotheses() -> list[Hypothesis]:
    """Every hypothesis of docs/printed_equations.md, in table order."""
    f = frozenset
    H = [Hypothesis("corrected (= sepipe.model)", "reference")]
    H += [Hypothesis(k, "typo alone", f({k})) for k in TYPOS]
    H += [
        Hypothesis("all printed typos", "combination", PRINTED),
        Hypothesis("printed typos except b1_xi1", "combination", PRINTED_NO_XI1),
        Hypothesis("all printed typos + literal j", "combination", PRINTED | {LIT}),
        Hypothesis("printed except b1_xi1 + literal j", "combination", PRINTED_NO_XI1 | {LIT}),
        Hypothesis("literal j + k21_F2", "combination", f({LIT, "k21_F2"})),
        Hypothesis("literal j + m21_sign", "combination", f({LIT, "m21_sign"})),
        Hypothesis("literal j + u2s_L01", "combination", f({LIT, "u2s_L01"})),
        Hypothesis("u2s_L01 + upper_sign_literal", "combination", f({"u2s_L01", "upper_sign_literal"})),
    ]
    H += [Hypothesis(k, "variant", f({k})) for k in VARIANTS]
    H += [
        Hypothesis("Omega sidereal", "variant", changes=(("Omega", OMEGA_SIDEREAL),)),
        Hypothesis("R_G = (mu/Omega^2)^(1/3)", "variant", changes=(("R_G", None),)),
        Hypothesis("climber 100 kg at 20000 km", "variant", changes=CLIMBER_100),
        Hypothesis("N = 3", "variant", n_modes=3),
        Hypothesis("N = 10", "variant", n_modes=10),
        Hypothesis("ode45 defaults", "variant", **ODE45),
        Hypothesis("period of u_1 (absolute)", "variant", signal="u1"),
        Hypothesis("literal j, Omega sidereal", "literal j +", f({LIT}), changes=(("Omega", OMEGA_SIDEREAL),)),
        Hypothesis("literal j, climber 100 kg", "literal j +", f({LIT}), changes=CLIMBER_100),
        Hypothesis("literal j, N = 3", "literal j +", f({LIT}), n_modes=3),
        Hypothesis("literal j, N = 10", "literal j +", f({LIT}), n_modes=10),
        Hypothesis("literal j, ode45 defaults", "literal j +", f({LIT}), **ODE45),
    ]
    return H


DIVERGED_KM = 1.0e4  # a station excursion beyond this is a blow-up, not an oscillation


def _run_case(h: Hypothesis, p: Params) -> dict:
    """Metrics of one 24 h run from rest: dominant and crossing period (h), amplitudes (km), status."""
    from ..analysis import metrics

    nan = float("nan")
    bad = dict(T=nan, Tc=nan, A=nan, Ac=nan, Aup=nan)
    try:
        run = simulate_printed(p, h.n_modes, h.typos, 24.0, method=h.method, rtol=h.rtol, atol_m=h.atol_m)
    except (RuntimeError, np.linalg.LinAlgError, FloatingPointError):
        return dict(bad, status="diverged")
    x = run["u1_km"] if h.signal == "u1" else run["station_km"]
    if not np.all(np.isfinite(x)) or np.max(np.abs(run["station_km"])) > DIVERGED_KM:
        return dict(bad, status="diverged")
    t = run["t_h"] * h.time_scale
    return dict(T=metrics.dominant_period(t, x), Tc=metrics.period_from_crossings(t, x),
                A=0.5 * float(np.ptp(x)), Ac=0.5 * float(np.ptp(run["counterweight_km"])),
                Aup=0.5 * float(np.ptp(run["upper_km"])), status="ok")


def measure(h: Hypothesis, base: Params | None = None) -> dict:
    """Run one hypothesis over Tables 4.1/4.2 (m_s = 50..500 t, m_c = 330 t) and the Table 4.4 rows.

    Returns lists ``T`` (dominant period, h), ``Tc`` (crossing period, h), ``A`` (A_s, km), ``Ac`` (A_c, km)
    at the 6 station masses, ``Aup50`` (upper-ribbon amplitude at 50 t, km), ``cw_T``, ``cw_A`` (4
    counterweight rows), ``T1`` (first linear period, h), ``status`` and the :func:`scores`.
    """
    from ..analysis import published

    base = thesis_params() if base is None else base
    m_c0 = published.NOMINAL_COUNTERWEIGHT_T * TONNE
    cases = [h.params(base, ms * TONNE, m_c0) for ms in published.STATION_MASS_T]
    rows = [_run_case(h, p) for p in cases]
    cw = [_run_case(h, h.params(base, 200.0 * TONNE, mc * TONNE)) for mc in published.COUNTERWEIGHT_ROWS]
    lin = [linearize(p, h.n_modes, h.typos) for p in cases]
    n_div = sum(r["status"] != "ok" for r in rows + cw)
    lin_status = sorted({L.status for L in lin} - {"ok"})
    status = ", ".join(([f"diverges in {n_div}/10 runs"] if n_div else []) + lin_status) or "ok"
    out = dict(hypothesis=h, status=status, T=[r["T"] for r in rows], Tc=[r["Tc"] for r in rows],
               A=[r["A"] for r in rows], Ac=[r["Ac"] for r in rows], Aup50=rows[0]["Aup"],
               cw_T=[r["T"] for r in cw], cw_A=[r["A"] for r in cw],
               T1=[L.first_period * h.time_scale for L in lin])
    out.update(scores(out))
    return out


def _rms(x) -> float:
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x**2))) if np.all(np.isfinite(x)) else float("nan")


def _published():
    from ..analysis import published

    return (np.array(list(published.TABLE_4_1_PERIOD_H.values())),
            np.array(list(published.TABLE_4_2_AMPLITUDE_KM.values())),
            np.array([v[0] for v in published.COUNTERWEIGHT_ROWS.values()]),
            np.array([v[1] for v in published.COUNTERWEIGHT_ROWS.values()]))


def scores(m: dict) -> dict:
    """Deviations from the published numbers.

    ``dT``, ``dTc``, ``dT1``: RMS % of T_s vs Table 4.1 (dominant, crossing, linear period); ``dA``: RMS km of
    A_s vs Table 4.2; ``dT_cw``, ``dA_cw``: RMS % of T_s, A_s vs the Table 4.4 counterweight rows.
    """
    Tp, Ap, cwT, cwA = _published()
    return dict(dT=_rms(100 * (np.array(m["T"]) / Tp - 1)), dTc=_rms(100 * (np.array(m["Tc"]) / Tp - 1)),
                dT1=_rms(100 * (np.array(m["T1"]) / Tp - 1)), dA=_rms(np.array(m["A"]) - Ap),
                dT_cw=_rms(100 * (np.array(m["cw_T"]) / cwT - 1)), dA_cw=_rms(100 * (np.array(m["cw_A"]) / cwA - 1)))


def best_time_scale(m: dict) -> float:
    """Constant factor c minimising the RMS relative deviation of c T_1 from Table 4.1 (a time-unit error)."""
    Tp = _published()[0]
    x = np.array(m["T1"]) / Tp
    return float(np.sum(x) / np.sum(x**2))


def offset_fit(m: dict, base: Params, h: Hypothesis) -> float:
    """Counterweight increment (kg) that removes the mean Table 4.2 amplitude residual of hypothesis ``h``.

    The from-rest amplitude is close to the static station offset, which is linear in m_c; the slope is
    the static one at m_s = 200 t.
    """
    from ..analysis import published

    mean_excess = float(np.mean(np.array(m["A"]) - _published()[1]))  # km
    p0 = h.params(base, 200 * TONNE, published.NOMINAL_COUNTERWEIGHT_T * TONNE)
    d0 = station_equilibrium_km(p0, h.n_modes, h.typos)
    d1 = station_equilibrium_km(p0.with_(m_c=p0.m_c + TONNE), h.n_modes, h.typos)
    return mean_excess / (d1 - d0) * TONNE


def subset_search(base: Params | None = None, switches: Iterable[str] | None = None,
                  top: int = 10) -> tuple[list[dict], dict | None, int]:
    """Every admissible subset of the typo switches, scored with the linearized equations (no integration).

    For each subset: first linear period at m_s = 50..500 t, and the linear from-rest response (station and
    upper ribbon) at those masses and at the Table 4.4 counterweight rows (:func:`linearize`). Score = RMS %
    of T_1 vs Table 4.1 + RMS % of A_s vs Table 4.2 + RMS % of A_s vs the Table 4.4 counterweight rows.
    ``De_over_R`` is left out by default: without a climber it changes nothing.

    Returns
    -------
    (best, best_without_literal, n_subsets)
        ``best``: the ``top`` best as dicts (switches, score, dT1, dA, dA_cw, Aup50); ``best_without_literal``:
        the best subset with none of the ``upper_*_literal`` switches; ``n_subsets``: subsets evaluated.
    """
    import itertools

    from ..analysis import published

    base = thesis_params() if base is None else base
    names = sorted(set(TYPOS) - {"De_over_R"} if switches is None else switches)
    Tp, Ap, _, cwA = _published()
    res, n = [], 0
    for k in range(len(names) + 1):
        for combo in itertools.combinations(names, k):
            s = frozenset(combo)
            try:
                _check_switches(s)
            except ValueError:
                continue
            n += 1
            lin = [linearize(base.with_(m_s=ms * TONNE), 5, s) for ms in published.STATION_MASS_T]
            cwl = [linearize(base.with_(m_s=200 * TONNE, m_c=mc * TONNE), 5, s) for mc in published.COUNTERWEIGHT_ROWS]
            if any(L.status != "ok" for L in lin + cwl):
                continue
            T1 = np.array([L.first_period for L in lin])
            A = np.array([0.5 * np.ptp(L.station_km) for L in lin])
            Acw = np.array([0.5 * np.ptp(L.station_km) for L in cwl])
            dT1, dA, dAcw = _rms(100 * (T1 / Tp - 1)), _rms(100 * (A / Ap - 1)), _rms(100 * (Acw / cwA - 1))
            res.append(dict(switches=s, score=dT1 + dA + dAcw, dT1=dT1, dA=dA, dA_cw=dAcw,
                            Aup50=0.5 * float(np.ptp(lin[0].upper_km))))
    res.sort(key=lambda r: r["score"])
    no_lit = [r for r in res if not any(x.endswith("_literal") for x in r["switches"])]
    return res[:top], (no_lit[0] if no_lit else None), n


# --------------------------------------------------------------------------------------------------------
# markdown report (python -m sepipe.printed)
# --------------------------------------------------------------------------------------------------------

def _f(x, fmt="{:.2f}") -> str:
    return "—" if x is None or not np.isfinite(x) else fmt.format(x)


def _table(headers, rows) -> str:
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def report(hypotheses: list[Hypothesis] | None = None, search: bool = True) -> str:
    """Measure the hypotheses and return the markdown tables of docs/printed_equations.md."""
    from ..analysis import published

    t0 = time.time()
    base = thesis_params()
    H = default_hypotheses() if hypotheses is None else hypotheses
    res = [measure(h, base) for h in H]
    by_label = {r["hypothesis"].label: r for r in res}
    f = frozenset

    # derived rows: a pure time-unit error of the corrected model; literal j + one fitted offset
    ref = by_label.get("corrected (= sepipe.model)")
    if ref is not None:
        c = best_time_scale(ref)
        res.append(measure(Hypothesis(f"corrected, time axis x {c:.3f} (fitted)", "fit", time_scale=c), base))
    if LIT in by_label:
        h_lit = by_label[LIT]["hypothesis"]
        dm = offset_fit(by_label[LIT], base, h_lit)
        res.append(measure(Hypothesis(f"literal j + m_c {dm / TONNE:+.2f} t (fitted)", "fit", f({LIT}), dm_c=dm),
                           base))
        h_cl = Hypothesis("literal j, climber 100 kg", "fit", f({LIT}), changes=CLIMBER_100)
        m_cl = by_label.get(h_cl.label) or measure(h_cl, base)
        dm2 = offset_fit(m_cl, base, h_cl)
        res.append(measure(Hypothesis(f"literal j, climber 100 kg, m_c {dm2 / TONNE:+.2f} t (fitted)", "fit",
                                      f({LIT}), changes=CLIMBER_100, dm_c=dm2), base))

    Tp, Ap, _, _ = _published()
    cw = published.COUNTERWEIGHT_ROWS
    out = ["### Scores (deviation from the published numbers; smaller is better)\n", _table(
        ["hypothesis", "group", "status", "T_s 4.1 RMS % (dominant)", "T_s 4.1 RMS % (crossings)",
         "T_1 linear RMS %", "A_s 4.2 RMS km", "T_s 4.4 cw RMS %", "A_s 4.4 cw RMS %"],
        [[r["hypothesis"].label, r["hypothesis"].group, r["status"], _f(r["dT"], "{:.1f}"), _f(r["dTc"], "{:.1f}"),
          _f(r["dT1"], "{:.1f}"), _f(r["dA"]), _f(r["dT_cw"], "{:.1f}"), _f(r["dA_cw"], "{:.1f}")] for r in res])]
    ms_hdr = [f"{m:g} t" for m in published.STATION_MASS_T]
    cw_hdr = [f"m_c {m:g}" for m in cw]
    out.append("\n### T_s (h): dominant period of the station displacement, 24 h from rest, m_c = 330 t; "
               "Table 4.4 counterweight rows at m_s = 200 t\n")
    rows = [["**published**"] + [_f(x) for x in Tp] + [_f(v[0]) for v in cw.values()]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["T"]] + [_f(x) for x in r["cw_T"]] for r in res]
    out.append(_table(["hypothesis"] + ms_hdr + cw_hdr, rows))
    out.append("\n### T_s (h) from mean-level crossings, and first linear period T_1 (h) about the static solution\n")
    rows = [["**published**"] + [_f(x) for x in Tp] + [_f(x) for x in Tp]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["Tc"]] + [_f(x) for x in r["T1"]] for r in res]
    out.append(_table(["hypothesis"] + [f"cross. {h}" for h in ms_hdr] + [f"T_1 {h}" for h in ms_hdr], rows))
    out.append("\n### A_s (km, half peak-to-peak of the station displacement); A_c and upper-ribbon amplitude "
               "at 50 t; Table 4.4 counterweight rows at m_s = 200 t\n")
    Acp = list(published.TABLE_4_4_CW_AMPLITUDE_KM.values())
    rows = [["**published**"] + [_f(x) for x in Ap] + [_f(Acp[0]), _f(published.UPPER_AMPLITUDE_50T_KM, "{:.3f}")]
            + [_f(v[1], "{:.1f}") for v in cw.values()]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["A"]] + [_f(r["Ac"][0]), _f(r["Aup50"], "{:.3f}")]
             + [_f(x, "{:.1f}") for x in r["cw_A"]] for r in res]
    out.append(_table(["hypothesis"] + ms_hdr + ["A_c 50 t", "A_up 50 t"] + cw_hdr, rows))

    out.append("\n### Table 4.3: A_s (km) vs climber mass at d_e = 20000 km, m_s = 200 t\n")
    rows = [["**published**"] + [_f(v) for v in published.TABLE_4_3_AMPLITUDE_KM.values()] + ["+0.70 / +0.80"]]
    for lbl, sw in (("corrected", f()), ("De_over_R", f({"De_over_R"})), ("literal j", f({LIT})),
                    ("literal j + De_over_R", f({LIT, "De_over_R"}))):
        h = Hypothesis(lbl, "climber", sw)
        A = [_run_case(h, base.with_(m_s=200 * TONNE, m_e=me, d_e=20000e3))["A"]
             for me in published.TABLE_4_3_AMPLITUDE_KM]
        rows.append([lbl] + [_f(a) for a in A] + [f"{A[1] - A[0]:+.2f} / {A[2] - A[1]:+.2f}"])
    out.append(_table(["hypothesis", "100 kg", "500 kg", "1000 kg", "increments 100→500 / 500→1000"], rows))

    out.append("\n### Static station offset u_1H (km) of the literal-j equations vs constants the thesis does "
               "not print\n")
    sens = [("thesis preset", {}), ("g = mu/R^2", dict(g=base.mu / base.R**2)), ("g = 9.80665", dict(g=9.80665)),
            ("R = 6378.137 km", dict(R=6378137.0)), ("R = 6371 km", dict(R=6371e3)),
            ("R_G = 42190 km", dict(R_G=42190e3)), ("R_G = 42206.6 km (= R + 1.035 L01)", dict(R_G=42206.6e3)),
            ("m_c = 330.34 t", dict(m_c=330.34e3)), ("climber 100 kg", dict(CLIMBER_100))]
    rows = [[lbl] + [_f(station_equilibrium_km(base.with_(m_s=ms * TONNE, **ch), 5, {LIT}))
                     for ms in (50.0, 200.0, 500.0)] for lbl, ch in sens]
    rows.append(["**published A_s**", "2.20", "2.65", "3.85"])
    out.append(_table(["constants", "50 t", "200 t", "500 t"], rows))

    if search:
        out.append("\n### Exhaustive search over all admissible subsets of the typo switches (linearized; score = "
                   "RMS % T_1 vs 4.1 + RMS % A_s vs 4.2 + RMS % A_s vs 4.4 cw rows)\n")
        best, best_nolit, n_sub = subset_search(base)
        rows = [[k + 1, "+".join(sorted(b["switches"])) or "(none)", _f(b["score"], "{:.1f}"),
                 _f(b["dT1"], "{:.1f}"), _f(b["dA"], "{:.1f}"), _f(b["dA_cw"], "{:.1f}"), _f(b["Aup50"], "{:.3f}")]
                for k, b in enumerate(best)]
        if best_nolit is not None:
            b = best_nolit
            rows.append(["best without *_literal", "+".join(sorted(b["switches"])) or "(none)",
                         _f(b["score"], "{:.1f}"), _f(b["dT1"], "{:.1f}"), _f(b["dA"], "{:.1f}"),
                         _f(b["dA_cw"], "{:.1f}"), _f(b["Aup50"], "{:.3f}")])
        out.append(f"{n_sub} subsets of {len(set(TYPOS) - {'De_over_R'})} switches (De_over_R left out: no climber); "
                   "subsets that flutter, are unstable or have no equilibrium are dropped.\n")
        out.append(_table(["rank", "switches", "score", "T_1 RMS %", "A_s 4.2 RMS %", "A_s cw RMS %",
                           "A_up 50 t (km)"], rows))
    out.append(f"\n_Generated by `python -m sepipe.printed` in {time.time() - t0:.0f} s (thesis preset, N = 5 "
               "unless stated, DOP853 rtol 1e-9, atol 1e-4 m, 24 h from rest, 2-min output)._")
    return "\n".join(out)


def forensic_table(base: Params | None = None) -> pd.DataFrame:
    """The report's table: the corrected equations vs the literal upper index, against the published rows.

    Long format, one row per (hypothesis, quantity, case): ``published`` and ``value`` in h or km. The
    literal-index row with the fitted counterweight offset (:func:`offset_fit`) is the third hypothesis.
    """
    from ..analysis import published

    base = thesis_params() if base is None else base
    f = frozenset
    hyps = [Hypothesis("corrected equations (= sepipe.model)", "reference"),
            Hypothesis("literal upper index j = N+1..2N", "printed", f({LIT}))]
    res = [measure(h, base) for h in hyps]
    dm = offset_fit(res[1], base, hyps[1])
    res.append(measure(Hypothesis(f"literal upper index, m_c {dm / TONNE:+.2f} t (fitted)", "fit", f({LIT}),
                                  dm_c=dm), base))
    Tp, Ap, cwT, cwA = _published()
    rows = []
    for r in res:
        label = r["hypothesis"].label
        for k, ms in enumerate(published.STATION_MASS_T):
            case = f"m_s = {ms:g} t"
            rows += [(label, "T_s dominant (h)", case, Tp[k], r["T"][k]),
                     (label, "T_1 linear (h)", case, Tp[k], r["T1"][k]),
                     (label, "A_s (km)", case, Ap[k], r["A"][k])]
        for k, mc in enumerate(published.COUNTERWEIGHT_ROWS):
            case = f"m_c = {mc:g} t, m_s = 200 t"
            rows += [(label, "T_s dominant (h)", case, cwT[k], r["cw_T"][k]),
                     (label, "A_s (km)", case, cwA[k], r["cw_A"][k])]
        rows.append((label, "upper-ribbon amplitude (km)", "m_s = 50 t", published.UPPER_AMPLITUDE_50T_KM,
                     r["Aup50"]))
    return pd.DataFrame(rows, columns=["hypothesis", "quantity", "case", "published", "value"])


def main(argv: list[str] | None = None) -> None:
    """Command line: print the markdown report."""
    ap = argparse.ArgumentParser(prog="python -m sepipe.printed",
                                 description="Thesis eq. (3.57) as printed: hypotheses vs Tables 4.1-4.4")
    ap.add_argument("--no-search", action="store_true", help="skip the exhaustive subset search")
    args = ap.parse_args(argv)
    print(report(search=not args.no_search))


if __name__ == "__main__":
    main()
