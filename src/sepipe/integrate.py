"""Time integration of M qddot = Q(q) + Q_ext(t) with scipy's solve_ivp."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp

from .model import Model

Load = Callable[[float, np.ndarray], np.ndarray]  # (t, q) -> generalized force (N per unit q)


@dataclass(frozen=True)
class Trajectory:
    """Solution on the output grid: t (s), q and qdot (n, nt) in m and m/s, RHS evaluation count."""

    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    nfev: int


def make_rhs(model: Model, loads: tuple[Load, ...] = ()):
    """Right-hand side y' = [qdot, M^-1 (Q(q) + sum loads)] with M^-1 folded into precomputed matrices.

    Q(q) = J^T f(r) - g - K q, so M^-1 Q = (M^-1 J^T) f - M^-1 g - (M^-1 K) q: two mat-vecs and one
    vectorised evaluation of the gravity + centrifugal term over all mass points per call.
    Time-dependent loads (a moving climber, base motion) enter through ``loads``.
    """
    n = model.n
    p = model.params
    om2, mu = p.Omega**2, p.mu
    r0, w, J = model.r0, model.w, model.J
    if model.sparse:
        lu = spla.splu(model.M.tocsc())
        solve = lu.solve
        JT, K, g = J.T.tocsr(), model.K.tocsr(), model.g_el

        def accel(t, q):
            r = r0 + J @ q
            Q = JT @ (w * (om2 * r - mu / r**2)) - g - K @ q
            for load in loads:
                Q = Q + load(t, q)
            return solve(Q)
    else:
        cho = sla.cho_factor(model.M)
        A = sla.cho_solve(cho, J.T)
        b = sla.cho_solve(cho, model.g_el)
        C = sla.cho_solve(cho, model.K)

        def accel(t, q):
            r = r0 + J @ q
            a = A @ (w * (om2 * r - mu / r**2)) - b - C @ q
            for load in loads:
                a = a + sla.cho_solve(cho, load(t, q))
            return a

    def rhs(t, y):
        return np.concatenate([y[n:], accel(t, y[:n])])

    return rhs


def integrate(model: Model, q0, qdot0, duration_s: float, n_out: int, method: str = "DOP853",
              rtol: float = 1e-9, atol_m: float = 1e-4, loads: tuple[Load, ...] = ()) -> Trajectory:
    """Integrate from (q0, qdot0) over [0, duration_s] and sample ``n_out`` equally spaced times.

    ``atol_m`` is the absolute tolerance on displacements (m); velocities get atol_m times the highest
    modal frequency scale 1/T_ref with T_ref = 1 s, which is conservative. Raises RuntimeError if the solver
    fails or returns non-finite values: a partial trajectory is never returned.
    """
    n = model.n
    y0 = np.concatenate([np.asarray(q0, float), np.asarray(qdot0, float)])
    t_eval = np.linspace(0.0, duration_s, n_out)
    atol = np.concatenate([np.full(n, atol_m), np.full(n, atol_m * 1e-2)])
    sol = solve_ivp(make_rhs(model, loads), (0.0, duration_s), y0, method=method, t_eval=t_eval,
                    rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)) or sol.y.shape[1] != n_out:
        raise RuntimeError(f"integration failed ({method}, rtol={rtol:g}): {sol.message}")
    return Trajectory(t=sol.t, q=sol.y[:n], qdot=sol.y[n:], nfev=int(sol.nfev))
