"""The tidal lines as seen in the frame rotating with the Earth, and a harmonic fit of a run at those lines.

In a frame spinning at Omega, a body of mean motion n (the Moon: the sidereal month; the Sun: the sidereal
year) goes round backwards at Omega - n. Its degree-2 tide then forces at 2 (Omega - n) (semi-diurnal: M2, S2)
and, through its declination, at Omega and Omega - 2 n (diurnal: K1, O1, P1) and at 2 Omega (K2); the lunar
perigee's motion n_p splits off N2 and Q1, and the degree-3 term of the exact tide (strong at the
counterweight, r / D ~ 1/4) adds M1 and M3 (Doodson's classification; Pugh and Woodworth, *Sea-Level Science*,
2014, table 4.2, whose periods these reproduce for the sidereal Omega: M2 12.4206 h, S2 12.0000 h, K1
23.9345 h, O1 25.8193 h, P1 24.0659 h). With another ``constants.day_h`` the lines move with Omega.

:func:`fit` is a least-squares fit of a series by a constant, a trend and cosines and sines at the lines the
run's length separates (two lines closer than 1 / T in frequency are one line for a run of length T, the
Rayleigh criterion; the weaker is reported as blended into the stronger) and at the ribbon's own first
periods, which an undamped ribbon keeps oscillating at. SI units: s, rad/s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

DAY = 86400.0
N_MOON = 2 * math.pi / (27.321661 * DAY)  # sidereal month
N_SUN = 2 * math.pi / (365.256363 * DAY)  # sidereal year
N_PERIGEE = 2 * math.pi / (8.8475 * 365.25 * DAY)  # the lunar perigee's advance

# name -> (multiples of Omega, n_moon, n_sun, n_perigee); in order of size for the thesis' ribbon at GEO
LINES = {
    "M2": (2, -2, 0, 0), "K1": (1, 0, 0, 0), "S2": (2, 0, -2, 0), "O1": (1, -2, 0, 0), "P1": (1, 0, -2, 0),
    "N2": (2, -3, 0, 1), "K2": (2, 0, 0, 0), "Q1": (1, -3, 0, 1), "M3": (3, -3, 0, 0), "M1": (1, -1, 0, 0),
}


def frequencies(Omega: float) -> dict[str, float]:
    """Angular frequency (rad/s) of every line of :data:`LINES` in the frame spinning at ``Omega``."""
    return {k: a * Omega + b * N_MOON + c * N_SUN + d * N_PERIGEE for k, (a, b, c, d) in LINES.items()}


def resolved(Omega: float, duration_s: float) -> tuple[list[str], dict[str, str]]:
    """The lines a run of ``duration_s`` separates (first come first kept, in :data:`LINES`' order) and the
    others with the kept line each is blended into."""
    w = frequencies(Omega)
    keep, blended = [], {}
    dw = 2 * math.pi / duration_s
    for name in LINES:
        near = [k for k in keep if abs(w[k] - w[name]) < dw]
        if near:
            blended[name] = min(near, key=lambda k: abs(w[k] - w[name]))
        else:
            keep.append(name)
    return keep, blended


@dataclass(frozen=True)
class LineFit:
    """Amplitude (the series' unit) and phase (rad; y = A cos(w t - phase)) at each kept line, the lines blended
    into them, and the rms of the residual."""

    lines: tuple[str, ...]
    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    blended: dict
    residual_rms: float


def fit(t, y, Omega: float, own_omegas=()) -> LineFit:
    """Harmonic fit of the series ``y`` sampled at ``t`` (s, from 0) at the lines the run separates, with a
    constant, a trend and the ribbon's own angular frequencies ``own_omegas`` (rad/s) as nuisance terms (those
    within 1 / T of a line are left out). Raises ValueError for a run too short to separate any line from the
    constant (shorter than one period of the slowest line kept)."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    T = float(t[-1] - t[0])
    keep, blended = resolved(Omega, T)
    w = frequencies(Omega)
    lines = [k for k in keep if w[k] * T >= 2 * math.pi]
    if not lines:
        raise ValueError(f"tidal fit: a run of {T / 3600:g} h separates no tidal line")
    dw = 2 * math.pi / T
    own = [o for o in own_omegas if all(abs(o - w[k]) >= dw for k in lines) and o * T >= 2 * math.pi]
    cols = [np.ones_like(t), t / T]
    for o in [w[k] for k in lines] + own:
        cols += [np.cos(o * t), np.sin(o * t)]
    X = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    c, s = coef[2:2 + 2 * len(lines):2], coef[3:3 + 2 * len(lines):2]
    resid = y - X @ coef
    return LineFit(tuple(lines), np.array([w[k] for k in lines]), np.hypot(c, s), np.arctan2(s, c),
                   {k: v for k, v in blended.items() if v in lines}, float(np.sqrt(np.mean(resid**2))))
