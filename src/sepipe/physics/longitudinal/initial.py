"""Initial states (q, qdot) of a run: rest, the static equilibrium, and a station offset (thesis 4.7)."""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..discretization.model import Model

STARTS = ("rest", "equilibrium")
SHAPES = ("static_load", "first_mode")


def initial_state(model: Model, q_eq: np.ndarray, first_mode: np.ndarray, start: str = "rest",
                  station_offset_m: float = 0.0, shape: str = "static_load") -> tuple[np.ndarray, np.ndarray]:
    """Initial (q, qdot): ``start`` = rest (q = 0) or equilibrium (q = q_eq), plus an optional station offset.

    The offset is a shape scaled so that the station moves by ``station_offset_m`` (m): ``static_load``, the
    static response H^-1 e_S to a radial point load at the station, or ``first_mode`` (the shape
    ``first_mode``). Velocities start at zero. Raises ValueError if the shape does not move the station.
    """
    if start not in STARTS or shape not in SHAPES:
        raise ValueError(f"initial_state: start must be one of {STARTS}, shape one of {SHAPES}")
    q0 = np.zeros(model.n) if start == "rest" else np.asarray(q_eq, dtype=float).copy()
    if station_offset_m != 0.0:
        station = model.probes["station"]
        if shape == "static_load":
            H = model.stiffness(q0)
            vec = spla.spsolve(H.tocsc(), station) if sp.issparse(H) else np.linalg.solve(H, station)
        else:
            vec = np.asarray(first_mode, dtype=float)
        moved = station @ vec
        if abs(moved) < 1e-12 * np.linalg.norm(vec):
            raise ValueError(f"shape: the {shape} shape does not move the station")
        q0 = q0 + vec * station_offset_m / moved
    return q0, np.zeros(model.n)
