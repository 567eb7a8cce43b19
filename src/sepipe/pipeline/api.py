"""Public interface: ``design``, ``modes`` and ``simulate`` on a composed config.

Thin layer between the configuration (thesis units) and the SI numerical core.
"""
from __future__ import annotations

import xarray as xr
from omegaconf import DictConfig

from ..physics import design as _design
from ..physics.longitudinal.integrate import integrate
from ..physics.longitudinal.statics import solve_equilibrium
from ..physics.params import HOUR
from .build import build_model, initial_state  # public: sepipe.build_model; initial_state for the tests
from .control_run import simulate_control
from . import environment_outputs
from .dataset import modes_dataset, run_dataset
from .diagnosis import explain
from .loop_run import closed_loop_modes
from .parameters import to_params
from .planar_run import compute_modes as compute_planar_modes
from .planar_run import planar_modes_dataset, simulate_planar
from .schema import Actuator, Dynamics, Motion
from .stability import checked_modes
from .transit_run import simulate_transit
from .validation import validate


def design(cfg: DictConfig) -> dict:
    """Design numbers (km, t, kN): see :func:`sepipe.physics.design.summary`."""
    validate(cfg)
    return _design.summary(to_params(cfg))


def modes(cfg: DictConfig) -> xr.Dataset:
    """Linear modes about the static equilibrium: ``period`` (h) along ``mode``, longest first, and shapes.

    With ``model.dynamics=planar``: the in-plane (gyroscopic) and out-of-plane modes, longest first, with
    ``mode_label`` (pendulum, lateral, longitudinal, out_of_plane_pendulum, out_of_plane), ``mode_plane`` and
    ``kinetic_fraction`` (:func:`sepipe.pipeline.planar_run.planar_modes_dataset`).

    With ``control.actuator`` set: the closed-loop modes at the configured resolution (``model.n_modes``, or
    ``model.method=fem`` with ``model.n_elements``), longest first, with ``period`` (h), ``damping_ratio`` and
    ``growth_rate`` (1/h, positive = growing), and the fastest-growing mode in the attributes
    (:func:`sepipe.pipeline.loop_run.closed_loop_modes`)."""
    validate(cfg, linear=True)
    if Actuator(cfg.control.actuator) is not Actuator.none and Dynamics(cfg.model.dynamics) is not Dynamics.planar:
        return closed_loop_modes(cfg)
    try:
        model = build_model(cfg)
        eq = solve_equilibrium(model)
    except RuntimeError as exc:
        err = explain(cfg, exc)
        if err is None:
            raise
        raise err from exc
    if Dynamics(cfg.model.dynamics) is Dynamics.planar:  # in- and out-of-plane, labelled (planar_run)
        return planar_modes_dataset(model, compute_planar_modes(cfg, model, eq.q))
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    return modes_dataset(model, mo)


def simulate(cfg: DictConfig) -> xr.Dataset:
    """Nonlinear response over ``sim.duration_h`` as a dataset in thesis units (see :mod:`sepipe.pipeline.dataset`).

    A solver's failure (no static equilibrium, a failed integration) caused by a key changed from the case as
    shipped is a ValueError naming that key (:func:`sepipe.pipeline.diagnosis.explain`)."""
    validate(cfg)
    try:
        ds = _simulate(cfg)
    except RuntimeError as exc:
        err = explain(cfg, exc)
        if err is None:
            raise
        raise err from exc
    return environment_outputs.add(ds, to_params(cfg), Dynamics(cfg.model.dynamics) is Dynamics.planar)


def _simulate(cfg: DictConfig) -> xr.Dataset:
    if Dynamics(cfg.model.dynamics) is Dynamics.planar:
        return simulate_planar(cfg)
    if Motion(cfg.climber.motion) is Motion.transit:
        return simulate_transit(cfg)
    if Actuator(cfg.control.actuator) is not Actuator.none:
        return simulate_control(cfg)
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    q0, v0 = initial_state(cfg, model, eq.q, mo)
    s = cfg.sim
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    traj = integrate(model, q0, v0, s.duration_h * HOUR, n_out, method=s.solver, rtol=s.rtol, atol_m=s.atol_m,
                     backend=s.backend)
    ds = run_dataset(cfg, model, eq, mo, traj)
    if model.params.tide is not None:  # the energy changes by the tides' work (the energy balance)
        ds["environment_work"] = ("time", environment_outputs.tide_work(model, traj), {
            "units": "J", "long_name": "work of the tides' time dependence, the integral of dV/dt at fixed q"})
    return ds
