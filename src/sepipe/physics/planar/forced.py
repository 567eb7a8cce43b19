"""The ribbon's steady response to the tides, line by line, in the frequency domain (issue 22, item 3).

The linear planar ribbon about its radial equilibrium (docs/derivation.md, section 11, P6-P7) forced by the
tides' generalized force F(t) = J^T (w a(r0, t)) (the tide at the reference positions, per component):

    in the plane:  M x'' - 2 Omega M y' + K_xx x = F_x,   M y'' + 2 Omega M x' + K_yy y = F_y,
    out of it:     M z'' + K_zz z = F_z.

F is split into the tidal lines (:mod:`sepipe.physics.tidal_lines`) by a least-squares fit over a long span
(F(t) ~ sum_l Re(F_l exp(i w_l t)) plus the long-period terms and a constant), and each line's steady response
is one complex linear solve, (K - w^2 M + i w G) Q_l = F_l. Undamped, as the thesis' model: at a line on a
natural frequency the response has no bound. :func:`line_response` gives the complex amplitudes at the station
and the counterweight for every line. SI units: m, s, N.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from .. import forces, tidal_lines
from ..discretization.model import Model
from .modes import _dense, stiffness_blocks

# long-period lines, fitted as nuisance terms of the forcing (Mf, Mm, Ssa, Sa): multiples of n_moon, n_sun, n_p
LONG = {"Mf": (0, 2, 0, 0), "Mm": (0, 1, 0, -1), "Ssa": (0, 0, 2, 0), "Sa": (0, 0, 1, 0)}


def tidal_force(model: Model, fp: np.ndarray, t_s) -> np.ndarray:
    """Generalized tidal force (3, n, T) (N) at the times ``t_s``: J^T (w a_tide) at the reference positions
    (r0, 0, 0), the tide being the field ``fp`` minus its static part."""
    pos = np.vstack([model.r0, np.zeros_like(model.r0), np.zeros_like(model.r0)])
    bare = forces.static(fp)
    out = np.empty((3, model.n, len(t_s)))
    JT = model.J.T
    for k, t in enumerate(t_s):
        a = forces.accel3_v(pos, float(t), fp) - forces.accel3_v(pos, float(t), bare)
        out[:, :, k] = np.asarray([JT @ (model.w * a[c]) for c in range(3)])
    return out


def split(F: np.ndarray, t_s, Omega: float) -> tuple[list[str], np.ndarray, np.ndarray]:
    """Least-squares split of F (3, n, T) into the lines of :data:`sepipe.physics.tidal_lines.LINES`: (names,
    angular frequencies, complex amplitudes (L, 3, n) with F ~ Re(F_l exp(i w_l t))). The span must separate
    every line (a year does; half a year separates K1 from P1)."""
    t = np.asarray(t_s, dtype=float)
    keep, blended = tidal_lines.resolved(Omega, float(t[-1] - t[0]))
    if blended:
        raise ValueError(f"tidal split: a span of {(t[-1] - t[0]) / 86400:g} days blends {sorted(blended)}")
    w = tidal_lines.frequencies(Omega)
    n_l = [a * Omega + b * tidal_lines.N_MOON + c * tidal_lines.N_SUN + d * tidal_lines.N_PERIGEE
           for a, b, c, d in LONG.values()]
    omegas = [w[k] for k in keep]
    cols = [np.ones_like(t)]
    for o in omegas + n_l:
        cols += [np.cos(o * t), np.sin(o * t)]
    X = np.column_stack(cols)
    Y = F.reshape(-1, t.size).T
    coef, *_ = np.linalg.lstsq(X, Y, rcond=None)
    L = len(omegas)
    c, s = coef[1:1 + 2 * L:2], coef[2:2 + 2 * L:2]
    return keep, np.array(omegas), (c - 1j * s).reshape(L, *F.shape[:2])


def line_response(model: Model, qx, omegas, F_lines) -> np.ndarray:
    """Steady complex amplitudes Q (L, 3, n) of x, y, z at each line (dense models)."""
    K = stiffness_blocks(model, qx)
    M = np.asarray(model.M)
    Om = model.params.Omega
    n = model.n
    Kxx, Kyy, Kzz = (_dense(K[k]) for k in ("xx", "yy", "zz"))
    out = np.empty((len(omegas), 3, n), dtype=complex)
    for i, (w, F) in enumerate(zip(omegas, F_lines)):
        A = np.block([[Kxx - w * w * M, -1j * w * 2 * Om * M], [1j * w * 2 * Om * M, Kyy - w * w * M]])
        xy = sla.solve(A, np.concatenate([F[0], F[1]]))
        out[i, 0], out[i, 1] = xy[:n], xy[n:]
        out[i, 2] = sla.solve(Kzz - w * w * M, F[2])
    return out
