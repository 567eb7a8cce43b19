"""Quasi-static state and ribbon stress of a transit (docs/derivation.md, 9, "Stress at the climber").

A climber is a point load: the tension jumps by its drive force across it, so the strain has a jump that a
smooth basis cannot represent. The assumed-modes strain oscillates around the jump (Gibbs): a 20 t climber
gives a spurious maximum of 1.037 E eps0 with 12 Legendre functions where a 1600-element FEM gives 1.006.
The stress is therefore split as in the mode-acceleration method:

    sigma(s, t) = E [eps0 + j'_F(s) . q_F,qs(t)]  +  E j'(s) . [q(t) - q_qs(t)]

with q_qs the quasi-static state (the ribbon's equilibrium with the climbers held where they are), the first
term from a fine FEM ribbon (element strains resolve the jump to one element), the second, the dynamic part,
from the run's own discretization (smooth: the jump is quasi-static up to the climber's small acceleration
force). SI units.
"""
from __future__ import annotations

import numpy as np

from .climbers import TransitSystem
from ..longitudinal.statics import solve_equilibrium


QS_TOL_M = 1e-6  # interpolated quasi-static states: max |q error| (m) at the check nodes
QS_FIRST_DEGREE = 16  # Chebyshev degree of the first try on an interval; doubled until QS_TOL_M holds


def quasi_static(system: TransitSystem, positions: np.ndarray, q_start, t=None, tol_m: float = QS_TOL_M) -> np.ndarray:
    """q_qs (n, nt): the equilibrium of :meth:`TransitSystem.parked` at each column of ``positions`` (m,
    (k, nt)), warm-started from the previous solve.

    Without ``t``: one Newton solve per distinct column. With ``t`` (s, (nt,): the sample times of the
    columns, ``positions`` being the system's transit profiles there): between consecutive
    :func:`~sepipe.physics.transit.solve.event_times` every climber's position is a polynomial in t on one
    smooth piece of the rows, so q_qs(t) is smooth there and is interpolated in t on Chebyshev-Lobatto
    nodes (exact solves), the degree doubled from :data:`QS_FIRST_DEGREE` until the interpolant of degree n
    is within ``tol_m`` of the exact solves at the n new nodes of degree 2n (then the degree-2n interpolant
    is used). An interval with no more samples than nodes is solved at its samples. A 50 km/h ground-to-station
    transit (4301 samples): 129 solves instead of 4197, error 2e-7 m against per-sample solves, which is
    the spread of the exact solves themselves with their warm start (Newton stops at round-off).
    """
    positions = np.atleast_2d(np.asarray(positions, dtype=float))
    q = np.asarray(q_start, dtype=float)
    if t is None:
        return _solved(system, positions, q)[0]
    from .solve import event_times

    t = np.asarray(t, dtype=float)
    if t.shape != positions.shape[1:] or t.size < 2 or np.any(np.diff(t) <= 0.0) or not np.allclose(
            _profile(system, t), positions, rtol=0.0, atol=1e-6):
        raise ValueError("quasi_static: t must be the increasing sample times of the transits' positions")
    out = np.empty((system.model.n, t.size))
    edges = np.concatenate([[t[0]], event_times(system, t[-1]), [t[-1]]])
    edges = edges[edges >= t[0]]
    owner = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, edges.size - 2)  # interval of each sample
    for i in range(edges.size - 1):
        cols = np.flatnonzero(owner == i)
        if cols.size:
            out[:, cols], q = _interval(system, edges[i], edges[i + 1], t[cols], positions[:, cols], q, tol_m)
    return out


def _profile(system: TransitSystem, t) -> np.ndarray:
    """Positions (m, (k, len(t))) of the system's climbers at the times t (s)."""
    return np.array([tr.position(t) for tr in system.transits]).reshape(len(system.transits), -1)


def _solved(system: TransitSystem, positions, q):
    """Per-column solves (one per distinct column, rounded to the mm), warm-started; and the last state."""
    out, cache = np.empty((system.model.n, positions.shape[1])), {}
    for j in range(positions.shape[1]):
        key = tuple(np.round(positions[:, j], 3))
        if key not in cache:
            q = solve_equilibrium(system.parked(positions[:, j]), q0=q).q
            cache[key] = q
        out[:, j] = cache[key]
    return out, q


def _interval(system: TransitSystem, ta: float, tb: float, ts, positions, q, tol_m: float):
    """q_qs at the samples ``ts`` inside one interval [ta, tb] between events (see :func:`quasi_static`), and
    the state at the interval's last sample (the next interval's warm start)."""
    distinct = np.unique(np.round(positions, 3), axis=1).shape[1]
    n = QS_FIRST_DEGREE
    if distinct <= 2 * n + 1 or tb <= ta:
        return _solved(system, positions, q)
    x = np.cos(np.pi * np.arange(n + 1) / n)  # Lobatto nodes on [-1, 1], x[0] = 1 (tb) ... x[n] = -1 (ta)
    values = _node_solves(system, ta, tb, x, np.empty(0), np.empty((q.size, 0)), q)
    while 2 * n + 1 < distinct:
        x_new = np.cos(np.pi * np.arange(1, 2 * n, 2) / (2 * n))  # the nodes of degree 2n between
        new = _node_solves(system, ta, tb, x_new, x, values, q)
        err = float(np.max(np.abs(_barycentric(x, values, x_new) - new)))
        x2 = np.empty(2 * n + 1)
        x2[0::2], x2[1::2] = x, x_new
        v2 = np.empty((values.shape[0], 2 * n + 1))
        v2[:, 0::2], v2[:, 1::2] = values, new
        x, values, n = x2, v2, 2 * n
        if err <= tol_m:
            out = _barycentric(x, values, (2.0 * np.asarray(ts) - (ta + tb)) / (tb - ta))
            return out, out[:, -1]
    return _solved(system, positions, values[:, -1])  # not resolved with fewer nodes than samples


def _node_solves(system: TransitSystem, ta: float, tb: float, x, x_known, known, q):
    """Exact solves at the nodes x (on [-1, 1]) of [ta, tb] (values (n, len(x))), each warm-started from the
    nearest node already solved (``x_known``, ``known``); without any, in time order from ``q``."""
    times = 0.5 * (ta + tb) + 0.5 * (tb - ta) * np.asarray(x)
    pos = _profile(system, times)
    values = np.empty((system.model.n, times.size))
    for j in np.argsort(times):
        if x_known.size:
            q = known[:, int(np.argmin(np.abs(x_known - x[j])))]
        q = solve_equilibrium(system.parked(pos[:, j]), q0=q).q
        values[:, j] = q
    return values


def _barycentric(x, values, xs) -> np.ndarray:
    """The polynomial through (x, values) on Chebyshev-Lobatto nodes x, at xs (second barycentric form)."""
    w = (-1.0) ** np.arange(x.size)
    w[0] *= 0.5
    w[-1] *= 0.5
    d = np.asarray(xs, dtype=float)[:, None] - x[None, :]
    hit = d == 0.0
    d[hit] = 1.0
    C = w / d
    rows = hit.any(axis=1)
    C[rows] = hit[rows]
    return values @ (C / C.sum(axis=1, keepdims=True)).T


def slopes(system: TransitSystem, s) -> np.ndarray:
    """j'(s) (len(s), n) of the system's rows, each s inside its smooth piece (1/m per unit q); assumed modes
    through the compiled rows of :mod:`sepipe.physics.transit.kernels` (equal to 1e-13)."""
    rows, s = system.rows, np.asarray(s, dtype=float)
    if rows.family is None:
        return np.array([rows.jet(x, rows.segment(x))[1] for x in s])
    from . import kernels as tk

    p = system.model.params
    packed = tk.pack_rows(*rows.family, (p.R + p.L01 * system.one) / p.R)
    return np.array([tk.jet(x, rows.segment(x), *packed, p.L01, p.L02)[1] for x in s])


def stress(system: TransitSystem, fine: TransitSystem, positions, q, q_qs, s, samples) -> dict:
    """The stress split above, on the unstretched coordinates ``s`` (m) at the sample columns ``samples``.

    ``fine``: the same climbers on a fine FEM ribbon (its quasi-static states are solved here, at the samples
    only). Returns ``field`` (len(samples), len(s)) (Pa); ``dynamic_max`` (Pa): max |dynamic part| over all
    columns of q and all s; ``quasi_static_max`` / ``quasi_static_min`` (Pa, per sample): the extremes of the
    quasi-static part over s.
    """
    p = system.model.params
    dyn = p.E * (slopes(system, s) @ (np.asarray(q) - np.asarray(q_qs)))  # (len(s), nt)
    qf = quasi_static(fine, np.asarray(positions)[:, samples], np.zeros(fine.model.n))
    static = p.E * (p.eps0 + slopes(fine, s) @ qf)  # (len(s), len(samples))
    return {"field": (static + dyn[:, samples]).T, "dynamic_max": float(np.abs(dyn).max()),
            "quasi_static_max": static.max(axis=0), "quasi_static_min": static.min(axis=0)}
