"""A run with the controlled anchor (``control.actuator=anchor``): :mod:`sepipe.physics.anchor` on the
configured discretization, as a dataset with the actuator's motion, force, power and work.

The ribbon's coordinates q are relative to the moving anchor (the lifting of docs/derivation.md, 10), so the
absolute positions ``station_displacement``, ``station_above_geo``, ``counterweight_displacement`` and
``lower_field`` include the anchor's displacement b; ``station_extension`` and ``upper_displacement`` are
relative quantities and do not. Variables added (thesis units unless said): ``anchor_displacement`` (km),
``anchor_rate`` (m/s), ``anchor_force`` (N, on the ribbon, outward positive), ``anchor_power`` (W),
``anchor_work`` (J, cumulative; ``energy_change`` equals it, AC4), ``station_quasi_static`` (km: the station's
equilibrium for the current anchor position). Attributes: ``control_actuator``, ``control_gain`` (the one
used), ``control_gain_optimal`` (1 if computed), ``closed_loop_period_h`` and ``closed_loop_damping`` (first
mode at that gain, AC7), ``stroke_exceeded`` / ``rate_exceeded`` (1 if the run needed more than
``control.max_stroke_km`` / ``control.max_rate_m_s``: the limits are reported, not enforced),
``energy_balance_relative`` (max |E - E0 - W| / max |W|).
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from ..physics import anchor, closed_loop
from ..physics.integrate import Trajectory
from ..physics.params import HOUR, KM
from ..physics.statics import solve_equilibrium
from .dataset import _var, run_dataset
from .schema import ControlLaw
from .stability import checked_modes


def _system(cfg: DictConfig, model, q_ref) -> tuple[anchor.AnchorSystem, bool]:
    """The anchor system of ``cfg.control``; with ``control.gain`` null, at the computed optimum."""
    c = cfg.control
    fb = anchor.Feedback(ControlLaw(c.law).value, 1.0 if c.gain is None else float(c.gain),
                         centering_s=c.centering_h * HOUR, max_stroke_m=c.max_stroke_km * KM,
                         max_rate_m_s=c.max_rate_m_s)
    system = anchor.AnchorSystem(model, fb, q_ref)
    if c.gain is None:
        system.set_gain(closed_loop.optimal_gain(system)[0])
    return system, c.gain is None


def simulate_control(cfg: DictConfig, build_model, initial_state) -> xr.Dataset:
    """The run of a validated ``cfg`` with ``control.actuator=anchor`` (``build_model``: cfg -> Model;
    ``initial_state``: (cfg, model, q_eq, modes) -> (q0, qdot0), as :func:`sepipe.pipeline.api.initial_state`)."""
    s = cfg.sim
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    q0, v0 = initial_state(cfg, model, eq.q, mo)
    system, optimal = _system(cfg, model, eq.q)
    first = closed_loop.locus(system, np.linspace(0.0, system.gain, 41), 1).eigenvalue[-1, 0]
    n, n_out = model.n, int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    t = np.linspace(0.0, s.duration_h * HOUR, n_out)
    x0 = np.concatenate([q0, [0.0], v0, [0.0]])  # (q, b, qdot, bdot); anchor.simulate appends the work W
    atol = np.concatenate([np.full(n + 1, s.atol_m), np.full(n + 1, s.atol_m * 1e-2), [1e-3]])
    X, nfev, integrator = anchor.simulate(system, x0, t, rtol=s.rtol, atol=atol, backend=s.backend)
    q, b, qdot, bdot, W = X[:n], X[n], X[n + 1:2 * n + 1], X[2 * n + 1], X[-1]
    F = system.actuator_force(b, bdot)
    E = np.array([system.energy(X[:-1, j]) for j in range(n_out)])
    ds = run_dataset(cfg, model, eq, mo, Trajectory(t, q, qdot, nfev, integrator), energy=E)
    shift = b / KM
    for name in ("station_displacement", "station_above_geo", "counterweight_displacement"):
        ds[name] = ds[name] + shift
    ds["lower_field"] = ds["lower_field"] + shift[:, None]
    ds = ds.assign({
        "anchor_displacement": _var("time", shift, "km", "anchor displacement (outward)"),
        "anchor_rate": _var("time", bdot, "m/s", "anchor velocity (outward)"),
        "anchor_force": _var("time", F, "N", "force of the anchor on the ribbon (outward)"),
        "anchor_power": _var("time", F * bdot, "W", "power the anchor puts into the ribbon"),
        "anchor_work": _var("time", W, "J", "work of the anchor since the start"),
        "station_quasi_static": _var("time", (model.probes["station"] @ eq.q + system.static_station_shift() * b)
                                     / KM, "km", "station displacement in equilibrium for the current anchor position"),
    })
    balance = float(np.max(np.abs(E - E[0] - W)) / max(np.max(np.abs(W)), 1.0))
    fb = system.fb
    ds.attrs.update({
        "control_actuator": "anchor", "control_law": fb.law, "control_gain": system.gain,
        "control_gain_optimal": int(optimal),
        "closed_loop_period_h": float(2 * np.pi / abs(first.imag) / HOUR) if first.imag != 0 else float("inf"),
        "closed_loop_damping": float(-first.real / abs(first)),
        "stroke_exceeded": int(np.abs(b).max() > fb.max_stroke_m),
        "rate_exceeded": int(np.abs(bdot).max() > fb.max_rate_m_s),
        "energy_balance_relative": balance, "energy_drift_relative": balance,
    })
    return ds
