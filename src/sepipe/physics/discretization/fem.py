"""Linear finite elements for the same continuum: the independent cross-check of the assumed modes.

The unknowns are nodal values of the displacement perturbation v(S) = u(S) - eps0 S along the whole
unstretched ribbon S in [0, L01 + L02] (m), with v(0) = 0 at the ground and a node at the station (S = L01).
The same energies as :mod:`sepipe.physics.discretization.model` are sampled with 3 Gauss points per element (consistent mass,
nonlinear gravity and centrifugal terms at the Gauss points), so the only change from the assumed modes is
the basis: piecewise-linear hats in place of global sines.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .. import design
from .model import Model, gauss_points
from ..params import Params


def nodes(p: Params, n_elements: int) -> np.ndarray:
    """Node coordinates S (m): n_elements uniform elements on each ribbon segment."""
    lower = np.linspace(0.0, p.L01, n_elements + 1)
    upper = np.linspace(p.L01, p.L0, n_elements + 1)[1:]
    return np.concatenate([lower, upper])


def interpolation(S, grid, slope: bool = False) -> sp.csr_matrix:
    """Sparse rows mapping nodal values (without the fixed node 0) to v(S), or dv/dS if ``slope``."""
    S = np.atleast_1d(np.asarray(S, dtype=float))
    k = np.clip(np.searchsorted(grid, S, side="right") - 1, 0, grid.size - 2)
    h = grid[k + 1] - grid[k]
    t = (S - grid[k]) / h
    left, right = (-1.0 / h, 1.0 / h) if slope else (1.0 - t, t)
    rows = np.repeat(np.arange(S.size), 2)
    cols = np.column_stack([k, k + 1]).ravel()
    vals = np.column_stack([np.broadcast_to(left, S.shape), np.broadcast_to(right, S.shape)]).ravel()
    full = sp.csr_matrix((vals, (rows, cols)), shape=(S.size, grid.size))
    return full[:, 1:].tocsr()  # node 0 is clamped to the ground


def build(p: Params, n_elements: int, n_xi: int = 41) -> Model:
    """Assemble the finite-element :class:`Model` (2 n_elements unknowns)."""
    grid = nodes(p, n_elements)
    one = 1.0 + p.eps0
    Sg, wg = [], []
    for a, b in ((0.0, p.L01), (p.L01, p.L0)):
        x, w = gauss_points(a, b, n_elements, 3)
        Sg.append(x); wg.append(w)
    Sg, wg = np.concatenate(Sg), np.concatenate(wg)
    n_ribbon = Sg.size
    # Gauss points sit strictly inside elements, so searchsorted never picks the wrong side of the station.
    J_rib = interpolation(Sg, grid)
    station = interpolation([p.L01], grid)
    cw = interpolation([p.L0], grid)
    blocks = [J_rib, station, cw]
    w = [design.linear_density(p, Sg) * wg, [p.m_s], [p.m_c]]
    wa = [wg * p.width, [0.0], [0.0]]  # area weights (m^2) of the surface force: the ribbon's points only
    r0 = [p.R + Sg * one, [p.R + p.L01 * one], [p.R + p.L0 * one]]
    inertial = [np.ones(n_ribbon, bool), [True], [True]]
    probes = {"station": _dense(station), "counterweight": _dense(cw)}
    probes["upper"] = probes["counterweight"] - probes["station"]
    if p.m_e > 0.0:
        climber = interpolation([p.d_e], grid)
        blocks.append(climber); w.append([p.m_e]); wa.append([0.0]); r0.append([p.R + p.d_e * one])
        inertial.append([p.climber_inertia]); probes["climber"] = _dense(climber)

    xi = np.linspace(0.0, 1.0, n_xi)
    lower_f = interpolation(xi * p.L01, grid).toarray()
    upper_f = interpolation(p.L01 + xi * p.L02, grid).toarray() - probes["station"][None, :]
    names = [f"v{k}" for k in range(1, grid.size)]
    return Model(params=p, method="fem", coord_names=names,
                 w=np.concatenate([np.asarray(x, float) for x in w]),
                 r0=np.concatenate([np.asarray(x, float) for x in r0]),
                 J=sp.vstack(blocks).tocsr(), inertial=np.concatenate([np.asarray(x, bool) for x in inertial]),
                 c_el=p.E * design.area(p, Sg) * wg, D=interpolation(Sg, grid, slope=True),
                 probes=probes, fields={"lower": lower_f, "upper": upper_f}, xi=xi,
                 wa=np.concatenate([np.asarray(x, float) for x in wa]))


def _dense(row: sp.csr_matrix) -> np.ndarray:
    return np.asarray(row.toarray()).ravel()
