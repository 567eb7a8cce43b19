"""Anchor actuator: the ribbon's ground end moves radially by b(t), paid out in proportion to its tension
(docs/derivation.md, 10, eqs. AC1-AC8).

Lifting (AC1): the whole ribbon is shifted rigidly by b, r_p = r0_p + b + J_p . q for every mass point; the
basis still vanishes at the ground, so q describes the ribbon relative to its moving anchor, and a rigid shift
leaves the strain unchanged. b is one more generalized coordinate, (q, b) with the mass matrix (AC2)

    M_b = [[M, a], [a^T, W]],   a = J_in^T w_in,  W = sum_in w_in,

and b's generalized force is the net radial force on the ribbon plus the anchor's force F on it (AC3):
Q_b = sum_p w_p f(r_p) + F. The control law 'pay out in proportion to the tension' (anchor velocity
bdot = g [Delta T - (static change)] / Z_0, with the tension T = -F measured where the actuator acts) is,
solved for the force, a dashpot with compensation and centering (AC4-AC5):

    F = F_0 - kappa b - (Z_0 / g) bdot,   Z_0 = A(0) sqrt(E gamma) (wave impedance at the foot, kg/s),
    kappa = S + e^T H^-1 e + Z_0 / (g t_c),   e = dQ/db = J^T [w f'],  S = sum w f',  f' = Omega^2 + 2 mu / r^3,

F_0 the static anchor force (F_0 = -sum w f at the equilibrium), S + e^T H^-1 e the static rise of the net
outward force per metre of rigid shift (it would run away without compensation: a shift up raises the
tension, which pays out more), t_c the slow return to b = 0. Gain g = 1 matches a uniform bar's impedance
(a wave arriving at the foot is absorbed). The dashpot only dissipates, so the law is stable for every mode
of the discretization; the velocity-command form with the tension taken from the basis slope j'(0) . q
is not (its highest discrete modes grew: +8.0e-5 1/s at g = 0.178, N = 12, legendre_log; with a 1 s sensor
lag still +4.5e-6 1/s at g = 0.01).
Energy (AC6): E = 1/2 v^T M_b v + V(q, b) changes by the anchor's work, dE/dt = F bdot. SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from . import design
from .model import Model

LAWS = ("tension",)


@dataclass(frozen=True)
class Feedback:
    """The anchor's law (AC4-AC5): ``law`` (:data:`LAWS`), dimensionless ``gain`` g > 0, ``centering_s`` t_c
    (s, inf: none). The limits ``max_stroke_m`` (m) and ``max_rate_m_s`` (m/s) are what the actuator can do;
    a run reports whether it needed more (they are not enforced)."""

    law: str
    gain: float
    centering_s: float = np.inf
    max_stroke_m: float = np.inf
    max_rate_m_s: float = np.inf

    def __post_init__(self):
        if self.law not in LAWS:
            raise ValueError(f"control.law: must be one of {', '.join(LAWS)} (got {self.law!r})")
        if not (self.gain > 0 and self.centering_s > 0 and self.max_stroke_m > 0 and self.max_rate_m_s > 0):
            raise ValueError("gain, centering_s, max_stroke_m, max_rate_m_s: must be > 0")


def ground_impedance(p) -> float:
    """Z_0 = A(0) sqrt(E gamma) (kg/s): tension over velocity of a wave travelling along the ribbon's foot."""
    return float(design.area(p, 0.0) * np.sqrt(p.E * p.gamma))


class AnchorSystem:
    """Ribbon ``model`` with the paid-out anchor of ``feedback``, about the equilibrium ``q_ref``;
    state x = (q, b, qdot, bdot) (m, m/s)."""

    def __init__(self, model: Model, feedback: Feedback, q_ref):
        if model.sparse:
            raise ValueError("the anchor actuator needs a dense model (model.method=assumed_modes)")
        p = model.params
        self.model, self.fb = model, feedback
        self.q_ref = np.asarray(q_ref, dtype=float)
        n, ins = model.n, model.inertial
        self.om2, self.mu = p.Omega**2, p.mu
        a = model.J[ins].T @ model.w[ins]
        self.M = np.block([[model.M, a[:, None]], [a[None, :], np.array([[model.w[ins].sum()]])]])  # (AC2)
        self.cho = sla.cho_factor(self.M)
        r = model.r0 + model.J @ self.q_ref
        wfp = model.w * (self.om2 + 2.0 * self.mu / r**3)
        self.e, self.S = model.J.T @ wfp, float(wfp.sum())
        self.H = model.stiffness(self.q_ref)
        self.Z0 = ground_impedance(p)
        self.F0 = -float(np.sum(model.w * (self.om2 * r - self.mu / r**2)))
        self.static_rise = self.S + float(self.e @ np.linalg.solve(self.H, self.e))  # N/m
        self.n = n
        self.set_gain(feedback.gain)

    def set_gain(self, gain: float) -> None:
        """Use dashpot Z_0 / gain and the compensation + centering stiffness kappa of (AC5)."""
        self.gain = float(gain)
        self.c = self.Z0 / self.gain
        self.kappa = self.static_rise + self.c / self.fb.centering_s

    # --- the equations (AC2-AC6) -------------------------------------------------------------------------
    def actuator_force(self, b, bdot):
        """F (N, on the ribbon, outward positive), eq. (AC4)."""
        return self.F0 - self.kappa * b - self.c * bdot

    def forces(self, q, b):
        """Generalized forces of the ribbon on (q, b) without the actuator (N), eqs. (AC2-AC3)."""
        m = self.model
        r = m.r0 + b + m.J @ q
        wf = m.w * (self.om2 * r - self.mu / r**2)
        return np.append(m.J.T @ wf - m.g_el - m.K @ q, wf.sum())

    def rhs(self, t, y):
        """y' for y = (q, b, qdot, bdot, W): accelerations from M_b, the anchor's power F bdot as W'."""
        n1 = self.n + 1
        b, bdot = y[self.n], y[n1 + self.n]
        F = self.actuator_force(b, bdot)
        Q = self.forces(y[:self.n], b)
        Q[-1] += F
        return np.concatenate([y[n1:2 * n1], sla.cho_solve(self.cho, Q), [F * bdot]])

    def energy(self, x):
        """E (J, AC6) up to a constant: 1/2 v^T M_b v + V(q, b), for x = (q, b, qdot, bdot)."""
        m, n1 = self.model, self.n + 1
        q, b, v = x[:self.n], x[self.n], x[n1:2 * n1]
        r = m.r0 + b + m.J @ q
        V = np.sum(m.w * (-self.mu / r - 0.5 * self.om2 * r**2)) + 0.5 * q @ (m.K @ q) + m.g_el @ q
        return float(0.5 * v @ (self.M @ v) + V)

    def static_station_shift(self) -> float:
        """d(station displacement) / db in equilibrium at fixed b (-): 1 + station . H^-1 e."""
        return 1.0 + float(self.model.probes["station"] @ np.linalg.solve(self.H, self.e))

    def state_matrix(self, gain: float | None = None) -> np.ndarray:
        """A of x' = A x, x = (dq, db, qdot, bdot), linearized about (q_ref, 0) (AC7)."""
        if gain is not None:
            self.set_gain(gain)
        n, n1 = self.n, self.n + 1
        K = np.block([[self.H, -self.e[:, None]], [-self.e[None, :], np.array([[self.kappa - self.S]])]])
        C = np.zeros((n1, n1))
        C[n, n] = self.c
        A = np.zeros((2 * n1, 2 * n1))
        A[:n1, n1:] = np.eye(n1)
        A[n1:, :n1] = -sla.cho_solve(self.cho, K)
        A[n1:, n1:] = -sla.cho_solve(self.cho, C)
        return A


BACKENDS = ("auto", "scipy", "cyrk")


def simulate(system: AnchorSystem, x0, t_eval, rtol: float = 1e-9, atol=1e-4, backend: str = "auto"):
    """Integrate x = (q, b, qdot, bdot) from ``x0`` with DOP853, the anchor's work W appended as the last row;
    returns (X (2n + 3, len(t_eval)), RHS evaluations, integrator text). ``cyrk`` (``auto``) calls the compiled
    kernel of :mod:`sepipe.physics.anchor_kernels`; ``scipy`` calls :meth:`AnchorSystem.rhs`. ``atol``: scalar
    or one per entry of (x, W). Raises RuntimeError if the solver fails."""
    if backend not in BACKENDS:
        raise ValueError(f"sim.backend: must be one of {', '.join(BACKENDS)} (got {backend!r})")
    y0 = np.append(np.asarray(x0, dtype=float), 0.0)
    t_eval = np.asarray(t_eval, dtype=float)
    if backend == "scipy":
        from scipy.integrate import solve_ivp

        sol = solve_ivp(system.rhs, (t_eval[0], t_eval[-1]), y0, method="DOP853", t_eval=t_eval, rtol=rtol,
                        atol=atol)
        X, calls, name, ok = sol.y, int(sol.nfev), "scipy DOP853", sol.status == 0
    else:
        import CyRK
        from CyRK import pysolve_ivp

        from . import anchor_kernels

        m, c = system.model, np.ascontiguousarray
        Minv = sla.cho_solve(system.cho, np.eye(system.n + 1))
        args = (c(m.r0), c(m.J), c(m.w), c(m.K), c(m.g_el), c(Minv), system.om2, system.mu,
                np.array([system.F0, system.kappa, system.c]))
        res = pysolve_ivp(anchor_kernels.rhs_inplace, (float(t_eval[0]), float(t_eval[-1])), y0, method="DOP853",
                          t_eval=t_eval, args=args, rtol=rtol, atol=atol, pass_dy_as_arg=True)
        X, ok = res.y, res.success
        calls, name = int(12 * res.steps_taken), f"CyRK {CyRK.__version__} DOP853 + numba RHS"
    if not (ok and X.shape == (y0.size, t_eval.size) and np.all(np.isfinite(X))):
        raise RuntimeError(f"integration failed (paid-out anchor, {name}, rtol={rtol:g})")
    return X, calls, f"{name} (paid-out anchor), rtol {rtol:g}"
