"""Time integration of the moving-climber equations (MC6)-(MC12) of :mod:`sepipe.physics.transit.climbers`.

Two paths with the same interval splitting, jumps and outputs: ``scipy`` (``solve_ivp`` DOP853 calling
:meth:`~sepipe.physics.transit.climbers.TransitSystem.evaluate`, any discretization) and ``cyrk`` (CyRK's DOP853
calling the numba kernel of :mod:`sepipe.physics.transit.kernels`; assumed modes). ``auto`` takes ``cyrk``
for assumed modes. SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.integrate import solve_ivp

from ..runtime import clock, kernel_args
from .climbers import TransitSystem

BACKENDS = ("auto", "scipy", "cyrk")


@dataclass(frozen=True)
class TransitRun:
    """Output of :func:`simulate` on the grid t (s): q, qdot (n, nt) in m, m/s; per climber (k, nt):
    position s (m), speed (m/s), radius (m), drive force F (N), drive power P (W), cumulative drive work W (J);
    energy E(t) (J, MC10, E(0) as the reference is up to the caller: E - E[0] = W.sum(0) by MC11)."""

    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    position: np.ndarray
    speed: np.ndarray
    radius: np.ndarray
    force: np.ndarray
    power: np.ndarray
    work: np.ndarray
    energy: np.ndarray
    events: np.ndarray  # interval boundaries used (s): breakpoints and kink crossings
    nfev: int
    integrator: str = ""
    extra_work: np.ndarray | None = None  # (j, nt) J: works beyond the drives' (a controlled ribbon's actuator)


def event_times(system: TransitSystem, duration_s: float) -> np.ndarray:
    """Profile breakpoints and kink crossings of all climbers in (0, duration_s), sorted (s)."""
    ts = []
    for tr in system.transits:
        ts.extend(tr.breakpoints())
        lo, hi = sorted((tr.start_m, tr.end_m))
        ts.extend(tr.time_at(s) for s in system.rows.kinks if lo < s < hi)
    ts = np.unique(np.asarray(ts, dtype=float))
    return ts[(ts > 0.0) & (ts < duration_s)]


def sample_energies(system, segs, ts, Y) -> np.ndarray:
    """The system's energy (MC10) at the samples ts of the states Y, on the pieces ``segs``."""
    n = system.model.n
    return np.array([system.energy(t, Y[:n, i], Y[n:2 * n, i], segs) for i, t in enumerate(ts)])


def interval_profiles(transits, ta: float, tb: float) -> np.ndarray:
    """(k, 4) rows (t_a, s_a, v_a, acc) of the climbers in the interval [ta, tb], where each moves with constant
    acceleration (the interval ends at every breakpoint of its profile): the kernels' ``prof`` argument."""
    prof = np.empty((len(transits), 4))
    for c, tr in enumerate(transits):
        s, v, _ = tr.state(ta)
        prof[c] = ta, s, v, tr.state(0.5 * (ta + tb))[2]
    return prof


class _Scipy:
    """One interval with solve_ivp's DOP853 on the Python right-hand side; outputs per sample in Python."""

    name = "scipy DOP853"

    def __init__(self, system: TransitSystem):
        self.system = system

    def solve(self, segs, ta, tb, y, t_eval, rtol, atol):
        n, sy = self.system.model.n, self.system

        def fun(t, yy):
            qddot, _, P = sy.evaluate(t, yy[:n], yy[n:2 * n], segs)
            return np.concatenate([yy[n:2 * n], qddot, P])

        sol = solve_ivp(clock.tracked(fun), (ta, tb), y, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
        ok = sol.status == 0 and sol.y.shape[1] == t_eval.size
        return (sol.y if ok else None), int(sol.nfev), sol.message

    def outputs(self, segs, ta, tb, ts, Y):
        """F, P, r (3, k, len(ts)) at the samples ts (the system's ``sample``) and the energy E (MC10) there."""
        n, sy = self.system.model.n, self.system
        out = np.empty((3, sy.m.size, ts.size))
        for i, t in enumerate(ts):
            F, P, r = sy.sample(t, Y[:n, i], Y[n:2 * n, i], segs)
            out[0, :, i], out[1, :, i], out[2, :, i] = F, P[:sy.m.size], r
        return out, sample_energies(sy, segs, ts, Y)


class _Cyrk:
    """One interval with CyRK's DOP853 on the compiled kernel (assumed modes: dense M, packed rows), called as a
    C callback (:mod:`sepipe.physics.runtime.cyrk_c`: the solution of ``pysolve_ivp`` without Python per call)."""

    def __init__(self, system: TransitSystem, family=None, extra: tuple = ()):
        import CyRK
        import numba

        from . import kernels as tk

        self.tk, self.system = tk, system
        model, p = system.model, system.model.params
        basis, N, first = family or system.rows.family
        cho = sla.cho_factor(model.M)
        c = np.ascontiguousarray
        self.fixed = (c(model.r0), c(model.J), c(model.w), c(model.wa), c(sla.cho_solve(cho, model.J.T)),
                      sla.cho_solve(cho, model.g_el), c(sla.cho_solve(cho, model.K)),
                      c(sla.cho_solve(cho, np.eye(model.n))), c(system.m))
        ratio = (p.R + p.L01 * system.one) / p.R
        self.packed = tk.pack_rows(basis, N, first, ratio) + (
            np.concatenate([[p.L01, p.L02, p.R, system.one], system.fp]),) + tuple(extra)
        self.name = f"CyRK {CyRK.__version__} DOP853 + numba {numba.__version__} RHS"
        self.kernel, self.spec = tk.rhs_c, "transit"  # rhs_inplace as a C callback (cyrk_c), its arguments

    def _args(self, segs, ta, tb):
        return self.fixed + (np.asarray(segs, dtype=np.int64), interval_profiles(self.system.transits, ta, tb)) \
            + self.packed

    def solve(self, segs, ta, tb, y, t_eval, rtol, atol):
        cyrk_c = self.tk.cyrk_c
        res = cyrk_c.solve(self.kernel, (ta, tb), y, t_eval, kernel_args.pack(self.spec, y.size, *self._args(segs, ta, tb)),
                           rtol, atol)
        ok = res.success and res.y.shape == (y.size, t_eval.size)
        # CyRK counts steps: DOP853 takes 12 stage evaluations per accepted step (a lower bound)
        return (res.y if ok else None), int(12 * res.steps_taken), res.message

    def outputs(self, segs, ta, tb, ts, Y):
        """F, P, r from the kernel, and E (MC10) from its r and rdot (no Python rows per sample)."""
        F, P, r, rdot = self.tk.outputs(np.ascontiguousarray(ts), np.ascontiguousarray(Y), *self._args(segs, ta, tb))
        n, sy = self.system.model.n, self.system
        E = np.array([sy.model.energy(Y[:n, i], Y[n:2 * n, i]) + sy.climber_energy(r[:, i], rdot[:, i])
                      for i in range(ts.size)])
        return np.array([F, P, r]), E


class _CyrkControlled(_Cyrk):
    """The compiled path of a controlled ribbon (:class:`~sepipe.physics.control.controlled_transit.ControlledTransit`):
    its kernel on the augmented ribbon, rows packed from the ribbon's family; outputs from the Python path."""

    def __init__(self, system):
        super().__init__(system, system.compiled_family, system.kernel_args())
        self.kernel, self.spec = self.tk.controlled_rhs_c, "controlled_transit"

    def outputs(self, segs, ta, tb, ts, Y):
        return _Scipy(self.system).outputs(segs, ta, tb, ts, Y)


def simulate(system: TransitSystem, q0, qdot0, duration_s: float, n_out: int, rtol: float = 1e-9,
             atol_m: float = 1e-4, atol_J: float = 1e-3, backend: str = "auto") -> TransitRun:
    """Integrate (MC6) with DOP853 from (q0, qdot0) at t = 0 and sample ``n_out`` times in [0, duration].

    The drive work W_c (MC9) is integrated with the state. The run is split at :func:`event_times`; at a kink
    crossing qdot jumps by (MC12) and the kinetic-energy change is added to the crossing climber's work.
    Tolerances: ``atol_m`` on displacements, atol_m / 100 s on velocities, ``atol_J`` on the work.
    ``backend``: see the module docstring; ``cyrk`` on a FEM ribbon is a ValueError.
    Raises RuntimeError if the solver fails or returns non-finite values.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)} (got {backend!r})")
    controlled = getattr(system, "compiled_family", None) is not None
    own = getattr(system, "compiled_path", None)  # a system with its own compiled path (the planar ribbon)
    compiled_ok = own is not None or ((system.rows.family is not None or controlled) and not system.model.sparse)
    if backend == "cyrk" and not compiled_ok:
        raise ValueError("backend: cyrk needs a dense (assumed-modes) ribbon")
    fast = own or (_CyrkControlled if controlled else _Cyrk)
    path = fast(system) if backend == "cyrk" or (backend == "auto" and compiled_ok) else _Scipy(system)
    n, k = system.model.n, system.m.size
    n_work = getattr(system, "n_work", k)  # a controlled ribbon adds its actuator's work (controlled_transit)
    t_out = np.linspace(0.0, duration_s, n_out)
    edges = np.concatenate([[0.0], event_times(system, duration_s), [duration_s]])
    atol = np.concatenate([np.full(n, atol_m), np.full(n, atol_m * 1e-2), np.full(n_work, atol_J)])
    y = np.concatenate([np.asarray(q0, float), np.asarray(qdot0, float), np.zeros(n_work)])
    Y, OUT, nfev, segs_prev = np.empty((2 * n + n_work, n_out)), np.empty((3, k, n_out)), 0, None
    E = np.empty(n_out)
    for i, (ta, tb) in enumerate(zip(edges[:-1], edges[1:])):
        segs = system.segments(0.5 * (ta + tb))
        if segs_prev is not None and segs != segs_prev:
            qdot, dW = system.jump(ta, y[:n], y[n:2 * n], segs_prev, segs)
            y = np.concatenate([y[:n], qdot, y[2 * n:2 * n + k] + dW, y[2 * n + k:]])
        segs_prev = segs
        last = i == edges.size - 2
        sel = np.nonzero((t_out >= ta) & ((t_out < tb) | (last & (t_out <= tb))))[0]
        t_eval = np.unique(np.append(t_out[sel], tb))  # tb last: the state carried to the next interval
        sol, calls, message = path.solve(segs, ta, tb, y, t_eval, rtol, atol)
        if sol is None or not np.all(np.isfinite(sol)):
            raise RuntimeError(f"integration failed ({path.name}, rtol={rtol:g}) in [{ta:g}, {tb:g}] s: {message}")
        nfev += calls
        clock.reached(tb)
        Y[:, sel] = sol[:, :sel.size]
        if sel.size:
            OUT[:, :, sel], E[sel] = path.outputs(segs, ta, tb, t_out[sel], Y[:, sel])
        y = sol[:, -1]
    q, qdot, W, W_extra = Y[:n], Y[n:2 * n], Y[2 * n:2 * n + k], Y[2 * n + k:]
    s, v = (np.array([getattr(tr, f)(t_out) for tr in system.transits]) for f in ("position", "speed"))
    F, P, r = OUT
    return TransitRun(t=t_out, q=q, qdot=qdot, position=s, speed=v, radius=r, force=F, power=P, work=W,
                      energy=E, events=edges[1:-1], nfev=nfev, integrator=f"{path.name}, rtol {rtol:g}",
                      extra_work=W_extra)
