"""Linear modes about the static equilibrium: H phi = omega^2 M phi (generalized symmetric eigenproblem)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..discretization.model import Model


@dataclass(frozen=True)
class Modes:
    """omega (rad/s), period (s) and M-normalised shapes (n, k), longest period first."""

    omega: np.ndarray
    period: np.ndarray
    shapes: np.ndarray


def linear_modes(model: Model, q_eq=None, n_modes: int | None = None) -> Modes:
    """Small oscillations about ``q_eq`` (default q = 0).

    Dense models use ``scipy.linalg.eigh``; sparse (FEM) models use shift-invert ``eigsh`` at sigma = 0 for
    the ``n_modes`` longest periods (default 10), from a fixed start vector so that the same model gives the
    same bytes. Raises if the equilibrium is unstable (omega^2 <= 0).
    """
    q_eq = np.zeros(model.n) if q_eq is None else q_eq
    H = model.stiffness(q_eq)
    if sp.issparse(H):
        k = min(n_modes or 10, model.n - 2)
        # a fixed start vector: ARPACK's default is random, which changed the last digits from run to run
        v0 = np.ones(model.n)
        lam, vec = spla.eigsh(H.tocsc(), k=k, M=model.M.tocsc(), sigma=0.0, which="LM", v0=v0)
    else:
        lam, vec = sla.eigh(H, model.M)
        if n_modes is not None:
            lam, vec = lam[:n_modes], vec[:, :n_modes]
    order = np.argsort(lam)
    lam, vec = lam[order], vec[:, order]
    if np.any(lam <= 0):
        raise RuntimeError(f"linear modes: omega^2 = {lam.min():.3e} s^-2 <= 0, the equilibrium is unstable")
    omega = np.sqrt(lam)
    return Modes(omega=omega, period=2.0 * np.pi / omega, shapes=vec)
