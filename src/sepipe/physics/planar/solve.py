"""Time integration of the planar ribbon: free motion (P3) and climbers in transit (P12).

Two paths: ``scipy`` (``solve_ivp`` DOP853 on the Python right-hand sides of
:class:`~sepipe.physics.planar.model.PlanarModel` / :class:`~sepipe.physics.planar.transit.PlanarTransitSystem`,
any discretization) and ``cyrk`` (CyRK's DOP853 on the numba kernel of :mod:`sepipe.physics.planar.kernels`,
assumed-modes ribbons). ``auto`` takes ``cyrk`` for assumed modes. Transits go through
:func:`sepipe.physics.transit.solve.simulate` (interval splitting at breakpoints and kinks, momentum jumps),
to which :class:`CyrkPlanar` is the compiled path. SI units.
"""
from __future__ import annotations

import numpy as np
import scipy
import scipy.linalg as sla
from scipy.integrate import solve_ivp

from ..runtime import clock, kernel_args
from ..transit import kernels as tk
from ..longitudinal.integrate import BACKENDS, Trajectory
from .model import PlanarModel
from ..transit.solve import interval_profiles


def kernel_arrays(pm: PlanarModel, family=None) -> tuple:
    """The fixed kernel arguments (r0, J, w, wa, D, c_el, M^-1) and the packed rows + geo of ``family``
    ((basis, N, upper_first); None: a sine family of the right size, unused without climbers)."""
    m, p = pm.base, pm.params
    c = np.ascontiguousarray
    Minv = sla.cho_solve(sla.cho_factor(m.M), np.eye(m.n))
    fixed = (c(m.r0), c(m.J), c(m.w), c(m.wa), c(m.D), c(m.c_el), c(Minv))  # M of the inertial points is in Minv
    basis, N, first = family or ("sine", m.n // 2, 1)
    ratio = (p.R + p.L01 * (1.0 + p.eps0)) / p.R
    geo = np.concatenate([[p.L01, p.L02, p.R, 1.0 + p.eps0, float(pm.n_fields)], p.field])  # planar_kernels.FIELD
    return fixed, tk.pack_rows(basis, N, first, ratio) + (geo,)


def diagnostics(pm: PlanarModel, t, q, qdot, system=None, segs=None):
    """Compiled per-sample integrals at the samples t (s) of (q, qdot) (n, T) of an assumed-modes ribbon:
    kinetic energy, Jacobi integral, angular momentum (T,), the climbers' angular momenta (k, T) and the
    anchor's force (T, 3) (:func:`sepipe.physics.planar.integrals.diagnostics`); ``system``: the
    :class:`~sepipe.physics.planar.transit.PlanarTransitSystem` whose climbers are on the pieces ``segs``
    (one list per sample), None for the free ribbon. The Python methods are the reference
    (tests/test_planar_compiled_diagnostics.py)."""
    from . import integrals as pk

    p, T = pm.params, np.size(t)
    fixed, packed = kernel_arrays(pm, system.rows.family if system is not None else None)
    fixed = fixed[:3] + fixed[4:]  # the integrals take no area weights (the surface force is not in them)
    if system is None:
        m, s_ref = np.zeros(0), np.zeros(0)
        S = V = A = np.zeros((0, T))
        seg = np.zeros((0, T), dtype=np.int64)
    else:
        m = np.ascontiguousarray(system.m, dtype=float)
        s_ref = p.R + system.one * np.array([tr.start_m for tr in system.transits])
        S, V, A = (np.ascontiguousarray(np.array(x).T.reshape(m.size, T))
                   for x in zip(*(system.profile(tt) for tt in t)))
        seg = np.ascontiguousarray(np.array(segs, dtype=np.int64).T.reshape(m.size, T))
    Y = np.ascontiguousarray(np.vstack([q, qdot]))
    # the free ribbon's accelerations by its Cholesky solve, as PlanarModel.anchor_force takes them
    qdd = np.zeros((pm.n, 0)) if system is not None else \
        np.ascontiguousarray(np.array([pm.acceleration(x, v) for x, v in zip(q.T, qdot.T)]).T.reshape(pm.n, T))
    kin, E, H, Hc, F = pk.diagnostics(Y, S, V, A, seg, *fixed, np.ascontiguousarray(pm.base.M),
                                      np.ascontiguousarray(pm.base.inertial), m, s_ref, *packed, p.eps0, qdd)
    return kin, E, H, Hc, F.T


def _no_climbers():
    return np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros((0, 4))


def integrate_free(pm: PlanarModel, q0, qdot0, duration_s: float, n_out: int, rtol: float = 1e-9,
                   atol_m: float = 1e-4, backend: str = "auto") -> Trajectory:
    """Free motion (P3) from (q0, qdot0) sampled at ``n_out`` equally spaced times over [0, duration_s].

    Tolerances: ``atol_m`` on displacements, atol_m / 100 s on velocities. Raises RuntimeError if the solver
    fails or returns non-finite values; ``cyrk`` on a FEM ribbon is a ValueError."""
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)} (got {backend!r})")
    if backend == "cyrk" and pm.sparse:
        raise ValueError("backend: cyrk needs a dense (assumed-modes) ribbon")
    if pm.constrain_lateral:
        raise ValueError("integrate_free: a ribbon with constrain_lateral runs on the longitudinal model")
    n = pm.n
    y0 = np.concatenate([np.asarray(q0, float), np.asarray(qdot0, float)])
    t_eval = np.linspace(0.0, duration_s, n_out)
    atol = np.concatenate([np.full(n, atol_m), np.full(n, atol_m * 1e-2)])
    if backend == "cyrk" or (backend == "auto" and not pm.sparse):
        from ..runtime import cyrk_c
        from . import kernels as pk

        fixed, packed = kernel_arrays(pm)
        m, seg, prof = _no_climbers()
        res = cyrk_c.solve(pk.rhs_c, (0.0, float(duration_s)), y0, t_eval,
                           kernel_args.pack("planar", y0.size, *fixed, m, seg, prof, *packed), rtol, atol)
        if not res.success or res.y.shape != (2 * n, n_out) or not np.all(np.isfinite(res.y)):
            raise RuntimeError(f"integration failed (cyrk DOP853, rtol={rtol:g}): {res.message}")
        clock.reached(duration_s)
        import CyRK
        import numba

        return Trajectory(t=t_eval, q=res.y[:n], qdot=res.y[n:], nfev=int(12 * res.steps_taken),
                          integrator=f"CyRK {CyRK.__version__} DOP853 + numba {numba.__version__} planar RHS, "
                                     f"rtol {rtol:g}")
    sol = solve_ivp(clock.tracked(pm.rhs), (0.0, duration_s), y0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)) or sol.y.shape[1] != n_out:
        raise RuntimeError(f"integration failed (DOP853, rtol={rtol:g}): {sol.message}")
    clock.reached(duration_s)
    return Trajectory(t=sol.t, q=sol.y[:n], qdot=sol.y[n:], nfev=int(sol.nfev),
                      integrator=f"scipy {scipy.__version__} solve_ivp DOP853 (planar), rtol {rtol:g}")


class CyrkPlanar:
    """Compiled interval solver of :func:`sepipe.physics.transit.solve.simulate` for a planar transit."""

    def __init__(self, system):
        import CyRK
        import numba

        from . import kernels as pk

        self.pk, self.system = pk, system
        self.fixed, self.packed = kernel_arrays(system.model, system.rows.family)
        self.fixed = self.fixed + (np.ascontiguousarray(system.m),)
        self.name = f"CyRK {CyRK.__version__} DOP853 + numba {numba.__version__} planar RHS"

    def _args(self, segs, ta, tb):
        return self.fixed + (np.asarray(segs, dtype=np.int64), interval_profiles(self.system.transits, ta, tb)) \
            + self.packed

    def solve(self, segs, ta, tb, y, t_eval, rtol, atol):
        from ..runtime import cyrk_c

        res = cyrk_c.solve(self.pk.rhs_c, (ta, tb), y, t_eval, kernel_args.pack("planar", y.size, *self._args(segs, ta, tb)),
                           rtol, atol)
        ok = res.success and res.y.shape == (y.size, t_eval.size)
        return (res.y if ok else None), int(12 * res.steps_taken), res.message

    def outputs(self, segs, ta, tb, ts, Y):
        """F, P, |r_c| from the kernel and the energy (P13) at the samples (compiled: :func:`diagnostics`)."""
        out = self.pk.outputs(np.ascontiguousarray(ts), np.ascontiguousarray(Y), *self._args(segs, ta, tb))
        n = self.system.model.n
        E = diagnostics(self.system.model, ts, Y[:n], Y[n:2 * n], self.system, [list(segs)] * np.size(ts))[1]
        return out, E
