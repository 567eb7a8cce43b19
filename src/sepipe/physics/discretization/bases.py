"""Shape-function families of the assumed-modes discretization (:mod:`sepipe.physics.discretization.assumed_modes`).

Each segment of the ribbon (lower: ground xi = 0 fixed, station xi = 1; upper: displacement relative to the
station, station xi = 0 to counterweight xi = 1) carries N functions of the local coordinate xi = s / L0k
(dimensionless), taken from one sequence psi_1, psi_2, ... of a family; ``first`` picks psi_first ..
psi_{first+N-1} (``model.upper_basis``). A family gives the values psi_i(xi), the slopes d psi_i / d xi and
the end values psi_i(1) (all dimensionless; the generalized coordinates carry the unit, m). Every function
vanishes at xi = 0, the fixed end.

* ``sine`` (the thesis, eqs. 3.3-3.4): psi_i(xi) = sin((i - 1/2) pi xi), psi_i(1) = (-1)^(i+1). Every
  psi_i has zero slope at xi = 1, where the station / counterweight load the ribbon, so the tension
  perturbation there is forced to zero and the periods converge algebraically (docs/derivation.md, 8).
* ``legendre`` (hierarchical p-version basis, e.g. Szabo & Babuska, *Finite Element Analysis*, 1991,
  ch. 3): psi_1(xi) = xi (the end value as an explicit coordinate: psi_1(1) = 1) and, for k >= 2, the
  integrated Legendre 'bubbles'

      psi_k(xi) = (P_k(x) - P_{k-2}(x)) / sqrt(2 (2k - 1)),    x = 2 xi - 1,

  which vanish at both ends; d psi_k / dx = sqrt((2k - 1)/2) P_{k-1}(x), so the slopes are orthonormal on
  [-1, 1] (a uniform bar's stiffness matrix is diagonal) and psi_k has degree k. With N functions the
  segment displacement is any polynomial of degree <= N vanishing at xi = 0: exponential convergence for
  the smooth (analytic) modes of the tapered ribbon (docs/derivation.md, "Hierarchical Legendre basis").
  The rate is limited by the nearest complex singularity of the modes: the taper exp F(s) (eq. 2.5) and
  the gravity gradient 2 mu / r^3 are singular at r = 0, which lies only 0.18 L01 below the ground in xi
  (consistent preset), so the lower segment converges by only 2.7-3.4x per added function (N = 3..12).
* ``legendre_log``: on the lower segment the ``legendre`` functions of eta = ln(r0 / R) / ln(r_S / R)
  instead of xi, r0 = R + (1 + eps0) s1 the reference radius and r_S the station's; the upper segment
  keeps ``legendre``. The mode equation's coefficients (exp F, its derivative, 1/r^3) are entire functions
  of ln r, so in eta the lower segment's modes have no finite singularity and the polynomials converge
  much faster (first period 7e-10 relative at N = 8, where ``legendre`` gives 6e-5). The upper segment
  starts at r_S, far from r = 0, and converges fast without the map. Same end values and hierarchy
  (psi_1 = eta is linear in ln r).
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

# --- sine: the thesis' basis (moved unchanged from assumed_modes.py) ---------------------------------------

def _wavenumbers(n_modes: int, first: int = 1):
    return (np.arange(first, first + n_modes) - 0.5) * np.pi


def sine_values(xi, n_modes: int, first: int = 1):
    """phi_i(xi) = sin((i - 1/2) pi xi), i = first .. first + N - 1, as an array (len(xi), N) (-)."""
    return np.sin(np.outer(np.atleast_1d(xi), _wavenumbers(n_modes, first)))


def sine_slopes(xi, n_modes: int, first: int = 1):
    """d phi_i / d xi, shape (len(xi), N) (-)."""
    k = _wavenumbers(n_modes, first)
    return np.cos(np.outer(np.atleast_1d(xi), k)) * k


def sine_end_values(n_modes: int, first: int = 1):
    """phi_i(1) = (-1)^(i+1), exactly."""
    return (-1.0) ** np.arange(first - 1, first - 1 + n_modes)


# --- legendre: linear end function + integrated Legendre bubbles -------------------------------------------

def _legendre_table(x: np.ndarray, degree: int) -> np.ndarray:
    """P_0(x) .. P_degree(x) by Bonnet's recurrence, shape (len(x), degree + 1); exact at x = +-1."""
    P = np.empty((x.size, degree + 1))
    P[:, 0] = 1.0
    if degree >= 1:
        P[:, 1] = x
    for n in range(1, degree):
        P[:, n + 1] = ((2 * n + 1) * x * P[:, n] - n * P[:, n - 1]) / (n + 1)
    return P


def legendre_values(xi, n_modes: int, first: int = 1):
    """psi_i(xi), i = first .. first + N - 1: psi_1 = xi, psi_k = (P_k - P_{k-2})(2 xi - 1) / sqrt(2(2k-1)).

    Shape (len(xi), N) (-). The bubbles (k >= 2) are 0 at xi = 0 and xi = 1 to round-off (the recurrence is
    exact at x = +-1).
    """
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    idx = np.arange(first, first + n_modes)
    P = _legendre_table(2.0 * xi - 1.0, int(idx.max()))
    out = np.empty((xi.size, n_modes))
    for col, k in enumerate(idx):
        out[:, col] = xi if k == 1 else (P[:, k] - P[:, k - 2]) / np.sqrt(2.0 * (2 * k - 1))
    return out


def legendre_slopes(xi, n_modes: int, first: int = 1):
    """d psi_i / d xi, shape (len(xi), N) (-): 1 for psi_1, sqrt(2 (2k - 1)) P_{k-1}(2 xi - 1) for k >= 2."""
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    idx = np.arange(first, first + n_modes)
    P = _legendre_table(2.0 * xi - 1.0, max(int(idx.max()) - 1, 0))
    out = np.empty((xi.size, n_modes))
    for col, k in enumerate(idx):
        out[:, col] = 1.0 if k == 1 else np.sqrt(2.0 * (2 * k - 1)) * P[:, k - 1]
    return out


def legendre_end_values(n_modes: int, first: int = 1):
    """psi_i(1): 1 for the linear function (i = 1), exactly 0 for every bubble."""
    return (np.arange(first, first + n_modes) == 1).astype(float)


# --- legendre_log: the same functions of the log of the reference radius --------------------------------

def log_radius_map(radius_ratio: float):
    """eta(xi) = ln(1 + beta xi) / ln(1 + beta), beta = radius_ratio - 1, and d eta / d xi (both -).

    With r0(xi) = r_start (1 + beta xi) the segment's reference radius (linear in xi), eta = ln(r0 / r_start)
    / ln(r_end / r_start): 0 at xi = 0, 1 at xi = 1, increasing.
    """
    beta = float(radius_ratio) - 1.0
    if not beta > 0.0:
        raise ValueError(f"legendre_log: the segment's radius ratio must exceed 1 (got {radius_ratio!r})")
    c = np.log1p(beta)

    def eta(xi):
        return np.log1p(beta * np.atleast_1d(np.asarray(xi, dtype=float))) / c

    def deta(xi):
        return beta / ((1.0 + beta * np.atleast_1d(np.asarray(xi, dtype=float))) * c)

    return eta, deta


# --- registry -----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SegmentBasis:
    """The functions of one family on one segment: values(xi, N, first), slopes(xi, N, first) (per unit xi),
    end_values(N, first), all dimensionless."""

    values: Callable[..., np.ndarray]
    slopes: Callable[..., np.ndarray]
    end_values: Callable[..., np.ndarray]


def _legendre_log(radius_ratio: float) -> SegmentBasis:
    eta, deta = log_radius_map(radius_ratio)

    def values(xi, n_modes, first=1):
        return legendre_values(eta(xi), n_modes, first)

    def slopes(xi, n_modes, first=1):
        return legendre_slopes(eta(xi), n_modes, first) * deta(xi)[:, None]

    return SegmentBasis(values, slopes, legendre_end_values)


_SINE = SegmentBasis(sine_values, sine_slopes, sine_end_values)
_LEGENDRE = SegmentBasis(legendre_values, legendre_slopes, legendre_end_values)
FAMILIES = {  # name -> (r_ground, r_station, r_counterweight) -> (lower, upper) segment bases
    "sine": lambda r_g, r_s, r_c: (_SINE, _SINE),
    "legendre": lambda r_g, r_s, r_c: (_LEGENDRE, _LEGENDRE),
    # only the lower segment is mapped: its ground end lies near r = 0 (in xi), the upper segment's
    # station end does not, and mapping it as well slows the third period (measured, docs/derivation.md)
    "legendre_log": lambda r_g, r_s, r_c: (_legendre_log(r_s / r_g), _LEGENDRE),
}


def segments(name: str, r_ground: float, r_station: float, r_counterweight: float
             ) -> tuple[SegmentBasis, SegmentBasis]:
    """Family ``name`` (``model.basis``) on the lower and the upper segment.

    The reference radii (m) of the ground, station and counterweight ends are used by ``legendre_log`` only.
    ValueError for an unknown name.
    """
    try:
        make = FAMILIES[name]
    except KeyError:
        raise ValueError(f"basis: must be one of {', '.join(FAMILIES)} (got {name!r})") from None
    return make(r_ground, r_station, r_counterweight)
