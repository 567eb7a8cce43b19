"""The closed-loop modes of the controlled actuators against the gain and the sensor delay (issue 11, item 3):
tidy tables for the report and the damping figure, from :func:`sepipe.physics.control.closed_loop.locus` on a case's
model (docs/derivation.md, 10, AC7 and AC12)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from ..physics.control import actuator
from ..physics.control import closed_loop
from ..physics.params import HOUR
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.api import build_model
from ..pipeline.compose import compose
from ..pipeline.control_run import feedback

GAINS = np.concatenate([[0.0], np.geomspace(1e-3, 10.0, 161)])
SITES = actuator.SITES
DELAYS_S = (0.0, 1.0, 3.0, 10.0, 30.0, 60.0, 300.0, 1200.0)  # sensor delays of the delay table (s)


def _models(overrides, n_modes: int | None = None):
    """(cfg, model, equilibrium q) of ``overrides`` (at ``n_modes`` if given)."""
    cfg = compose([*overrides, *([f"model.n_modes={n_modes}"] if n_modes is not None else [])])
    model = build_model(cfg)
    return cfg, model, solve_equilibrium(model).q


def _system(built, site: str, delay_s: float | None = None):
    cfg, model, q = built
    fb = feedback(cfg, 1.0)
    if delay_s is not None:
        fb = dataclasses.replace(fb, delay_s=float(delay_s))
    return actuator.ActuatorSystem(model, fb, q, site=site)


def locus_table(overrides: list[str], n_modes: int = 3, gains=GAINS, sites=SITES) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Rows (actuator, gain, mode, period_h, damping, decay_rate_per_h) of the first ``n_modes`` branches of each
    actuator, and one row per actuator (actuator, best_gain, period_h, damping, decay_rate_per_h: the optimal gain,
    fastest first-mode decay, and the first mode there), for the config composed from ``overrides`` (its
    control.centering_h and control.delay_s)."""
    rows, best = [], []
    built = _models(overrides)
    for site in sites:
        system = _system(built, site)
        loc = closed_loop.locus(system, gains, n_modes)
        g, lam = closed_loop.optimal_gain(system)
        rows += [{"actuator": site, "gain": gg, "mode": k + 1, "period_h": loc.period[i, k] / HOUR,
                  "damping": loc.damping[i, k], "decay_rate_per_h": loc.decay_rate[i, k] * HOUR}
                 for i, gg in enumerate(loc.gain) for k in range(loc.eigenvalue.shape[1])]
        best.append({"actuator": site, "best_gain": g, **_mode(lam)})
    return pd.DataFrame(rows), pd.DataFrame(best)


def _mode(lam: complex) -> dict:
    im = abs(lam.imag)
    return {"period_h": 2 * np.pi / im / HOUR if im > 0 else np.inf, "damping": -lam.real / abs(lam),
            "decay_rate_per_h": -lam.real * HOUR}


def delay_table(overrides: list[str], delays_s=DELAYS_S, resolutions=(12, 24), sites=SITES) -> pd.DataFrame:
    """For each actuator, at its delay-free optimal gain (``gain``, at the config's own resolution), each
    sensor delay (s) and number of modes N: the first mode (period_h, damping, decay_rate_per_h; followed
    along the gain at the config's resolution, the nearest eigenvalue at the others) and the fastest-growing
    closed-loop mode (max_growth_per_h, growth_period_min; growth <= 0: every mode decays)."""
    rows = []
    base = _models(overrides)
    built = {n: _models(overrides, n) for n in resolutions}
    for site in sites:
        g = closed_loop.optimal_gain(_system(base, site))[0]
        for d in delays_s:
            first = closed_loop.locus(_system(base, site, d), np.linspace(0.0, g, 41), 1).eigenvalue[-1, 0]
            for n in resolutions:
                ev = np.linalg.eigvals(_system(built[n], site, d).state_matrix(g))
                lam = ev[np.argmin(np.abs(ev - first))]
                worst = ev[np.argmax(ev.real)]
                rows.append({"actuator": site, "delay_s": d, "n_modes": n, "gain": g, **_mode(lam),
                             "max_growth_per_h": worst.real * HOUR,
                             "growth_period_min": 2 * np.pi / abs(worst.imag) / 60.0 if worst.imag else np.inf})
    return pd.DataFrame(rows)
