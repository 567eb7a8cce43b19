"""Time integration and linearization of the printed equation (3.57) assembled by :func:`.transcription.assemble`.

:func:`simulate_printed` integrates M q'' + K q + F(q) = B from rest; :func:`linearize` gives the static
solution, the linear periods and the linear from-rest response (:class:`Linear`); the remaining functions
are shortcuts for the first period, all periods and the static station offset.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np
from scipy.integrate import solve_ivp

from ..physics.params import HOUR, KM, Params
from .printed_kernel import compiled_rhs
from .transcription import PrintedSystem, assemble


def simulate_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = (), duration_h: float = 24.0,
                     *, output_step_min: float = 2.0, method: str = "DOP853", rtol: float = 1e-9,
                     atol_m: float = 1e-4, q0=None, system: PrintedSystem | None = None) -> dict:
    """Integrate eq. (3.57) in tau = Omega t from rest (q = 0, thesis 4.1) with scipy's ``solve_ivp``.

    Parameters
    ----------
    params : Params
        SI parameters.
    n_modes : int
        N (2N generalized coordinates).
    typos : set of str
        Switches from :data:`TYPOS` / :data:`VARIANTS`.
    duration_h : float
        Simulated time (h); 24 h is tau = 0..2 pi for Omega = 2 pi / 24 h.
    output_step_min : float
        Output sampling (min).
    method, rtol, atol_m : str, float, float
        ``solve_ivp`` method and tolerances; ``atol_m`` is the absolute tolerance of a displacement in metres
        (q tolerance atol_m / R; velocities atol_m 1e-2 s^-1 / (R Omega)), as in :func:`sepipe.physics.longitudinal.integrate`.
    q0 : array, optional
        Initial nondimensional coordinates (default 0); the initial velocity is zero.

    Returns
    -------
    dict
        ``t_h`` (h), ``station_km`` (u_1(L01) - eps0 L01, km), ``u1_km`` (absolute u_1(L01), km),
        ``upper_km`` (u_2(L02) - eps0 L02, km), ``counterweight_km`` (km), ``q`` (2N, nt, nondimensional),
        ``tau``, ``nfev``, ``typos``, ``system``.
    """
    p = params
    sysm = assemble(p, n_modes, typos) if system is None else system
    n = sysm.n
    Minv = np.linalg.inv(sysm.M)
    MB, MK = Minv @ sysm.B, Minv @ sysm.K
    F = sysm.F

    def rhs(tau, y):
        q = y[:n]
        return np.concatenate([y[n:], MB - MK @ q - Minv @ F(q)])

    tau_end = p.Omega * duration_h * HOUR
    n_out = int(round(duration_h * 60.0 / output_step_min)) + 1
    tau_eval = np.linspace(0.0, tau_end, n_out)
    y0 = np.zeros(2 * n)
    if q0 is not None:
        y0[:n] = q0
    atol = np.concatenate([np.full(n, atol_m / p.R), np.full(n, atol_m * 1e-2 / (p.R * p.Omega))])
    fun = compiled_rhs(sysm, MB, MK, Minv) or rhs  # the same values, compiled (printed_kernel)
    sol = solve_ivp(fun, (0.0, tau_end), y0, method=method, t_eval=tau_eval, rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)):
        raise RuntimeError(f"printed integration failed: {sol.message}")
    q = sol.y[:n]
    station = p.R * (sysm.station @ q) / KM
    upper = p.R * (sysm.upper @ q) / KM
    return dict(t_h=sol.t / p.Omega / HOUR, tau=sol.t, station_km=station, u1_km=station + p.eps0 * p.L01 / KM,
                upper_km=upper, counterweight_km=station + upper, q=q, nfev=int(sol.nfev),
                typos=sysm.typos, system=sysm)


@dataclass(frozen=True)
class Linear:
    """Linearization of eq. (3.57) about its static solution (see :func:`linearize`).

    ``periods`` (h, longest first; NaN where omega^2 <= 0), ``status``: ``ok``, ``unstable`` (some
    omega^2 <= 0), ``flutter`` (complex omega^2 from non-symmetric M or K) or ``no equilibrium``;
    ``station_eq_km`` static station offset u_1H (km); ``t_h``, ``station_km``, ``upper_km``: the linear
    response from rest at q = 0 (km), superposed from the modes (a cheap stand-in for the nonlinear run).
    """

    periods: np.ndarray
    status: str
    station_eq_km: float
    t_h: np.ndarray
    station_km: np.ndarray
    upper_km: np.ndarray

    @property
    def first_period(self) -> float:
        return float(self.periods[0]) if self.status == "ok" else float("nan")


def linearize(params: Params, n_modes: int = 5, typos: Iterable[str] = (), duration_h: float = 24.0,
              output_step_min: float = 2.0, system: PrintedSystem | None = None) -> Linear:
    """Static solution of eq. (3.57), its linear modes and the linear from-rest response.

    M x'' + H x = 0 with H = K + dF/dq at the static q*, x = q - q*, x(0) = -q*, x'(0) = 0:
    x(tau) = V cos(sqrt(W) tau) V^-1 x(0) with M^-1 H = V W V^-1 (general eigenproblem, M and H may be
    non-symmetric under some switches).
    """
    p = params
    sysm = assemble(p, n_modes, typos) if system is None else system
    n_out = int(round(duration_h * 60.0 / output_step_min)) + 1
    t_h = np.linspace(0.0, duration_h, n_out)
    nan = np.full(n_out, np.nan)
    try:
        q_eq = sysm.equilibrium()
    except (RuntimeError, np.linalg.LinAlgError):
        return Linear(np.full(sysm.n, np.nan), "no equilibrium", float("nan"), t_h, nan, nan)
    w2, V = np.linalg.eig(np.linalg.solve(sysm.M, sysm.K + sysm.dF(q_eq)))  # (omega / Omega)^2
    order = np.argsort(w2.real)
    w2, V = w2[order], V[:, order]
    if np.any(np.abs(w2.imag) > 1e-9 * np.abs(w2.real)):
        status = "flutter"
    elif np.any(w2.real <= 0):
        status = "unstable"
    else:
        status = "ok"
    wr = w2.real
    with np.errstate(invalid="ignore", divide="ignore"):
        periods = np.where(wr > 0, 2.0 * np.pi / (np.sqrt(np.abs(wr)) * p.Omega) / HOUR, np.nan)
    station_eq = float(p.R * (sysm.station @ q_eq) / KM)
    if status != "ok":
        return Linear(periods, status, station_eq, t_h, nan, nan)
    alpha = np.linalg.solve(V, -q_eq)  # modal amplitudes of x(0)
    tau = p.Omega * t_h * HOUR
    x = (V * alpha) @ np.cos(np.outer(np.sqrt(wr), tau))
    q = (q_eq[:, None] + x).real
    return Linear(periods, status, station_eq, t_h, p.R * (sysm.station @ q) / KM, p.R * (sysm.upper @ q) / KM)


def linear_periods_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> np.ndarray:
    """Periods (h) of eq. (3.57) linearized about its static solution, longest first (NaN if omega^2 <= 0)."""
    return linearize(params, n_modes, typos).periods


def linear_period_printed(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> float:
    """First (longest) linear period of eq. (3.57) about its static solution (h).

    NaN when that equilibrium is unstable, flutters (complex omega^2) or does not exist.
    """
    return linearize(params, n_modes, typos).first_period


def station_equilibrium_km(params: Params, n_modes: int = 5, typos: Iterable[str] = ()) -> float:
    """Static station displacement u_1H = u_1(L01) - eps0 L01 of eq. (3.57) (km)."""
    sysm = assemble(params, n_modes, typos)
    return float(params.R * (sysm.station @ sysm.equilibrium()) / KM)
