"""Assumed-modes discretization of thesis eqs. (3.1)-(3.4).

q = [a_1 .. a_N, b_1 .. b_N] (m);  u1 = eps0 s1 + sum a_i phi_i(s1/L01),  u2 = eps0 s2 + sum b_i phi_i(s2/L02),
phi_i(xi) = sin((i - 1/2) pi xi), so phi_i(1) = (-1)^(i+1). The upper ribbon, the counterweight and a climber
above the station ride on the station displacement u1(L01) (eqs. 3.9-3.10).

``upper_first`` selects the upper ribbon's functions phi_j, j = upper_first .. upper_first + N - 1: 1 is the
derivation (the N lowest shapes); N + 1 is section 3.3 read literally, whose upper block indexes
phi_j(xi_2) with the global j = N+1..2N (docs/printed_equations.md: this reading reproduces the published
periods). Both are valid Ritz bases of the same energies.
"""
from __future__ import annotations

import numpy as np

from . import design
from .model import Model, gauss_points
from .params import Params


def _wavenumbers(n_modes: int, first: int = 1):
    return (np.arange(first, first + n_modes) - 0.5) * np.pi


def basis(xi, n_modes: int, first: int = 1):
    """phi_i(xi), i = first .. first + N - 1, as an array (len(xi), N) (-)."""
    return np.sin(np.outer(np.atleast_1d(xi), _wavenumbers(n_modes, first)))


def basis_slope(xi, n_modes: int, first: int = 1):
    """d phi_i / d xi, shape (len(xi), N) (-)."""
    k = _wavenumbers(n_modes, first)
    return np.cos(np.outer(np.atleast_1d(xi), k)) * k


def end_values(n_modes: int, first: int = 1):
    """phi_i(1) = (-1)^(i+1), exactly."""
    return (-1.0) ** np.arange(first - 1, first - 1 + n_modes)


def default_quadrature(n_modes: int) -> int:
    """Gauss points per ribbon segment, 2N + 16.

    Resolves phi_N^2 exp F and the 1/r^2 gravity to round-off: linear periods change by < 1e-13 relative
    and the 24 h station response by < 1e-6 m against 4N + 48 points (docs/performance.md).
    """
    return 2 * n_modes + 16


def build(p: Params, n_modes: int, n_quad: int | None = None, n_xi: int = 41, upper_first: int = 1) -> Model:
    """Assemble the assumed-modes :class:`Model` with N modes per segment (2N coordinates)."""
    N = n_modes
    top = upper_first + N - 1  # highest function index on either segment
    nq = default_quadrature(max(N, top)) if n_quad is None else n_quad
    panels = int(np.ceil(nq / 32))  # Gauss-Legendre panels of at most 32 points, nq points in all
    order = int(np.ceil(nq / panels))
    xg, wg = gauss_points(0.0, 1.0, panels, order)
    end = end_values(N)  # phi_i(1) = (-1)^(i+1), i = 1..N
    end2 = end_values(N, upper_first)
    zeros = np.zeros((xg.size, N))
    one = 1.0 + p.eps0

    s1 = xg * p.L01
    s2 = xg * p.L02
    rows, w, r0, inertial = [], [], [], []

    def add(J, mass, radius, inert=True):
        rows.append(np.atleast_2d(J)); w.append(np.atleast_1d(mass)); r0.append(np.atleast_1d(radius))
        inertial.append(np.full(np.atleast_1d(mass).shape, inert))

    # lower ribbon (3.7), station (3.8), upper ribbon (3.9), counterweight (3.10)
    add(np.hstack([basis(xg, N), zeros]), design.linear_density(p, s1) * wg * p.L01, p.R + s1 * one)
    add(np.hstack([end, np.zeros(N)]), p.m_s, p.R + p.L01 * one)
    add(np.hstack([np.tile(end, (xg.size, 1)), basis(xg, N, upper_first)]),
        design.linear_density(p, p.L01 + s2) * wg * p.L02, p.R + (p.L01 + s2) * one)
    add(np.hstack([end, end2]), p.m_c, p.R + p.L0 * one)
    if p.m_e > 0.0:  # climber (3.6), on the lower or (future-work option) the upper ribbon
        add(climber_row(p, N, upper_first), p.m_e, p.R + p.d_e * one, p.climber_inertia)

    # elastic samples (3.27)-(3.29): du/ds = eps0 + sum a_i phi_i'(xi)/L01
    D = np.vstack([np.hstack([basis_slope(xg, N) / p.L01, zeros]),
                   np.hstack([zeros, basis_slope(xg, N, upper_first) / p.L02])])
    c_el = np.concatenate([p.E * design.area(p, s1) * wg * p.L01,
                           p.E * design.area(p, p.L01 + s2) * wg * p.L02])

    xi = np.linspace(0.0, 1.0, n_xi)
    zx = np.zeros((n_xi, N))
    probes = {
        "station": np.hstack([end, np.zeros(N)]),
        "upper": np.hstack([np.zeros(N), end2]),
        "counterweight": np.hstack([end, end2]),
    }
    if p.m_e > 0.0:
        probes["climber"] = climber_row(p, N, upper_first)
    fields = {"lower": np.hstack([basis(xi, N), zx]), "upper": np.hstack([zx, basis(xi, N, upper_first)])}
    names = [f"a{i}" for i in range(1, N + 1)] + [f"b{j}" for j in range(upper_first, upper_first + N)]
    return Model(params=p, method="assumed_modes", coord_names=names,
                 w=np.concatenate(w), r0=np.concatenate(r0), J=np.vstack(rows),
                 inertial=np.concatenate(inertial), c_el=c_el, D=D, probes=probes, fields=fields, xi=xi)


def climber_row(p: Params, N: int, upper_first: int = 1) -> np.ndarray:
    """Row of J for the climber at material coordinate d_e: lower ribbon, or station + upper ribbon."""
    if p.d_e <= p.L01:
        return np.hstack([basis(p.d_e / p.L01, N)[0], np.zeros(N)])
    return np.hstack([end_values(N), basis((p.d_e - p.L01) / p.L02, N, upper_first)[0]])
