"""Compiled right-hand side of the moving-climber equations (MC6)-(MC9), for assumed-modes ribbons (numba).

The same equations as :meth:`sepipe.physics.transit.climbers.TransitSystem.evaluate`, written without Python objects so
that CyRK's DOP853 can call them: the rows j, j', j'' of the basis at the climbers' positions are evaluated
inside the kernel from a packed description (:func:`pack_rows`): per segment, either the sine family
(wavenumbers) or a Legendre series (coefficients of psi, d psi/d eta, d^2 psi/d eta^2 in P_0..P_D of
x = 2 eta - 1) with the optional log-radius map eta(xi) of ``legendre_log``. Within one integration interval
every climber moves with constant acceleration (the interval ends at every breakpoint of its profile), so its
motion is passed as (t_a, s_a, v_a, acc): s(t) = s_a + v_a (t - t_a) + acc (t - t_a)^2 / 2. ``geo`` packs
(L01, L02, R, 1 + eps0) and then the body-force field ``fp`` of :mod:`sepipe.physics.forces` (``geo[FIELD:]``).
SI units.
:func:`rhs_c` and :func:`controlled_rhs_c` are the kernels as C callbacks (:mod:`sepipe.physics.runtime.cyrk_c`).
"""
from __future__ import annotations

import numba
import numpy as np

from .. import forces
from ..discretization.rows import LEGENDRE, SINE, jet, pack_rows  # noqa: F401 (re-exported)
from ..runtime import cyrk_c, unpack

FIELD = 4  # geo[FIELD:] is the force field fp


@numba.njit(cache=True)
def solve_small(S, x):
    """np.linalg.solve(S, x) for a vector x; one climber (1 x 1) by the division LAPACK's dgesv makes, bit for bit,
    without its copies and checks."""
    if S.shape[0] == 1:
        return x / S[0, 0]
    return np.linalg.solve(S, x)


@numba.njit(cache=True)
def _ribbon(t, q, r0, J, w, wa, A, b, C, fp):
    """X = A (w f(r) + wa P(r)) - b - C q (MC6 without the climbers), r = r0 + J q, f of
    :func:`sepipe.physics.forces.radial`, P of :func:`sepipe.physics.forces.pressure_radial` (only when on);
    the elementwise steps in one loop (numpy's arithmetic, no temporaries)."""
    r = J @ q
    srp = fp[forces.SRP] != 0.0
    for p in range(r.size):
        rp = r0[p] + r[p]
        r[p] = w[p] * forces.radial(rp, t, fp)
        if srp:
            r[p] += wa[p] * forces.pressure_radial(rp, t, fp)
    X = A @ r
    Cq = C @ q
    for i in range(X.size):
        X[i] = (X[i] - b[i]) - Cq[i]
    return X


@numba.njit(cache=True)
def _climbers(t, q, qd, m, seg, prof, kind, beta, wav, coef, end, geo, on_b, JT, rc, rdot, b_c, a_tr, f_c, v_c):
    """Per climber at (t, q, qd): rows JT (k, n), r_c (MC2), b_c, rdot_c (MC3), a_c (MC5), f(r_c), s'. With
    n = 2N + 1 (a controlled ribbon, controlled_transit) the last row entry is ``on_b``."""
    L01, L02, R, one, fp = geo[0], geo[1], geo[2], geo[3], geo[FIELD:]
    N2 = 2 * end.size
    for c in range(m.size):
        tau = t - prof[c, 0]
        s = prof[c, 1] + prof[c, 2] * tau + 0.5 * prof[c, 3] * tau * tau
        v = prof[c, 2] + prof[c, 3] * tau
        j, dj, ddj = jet(s, seg[c], kind, beta, wav, coef, end, L01, L02)
        JT[c, :N2] = j
        if JT.shape[1] > N2:
            JT[c, N2] = on_b
        rc[c] = R + one * s + JT[c] @ q  # (MC2)
        b_c[c] = one + dj @ q[:N2]
        rdot[c] = JT[c] @ qd + b_c[c] * v  # (MC3)
        a_tr[c] = 2.0 * v * (dj @ qd[:N2]) + v * v * (ddj @ q[:N2]) + b_c[c] * prof[c, 3]  # (MC5)
        f_c[c] = forces.radial(rc[c], t, fp)
        v_c[c] = v


@numba.njit(cache=True)
def evaluate(t, y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, qdd, F, P, rc, rdot):
    """qddot (MC6), drive force F (N, MC8), power P (W, MC9), radius r_c and rdot_c of every climber at (t, y);
    written into qdd (n,) and F, P, rc, rdot (k,). geo = (L01, L02, R, 1 + eps0, *fp)."""
    n, k = b.size, m.size
    q, qd = y[:n].copy(), y[n:2 * n].copy()  # contiguous, whatever layout the solver passes
    X = _ribbon(t, q, r0, J, w, wa, A, b, C, geo[FIELD:])
    JT = np.empty((k, n))
    b_c, a_tr, f_c, v_c = np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    _climbers(t, q, qd, m, seg, prof, kind, beta, wav, coef, end, geo, 0.0, JT, rc, rdot, b_c, a_tr, f_c, v_c)
    Jc = np.ascontiguousarray(JT.T)
    Z = Minv @ Jc
    X += Z @ (m * (f_c - a_tr))
    S = Jc.T @ Z
    for c in range(k):
        S[c, c] += 1.0 / m[c]
    qdd[:] = X - Z @ solve_small(S, Jc.T @ X)  # Woodbury: (M + Jc diag(m) Jc^T)^-1
    for c in range(k):
        F[c] = m[c] * (JT[c] @ qdd + a_tr[c] - f_c[c])
        P[c] = F[c] * b_c[c] * v_c[c]


@numba.njit(cache=True)
def controlled_rhs_inplace(dy, t, y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo,
                           on_b, law, ref_s, ref_dT):
    """y' for y = (q, b, qdot, bdot, W_1..W_k, W_act) of :class:`sepipe.physics.control.controlled_transit.ControlledTransit`
    (AC13-AC15): the augmented ribbon (n = 2N + 1, b last) with the actuator's force on b. ``law`` = (T_0, kappa,
    C, max rate, max stroke, stroke zone); ``ref_s``, ``ref_dT`` (k, n_ref): each climber's reference table."""
    n, k = b.size, m.size
    q, qd = y[:n].copy(), y[n:2 * n].copy()
    X = _ribbon(t, q, r0, J, w, wa, A, b, C, geo[FIELD:])
    JT = np.empty((k, n))
    rc, rdot, b_c, a_tr, f_c, v_c = np.empty(k), np.empty(k), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    _climbers(t, q, qd, m, seg, prof, kind, beta, wav, coef, end, geo, on_b, JT, rc, rdot, b_c, a_tr, f_c, v_c)
    Jc = np.ascontiguousarray(JT.T)
    Z = Minv @ Jc
    X += Z @ (m * (f_c - a_tr))
    zb = Minv[:, n - 1].copy()
    S = Jc.T @ Z
    for c in range(k):
        S[c, c] += 1.0 / m[c]
    X = X - Z @ solve_small(S, Jc.T @ X)
    zb = zb - Z @ solve_small(S, Jc.T @ zb)
    Ta = X[n - 1] / zb[n - 1]
    Tref = law[0]
    for c in range(k):
        tau = t - prof[c, 0]
        s = prof[c, 1] + prof[c, 2] * tau + 0.5 * prof[c, 3] * tau * tau
        Tref += np.interp(s, ref_s[c], ref_dT[c])
    bb, bd = q[n - 1], qd[n - 1]
    u = (Ta - Tref - law[1] * bb) / law[2]
    hi, lo = law[3], -law[3]
    if np.isfinite(law[4]):
        hi = law[3] * min(1.0, (law[4] - bb) / law[5])
        lo = -law[3] * min(1.0, (law[4] + bb) / law[5])
    Fa = -Ta + law[2] * (min(max(u, lo), hi) - bd)
    qdd = X + zb * Fa
    dy[:n] = qd
    dy[n:2 * n] = qdd
    for c in range(k):
        dy[2 * n + c] = m[c] * (JT[c] @ qdd + a_tr[c] - f_c[c]) * b_c[c] * v_c[c]
    dy[2 * n + k] = Fa * bd


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo):
    """y' for y = (q, qdot, W) (m, m/s, J) into ``dy``: (qdot, qddot, P)."""
    n, k = b.size, m.size
    qdd, F, P, rc, rdot = np.empty(n), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    evaluate(t, y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, qdd, F, P, rc, rdot)
    dy[:n] = y[n:2 * n]
    dy[n:2 * n] = qdd
    dy[2 * n:] = P


@numba.njit(cache=True)
def outputs(ts, Y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo):
    """F, P, r_c, rdot_c (k, len(ts)) at the samples ts (s) of the states Y (2n + k, len(ts))."""
    n, k = b.size, m.size
    out = np.empty((4, k, ts.size))
    qdd, F, P, rc, rdot = np.empty(n), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    y = np.empty(Y.shape[0])
    for i in range(ts.size):
        y[:] = Y[:, i]
        evaluate(ts[i], y, r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav,
                 coef, end, geo, qdd, F, P, rc, rdot)
        out[0, :, i], out[1, :, i], out[2, :, i], out[3, :, i] = F, P, rc, rdot
    return out


@cyrk_c.cfunc
def rhs_c(dy_ptr, t, y_ptr, args_ptr):
    """:func:`rhs_inplace` as a C callback of :func:`sepipe.physics.runtime.cyrk_c.solve` (arguments:
    :data:`sepipe.physics.runtime.kernel_args.SPECS` ``["transit"]``)."""
    dy, y, a = cyrk_c.views(dy_ptr, t, y_ptr, args_ptr)
    rhs_inplace(dy, t, y, *unpack.transit(a))


@cyrk_c.cfunc
def controlled_rhs_c(dy_ptr, t, y_ptr, args_ptr):
    """:func:`controlled_rhs_inplace` as a C callback (arguments: ``SPECS["controlled_transit"]``)."""
    dy, y, a = cyrk_c.views(dy_ptr, t, y_ptr, args_ptr)
    controlled_rhs_inplace(dy, t, y, *unpack.controlled_transit(a))
