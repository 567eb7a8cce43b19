"""The climber transit under control (case ``control_transit``) as a plain record, for its part of the control
section of ``report/STUDIES.md`` (:mod:`sepipe.rendering.report.control_transit` words it): the free run, the
run table and each actuator's run against the free one. Input: the run catalog (the columns of
:mod:`sepipe.analysis.transit_metrics` and :mod:`sepipe.analysis.control_metrics`, thesis units).
"""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from .catalog_rows import ACTUATORS
from .catalog_rows import cell as _f

__all__ = ["CASE", "COLUMNS", "ControlledTransit", "controlled_transit"]

CASE = "control_transit"
COLUMNS = ("control_gain", "peak_dynamic_km", "residual_amplitude_km", "amplitude_end_km", "peak_stroke_km",
           "peak_rate_m_s", "peak_power_kW", "actuator_work_GJ", "drive_work_GJ")  # the numbers of each table row
_ORDER = {"none": 0, "anchor": 1, "counterweight": 2}


def _label(row) -> str:
    return str(row.get("path", "")).rsplit("/", 1)[-1].removesuffix(".nc") or str(row.get("control_actuator"))


@dataclass(frozen=True)
class ControlledTransit:
    """The climb of the free run (``mass_t``, ``speed_km_h``; its arrival ``arrival_h`` and the time run past it
    ``after_h``); ``rows``: (run, actuator, :data:`COLUMNS`) free run first, then the actuators; ``compare``: per
    actuator with a run, when the free run oscillates, a dict: ``name``, the oscillation left after the arrival
    in % of the free run's (``ratio_pct``, ``left``, ``free``), at the end (``end``, ``end_free``), the largest
    during the trip in % (``peak_pct``) and the peak stroke, rate and power."""
    mass_t: float
    speed_km_h: float
    after_h: float
    arrival_h: float
    rows: tuple
    compare: tuple


def controlled_transit(cat: pd.DataFrame) -> ControlledTransit | None:
    """None without a free run of the case."""
    rows = cat[cat["case"] == CASE] if "case" in cat else cat.iloc[:0]
    actuator = rows["control_actuator"].astype(str) if "control_actuator" in rows else pd.Series(dtype=str)
    free = rows[actuator == "none"]
    if rows.empty or free.empty:
        return None
    f = free.iloc[0]
    arrival = _f(f, "transit_end_h")
    table = tuple((_label(r), str(r.get("control_actuator")), *(_f(r, k) for k in COLUMNS))
                  for _, r in sorted(rows.iterrows(), key=lambda kv: _ORDER.get(str(kv[1].get("control_actuator")), 9)))
    left_free, peak_free = _f(f, "residual_amplitude_km"), _f(f, "peak_dynamic_km")
    compare = []
    for name in ACTUATORS:
        ctl = rows[actuator == name]
        if ctl.empty or not (left_free > 0 and peak_free > 0):
            continue
        c = ctl.iloc[0]
        compare.append(dict(name=name, ratio_pct=100 * _f(c, "residual_amplitude_km") / left_free,
                            left=_f(c, "residual_amplitude_km"), free=left_free, end=_f(c, "amplitude_end_km"),
                            end_free=_f(f, "amplitude_end_km"), peak_pct=100 * _f(c, "peak_dynamic_km") / peak_free,
                            stroke=_f(c, "peak_stroke_km"), rate=_f(c, "peak_rate_m_s"), power=_f(c, "peak_power_kW")))
    return ControlledTransit(mass_t=_f(f, "climber_mass_kg") / 1e3, speed_km_h=_f(f, "climber_speed_km_h"),
                             after_h=_f(f, "duration_h") - arrival, arrival_h=arrival, rows=table,
                             compare=tuple(compare))
