"""The switches of the printed-equations transcription: one per typo of the print, one per modelling variant.

:data:`TYPOS` are the places where the printed section 3.3 of the thesis is wrong or ambiguous,
:data:`VARIANTS` the hypotheses that are not in the print (mass terms dropped, ...), :data:`PRINTED` the
switches the printed equations (3.57)-(3.86) literally contain. :func:`_check_switches` validates a switch set
(names known, alternatives not combined); :mod:`sepipe.forensics.transcription` turns them into matrices.
"""
from __future__ import annotations

from typing import Iterable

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
