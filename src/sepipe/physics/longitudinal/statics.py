"""Static equilibrium Q(q*) = 0 by Newton's method with the analytic Jacobian -H(q)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..discretization.model import Model


@dataclass(frozen=True)
class Equilibrium:
    """Result of :func:`solve_equilibrium`: q* (m), residual norms |Q| (N) at q = 0 and at q*."""

    q: np.ndarray
    residual_at_zero: float
    residual: float
    iterations: int


ROUNDOFF_RTOL = 1e-9  # |Q| / |g_el| accepted after a micrometre Newton step


def force_scale(model: Model) -> float:
    """|g_el|: the size of the pre-tension terms that must cancel at equilibrium (N)."""
    return float(np.linalg.norm(model.g_el))


def solve_equilibrium(model: Model, q0=None, rtol: float = 1e-13, step_tol_m: float = 1e-6,
                      max_iter: int = 30) -> Equilibrium:
    """Newton iteration for Q(q) = 0 starting at ``q0`` (default q = 0).

    Converged when |Q| <= rtol * |g_el| (the scale of the cancelling tension terms), or when a Newton step
    moves no coordinate by more than ``step_tol_m`` (m) and leaves |Q| <= 1e-9 |g_el|: with quadratic
    convergence the residual is then at round-off, which for thousands of finite elements lies above
    rtol * |g_el| (FEM, 3000 elements: 1.6e-13). Raises RuntimeError
    otherwise: an unconverged equilibrium is never returned.
    """
    q = np.zeros(model.n) if q0 is None else np.array(q0, dtype=float)
    scale = force_scale(model)
    r_zero = float(np.linalg.norm(model.generalized_force(np.zeros(model.n))))
    for it in range(max_iter + 1):
        Q = model.generalized_force(q)
        res = float(np.linalg.norm(Q))
        if res <= rtol * scale:
            return Equilibrium(q=q, residual_at_zero=r_zero, residual=res, iterations=it)
        H = model.stiffness(q)
        dq = spla.spsolve(H.tocsc(), Q) if sp.issparse(H) else np.linalg.solve(H, Q)
        q = q + dq
        if np.max(np.abs(dq)) <= step_tol_m:
            res = float(np.linalg.norm(model.generalized_force(q)))
            if res <= ROUNDOFF_RTOL * scale:
                return Equilibrium(q=q, residual_at_zero=r_zero, residual=res, iterations=it + 1)
    raise RuntimeError(f"equilibrium: Newton did not converge in {max_iter} iterations "
                       f"(|Q| = {res:.3e} N, target {rtol * scale:.3e} N)")
