"""Discretized model: the energy of chapter 3 written once for any linear basis.

Every discretization (assumed modes, finite elements) reduces the continuum to

* mass points p (ribbon quadrature points, station, counterweight, climber) with mass w_p (kg) whose
  radius is affine in the generalized coordinates, r_p = r0_p + J_p . q (m), eqs. (3.6)-(3.10);
* area weights wa_p = quadrature weight x ribbon width (m^2) of the same points, 0 for point masses: the
  surface force (sunlight's pressure, N/m^2, :func:`sepipe.physics.forces.pressure_radial`) acts on them;
* elastic sample points e with weight c_e = E A(s_e) ds_e (N m) and strain eps_e = eps0 + D_e . q,
  eq. (3.27)-(3.29).

The energies then are (SI, rotating frame, radial motion only)

    T      = 1/2 qdot^T M qdot,                    M = J_in^T diag(w_in) J_in         (3.16)-(3.21)
    V_grav = sum_p w_p (-mu / r_p),                                                   (3.22)-(3.26)
    V_cent = sum_p w_p (-1/2 Omega^2 r_p^2),   the Omega r j part of (3.11)-(3.15)
    V_el   = 1/2 sum_e c_e eps_e^2 = 1/2 q^T K q + g^T q + const,                     (3.27)

and Lagrange's equations (3.31)-(3.32) give  M qddot = Q(q) = J^T [w f(r) + wa P(r, t)] - g - K q, with the body
force per unit mass f(r) = Omega^2 r - mu/r^2 (+ any force of :mod:`sepipe.physics.forces` that the case switches
on) and the surface force per unit area P (0 unless sunlight's pressure is on; not conservative, so it has no
term in V: the energy changes by its work).
``J_in`` holds the rows of the points that carry radial inertia: all of them except the climber when its
inertia is switched off, as in the thesis (eq. 3.11 gives the climber no radial velocity).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from .. import forces
from ..params import Params


@dataclass
class Model:
    """Mass points, elastic samples and output probes of one discretization (SI units)."""

    params: Params
    method: str
    coord_names: list[str]
    w: np.ndarray  # (P,) kg
    r0: np.ndarray  # (P,) m
    J: np.ndarray | sp.csr_matrix  # (P, n)
    inertial: np.ndarray  # (P,) bool
    c_el: np.ndarray  # (E,) N m
    D: np.ndarray | sp.csr_matrix  # (E, n) 1/m
    probes: dict[str, np.ndarray]  # name -> (n,) row: displacement of a named point (m per unit q)
    fields: dict[str, np.ndarray]  # "lower"/"upper" -> (n_xi, n) displacement along xi
    xi: np.ndarray
    wa: np.ndarray | None = None  # (P,) m^2, area weights of the surface force; None: zeros (point masses only)
    M: np.ndarray | sp.csc_matrix = field(init=False)
    K: np.ndarray | sp.csc_matrix = field(init=False)
    g_el: np.ndarray = field(init=False)

    def __post_init__(self):
        self.wa = np.zeros(self.w.size) if self.wa is None else np.asarray(self.wa, dtype=float)
        if self.wa.shape != self.w.shape:
            raise ValueError(f"wa: one area weight per mass point ({self.w.size}), got {self.wa.shape}")
        Jin = self.J[self.inertial]
        self.M = _gram(Jin, self.w[self.inertial])
        self.K = _gram(self.D, self.c_el)
        self.g_el = np.asarray(self.D.T @ (self.c_el * self.params.eps0)).ravel()

    @property
    def n(self) -> int:
        """Number of generalized coordinates."""
        return self.J.shape[1]

    @property
    def sparse(self) -> bool:
        return sp.issparse(self.J)

    def radii(self, q):
        """Radii r_p of all mass points (m)."""
        return self.r0 + self.J @ q

    @property
    def field(self) -> np.ndarray:
        """The body-force field ``fp`` of the case (:mod:`sepipe.physics.forces`)."""
        return self.params.field

    def generalized_force(self, q, t: float = 0.0):
        """Q(q) = -dV/dq (N per unit q), the one nonlinear function of the model."""
        r = self.radii(q)
        f = forces.radial_loads(self.w, self.wa, r, t, self.field)
        return self.J.T @ f - self.g_el - self.K @ q

    def surface_power(self, q, qdot, t: float = 0.0) -> float:
        """The surface force's power sum_p wa_p P(r_p, t) rdot_p (W): what the energy changes by."""
        if self.field[forces.SRP] == 0.0:
            return 0.0
        return float(np.sum(self.wa * forces.pressure_radial_v(self.radii(q), t, self.field) * (self.J @ qdot)))

    def stiffness(self, q, t: float = 0.0):
        """Hessian of the potential, H(q) = K - J^T diag(w df/dr) J (N/m), df/dr = Omega^2 + 2 mu / r^3 (+ ...)."""
        r = self.radii(q)
        return self.K - _gram(self.J, self.w * forces.radial_gradient_v(r, t, self.field))

    def potential(self, q, t: float = 0.0):
        """V(q) - V(0) (J), evaluated from dr = J q so that no large terms cancel."""
        dr = self.J @ q
        r = self.r0 + dr
        v_body = np.sum(self.w * dr * forces.potential_slope_v(self.r0, r, t, self.field))
        v_el = 0.5 * q @ (self.K @ q) + self.g_el @ q
        return float(v_body + v_el)

    def energy(self, q, qdot, t: float = 0.0):
        """Rotating-frame energy T + V(q, t) - V(0, t) (J): a constant of the motion when no force depends on
        time; with the tides it changes by the work of their explicit time dependence (:meth:`potential_rate`)."""
        return 0.5 * qdot @ (self.M @ qdot) + self.potential(q, t)

    def potential_rate(self, q, t: float, h: float = 10.0):
        """d/dt [V(q, t) - V(0, t)] at fixed q (W), by a central difference over +-h s (the tides' periods are
        hours: its error is (omega h)^2 / 6, below 1e-6). Zero when no force depends on time."""
        return (self.potential(q, t + h) - self.potential(q, t - h)) / (2.0 * h)


def _gram(A, weights):
    """A^T diag(weights) A for dense or sparse A."""
    if sp.issparse(A):
        return (A.T @ sp.diags(weights) @ A).tocsc()
    return (A.T * weights) @ A


def gauss_points(a: float, b: float, n_panels: int, order: int):
    """Composite Gauss-Legendre nodes and weights on [a, b]."""
    x, wq = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(a, b, n_panels + 1)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    nodes = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weights = (half[:, None] * wq[None, :]).ravel()
    return nodes, weights
