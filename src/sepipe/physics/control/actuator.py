"""Actuators that control the ribbon's longitudinal oscillation (docs/derivation.md, 10, eqs. AC1-AC12):
the anchor (the ground end moves radially by b) or the counterweight (it moves along the ribbon: a winch at
the top pays out a short tether of length b between the ribbon's end and the counterweight).

Lifting (AC1): the actuator's displacement b shifts a set of mass points rigidly, r_p = r0_p + s_p b + J_p . q,
with s_p = 1 for every point (anchor: q describes the ribbon relative to its moving foot, the basis still
vanishes at the ground and a rigid shift leaves the strain unchanged) or only for the counterweight
(counterweight: the ribbon is untouched; the tether is massless and inextensible, the few kilograms of ribbon
that a real winch would reel are neglected). b is one more generalized coordinate, (q, b) with (AC2)

    M_b = [[M, a], [a^T, W]],   a = J_in^T (w s)_in,  W = sum_in (w s)_in,

and b's generalized force is Q_b = sum_p s_p w_p f(r_p) + F (AC3), F the actuator's force on the shifted
part (outward positive; for the counterweight minus the tether tension).

Law 'pay out in proportion to the tension' (AC4-AC5): the winch's velocity command is
u = [T_m - T_0 - kappa b] / C, C = Z / g, with T_m the measured tension, Z = A sqrt(E gamma) the ribbon's
wave impedance where the actuator acts (kg/s), g > 0 the dimensionless gain, kappa the static compensation
S + e^T H^-1 e (N/m: the rise of the tension per metre of b in equilibrium, which would otherwise run
away) plus the centering Z / (g t_c). With an ideal sensor and no limits this is the dashpot

    F = F_0 - kappa b - C bdot,                                                                   (AC4)

which only dissipates, so the law is stable for every mode of the discretization. In general (AC9-AC11)

    F = F_0 - kappa b - C bdot + (T_m - T_a) + C (clip(u) - u),

where T_a = -(alpha . Q_q - Q_b,ribbon), alpha = M^-1 a, is the tension the actuator carries at zero
acceleration of b (the force balance of the discrete ribbon; in the continuum the anchor's foot has no mass
and T_a is the foot tension), clip limits the command to the rate +-max_rate and, in the last
:data:`STROKE_ZONE` of the stroke, linearly to zero at +-max_stroke (the winch slows down before its end
stop), and T_m is T_a seen through a sensor with mean delay tau (``delay_s``): :data:`SENSOR_STAGES`
first-order lags of tau / k each (AC10; a pure delay as k grows, a low-pass above 1/tau). b then relaxes
to the clipped command, m_res bddot = C (clip(u) - bdot), with m_res = W - a^T alpha the mass that b moves
alone. Energy (AC6): E = 1/2 v^T M_b v + V(q, b) changes by the actuator's work, dE/dt = F bdot. SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..runtime import clock, kernel_args
from .. import forces
from .. import design
from ..discretization.model import Model

LAWS = ("tension",)
SITES = ("anchor", "counterweight")
SENSOR_STAGES = 4  # first-order lags that model a sensor delay (AC10)
STROKE_ZONE = 0.1  # share of the stroke over which the command ramps to zero at the end stop (AC11)


@dataclass(frozen=True)
class Feedback:
    """The law (AC4-AC11): ``law`` (:data:`LAWS`), dimensionless ``gain`` g > 0, ``centering_s`` t_c (s, inf:
    none), the limits ``max_stroke_m`` (m) and ``max_rate_m_s`` (m/s, inf: none; enforced by the command's
    clip) and the sensor delay ``delay_s`` (s, 0: an ideal sensor)."""

    law: str
    gain: float
    centering_s: float = np.inf
    max_stroke_m: float = np.inf
    max_rate_m_s: float = np.inf
    delay_s: float = 0.0
    stages: int = SENSOR_STAGES

    def __post_init__(self):
        if self.law not in LAWS:
            raise ValueError(f"law: must be one of {', '.join(LAWS)} (got {self.law!r})")
        if not (self.gain > 0 and self.centering_s > 0 and self.max_stroke_m > 0 and self.max_rate_m_s > 0):
            raise ValueError("gain, centering_s, max_stroke_m, max_rate_m_s: must be > 0")
        if not (self.delay_s >= 0 and self.stages >= 1):
            raise ValueError("delay_s, stages: must be >= 0, >= 1")
        if np.isfinite(self.max_stroke_m) and not np.isfinite(self.max_rate_m_s):
            raise ValueError("max_rate_m_s: must be finite when max_stroke_m is (the end stop ramps the rate)")

    @property
    def lags(self) -> int:
        """Sensor states: ``stages`` with a delay, none without."""
        return self.stages if self.delay_s > 0 else 0


def impedance(p, s: float) -> float:
    """Z = A(s) sqrt(E gamma) (kg/s): tension over velocity of a wave travelling along the ribbon at s."""
    return float(design.area(p, s) * np.sqrt(p.E * p.gamma))


def ground_impedance(p) -> float:
    """Z_0 = A(0) sqrt(E gamma) (kg/s) of the ribbon's foot."""
    return impedance(p, 0.0)


def _counterweight_point(model: Model) -> int:
    """Index of the counterweight's mass point (the outermost point whose row is the counterweight probe)."""
    rows = np.asarray(model.J)
    hits = [i for i in np.argsort(-model.r0) if np.allclose(rows[i], model.probes["counterweight"], atol=0.0)]
    if not hits:
        raise ValueError("the model has no counterweight mass point")
    return int(hits[0])


class ActuatorSystem:
    """Ribbon ``model`` with the actuator ``site`` (:data:`SITES`) under ``feedback``, about the equilibrium
    ``q_ref``; state x = (q, b, qdot, bdot, z_1..z_k) (m, m/s, N), z the sensor's lag states."""

    def __init__(self, model: Model, feedback: Feedback, q_ref, site: str = "anchor"):
        if site not in SITES:
            raise ValueError(f"site: must be one of {', '.join(SITES)} (got {site!r})")
        if model.sparse:
            raise ValueError(f"the {site} actuator needs a dense model (model.method=assumed_modes)")
        p = model.params
        self.model, self.fb, self.site = model, feedback, site
        self.q_ref = np.asarray(q_ref, dtype=float)
        n, ins = model.n, model.inertial
        self.shift = np.ones(model.w.size)
        if site == "counterweight":
            self.shift = np.zeros(model.w.size)
            self.shift[_counterweight_point(model)] = 1.0
        self.fp = p.field
        ws = (model.w * self.shift)[ins]
        a = model.J[ins].T @ ws
        self.M = np.block([[model.M, a[:, None]], [a[None, :], np.array([[ws.sum()]])]])  # (AC2)
        self.cho = sla.cho_factor(self.M)
        self.alpha = np.linalg.solve(model.M, a)
        self.residual_mass = float(ws.sum() - a @ self.alpha)  # kg, m_res of (AC11)
        r = model.r0 + model.J @ self.q_ref
        wfp = model.w * self.shift * forces.radial_gradient_v(r, 0.0, self.fp)
        self.e, self.S = model.J.T @ wfp, float(wfp.sum())
        self.H = model.stiffness(self.q_ref)
        self.Z = impedance(p, 0.0 if site == "anchor" else p.L0)
        self.F0 = -float(np.sum(self.shift * forces.radial_loads(model.w, model.wa, r, 0.0, self.fp)))
        self.static_rise = self.S + float(self.e @ np.linalg.solve(self.H, self.e))  # N/m
        self.n = n
        self.set_gain(feedback.gain)

    @property
    def T_static(self) -> float:
        """T_0 = -F_0 (N): the tension at the actuator in the reference equilibrium."""
        return -self.F0

    @property
    def Z0(self) -> float:
        """The impedance the gain is scaled by (kg/s); the name of the anchor-only first version."""
        return self.Z

    @property
    def lags(self) -> int:
        return self.fb.lags

    @property
    def size(self) -> int:
        """Length of the state x (without the work)."""
        return 2 * self.n + 2 + self.lags

    def set_gain(self, gain: float) -> None:
        """Use C = Z / gain and the compensation + centering stiffness kappa of (AC5)."""
        self.gain = float(gain)
        self.c = self.Z / self.gain
        self.kappa = self.static_rise + self.c / self.fb.centering_s

    # --- the equations (AC2-AC11) ------------------------------------------------------------------------
    def ribbon_forces(self, q, b, t: float = 0.0):
        """Generalized forces of the ribbon on (q, b) without the actuator (N), eqs. (AC2-AC3)."""
        m = self.model
        r = m.r0 + self.shift * b + m.J @ q
        wf = forces.radial_loads(m.w, m.wa, r, t, self.fp)
        return np.append(m.J.T @ wf - m.g_el - m.K @ q, (self.shift * wf).sum())

    def forces(self, q, b):
        """Alias of :meth:`ribbon_forces`."""
        return self.ribbon_forces(q, b)

    def held_tension(self, q, b):
        """T_a (N): the tension the actuator carries when b does not accelerate (AC9)."""
        Q = self.ribbon_forces(q, b)
        return float(Q[-1] - self.alpha @ Q[:-1])

    def command(self, b, measured):
        """The clipped velocity command (m/s) and the unclipped one, for the measured tension (N), (AC11)."""
        fb = self.fb
        u = (measured + self.F0 - self.kappa * b) / self.c
        hi, lo = fb.max_rate_m_s, -fb.max_rate_m_s
        if np.isfinite(fb.max_stroke_m):
            zone = STROKE_ZONE * fb.max_stroke_m
            hi = fb.max_rate_m_s * np.minimum(1.0, (fb.max_stroke_m - b) / zone)
            lo = -fb.max_rate_m_s * np.minimum(1.0, (fb.max_stroke_m + b) / zone)
        return np.minimum(np.maximum(u, lo), hi), u

    def actuator_force(self, b, bdot, q=None, z_last=None):
        """F (N, on the shifted part, outward positive), eq. (AC9). Without ``q`` the ideal dashpot (AC4)."""
        F = self.F0 - self.kappa * b - self.c * bdot
        if q is None:
            return F
        Ta = self.held_tension(q, b)
        Tm = Ta if z_last is None else z_last
        v, u = self.command(b, Tm)
        return F + (Tm - Ta) + self.c * (v - u)

    def rhs(self, t, y):
        """y' for y = (q, b, qdot, bdot, z, W): accelerations from M_b, the actuator's power F bdot as W'."""
        n, n1, k = self.n, self.n + 1, self.lags
        q, b, bdot = y[:n], y[n], y[n1 + n]
        z = y[2 * n1:2 * n1 + k]
        Q = self.ribbon_forces(q, b, t)
        Ta = float(Q[-1] - self.alpha @ Q[:-1])
        Tm = z[-1] if k else Ta
        v, u = self.command(b, Tm)
        F = self.F0 - self.kappa * b - self.c * bdot + (Tm - Ta) + self.c * (v - u)
        Q[-1] += F
        rate = k / self.fb.delay_s if k else 0.0
        dz = rate * (np.concatenate([[Ta], z[:-1]]) - z) if k else np.zeros(0)
        return np.concatenate([y[n1:2 * n1], sla.cho_solve(self.cho, Q), dz, [F * bdot]])

    def initial_sensor(self, q, b) -> np.ndarray:
        """Sensor states that have read the tension of (q, b) for a long time."""
        return np.full(self.lags, self.held_tension(q, b))

    def energy(self, x):
        """E (J, AC6) up to a constant: 1/2 v^T M_b v + V(q, b), for x = (q, b, qdot, bdot, ...)."""
        m, n1 = self.model, self.n + 1
        q, b, v = x[:self.n], x[self.n], x[n1:2 * n1]
        r = m.r0 + self.shift * b + m.J @ q
        V = np.sum(m.w * forces.potential_v(r, 0.0, self.fp)) + 0.5 * q @ (m.K @ q) + m.g_el @ q
        return float(0.5 * v @ (self.M @ v) + V)

    def static_shift(self, probe: str) -> float:
        """d(displacement of ``probe``) / db in equilibrium at fixed b (-): s_probe + probe . H^-1 e."""
        own = 1.0 if self.site == "anchor" or probe == "counterweight" else 0.0
        return own + float(self.model.probes[probe] @ np.linalg.solve(self.H, self.e))

    def static_station_shift(self) -> float:
        return self.static_shift("station")

    def state_matrix(self, gain: float | None = None) -> np.ndarray:
        """A of x' = A x, x = (dq, db, qdot, bdot, z), linearized about (q_ref, 0), limits inactive (AC7, AC12)."""
        if gain is not None:
            self.set_gain(gain)
        n, n1, k = self.n, self.n + 1, self.lags
        K = np.block([[self.H, -self.e[:, None]], [-self.e[None, :], np.array([[self.kappa - self.S]])]])
        C = np.zeros((n1, n1))
        C[n, n] = self.c
        Minv = sla.cho_solve(self.cho, np.eye(n1))
        A = np.zeros((2 * n1 + k, 2 * n1 + k))
        A[:n1, n1:2 * n1] = np.eye(n1)
        A[n1:2 * n1, :n1] = -Minv @ K
        A[n1:2 * n1, n1:2 * n1] = -Minv @ C
        if k:
            # dT_a = (alpha^T H + e^T) dq + (S - alpha . e) db: the linearized held tension (AC9)
            dTa = np.append(self.alpha @ self.H + self.e, self.S - self.alpha @ self.e)
            A[n1:2 * n1, :n1] -= np.outer(Minv[:, n], dTa)  # F gains -T_a ...
            A[n1:2 * n1, 2 * n1 + k - 1] += Minv[:, n]  # ... and the sensor's last state
            rate = k / self.fb.delay_s
            for i in range(k):
                A[2 * n1 + i, 2 * n1 + i] = -rate
                if i == 0:
                    A[2 * n1, :n1] += rate * dTa
                else:
                    A[2 * n1 + i, 2 * n1 + i - 1] = rate
        return A


AnchorSystem = ActuatorSystem  # the name of the anchor-only first version

BACKENDS = ("auto", "scipy", "cyrk")


def compiled_args(system: ActuatorSystem) -> tuple:
    """The arguments of :func:`sepipe.physics.control.kernels.rhs_inplace` after (dy, t, y), M_b^-1 precomputed."""
    m, c, fb = system.model, np.ascontiguousarray, system.fb
    Minv = sla.cho_solve(system.cho, np.eye(system.n + 1))
    law = np.array([system.F0, system.kappa, system.c, fb.max_rate_m_s, fb.max_stroke_m,
                    STROKE_ZONE * fb.max_stroke_m, system.lags / fb.delay_s if system.lags else 0.0])
    return (c(m.r0), c(m.J), c(m.w), c(m.wa), c(system.shift), c(m.K), c(m.g_el), c(Minv), c(system.alpha),
            system.fp, law, system.lags)


def simulate(system: ActuatorSystem, x0, t_eval, rtol: float = 1e-9, atol=1e-4, backend: str = "auto"):
    """Integrate x = (q, b, qdot, bdot, z) from ``x0`` with DOP853, the actuator's work W appended as the last
    row; returns (X (size + 1, len(t_eval)), RHS evaluations, integrator text). ``cyrk`` (``auto``) calls the
    compiled kernel of :mod:`sepipe.physics.control.kernels`; ``scipy`` calls :meth:`ActuatorSystem.rhs`.
    ``atol``: scalar or one per entry of (x, W). Raises RuntimeError if the solver fails."""
    if backend not in BACKENDS:
        raise ValueError(f"backend: must be one of {', '.join(BACKENDS)} (got {backend!r})")
    y0 = np.append(np.asarray(x0, dtype=float), 0.0)
    if y0.size != system.size + 1:
        raise ValueError(f"x0: expected {system.size} entries (q, b, qdot, bdot, sensor), got {y0.size - 1}")
    t_eval = np.asarray(t_eval, dtype=float)
    label = f"{system.site} actuator"
    if backend == "scipy":
        from scipy.integrate import solve_ivp

        sol = solve_ivp(clock.tracked(system.rhs), (t_eval[0], t_eval[-1]), y0, method="DOP853", t_eval=t_eval, rtol=rtol,
                        atol=atol)
        X, calls, name, ok = sol.y, int(sol.nfev), "scipy DOP853", sol.status == 0
    else:
        import CyRK

        from . import kernels as actuator_kernels
        from ..runtime import cyrk_c

        res = cyrk_c.solve(actuator_kernels.rhs_c, (t_eval[0], t_eval[-1]), y0, t_eval,
                           kernel_args.pack("actuator", y0.size, *compiled_args(system)), rtol, atol)
        X, ok = res.y, res.success
        calls, name = int(12 * res.steps_taken), f"CyRK {CyRK.__version__} DOP853 + numba RHS"
    if not (ok and X.shape == (y0.size, t_eval.size) and np.all(np.isfinite(X))):
        raise RuntimeError(f"integration failed ({label}, {name}, rtol={rtol:g})")
    clock.reached(t_eval[-1])
    return X, calls, f"{name} ({label}), rtol {rtol:g}"
