"""Climbers moving along the planar ribbon: the Coriolis force of a climb, drive force, energy and angular
momentum (docs/derivation.md, section 11, eqs. P10-P14).

The ribbon is a :class:`~sepipe.physics.planar.model.PlanarModel` built without the climbers; climber c (mass m_c, kg)
moves along the unstretched coordinate with the prescribed s_c(t) of a :class:`~sepipe.physics.transit.profile.Transit`.
With the rows j, j', j'' of the discretization (:class:`~sepipe.physics.transit.climbers.Rows`) at s_c,

    r_c = (R + (1 + eps0) s_c + j.qx, j.qy, j.qz),   r_S = (1 + eps0 + j'.qx, j'.qy, j'.qz)          (P10)
    rdot_c = (j.qxdot, j.qydot, j.qzdot) + s' r_S,   rddot_c = (j.qxddot, ...) + a_c,
    a_c = 2 s' (j'.qdot) + s'^2 (j''.q) + s'' r_S                                                 (P11)

and Lagrange's equations for q with s_c(t) prescribed are, for every component (M_t = M + sum_c m_c j j^T),

    M_t qddot = Q(q) + sum_c m_c j [g(r_c) - a_c - 2 Omega e_z x (s' r_S)] + 2 Omega M_t [qydot; -qxdot; 0]    (P12)

g = Omega^2 (X, Y, 0) - mu r / |r|^3. The Coriolis force of the climber's own motion along the ribbon,
-2 m Omega e_z x (s' r_S), pushes an ascending climber's ribbon west (-y). The drive's generalized force and
power are G_c = m_c r_S . (rddot_c + 2 Omega e_z x rdot_c - g(r_c)) and P_c = G_c s' (P13); the Jacobi integral
of ribbon and climbers changes by the drive work, and the angular momentum (P5) with the climbers' terms by
the anchor's torque (P14). Where j' jumps (kinks) the momentum is continuous and qdot jumps by
-M_t^-1 sum_c m_c j s' Delta r_S. SI units.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from .. import forces
from ..transit.climbers import Rows, TransitSystem
from .model import PlanarModel
from ..transit.profile import Transit


class PlanarTransitSystem:
    """Planar ribbon ``pm`` (no climber mass) + climbers of mass ``masses`` (kg) on the ``transits`` (P10-P14).

    Has the interface :func:`sepipe.physics.transit.solve.simulate` uses (``model``, ``rows``, ``transits``,
    ``m``, ``segments``, ``evaluate``, ``kinematics``, ``jump``, ``energy``)."""

    def __init__(self, pm: PlanarModel, rows: Rows, transits: list[Transit], masses):
        # the longitudinal system checks masses and ranges and factorizes M (Woodbury with M^-1)
        self._lon = TransitSystem(pm.base, rows, transits, masses)
        self.model, self.rows, self.transits, self.m = pm, rows, self._lon.transits, self._lon.m
        p = pm.params
        self.one, self.Om = 1.0 + p.eps0, p.Omega
        if pm.base.sparse:
            raise ValueError("pm: the planar transit needs a dense (assumed-modes) ribbon for now "
                             "(model.method=assumed_modes)")
        self.Minv = sla.cho_solve(sla.cho_factor(pm.base.M), np.eye(pm.base.n))
        self._jet = rows.jet
        if rows.family is not None:  # the compiled rows (equal to rows.jet to 1e-13, tests/test_transit_compiled)
            from ..transit import kernels as tk

            basis, N, first = rows.family
            packed = tk.pack_rows(basis, N, first, (p.R + p.L01 * self.one) / p.R)
            self._jet = lambda s, seg: tk.jet(float(s), int(seg), *packed, p.L01, p.L02)

    @property
    def compiled_path(self):
        """The compiled interval solver (:class:`sepipe.physics.planar.solve.CyrkPlanar`) for assumed modes."""
        if self.rows.family is None:
            return None
        from .solve import CyrkPlanar

        return CyrkPlanar

    def profile(self, t):
        return self._lon.profile(t)

    def segments(self, t):
        return self._lon.segments(t)

    # --- kinematics (P10-P11) ----------------------------------------------------------------------------
    def kinematics(self, t, q, qdot, segs):
        """Per climber: rows J (nb, k), positions r (3, k), r_S (3, k), velocities rdot (3, k), transport
        accelerations a_c (3, k), speeds s' (k,)."""
        s, v, acc = self.profile(t)
        jets = [self._jet(si, g) for si, g in zip(s, segs)]
        Jc = np.column_stack([jt[0] for jt in jets])
        dJ = np.column_stack([jt[1] for jt in jets])
        ddJ = np.column_stack([jt[2] for jt in jets])
        pm = self.model
        fq, fv = pm.split(q), pm.split(qdot)
        nf = pm.n_fields
        r = np.zeros((3, s.size)); rS = np.zeros((3, s.size)); rdot = np.zeros((3, s.size))
        a = np.zeros((3, s.size))
        for k in range(nf):
            r[k] = Jc.T @ fq[k]
            rS[k] = dJ.T @ fq[k]
            rdot[k] = Jc.T @ fv[k]
            a[k] = 2.0 * v * (dJ.T @ fv[k]) + v**2 * (ddJ.T @ fq[k])
        r[0] += pm.params.R + self.one * s
        rS[0] += self.one
        rdot += v * rS
        a += acc * rS
        return Jc, r, rS, rdot, a, v

    def _inverse(self, Jc, B):
        """(M + Jc diag(m) Jc^T)^-1 applied to each column of B (nb, j), by Woodbury."""
        X, Z = self.Minv @ B, self.Minv @ Jc
        S = np.diag(1.0 / self.m) + Jc.T @ Z
        return X - Z @ np.linalg.solve(S, Jc.T @ X)

    def _coriolis(self, w):
        """2 Omega e_z x w for vectors w (3, k)."""
        return 2.0 * self.Om * np.array([-w[1], w[0], np.zeros_like(w[0])])

    def _dynamics(self, t, q, qdot, segs):
        """qddot (P12) and, per climber, the acceleration demand rddot + 2 Omega e_z x rdot - g (3, k), r_S,
        the speed s' and the position r_c."""
        pm = self.model
        Jc, r, rS, rdot, a, v = self.kinematics(t, q, qdot, segs)
        g = pm.body_accelerations(r, t)
        f = self.m * (g - a - self._coriolis(v * rS))  # (3, k)
        nf, nb = pm.n_fields, pm.base.n
        Q = pm.generalized_force(q, t).reshape(nf, nb).T + Jc @ f[:nf].T  # (nb, nf)
        qddot = self._inverse(Jc, Q).T.ravel() + pm.coriolis(qdot)
        acc = np.zeros((3, self.m.size))
        for k, fk in enumerate(pm.split(qddot)):
            acc[k] = Jc.T @ fk
        acc += a + self._coriolis(rdot) - g  # rddot + 2 Omega x rdot - g
        return qddot, acc, rS, v, r

    def evaluate(self, t, q, qdot, segs):
        """qddot (P12), the drive's generalized force G_c (N, P13) and power P_c (W), each (k,)."""
        qddot, acc, rS, v, _ = self._dynamics(t, q, qdot, segs)
        G = self.m * np.sum(rS * acc, axis=0)
        return qddot, G, G * v

    def sample(self, t, q, qdot, segs):
        """Drive force along the ribbon F_c = G_c / |r_S| (N), power P_c (W) and radius |r_c| (m), each (k,)."""
        _, acc, rS, v, r = self._dynamics(t, q, qdot, segs)
        G = self.m * np.sum(rS * acc, axis=0)
        return G / np.sqrt(np.sum(rS * rS, axis=0)), G * v, np.sqrt(np.sum(r * r, axis=0))

    def rhs(self, t, y, segs=None):
        n = self.model.n
        segs = self.segments(t) if segs is None else segs
        return np.concatenate([y[n:2 * n], self.evaluate(t, y[:n], y[n:2 * n], segs)[0]])

    # --- integrals (P13-P14) -------------------------------------------------------------------------------
    def climber_energy_vectors(self, r, rdot):
        """sum_c m_c (|rdot_c|^2 / 2 + U(r_c) - U(r0(start_c))) (J), U = -mu/|r| - Omega^2 (X^2 + Y^2) / 2."""
        r_ref = self.model.params.R + self.one * np.array([tr.start_m for tr in self.transits])
        dU = forces.potential3_change_v(r_ref, r[0] - r_ref, r[1], r[2], 0.0, self.model.params.field)
        return float(np.sum(self.m * (0.5 * np.sum(rdot * rdot, axis=0) + dU)))

    def energy(self, t, q, qdot, segs):
        """Jacobi integral of ribbon and climbers (J); E - E(0) = sum_c W_c (P13)."""
        _, r, _, rdot, _, _ = self.kinematics(t, q, qdot, segs)
        return self.model.energy(q, qdot) + self.climber_energy_vectors(r, rdot)

    def angular_momentum(self, t, q, qdot, segs):
        """H of ribbon and climbers about the Earth's axis, inertial frame (kg m^2/s, P5)."""
        _, r, _, rdot, _, _ = self.kinematics(t, q, qdot, segs)
        Hc = np.sum(self.m * (r[0] * rdot[1] - r[1] * rdot[0] + self.Om * (r[0]**2 + r[1]**2)))
        return self.model.angular_momentum(q, qdot) + float(Hc)

    def climber_angular_momentum(self, t, q, qdot, segs) -> np.ndarray:
        """H_c (k,) of each climber (kg m^2/s)."""
        _, r, _, rdot, _, _ = self.kinematics(t, q, qdot, segs)
        return self.m * (r[0] * rdot[1] - r[1] * rdot[0] + self.Om * (r[0]**2 + r[1]**2))

    def anchor_force(self, t, q, qdot, segs) -> np.ndarray:
        """Force (3,) the anchor exerts on ribbon and climbers (N); its torque about the axis is R F_y (P14)."""
        qddot, acc, _, _, _ = self._dynamics(t, q, qdot, segs)
        return self.model.anchor_force(q, qdot, qddot) + (self.m * acc).sum(axis=1)

    def jump(self, t, q, qdot, old, new):
        """qdot after the climbers pass kinks (pieces old -> new): momentum continuity. Returns the new qdot
        and the kinetic-energy change per climber (J), which is drive work."""
        segs, dW = list(old), np.zeros(self.m.size)
        pm = self.model
        for c in [c for c in range(self.m.size) if old[c] != new[c]]:
            e0 = self.energy(t, q, qdot, segs)
            _, _, rS_old, _, _, v = self.kinematics(t, q, qdot, segs)
            segs[c] = new[c]
            Jc, _, rS_new, _, _, _ = self.kinematics(t, q, qdot, segs)
            d = self.m[c] * v[c] * (rS_new[:, c] - rS_old[:, c])  # (3,)
            B = np.outer(Jc[:, c], d[:pm.n_fields])  # (nb, nf)
            qdot = qdot - self._inverse(Jc, B).T.ravel()
            dW[c] = self.energy(t, q, qdot, segs) - e0
        return qdot, dW

    def parked(self, positions, segs=None) -> PlanarModel:
        """The planar ribbon with the climbers held at ``positions`` (m) as point masses (with inertia)."""
        base = self._lon.parked(positions, segs)
        return PlanarModel(base, out_of_plane=self.model.out_of_plane)

