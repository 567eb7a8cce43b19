"""Design quantities of the tapered ribbon (thesis chapter 2 and eqs. 4.3-4.6). SI units throughout."""
from __future__ import annotations

import numpy as np
from scipy.integrate import quad

from . import forces
from .params import Params


def taper_exponent(p: Params, s):
    """Taper exponent F(s) of eq. (2.5); s is the unstretched coordinate from the ground (m).

    F = R^2 / (h R_G (1+eps0)) [3/2 - R_G/r - r^2/(2 R_G^2)],  r = R + s (1+eps0).
    F = 0 at r = R_G (the maximum area A_m) and F < 0 elsewhere. Eqs. (2.7), (2.9) are the same function
    with s = s1 and s = L01 + s2.
    """
    r = p.R + np.asarray(s, dtype=float) * (1.0 + p.eps0)
    return p.R**2 / (p.h * p.R_G * (1.0 + p.eps0)) * (1.5 - p.R_G / r - r**2 / (2.0 * p.R_G**2))


def area(p: Params, s):
    """Cross-section A(s) = A_m exp F(s) (m^2, eqs. 2.1, 2.10-2.11)."""
    return p.A_m * np.exp(taper_exponent(p, s))


def linear_density(p: Params, s):
    """Mass per unstretched length rho(s) = gamma A_m exp F(s) (kg/m, eqs. 2.4, 2.6, 2.8)."""
    return p.gamma * area(p, s)


def taper_ratio(p: Params) -> float:
    """A_m / A_0 = exp[R/(h(1+eps0)) (1 - R/R_G)^2 (1 + R/(2 R_G))] (eq. 2.12)."""
    x = p.R / p.R_G
    return float(np.exp(p.R / (p.h * (1.0 + p.eps0)) * (1.0 - x) ** 2 * (1.0 + 0.5 * x)))


def net_radial_acceleration(p: Params, r):
    """Outward specific force of the rotating frame, Omega^2 r - mu / r^2 (m/s^2, eq. 4.2 per unit mass; with the
    case's other static forces of :mod:`sepipe.physics.forces`; the tides are not part of the design)."""
    r = np.asarray(r, dtype=float)
    return forces.radial_v(np.atleast_1d(r).ravel(), 0.0, forces.static(p.field)).reshape(r.shape)


def counterweight_mass(p: Params, L: float | None = None) -> float:
    """Counterweight mass that holds the tapered ribbon in equilibrium, eq. (2.13) (kg).

    m_c = gamma A_m h exp F(L0) / ((R/R_G)^2 [(R+L)/R_G - (R_G/(R+L))^2]) with L0 = L/(1+eps0).
    ``L`` (stretched total length, m) defaults to the case's own ``p.L``.
    """
    L = p.L if L is None else float(L)
    L0 = L / (1.0 + p.eps0)
    rL = p.R + L
    denom = (p.R / p.R_G) ** 2 * (rL / p.R_G - (p.R_G / rL) ** 2)
    return float(p.gamma * p.A_m * p.h * np.exp(taper_exponent(p, L0)) / denom)


def lower_length(R: float, R_G: float, eps0: float) -> float:
    """Unstretched lower-ribbon length that puts the station at R_G, eq. (2.15) (m)."""
    return (R_G - R) / (1.0 + eps0)


def upper_length(L: float, L01: float, eps0: float) -> float:
    """Unstretched upper-ribbon length from the total stretched length, eq. (2.16) (m)."""
    return L / (1.0 + eps0) - L01


def ribbon_mass(p: Params) -> float:
    """Ribbon mass, integral of rho over both segments (kg)."""
    lo, _ = quad(lambda s: linear_density(p, s), 0.0, p.L01, limit=200)
    up, _ = quad(lambda s: linear_density(p, s), p.L01, p.L0, limit=200)
    return float(lo + up)


def tension_geo(p: Params) -> float:
    """Design tension at the station, sigma A(L01) (N); equals sigma A_m when the station is at R_G."""
    return float(p.sigma * area(p, p.L01))


def climber_force(p: Params, d_e: float | None = None) -> float:
    """Outward force of a climber at altitude d_e, eq. (4.3) (N). Negative below GEO.

    Without ``d_e`` the case's own climber is used at its reference radius ``p.climber_radius``: the
    configured position is the unstretched coordinate of eq. 3.6, (1 + eps0) times shorter than the altitude.
    """
    r = p.climber_radius if d_e is None else p.R + d_e
    return float(p.m_e * net_radial_acceleration(p, r))


def counterweight_increment_ratio(p: Params, d_e, L: float | None = None, printed: bool = False):
    """Delta m_c / m_e that balances a climber at altitude d_e, eq. (4.6) (-).

    Solves eq. (4.5) with Omega^2 = mu/R_G^3 as the thesis does:
    ((R+L)/(R+d_e))^2 [R_G^3 - (R+d_e)^3] / [(R+L)^3 - R_G^3]. Positive below GEO (more counterweight).
    The square is what eq. (4.5) gives; the printed eq. (4.6) drops it (``printed=True`` gives the printed
    form; see docs/derivation.md).
    """
    L = p.L if L is None else float(L)
    re = p.R + np.asarray(d_e, dtype=float)
    rL = p.R + L
    return (rL / re) ** (1 if printed else 2) * (p.R_G**3 - re**3) / (rL**3 - p.R_G**3)


def summary(p: Params) -> dict:
    """Design numbers in thesis units (km, t, kN) for tables and the public ``sepipe.design``."""
    return {
        "geo_radius_km": p.R_G / 1e3,
        "lower_length_km": p.L01 / 1e3,
        "upper_length_km": p.L02 / 1e3,
        "total_length_km": p.L / 1e3,
        "counterweight_mass_t": p.m_c / 1e3,
        "counterweight_mass_eq_2_13_t": counterweight_mass(p) / 1e3,
        "ribbon_mass_t": ribbon_mass(p) / 1e3,
        "taper_ratio": taper_ratio(p),
        "tension_geo_kN": tension_geo(p) / 1e3,
        "density_kg_m3": p.gamma,
        "station_reference_radius_km": p.station_radius / 1e3,
    }
