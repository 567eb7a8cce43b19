"""Robustness of the tension loop (issue 27, item 4): the relative error in the static compensation k_b and in
the measured tension's gain at which some closed-loop mode starts to grow, for each actuator at its ideal-sensor
optimum (docs/derivation.md, 10, AC23). Bisection on the largest real part of the loop of
:mod:`sepipe.physics.control.loop_modes`; tidy rows, thesis units.
"""
from __future__ import annotations

import math

import pandas as pd

from ..physics.control import actuator, loop_modes
from ..physics.params import HOUR
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.build import build_model
from ..pipeline.compose import compose

ERRORS = ("kb_error", "sensor_gain_error")
RESOLUTIONS = (12, 24)
SEARCH = 4.0  # errors searched in -SEARCH .. +SEARCH (-)


def largest_rate(model, q, site: str, gain: float, centering_s: float, **err) -> float:
    """Largest Re(lambda) (1/s) with the errors ``err`` (:func:`sepipe.physics.control.loop_modes.loop` keys)."""
    Z = actuator.impedance(model.params, 0.0 if site == "anchor" else model.params.L0)
    lam = loop_modes.eigenvalues(loop_modes.loop(model, q, site, Z, gain, centering_s=centering_s, **err))
    return float(lam.real.max())


def margin(model, q, site: str, gain: float, centering_s: float, key: str, sign: float, tol: float = 1e-4):
    """The smallest |error| (-) of sign ``sign`` in ``key`` at which some mode grows (NaN: none within
    SEARCH), to ``tol``; the growth must also hold at SEARCH (the region of growth is assumed one-sided)."""
    def grows(x):
        return largest_rate(model, q, site, gain, centering_s, **{key: sign * x}) > 1e-12

    if not grows(SEARCH):
        return math.nan
    lo, hi = 0.0, SEARCH
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if grows(mid) else (mid, hi)
    return hi


def margin_table(overrides, gains: dict, resolutions=RESOLUTIONS) -> pd.DataFrame:
    """Rows (actuator, error, sign, n_modes, gain, margin): the relative error (-) at which the loop loses
    stability, for each actuator, error (:data:`ERRORS`) and sign, at each resolution."""
    rows = []
    for n in resolutions:
        cfg = compose([*overrides, f"model.n_modes={n}"])
        model = build_model(cfg)
        q = solve_equilibrium(model).q
        tc = cfg.control.centering_h * HOUR
        for site, g in gains.items():
            for key in ERRORS:
                for sign in (-1.0, 1.0):
                    rows.append({"actuator": site, "error": key, "sign": int(sign), "n_modes": n, "gain": g,
                                 "margin": margin(model, q, site, g, tc, key, sign)})
    return pd.DataFrame(rows)
