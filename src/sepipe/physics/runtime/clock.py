"""The time an integrator is at, for the progress report of long runs (:mod:`sepipe.pipeline.progress`).

Every integrator writes the time (s) it evaluates into :data:`CLOCK`: the compiled right-hand sides through the
address :func:`address` that :func:`sepipe.physics.runtime.cyrk_c.pack` puts in their packed arguments, the Python
ones through :func:`tracked`, and each solver's end through :func:`reached`. Writing it changes no
arithmetic: a run's numbers are the same whether anything reads the clock or not.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

CLOCK = np.zeros(1)  # the time (s) of the last right-hand-side evaluation; never reallocated (its address is shared)


def address() -> int:
    """Address of :data:`CLOCK`'s float64, for compiled right-hand sides (written as ``*address = t``)."""
    return int(CLOCK.ctypes.data)


def reached(t: float) -> None:
    """An integrator's note that its solve has ended at ``t`` (s): the last evaluations of DOP853's dense output
    lie inside the last step, so the clock alone would stop short of the end."""
    CLOCK[0] = max(CLOCK[0], t)


def tracked(fun: Callable) -> Callable:
    """``fun(t, y)`` that also records ``t`` in :data:`CLOCK` (for scipy's ``solve_ivp``)."""
    clock = CLOCK

    def rhs(t, y):
        clock[0] = t
        return fun(t, y)

    return rhs
