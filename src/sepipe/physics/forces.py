"""Body forces per unit mass on the ribbon, in the frame rotating with the Earth: each force written once.

Every system (free ribbon, climbers in transit, controlled ribbon, planar ribbon; assumed modes and FEM; the
Python references, the compiled kernels, the statics and the linear modes) evaluates its body forces here and
nowhere else. A force field is one float64 vector ``fp`` (:func:`field`), so the compiled kernels take it as
one argument and numba caches them (no function arguments). Axes: x from the Earth's centre through the
anchor (the radial direction of the longitudinal model), y along-track (east), z north (the spin axis);
``r = |(x, y, z)|``. SI units: m, s, m/s^2, J/kg.

The forces (each a group of functions below, summed by the field functions at the end):

* centrifugal, ``Omega^2 (x, y, 0)``; potential ``-Omega^2 (x^2 + y^2) / 2`` (the Omega r part of thesis
  eqs. 3.11-3.15);
* gravity of a spherical Earth, ``-mu r_vec / r^3``; potential ``-mu / r`` (eqs. 3.22-3.26);
* Earth's oblateness, the J2 zonal term (``environment.j2``): potential
  ``U = (mu J2 Re^2 / (2 r^3)) (3 z^2 / r^2 - 1)`` (the geopotential's second zonal harmonic, Vallado,
  *Fundamentals of Astrodynamics and Applications*, eq. 8-21 with P2), on the equator ``-k / (3 r^3)`` with
  ``k = 3/2 J2 mu Re^2``, so the radial force ``-k / r^4``;
  acceleration ``-(k / r^5) (x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2), z (3 - 5 z^2/r^2))``;
* the Moon's and the Sun's tides (``environment.moon``, ``environment.sun``), third-body gravity in the
  rotating frame, time-dependent (:mod:`sepipe.physics.thirdbody`: the exact form, its potential and the
  bodies' positions packed at the end of ``fp``; slot ``tide`` holds where that block starts, 0 = off).

One surface force (per unit AREA, N/m^2, not per unit mass): sunlight's pressure on the ribbon's face
(``environment.solar_pressure``, :mod:`sepipe.physics.solarpressure`; slot ``srp`` holds where its block starts,
0 = off). It is not part of the body-force functions: the models multiply :func:`pressure3` (or, on the x
axis, :func:`pressure_radial`) by their area weights ``wa`` (quadrature weight x width, m^2) and add it to
``w f``; :func:`radial_loads` and :func:`loads3` are those sums for the Python references.

The statics, the linear modes and the design evaluate the field at t = 0: with the tides on, the equilibrium
and the modes are those of the tide at the run's start (the epoch), frozen; :func:`static` gives the field
without the time-dependent forces (what the design uses).

The radial (longitudinal) models live on the equatorial x axis and use :func:`radial` (f(r), outward),
:func:`radial_gradient` (df/dr) and :func:`potential_slope`; the planar model uses :func:`accel3` and, for its
linear modes about the radial equilibrium, :func:`lateral_gradients`. A new force adds its terms to each of
these functions, a slot to :data:`LAYOUT`, a line to :func:`field` and a config key (docs/architecture.md,
"Adding a force").
"""
from __future__ import annotations

import numba
import numpy as np

from . import solarpressure, thirdbody

# J2 of the Earth and its reference radius: EGM2008 (Pavlis et al. 2012), J2 = -sqrt(5) C20
J2_EARTH = 1.08262668e-3
J2_RADIUS = 6378136.3  # m

# Slots of the packed field vector ``fp``: one per parameter of the forces above.
LAYOUT = ("Omega", "Omega2", "mu", "k_j2", "tide", "srp")
OMEGA, OMEGA2, MU, K_J2, TIDE, SRP = range(len(LAYOUT))


def field(Omega: float, mu: float, j2: float = 0.0, j2_radius: float = J2_RADIUS, tide=None, srp=None) -> np.ndarray:
    """The packed field vector ``fp`` (see :data:`LAYOUT`): spin rate Omega (rad/s), its square, GM mu (m^3/s^2),
    the J2 factor k = 3/2 J2 mu Re^2 (m^5/s^2; 0 switches the term off) and, with ``tide`` (the vector of
    :func:`sepipe.physics.thirdbody.pack`), the third bodies appended, slot ``tide`` pointing at them when a body
    has a GM (a table of GMs 0 is only the Sun's position for the pressure). With ``srp`` (the block of
    :func:`sepipe.physics.solarpressure.pack`, which needs ``tide``'s table) the pressure's block follows, slot
    ``srp`` pointing at it and its ``table`` slot at the third-body block."""
    head = np.array([Omega, Omega**2, mu, 1.5 * j2 * mu * j2_radius**2, 0.0, 0.0])
    if tide is None:
        if srp is not None:
            raise ValueError("field: the sunlight pressure needs the Sun's table (tide)")
        return head
    tide = np.asarray(tide, dtype=float)
    parts = [head, tide]
    if tide[thirdbody.GMM] != 0.0 or tide[thirdbody.GMS] != 0.0:
        head[TIDE] = head.size
    if srp is not None:
        block = np.array(srp, dtype=float)
        block[solarpressure.TABLE] = head.size
        head[SRP] = head.size + tide.size
        parts.append(block)
    return np.concatenate(parts)


def static(fp) -> np.ndarray:
    """A copy of ``fp`` without its time-dependent forces (the tides, sunlight): the field the design is made for."""
    out = np.array(fp, dtype=float)
    out[TIDE] = 0.0
    out[SRP] = 0.0
    return out


def describe(fp) -> dict[str, float]:
    """``fp`` as a {slot name: value} record (for provenance and error messages)."""
    return {name: float(v) for name, v in zip(LAYOUT, fp)}


# --- on the equatorial x axis (the longitudinal models) ----------------------------------------------------
@numba.njit(cache=True)
def radial(r, t, fp):
    """Outward specific force at radius r on the equator, f(r) = Omega^2 r - mu / r^2 [- k / r^4] (m/s^2)."""
    f = fp[OMEGA2] * r - fp[MU] / (r * r)
    if fp[K_J2] != 0.0:
        f -= fp[K_J2] / (r * r * r * r)
    if fp[TIDE] != 0.0:
        f += thirdbody.accel(r, 0.0, 0.0, t, fp, int(fp[TIDE]))[0]
    return f


@numba.njit(cache=True)
def radial_gradient(r, t, fp):
    """df/dr = Omega^2 + 2 mu / r^3 [+ 4 k / r^5] (1/s^2): the body-force stiffness is -w df/dr."""
    g = fp[OMEGA2] + 2.0 * fp[MU] / r**3.0
    if fp[K_J2] != 0.0:
        g += 4.0 * fp[K_J2] / r**5.0
    if fp[TIDE] != 0.0:
        g += thirdbody.gradient_diag(r, 0.0, 0.0, t, fp, int(fp[TIDE]))[0]
    return g


@numba.njit(cache=True)
def potential(r, t, fp):
    """Specific potential U(r) on the equator, -mu / r - Omega^2 r^2 / 2 [- k / (3 r^3)] (J/kg); f = -dU/dr."""
    u = -fp[MU] / r - 0.5 * fp[OMEGA2] * r**2.0
    if fp[K_J2] != 0.0:
        u -= fp[K_J2] / (3.0 * r**3.0)
    if fp[TIDE] != 0.0:
        u += thirdbody.potential(r, 0.0, 0.0, t, fp, int(fp[TIDE]))
    return u


@numba.njit(cache=True)
def potential_slope(r_ref, r, t, fp):
    """(U(r) - U(r_ref)) / (r - r_ref) (N/kg), written so that no large terms cancel (r - r_ref may be mm)."""
    s = fp[MU] / (r * r_ref) - 0.5 * fp[OMEGA2] * (r + r_ref)
    if fp[K_J2] != 0.0:
        s += fp[K_J2] * (r * r + r * r_ref + r_ref * r_ref) / (3.0 * (r * r_ref) ** 3.0)
    if fp[TIDE] != 0.0:
        b = int(fp[TIDE])
        if r == r_ref:
            s -= thirdbody.accel(r, 0.0, 0.0, t, fp, b)[0]
        else:
            s += thirdbody.potential_change(r_ref, r - r_ref, 0.0, 0.0, t, fp, b) / (r - r_ref)
    return s


@numba.njit(cache=True)
def lateral_gradients(r, t, fp):
    """d a_y / dy and d a_z / dz on the equatorial x axis at radius r (1/s^2): Omega^2 - mu / r^3 [- k / r^5]
    along-track (in the plane every force here is central, so it equals f(r) / r) and -mu / r^3 [- 3 k / r^5]
    out of the plane."""
    g = fp[MU] / r**3.0
    yy, zz = fp[OMEGA2] - g, -g
    if fp[K_J2] != 0.0:
        c = fp[K_J2] / r**5.0
        yy -= c
        zz -= 3.0 * c
    if fp[TIDE] != 0.0:
        _, ty, tz = thirdbody.gradient_diag(r, 0.0, 0.0, t, fp, int(fp[TIDE]))
        yy += ty
        zz += tz
    return yy, zz


# --- anywhere (the planar model) -----------------------------------------------------------------------------
@numba.njit(cache=True)
def accel3(x, y, z, t, fp):
    """Specific body force at (x, y, z) (m/s^2): Omega^2 (x, y, 0) - mu r_vec / r^3 [+ J2]."""
    rr = x * x + y * y + z * z
    g = fp[MU] / (rr * np.sqrt(rr))
    om2 = fp[OMEGA] * fp[OMEGA]
    ax, ay, az = (om2 - g) * x, (om2 - g) * y, -g * z
    if fp[K_J2] != 0.0:
        c = fp[K_J2] / (rr * rr * np.sqrt(rr))
        zeta2 = z * z / rr
        ax -= c * x * (1.0 - 5.0 * zeta2)
        ay -= c * y * (1.0 - 5.0 * zeta2)
        az -= c * z * (3.0 - 5.0 * zeta2)
    if fp[TIDE] != 0.0:
        tx, ty, tz = thirdbody.accel(x, y, z, t, fp, int(fp[TIDE]))
        ax += tx
        ay += ty
        az += tz
    return ax, ay, az


@numba.njit(cache=True)
def potential3_change(x0, dx, y, z, t, fp):
    """U(x0 + dx, y, z) - U(x0, 0, 0) (J/kg), from differences (dx, y, z may be metres at 40,000 km)."""
    d2 = 2.0 * x0 * dx + dx * dx + y * y + z * z  # r^2 - x0^2
    rad = np.sqrt(x0 * x0 + d2)
    u = fp[MU] * d2 / (rad * x0 * (rad + x0)) + -0.5 * fp[OMEGA2] * (2.0 * x0 * dx + dx * dx + y * y)
    if fp[K_J2] != 0.0:
        # U_J2 = k z^2 / r^5 - k / (3 r^3); r^3 - x0^3 = (r - x0)(r^2 + r x0 + x0^2), r - x0 = d2 / (r + x0)
        cube = d2 / (rad + x0) * (rad * rad + rad * x0 + x0 * x0)
        u += fp[K_J2] * (cube / (3.0 * (rad * x0) ** 3.0) + z * z / rad**5.0)
    if fp[TIDE] != 0.0:
        u += thirdbody.potential_change(x0, dx, y, z, t, fp, int(fp[TIDE]))
    return u


# --- the surface force: sunlight's pressure per unit area (N/m^2), 0 when off ------------------------------
@numba.njit(cache=True)
def pressure3(x, y, z, t, fp):
    """Sunlight's force per unit area of the face at (x, y, z), time t (N/m^2); (0, 0, 0) when off."""
    if fp[SRP] == 0.0:
        return 0.0, 0.0, 0.0
    return solarpressure.pressure(x, y, z, t, fp, int(fp[SRP]))


@numba.njit(cache=True)
def pressure_radial(r, t, fp):
    """The outward (x) component of :func:`pressure3` at radius r on the equatorial x axis (N/m^2)."""
    if fp[SRP] == 0.0:
        return 0.0
    return solarpressure.pressure(r, 0.0, 0.0, t, fp, int(fp[SRP]))[0]


# --- vectorised forms for the Python references (the same scalar functions, elementwise) --------------------
@numba.njit(cache=True)
def radial_v(r, t, fp):
    """:func:`radial` at every radius of ``r`` (m/s^2)."""
    out = np.empty(r.size)
    for i in range(r.size):
        out[i] = radial(r[i], t, fp)
    return out


@numba.njit(cache=True)
def radial_gradient_v(r, t, fp):
    """:func:`radial_gradient` at every radius of ``r`` (1/s^2)."""
    out = np.empty(r.size)
    for i in range(r.size):
        out[i] = radial_gradient(r[i], t, fp)
    return out


@numba.njit(cache=True)
def potential_v(r, t, fp):
    """:func:`potential` at every radius of ``r`` (J/kg)."""
    out = np.empty(r.size)
    for i in range(r.size):
        out[i] = potential(r[i], t, fp)
    return out


@numba.njit(cache=True)
def potential_slope_v(r_ref, r, t, fp):
    """:func:`potential_slope` elementwise (N/kg)."""
    out = np.empty(r.size)
    for i in range(r.size):
        out[i] = potential_slope(r_ref[i], r[i], t, fp)
    return out


@numba.njit(cache=True)
def lateral_gradients_v(r, t, fp):
    """:func:`lateral_gradients` at every radius of ``r``: arrays (yy, zz) (1/s^2)."""
    yy, zz = np.empty(r.size), np.empty(r.size)
    for i in range(r.size):
        yy[i], zz[i] = lateral_gradients(r[i], t, fp)
    return yy, zz


@numba.njit(cache=True)
def accel3_v(pos, t, fp):
    """:func:`accel3` at the points ``pos`` (3, P): (3, P) (m/s^2)."""
    out = np.empty(pos.shape)
    for i in range(pos.shape[1]):
        out[0, i], out[1, i], out[2, i] = accel3(pos[0, i], pos[1, i], pos[2, i], t, fp)
    return out


@numba.njit(cache=True)
def potential3_change_v(x0, dx, y, z, t, fp):
    """:func:`potential3_change` elementwise (J/kg)."""
    out = np.empty(x0.size)
    for i in range(x0.size):
        out[i] = potential3_change(x0[i], dx[i], y[i], z[i], t, fp)
    return out


@numba.njit(cache=True)
def pressure_radial_v(r, t, fp):
    """:func:`pressure_radial` at every radius of ``r`` (N/m^2)."""
    out = np.empty(r.size)
    for i in range(r.size):
        out[i] = pressure_radial(r[i], t, fp)
    return out


@numba.njit(cache=True)
def pressure3_v(pos, t, fp):
    """:func:`pressure3` at the points ``pos`` (3, P): (3, P) (N/m^2)."""
    out = np.empty(pos.shape)
    for i in range(pos.shape[1]):
        out[0, i], out[1, i], out[2, i] = pressure3(pos[0, i], pos[1, i], pos[2, i], t, fp)
    return out


def radial_loads(w, wa, r, t, fp):
    """The force on each point of the x axis (N): w f(r) + wa P_x(r) (the pressure's term only when it is on, so
    the sum is w f(r) bit for bit without it); w mass weights (kg), wa area weights (m^2)."""
    f = w * radial_v(r, t, fp)
    if fp[SRP] != 0.0:
        f = f + wa * pressure_radial_v(r, t, fp)
    return f


def loads3(w, wa, pos, t, fp):
    """The force on each point at ``pos`` (3, P): w g(pos) + wa P(pos) (N), as :func:`radial_loads`."""
    f = w * accel3_v(pos, t, fp)
    if fp[SRP] != 0.0:
        f = f + wa * pressure3_v(pos, t, fp)
    return f


def j2_geo_radius(fp) -> float:
    """Radius of the equatorial synchronous orbit with J2, the root of f(r) = 0 (m); closed form to first order
    in J2: r_G (1 + k / (3 mu r_G^2)) with r_G = (mu / Omega^2)^(1/3)."""
    from scipy.optimize import brentq

    fp = static(fp)
    rg = (fp[MU] / fp[OMEGA2]) ** (1.0 / 3.0)
    return float(brentq(lambda r: radial(r, 0.0, fp), 0.9 * rg, 1.1 * rg, xtol=1e-9, rtol=4 * np.finfo(float).eps))


__all__ = ["LAYOUT", "J2_EARTH", "J2_RADIUS", "field", "static", "describe", "radial", "radial_gradient", "potential",
           "potential_slope", "lateral_gradients", "accel3", "potential3_change", "radial_v", "radial_gradient_v",
           "potential_v", "potential_slope_v", "lateral_gradients_v", "accel3_v", "potential3_change_v",
           "pressure3", "pressure_radial", "pressure_radial_v", "pressure3_v", "radial_loads", "loads3",
           "j2_geo_radius"]
