"""Sunlight pressure on the flat ribbon: a surface force, per unit AREA of the ribbon's face (N/m^2).

Unlike the body forces of :mod:`sepipe.physics.forces` (per unit mass, the same for every element at one
position), the pressure acts on the face: per unit mass it is P w / (gamma A(s)), so it depends on the
element's own cross-section A(s) and the ribbon's width w. The force core gives the force per unit area at a
position and time (:func:`pressure`); every model carries area weights ``wa`` (quadrature weight x width, m^2)
beside its mass weights and adds ``wa[p] * pressure(r_p, t)`` (docs/architecture.md, "A surface force").

Flat plate with specular and Lambertian diffuse reflection (Montenbruck and Gill, *Satellite Orbits*, 2000,
eq. 3.75 with its diffuse term): with e the unit vector from the element to the Sun and n the face's normal,
flipped so that cos(theta) = n . e >= 0,

    F / A = -P nu cos(theta) [ (1 - rho_s) e + 2 (rho_s cos(theta) + rho_d / 3) n ],

P = (S / c) (1 AU / |R_sun - r|)^2, S = 1361 W/m^2 (total solar irradiance at solar minimum, Kopp and Lean
2011, Geophys. Res. Lett. 38, L01706), nu the fraction of the solar disk seen past the Earth (:func:`shadow`,
the conical umbra and penumbra of Montenbruck and Gill, section 3.4.2), so the force is continuous through the
eclipse seasons around the equinoxes. The normal is the reference state's, fixed in the rotating frame (the
ribbon's lateral tilts are below 1e-5 rad; the plate law's change with them is neglected). The pressure has no
stiffness term in the statics and the modes (its gradient is ~P / AU away from the shadow's edges).

The Sun's position is that of the tides' table (:mod:`sepipe.physics.thirdbody`, filled even when the Sun's
GM is 0); this block of ``fp`` records where that table starts. SI units.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from . import thirdbody

SOLAR_CONSTANT = 1361.0  # W/m^2, Kopp and Lean (2011)
C_LIGHT = 299792458.0  # m/s
AU = 149597870700.0  # m, IAU 2012 resolution B2
P_1AU = SOLAR_CONSTANT / C_LIGHT  # N/m^2 at 1 AU: 4.5398e-6
R_SUN = 6.957e8  # m, IAU 2015 resolution B3 nominal solar radius

FACES = {"along_track": (0.0, 1.0, 0.0), "out_of_plane": (0.0, 0.0, 1.0)}  # the normal in the reference state

# slots of the pressure's block of ``fp``, counted from its start (forces.SRP)
SLAYOUT = ("p_1au", "rho_s", "rho_d", "nx", "ny", "nz", "r_earth", "r_sun", "table")
(P1AU, RHO_S, RHO_D, NX, NY, NZ, R_EARTH, RSUN, TABLE) = range(len(SLAYOUT))


def pack(rho_s: float, rho_d: float, face: str, r_earth: float) -> np.ndarray:
    """The pressure's block (without ``table``, which :func:`sepipe.physics.forces.field` fills): specular and
    diffuse reflectivities (-), the face (a key of :data:`FACES`) and the Earth's radius for the shadow (m)."""
    if face not in FACES:
        raise ValueError(f"face: must be one of {', '.join(FACES)} (got {face!r})")
    out = np.zeros(len(SLAYOUT))
    out[[P1AU, RHO_S, RHO_D, NX, NY, NZ, R_EARTH, RSUN]] = (P_1AU, rho_s, rho_d, *FACES[face], r_earth, R_SUN)
    return out


@numba.njit(cache=True)
def shadow(x, y, z, X, Y, Z, r_earth, r_sun):
    """Fraction of the solar disk (-, 0..1) seen from (x, y, z) past the Earth, the Sun at (X, Y, Z)
    (geocentric, m): the conical model of Montenbruck and Gill, section 3.4.2 (apparent radii a of the Sun and
    b of the Earth, their apparent separation c; the overlap of two discs)."""
    r = math.sqrt(x * x + y * y + z * z)
    dx, dy, dz = X - x, Y - y, Z - z
    d = math.sqrt(dx * dx + dy * dy + dz * dz)
    a = math.asin(min(r_sun / d, 1.0))
    b = math.asin(min(r_earth / r, 1.0))
    cc = -(x * dx + y * dy + z * dz) / (r * d)
    c = math.acos(min(max(cc, -1.0), 1.0))
    if c >= a + b:
        return 1.0
    if c <= b - a:
        return 0.0  # umbra
    if c <= a - b:
        return 1.0 - (b * b) / (a * a)  # annular: the Earth inside the Sun's disk
    u = (c * c + a * a - b * b) / (2.0 * c)
    v = math.sqrt(max(a * a - u * u, 0.0))
    area = a * a * math.acos(min(max(u / a, -1.0), 1.0)) + b * b * math.acos(min(max((c - u) / b, -1.0), 1.0)) - c * v
    return 1.0 - area / (math.pi * a * a)


@numba.njit(cache=True)
def plate(ex, ey, ez, nx, ny, nz, rho_s, rho_d):
    """The flat plate's force per unit area and unit pressure (-), e the unit vector to the Sun, n the face's
    normal (either side): -cos(theta) [(1 - rho_s) e + 2 (rho_s cos(theta) + rho_d / 3) n], n . e >= 0."""
    ct = nx * ex + ny * ey + nz * ez
    if ct < 0.0:
        nx, ny, nz, ct = -nx, -ny, -nz, -ct
    k = 2.0 * (rho_s * ct + rho_d / 3.0)
    g = 1.0 - rho_s
    return -ct * (g * ex + k * nx), -ct * (g * ey + k * ny), -ct * (g * ez + k * nz)


@numba.njit(cache=True)
def pressure(x, y, z, t, fp, b):
    """Sunlight's force per unit area of the face at (x, y, z), time t (N/m^2); ``b`` the block's start."""
    tb = int(fp[b + TABLE])
    thirdbody._positions(t, fp, tb)
    X, Y, Z = fp[tb + thirdbody.SX], fp[tb + thirdbody.SY], fp[tb + thirdbody.SZ]
    nu = shadow(x, y, z, X, Y, Z, fp[b + R_EARTH], fp[b + RSUN])
    if nu == 0.0:
        return 0.0, 0.0, 0.0
    dx, dy, dz = X - x, Y - y, Z - z
    d = math.sqrt(dx * dx + dy * dy + dz * dz)
    P = nu * fp[b + P1AU] * (AU / d) ** 2
    fx, fy, fz = plate(dx / d, dy / d, dz / d, fp[b + NX], fp[b + NY], fp[b + NZ], fp[b + RHO_S], fp[b + RHO_D])
    return P * fx, P * fy, P * fz


def sun_position(t: float, fp, b: int) -> np.ndarray:
    """The Sun's rotating-frame position (3,) (m) at time t that the pressure of block ``b`` uses."""
    tb = int(fp[b + TABLE])
    return thirdbody.positions(t, fp, tb)[1]
