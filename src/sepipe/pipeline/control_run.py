"""A run with a controlled actuator (``control.actuator=anchor|counterweight``): :mod:`sepipe.physics.control.actuator`
on the configured discretization, as a dataset with the actuator's motion, force, power and work.

Anchor: the ribbon's coordinates q are relative to the moving foot (the lifting of docs/derivation.md, 10), so
the absolute positions ``station_displacement``, ``station_above_geo``, ``counterweight_displacement`` and
``lower_field`` include the actuator's displacement b; ``station_extension`` and ``upper_displacement`` are
relative quantities and do not. Counterweight: b is the paid-out tether between the ribbon's top and the
counterweight, so only ``counterweight_displacement`` includes it (``upper_displacement`` stays the ribbon's
top end relative to the station).

Variables added (thesis units unless said): ``actuator_displacement`` (km, b), ``actuator_rate`` (m/s),
``actuator_command`` (m/s, the clipped velocity command of AC11), ``actuator_force`` (N, on the shifted part,
outward positive), ``actuator_power`` (W), ``actuator_work`` (J, cumulative; ``energy_change`` equals it,
AC6), ``actuator_tension`` (N, T_a of AC9: the tension at the actuator), ``station_quasi_static`` (km: the
station's equilibrium for the current b). For the anchor the same five also as ``anchor_displacement``,
``anchor_rate``, ``anchor_force``, ``anchor_power``, ``anchor_work`` (the first version's names).
Attributes: ``control_actuator``, ``control_gain`` (the one used), ``control_gain_optimal`` (1 if computed),
``control_delay_s``, ``closed_loop_period_h`` and ``closed_loop_damping`` (first mode at that gain, AC7),
``closed_loop_max_growth_per_s`` (the largest real part over all closed-loop modes: > 0 means some discrete
mode grows, as a sensor delay can make it, AC12), ``rate_limited_fraction`` / ``stroke_limited_fraction``
(share of the samples where the command was clipped by ``control.max_rate_m_s`` / by the end-stop ramp of
``control.max_stroke_km``), ``stroke_exceeded`` / ``rate_exceeded`` (1 if the motion went beyond the limits,
which the clip is there to prevent), ``energy_balance_relative`` (max |E - E0 - W| / max |W|).
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from .build import build_model, initial_state
from ..physics.control import actuator
from ..physics.control import closed_loop
from ..physics.longitudinal.integrate import Trajectory
from ..physics.params import HOUR, KM
from ..physics.longitudinal.statics import solve_equilibrium
from .dataset import _var, run_dataset
from .schema import Actuator, ControlLaw
from .stability import checked_modes

ANCHOR_ALIASES = ("displacement", "rate", "force", "power", "work")  # actuator_X is also anchor_X


def feedback(cfg: DictConfig, gain: float | None = None) -> actuator.Feedback:
    """The :class:`~sepipe.physics.control.actuator.Feedback` of ``cfg.control`` (``gain`` replaces a null one)."""
    c = cfg.control
    g = gain if c.gain is None else float(c.gain)
    return actuator.Feedback(ControlLaw(c.law).value, 1.0 if g is None else float(g),
                             centering_s=c.centering_h * HOUR, max_stroke_m=c.max_stroke_km * KM,
                             max_rate_m_s=c.max_rate_m_s, delay_s=c.delay_s, stages=int(c.sensor_stages))


def build_system(cfg: DictConfig, model, q_ref) -> tuple[actuator.ActuatorSystem, bool]:
    """The actuator system of ``cfg.control``; with ``control.gain`` null, at the computed optimum (for the
    configured sensor delay)."""
    site = Actuator(cfg.control.actuator).value
    system = actuator.ActuatorSystem(model, feedback(cfg), q_ref, site=site)
    if cfg.control.gain is None:
        system.set_gain(closed_loop.optimal_gain(system)[0])
    return system, cfg.control.gain is None


def simulate_control(cfg: DictConfig) -> xr.Dataset:
    """The run of a validated ``cfg`` with a controlled actuator."""
    s = cfg.sim
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    q0, v0 = initial_state(cfg, model, eq.q, mo)
    system, optimal = build_system(cfg, model, eq.q)
    first, growth = first_mode(system)
    n, k, n_out = model.n, system.lags, int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    t = np.linspace(0.0, s.duration_h * HOUR, n_out)
    z0 = system.initial_sensor(q0, 0.0)
    x0 = np.concatenate([q0, [0.0], v0, [0.0], z0])  # (q, b, qdot, bdot, z); simulate appends the work W
    atol = np.concatenate([np.full(n + 1, s.atol_m), np.full(n + 1, s.atol_m * 1e-2),
                           np.full(k, max(abs(system.F0), 1.0) * 1e-9), [1e-3]])
    X, nfev, integrator = actuator.simulate(system, x0, t, rtol=s.rtol, atol=atol, backend=s.backend)
    q, b, qdot, bdot, W = X[:n], X[n], X[n + 1:2 * n + 1], X[2 * n + 1], X[-1]
    Ta = np.array([system.held_tension(q[:, j], b[j]) for j in range(n_out)])
    Tm = X[2 * n + 1 + k] if k else Ta
    cmd, raw = system.command(b, Tm)
    F = system.F0 - system.kappa * b - system.c * bdot + (Tm - Ta) + system.c * (cmd - raw)
    E = np.array([system.energy(X[:-1, j]) for j in range(n_out)])
    ds = run_dataset(cfg, model, eq, mo, Trajectory(t, q, qdot, nfev, integrator), energy=E)
    station_eq = model.probes["station"] @ eq.q + system.static_shift("station") * b
    ds = add_actuator(ds, system, optimal, first, growth, b, bdot, cmd, raw, F, Ta, W, station_eq)
    balance = float(np.max(np.abs(E - E[0] - W)) / max(np.max(np.abs(W)), 1.0))
    ds.attrs.update({"energy_balance_relative": balance, "energy_drift_relative": balance})
    return ds


def first_mode(system) -> tuple[complex, float]:
    """The closed-loop first mode at the system's gain, and the largest real part over all its modes (1/s)."""
    first = closed_loop.locus(system, np.linspace(0.0, system.gain, 41), 1).eigenvalue[-1, 0]
    return first, float(np.linalg.eigvals(system.state_matrix()).real.max())


def add_actuator(ds: xr.Dataset, system, optimal: bool, first: complex, growth: float, b, bdot, cmd, raw, F, Ta, W,
                 station_eq) -> xr.Dataset:
    """``ds`` (a run on the ribbon's coordinates) with the actuator's displacement ``b`` (m) added where it moves
    absolute positions, the actuator's variables and attributes (module docstring). ``station_eq`` (m): the
    station's equilibrium for the current b along time."""
    shift = b / KM
    if system.site == "anchor":
        for name in ("station_displacement", "station_above_geo", "counterweight_displacement"):
            ds[name] = ds[name] + shift
        ds["lower_field"] = ds["lower_field"] + shift[:, None]
    else:
        ds["counterweight_displacement"] = ds["counterweight_displacement"] + shift
    what = "anchor displacement (outward)" if system.site == "anchor" else "paid-out counterweight tether"
    new = {
        "actuator_displacement": _var("time", shift, "km", what),
        "actuator_rate": _var("time", bdot, "m/s", f"rate of the {what}"),
        "actuator_command": _var("time", cmd, "m/s", "clipped velocity command of the winch (AC11)"),
        "actuator_force": _var("time", F, "N", "force of the actuator on what it moves (outward)"),
        "actuator_power": _var("time", F * bdot, "W", "power the actuator puts into the ribbon"),
        "actuator_work": _var("time", W, "J", "work of the actuator since the start"),
        "actuator_tension": _var("time", Ta, "N", "tension at the actuator (AC9)"),
        "station_quasi_static": _var("time", station_eq / KM, "km",
                                     "station displacement in equilibrium for the current actuator position"),
    }
    if system.site == "anchor":
        new.update({f"anchor_{a}": new[f"actuator_{a}"] for a in ANCHOR_ALIASES})
    ds = ds.assign(new)
    fb = system.fb
    hi_rate = np.abs(raw) > fb.max_rate_m_s
    clipped = np.abs(cmd - raw) > 1e-12 * fb.max_rate_m_s
    ds.attrs.update({
        "control_actuator": system.site, "control_law": fb.law, "control_gain": system.gain,
        "control_gain_optimal": int(optimal), "control_delay_s": float(fb.delay_s),
        "closed_loop_period_h": float(2 * np.pi / abs(first.imag) / HOUR) if first.imag != 0 else float("inf"),
        "closed_loop_damping": float(-first.real / abs(first)),
        "closed_loop_max_growth_per_s": growth,
        "rate_limited_fraction": float(np.mean(clipped & hi_rate)),
        "stroke_limited_fraction": float(np.mean(clipped & ~hi_rate)),
        "stroke_exceeded": int(np.abs(b).max() > fb.max_stroke_m * (1 + 1e-3)),
        # b follows the clipped command in m_res / C, which DOP853 resolves to about 1 % where saturated
        "rate_exceeded": int(np.abs(bdot).max() > fb.max_rate_m_s * (1 + 1e-2)),
    })
    return ds
