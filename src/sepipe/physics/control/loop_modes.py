"""Closed-loop linear modes of a controlled ribbon on any discretization, dense or sparse (docs/derivation.md,
10, eqs. AC7, AC12, AC16): the generalized eigenproblem  lambda E x = A x  of the actuator's loop, solved in full
(dense models) or near chosen targets by shift-invert Arnoldi (finite elements with up to 1e5 elements).

Coordinates (AC13): the ribbon augmented by the actuator's displacement b, J_aug = [J, s], D_aug = [D, 0], so
that M_aug = M_b (AC2) and the Hessian of the augmented model at (q_ref, 0) is

    H_b = [[H, -e], [-e^T, -S]]                                                                     (AC16)

(:meth:`sepipe.physics.discretization.model.Model.stiffness`). With x = (y, v, z), y = (dq, db), v = y', z the sensor's k
lags (AC10) and, with ``filter_s`` > 0, one first-order low-pass of the measured tension (AC17):

    y' = v
    M_b v' = -(H_b + kappa e_b e_b^T) y - C e_b e_b^T v + e_b (T_m - dT_a),   dT_a = -(c^T H_b) y,  c = (-M^-1 a, 1)
    z_1' = (k / tau) (dT_a - z_1),   z_i' = (k / tau) (z_(i-1) - z_i)
    f' = (z_k - f) / tau_f,   T_m = f  (or z_k without the filter, or dT_a without a sensor)

which is :meth:`sepipe.physics.control.actuator.ActuatorSystem.state_matrix` written without M_b^-1, so that it stays
sparse. kappa = k_b + C / t_c, k_b = S + e^T H^-1 e (AC5) is minus the Schur complement of H in H_b; a relative
error in the static compensation is ``kb_error`` (kappa uses (1 + kb_error) k_b) and one in the measured tension's
gain is ``sensor_gain_error`` (T_m is (1 + sensor_gain_error) times the sensor's output). SI units, 1/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..discretization.model import Model

DENSE_MAX = 1200  # state size up to which eigenvalues are computed in full
MAXITER = 300  # Arnoldi restarts near a target (shift-invert converges in a few; a cluster may not)


@dataclass(frozen=True)
class Loop:
    """``E``, ``A`` (sparse CSC) of lambda E x = A x; ``n`` ribbon coordinates; ``kappa`` (N/m), ``c`` (kg/s),
    ``static_rise`` k_b (N/m), ``residual_mass`` m_res (kg, AC11) of the loop."""

    E: sp.csc_matrix
    A: sp.csc_matrix
    n: int
    kappa: float
    c: float
    static_rise: float
    residual_mass: float
    border: np.ndarray  # states with dense rows or columns (b, its rate, the sensor's), for BorderedSolve
    servo_ideal: bool = False

    @property
    def servo_lag_s(self) -> float:
        """m_res / C (s): the relaxation time of b to its command, a residue of the discretization (AC11);
        0 with ``servo_ideal``."""
        return 0.0 if self.servo_ideal else self.residual_mass / self.c


def shift_vector(model: Model, site: str) -> np.ndarray:
    """s_p of (AC1, AC1'): 1 for every mass point (anchor) or for the counterweight's point only."""
    if site == "anchor":
        return np.ones(model.w.size)
    from .actuator import _counterweight_point

    if model.sparse:
        rows = model.J.tocsr()
        row_cw = np.asarray(model.probes["counterweight"])
        order = np.argsort(-model.r0)
        for i in order[:8]:
            if np.allclose(rows[i].toarray().ravel(), row_cw, atol=0.0):
                s = np.zeros(model.w.size)
                s[i] = 1.0
                return s
        raise ValueError("the model has no counterweight mass point")
    s = np.zeros(model.w.size)
    s[_counterweight_point(model)] = 1.0
    return s


def augmented(model: Model, site: str) -> Model:
    """``model`` with the actuator's b as its last coordinate (AC13), dense or sparse as ``model``."""
    s = shift_vector(model, site)
    if model.sparse:
        J = sp.hstack([model.J, sp.csr_matrix(s[:, None])]).tocsr()
        D = sp.hstack([model.D, sp.csr_matrix((model.D.shape[0], 1))]).tocsr()
    else:
        J = np.hstack([model.J, s[:, None]])
        D = np.hstack([model.D, np.zeros((model.D.shape[0], 1))])
    return Model(params=model.params, method=model.method, coord_names=[*model.coord_names, "b"], w=model.w, wa=model.wa,
                 r0=model.r0, J=J, inertial=model.inertial, c_el=model.c_el, D=D, probes={}, fields={},
                 xi=model.xi)


def loop(model: Model, q_ref, site: str, impedance: float, gain: float, delay_s: float = 0.0, stages: int = 4,
         centering_s: float = np.inf, filter_s: float = 0.0, kb_error: float = 0.0,
         sensor_gain_error: float = 0.0, servo_ideal: bool = False) -> Loop:
    """The loop of the ``site`` actuator with dashpot C = ``impedance`` / ``gain`` (kg/s) about ``q_ref``.

    ``servo_ideal``: b follows its command exactly, b' = (T_m - kappa b) / C (AC22), instead of relaxing to it
    within m_res / C (AC11): the continuum's massless foot. Needs a sensor or a filter (``delay_s`` or
    ``filter_s`` > 0), whose state T_m the command reads."""
    aug = augmented(model, site)
    n = model.n
    n1 = n + 1
    Mb = sp.csc_matrix(aug.M)
    Hb = sp.csc_matrix(aug.stiffness(np.append(q_ref, 0.0)))
    a = np.asarray(Mb[:n, n].todense()).ravel()
    Hq = Hb[:n, :n].tocsc()
    alpha = spla.spsolve(Mb[:n, :n].tocsc(), a)
    hqb = np.asarray(Hb[:n, n].todense()).ravel()
    static_rise = -(Hb[n, n] - hqb @ spla.spsolve(Hq, hqb))  # k_b = S + e^T H^-1 e (AC5)
    residual_mass = float(Mb[n, n] - a @ alpha)
    c = impedance / gain
    kappa = (1.0 + kb_error) * static_rise + c / centering_s
    cvec = np.append(-alpha, 1.0)
    dTa = -np.asarray(Hb.T @ cvec).ravel()  # -(c^T H_b): the held tension's linearization (AC9)
    k = stages if delay_s > 0 else 0
    nf = 1 if filter_s > 0 else 0
    m = k + nf  # sensor and filter states; the last one is T_m
    gm = 1.0 + sensor_gain_error
    eb = sp.csc_matrix(([1.0], ([n], [0])), shape=(n1, 1))
    tension = sp.csr_matrix(dTa)  # (1, n1)
    Kb = Hb + kappa * (eb @ eb.T)
    if m:
        Kb = Kb + eb @ tension  # F gains -dT_a ...
    elif gm != 1.0:
        Kb = Kb - (gm - 1.0) * (eb @ tension)  # T_m = gm T_a without a sensor
    if servo_ideal:
        if not m:
            raise ValueError("servo_ideal: needs delay_s > 0 or filter_s > 0")
        return _ideal_servo(n, Mb, Hb, a, dTa, kappa, c, gm, k, delay_s, filter_s, static_rise, residual_mass)
    E = sp.block_diag([sp.identity(n1), Mb] + ([sp.identity(m)] if m else []), format="csc")
    if not m:
        A = sp.bmat([[None, sp.identity(n1)], [-Kb, -c * (eb @ eb.T)]], format="csc")
    else:
        first, chain = _sensor_rows(dTa, k, delay_s, filter_s, n1)  # z_1 (or f) reads dT_a
        drive = sp.csc_matrix(([gm], ([n], [m - 1])), shape=(n1, m))  # ... and the sensor's last state
        A = sp.bmat([[None, sp.identity(n1), None], [-Kb, -c * (eb @ eb.T), drive], [first, None, chain]],
                    format="csc")
    return Loop(E=E, A=A, n=n, kappa=float(kappa), c=float(c), static_rise=float(static_rise),
                residual_mass=residual_mass, border=np.r_[n, n1 + n, np.arange(2 * n1, 2 * n1 + m)])


def _sensor_rows(dTa, k, delay_s, filter_s, ny):
    """Rows of the sensor lags and the filter (AC10, AC17): (input from y (m, ny), chain (m, m))."""
    nf = 1 if filter_s > 0 else 0
    m = k + nf
    rates = [k / delay_s] * k + ([1.0 / filter_s] if nf else [])
    first = sp.vstack([rates[0] * sp.csr_matrix(dTa[None, :ny]), sp.csr_matrix((m - 1, ny))])
    chain = sp.diags([-np.array(rates), np.array(rates[1:])], [0, -1], shape=(m, m))
    return first, chain


def _ideal_servo(n, Mb, Hb, a, dTa, kappa, c, gm, k, delay_s, filter_s, static_rise, residual_mass) -> Loop:
    """x = (dq, db, qdot, z, f): b' = (gm T_m - kappa b) / C and M qdot' + a b'' = -H dq + e db (AC22), b''
    written through the states' derivatives, so that it sits in E."""
    first, chain = _sensor_rows(dTa, k, delay_s, filter_s, n + 1)
    m = chain.shape[0]
    size = 2 * n + 1 + m
    tm = size - 1
    E = sp.lil_matrix((size, size))
    E.setdiag(1.0)
    E = E.tocsr()
    coupling = sp.csc_matrix((np.r_[-a * kappa / c, a * gm / c],
                              (np.r_[np.arange(n), np.arange(n)], np.r_[np.full(n, n), np.full(n, tm)])),
                             shape=(n, size))
    E = sp.vstack([E[:n + 1], sp.hstack([sp.csr_matrix((n, n + 1)), Mb[:n, :n], sp.csr_matrix((n, m))])
                   + coupling, E[2 * n + 1:]]).tocsc()
    db_row = sp.csr_matrix(([-kappa / c, gm / c], ([0, 0], [n, tm])), shape=(1, size))
    A = sp.bmat([[None, None, sp.identity(n), None],
                 [db_row[:, :n], db_row[:, n:n + 1], None, db_row[:, 2 * n + 1:]],
                 [-Hb[:n, :n], -Hb[:n, n:n + 1], None, None],
                 [first[:, :n], first[:, n:n + 1], None, chain]], format="csc")
    return Loop(E=E, A=A, n=n, kappa=float(kappa), c=float(c), static_rise=float(static_rise),
                residual_mass=residual_mass, border=np.r_[n, np.arange(2 * n + 1, size)], servo_ideal=True)


def eigenvalues(lp: Loop) -> np.ndarray:
    """All eigenvalues (1/s) of a loop of state size <= :data:`DENSE_MAX`, one of each conjugate pair."""
    import scipy.linalg as sla

    if lp.A.shape[0] > DENSE_MAX:
        raise ValueError(f"state of {lp.A.shape[0]} > {DENSE_MAX}: use eigenvalues_near")
    lam = sla.eigvals(lp.A.toarray(), lp.E.toarray())
    return upper_half(lam[np.isfinite(lam)])


def upper_half(lam: np.ndarray) -> np.ndarray:
    """One of each conjugate pair (Im >= 0), real roots once (|Im| within 1e-9 |lambda| counts as real)."""
    real = np.abs(lam.imag) <= 1e-9 * np.abs(lam)
    return np.where(real, lam.real + 0j, lam)[real | (lam.imag > 0)]


class BorderedSolve:
    """(A - sigma E)^-1 by block elimination: the ribbon's coordinates and velocities (banded for finite
    elements) factored once by sparse LU, the few actuator and sensor states (whose rows and columns are dense:
    a, e and dT_a) through a small Schur complement, so that no fill-in spreads from them."""

    def __init__(self, lp: Loop, sigma: complex):
        K = (lp.A - sigma * lp.E).astype(complex).tocsc()
        size = lp.A.shape[0]
        border = lp.border
        inner = np.setdiff1d(np.arange(size), border)
        self.b, self.i = border, inner
        Kr = K.tocsr()
        self.KIB = Kr[inner][:, border].toarray()
        self.KBI = Kr[border][:, inner].tocsr()
        KBB = Kr[border][:, border].toarray()
        self.lu = spla.splu(Kr[inner][:, inner].tocsc(), permc_spec="COLAMD")
        self.X = self.lu.solve(self.KIB)
        self.S = np.linalg.inv(KBB - self.KBI @ self.X)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        yI = self.lu.solve(rhs[self.i])
        xB = self.S @ (rhs[self.b] - self.KBI @ yI)
        out = np.empty(rhs.shape, dtype=complex)
        out[self.b] = xB
        out[self.i] = yI - self.X @ xB
        return out


def eigenvalues_near(lp: Loop, target: complex, k: int = 12) -> np.ndarray:
    """The ``k`` eigenvalues (1/s) nearest ``target`` (1/s): Arnoldi on (A - target E)^-1 E (shift-invert). If
    Arnoldi does not converge within :data:`MAXITER` restarts it keeps the eigenvalues that did, or tries once
    more from a target moved by 1e-3 of its size; an empty array if that fails too."""
    E = lp.E.astype(complex)
    for shift in (target, target * (1.0 + 1e-3) + 1e-3j * abs(target)):
        inv = BorderedSolve(lp, shift)
        op = spla.LinearOperator(lp.A.shape, matvec=lambda x, inv=inv: inv.solve(E @ x), dtype=complex)
        try:
            nu = spla.eigs(op, k=min(k, lp.A.shape[0] - 2), which="LM", return_eigenvectors=False, tol=1e-10,
                           maxiter=MAXITER)
        except spla.ArpackNoConvergence as exc:  # the converged ones (the nearest converge first)
            nu = exc.eigenvalues
        if nu.size:
            lam = shift + 1.0 / nu
            return lam[np.argsort(np.abs(lam - target))]
    return np.zeros(0, dtype=complex)


def max_growth(lp: Loop, omegas, sigma: float = 0.0, k: int = 12) -> tuple[complex, np.ndarray]:
    """The eigenvalue of largest real part among those nearest ``sigma + i omega`` for each of ``omegas``
    (rad/s), and the best real part per target (1/s). Complete for dense loops: all eigenvalues."""
    if lp.A.shape[0] <= DENSE_MAX:
        lam = eigenvalues(lp)
        best = lam[np.argmax(lam.real)]
        return complex(best), np.array([best.real])
    found, per = [], []
    for om in np.atleast_1d(omegas):
        lam = eigenvalues_near(lp, complex(sigma, om), k)
        lam = lam[lam.imag >= -1e-12]
        if lam.size == 0:  # Arnoldi failed near this target: skip it
            per.append(np.nan)
            continue
        found.append(lam[np.argmax(lam.real)])
        per.append(found[-1].real)
    if not found:
        raise RuntimeError("loop_modes.max_growth: Arnoldi converged near none of the targets")
    found = np.array(found)
    return complex(found[np.argmax(found.real)]), np.array(per)
