"""Compiled per-sample integrals of a planar run, eqs. (P4), (P5), (P13), (P14): kinetic energy, Jacobi integral,
angular momentum of ribbon and climbers, the climbers' own and the anchor's force, for all samples at once
(numba; the wrapper is :func:`sepipe.physics.planar.solve.diagnostics`, pipeline/planar_run.py its user).

The same arithmetic as the Python methods of :class:`~sepipe.physics.planar.model.PlanarModel` and
:class:`~sepipe.physics.planar.transit.PlanarTransitSystem` (the reference, tests/test_planar_compiled_diagnostics.py),
in the same order: sums in numpy's pairwise order (:func:`pairwise_sum`), the climbers' rows multiplied as numpy does
(:func:`_rows_dot`), so that the run files keep their values to the last bit or nearly. Arguments as
:func:`sepipe.physics.planar.kernels.evaluate`'s; SI units.
"""
from __future__ import annotations

import numba
import numpy as np

from .. import forces
from .kernels import FIELD, NF
from ..transit.kernels import jet


@numba.njit(cache=True)
def _pairwise(a, n):
    """sum of a[:n] in numpy's pairwise order (its ``pairwise_sum`` on a contiguous array)."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[i]
        return res
    if n <= 128:
        r = a[:8].copy()
        i = 8
        while i < n - n % 8:
            for j in range(8):
                r[j] += a[i + j]
            i += 8
        res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
        while i < n:
            res += a[i]
            i += 1
        return res
    n2 = n // 2
    n2 -= n2 % 8
    return _pairwise(a, n2) + _pairwise(a[n2:], n - n2)


@numba.njit(cache=True)
def pairwise_sum(a):
    """np.sum(a) of a 1-d contiguous array (size < 8192, one buffer) in numpy's order, bit for bit."""
    return _pairwise(a, a.size)


@numba.njit(cache=True)
def _rows_dot(JT, Jc, x):
    """Jc^T x (k,) for the climbers' rows Jc (nb, k) (JT = Jc^T, C order) as numpy computes it: one dot product
    for one climber, else the matrix-vector product of the transposed (F-order) rows."""
    if JT.shape[0] == 1:
        return np.array([JT[0] @ x])
    return Jc.T @ x


@numba.njit(cache=True)
def diagnostics(Y, S, V, A, seg, r0, J, w, D, cel, Minv, M, inert, m, s_ref, kind, beta, wav, coef, end, geo, eps0,
                QDD):
    """Per sample i of the states Y (n..., T), the climbers at S, V, A (k, T: position, speed, acceleration,
    on pieces seg): the relative kinetic energy, the Jacobi integral of ribbon and climbers (P4, P13), the
    angular momentum of ribbon and climbers (P5), the climbers' own (k, T) and the anchor's force (3, T, P14):
    :class:`~sepipe.physics.planar.transit.PlanarTransitSystem` / :class:`~sepipe.physics.planar.model.PlanarModel`'s
    ``kinetic``, ``energy``, ``angular_momentum``, ``climber_angular_momentum``, ``anchor_force`` (k = 0: the
    free ribbon), with numpy's order of sums and products: the same values bit for bit. ``QDD`` (n, T): the
    accelerations, if given (the free ribbon's from PlanarModel.acceleration's Cholesky solve), else (n, 0)."""
    L01, L02, R, one, fp = geo[0], geo[1], geo[2], geo[3], geo[FIELD:]
    Om, t = fp[forces.OMEGA], 0.0  # the integrals are those of a time-independent field
    nf, nb, T, k = int(geo[NF]), Minv.shape[0], Y.shape[1], m.size
    n, P, E = nf * nb, r0.size, cel.size
    kin, energy, H, Hc, F = np.empty(T), np.empty(T), np.empty(T), np.empty((k, T)), np.empty((3, T))
    pos, vel, st, g = np.zeros((3, P)), np.zeros((3, P)), np.zeros((3, E)), np.zeros((3, P))
    Q = np.empty((nb, nf))
    tv, t1, t2, te, ta = np.empty(P), np.empty(P), np.empty(P), np.empty(E), np.empty((3, P))
    JT, dJT, ddJT = np.empty((k, nb)), np.empty((k, nb)), np.empty((k, nb))
    for i in range(T):
        q, qd = np.ascontiguousarray(Y[:n, i]), np.ascontiguousarray(Y[n:2 * n, i])
        for d in range(nf):
            pos[d] = J @ q[d * nb:(d + 1) * nb]
            vel[d] = J @ qd[d * nb:(d + 1) * nb]
            st[d] = D @ q[d * nb:(d + 1) * nb]
        pos[0] += r0
        st[0] += one
        T_rel = 0.0
        for d in range(nf):
            T_rel += 0.5 * qd[d * nb:(d + 1) * nb] @ (M @ qd[d * nb:(d + 1) * nb])
        # potential (P2, P4) from differences; the sums in numpy's order
        ni = 0
        for p in range(P):
            dX = pos[0, p] - r0[p]
            tv[p] = w[p] * forces.potential3_change(r0[p], dX, pos[1, p], pos[2, p], t, fp)
            g[0, p], g[1, p], g[2, p] = forces.accel3(pos[0, p], pos[1, p], pos[2, p], t, fp)
            if inert[p]:
                t1[ni] = w[p] * (pos[0, p] * vel[1, p] - pos[1, p] * vel[0, p])
                t2[ni] = w[p] * (pos[0, p] ** 2 + pos[1, p] ** 2)
                ni += 1
        vg, h1, h2 = pairwise_sum(tv), pairwise_sum(t1[:ni]), pairwise_sum(t2[:ni])
        for d in range(nf):
            Q[:, d] = J.T @ (w * g[d])
        for e in range(E):
            a, b, c = st[0, e], st[1, e], st[2, e]
            lam = np.sqrt(a * a + b * b + c * c)
            da = a - one
            dlam = (2.0 * one * da + da ** 2 + b ** 2 + c ** 2) / (lam + one)
            te[e] = cel[e] * dlam * (dlam + 2.0 * eps0)
            tn = cel[e] * (lam - 1.0) / lam
            st[0, e], st[1, e], st[2, e] = tn * a, tn * b, tn * c
        for d in range(nf):
            Q[:, d] -= D.T @ st[d]
        kin[i] = T_rel
        energy[i] = T_rel + (vg + 0.5 * pairwise_sum(te))
        H[i] = h1 + Om * h2
        # climbers: kinematics (P10-P11), their forces on the ribbon (P12), energy and momentum (P13, P14)
        rc, rS, rdot, ac, gc = np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k)), np.zeros((3, k))
        ec, fc = np.empty(k), np.empty((k, nf))
        for c in range(k):
            JT[c], dJT[c], ddJT[c] = jet(S[c, i], seg[c, i], kind, beta, wav, coef, end, L01, L02)
        # the rows' products as numpy's (nb, k)^T @ (nb,) (the same BLAS call, so the same bits)
        Jc, dJc, ddJc = np.ascontiguousarray(JT.T), np.ascontiguousarray(dJT.T), np.ascontiguousarray(ddJT.T)
        vv = np.ascontiguousarray(V[:, i])
        for d in range(nf):
            qk, vk = q[d * nb:(d + 1) * nb], qd[d * nb:(d + 1) * nb]
            if k > 0:
                rc[d], rS[d], rdot[d] = _rows_dot(JT, Jc, qk), _rows_dot(dJT, dJc, qk), _rows_dot(JT, Jc, vk)
                ac[d] = 2.0 * vv * _rows_dot(dJT, dJc, vk) + vv ** 2 * _rows_dot(ddJT, ddJc, qk)
        for c in range(k):
            s, v = S[c, i], V[c, i]
            rc[0, c] += R + one * s
            rS[0, c] += one
            for d in range(3):
                rdot[d, c] += v * rS[d, c]
                ac[d, c] += A[c, i] * rS[d, c]
            gc[0, c], gc[1, c], gc[2, c] = forces.accel3(rc[0, c], rc[1, c], rc[2, c], t, fp)
            fc[c, 0] = m[c] * (gc[0, c] - ac[0, c] - 2.0 * Om * -(v * rS[1, c]))
            fc[c, 1] = m[c] * (gc[1, c] - ac[1, c] - 2.0 * Om * (v * rS[0, c]))
            if nf == 3:
                fc[c, 2] = m[c] * (gc[2, c] - ac[2, c] - 2.0 * Om * 0.0)
            dU = forces.potential3_change(s_ref[c], rc[0, c] - s_ref[c], rc[1, c], rc[2, c], t, fp)
            ec[c] = m[c] * (0.5 * (rdot[0, c] ** 2 + rdot[1, c] ** 2 + rdot[2, c] ** 2) + dU)
            Hc[c, i] = m[c] * (rc[0, c] * rdot[1, c] - rc[1, c] * rdot[0, c] + Om * (rc[0, c] ** 2 + rc[1, c] ** 2))
        if k > 0:
            energy[i] += pairwise_sum(ec)
            H[i] += pairwise_sum(np.ascontiguousarray(Hc[:, i]))
        if k > 0:
            Q += Jc @ fc
        X = Minv @ Q  # (nb, nf)
        if k > 0:  # Woodbury: (M + Jc diag(m) Jc^T)^-1
            Z = Minv @ Jc
            Sm = Jc.T @ Z
            for c in range(k):
                Sm[c, c] += 1.0 / m[c]
            X = X - Z @ np.linalg.solve(Sm, Jc.T @ X)
        qdd = np.empty(n)
        for d in range(nf):
            qdd[d * nb:(d + 1) * nb] = X[:, d]
        qdd[:nb] += 2.0 * Om * qd[nb:2 * nb]
        qdd[nb:2 * nb] += -2.0 * Om * qd[:nb]
        if QDD.shape[1] == T:
            qdd[:] = QDD[:, i]
        # the anchor's force (P14): every point feels gravity, the inertial ones inertia and Coriolis
        acc = np.zeros((3, P))
        for d in range(nf):
            acc[d] = J @ qdd[d * nb:(d + 1) * nb]
        for p in range(P):
            ta[0, p], ta[1, p], ta[2, p] = -w[p] * g[0, p], -w[p] * g[1, p], -w[p] * g[2, p]
            if inert[p]:
                ta[0, p] += w[p] * (acc[0, p] + 2.0 * Om * -vel[1, p])
                ta[1, p] += w[p] * (acc[1, p] + 2.0 * Om * vel[0, p])
                ta[2, p] += w[p] * (acc[2, p] + 0.0)
        tc = np.zeros((3, k))
        if k > 0:
            for d in range(nf):
                tc[d] = _rows_dot(JT, Jc, qdd[d * nb:(d + 1) * nb])
        for c in range(k):
            tc[0, c] = m[c] * (tc[0, c] + ((ac[0, c] + 2.0 * Om * -rdot[1, c]) - gc[0, c]))
            tc[1, c] = m[c] * (tc[1, c] + ((ac[1, c] + 2.0 * Om * rdot[0, c]) - gc[1, c]))
            tc[2, c] = m[c] * (tc[2, c] + ((ac[2, c] + 0.0) - gc[2, c]))
        for d in range(3):
            F[d, i] = pairwise_sum(ta[d]) + pairwise_sum(tc[d]) if k > 0 else pairwise_sum(ta[d])
    return kin, energy, H, Hc, F
