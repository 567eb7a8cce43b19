"""Time integration of M qddot = Q(q) + Q_ext(t) with scipy's solve_ivp."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import scipy
import scipy.linalg as sla
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp

from ..runtime import clock, kernel_args
from .. import forces
from ..discretization.model import Model

Load = Callable[[float, np.ndarray], np.ndarray]  # (t, q) -> generalized force (N per unit q)


@dataclass(frozen=True)
class Trajectory:
    """Solution on the output grid: t (s), q and qdot (n, nt) in m and m/s, RHS evaluations, what solved it."""

    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    nfev: int
    integrator: str = ""


def make_rhs(model: Model, loads: tuple[Load, ...] = ()):
    """Right-hand side y' = [qdot, M^-1 (Q(q) + sum loads)] with M^-1 folded into precomputed matrices.

    Q(q) = J^T f(r) - g - K q, so M^-1 Q = (M^-1 J^T) f - M^-1 g - (M^-1 K) q: two mat-vecs and one
    vectorised evaluation of the gravity + centrifugal term over all mass points per call.
    Time-dependent loads (a moving climber, base motion) enter through ``loads``.
    """
    n = model.n
    fp = model.field
    r0, w, wa, J = model.r0, model.w, model.wa, model.J
    if model.sparse:
        lu = spla.splu(model.M.tocsc())
        solve = lu.solve
        from .kernels import csr_matvec

        def matvec(A):  # x -> A @ x, the sums of scipy's CSR product (compiled, no scipy.sparse dispatch)
            A = A.tocsr()
            return lambda x: csr_matvec(A.indptr, A.indices, A.data, x)

        Jx, JTx, Kx, g = matvec(J), matvec(J.T.tocsr()), matvec(model.K), model.g_el
        csr = [x for A in (J.tocsr(), J.T.tocsr(), model.K.tocsr()) for x in (A.indptr, A.indices, A.data)]
        from .kernels import fem_force

        def accel(t, q):
            if not loads:  # the same sums in one compiled call (kernels.fem_force)
                return solve(fem_force(t, q, r0, w, wa, fp, g, *csr))
            r = r0 + Jx(q)
            Q = JTx(forces.radial_loads(w, wa, r, t, fp)) - g - Kx(q)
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
            a = A @ forces.radial_loads(w, wa, r, t, fp) - b - C @ q
            for load in loads:
                a = a + sla.cho_solve(cho, load(t, q))
            return a

    def rhs(t, y):
        return np.concatenate([y[n:], accel(t, y[:n])])

    return rhs


BACKENDS = ("auto", "scipy", "cyrk")


def integrate(model: Model, q0, qdot0, duration_s: float, n_out: int, method: str = "DOP853",
              rtol: float = 1e-9, atol_m: float = 1e-4, loads: tuple[Load, ...] = (),
              backend: str = "auto") -> Trajectory:
    """Integrate from (q0, qdot0) over [0, duration_s] and sample ``n_out`` equally spaced times.

    ``atol_m`` is the absolute tolerance on displacements (m); velocities get atol_m / (100 s). Backends:
    ``scipy`` (``solve_ivp`` with ``method``, any model, time-dependent loads) and ``cyrk`` (CyRK's Cython
    DOP853 calling a cached numba right-hand side; dense models without loads). ``auto`` takes ``cyrk`` where it
    applies and ``method`` is DOP853. Raises RuntimeError if the solver fails or returns non-finite values:
    a partial trajectory is never returned.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)} (got {backend!r})")
    n = model.n
    y0 = np.concatenate([np.asarray(q0, float), np.asarray(qdot0, float)])
    t_eval = np.linspace(0.0, duration_s, n_out)
    atol = np.concatenate([np.full(n, atol_m), np.full(n, atol_m * 1e-2)])
    fast_ok = not model.sparse and not loads and method == "DOP853"
    if backend == "cyrk" and not fast_ok:
        raise ValueError("backend: cyrk needs a dense model, method DOP853 and no time-dependent loads")
    if backend == "cyrk" or (backend == "auto" and fast_ok):
        return _integrate_cyrk(model, y0, duration_s, t_eval, rtol, atol)
    sol = solve_ivp(clock.tracked(make_rhs(model, loads)), (0.0, duration_s), y0, method=method, t_eval=t_eval,
                    rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)) or sol.y.shape[1] != n_out:
        raise RuntimeError(f"integration failed ({method}, rtol={rtol:g}): {sol.message}")
    clock.reached(duration_s)
    return Trajectory(t=sol.t, q=sol.y[:n], qdot=sol.y[n:], nfev=int(sol.nfev),
                      integrator=f"scipy {scipy.__version__} solve_ivp {method}, rtol {rtol:g}")


def _compiled_args(model: Model):
    cho = sla.cho_factor(model.M)
    A = np.ascontiguousarray(sla.cho_solve(cho, model.J.T))
    b = sla.cho_solve(cho, model.g_el)
    C = np.ascontiguousarray(sla.cho_solve(cho, model.K))
    return (np.ascontiguousarray(model.r0), np.ascontiguousarray(model.J), np.ascontiguousarray(model.w),
            np.ascontiguousarray(model.wa), A, b, C, model.field)


def _integrate_cyrk(model: Model, y0, duration_s, t_eval, rtol, atol) -> Trajectory:
    """CyRK's DOP853 (C++) with the cached numba kernel as a C callback (:mod:`.cyrk_c`, the same solution as
    ``CyRK.pysolve_ivp`` without a Python call per evaluation); CyRK samples ``t_eval`` from its dense output."""
    from ..runtime import cyrk_c
    from .kernels import rhs_c

    n = model.n
    res = cyrk_c.solve(rhs_c, (0.0, duration_s), y0, t_eval, kernel_args.pack("longitudinal", 2 * n, *_compiled_args(model)),
                       rtol, atol)
    if not res.success or res.y.shape != (2 * n, t_eval.size) or not np.all(np.isfinite(res.y)):
        raise RuntimeError(f"integration failed (cyrk DOP853, rtol={rtol:g}): {res.message}")
    clock.reached(duration_s)
    # Estimate: DOP853 takes 12 stage evaluations per accepted step; rejected steps and the 3 extra stages of
    # its dense output are not counted, so this is a lower bound (scipy's nfev counts all of them).
    import CyRK
    import numba

    return Trajectory(t=t_eval, q=res.y[:n], qdot=res.y[n:], nfev=int(12 * res.steps_taken),
                      integrator=f"CyRK {CyRK.__version__} DOP853 + numba {numba.__version__} RHS, rtol {rtol:g}")
