"""Compiled right-hand side of the controlled ribbon (AC2-AC11) for CyRK's DOP853 (numba, cached).

The same equations as :meth:`sepipe.physics.control.actuator.ActuatorSystem.rhs` with M_b^-1 precomputed: state
y = (q, b, qdot, bdot, z_1..z_k, W) (m, m/s, N, J); ``shift`` the points b moves (AC1); ``law`` =
(F_0, kappa, C, max rate, max stroke, stroke zone, k / tau) of eqs. (AC4-AC11); ``fp`` the body-force field of
:mod:`sepipe.physics.forces`. SI units. :func:`rhs_c` is the
kernel as a C callback (:mod:`sepipe.physics.runtime.cyrk_c`).
"""
from __future__ import annotations

import numba
import numpy as np

from ..runtime import cyrk_c, unpack
from .. import forces


@numba.njit(cache=True)
def rhs_inplace(dy, t, y, r0, J, w, wa, shift, K, g_el, Minv, alpha, fp, law, lags):
    """y' into ``dy``: (qdot, bdot, accelerations, sensor rates, F bdot)."""
    n = g_el.size
    n1 = n + 1
    q = y[:n].copy()
    b, bdot = y[n], y[n1 + n]
    wf = J @ q  # r = r0 + shift b + J q, then wf = w f(r) (+ wa P(r)): numpy's steps in one loop
    srp = fp[forces.SRP] != 0.0
    for p in range(wf.size):
        rp = (r0[p] + shift[p] * b) + wf[p]
        wf[p] = w[p] * forces.radial(rp, t, fp)
        if srp:
            wf[p] += wa[p] * forces.pressure_radial(rp, t, fp)
    Q = np.empty(n1)
    Q[:n] = J.T @ wf
    Kq = K @ q
    for i in range(n):
        Q[i] = (Q[i] - g_el[i]) - Kq[i]
    Q[n] = (shift * wf).sum()
    Ta = Q[n] - alpha @ Q[:n]
    Tm = y[2 * n1 + lags - 1] if lags > 0 else Ta
    F0, kappa, c, vmax, smax, zone = law[0], law[1], law[2], law[3], law[4], law[5]
    u = (Tm + F0 - kappa * b) / c
    hi, lo = vmax, -vmax
    if np.isfinite(smax):
        hi = vmax * min(1.0, (smax - b) / zone)
        lo = -vmax * min(1.0, (smax + b) / zone)
    v = min(max(u, lo), hi)
    F = F0 - kappa * b - c * bdot + (Tm - Ta) + c * (v - u)
    Q[n] += F
    dy[:n1] = y[n1:2 * n1]
    dy[n1:2 * n1] = Minv @ Q
    for i in range(lags):
        prev = Ta if i == 0 else y[2 * n1 + i - 1]
        dy[2 * n1 + i] = law[6] * (prev - y[2 * n1 + i])
    dy[2 * n1 + lags] = F * bdot


@cyrk_c.cfunc
def rhs_c(dy_ptr, t, y_ptr, args_ptr):
    """:func:`rhs_inplace` as a C callback of :func:`sepipe.physics.runtime.cyrk_c.solve`; arguments packed by
    :func:`sepipe.physics.runtime.kernel_args.pack` as its ``SPECS["actuator"]`` describes them."""
    dy, y, a = cyrk_c.views(dy_ptr, t, y_ptr, args_ptr)
    rhs_inplace(dy, t, y, *unpack.actuator(a))
