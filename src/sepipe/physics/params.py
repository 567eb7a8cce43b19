"""Physical parameters of one space-elevator case, in SI units.

This is the boundary between the configuration (thesis units: km, t, kg, h) and the numerical core (SI:
m, kg, s). :func:`from_config` converts units, fills every derived value that was left ``None`` and checks
ranges; everything downstream receives a frozen :class:`Params`.
"""
from __future__ import annotations

import math
from functools import cached_property
from dataclasses import dataclass, field, replace

KM = 1.0e3  # m
TONNE = 1.0e3  # kg
HOUR = 3600.0  # s
SIDEREAL_DAY_H = 23.9344696  # h, one turn of the Earth relative to the stars (IERS)


@dataclass(frozen=True)
class Params:
    """All inputs of the model, SI units.

    Attributes
    ----------
    R, mu, Omega, R_G, g : Earth radius (m), GM (m^3/s^2), spin rate (rad/s), GEO radius used in the taper
        (m), surface gravity used for the density (m/s^2).
    h, A_m, E, eps0 : characteristic height (m, eq. 2.3), area at GEO (m^2), Young's modulus (Pa),
        design pre-strain (-).
    L01, L02 : unstretched lower and upper ribbon lengths (m, eqs. 2.15-2.16).
    m_s, m_c, m_e : station, counterweight, climber mass (kg). ``m_c`` already includes ``cw_scale``.
    d_e : climber position, unstretched material coordinate from the ground (m, thesis eq. 3.6).
    climber_inertia : keep the climber's radial kinetic energy (the thesis drops it, eq. 3.11).
    j2, j2_radius : Earth's J2 zonal coefficient (-; 0 = a spherical Earth, the thesis) and its reference
        radius (m); the force field :attr:`field` carries them (:mod:`sepipe.physics.forces`).
    tide : the Moon's and the Sun's third-body block of the field (:func:`sepipe.physics.thirdbody.pack`: GMs,
        the frame's angle, the bodies' table), or None (no tides, the thesis); with ``srp`` on and no tide, the
        same block with both GMs 0 (the Sun's position only).
    width : the ribbon's width (m): the area weights of the surface force (sunlight's pressure) are quadrature
        weight x width.
    srp : sunlight pressure's block of the field (:func:`sepipe.physics.solarpressure.pack`), or None (off).
    """

    R: float
    mu: float
    Omega: float
    R_G: float
    g: float
    h: float
    A_m: float
    E: float
    eps0: float
    L01: float
    L02: float
    m_s: float
    m_c: float
    m_e: float = 0.0
    d_e: float = 0.0
    climber_inertia: bool = False
    j2: float = 0.0
    j2_radius: float = 6378136.3
    tide: object = field(default=None, compare=False, repr=False)
    width: float = 1.0
    srp: object = field(default=None, compare=False, repr=False)

    @cached_property
    def field(self):
        """The packed body-force field ``fp`` of :mod:`sepipe.physics.forces` (float64 vector, made once per
        Params; only the tides' memo slots are ever written, by the field functions)."""
        from .forces import field as _field

        return _field(self.Omega, self.mu, self.j2, self.j2_radius, self.tide, self.srp)

    @property
    def sigma(self) -> float:
        """Design stress sigma = E eps0 (Pa)."""
        return self.E * self.eps0

    @property
    def gamma(self) -> float:
        """Bulk density gamma = sigma / (g h) (kg/m^3, eq. 2.3 solved for gamma)."""
        return self.sigma / (self.g * self.h)

    @property
    def L0(self) -> float:
        """Unstretched total length (m)."""
        return self.L01 + self.L02

    @property
    def L(self) -> float:
        """Stretched total length L = (L01 + L02)(1 + eps0) (m, eq. 2.14)."""
        return self.L0 * (1.0 + self.eps0)

    @property
    def station_radius(self) -> float:
        """Reference radius of the station, R + (1 + eps0) L01 (m, eq. 3.8 at q = 0)."""
        return self.R + (1.0 + self.eps0) * self.L01

    @property
    def climber_radius(self) -> float:
        """Reference radius of the climber, R + (1 + eps0) d_e (m, eq. 3.6 at q = 0; d_e is unstretched)."""
        return self.R + (1.0 + self.eps0) * self.d_e

    def with_(self, **changes) -> "Params":
        """Copy with some fields replaced."""
        return replace(self, **changes)


def geo_radius(mu: float, Omega: float) -> float:
    """Radius where gravity balances the centrifugal term, (mu / Omega^2)^(1/3) (m)."""
    return (mu / Omega**2) ** (1.0 / 3.0)


def check_range(name: str, value: float, lo: float | None = None, hi: float | None = None,
                lo_open: bool = False) -> None:
    """Raise ValueError naming ``name`` when ``value`` is outside [lo, hi] (or (lo, hi] if lo_open)."""
    if value is None or not math.isfinite(float(value)):
        raise ValueError(f"{name}: must be a finite number (got {value!r})")
    bad_lo = lo is not None and (value <= lo if lo_open else value < lo)
    bad_hi = hi is not None and value > hi
    if bad_lo or bad_hi:
        left = "(" if lo_open else "["
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ValueError(f"{name}: must be in {left}{lo_s}, {hi_s}] (got {value:g})")
