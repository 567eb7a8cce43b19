"""Public interface: ``design``, ``modes`` and ``simulate`` on a composed config.

Thin layer between the configuration (thesis units) and the SI numerical core.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from ..physics import assumed_modes, fem
from ..physics import design as _design
from ..physics.initial import initial_state as physics_initial_state
from ..physics.integrate import integrate
from ..physics.model import Model
from ..physics.params import HOUR, KM, Params
from ..physics.statics import solve_equilibrium
from .control_run import simulate_control
from .dataset import modes_dataset, run_dataset
from .loop_run import closed_loop_modes
from .parameters import to_params
from .planar_run import compute_modes as compute_planar_modes
from .planar_run import planar_modes_dataset, simulate_planar
from .schema import Actuator, Basis, Dynamics, Initial, Method, Motion, Shape, UpperBasis
from .stability import checked_modes
from .transit_run import simulate_transit
from .validation import validate


def build_model(cfg: DictConfig, params: Params | None = None) -> Model:
    """The discretization selected by ``model.method`` (and, for assumed modes, ``model.basis``)."""
    p = to_params(cfg) if params is None else params
    m = cfg.model
    if Method(m.method) is Method.fem:
        return fem.build(p, m.n_elements, n_xi=m.n_xi)
    upper_first = 1 if UpperBasis(m.upper_basis) is UpperBasis.lowest else m.n_modes + 1
    return assumed_modes.build(p, m.n_modes, m.n_quad, n_xi=m.n_xi, upper_first=upper_first,
                               basis=Basis(m.basis).value)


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
        return closed_loop_modes(cfg, build_model)
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    if Dynamics(cfg.model.dynamics) is Dynamics.planar:  # in- and out-of-plane, labelled (planar_run)
        return planar_modes_dataset(model, compute_planar_modes(cfg, model, eq.q))
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    return modes_dataset(model, mo)


def initial_state(cfg: DictConfig, model: Model, eq_q: np.ndarray, mo) -> tuple[np.ndarray, np.ndarray]:
    """Initial (q, qdot) of ``cfg.sim`` (:func:`sepipe.physics.initial.initial_state`, offset in km)."""
    s = cfg.sim
    first = None if mo is None else mo.shapes[:, 0]
    return physics_initial_state(model, eq_q, first, start=Initial(s.initial).value,
                                 station_offset_m=s.initial_station_offset_km * KM, shape=Shape(s.initial_shape).value)


def simulate(cfg: DictConfig) -> xr.Dataset:
    """Nonlinear response over ``sim.duration_h`` as a dataset in thesis units (see :mod:`sepipe.pipeline.dataset`)."""
    validate(cfg)
    if Dynamics(cfg.model.dynamics) is Dynamics.planar:
        return simulate_planar(cfg, build_model)
    if Motion(cfg.climber.motion) is Motion.transit:
        return simulate_transit(cfg, build_model)
    if Actuator(cfg.control.actuator) is not Actuator.none:
        return simulate_control(cfg, build_model, initial_state)
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes)
    q0, v0 = initial_state(cfg, model, eq.q, mo)
    s = cfg.sim
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    traj = integrate(model, q0, v0, s.duration_h * HOUR, n_out, method=s.solver, rtol=s.rtol, atol_m=s.atol_m,
                     backend=s.backend)
    return run_dataset(cfg, model, eq, mo, traj)
