"""The rows j(s), j'(s), j''(s) of a discretization at any material coordinate s (eqs. MC2-MC3): one place for
the Python rows (:class:`Rows`, :func:`rows_for`: assumed modes of every family, FEM) and their compiled form for the
kernels (:func:`pack_rows` packs a family: per segment, either the sine family (wavenumbers) or a Legendre series
(coefficients of psi, d psi/d eta, d^2 psi/d eta^2 in P_0..P_D of x = 2 eta - 1) with the optional log-radius map
eta(xi) of ``legendre_log``; :func:`jet` evaluates it in numba; the kernels read it back as
:data:`sepipe.physics.runtime.kernel_args.SPECS` describes). The transit and planar climbers use both. SI units.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numba
import numpy as np
from numpy.polynomial import legendre as npleg

from ..params import Params
from . import bases, fem
from .model import Model

SINE, LEGENDRE = 0, 1


@lru_cache(maxsize=None)
def _legendre_curvature_coefficients(n_modes: int, first: int) -> np.ndarray:
    """Legendre-series coefficients (rows: degree, columns: function) of d^2 psi_k / d xi^2 as a function of
    x = 2 xi - 1: psi_k' = sqrt(2 (2k-1)) P_{k-1}(x), so psi_k'' = 2 sqrt(2 (2k-1)) P'_{k-1}(x); psi_1'' = 0."""
    top = first + n_modes - 1
    C = np.zeros((max(top, 1), n_modes))
    for col, k in enumerate(range(first, first + n_modes)):
        if k >= 2:
            d = npleg.legder(np.eye(k)[k - 1])
            C[:d.size, col] = 2.0 * np.sqrt(2.0 * (2 * k - 1)) * d
    return C


def _legendre_curvatures(xi, n_modes: int, first: int = 1):
    """d^2 psi_i / d xi^2 of :func:`sepipe.physics.discretization.bases.legendre_values`, shape (len(xi), N) (-)."""
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    return np.atleast_2d(npleg.legval(2.0 * xi - 1.0, _legendre_curvature_coefficients(n_modes, first)).T)


def _curvature_function(basis: str, lower: bool, radius_ratio: float):
    """d^2 phi / d xi^2 for family ``basis`` on one segment (the second derivative bases.py does not give)."""
    if basis == "sine":
        def curv(xi, n, first=1):
            k = (np.arange(first, first + n) - 0.5) * np.pi
            return -bases.sine_values(xi, n, first) * k**2
        return curv
    if basis == "legendre" or (basis == "legendre_log" and not lower):
        return _legendre_curvatures
    if basis == "legendre_log":
        eta, deta = bases.log_radius_map(radius_ratio)
        beta = radius_ratio - 1.0

        def curv(xi, n, first=1):
            xi = np.atleast_1d(np.asarray(xi, dtype=float))
            e1 = deta(xi)
            e2 = -e1 * beta / (1.0 + beta * xi)  # d^2 eta / d xi^2
            return (_legendre_curvatures(eta(xi), n, first) * e1[:, None]**2
                    + bases.legendre_slopes(eta(xi), n, first) * e2[:, None])
        return curv
    raise ValueError(f"basis: must be one of {', '.join(bases.FAMILIES)} (got {basis!r})")


@dataclass
class Rows:
    """j(s), j'(s), j''(s) of a discretization (eq. MC2-MC3): ``jet(s, seg)`` -> three (n,) arrays (1, 1/m,
    1/m^2 per unit q); ``segment(s)`` -> index of the smooth piece containing s; ``kinks`` (m): the
    material coordinates where j' jumps (pieces meet). At a kink ``seg`` says which side is meant."""

    n: int
    kinks: np.ndarray
    segment: callable
    jet: callable
    family: tuple | None = None  # (basis, N, upper_first) of assumed modes: the compiled path packs these


def assumed_modes_rows(p: Params, n_modes: int, upper_first: int = 1, basis: str = "sine") -> Rows:
    """Rows of :func:`sepipe.physics.discretization.assumed_modes.build` (same family, N and upper_first) at any s in [0, L0].

    Piece 0 is the lower ribbon (s <= L01), piece 1 the upper ribbon: station row + upper field, eq. (3.9).
    """
    N = n_modes
    one = 1.0 + p.eps0
    r_g, r_s, r_c = p.R, p.R + p.L01 * one, p.R + p.L0 * one
    low, up = bases.segments(basis, r_g, r_s, r_c)
    c_low = _curvature_function(basis, True, r_s / r_g)
    c_up = _curvature_function(basis, False, r_c / r_s)
    end = low.end_values(N)
    z = np.zeros(N)

    def jet(s, seg):
        if seg == 0:
            xi = s / p.L01
            return (np.concatenate([low.values(xi, N)[0], z]), np.concatenate([low.slopes(xi, N)[0] / p.L01, z]),
                    np.concatenate([c_low(xi, N)[0] / p.L01**2, z]))
        xi = (s - p.L01) / p.L02
        return (np.concatenate([end, up.values(xi, N, upper_first)[0]]),
                np.concatenate([z, up.slopes(xi, N, upper_first)[0] / p.L02]),
                np.concatenate([z, c_up(xi, N, upper_first)[0] / p.L02**2]))

    return Rows(n=2 * N, kinks=np.array([p.L01]), segment=lambda s: int(s > p.L01), jet=jet,
                family=(basis, N, upper_first))


def fem_rows(p: Params, n_elements: int) -> Rows:
    """Rows of :func:`sepipe.physics.discretization.fem.build`: linear hats, piece k = element k, j'' = 0 inside elements."""
    grid = fem.nodes(p, n_elements)
    n = grid.size - 1

    def segment(s):
        return int(np.clip(np.searchsorted(grid, s, side="right") - 1, 0, grid.size - 2))

    def jet(s, k):
        h = grid[k + 1] - grid[k]
        t = (s - grid[k]) / h
        j, dj = np.zeros(n + 1), np.zeros(n + 1)
        j[k], j[k + 1] = 1.0 - t, t
        dj[k], dj[k + 1] = -1.0 / h, 1.0 / h
        return j[1:], dj[1:], np.zeros(n)  # node 0 is clamped

    return Rows(n=n, kinks=grid[1:-1].copy(), segment=segment, jet=jet)


def rows_for(model: Model, basis: str = "sine") -> Rows:
    """The :class:`Rows` of ``model`` (``basis``: the family it was built with, assumed modes only).

    Raises ValueError if the rows do not reproduce the model's output fields (e.g. a wrong ``basis``).
    """
    p = model.params
    if model.method == "fem":
        rows = fem_rows(p, model.n // 2)
    else:
        first = int(model.coord_names[model.n // 2][1:])
        rows = assumed_modes_rows(p, model.n // 2, first, basis)
    for name, s in (("lower", model.xi * p.L01), ("upper", p.L01 + model.xi * p.L02)):
        J = np.array([rows.jet(x, rows.segment(x))[0] for x in s])
        if name == "upper":
            J = J - model.probes["station"][None, :]
        if not np.allclose(J, np.asarray(model.fields[name]), rtol=0, atol=1e-12):
            raise ValueError(f"rows_for: the rows do not reproduce the model's {name} field (basis {basis!r}?)")
    return rows



# --- the compiled rows ---------------------------------------------------------------------------------------

def _legendre_series(n_modes: int, first: int, degree: int) -> np.ndarray:
    """Coefficients (3, degree + 1, N) of psi_k, d psi_k / d eta, d^2 psi_k / d eta^2 (bases.py's legendre
    family) as Legendre series in x = 2 eta - 1 (d / d eta = 2 d / dx)."""
    C = np.zeros((3, degree + 1, n_modes))
    for col, k in enumerate(range(first, first + n_modes)):
        c = np.zeros(k + 1)
        if k == 1:
            c[:2] = 0.5  # psi_1 = eta = (1 + x) / 2
        else:
            c[k], c[k - 2] = 1.0, -1.0
            c /= np.sqrt(2.0 * (2 * k - 1))
        for d in range(3):
            C[d, :c.size, col] = c
            c = 2.0 * npleg.legder(c) if c.size > 1 else np.zeros(1)
    return C


def pack_rows(basis: str, n_modes: int, first: int, radius_ratio_lower: float):
    """The packed rows of an assumed-modes ribbon (family ``basis``, N per segment, upper functions from
    ``first``): kind (2,) int, beta (2,) (0: no log map), wavenumbers (2, N), coefficients (2, 3, D + 1, N),
    end values of the lower functions (N,)."""
    top = first + n_modes
    kind = np.full(2, SINE if basis == "sine" else LEGENDRE, dtype=np.int64)
    beta = np.array([radius_ratio_lower - 1.0 if basis == "legendre_log" else 0.0, 0.0])
    wav = np.array([(np.arange(1, 1 + n_modes) - 0.5) * np.pi, (np.arange(first, top) - 0.5) * np.pi])
    coef = np.zeros((2, 3, top + 1, n_modes))
    end = np.zeros(n_modes)
    if basis == "sine":
        end[:] = (-1.0) ** np.arange(n_modes)
    else:
        coef[0] = _legendre_series(n_modes, 1, top)
        coef[1] = _legendre_series(n_modes, first, top)
        end[0] = 1.0
    return kind, beta, wav, coef, end


@numba.njit(cache=True)
def _family(kind, beta, wav, coef, xi, v, dv, ddv):
    """psi, d psi / d xi, d^2 psi / d xi^2 of one segment's family at xi, written into v, dv, ddv (N,)."""
    n = v.size
    if kind == SINE:
        for i in range(n):
            a = wav[i]
            sv = np.sin(a * xi)
            v[i], dv[i], ddv[i] = sv, a * np.cos(a * xi), -a * a * sv
        return
    if beta > 0.0:
        lg = np.log1p(beta)
        eta = np.log1p(beta * xi) / lg
        e1 = beta / ((1.0 + beta * xi) * lg)
        e2 = -e1 * beta / (1.0 + beta * xi)
    else:
        eta, e1, e2 = xi, 1.0, 0.0
    x = 2.0 * eta - 1.0
    D = coef.shape[1]
    P = np.empty(D)
    P[0] = 1.0
    if D > 1:
        P[1] = x
    for m in range(1, D - 1):
        P[m + 1] = ((2 * m + 1) * x * P[m] - m * P[m - 1]) / (m + 1)
    for i in range(n):
        a = b = c = 0.0
        for m in range(D):
            a += coef[0, m, i] * P[m]
            b += coef[1, m, i] * P[m]
            c += coef[2, m, i] * P[m]
        v[i], dv[i], ddv[i] = a, b * e1, c * e1 * e1 + b * e2


@numba.njit(cache=True)
def jet(s, seg, kind, beta, wav, coef, end, L01, L02):
    """Rows j, j', j'' (2N,) at the unstretched coordinate s (m) on piece ``seg`` (0 lower, 1 upper), as
    :func:`sepipe.physics.transit.climbers.assumed_modes_rows`."""
    N = end.size
    j, dj, ddj = np.zeros(2 * N), np.zeros(2 * N), np.zeros(2 * N)
    v, dv, ddv = np.empty(N), np.empty(N), np.empty(N)
    if seg == 0:
        _family(kind[0], beta[0], wav[0], coef[0], s / L01, v, dv, ddv)
        j[:N], dj[:N], ddj[:N] = v, dv / L01, ddv / (L01 * L01)
    else:
        _family(kind[1], beta[1], wav[1], coef[1], (s - L01) / L02, v, dv, ddv)
        j[:N], j[N:], dj[N:], ddj[N:] = end, v, dv / L02, ddv / (L02 * L02)
    return j, dj, ddj
