"""Compiled right-hand side for the fast integration path (numba, cached on disk), used by CyRK.

Same equations as :func:`sepipe.physics.integrate.make_rhs`: qddot = (M^-1 J^T) f(r) - M^-1 g - (M^-1 K) q with
f = w (Omega^2 r - mu / r^2), r = r0 + J q (SI units). The kernel takes no function arguments, so numba
caches it between processes (first compile a few seconds, later loads about 0.4 s).
"""
from __future__ import annotations

import numba


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, A, b, C, om2, mu):
    """Write y' into ``dy`` for the state y = [q, qdot] (m, m/s)."""
    n = b.size
    q = y[:n]
    r = r0 + J @ q
    f = w * (om2 * r - mu / (r * r))
    dy[:n] = y[n:]
    dy[n:] = A @ f - b - C @ q
