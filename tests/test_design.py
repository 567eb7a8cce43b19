"""Design numbers of chapter 2 and eqs. 4.3-4.6 (sepipe.physics.design), and the presets' geometry.

Reference numbers are the thesis' (section given at each test); tolerances follow the thesis' own
rounding ("about 330 tons" is a number rounded to 10 t, "about 6" to an integer). Exact identities are
checked to round-off (rtol 1e-12, a few hundred ulps of the largest term).
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from sepipe.physics import design

TONNE = 1e3
KM = 1e3


def _F(p, s):
    """Taper exponent of eq. 2.5 written out here, independently of design.taper_exponent."""
    r = p.R + s * (1 + p.eps0)
    return p.R**2 / (p.h * p.R_G * (1 + p.eps0)) * (1.5 - p.R_G / r - r**2 / (2 * p.R_G**2))


def _balance_counterweight(p, L):
    """Counterweight that holds the top tension, m_c (Omega^2 r_C - mu / r_C^2) = sigma A_m exp F(L0),
    r_C = R + L, L0 = L / (1 + eps0): the static balance of the counterweight (thesis 2.2.2, before the
    rewriting into eq. 2.13 with g = mu/R^2 and Omega^2 = mu/R_G^3). Independent of design.py."""
    rC = p.R + L
    return p.E * p.eps0 * p.A_m * np.exp(_F(p, L / (1 + p.eps0))) / (p.Omega**2 * rC - p.mu / rC**2)


# --- counterweight, eq. 2.13 -------------------------------------------------------------------------

def test_counterweight_about_330_t(p_consistent):
    # Thesis 2.2.2 / 4.1: "the mass of the counterweight is found to be about 330 tons" for L = 100000 km,
    # A_m = 10 mm^2, h = 2750 km. "About 330" = rounded to 10 t -> [325, 335] t.
    m_c = design.counterweight_mass(p_consistent)
    assert 325 * TONNE <= m_c <= 335 * TONNE
    # Regression pin: we measure 329.6617 t (consistent preset; R_G = (mu/Omega^2)^(1/3)). Independent
    # check of that number: the counterweight's own force balance with eq. 2.5 written out above (exact in
    # the consistent preset; measured agreement 3e-15).
    assert m_c == pytest.approx(329.6617 * TONNE, rel=1e-6)
    assert m_c == pytest.approx(_balance_counterweight(p_consistent, p_consistent.L), rel=1e-12)
    # The consistent preset derives counterweight.mass_t = null from eq. 2.13 itself.
    assert p_consistent.m_c == m_c


def test_counterweight_eq_2_13_is_the_tension_balance(p_consistent, p_thesis):
    # Eq. 2.13 is the counterweight's static balance m_c (Omega^2 r_C - mu/r_C^2) = sigma A(L0) rewritten
    # with g = mu/R^2 and Omega^2 = mu/R_G^3, which the consistent preset satisfies exactly.
    # (_balance_counterweight writes the balance and eq. 2.5 out independently of design.py.)
    p = p_consistent
    assert design.counterweight_mass(p) == pytest.approx(_balance_counterweight(p, p.L), rel=1e-12)
    # With the thesis' printed constants (g = 9.81, R_G = 42164 km) the two forms differ: the check bites.
    p = p_thesis
    assert abs(design.counterweight_mass(p) / _balance_counterweight(p, p.L) - 1) > 1e-3


def test_shorter_ribbon_needs_heavier_counterweight(p_consistent):
    # Thesis 2.2.2: "The shorter the length of the ribbon, the higher the mass of the counterweight";
    # about 50 t at L ~ 144000 km, and m_c -> infinity as L -> R_G - R.
    p = p_consistent
    L = np.array([60000, 80000, 100000, 120000, 140000]) * KM
    m = np.array([design.counterweight_mass(p, x) for x in L])
    assert np.all(np.diff(m) < 0)
    # The thesis adds "for the total length of about 144,000 km, the mass of the counterweight will be about
    # 50 tons". Eq. 2.13 does not give that: 79.67 t at 144000 km (50 t needs L = 156970 km). Pinned as a
    # documented discrepancy (docs/derivation.md), not as agreement. The 79.668 t is this code's output,
    # checked independently by the counterweight's force balance (measured agreement 3e-15), and the 50 t
    # length (rounded to 10 km) by the same balance.
    assert design.counterweight_mass(p, 144000 * KM) == pytest.approx(79.668 * TONNE, rel=1e-4)
    assert design.counterweight_mass(p, 144000 * KM) == pytest.approx(_balance_counterweight(p, 144000 * KM),
                                                                     rel=1e-12)
    assert _balance_counterweight(p, 156970 * KM) == pytest.approx(50 * TONNE, rel=1e-3)
    assert design.counterweight_mass(p, (p.R_G - p.R) * 1.0001) > 1e3 * m[0]


# --- ribbon, taper and tension --------------------------------------------------------------------------

def test_ribbon_mass_about_990_t(p_consistent):
    # Thesis 2.2.4: "the mass of the ribbon is about 990 tons" (rounded to 10 t -> within 5 t), and 2.2.1
    # "more than 900 tons". We measure 988.956 t.
    p = p_consistent
    m = design.ribbon_mass(p)
    assert abs(m - 990 * TONNE) <= 5 * TONNE
    assert m > 900 * TONNE
    # independent quadrature of gamma A_m exp F over the whole ribbon, written from eq. 2.5 directly
    def rho(s):
        return p.E * p.eps0 / (p.g * p.h) * p.A_m * np.exp(_F(p, s))
    ref, _ = quad(rho, 0.0, p.L0, points=[p.L01], limit=400, epsrel=1e-13)
    assert m == pytest.approx(ref, rel=1e-10)


def test_taper_ratio_about_6(preset_params):
    # Thesis 2.2.1: "the taper ratio will be about 6" (rounded to an integer -> [5.5, 6.5]). We get 5.68.
    # Independent: exp(-F(0)) with F written out from eq. 2.5 in this file.
    p = preset_params
    ratio = design.taper_ratio(p)
    assert 5.5 <= ratio <= 6.5
    # Eq. 2.12 is exp(-F(0)) of eq. 2.5 exactly: (1 - x)^2 (1 + x/2) = 1 - 3x/2 + x^3/2, x = R/R_G.
    assert ratio == pytest.approx(np.exp(-design.taper_exponent(p, 0.0)), rel=1e-12)
    assert ratio == pytest.approx(np.exp(-_F(p, 0.0)), rel=1e-12)
    assert design.area(p, 0.0) == pytest.approx(p.A_m / ratio, rel=1e-12)


def test_area_maximum_at_geo(p_consistent):
    # Thesis 2.2.1: A_m "happens to be at the geosynchronous orbit"; F = 0 there and F < 0 elsewhere.
    p = p_consistent
    s_geo = (p.R_G - p.R) / (1 + p.eps0)
    assert abs(design.taper_exponent(p, s_geo)) < 1e-14
    s = np.linspace(0, p.L0, 2001)
    s = s[np.abs(s - s_geo) > 1e3]
    assert np.all(design.taper_exponent(p, s) < 0)


def test_tension_350_kN_at_geo(p_consistent, p_thesis):
    # Thesis 2.2.1: "350 kN at the geosynchronous altitude" = sigma A_m = 35 GPa * 10 mm^2 exactly when the
    # station sits at R_G (consistent preset).
    assert design.tension_geo(p_consistent) == pytest.approx(350e3, rel=1e-12)
    assert design.tension_geo(p_consistent) == pytest.approx(p_consistent.sigma * p_consistent.A_m,
                                                                 rel=1e-12)
    # Thesis preset: the station reference radius is 42.6 km above R_G, so A(L01) < A_m, barely.
    t = design.tension_geo(p_thesis)
    assert t < 350e3 and t == pytest.approx(350e3, rel=1e-5)


def test_taper_is_the_static_balance(p_consistent, p_thesis):
    # d(sigma A)/ds = rho (mu/r^2 - Omega^2 r)  <=>  dF/ds = (mu/r^2 - Omega^2 r) / (g h): the ribbon's own
    # static equilibrium, exact in the consistent preset (g = mu/R^2, R_G = (mu/Omega^2)^(1/3)).
    # Central differences with ds = 1 km: truncation ~ ds^2 F'''/6 ~ 1e-9 relative, round-off ~ 1e-15.
    ds = 1.0 * KM

    def mismatch(p):
        s = np.linspace(100 * KM, p.L0 - 100 * KM, 97)
        fd = (design.taper_exponent(p, s + ds) - design.taper_exponent(p, s - ds)) / (2 * ds)
        r = p.R + s * (1 + p.eps0)
        exact = (p.mu / r**2 - p.Omega**2 * r) / (p.g * p.h)
        return np.max(np.abs(fd - exact)) / np.max(np.abs(exact))

    assert mismatch(p_consistent) < 1e-7
    # The thesis' constants (R_G = 42164 km with a 24 h day, g = 9.81) break it at the 1e-3 level.
    assert mismatch(p_thesis) > 1e-4


# --- lengths, eqs. 2.14-2.16 --------------------------------------------------------------------------------

def test_lengths_consistent(p_consistent):
    p = p_consistent
    assert p.L01 == pytest.approx((p.R_G - p.R) / (1 + p.eps0), rel=1e-14)  # eq. 2.15
    assert p.L == pytest.approx(100000 * KM, rel=1e-14)  # eq. 2.14 / 2.16
    assert p.R + p.L01 * (1 + p.eps0) == pytest.approx(p.R_G, rel=1e-15)  # station at GEO at q = 0


def test_lengths_thesis(p_thesis):
    # Thesis 2.2.2 prints L01 = 34617 km, L02 = 62001 km; with R = 6378 km the stretched station radius is
    # 42206.6 km, 42.6 km above the printed R_G = 42164 km (documented in docs/derivation.md).
    p = p_thesis
    assert (p.L01, p.L02) == (34617 * KM, 62001 * KM)
    # 42.595 km = 6378 + 34617 x 1.035 - 42164 km, arithmetic on the printed numbers (eps0 = 0.035)
    assert (p.R + p.L01 * (1 + p.eps0) - p.R_G) / KM == pytest.approx(42.595, abs=1e-3)
    assert p.L / KM == pytest.approx(100000, abs=1.0)  # eq. 2.16: (34617 + 62001) x 1.035 = 99999.6 km


# --- climber force and eq. 4.6 ------------------------------------------------------------------------------

def test_climber_force_sign(p_consistent):
    # Thesis 4.5/4.6, eq. 4.3: the climber pulls earthward below GEO, spaceward above.
    p = p_consistent.with_(m_e=1000.0)
    geo = p.R_G - p.R
    assert design.climber_force(p, 20000 * KM) < 0
    assert design.climber_force(p, 60000 * KM) > 0
    assert abs(design.climber_force(p, geo)) < 1e-12 * p.m_e * p.mu / p.R_G**2
    # the case's own climber sits at R + (1 + eps0) d_e, not at R + d_e
    at = p.with_(d_e=geo / (1 + p.eps0))
    assert abs(design.climber_force(at)) < 1e-12 * p.m_e * p.mu / p.R_G**2


def test_counterweight_increment_ratio(p_consistent):
    # Eq. 4.6: zero at R_G, positive below GEO (more counterweight), negative above (Fig. 4.13).
    # The printed eq. 4.6 has ((R+L)/(R+d_e))^1; solving eq. 4.5 gives the square (fixed in design.py).
    p = p_consistent
    geo = p.R_G - p.R
    assert abs(design.counterweight_increment_ratio(p, geo)) < 1e-14
    d = np.linspace(1000 * KM, 90000 * KM, 400)
    ratio = design.counterweight_increment_ratio(p, d)
    assert np.all(ratio[d < geo - 1 * KM] > 0) and np.all(ratio[d > geo + 1 * KM] < 0)
    assert np.all(np.diff(ratio) < 0)  # monotone: a climber higher up needs less (then negative) increment
    # Eq. 4.6 is eq. 4.5 solved with Omega^2 = mu/R_G^3, exact in the consistent preset:
    # Delta m_c = -m_e a(R + d_e) / a(R + L), a = Omega^2 r - mu/r^2.
    a = design.net_radial_acceleration
    direct = -a(p, p.R + d) / a(p, p.R + p.L)
    np.testing.assert_allclose(ratio, direct, rtol=1e-9, atol=1e-12)
