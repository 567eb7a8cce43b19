"""Compiled right-hand side for the fast integration path (numba, cached on disk), used by CyRK.

Same equations as :func:`sepipe.physics.longitudinal.integrate.make_rhs`: qddot = (M^-1 J^T) (w f(r) + wa P(r)) - M^-1 g
- (M^-1 K) q with the body force f of :func:`sepipe.physics.forces.radial` (field ``fp``) and the surface force P of
:func:`sepipe.physics.forces.pressure_radial` on the area weights wa (added only when it is on), r = r0 + J q (SI units). The kernel takes no function arguments, so numba
caches it between processes (first compile a few seconds, later loads about 0.4 s). :func:`rhs_c` is the same
kernel as a C callback (:mod:`sepipe.physics.runtime.cyrk_c`), which the integration uses. :func:`csr_matvec` is the
sparse (FEM) right-hand side's matrix-vector product.
"""
from __future__ import annotations

import numba
import numpy as np

from ..runtime import cyrk_c, unpack
from .. import forces


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, wa, A, b, C, fp):
    """Write y' into ``dy`` for the state y = [q, qdot] (m, m/s)."""
    n = b.size
    q = y[:n]
    r = r0 + J @ q
    f = np.empty(r.size)
    srp = fp[forces.SRP] != 0.0
    for p in range(r.size):
        f[p] = w[p] * forces.radial(r[p], t, fp)
        if srp:
            f[p] += wa[p] * forces.pressure_radial(r[p], t, fp)
    dy[:n] = y[n:]
    dy[n:] = A @ f - b - C @ q


@cyrk_c.cfunc
def rhs_c(dy_ptr, t, y_ptr, args_ptr):
    """:func:`rhs_inplace` as a C callback of :func:`sepipe.physics.runtime.cyrk_c.solve`; its arguments packed and
    read as :data:`sepipe.physics.runtime.kernel_args.SPECS` ``["longitudinal"]`` describes them."""
    dy, y, a = cyrk_c.views(dy_ptr, t, y_ptr, args_ptr)
    rhs_inplace(dy, t, y, *unpack.longitudinal(a))


@numba.njit(cache=True)
def csr_matvec(indptr, indices, data, x):
    """A @ x for a CSR matrix A (indptr, indices, data) and a vector x: scipy's ``csr_matvec`` loop (row by row, in
    storage order, from 0.0), so the same sums bit for bit, without scipy.sparse's Python dispatch per product."""
    n_row = indptr.size - 1
    y = np.zeros(n_row)
    for i in range(n_row):
        s = 0.0
        for jj in range(indptr[i], indptr[i + 1]):
            s += data[jj] * x[indices[jj]]
        y[i] = s
    return y


@numba.njit(cache=True)
def fem_force(t, q, r0, w, wa, fp, g, Jp, Ji, Jd, Tp, Ti, Td, Kp, Ki, Kd):
    """Q(q) = J^T (w f(r) + wa P(r)) - g - K q, r = r0 + J q, f of :func:`sepipe.physics.forces.radial`, of a sparse (FEM) model with J, J^T, K in CSR
    (indptr, indices, data): the three :func:`csr_matvec` products and numpy's elementwise steps in one call, the
    same values bit for bit as integrate.make_rhs's Python composition of them."""
    r = csr_matvec(Jp, Ji, Jd, q)
    srp = fp[forces.SRP] != 0.0
    for p in range(r.size):
        rp = r0[p] + r[p]
        r[p] = w[p] * forces.radial(rp, t, fp)
        if srp:
            r[p] += wa[p] * forces.pressure_radial(rp, t, fp)
    Q = csr_matvec(Tp, Ti, Td, r)
    Kq = csr_matvec(Kp, Ki, Kd, q)
    for i in range(Q.size):
        Q[i] = (Q[i] - g[i]) - Kq[i]
    return Q
