"""From a validated config to what a run is made of: the discretization and its initial state.

The one place the runners (:mod:`.transit_run`, :mod:`.control_run`, :mod:`.planar_run`) and the public API
(:mod:`.api`) build a model from a config, so none of them calls back into another (tests/test_layout.py checks
that no modules import each other).
"""
from __future__ import annotations

import numpy as np
from omegaconf import DictConfig

from ..physics.discretization import assumed_modes, fem
from ..physics.discretization.model import Model
from ..physics.longitudinal.initial import initial_state as physics_initial_state
from ..physics.params import KM, Params
from .parameters import to_params
from .schema import Basis, Initial, Method, Shape, UpperBasis


def build_model(cfg: DictConfig, params: Params | None = None) -> Model:
    """The discretization selected by ``model.method`` (and, for assumed modes, ``model.basis``)."""
    p = to_params(cfg) if params is None else params
    m = cfg.model
    if Method(m.method) is Method.fem:
        return fem.build(p, m.n_elements, n_xi=m.n_xi)
    upper_first = 1 if UpperBasis(m.upper_basis) is UpperBasis.lowest else m.n_modes + 1
    return assumed_modes.build(p, m.n_modes, m.n_quad, n_xi=m.n_xi, upper_first=upper_first,
                               basis=Basis(m.basis).value)


def initial_state(cfg: DictConfig, model: Model, eq_q: np.ndarray, mo) -> tuple[np.ndarray, np.ndarray]:
    """Initial (q, qdot) of ``cfg.sim`` (:func:`sepipe.physics.longitudinal.initial.initial_state`, offset in km)."""
    s = cfg.sim
    first = None if mo is None else mo.shapes[:, 0]
    try:
        return physics_initial_state(model, eq_q, first, start=Initial(s.initial).value,
                                     station_offset_m=s.initial_station_offset_km * KM,
                                     shape=Shape(s.initial_shape).value)
    except ValueError as exc:  # the physics names its argument; the user set the key
        raise ValueError(f"sim.initial_shape: {str(exc).removeprefix('shape: ')}") from exc


def climber_masses(cfg: DictConfig) -> np.ndarray:
    """The masses (kg) of the climbers in transit, one per :func:`sepipe.pipeline.validation.transits` motion."""
    return np.full(int(cfg.climber.count), float(cfg.climber.mass_kg))
