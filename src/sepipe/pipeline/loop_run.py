"""Closed-loop modes of a composed case with ``control.actuator`` set (issue 27): :mod:`sepipe.physics.control.loop_modes`
on the configured resolution (``model.n_modes`` with assumed modes, ``model.n_elements`` with
``model.method=fem``), as a dataset in thesis units.

Variables along ``mode`` (longest natural period 2 pi / |lambda| first, one of each conjugate pair):
``period`` (h, 2 pi / Im lambda; inf for a real root), ``damping_ratio`` (-Re lambda / |lambda|),
``growth_rate`` (1/h, Re lambda: positive = growing), ``natural_period`` (h). Attributes: ``max_growth_rate``
(1/h) and ``max_growth_period_min`` of the fastest-growing mode over the whole spectrum (all eigenvalues of a
state of up to 1200; else the eigenvalues near the band of AC21, ``max_growth_complete`` = 0),
``control_gain``, ``servo_lag_s`` (m_res / C, AC11), ``n_states``.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from omegaconf import DictConfig, OmegaConf

from ..physics.control import actuator, loop_growth, loop_modes
from ..physics.params import HOUR
from ..physics.longitudinal.statics import solve_equilibrium
from .build import build_model
from .control_run import build_system
from .dataset import _var, cf_coordinate
from .schema import Actuator, Method

GAIN_TWIN = {"model": {"method": "assumed_modes", "basis": "legendre_log", "n_modes": 12}}


def loop_gain(cfg: DictConfig) -> float:
    """``control.gain``, or the first mode's optimum (:func:`sepipe.physics.control.closed_loop.optimal_gain`) on the
    config's own model if dense, else on its assumed-modes twin (``legendre_log``, N = 12: the ideal-sensor
    first mode converged to 1e-4, issue 27)."""
    if cfg.control.gain is not None:
        return float(cfg.control.gain)
    dense = cfg if Method(cfg.model.method) is Method.assumed_modes else OmegaConf.merge(cfg, GAIN_TWIN)
    model = build_model(dense)
    return build_system(dense, model, solve_equilibrium(model).q)[0].gain


def closed_loop_modes(cfg: DictConfig) -> xr.Dataset:
    """The closed-loop modes of a validated ``cfg`` (module docstring)."""
    site = Actuator(cfg.control.actuator).value
    gain = loop_gain(cfg)
    model = build_model(cfg)
    q = solve_equilibrium(model).q
    p, c = model.params, cfg.control
    Z = actuator.impedance(p, 0.0 if site == "anchor" else p.L0)
    lp = loop_modes.loop(model, q, site, Z, gain, delay_s=c.delay_s, stages=int(c.sensor_stages),
                         centering_s=c.centering_h * HOUR)
    n_out = int(cfg.model.n_linear_modes)
    if lp.A.shape[0] <= loop_modes.DENSE_MAX:
        lam = loop_modes.eigenvalues(lp)
    else:
        lam = loop_modes.upper_half(loop_modes.eigenvalues_near(lp, 1e-9j, k=2 * n_out + 4))
    lam = lam[np.argsort(np.abs(lam))][:n_out]
    worst = loop_growth.largest_growth(lp, p, site, gain, c.delay_s, stages=int(c.sensor_stages))
    im = np.abs(lam.imag)
    period = np.where(im > 0, 2 * np.pi / np.where(im > 0, im, 1.0), np.inf) / HOUR
    k = np.arange(1, lam.size + 1)
    ds = xr.Dataset(
        {"period": _var("mode", period, "h", "period of the closed-loop mode (inf: not oscillating)"),
         "damping_ratio": _var("mode", -lam.real / np.abs(lam), "1", "damping ratio -Re(lambda)/|lambda|"),
         "growth_rate": _var("mode", lam.real * HOUR, "1/h", "growth rate Re(lambda), positive = growing"),
         "natural_period": _var("mode", 2 * np.pi / np.abs(lam) / HOUR, "h", "natural period 2 pi / |lambda|")},
        coords={"mode": cf_coordinate("mode", k, {"units": "1",
                                                  "long_name": "mode number, longest natural period first"})})
    w = worst.eigenvalue
    ds.attrs.update({
        "control_actuator": site, "control_gain": gain, "control_delay_s": float(c.delay_s),
        "max_growth_rate": w.real * HOUR,
        "max_growth_period_min": float(2 * np.pi / abs(w.imag) / 60.0) if w.imag != 0 else float("inf"),
        "max_growth_complete": int(worst.complete), "servo_lag_s": lp.servo_lag_s, "n_states": lp.A.shape[0],
        "model_method": Method(cfg.model.method).value,
        "resolution": int(cfg.model.n_elements if Method(cfg.model.method) is Method.fem else cfg.model.n_modes),
    })
    return ds
