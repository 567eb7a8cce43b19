"""Climbers moving along the ribbon with a prescribed s_c(t): equations of motion, drive force and energy.

Derivation: docs/derivation.md, section 9 ("Moving climbers"), eqs. (MC1)-(MC12). The ribbon is a
:class:`~sepipe.physics.discretization.model.Model` built **without** the climber point mass; each climber c (mass m_c, kg)
has the radius r_c = r0(s_c) + j(s_c) . q, r0(s) = R + (1 + eps0) s (MC2), with j(s) the J row of the
discretization at the material coordinate s (:class:`Rows`). Lagrange's equations with s_c(t) prescribed,

    (M + sum_c m_c j_c j_c^T) qddot = Q(q) + sum_c m_c j_c [f(r_c) - a_c],                            (MC6)
    a_c = 2 s' j'.qdot + s'^2 j''.q + b_c s'',   b_c = (1 + eps0) + j'.q,  f(r) = Omega^2 r - mu / r^2,

the drive force F_c = m_c (rddot_c - f(r_c)) (N, radial = along the ribbon, MC8), its power P_c = F_c b_c s'
(W, MC9) and dE/dt = sum_c P_c for the rotating-frame energy E (MC10-MC11). Where j' jumps (the station for
assumed modes, every node for FEM) the momentum is continuous and qdot jumps (MC12);
:func:`sepipe.physics.transit.solve.simulate` splits the integration there and at the profile's breakpoints.
SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.polynomial import legendre as npleg

from ..discretization import bases, fem
from .. import forces
from ..discretization.model import Model
from ..params import Params
from .profile import Transit


# --- rows j(s), j'(s), j''(s) of the discretization ----------------------------------------------------

@lru_cache(maxsize=None)
def _legendre_curvature_coefficients(n_modes: int, first: int) -> np.ndarray:
    """Legendre-series coefficients (rows: degree, columns: function) of d^2 psi_k / d xi^2 as a function of
    x = 2 xi - 1: psi_k' = sqrt(2 (2k-1)) P_{k-1}(x), so psi_k'' = 2 sqrt(2 (2k-1)) P'_{k-1}(x); psi_1'' = 0."""
    top = first + n_modes - 1
    C = np.zeros((max(top, 1), n_modes))
    for col, k in enumerate(range(first, first + n_modes)):
        if k >= 2:
            d = npleg.legder(np.eye(k)[k - 1])
            C[:d.size, col] = 2.0 * np.sqrt(2.0 * (2 * k - 1)) * d
    return C


def _legendre_curvatures(xi, n_modes: int, first: int = 1):
    """d^2 psi_i / d xi^2 of :func:`sepipe.physics.discretization.bases.legendre_values`, shape (len(xi), N) (-)."""
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    return np.atleast_2d(npleg.legval(2.0 * xi - 1.0, _legendre_curvature_coefficients(n_modes, first)).T)


def _curvature_function(basis: str, lower: bool, radius_ratio: float):
    """d^2 phi / d xi^2 for family ``basis`` on one segment (the second derivative bases.py does not give)."""
    if basis == "sine":
        def curv(xi, n, first=1):
            k = (np.arange(first, first + n) - 0.5) * np.pi
            return -bases.sine_values(xi, n, first) * k**2
        return curv
    if basis == "legendre" or (basis == "legendre_log" and not lower):
        return _legendre_curvatures
    if basis == "legendre_log":
        eta, deta = bases.log_radius_map(radius_ratio)
        beta = radius_ratio - 1.0

        def curv(xi, n, first=1):
            xi = np.atleast_1d(np.asarray(xi, dtype=float))
            e1 = deta(xi)
            e2 = -e1 * beta / (1.0 + beta * xi)  # d^2 eta / d xi^2
            return (_legendre_curvatures(eta(xi), n, first) * e1[:, None]**2
                    + bases.legendre_slopes(eta(xi), n, first) * e2[:, None])
        return curv
    raise ValueError(f"model.basis: must be one of {', '.join(bases.FAMILIES)} (got {basis!r})")


@dataclass
class Rows:
    """j(s), j'(s), j''(s) of a discretization (eq. MC2-MC3): ``jet(s, seg)`` -> three (n,) arrays (1, 1/m,
    1/m^2 per unit q); ``segment(s)`` -> index of the smooth piece containing s; ``kinks`` (m): the
    material coordinates where j' jumps (pieces meet). At a kink ``seg`` says which side is meant."""

    n: int
    kinks: np.ndarray
    segment: callable
    jet: callable
    family: tuple | None = None  # (basis, N, upper_first) of assumed modes: the compiled path packs these


def assumed_modes_rows(p: Params, n_modes: int, upper_first: int = 1, basis: str = "sine") -> Rows:
    """Rows of :func:`sepipe.physics.discretization.assumed_modes.build` (same family, N and upper_first) at any s in [0, L0].

    Piece 0 is the lower ribbon (s <= L01), piece 1 the upper ribbon: station row + upper field, eq. (3.9).
    """
    N = n_modes
    one = 1.0 + p.eps0
    r_g, r_s, r_c = p.R, p.R + p.L01 * one, p.R + p.L0 * one
    low, up = bases.segments(basis, r_g, r_s, r_c)
    c_low = _curvature_function(basis, True, r_s / r_g)
    c_up = _curvature_function(basis, False, r_c / r_s)
    end = low.end_values(N)
    z = np.zeros(N)

    def jet(s, seg):
        if seg == 0:
            xi = s / p.L01
            return (np.concatenate([low.values(xi, N)[0], z]), np.concatenate([low.slopes(xi, N)[0] / p.L01, z]),
                    np.concatenate([c_low(xi, N)[0] / p.L01**2, z]))
        xi = (s - p.L01) / p.L02
        return (np.concatenate([end, up.values(xi, N, upper_first)[0]]),
                np.concatenate([z, up.slopes(xi, N, upper_first)[0] / p.L02]),
                np.concatenate([z, c_up(xi, N, upper_first)[0] / p.L02**2]))

    return Rows(n=2 * N, kinks=np.array([p.L01]), segment=lambda s: int(s > p.L01), jet=jet,
                family=(basis, N, upper_first))


def fem_rows(p: Params, n_elements: int) -> Rows:
    """Rows of :func:`sepipe.physics.discretization.fem.build`: linear hats, piece k = element k, j'' = 0 inside elements."""
    grid = fem.nodes(p, n_elements)
    n = grid.size - 1

    def segment(s):
        return int(np.clip(np.searchsorted(grid, s, side="right") - 1, 0, grid.size - 2))

    def jet(s, k):
        h = grid[k + 1] - grid[k]
        t = (s - grid[k]) / h
        j, dj = np.zeros(n + 1), np.zeros(n + 1)
        j[k], j[k + 1] = 1.0 - t, t
        dj[k], dj[k + 1] = -1.0 / h, 1.0 / h
        return j[1:], dj[1:], np.zeros(n)  # node 0 is clamped

    return Rows(n=n, kinks=grid[1:-1].copy(), segment=segment, jet=jet)


def rows_for(model: Model, basis: str = "sine") -> Rows:
    """The :class:`Rows` of ``model`` (``basis``: the family it was built with, assumed modes only).

    Raises ValueError if the rows do not reproduce the model's output fields (e.g. a wrong ``basis``).
    """
    p = model.params
    if model.method == "fem":
        rows = fem_rows(p, model.n // 2)
    else:
        first = int(model.coord_names[model.n // 2][1:])
        rows = assumed_modes_rows(p, model.n // 2, first, basis)
    for name, s in (("lower", model.xi * p.L01), ("upper", p.L01 + model.xi * p.L02)):
        J = np.array([rows.jet(x, rows.segment(x))[0] for x in s])
        if name == "upper":
            J = J - model.probes["station"][None, :]
        if not np.allclose(J, np.asarray(model.fields[name]), rtol=0, atol=1e-12):
            raise ValueError(f"rows_for: the rows do not reproduce the model's {name} field (basis {basis!r}?)")
    return rows


# --- the equations of motion -----------------------------------------------------------------------------

class TransitSystem:
    """Ribbon ``model`` (no climber mass) + climbers of mass ``masses`` (kg) on the ``transits``, eqs. (MC6)-(MC9)."""

    def __init__(self, model: Model, rows: Rows, transits: list[Transit], masses):
        self.model, self.rows, self.transits = model, rows, list(transits)
        self.m = np.atleast_1d(np.asarray(masses, dtype=float))
        if self.m.size != len(self.transits) or not np.all(self.m > 0):
            raise ValueError("climber masses: one positive mass (kg) per transit")
        p = model.params
        L0 = p.L0
        for tr in self.transits:
            if not (0.0 <= min(tr.start_m, tr.end_m) and max(tr.start_m, tr.end_m) <= L0 * (1 + 1e-12)):
                raise ValueError(f"transit: start and end must lie in [0, {L0:g}] m, on the unstretched ribbon")
        self.one, self.fp = 1.0 + p.eps0, p.field
        if model.sparse:
            lu = spla.splu(model.M.tocsc())
            self.solve_M = lambda B: lu.solve(np.asarray(B))
        else:
            Minv = sla.cho_solve(sla.cho_factor(model.M), np.eye(model.n))  # n <= ~100: one mat-vec per call
            self.solve_M = lambda B: Minv @ B

    def profile(self, t):
        """Positions (m), speeds (m/s), accelerations (m/s^2) of all climbers at time t, each (k,)."""
        return tuple(np.array(x) for x in zip(*(tr.state(t) for tr in self.transits)))

    def segments(self, t):
        """Smooth piece of the rows each climber is on at time t."""
        return [self.rows.segment(s) for s in self.profile(t)[0]]

    def kinematics(self, t, q, qdot, segs):
        """Per climber: rows j (n, k), r_c (m), b_c (-), rdot_c (m/s), transport accel a_c (m/s^2), s' (m/s)."""
        s, v, acc = self.profile(t)
        jets = [self.rows.jet(si, g) for si, g in zip(s, segs)]
        Jc = np.column_stack([jt[0] for jt in jets])
        dJ = np.column_stack([jt[1] for jt in jets])
        ddJ = np.column_stack([jt[2] for jt in jets])
        r = self.model.params.R + self.one * s + Jc.T @ q  # (MC2)
        b = self.one + dJ.T @ q
        rdot = Jc.T @ qdot + b * v  # (MC3)
        a_tr = 2.0 * v * (dJ.T @ qdot) + v**2 * (ddJ.T @ q) + b * acc  # (MC5)
        return Jc, r, b, rdot, a_tr, v

    def _inverse_A(self, Jc, B):
        """(M + Jc diag(m) Jc^T)^-1 B by Woodbury, with M^-1 from the model's factorization."""
        X, Z = self.solve_M(B), self.solve_M(Jc)
        S = np.diag(1.0 / self.m) + Jc.T @ Z
        return X - Z @ np.linalg.solve(S, Jc.T @ X)

    def evaluate(self, t, q, qdot, segs):
        """qddot (n,) from (MC6), drive force F_c (N, MC8) and drive power P_c (W, MC9), each (k,)."""
        Jc, r, b, rdot, a_tr, v = self.kinematics(t, q, qdot, segs)
        f = forces.radial_v(r, t, self.fp)
        Q = self.model.generalized_force(q, t) + Jc @ (self.m * (f - a_tr))
        qddot = self._inverse_A(Jc, Q)
        F = self.m * (Jc.T @ qddot + a_tr - f)
        return qddot, F, F * b * v

    def sample(self, t, q, qdot, segs):
        """Drive force F_c (N), power P_c (W) and radius r_c (m) at one sample, each (k,)."""
        _, F, P = self.evaluate(t, q, qdot, segs)
        return F, P, self.kinematics(t, q, qdot, segs)[1]

    def rhs(self, t, y, segs=None):
        """f(t, y) for y = (q, qdot) (m, m/s): returns (qdot, qddot). ``segs``: pieces (default: at t)."""
        n = self.model.n
        segs = self.segments(t) if segs is None else segs
        return np.concatenate([y[n:], self.evaluate(t, y[:n], y[n:], segs)[0]])

    def energy(self, t, q, qdot, segs):
        """Rotating-frame energy E - const (J, MC10): ribbon T + V(q) - V(0), climbers' 1/2 m rdot^2 + m (U(r_c)
        - U(r0(start))), U(r) = -mu/r - Omega^2 r^2 / 2, differences formed without cancellation."""
        _, r, _, rdot, _, _ = self.kinematics(t, q, qdot, segs)
        return float(self.model.energy(q, qdot) + self.climber_energy(r, rdot, t))

    def climber_energy(self, r, rdot, t: float = 0.0):
        """sum_c m_c (rdot_c^2 / 2 + U(r_c) - U(r0(start_c))) (J) for radii r (m) and radial speeds (m/s), (k,)."""
        r_ref = self.model.params.R + self.one * np.array([tr.start_m for tr in self.transits])
        dU = (r - r_ref) * forces.potential_slope_v(r_ref, np.asarray(r, dtype=float), t, self.fp)
        return float(np.sum(self.m * (0.5 * rdot**2 + dU)))

    def parked(self, positions, segs=None) -> Model:
        """The ribbon with the climbers held at ``positions`` (m) as point masses (radial inertia included):
        its equilibrium is the quasi-static state of the transit (:func:`sepipe.physics.longitudinal.statics.solve_equilibrium`)."""
        m = self.model
        segs = [self.rows.segment(s) for s in positions] if segs is None else segs
        rows = np.array([self.rows.jet(s, g)[0] for s, g in zip(positions, segs)])
        J = sp.vstack([m.J, sp.csr_matrix(rows)]).tocsr() if m.sparse else np.vstack([m.J, rows])
        r0 = np.concatenate([m.r0, m.params.R + self.one * np.asarray(positions, dtype=float)])
        return replace(m, w=np.concatenate([m.w, self.m]), r0=r0, J=J,
                       inertial=np.concatenate([m.inertial, np.ones(len(rows), dtype=bool)]))

    def jump(self, t, q, qdot, old, new):
        """qdot after the climbers pass kinks at time t (pieces old -> new): momentum continuity (MC12).

        Returns the new qdot and the kinetic-energy change per climber (J), which is drive work."""
        segs, dW = list(old), np.zeros(self.m.size)
        for c in [c for c in range(self.m.size) if old[c] != new[c]]:
            e0 = self.energy(t, q, qdot, segs)
            _, _, b_old, _, _, v = self.kinematics(t, q, qdot, segs)
            segs[c] = new[c]
            Jc, _, b_new, _, _, _ = self.kinematics(t, q, qdot, segs)
            qdot = qdot - self._inverse_A(Jc, Jc[:, c] * self.m[c] * (b_new[c] - b_old[c]) * v[c])
            dW[c] = self.energy(t, q, qdot, segs) - e0
        return qdot, dW
