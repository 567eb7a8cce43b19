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
from .statics import solve_equilibrium


def quasi_static(system: TransitSystem, positions: np.ndarray, q_start) -> np.ndarray:
    """q_qs (n, nt): the equilibrium of :meth:`TransitSystem.parked` at each column of ``positions`` (m,
    (k, nt)), one Newton solve per distinct column, warm-started from the previous one."""
    out, cache, q = np.empty((system.model.n, positions.shape[1])), {}, np.asarray(q_start, dtype=float)
    for j in range(positions.shape[1]):
        key = tuple(np.round(positions[:, j], 3))
        if key not in cache:
            q = solve_equilibrium(system.parked(positions[:, j]), q0=q).q
            cache[key] = q
        out[:, j] = cache[key]
    return out


def slopes(system: TransitSystem, s) -> np.ndarray:
    """j'(s) (len(s), n) of the system's rows, each s inside its smooth piece (1/m per unit q); assumed modes
    through the compiled rows of :mod:`sepipe.physics.transit_kernels` (equal to 1e-13)."""
    rows, s = system.rows, np.asarray(s, dtype=float)
    if rows.family is None:
        return np.array([rows.jet(x, rows.segment(x))[1] for x in s])
    from . import transit_kernels as tk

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
