"""Moving climbers on a controlled ribbon (docs/derivation.md, 10, eqs. AC13-AC15): the transit equations (MC6)-(MC12)
of :mod:`sepipe.physics.transit.climbers` on the ribbon augmented by the actuator's displacement b of
:mod:`sepipe.physics.control.actuator`.

Augmented coordinates (AC13). The lifting r_p = r0_p + s_p b + J_p . q (AC1, AC1') is a discretization with one
more coordinate: J_aug = [J, s], no strain from b (D_aug = [D, 0]), so M_aug = J_aug,in^T diag(w) J_aug,in is
M_b of (AC2). A climber on the ribbon moves with b at the anchor (its row gains a 1) and not at the
counterweight (a 0); its row derivatives j', j'' gain a 0. (MC6)-(MC12) then hold unchanged for (q, b), with the
actuator's force F added to b's generalized force.

Held tension and law (AC14). With X = M_tot^-1 Q and z = M_tot^-1 e_b (M_tot = M_aug + sum m_c j j^T, Q the
forces of (MC6)), bddot = X_b + z_b F, so the tension the actuator carries at zero acceleration of b is
T_a = X_b / z_b and m_res = 1 / z_b. The law is (AC9) with an ideal sensor and the quasi-static reference
T_ref(t) in place of T_0: the tension the ribbon would have in equilibrium with the climbers where they are
(the operators know where their climbers are), so the actuator answers the oscillation and not the climbers'
weight (with T_0 it would pay out F / kappa, about 1.4e8 m per kN of weight change at the anchor's optimum):

    u = (T_a - T_ref(t) - kappa b) / C,   F = -T_a + C (clip(u) - bdot),                          (AC14)

i.e. F = -T_ref(t) - kappa b - C bdot while the clip is inactive. T_ref is tabulated per climber from parked
equilibria along its trip (superposed for several climbers).

Energy (AC15): the transit energy (MC10) of the augmented system changes by the drives' work plus the actuator's,
dE/dt = sum_c P_c + F bdot. SI units.
"""
from __future__ import annotations

import numpy as np

from .. import forces
from .actuator import STROKE_ZONE, ActuatorSystem
from ..transit.climbers import Rows, TransitSystem
from ..discretization.model import Model
from ..longitudinal.statics import solve_equilibrium

N_REFERENCE = 241  # parked positions per climber of the tabulated reference tension


def augmented_model(model: Model, shift: np.ndarray, site: str) -> Model:
    """``model`` with b as its last coordinate (AC13). Probes and fields give what b adds to them: absolute
    positions at the anchor (not the relative ``upper``), only the counterweight at the counterweight."""
    def adds(name):
        if site == "counterweight":
            return 1.0 if name == "counterweight" else 0.0
        return 0.0 if name in ("upper",) else 1.0

    probes = {k: np.append(v, adds(k)) for k, v in model.probes.items()}
    fields = {k: np.hstack([v, np.full((v.shape[0], 1), adds(k) if k == "lower" else 0.0)])
              for k, v in model.fields.items()}
    return Model(params=model.params, method=model.method, coord_names=[*model.coord_names, "b"], w=model.w, wa=model.wa,
                 r0=model.r0, J=np.hstack([np.asarray(model.J), shift[:, None]]), inertial=model.inertial,
                 c_el=model.c_el, D=np.hstack([np.asarray(model.D), np.zeros((model.D.shape[0], 1))]),
                 probes=probes, fields=fields, xi=model.xi)


def augmented_rows(rows: Rows, on_b: float, p=None) -> Rows:
    """Climber rows of the augmented model: j gains ``on_b`` (1 at the anchor, 0 at the counterweight), j' and
    j'' a 0; no compiled integrator (``family`` None). With assumed modes and the parameters ``p`` the rows
    come from the compiled row evaluator of :mod:`sepipe.physics.transit.kernels` (equal to the Python rows
    to 1.1e-13, tests/test_transit_compiled.py)."""
    base = rows.jet
    if rows.family is not None and p is not None:
        from ..transit import kernels as tk

        basis, N, first = rows.family
        packed = tk.pack_rows(basis, N, first, (p.R + p.L01 * (1.0 + p.eps0)) / p.R)

        def base(s, seg):
            return tk.jet(float(s), int(seg), *packed, p.L01, p.L02)

    def jet(s, seg):
        j, dj, ddj = base(s, seg)
        return np.append(j, on_b), np.append(dj, 0.0), np.append(ddj, 0.0)

    return Rows(n=rows.n + 1, kinks=rows.kinks, segment=rows.segment, jet=jet, family=None)


class ControlledTransit(TransitSystem):
    """Climbers on the ribbon of ``actuator`` (an :class:`~sepipe.physics.control.actuator.ActuatorSystem` about the
    climber-free equilibrium) under the law (AC14); state (q, b, qdot, bdot), works (climbers..., actuator)."""

    def __init__(self, actuator: ActuatorSystem, rows: Rows, transits, masses):
        if actuator.lags:
            raise ValueError("actuator: a delayed sensor (lags) on a ribbon with climbers is not implemented yet")
        self.act = actuator
        model = augmented_model(actuator.model, actuator.shift, actuator.site)
        on_b = 1.0 if actuator.site == "anchor" else 0.0
        super().__init__(model, augmented_rows(rows, on_b, model.params), transits, masses)
        self.base = TransitSystem(actuator.model, rows, transits, masses)
        self.compiled_family = None if actuator.model.sparse else rows.family  # transit_solve's compiled path
        self.e_b = np.zeros(model.n)
        self.e_b[-1] = 1.0
        self.n_work = self.m.size + 1
        self._reference_table()

    # --- the reference tension T_ref(t) (AC14) -------------------------------------------------------------
    def parked_tension(self, positions, q_guess=None):
        """(T_a, q) in equilibrium with the climbers parked at ``positions`` (m) and b = 0."""
        parked = self.base.parked(positions)
        q = solve_equilibrium(parked, q_guess).q
        r = parked.r0 + parked.J @ q
        shift = np.concatenate([self.act.shift, np.full(len(positions), 1.0 if self.act.site == "anchor" else 0.0)])
        return float(np.sum(shift * forces.radial_loads(parked.w, parked.wa, r, 0.0, self.fp))), q

    def _reference_table(self):
        self.T0 = -self.act.F0
        self.ref_s, self.ref_dT = [], []
        for tr in self.transits:
            lo, hi = sorted((tr.start_m, tr.end_m))
            s = np.unique(np.concatenate([np.linspace(lo, hi, N_REFERENCE),
                                          [k for k in self.rows.kinks if lo < k < hi]]))
            q, dT = self.act.q_ref, np.empty(s.size)
            for i, si in enumerate(s):
                T, q = self.parked_tension([si], q)
                dT[i] = T - self.T0
            self.ref_s.append(s)
            self.ref_dT.append(dT)

    def kernel_args(self) -> tuple:
        """(on_b, law, ref_s, ref_dT) of :func:`sepipe.physics.transit.kernels.controlled_rhs_inplace`: the
        reference tables padded to one length (the last value repeated)."""
        a, fb = self.act, self.act.fb
        width = max(s.size for s in self.ref_s)
        pad = [np.pad(x, (0, width - x.size), mode="edge") for x in self.ref_s]
        padT = [np.pad(x, (0, width - x.size), mode="edge") for x in self.ref_dT]
        law = np.array([self.T0, a.kappa, a.c, fb.max_rate_m_s, fb.max_stroke_m, STROKE_ZONE * fb.max_stroke_m])
        return (1.0 if a.site == "anchor" else 0.0, law, np.ascontiguousarray(pad), np.ascontiguousarray(padT))

    def reference_tension(self, t, positions=None) -> float:
        """T_ref(t) (N): T_0 plus each climber's tabulated change at its position (linear interpolation)."""
        pos = self.profile(t)[0] if positions is None else positions
        return self.T0 + sum(np.interp(x, s, dT) for x, s, dT in zip(pos, self.ref_s, self.ref_dT))

    # --- the equations (MC6 on the augmented model + AC14) ---------------------------------------------------
    def command(self, t, b, Ta, positions=None):
        """The clipped and the unclipped velocity command (m/s) for the held tension ``Ta`` (AC14, AC11)."""
        a = self.act
        return a.command(b, Ta - self.reference_tension(t, positions) + a.T_static)

    def law(self, t, b, bdot, Ta, positions=None):
        """The actuator's force F (N) for the held tension ``Ta`` (AC14)."""
        v, _ = self.command(t, b, Ta, positions)
        return -Ta + self.act.c * (float(v) - bdot)

    def _solve(self, t, q, qdot, segs):
        """qddot, F_c, powers, and (F, T_a) at one state."""
        Jc, r, bc, rdot, a_tr, v = self.kinematics(t, q, qdot, segs)
        f = forces.radial_v(r, t, self.fp)
        Q = self.model.generalized_force(q, t) + Jc @ (self.m * (f - a_tr))
        Xz = self._inverse_A(Jc, np.column_stack([Q, self.e_b]))
        X, z = Xz[:, 0], Xz[:, 1]
        Ta = X[-1] / z[-1]
        pos = np.array([tr.position(t) for tr in self.transits])
        F = self.law(t, q[-1], qdot[-1], Ta, pos)
        qddot = X + z * F
        Fc = self.m * (Jc.T @ qddot + a_tr - f)
        return qddot, Fc, np.append(Fc * bc * v, F * qdot[-1]), (F, Ta)

    def evaluate(self, t, q, qdot, segs):
        """qddot (n + 1,), drive forces F_c (k,), powers (k + 1,: the drives' P_c and the actuator's F bdot)."""
        return self._solve(t, q, qdot, segs)[:3]

    def actuator_force(self, t, q, qdot, segs) -> tuple[float, float]:
        """(F, T_a) (N) at one state."""
        return self._solve(t, q, qdot, segs)[3]

    def parked(self, positions, segs=None) -> Model:
        """The climber-free ribbon's parked model (b held at 0), for the quasi-static states."""
        return self.base.parked(positions, segs)

