"""Compiled right-hand side for the fast integration path (numba), used with CyRK's DOP853.

Same equations as :func:`sepipe.integrate.make_rhs`: qddot = (M^-1 J^T) f(r) - M^-1 g - (M^-1 K) q with
f = w (Omega^2 r - mu / r^2), r = r0 + J q (SI units).
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def rhs(t, y, r0, J, w, A, b, C, om2, mu):
    """y' for the state y = [q, qdot] (m, m/s)."""
    n = b.size
    q = y[:n]
    r = r0 + J @ q
    f = w * (om2 * r - mu / (r * r))
    dy = np.empty(2 * n)
    dy[:n] = y[n:]
    dy[n:] = A @ f - b - C @ q
    return dy


@numba.njit(cache=True)
def accelerations(Q, r0, J, w, A, b, C, om2, mu):
    """qddot at every column of Q (n, k): for the Hermite interpolation of the velocities."""
    out = np.empty_like(Q)
    for k in range(Q.shape[1]):
        q = np.ascontiguousarray(Q[:, k])
        r = r0 + J @ q
        out[:, k] = A @ (w * (om2 * r - mu / (r * r))) - b - C @ q
    return out
