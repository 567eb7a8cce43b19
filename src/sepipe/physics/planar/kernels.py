"""Compiled right-hand side of the planar ribbon with climbers, eqs. (P3) and (P10)-(P13), for assumed-modes
ribbons (numba; :func:`rhs_c` is the C callback of CyRK's DOP853, :mod:`sepipe.physics.runtime.cyrk_c`).

The same equations as :meth:`sepipe.physics.planar.model.PlanarModel.acceleration` (no climbers) and
:meth:`sepipe.physics.planar.transit.PlanarTransitSystem.evaluate`, written without Python objects. The rows
of the climbers come from :func:`sepipe.physics.transit.kernels.jet` (the packed family of
:func:`~sepipe.physics.transit.kernels.pack_rows`); within one integration interval every climber moves with
constant acceleration, passed as ``prof[c] = (t_a, s_a, v_a, acc)``. ``geo`` packs the scalars
``(L01, L02, R, 1 + eps0, n_fields)`` followed by the body-force field ``fp`` of :mod:`sepipe.physics.forces`
(``geo[FIELD:]``). State ``y = (q, qdot, W_1..W_k)``, q = [qx; qy(; qz)]. SI.
"""
from __future__ import annotations

import numba
import numpy as np

from ..runtime import cyrk_c
from .. import forces
from ..runtime import unpack
from ..transit.kernels import jet

NF, FIELD = 4, 5  # geo[NF] = n_fields, geo[FIELD:] = fp


@numba.njit(cache=True)
def _forces(t, q, r0, J, w, wa, D, cel, geo, nb, nf, Q):
    """Q (nf, nb) = J^T [w g(r) + wa P(r)] - D^T [N (a, b, c) / lambda] of the ribbon (P3) at q; P the surface
    force per unit area of :func:`sepipe.physics.forces.pressure3` (added only when it is on)."""
    one, fp = geo[3], geo[FIELD:]
    P = r0.size
    pos = np.zeros((3, P))
    for k in range(nf):
        pos[k] = J @ q[k * nb:(k + 1) * nb]
    pos[0] += r0
    f = np.empty((3, P))
    srp = fp[forces.SRP] != 0.0
    for i in range(P):
        ax, ay, az = forces.accel3(pos[0, i], pos[1, i], pos[2, i], t, fp)
        f[0, i], f[1, i], f[2, i] = w[i] * ax, w[i] * ay, w[i] * az
        if srp:
            px, py, pz = forces.pressure3(pos[0, i], pos[1, i], pos[2, i], t, fp)
            f[0, i] += wa[i] * px
            f[1, i] += wa[i] * py
            f[2, i] += wa[i] * pz
    E = cel.size
    s = np.zeros((3, E))
    for k in range(nf):
        s[k] = D @ q[k * nb:(k + 1) * nb]
    s[0] += one
    for e in range(E):
        lam = np.sqrt(s[0, e] ** 2 + s[1, e] ** 2 + s[2, e] ** 2)
        t = cel[e] * (lam - 1.0) / lam
        s[0, e] *= t
        s[1, e] *= t
        s[2, e] *= t
    for k in range(nf):
        Q[k] = J.T @ f[k] - D.T @ s[k]


@numba.njit(cache=True)
def evaluate(t, y, r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, qdd, G, P, rad, F):
    """qddot (P12), the drives' generalized force G_c (N), power P_c (W), radius |r_c| (m) and force along
    the ribbon F_c = G_c / |r_S| (N) at (t, y); written into qdd (n,) and G, P, rad, F (k,)."""
    L01, L02, R, one, fp = geo[0], geo[1], geo[2], geo[3], geo[FIELD:]
    Om, nf = fp[forces.OMEGA], int(geo[NF])
    nb = Minv.shape[0]
    n, k = nf * nb, m.size
    q, qd = y[:n].copy(), y[n:2 * n].copy()
    Q = np.empty((nf, nb))
    _forces(t, q, r0, J, w, wa, D, cel, geo, nb, nf, Q)
    JT = np.empty((k, nb))
    rc, rS, rdot, ac, gc = np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k))
    vc = np.empty(k)
    for c in range(k):
        tau = t - prof[c, 0]
        s = prof[c, 1] + prof[c, 2] * tau + 0.5 * prof[c, 3] * tau * tau
        v = prof[c, 2] + prof[c, 3] * tau
        j, dj, ddj = jet(s, seg[c], kind, beta, wav, coef, end, L01, L02)
        JT[c] = j
        for d in range(nf):
            qk, vk = q[d * nb:(d + 1) * nb], qd[d * nb:(d + 1) * nb]
            rc[d, c] = j @ qk
            rS[d, c] = dj @ qk
            rdot[d, c] = j @ vk
            ac[d, c] = 2.0 * v * (dj @ vk) + v * v * (ddj @ qk)
        rc[0, c] += R + one * s
        rS[0, c] += one
        for d in range(3):
            rdot[d, c] += v * rS[d, c]
            ac[d, c] += prof[c, 3] * rS[d, c]
        gc[0, c], gc[1, c], gc[2, c] = forces.accel3(rc[0, c], rc[1, c], rc[2, c], t, fp)
        rad[c] = np.sqrt(rc[0, c] ** 2 + rc[1, c] ** 2 + rc[2, c] ** 2)
        vc[c] = v
        # m j [g - a_c - 2 Omega e_z x (s' r_S)]  (P12)
        fx = m[c] * (gc[0, c] - ac[0, c] + 2.0 * Om * v * rS[1, c])
        fy = m[c] * (gc[1, c] - ac[1, c] - 2.0 * Om * v * rS[0, c])
        fz = m[c] * (gc[2, c] - ac[2, c])
        Q[0] += j * fx
        Q[1] += j * fy
        if nf == 3:
            Q[2] += j * fz
    X = Q @ Minv.T  # (nf, nb): rows M^-1 Q_k (Minv symmetric)
    Jc = np.ascontiguousarray(JT.T)
    if k > 0:
        Z = Minv @ Jc
        S = Jc.T @ Z
        for c in range(k):
            S[c, c] += 1.0 / m[c]
        X = X - (Z @ np.linalg.solve(S, Jc.T @ X.T)).T  # Woodbury: (M + Jc diag(m) Jc^T)^-1
    for d in range(nf):
        qdd[d * nb:(d + 1) * nb] = X[d]
    qdd[:nb] += 2.0 * Om * qd[nb:2 * nb]
    qdd[nb:2 * nb] -= 2.0 * Om * qd[:nb]
    for c in range(k):
        acc = np.zeros(3)
        for d in range(nf):
            acc[d] = JT[c] @ qdd[d * nb:(d + 1) * nb]
        acc[0] += ac[0, c] - 2.0 * Om * rdot[1, c] - gc[0, c]
        acc[1] += ac[1, c] + 2.0 * Om * rdot[0, c] - gc[1, c]
        acc[2] += ac[2, c] - gc[2, c]
        G[c] = m[c] * (rS[0, c] * acc[0] + rS[1, c] * acc[1] + rS[2, c] * acc[2])
        P[c] = G[c] * vc[c]
        F[c] = G[c] / np.sqrt(rS[0, c] ** 2 + rS[1, c] ** 2 + rS[2, c] ** 2)


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo):
    """y' for y = (q, qdot, W) into ``dy``: (qdot, qddot, P)."""
    n, k = int(geo[NF]) * Minv.shape[0], m.size
    qdd, G, P, rad, F = np.empty(n), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    evaluate(t, y, r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, qdd, G, P, rad, F)
    dy[:n] = y[n:2 * n]
    dy[n:2 * n] = qdd
    dy[2 * n:] = P


@numba.njit(cache=True)
def outputs(ts, Y, r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo):
    """F (force along the ribbon), P, |r_c| (3, k, len(ts)) at the samples ts (s) of the states Y."""
    n, k = int(geo[NF]) * Minv.shape[0], m.size
    out = np.empty((3, k, ts.size))
    qdd, G, P, rad, F = np.empty(n), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
    y = np.empty(Y.shape[0])
    for i in range(ts.size):
        y[:] = Y[:, i]
        evaluate(ts[i], y, r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo,
                 qdd, G, P, rad, F)
        out[0, :, i], out[1, :, i], out[2, :, i] = F, P, rad
    return out


@cyrk_c.cfunc
def rhs_c(dy_ptr, t, y_ptr, args_ptr):
    """:func:`rhs_inplace` as a C callback of :func:`sepipe.physics.runtime.cyrk_c.solve` (arguments:
    :data:`sepipe.physics.runtime.kernel_args.SPECS` ``["planar"]``)."""
    dy, y, a = cyrk_c.views(dy_ptr, t, y_ptr, args_ptr)
    rhs_inplace(dy, t, y, *unpack.planar(a))
