"""Assumed-modes discretization of thesis eqs. (3.1)-(3.4), in the sine basis of the thesis or another family.

q = [a_1 .. a_N, b_1 .. b_N] (m);  u1 = eps0 s1 + sum a_i phi_i(s1/L01),  u2 = eps0 s2 + sum b_i phi_i(s2/L02).
The functions phi_i come from :mod:`sepipe.physics.discretization.bases` (``basis``, config key ``model.basis``):

* ``sine`` (default, the thesis): phi_i(xi) = sin((i - 1/2) pi xi), so phi_i(1) = (-1)^(i+1);
* ``legendre``: phi_1 = xi and integrated Legendre bubbles phi_k, k >= 2, which vanish at both ends, so
  a_1 is the station displacement and b_1 the counterweight's displacement relative to the station (m);
* ``legendre_log``: on the lower segment the same functions of eta = ln(r0/R)/ln(r_S/R) in place of xi
  (r0, r_S: reference radii of the point and of the station, :func:`segments`); same meaning of a_1, b_1.

The upper ribbon, the counterweight and a climber above the station ride on the station displacement
u1(L01) (eqs. 3.9-3.10).

``upper_first`` selects the upper ribbon's functions phi_j, j = upper_first .. upper_first + N - 1: 1 is the
derivation (the N lowest shapes); N + 1 is section 3.3 read literally, whose upper block indexes
phi_j(xi_2) with the global j = N+1..2N (docs/printed_equations.md: with the sine basis this reading
reproduces the published periods). Both are valid Ritz bases of the same energies. With ``legendre`` (and
``legendre_log``), j = N+1..2N are bubbles only: the upper ribbon's end value phi(1) is then 0, i.e. the
counterweight is tied rigidly to the station's motion, and bubbles of degree N+1..2N cannot carry the
upper ribbon's smooth deformation either, so as N grows the model tends to a rigid upper ribbon moving
with the station (consistent preset: T1 = 4.9155 h against 5.7584 h; FEM with the upper ribbon tied to the
station agrees to 1e-10, tests/test_basis.py). The sine reading differs: every sin((j-1/2) pi xi) has
phi_j(1) = +-1, so the counterweight keeps its own coordinate.
"""
from __future__ import annotations

import numpy as np

from . import bases
from .. import design
from .model import Model, gauss_points
from ..params import Params


def default_quadrature(n_modes: int) -> int:
    """Gauss points per ribbon segment, 2N + 16 (N: the highest function index on either segment).

    Resolves phi_N^2 exp F and the 1/r^2 gravity to round-off: linear periods change by < 1e-13 relative
    and the 24 h station response by < 1e-6 m against 4N + 48 points (sine basis, docs/performance.md).
    The polynomial families need no more: a degree-N basis makes the mass integrand a degree-2N polynomial
    times exp F, and 2N + 16 Gauss points integrate polynomials of degree 4N + 31 exactly. Measured against
    4N + 48 points, N = 1..20, both presets: legendre < 5e-13, legendre_log < 1e-12 up to N = 9 and ~1e-11
    beyond (eigen-solver round-off: 4N + 48 and 4N + 49 points differ as much), docs/derivation.md.
    """
    return 2 * n_modes + 16


def build(p: Params, n_modes: int, n_quad: int | None = None, n_xi: int = 41, upper_first: int = 1,
          basis: str = "sine") -> Model:
    """Assemble the assumed-modes :class:`Model` with N functions of family ``basis`` per segment (2N coordinates).

    ``n_quad``: Gauss points per segment (default :func:`default_quadrature`); ``n_xi``: points of the output
    fields along each segment; ``upper_first``: index of the upper ribbon's first function (module docstring).
    """
    low, up = segments(p, basis)
    N = n_modes
    top = upper_first + N - 1  # highest function index on either segment
    nq = default_quadrature(max(N, top)) if n_quad is None else n_quad
    panels = int(np.ceil(nq / 32))  # Gauss-Legendre panels of at most 32 points, nq points in all
    order = int(np.ceil(nq / panels))
    xg, wg = gauss_points(0.0, 1.0, panels, order)
    end = low.end_values(N)  # phi_i(1), i = 1..N: (-1)^(i+1) (sine), [1, 0, ..., 0] (legendre*)
    end2 = up.end_values(N, upper_first)
    zeros = np.zeros((xg.size, N))
    one = 1.0 + p.eps0

    s1 = xg * p.L01
    s2 = xg * p.L02
    rows, w, wa, r0, inertial = [], [], [], [], []

    def add(J, mass, radius, inert=True, area=0.0):
        rows.append(np.atleast_2d(J)); w.append(np.atleast_1d(mass)); r0.append(np.atleast_1d(radius))
        inertial.append(np.full(np.atleast_1d(mass).shape, inert))
        wa.append(np.broadcast_to(np.asarray(area, dtype=float), np.atleast_1d(mass).shape))

    # lower ribbon (3.7), station (3.8), upper ribbon (3.9), counterweight (3.10); the ribbon's points carry
    # area weights (quadrature weight x width, m^2) for the surface force, the point masses none
    add(np.hstack([low.values(xg, N), zeros]), design.linear_density(p, s1) * wg * p.L01, p.R + s1 * one,
        area=wg * p.L01 * p.width)
    add(np.hstack([end, np.zeros(N)]), p.m_s, p.R + p.L01 * one)
    add(np.hstack([np.tile(end, (xg.size, 1)), up.values(xg, N, upper_first)]),
        design.linear_density(p, p.L01 + s2) * wg * p.L02, p.R + (p.L01 + s2) * one, area=wg * p.L02 * p.width)
    add(np.hstack([end, end2]), p.m_c, p.R + p.L0 * one)
    if p.m_e > 0.0:  # climber (3.6), on the lower or (future-work option) the upper ribbon
        add(climber_row(p, N, upper_first, basis), p.m_e, p.R + p.d_e * one, p.climber_inertia)

    # elastic samples (3.27)-(3.29): du/ds = eps0 + sum a_i phi_i'(xi)/L01
    D = np.vstack([np.hstack([low.slopes(xg, N) / p.L01, zeros]),
                   np.hstack([zeros, up.slopes(xg, N, upper_first) / p.L02])])
    c_el = np.concatenate([p.E * design.area(p, s1) * wg * p.L01,
                           p.E * design.area(p, p.L01 + s2) * wg * p.L02])

    xi = np.linspace(0.0, 1.0, n_xi)
    zx = np.zeros((n_xi, N))
    probes = {
        "station": np.hstack([end, np.zeros(N)]),
        "upper": np.hstack([np.zeros(N), end2]),
        "counterweight": np.hstack([end, end2]),
    }
    if p.m_e > 0.0:
        probes["climber"] = climber_row(p, N, upper_first, basis)
    fields = {"lower": np.hstack([low.values(xi, N), zx]),
              "upper": np.hstack([zx, up.values(xi, N, upper_first)])}
    names = [f"a{i}" for i in range(1, N + 1)] + [f"b{j}" for j in range(upper_first, upper_first + N)]
    return Model(params=p, method="assumed_modes", coord_names=names,
                 w=np.concatenate(w), r0=np.concatenate(r0), J=np.vstack(rows),
                 inertial=np.concatenate(inertial), c_el=c_el, D=D, probes=probes, fields=fields, xi=xi,
                 wa=np.concatenate(wa))


def climber_row(p: Params, N: int, upper_first: int = 1, basis: str = "sine") -> np.ndarray:
    """Row of J for the climber at material coordinate d_e: lower ribbon, or station + upper ribbon."""
    low, up = segments(p, basis)
    if p.d_e <= p.L01:
        return np.hstack([low.values(p.d_e / p.L01, N)[0], np.zeros(N)])
    return np.hstack([low.end_values(N), up.values((p.d_e - p.L01) / p.L02, N, upper_first)[0]])


def segments(p: Params, basis: str = "sine") -> tuple[bases.SegmentBasis, bases.SegmentBasis]:
    """The family ``basis`` on the lower and upper segments (:func:`sepipe.physics.discretization.bases.segments`), given the
    reference radii (m) of the ground R, the station R + (1 + eps0) L01 and the counterweight R + (1 + eps0) L0."""
    one = 1.0 + p.eps0
    return bases.segments(basis, p.R, p.R + p.L01 * one, p.R + p.L0 * one)
