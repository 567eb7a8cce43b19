"""Numbers of a constants preset the report's prose needs beside the run catalog (spin rate, ground tension)."""
from __future__ import annotations

import math

from ...physics import design
from ...physics.params import HOUR, SIDEREAL_DAY_H
from ...pipeline.compose import compose
from ...pipeline.parameters import to_params

__all__ = ["ground_tension", "spin_rate"]


def spin_rate(preset: str | None) -> tuple[float, str]:
    """The Earth's spin rate Omega of ``preset``'s composed config (its ``constants.day_h``).

    Returns
    -------
    omega : float
        rad/s; one turn per sidereal day when the preset cannot be composed (no ``conf/``, unknown name).
    source : str
        Where it came from, for the text.
    """
    try:
        return to_params(compose([f"constants={preset}"])).Omega, f"the {preset} preset's spin rate"
    except (OSError, ValueError):  # no conf/, an unknown preset (Hydra's MissingConfigException is an OSError)
        return 2.0 * math.pi / (SIDEREAL_DAY_H * HOUR), "one turn per sidereal day"


def ground_tension(preset: str | None) -> float:
    """The design tension at the ground, E eps0 A(0) (N), of ``preset`` (NaN if it cannot be composed)."""
    try:
        p = to_params(compose([f"constants={preset}"]))
    except (OSError, ValueError):
        return math.nan
    return float(p.E * p.eps0 * design.area(p, 0.0))
