"""The fastest-growing closed-loop mode of a delayed actuator loop (docs/derivation.md, 10, AC20-AC21): all
eigenvalues of a small loop, or for a large (finite-element) one the eigenvalues nearest targets spread over the
band where the continuum's reflection coefficient exceeds one (:mod:`sepipe.physics.control.reflection`), where the
growing modes are. SI units, 1/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import loop_modes, reflection

SPREAD = (0.85, 1.0, 1.15)  # targets, as multiples of the predicted frequency of fastest growth


@dataclass(frozen=True)
class Growth:
    """The eigenvalue of largest real part (1/s), whether every eigenvalue was computed (``complete``), and
    the targets' frequencies (rad/s) with their best real parts (1/s)."""

    eigenvalue: complex
    complete: bool
    omegas: np.ndarray
    best: np.ndarray

    @property
    def rate(self) -> float:
        return float(self.eigenvalue.real)


def largest_growth(lp: loop_modes.Loop, p, site: str, gain: float, delay_s: float, filter_s: float = 0.0,
                   spread=SPREAD, k: int = 8, stages: int = 4) -> Growth:
    """Largest Re(lambda) of the loop ``lp`` (of the ``site`` actuator of ``p`` at ``gain``, sensor delay
    ``delay_s``): complete for a state of up to :data:`sepipe.physics.control.loop_modes.DENSE_MAX`, else near the
    targets ``spread`` x the predicted omega of (AC21), shifted by its growth rate (without a delay: near 0)."""
    if lp.A.shape[0] <= loop_modes.DENSE_MAX:
        lam = loop_modes.eigenvalues(lp)
        best = lam[np.argmax(lam.real)]
        return Growth(complex(best), True, np.array([abs(best.imag)]), np.array([best.real]))
    if delay_s <= 0 and filter_s <= 0:  # the ideal dashpot is passive (AC4): the longest modes are the slowest
        lam = loop_modes.eigenvalues_near(lp, 1e-9j, k)
        best = lam[np.argmax(lam.real)]
        return Growth(complex(best), False, np.array([0.0]), np.array([best.real]))
    pr = reflection.predict(p, site, gain, delay_s, filter_s=filter_s, servo_lag_s=lp.servo_lag_s, stages=stages)
    omegas = pr.omega * np.asarray(spread, dtype=float)
    for _ in range(4):  # a mesh too coarse for the band has no modes there: look lower down
        try:
            best, per = loop_modes.max_growth(lp, omegas, sigma=max(pr.growth_rate, 1e-7), k=k)
            return Growth(best, False, omegas, per)
        except RuntimeError:
            omegas = omegas / 3.0
    raise RuntimeError(f"largest_growth: no eigenvalue found near the band of the {site} at {delay_s:g} s")
