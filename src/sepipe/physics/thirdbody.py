"""The Moon's and the Sun's tides on the ribbon: third-body gravity in the frame rotating with the Earth.

A body of gravitational parameter GM at geocentric position R pulls a ribbon element at r with
GM (R - r) / |R - r|^3 and the Earth's centre with GM R / |R|^3; the frame is the Earth's, so the element
feels the difference, the tidal acceleration (Vallado, *Fundamentals of Astrodynamics and Applications*,
eq. 8-34), exact, not only its quadrupole term. It is evaluated without cancellation in Battin's form
(Battin, *An Introduction to the Mathematics and Methods of Astrodynamics*, 1999, eqs. 8.60-8.61):

    q = r . (r - 2 R) / |R|^2,   F(q) = q (3 + 3 q + q^2) / (1 + (1 + q)^(3/2)),
    a = -GM / |R - r|^3 (r + F(q) R),

its potential, zero at the Earth's centre, ``U = -GM (1/|R - r| - 1/|R| - r . R / |R|^3)`` (a = -grad U).

The bodies' positions come from a table packed at the end of the field vector ``fp`` (:mod:`sepipe.physics.
forces`): geocentric positions (m) in a non-rotating equatorial frame, one row every ``dt`` seconds, a
4-point Lagrange interpolation in time, then turned into the rotating frame by the angle
``theta(t) = theta0 + Omega t`` of the frame's x axis (the ribbon's meridian) from the table's x axis. The
table is made by :mod:`sepipe.pipeline.ephemeris` from a JPL ephemeris. The interpolated, rotated positions
of the last time asked are kept in the memo slots of ``fp`` (a pure function of t, so results do not depend
on the order of calls), because every quadrature point of a right-hand side asks for the same time.
SI units: m, s, m/s^2, J/kg.
"""
from __future__ import annotations

import numba
import numpy as np

GM_MOON = 4.9028e12  # m^3/s^2, DE421's GM of the Moon (Folkner et al. 2008, IPN progress report 42-178)
GM_SUN = 1.32712440041e20  # m^3/s^2, DE421's GM of the Sun (same source)

# slots of the third-body part of ``fp``, counted from its start ``base`` (forces.TIDE)
TLAYOUT = ("gm_moon", "gm_sun", "theta0", "t0", "dt", "n_rows", "memo_t", "mx", "my", "mz", "sx", "sy", "sz")
(GMM, GMS, THETA0, T0, DT, NROWS, MEMO_T, MX, MY, MZ, SX, SY, SZ) = range(len(TLAYOUT))
COLS = 6  # table columns: moon x y z, sun x y z (m)


def pack(gm_moon: float, gm_sun: float, theta0: float, t0: float, dt: float, table: np.ndarray) -> np.ndarray:
    """The third-body slots and table as one float64 vector (``table``: rows of :data:`COLS` positions, m, the
    first at time ``t0`` s after the run's start, one every ``dt`` s). A GM of 0 switches that body off."""
    table = np.ascontiguousarray(table, dtype=float)
    if table.ndim != 2 or table.shape[1] != COLS or table.shape[0] < 4:
        raise ValueError(f"table: needs at least 4 rows of {COLS} positions (got shape {table.shape})")
    head = np.zeros(len(TLAYOUT))
    head[[GMM, GMS, THETA0, T0, DT, NROWS]] = gm_moon, gm_sun, theta0, t0, dt, table.shape[0]
    head[MEMO_T] = np.nan
    return np.concatenate([head, table.ravel()])


@numba.njit(cache=True)
def _positions(t, fp, b):
    """Fill the memo slots with the bodies' rotating-frame positions at time t (s)."""
    if fp[b + MEMO_T] == t:
        return
    n, dt = int(fp[b + NROWS]), fp[b + DT]
    u = (t - fp[b + T0]) / dt
    i = min(max(int(np.floor(u)) - 1, 0), n - 4)  # rows i .. i+3 around u (clamped at the table's ends)
    s = u - i
    # Lagrange weights at nodes 0, 1, 2, 3
    l0 = -(s - 1.0) * (s - 2.0) * (s - 3.0) / 6.0
    l1 = s * (s - 2.0) * (s - 3.0) / 2.0
    l2 = -s * (s - 1.0) * (s - 3.0) / 2.0
    l3 = s * (s - 1.0) * (s - 2.0) / 6.0
    tab = b + len(TLAYOUT)
    th = fp[b + THETA0] + fp[0] * t  # fp[0] is the spin rate Omega (forces.OMEGA)
    c, sn = np.cos(th), np.sin(th)
    for k in range(2):
        v = np.zeros(3)
        for j in range(3):
            col = 3 * k + j
            v[j] = (l0 * fp[tab + i * COLS + col] + l1 * fp[tab + (i + 1) * COLS + col]
                    + l2 * fp[tab + (i + 2) * COLS + col] + l3 * fp[tab + (i + 3) * COLS + col])
        o = b + MX + 3 * k
        fp[o] = c * v[0] + sn * v[1]
        fp[o + 1] = -sn * v[0] + c * v[1]
        fp[o + 2] = v[2]
    fp[b + MEMO_T] = t


@numba.njit(cache=True)
def _one(x, y, z, gm, X, Y, Z):
    """Tidal acceleration of one body (GM gm at X, Y, Z) at (x, y, z), Battin's form (module docstring)."""
    RR = X * X + Y * Y + Z * Z
    q = (x * (x - 2.0 * X) + y * (y - 2.0 * Y) + z * (z - 2.0 * Z)) / RR
    F = q * (3.0 + 3.0 * q + q * q) / (1.0 + (1.0 + q) ** 1.5)
    dx, dy, dz = X - x, Y - y, Z - z
    d3 = (dx * dx + dy * dy + dz * dz) ** 1.5
    k = -gm / d3
    return k * (x + F * X), k * (y + F * Y), k * (z + F * Z)


@numba.njit(cache=True)
def accel(x, y, z, t, fp, b):
    """Sum of the Moon's and the Sun's tidal accelerations at (x, y, z), time t (m/s^2)."""
    _positions(t, fp, b)
    ax = ay = az = 0.0
    for k in range(2):
        gm = fp[b + GMM + k]
        if gm != 0.0:
            o = b + MX + 3 * k
            a0, a1, a2 = _one(x, y, z, gm, fp[o], fp[o + 1], fp[o + 2])
            ax += a0
            ay += a1
            az += a2
    return ax, ay, az


@numba.njit(cache=True)
def gradient_diag(x, y, z, t, fp, b):
    """d a_x/dx, d a_y/dy, d a_z/dz of the tide at (x, y, z) (1/s^2): GM (3 d_i^2 / |d|^5 - 1 / |d|^3)."""
    _positions(t, fp, b)
    gx = gy = gz = 0.0
    for k in range(2):
        gm = fp[b + GMM + k]
        if gm != 0.0:
            o = b + MX + 3 * k
            dx, dy, dz = fp[o] - x, fp[o + 1] - y, fp[o + 2] - z
            d2 = dx * dx + dy * dy + dz * dz
            d3, d5 = d2**1.5, d2**2.5
            gx += gm * (3.0 * dx * dx / d5 - 1.0 / d3)
            gy += gm * (3.0 * dy * dy / d5 - 1.0 / d3)
            gz += gm * (3.0 * dz * dz / d5 - 1.0 / d3)
    return gx, gy, gz


@numba.njit(cache=True)
def potential_change(x0, dx, y, z, t, fp, b):
    """U(x0 + dx, y, z) - U(x0, 0, 0) of the tide at time t (J/kg), from differences: with d = R - r,
    |d|^2 - |d0|^2 = (r^2 - x0^2) - 2 R . (r - r0), so 1/|d| - 1/|d0| needs no subtraction of large terms."""
    _positions(t, fp, b)
    u = 0.0
    d2r = 2.0 * x0 * dx + dx * dx + y * y + z * z  # r^2 - x0^2
    for k in range(2):
        gm = fp[b + GMM + k]
        if gm != 0.0:
            o = b + MX + 3 * k
            X, Y, Z = fp[o], fp[o + 1], fp[o + 2]
            Rdr = X * dx + Y * y + Z * z  # R . (r - r0)
            d0 = np.sqrt((X - x0) ** 2 + Y * Y + Z * Z)
            dd = d2r - 2.0 * Rdr  # |d|^2 - |d0|^2
            d = np.sqrt(d0 * d0 + dd)
            RR = X * X + Y * Y + Z * Z
            # U = -GM (1/|d| - 1/|R| - r.R/|R|^3):  U - U0 = GM dd / (d d0 (d + d0)) + GM R.(r - r0) / |R|^3
            u += gm * (dd / (d * d0 * (d + d0)) + Rdr / (RR * np.sqrt(RR)))
    return u


@numba.njit(cache=True)
def potential(x, y, z, t, fp, b):
    """U at (x, y, z), zero at the Earth's centre (J/kg)."""
    _positions(t, fp, b)
    u = 0.0
    for k in range(2):
        gm = fp[b + GMM + k]
        if gm != 0.0:
            o = b + MX + 3 * k
            X, Y, Z = fp[o], fp[o + 1], fp[o + 2]
            RR = X * X + Y * Y + Z * Z
            R = np.sqrt(RR)
            rdr = x * (x - 2.0 * X) + y * (y - 2.0 * Y) + z * (z - 2.0 * Z)  # |d|^2 - |R|^2
            d = np.sqrt(RR + rdr)
            # 1/d - 1/R = -(d^2 - R^2) / (d R (d + R))
            u -= gm * (-rdr / (d * R * (d + R)) - (x * X + y * Y + z * Z) / (RR * R))
    return u


def positions(t: float, fp: np.ndarray, b: int) -> np.ndarray:
    """The Moon's and the Sun's rotating-frame positions at time t: (2, 3) (m). For outputs and tests."""
    _positions(float(t), fp, b)
    return fp[b + MX:b + SZ + 1].reshape(2, 3).copy()
