"""The delayed tension loop converged in the resolution (issue 27): the largest closed-loop growth rate against the
sensor delay for both actuators on refined finite-element meshes, beside the continuum prediction of
:mod:`sepipe.physics.control.reflection` (docs/derivation.md, 10, AC18-AC22), and the convergence of the same number in
the assumed modes' N and the FEM's n_elements at one delay. Tidy tables, thesis units (1/h, s, min).
"""
from __future__ import annotations

import logging
import math

import numpy as np
import pandas as pd

from ..physics.control import actuator, closed_loop, loop_growth, loop_modes, reflection
from ..physics.params import HOUR
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.build import build_model
from ..pipeline.compose import compose
from ..pipeline.control_run import feedback

DELAYS_S = (0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0)
# meshes (elements per segment) as n_elements * tau (s): the growing band sits at omega ~ 4 / tau, so a mesh
# resolves it when its elements are a fixed fraction of c tau; the counterweight's loop (g = 1.85) needs finer
MESH_TAU_S = {"anchor": (5000.0, 10000.0, 20000.0), "counterweight": (5000.0, 10000.0, 20000.0)}
MESH_MIN, MESH_MAX = 40, 20000  # the largest mesh keeps the study within minutes
TOLERANCE = 0.02  # converged: the three meshes converge monotonically and the finest is within 2 % of the limit


def _built(overrides, extra=()):
    cfg = compose([*overrides, *extra])
    model = build_model(cfg)
    return cfg, model, solve_equilibrium(model).q


def optimal_gains(overrides, sites=actuator.SITES) -> dict:
    """The ideal-sensor optimum g* of each actuator on the case's own (dense) model."""
    cfg, model, q = _built(overrides)
    return {s: closed_loop.optimal_gain(actuator.ActuatorSystem(model, feedback(cfg, 1.0), q, site=s))[0]
            for s in sites}


def growth_of(built, site: str, gain: float, delay_s: float, servo_ideal: bool, **kw) -> dict:
    """Largest growth (1/h), its period (min), the servo lag (s) and the state size of one loop."""
    cfg, model, q = built
    p = model.params
    Z = actuator.impedance(p, 0.0 if site == "anchor" else p.L0)
    lp = loop_modes.loop(model, q, site, Z, gain, delay_s=delay_s, centering_s=cfg.control.centering_h * HOUR,
                         servo_ideal=servo_ideal and delay_s > 0, **kw)
    g = loop_growth.largest_growth(lp, p, site, gain, delay_s, filter_s=kw.get("filter_s", 0.0))
    lam = g.eigenvalue
    return {"max_growth_per_h": lam.real * HOUR,
            "growth_period_min": 2 * np.pi / abs(lam.imag) / 60.0 if lam.imag else math.inf,
            "servo_lag_s": lp.servo_lag_s, "states": lp.A.shape[0], "complete": int(g.complete)}


def meshes(site: str, delay_s: float, mesh_max: int = MESH_MAX) -> list[int]:
    """Three meshes of ``site`` at ``delay_s``, each twice the one before: the finest
    max(4 MESH_MIN, :data:`MESH_TAU_S` / tau), at most MESH_MAX (where the cap binds, the band is not resolved
    and the study says so)."""
    finest = int(min(mesh_max, max(4 * MESH_MIN, round(MESH_TAU_S[site][-1] / delay_s))))
    return [finest // 4, finest // 2, finest]


def extrapolate(values) -> tuple[float, float]:
    """Richardson limit of three values on meshes halved in turn, and the observed order (NaN if not monotone;
    then the finest value is returned)."""
    v = np.asarray(values, dtype=float)
    if v.size < 3:
        return float(v[-1]), math.nan
    d1, d2 = v[-2] - v[-3], v[-1] - v[-2]
    if d1 == 0 or d2 / d1 <= 0 or d2 / d1 >= 1:
        return float(v[-1]), math.nan
    ratio = d1 / d2
    return float(v[-1] + d2 / (ratio - 1.0)), float(np.log2(ratio))


def delay_rows(overrides, site: str, d: float, gain: float, mesh_max: int = MESH_MAX) -> list[dict]:
    """The rows of :func:`delay_table` for one actuator and one delay (a unit of work a process pool can take)."""
    ns = meshes(site, d, mesh_max)
    got = [growth_of(_built(overrides, ["model.method=fem", f"model.n_elements={n}"]), site, gain, d,
                     servo_ideal=True) for n in ns]
    limit, order = extrapolate([g["max_growth_per_h"] for g in got])
    logging.getLogger(__name__).info("%s %g s: meshes %s growth %s limit %.5f", site, d, ns,
                                     [round(g["max_growth_per_h"], 5) for g in got], limit)
    p = _built(overrides, ["model.method=fem", f"model.n_elements={MESH_MIN}"])[1].params
    pr = reflection.predict(p, site, gain, d)
    converged = int(math.isfinite(order) and abs(got[-1]["max_growth_per_h"] - limit) <= TOLERANCE * abs(limit))
    return [{"actuator": site, "delay_s": d, "gain": gain, "n_elements": n, "servo": "ideal", **g,
             "predicted_per_h": pr.growth_rate * HOUR, "predicted_period_min": 2 * np.pi / pr.omega / 60.0,
             "limit_per_h": limit, "order": order, "converged": converged} for n, g in zip(ns, got)]


def delay_table(overrides, delays=DELAYS_S, sites=actuator.SITES, gains=None, mesh_max: int = MESH_MAX,
                map=map) -> pd.DataFrame:
    """Rows (actuator, delay_s, gain, n_elements, servo, max_growth_per_h, growth_period_min, servo_lag_s,
    predicted_per_h, predicted_period_min, limit_per_h, order, converged): the FEM meshes of :func:`meshes`
    with the ideal servo (AC22), their Richardson limit and the continuum prediction (AC21). ``map``: how the
    (actuator, delay) units are run (a process pool's map spreads them over cores; the rows come back in order)."""
    gains = optimal_gains(overrides, sites) if gains is None else gains
    units = [(site, d) for site in sites for d in delays]
    parts = map(delay_rows, *zip(*[(list(overrides), s, d, gains[s], mesh_max) for s, d in units]))
    return pd.DataFrame([row for part in parts for row in part])


RESOLUTION_DELAY_S = 10.0
RESOLUTIONS = {("assumed_modes", "legendre_log"): (12, 24, 48), ("assumed_modes", "sine"): (24, 48, 96, 150),
               ("fem", ""): (500, 1000, 2000, 4000)}


def resolution_table(overrides, delay_s: float = RESOLUTION_DELAY_S, sites=actuator.SITES, gains=None,
                     resolutions=RESOLUTIONS) -> pd.DataFrame:
    """The largest growth rate at ``delay_s`` against the resolution, as ``sepipe.modes`` computes it (the
    runs' lagging servo): rows (actuator, method, basis, resolution, max_growth_per_h, growth_period_min,
    servo_lag_s, states)."""
    gains = optimal_gains(overrides, sites) if gains is None else gains
    rows = []
    for (method, basis), ns in resolutions.items():
        for n in ns:
            extra = (["model.method=fem", f"model.n_elements={n}"] if method == "fem"
                     else [f"model.basis={basis}", f"model.n_modes={n}"])
            built = _built(overrides, extra)
            logging.getLogger(__name__).info("resolution %s %s %d", method, basis, n)
            for site in sites:
                rows.append({"actuator": site, "method": method, "basis": basis or "hat", "resolution": n,
                             "gain": gains[site], **growth_of(built, site, gains[site], delay_s, servo_ideal=False)})
    return pd.DataFrame(rows)


FIRST_DELAYS_S = (0.0, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0)
NEAR = (0.7, 1.5)  # the first mode's neighbourhood: |lambda| within these multiples of the ideal sensor's


def first_mode_table(overrides, delays=FIRST_DELAYS_S, sites=actuator.SITES, gains=None, resolutions=(8, 12),
                     stages=(4, 1)) -> pd.DataFrame:
    """The first mode against the delay on the dense model (rows actuator, delay_s, n_modes, stages, servo,
    decay_rate_per_h, damping, period_h, max_growth_per_h): the slowest-decaying root with |lambda| within
    :data:`NEAR` of the ideal sensor's first mode, with the runs' lagging servo and with the ideal one (AC22),
    for a sensor of 4 lags (a transport delay) and of 1 (AC24). ``max_growth_per_h``: the dense model's
    fastest mode (not converged for 4 lags; see :func:`delay_table`)."""
    gains = optimal_gains(overrides, sites) if gains is None else gains
    rows = []
    for n in resolutions:
        cfg, model, q = _built(overrides, [f"model.n_modes={n}"])
        tc = cfg.control.centering_h * HOUR
        for site in sites:
            Z = actuator.impedance(model.params, 0.0 if site == "anchor" else model.params.L0)
            ideal = loop_modes.eigenvalues(loop_modes.loop(model, q, site, Z, gains[site], centering_s=tc))
            lam0 = ideal[np.abs(ideal) > 5.0 / tc]  # without the centering root, |lambda| ~ 1 / t_c
            ref = abs(lam0[np.argmin(np.abs(lam0))])  # the first mode
            for k in stages:
                for d in delays:
                    for servo in ("lagged", "ideal"):
                        if servo == "ideal" and d == 0:
                            continue
                        lam = loop_modes.eigenvalues(loop_modes.loop(
                            model, q, site, Z, gains[site], delay_s=d, stages=k, centering_s=tc,
                            servo_ideal=servo == "ideal"))
                        near = lam[(np.abs(lam) > NEAR[0] * ref) & (np.abs(lam) < NEAR[1] * ref)]
                        first = near[np.argmax(near.real)]
                        im = abs(first.imag)
                        rows.append({"actuator": site, "delay_s": d, "n_modes": n, "stages": k, "servo": servo,
                                     "gain": gains[site], "decay_rate_per_h": -first.real * HOUR,
                                     "damping": -first.real / abs(first),
                                     "period_h": 2 * np.pi / im / HOUR if im > 1e-12 else math.inf,
                                     "max_growth_per_h": lam.real.max() * HOUR})
    return pd.DataFrame(rows)
