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

from dataclasses import replace

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .. import forces
from ..discretization.model import Model
from ..discretization.rows import Rows, assumed_modes_rows, fem_rows, rows_for  # noqa: F401 (re-exported)
from .profile import Transit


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
        return replace(m, w=np.concatenate([m.w, self.m]), wa=np.concatenate([m.wa, np.zeros(self.m.size)]), r0=r0, J=J,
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
