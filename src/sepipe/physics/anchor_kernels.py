"""Compiled right-hand side of the paid-out anchor (AC2-AC6) for CyRK's DOP853 (numba, cached).

The same equations as :meth:`sepipe.physics.anchor.AnchorSystem.rhs` with M_b^-1 precomputed: state
y = (q, b, qdot, bdot, W) (m, m/s, J); ``law`` = (F_0, kappa, c) of eq. (AC4). SI units.
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, K, g_el, Minv, om2, mu, law):
    """y' into ``dy``: (qdot, bdot, accelerations, F bdot)."""
    n = g_el.size
    n1 = n + 1
    q = y[:n].copy()
    b, bdot = y[n], y[n1 + n]
    r = r0 + b + J @ q
    wf = w * (om2 * r - mu / (r * r))
    Q = np.empty(n1)
    Q[:n] = J.T @ wf - g_el - K @ q
    F = law[0] - law[1] * b - law[2] * bdot
    Q[n] = wf.sum() + F
    dy[:n1] = y[n1:2 * n1]
    dy[n1:2 * n1] = Minv @ Q
    dy[2 * n1] = F * bdot
