"""The ribbon in the equatorial plane (and out of it): radial, along-track and out-of-plane displacements.

Derivation: docs/derivation.md, section 11, eqs. (P1)-(P5). A :class:`PlanarModel` is built on any
longitudinal :class:`~sepipe.physics.discretization.model.Model` (assumed modes or FEM) and uses its basis for every
component, so the mass points, the elastic samples and the mass matrix ``M`` are the longitudinal ones:

    X_p = r0_p + J_p qx,   Y_p = J_p qy,   Z_p = J_p qz                                       (P1)
    (a, b, c)_e = (1 + eps0 + D_e qx, D_e qy, D_e qz),  lambda_e = |(a, b, c)_e|,  N_e = c_e (lambda_e - 1)

and Lagrange's equations (P3) in the rotating frame are, per component,

    M qddot = Q(q) + 2 Omega M [qydot; -qxdot; 0],
    Q = J^T [w g(X, Y, Z) + wa P(X, Y, Z, t)] - D^T [N (a, b, c) / lambda],  g = Omega^2 (X, Y, 0) - mu r / |r|^3 (+ ...),

g the body force of :func:`sepipe.physics.forces.accel3`, P the surface force per unit area (sunlight's pressure,
:func:`sepipe.physics.forces.pressure3`, 0 unless on) on the area weights wa of the base model.

``q = [qx; qy]`` (``out_of_plane=False``) or ``[qx; qy; qz]``, in m. With ``qy = qz = 0`` the forces are the
longitudinal ones exactly; ``constrain_lateral=True`` holds ``y = z = 0`` (the along-track constraint force then
takes the Coriolis force, as the radial-only model of the thesis implicitly does), and the model is the
longitudinal one. SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .. import forces
from ..discretization.model import Model

COMPONENTS = ("x", "y", "z")


@dataclass
class PlanarModel:
    """The longitudinal ``base`` with along-track (and, if ``out_of_plane``, out-of-plane) fields (P1)."""

    base: Model
    out_of_plane: bool = False
    constrain_lateral: bool = False
    _solve: object = field(init=False, repr=False)

    def __post_init__(self):
        M = self.base.M
        if sp.issparse(M):
            lu = spla.splu(sp.csc_matrix(M))
            self._solve = lu.solve
        else:
            cho = sla.cho_factor(M)
            self._solve = lambda B: sla.cho_solve(cho, B)

    # --- sizes and layout ---------------------------------------------------------------------------------
    @property
    def params(self):
        return self.base.params

    @property
    def n_fields(self) -> int:
        """Number of displacement components (2 in-plane, 3 with the out-of-plane field)."""
        return 3 if self.out_of_plane else 2

    @property
    def n(self) -> int:
        """Number of generalized coordinates, ``n_fields * base.n``."""
        return self.n_fields * self.base.n

    @property
    def sparse(self) -> bool:
        return self.base.sparse

    @property
    def coord_names(self) -> list[str]:
        return [f"{c}_{name}" for c in COMPONENTS[:self.n_fields] for name in self.base.coord_names]

    def split(self, q) -> list[np.ndarray]:
        """[qx, qy(, qz)] views of a planar coordinate vector (each ``base.n``)."""
        nb = self.base.n
        return [q[k * nb:(k + 1) * nb] for k in range(self.n_fields)]

    def embed(self, qx) -> np.ndarray:
        """The planar vector of a longitudinal state (``qy = qz = 0``)."""
        q = np.zeros(self.n)
        q[:self.base.n] = qx
        return q

    # --- kinematics -----------------------------------------------------------------------------------------
    def positions(self, q) -> np.ndarray:
        """Positions (X, Y, Z) of all mass points, shape (3, P) (m); Z = 0 in-plane."""
        m = self.base
        f = self.split(q)
        X = m.r0 + m.J @ f[0]
        Y = m.J @ f[1]
        Z = m.J @ f[2] if self.out_of_plane else np.zeros_like(X)
        return np.array([X, Y, Z])

    def velocities(self, qdot) -> np.ndarray:
        """Velocities in the rotating frame of all mass points, shape (3, P) (m/s)."""
        m = self.base
        f = self.split(qdot)
        V = [m.J @ f[0], m.J @ f[1]]
        V.append(m.J @ f[2] if self.out_of_plane else np.zeros(m.w.size))
        return np.array(V)

    def stretch(self, q) -> np.ndarray:
        """Stretch vectors (a, b, c) at the elastic samples, shape (3, E) (-)."""
        m = self.base
        f = self.split(q)
        a = 1.0 + self.params.eps0 + m.D @ f[0]
        b = m.D @ f[1]
        c = m.D @ f[2] if self.out_of_plane else np.zeros_like(a)
        return np.array([a, b, c])

    # --- forces and the equations of motion (P3) --------------------------------------------------------
    def body_accelerations(self, r, t: float = 0.0) -> np.ndarray:
        """The body force per unit mass (:func:`sepipe.physics.forces.accel3`: gravity, centrifugal, ...) at
        positions r (3, P) (m/s^2)."""
        return forces.accel3_v(np.ascontiguousarray(r, dtype=float), t, self.params.field)

    def tensions(self, q) -> np.ndarray:
        """Axial force N_e = c_e (lambda_e - 1) at the elastic samples (N)."""
        lam = np.sqrt(np.sum(self.stretch(q) ** 2, axis=0))
        return self.base.c_el * (lam - 1.0)

    def generalized_force(self, q, t: float = 0.0) -> np.ndarray:
        """Q(q, t) (N per unit q): gravity, centrifugal, the environment's and elastic forces at time t (s), (P3)
        without inertia; -dV/dq without the time-dependent ones."""
        m = self.base
        r = self.positions(q)
        f = forces.loads3(m.w, m.wa, np.ascontiguousarray(r, dtype=float), t, self.params.field)
        s = self.stretch(q)
        lam = np.sqrt(np.sum(s * s, axis=0))
        t = m.c_el * (lam - 1.0) / lam * s  # N (a, b, c) / lambda
        return np.concatenate([m.J.T @ f[k] - m.D.T @ t[k] for k in range(self.n_fields)])

    def solve_mass(self, B) -> np.ndarray:
        """M^-1 applied to each component of ``B`` (planar vector)."""
        nb = self.base.n
        B = np.asarray(B, dtype=float).reshape(self.n_fields, nb).T
        return np.asarray(self._solve(B)).T.ravel()

    def coriolis(self, qdot) -> np.ndarray:
        """Coriolis acceleration of the coordinates, 2 Omega [qydot; -qxdot; 0] (= M^-1 of (P3)'s G term)."""
        f = self.split(qdot)
        out = [2.0 * self.params.Omega * f[1], -2.0 * self.params.Omega * f[0]]
        if self.out_of_plane:
            out.append(np.zeros_like(f[0]))
        return np.concatenate(out)

    def acceleration(self, q, qdot, t: float = 0.0) -> np.ndarray:
        """qddot of the free ribbon (P3) at time t (s); with ``constrain_lateral`` the y and z accelerations are
        held at 0."""
        a = self.solve_mass(self.generalized_force(q, t)) + self.coriolis(qdot)
        if self.constrain_lateral:
            a[self.base.n:] = 0.0
        return a

    def rhs(self, t, y):
        """f(t, y) for y = (q, qdot)."""
        n = self.n
        return np.concatenate([y[n:], self.acceleration(y[:n], y[n:], t)])

    # --- integrals of the motion ------------------------------------------------------------------------
    def potential(self, q) -> float:
        """V(q) - V(0) (J, P2), from differences so that no large terms cancel (P4)."""
        m, p = self.base, self.params
        r = self.positions(q)
        v_body = forces.potential3_change_v(m.r0, r[0] - m.r0, r[1], r[2], 0.0, p.field)
        s = self.stretch(q)
        a0 = 1.0 + p.eps0
        da = s[0] - a0
        dlam = (2.0 * a0 * da + da**2 + s[1] ** 2 + s[2] ** 2) / (np.sqrt(np.sum(s * s, axis=0)) + a0)
        v_el = 0.5 * np.sum(m.c_el * dlam * (dlam + 2.0 * p.eps0))
        return float(np.sum(m.w * v_body) + v_el)

    def kinetic(self, qdot) -> float:
        """Relative kinetic energy 1/2 sum_components qdot^T M qdot (J)."""
        M = self.base.M
        return float(sum(0.5 * f @ (M @ f) for f in self.split(qdot)))

    def energy(self, q, qdot) -> float:
        """Jacobi integral (P4): T_rel + V(q) - V(0) (J), conserved in free motion."""
        return self.kinetic(qdot) + self.potential(q)

    def angular_momentum(self, q, qdot) -> float:
        """H about the Earth's axis in the inertial frame (P5), ribbon and its point masses (kg m^2/s)."""
        m = self.base
        sel = m.inertial
        r, v = self.positions(q)[:, sel], self.velocities(qdot)[:, sel]
        w = m.w[sel]
        return float(np.sum(w * (r[0] * v[1] - r[1] * v[0])) + self.params.Omega * np.sum(w * (r[0]**2 + r[1]**2)))

    def anchor_force(self, q, qdot, qddot=None) -> np.ndarray:
        """Force (3,) the anchor exerts on the ribbon, sum_p w_p A_p (N, P5); its torque is R * F_y."""
        if qddot is None:
            qddot = self.acceleration(q, qdot)
        m, p = self.base, self.params
        sel = m.inertial
        r = self.positions(q)
        A = -m.w * self.body_accelerations(r)  # every point feels gravity
        v, a = self.velocities(qdot), self.velocities(qddot)
        A[:, sel] += m.w[sel] * (a[:, sel] + 2.0 * p.Omega * np.array([-v[1], v[0], np.zeros_like(v[0])])[:, sel])
        return A.sum(axis=1)
