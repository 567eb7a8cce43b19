"""The right-hand side of the printed equation (3.57) for ``solve_ivp``, compiled (numba):
y' = (qdot, M^-1 B - M^-1 K q - M^-1 F(q)) with F of :meth:`sepipe.forensics.transcription.PrintedSystem.F`.

The same operations in the same order as the Python right-hand side of
:func:`sepipe.forensics.dynamics.simulate_printed` (the same BLAS calls for the products, numpy's pairwise sum),
so the same values bit for bit and the same solver steps (tests/test_forensics_kernel.py); about 2 us per call
instead of 70 us. Real states only (the complex-step Jacobian keeps the Python F).
"""
from __future__ import annotations

import numba
import numpy as np

from ..physics.planar.integrals import pairwise_sum


@numba.njit(cache=True)
def _gravity(q, N, e1, su, pe, P1, P2, c1, x1, c2, x2, sc):
    """F(q) (3.77)-(3.81); sc = (lam, Mc, Me, xs, xc, xe, upper_gravity, 2.0). A scalar squared is pow(x, 2.0) from
    libm as numpy's float64 ``**`` makes it (not always x * x), the exponent read at run time so that LLVM keeps
    the call; an array squared is x * x as numpy's ``**`` 2 makes it."""
    lam, Mc, Me, xs, xc, xe, upper, two = sc[0], sc[1], sc[2], sc[3], sc[4], sc[5], sc[6], sc[7]
    a, b = q[:N], q[N:]
    sa = e1 @ a
    sb = su @ b
    f = np.zeros(2 * N)
    den1 = x1 + P1 @ a
    f[:N] += P1.T @ (c1 / den1 ** 2)
    f[:N] += lam * e1 / (xs + sa) ** two
    den_c = xc + sa + sb
    f[:N] += lam * Mc * e1 / den_c ** two
    f[N:] += lam * Mc * su / den_c ** two
    if upper != 0.0:
        den2 = x2 + sa + P2 @ b
        w2 = c2 / den2 ** 2
        f[:N] += e1 * pairwise_sum(w2)
        f[N:] += P2.T @ w2
    if Me != 0.0:
        f[:N] += lam * Me * pe / (xe + pe @ a) ** two
    return f


@numba.njit(cache=True)
def rhs(y, N, MB, MK, Minv, e1, su, pe, P1, P2, c1, x1, c2, x2, sc):
    n = 2 * N
    q = np.ascontiguousarray(y[:n])
    out = np.empty(2 * n)
    out[:n] = y[n:]
    out[n:] = MB - MK @ q - Minv @ _gravity(q, N, e1, su, pe, P1, P2, c1, x1, c2, x2, sc)
    return out


def compiled_rhs(sysm, MB, MK, Minv):
    """f(tau, y) of the compiled right-hand side for the system ``sysm``, or None where its arrays are not laid
    out as numpy's products need for the same bits (C-contiguous)."""
    g = sysm._grav
    arrays = [MB, MK, Minv] + [g[k] for k in ("e1", "su", "pe", "P1", "P2", "c1", "x1", "c2", "x2")]
    if not all(isinstance(x, np.ndarray) and x.dtype == np.float64 and x.flags.c_contiguous for x in arrays):
        return None
    sc = np.array([g["lam"], g["Mc"], g["Me"], g["xs"], g["xc"], g["xe"], float(bool(g["upper_gravity"])), 2.0],
                  dtype=float)
    N = int(sysm.n_modes)
    args = (N, *arrays, sc)
    return lambda tau, y: rhs(y, *args)
