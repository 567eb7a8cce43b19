"""Public interface: ``design``, ``modes`` and ``simulate`` on a composed config.

Thin layer between the configuration (thesis units) and the SI numerical core.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
import xarray as xr
from omegaconf import DictConfig

from . import assumed_modes, fem
from . import design as _design
from .config import Method, Shape, UpperBasis, validate
from .dataset import modes_dataset, run_dataset
from .integrate import integrate
from .modal import linear_modes
from .model import Model
from .params import HOUR, KM, Params
from .params_config import to_params
from .statics import solve_equilibrium


def build_model(cfg: DictConfig, params: Params | None = None) -> Model:
    """The discretization selected by ``model.method``."""
    p = to_params(cfg) if params is None else params
    m = cfg.model
    if Method(m.method) is Method.fem:
        return fem.build(p, m.n_elements, n_xi=m.n_xi)
    upper_first = 1 if UpperBasis(m.upper_basis) is UpperBasis.lowest else m.n_modes + 1
    return assumed_modes.build(p, m.n_modes, m.n_quad, n_xi=m.n_xi, upper_first=upper_first)


def design(cfg: DictConfig) -> dict:
    """Design numbers (km, t, kN): see :func:`sepipe.design.summary`."""
    validate(cfg)
    return _design.summary(to_params(cfg))


def modes(cfg: DictConfig) -> xr.Dataset:
    """Linear modes about the static equilibrium: ``period`` (h) along ``mode``, longest first, and shapes."""
    validate(cfg)
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = linear_modes(model, eq.q, cfg.model.n_linear_modes)
    return modes_dataset(model, mo)


def initial_state(cfg: DictConfig, model: Model, eq_q: np.ndarray, mo) -> tuple[np.ndarray, np.ndarray]:
    """Initial (q, qdot): rest (q = 0) or the equilibrium, plus an optional station offset (thesis 4.7).

    The offset is a shape scaled so that the station moves by ``sim.initial_station_offset_km``:
    ``static_load``, the static response H^-1 e_S to a radial point load at the station, or ``first_mode``.
    Velocities start at zero.
    """
    s = cfg.sim
    q0 = np.zeros(model.n) if s.initial == "rest" else eq_q.copy()
    offset = s.initial_station_offset_km * KM
    if offset != 0.0:
        station = model.probes["station"]
        if Shape(s.initial_shape) is Shape.static_load:
            H = model.stiffness(q0)
            shape = spla.spsolve(H.tocsc(), station) if sp.issparse(H) else np.linalg.solve(H, station)
        else:
            shape = mo.shapes[:, 0]
        moved = station @ shape
        if abs(moved) < 1e-12 * np.linalg.norm(shape):
            raise ValueError(f"sim.initial_shape: the {Shape(s.initial_shape).value} shape does not move the station")
        q0 = q0 + shape * offset / moved
    return q0, np.zeros(model.n)


def simulate(cfg: DictConfig) -> xr.Dataset:
    """Nonlinear response over ``sim.duration_h`` as a dataset in thesis units (see :mod:`sepipe.dataset`)."""
    validate(cfg)
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    mo = linear_modes(model, eq.q, cfg.model.n_linear_modes)
    q0, v0 = initial_state(cfg, model, eq.q, mo)
    s = cfg.sim
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    traj = integrate(model, q0, v0, s.duration_h * HOUR, n_out, method=s.solver, rtol=s.rtol, atol_m=s.atol_m,
                     backend=s.backend)
    return run_dataset(cfg, model, eq, mo, traj)
