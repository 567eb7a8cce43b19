"""Third, independent check of the linear periods: the continuum eigenproblem solved by shooting.

The assumed modes (:mod:`sepipe.physics.discretization.assumed_modes`) and the finite elements (:mod:`sepipe.physics.discretization.fem`) share
:class:`sepipe.physics.discretization.model.Model`, i.e. the same sampled energy. This module shares nothing with them except
:class:`~sepipe.physics.params.Params`: it re-derives the taper from eq. (2.5) itself and integrates the
linearised equation of motion of the *continuum* with ``scipy.integrate.solve_ivp``; the eigenvalues are
the roots of the end-condition residual, found with ``scipy.optimize.brentq``.

Equations (SI units; S is the unstretched coordinate from the ground, 0 <= S <= L0 = L01 + L02, station at
S = L01; numbering as in ``docs/derivation.md``)

The radial displacement is u(S, t) = eps0 S + v(S, t) (eqs. 3.1-3.2 with S = s1 or L01 + s2), the
radius r = r0(S) + v with r0 = R + (1 + eps0) S, the tension N = E A (eps0 + dv/dS) (from eq. 3.27) and
U(r) = -mu/r - Omega^2 r^2 / 2 the potential per unit mass of gravity plus the centrifugal part of the
kinetic energy (eqs. 3.11-3.26). Hamilton's principle on the energies (3.16)-(3.30) gives::

    rho v_tt = (E A (eps0 + v_S))_S - rho U'(r)                      0 < S < L0, S != L01   (S1)
    m_s v_tt(L01) = N(L01+) - N(L01-) - m_s U'(r_S)                                          (S2)
    m_c v_tt(L0)  = -N(L0) - m_c U'(r_C),       v(0, t) = 0                                  (S3)

with U'(r) = mu/r^2 - Omega^2 r and U''(r) = -(Omega^2 + 2 mu/r^3). In the ``consistent`` preset v = 0 is
an exact equilibrium: (sigma A)' = rho U'(r0) is the taper law (2.5), U'(R_G) = 0 at the station, and
sigma A(L0) = -m_c U'(r_C) is eq. (2.13). Linearising about v = 0 with v = V(S) cos(omega t) and writing
kappa(r) = omega^2 + Omega^2 + 2 mu / r^3 (1/s^2), tau = E A V' (N)::

    V' = tau / (E A),        tau' = -rho kappa(r0) V                                         (S4)
    V(0) = 0,   tau(L01+) = tau(L01-) - m_s kappa(r_S) V(L01),   tau(L0) = m_c kappa(r_C) V(L0)  (S5)

Shooting: start at S = 0 with V = 0, tau = 1 (any scale), integrate (S4) to the station, apply the jump
(S5), integrate to the counterweight; the eigenfrequencies are the zeros of the residual
f(omega) = tau(L0) - m_c kappa(r_C) V(L0). The k-th eigenfunction has k - 1 sign changes of V on
(0, L0]; this is checked, so a root missed by the scan raises instead of shifting the mode numbers.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from ..params import Params

#: Relative size of the static force defects above which v = 0 is not treated as an equilibrium.
EQUILIBRIUM_TOL = 1e-9
#: solve_ivp tolerances of the shooting integration (nondimensional variables of order one).
RTOL = 1e-12
ATOL = 1e-14
#: Scan step as a fraction of min(pi c / L0, omega_est): the fixed-free uniform-string spacing and the
#: lumped estimate sqrt(k_tip / total mass) of the lowest frequency (whichever is smaller).
SCAN_FRACTION = 1.0 / 24.0
#: Give up beyond MAX_SPACINGS * n * max(pi c / L0, omega_est) without finding ``n`` roots.
MAX_SPACINGS = 50


def _taper(p: Params, S):
    """Taper exponent F(S) of eq. (2.5) and dF/dS (1/m), written out here for independence."""
    r = p.R + (1.0 + p.eps0) * np.asarray(S, dtype=float)
    pre = p.R**2 / (p.h * p.R_G * (1.0 + p.eps0))
    F = pre * (1.5 - p.R_G / r - r**2 / (2.0 * p.R_G**2))
    dF = pre * (1.0 + p.eps0) * (p.R_G / r**2 - r / p.R_G**2)
    return F, dF


def _density(p: Params) -> float:
    """Bulk density gamma = E eps0 / (g h) (kg/m^3, eq. 2.3 with sigma = E eps0)."""
    return p.E * p.eps0 / (p.g * p.h)


def equilibrium_defects(p: Params, n_samples: int = 2001) -> dict[str, float]:
    """Relative static force defects of the reference configuration v = 0 (-).

    Parameters
    ----------
    p : Params
        Case parameters (SI).
    n_samples : int
        Points along the ribbon where the taper balance is sampled.

    Returns
    -------
    dict
        ``taper``: max |(sigma A)' - rho U'(r0)| / max |rho mu / r0^2| along the ribbon (eq. S1 at v = 0);
        ``station``: |m_s U'(r_S)| / (sigma A(L01)) (eq. S2); ``counterweight``:
        |sigma A(L0) + m_c U'(r_C)| / (sigma A(L0)) (eq. S3, i.e. eq. 2.13); ``climber``:
        |m_e U'(r_e)| / (sigma A_m), the unbalanced climber force (eq. 4.3). All zero to round-off in the
        ``consistent`` preset without a climber.
    """
    sigma = p.E * p.eps0
    gamma = _density(p)
    S = np.linspace(0.0, p.L01 + p.L02, n_samples)
    r = p.R + (1.0 + p.eps0) * S
    F, dF = _taper(p, S)
    dU = p.mu / r**2 - p.Omega**2 * r  # U'(r), m/s^2
    # (sigma A)' - rho U' = A_m e^F (sigma dF/dS - gamma U')
    taper = np.max(np.abs(np.exp(F) * (sigma * dF - gamma * dU))) / np.max(gamma * np.exp(F) * p.mu / r**2)

    def dU_at(s):
        rr = p.R + (1.0 + p.eps0) * s
        return p.mu / rr**2 - p.Omega**2 * rr

    L0 = p.L01 + p.L02
    N_S = sigma * p.A_m * math.exp(_taper(p, p.L01)[0])
    N_C = sigma * p.A_m * math.exp(_taper(p, L0)[0])
    return {
        "taper": float(taper),
        "station": float(abs(p.m_s * dU_at(p.L01)) / N_S),
        "counterweight": float(abs(N_C + p.m_c * dU_at(L0)) / N_C),
        "climber": float(abs(p.m_e * dU_at(p.d_e)) / (sigma * p.A_m)),
    }


def _check(p: Params) -> None:
    if p.m_e != 0.0:
        raise ValueError(f"m_e: the shooting check has no climber (got m_e = {p.m_e:g} kg); "
                         "a climber below or above GEO breaks the equilibrium v = 0")
    for name, defect in equilibrium_defects(p).items():
        if defect > EQUILIBRIUM_TOL:
            raise ValueError(f"{name}: v = 0 is not a static equilibrium (relative force defect "
                             f"{defect:.2e} > {EQUILIBRIUM_TOL:g}); the shooting check linearises about "
                             "v = 0 and needs the self-consistent preset (constants=consistent)")


class _Shooter:
    """Nondimensional shooting for (S4)-(S5): x = S / L0, Vh = V / L0, th = tau / (E A_m)."""

    def __init__(self, p: Params):
        self.p = p
        self.L0 = p.L01 + p.L02
        self.xs = p.L01 / self.L0
        self.c2 = p.E / _density(p)  # squared wave speed E A / rho (m^2/s^2), uniform for rho = gamma A
        self.travel = self.L0 / math.sqrt(self.c2)  # s
        self.beta = self.L0**2 / self.c2  # s^2
        self.EA = p.E * p.A_m
        one = 1.0 + p.eps0
        self.r_S = p.R + one * p.L01
        self.r_C = p.R + one * self.L0

    def lumped_estimate(self) -> float:
        """sqrt(k_tip / m_total) (rad/s): ribbon as one spring, all mass at the tip (scale of omega_1)."""
        p = self.p
        x, wq = np.polynomial.legendre.leggauss(64)
        S = 0.5 * self.L0 * (x + 1.0)
        F, _ = _taper(p, S)
        flex = 0.5 * self.L0 * np.sum(wq / (p.E * p.A_m * np.exp(F)))  # m/N, int dS / (E A)
        mass = p.m_s + p.m_c + 0.5 * self.L0 * np.sum(wq * _density(p) * p.A_m * np.exp(F))
        return math.sqrt(1.0 / (flex * mass))

    def kappa(self, omega, r):
        """omega^2 + Omega^2 + 2 mu / r^3 (1/s^2)."""
        return omega**2 + self.p.Omega**2 + 2.0 * self.p.mu / r**3

    def _rhs(self, omega):
        p = self.p
        w2 = np.asarray(omega, float) ** 2
        m = w2.size

        def rhs(x, y):
            S = x * self.L0
            F, _ = _taper(p, S)
            a = math.exp(float(F))
            r = p.R + (1.0 + p.eps0) * S
            k = w2 + p.Omega**2 + 2.0 * p.mu / r**3
            return np.concatenate([y[m:] / a, -self.beta * a * k * y[:m]])

        return rhs

    def _segment(self, omega, y0, x0, x1, dense=False):
        sol = solve_ivp(self._rhs(omega), (x0, x1), y0, method="DOP853", rtol=RTOL, atol=ATOL,
                        dense_output=dense)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise RuntimeError(f"shooting: integration failed on [{x0:g}, {x1:g}]: {sol.message}")
        return sol

    def shoot(self, omega, dense=False):
        """Integrate (S4)-(S5) for each omega (rad/s); returns residuals f (-) and the two segments."""
        omega = np.atleast_1d(np.asarray(omega, float))
        m = omega.size
        y0 = np.concatenate([np.zeros(m), np.ones(m)])
        lower = self._segment(omega, y0, 0.0, self.xs, dense)
        V, th = lower.y[:m, -1], lower.y[m:, -1]
        th = th - self.kappa(omega, self.r_S) * self.p.m_s * self.L0 / self.EA * V  # station jump (S5)
        upper = self._segment(omega, np.concatenate([V, th]), self.xs, 1.0, dense)
        V, th = upper.y[:m, -1], upper.y[m:, -1]
        f = th - self.kappa(omega, self.r_C) * self.p.m_c * self.L0 / self.EA * V  # end condition (S5)
        return f, lower, upper

    def sign_changes(self, omega, n_per_segment: int = 4000) -> int:
        """Number of sign changes of V on (0, L0] for the solution at ``omega``."""
        _, lower, upper = self.shoot(omega, dense=True)
        x = np.concatenate([np.linspace(0.0, self.xs, n_per_segment)[1:],
                            np.linspace(self.xs, 1.0, n_per_segment)[1:]])
        V = np.concatenate([lower.sol(x[x <= self.xs])[0], upper.sol(x[x > self.xs])[0]])
        s = np.sign(V[np.abs(V) > 1e-12 * np.abs(V).max()])
        return int(np.count_nonzero(s[1:] != s[:-1]))


def shooting_frequencies(p: Params, n: int = 3) -> np.ndarray:
    """Angular frequencies omega_k (rad/s), k = 1..n, of (S4)-(S5), lowest first.

    See :func:`shooting_periods`.
    """
    if int(n) != n or n < 1:
        raise ValueError(f"n: number of periods must be a positive integer (got {n!r})")
    _check(p)
    sh = _Shooter(p)
    scales = (math.pi / sh.travel, sh.lumped_estimate())  # rad/s
    step = SCAN_FRACTION * min(scales)
    limit = MAX_SPACINGS * n * max(scales)
    roots: list[float] = []
    lo, f_lo = 0.0, None
    batch = 48
    while len(roots) < n:
        if lo > limit:
            raise RuntimeError(f"shooting: found only {len(roots)} of {n} roots below {lo:.3e} rad/s")
        grid = lo + step * np.arange(batch + 1)
        f, _, _ = sh.shoot(grid)
        if f_lo is not None:
            f[0] = f_lo
        for k in range(batch):
            if len(roots) == n:
                break
            if f[k] == 0.0:
                roots.append(float(grid[k]))
            elif f[k] * f[k + 1] < 0.0:
                roots.append(brentq(lambda w: float(sh.shoot(w)[0][0]), grid[k], grid[k + 1],
                                    xtol=1e-16, rtol=4e-15, maxiter=200))
        lo, f_lo = float(grid[-1]), float(f[-1])
    omega = np.array(roots[:n])
    if omega[0] <= 0.0:
        raise RuntimeError("shooting: zero frequency found; v = 0 is not a stable equilibrium")
    for k, w in enumerate(omega):
        nz = sh.sign_changes(w)
        if nz != k:
            raise RuntimeError(f"shooting: root {k + 1} (omega = {w:.6e} rad/s) has {nz} sign changes, "
                               f"expected {k}; the scan missed a root (decrease SCAN_FRACTION)")
    return omega


def shooting_periods(p: Params, n: int = 3) -> np.ndarray:
    """First ``n`` linear periods (s) of the continuum ribbon about v = 0, by shooting.

    Solves the linearised continuum eigenproblem (S4)-(S5) of ``docs/derivation.md``,
    (E A V')' + rho (omega^2 + Omega^2 + 2 mu / r0^3) V = 0 on each ribbon segment with V(0) = 0, the
    station jump E A V' |_{L01-}^{L01+} = -m_s (omega^2 + Omega^2 + 2 mu / r_S^3) V(L01) and the
    counterweight condition E A V'(L0) = m_c (omega^2 + Omega^2 + 2 mu / r_C^3) V(L0). Each omega is
    integrated with ``solve_ivp`` (DOP853, rtol 1e-12); roots of the end residual are bracketed on a
    grid of step min(pi c / L0, omega_est) / 24 (c = sqrt(E / gamma), the wave speed, uniform because
    rho = gamma A; omega_est = sqrt(k_tip / m_total), the ribbon as one spring loaded by all the mass)
    and refined with ``brentq``. The k-th root must have k - 1 sign changes of V, else RuntimeError.

    Parameters
    ----------
    p : Params
        Case parameters (SI). v = 0 must be an exact static equilibrium, i.e. the ``consistent`` preset
        (eqs. 2.5, 2.13, 2.15 with R_G = (mu/Omega^2)^(1/3) and g = mu/R^2), any station mass, no climber.
    n : int
        Number of periods, longest first.

    Returns
    -------
    numpy.ndarray
        Periods 2 pi / omega_k (s), shape (n,), decreasing.

    Raises
    ------
    ValueError
        If v = 0 is not an equilibrium (message names the defect: ``taper``, ``station``,
        ``counterweight``, ``climber``), if m_e != 0 (names ``m_e``) or if ``n`` < 1 (names ``n``).
    RuntimeError
        If an integration fails or the scan misses a root.
    """
    return 2.0 * np.pi / shooting_frequencies(p, n)
