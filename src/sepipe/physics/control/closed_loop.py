"""Closed-loop linear modes of a controlled ribbon (docs/derivation.md, 10, eq. AC8): complex eigenvalues of
the state matrix of :class:`sepipe.physics.anchor.AnchorSystem`, followed along the gain (root locus), and the
gain that makes the first mode decay fastest.

An eigenvalue lambda = -zeta omega_n + i omega_n sqrt(1 - zeta^2) (1/s) has the period 2 pi / Im(lambda) and
the damping ratio zeta = -Re(lambda) / |lambda|; an overdamped mode (real lambda) has zeta = 1 and no period.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.optimize import minimize_scalar

GAIN_GRID = np.concatenate([[0.0], np.geomspace(1e-4, 10.0, 241)])  # dimensionless gains of the locus


@dataclass(frozen=True)
class Locus:
    """Branches of the open-loop modes 1..k along ``gain``: eigenvalue (len(gain), k) (1/s), and from it
    period (s, inf where overdamped), damping ratio (-) and decay rate -Re(lambda) (1/s)."""

    gain: np.ndarray
    eigenvalue: np.ndarray

    @property
    def period(self):
        im = np.abs(self.eigenvalue.imag)
        return np.where(im > 0, 2.0 * np.pi / np.where(im > 0, im, 1.0), np.inf)

    @property
    def damping(self):
        return -self.eigenvalue.real / np.abs(self.eigenvalue)

    @property
    def decay_rate(self):
        return -self.eigenvalue.real


def _eigenvalues(system, gain):
    if gain <= 0.0:
        return open_loop(system, system.n)
    lam = np.linalg.eigvals(system.state_matrix(gain))
    return lam[lam.imag >= 0.0]  # one of each conjugate pair (and the real ones)


def open_loop(system, n_modes: int):
    """The first ``n_modes`` eigenvalues i omega of the fixed anchor (gain 0: an infinitely stiff dashpot),
    longest period first: the ribbon's linear modes about ``system.q_ref``."""
    lam2 = sla.eigh(system.H, system.model.M, eigvals_only=True)
    return 1j * np.sqrt(np.sort(lam2)[:n_modes])


def locus(system, gains=GAIN_GRID, n_modes: int = 3) -> Locus:
    """Follow each open-loop mode along increasing ``gains`` (continuation: at each gain the nearest
    eigenvalue to the branch's previous one; a branch that reaches the real axis follows its slower root)."""
    gains = np.asarray(gains, dtype=float)
    if gains[0] != 0.0 or np.any(np.diff(gains) <= 0):
        raise ValueError("locus: gains must start at 0 and increase")
    prev = open_loop(system, n_modes)
    out = np.empty((gains.size, prev.size), dtype=complex)
    out[0] = prev
    for i, g in enumerate(gains[1:], start=1):
        lam = _eigenvalues(system, g)
        for k in range(prev.size):
            near = np.abs(lam - prev[k])
            cand = lam[near <= near.min() * (1 + 1e-6) + 1e-300]
            prev[k] = cand[np.argmin(-cand.real)] if cand.size > 1 else cand[0]
        out[i] = prev
    return Locus(gain=gains, eigenvalue=out)


def optimal_gain(system, gains=GAIN_GRID) -> tuple[float, complex]:
    """The gain that maximises the first mode's decay rate -Re(lambda_1), and lambda_1 there.

    Grid search along :func:`locus`, then a bounded scalar refinement between the grid neighbours (the
    branch is followed from the grid point to the trial gain in 20 steps)."""
    loc = locus(system, gains, n_modes=1)
    rate = loc.decay_rate[:, 0]
    i = int(np.argmax(rate))
    lo, hi = gains[max(i - 1, 0)], gains[min(i + 1, gains.size - 1)]

    def branch(g):
        path = np.linspace(lo, g, 21) if g > lo else np.array([lo])
        lam = loc.eigenvalue[max(i - 1, 0), 0]
        for gg in path[1:]:
            cand = _eigenvalues(system, gg)
            lam = cand[np.argmin(np.abs(cand - lam))]
        return lam

    if hi > lo:
        res = minimize_scalar(lambda g: branch(g).real, bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-4 * hi})
        g_best = float(res.x)
    else:
        g_best = float(gains[i])
    return g_best, complex(branch(g_best))
