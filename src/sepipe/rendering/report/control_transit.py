"""The climber-transit part of the control section of ``report/STUDIES.md``: the runs of case
``control_transit`` (free and with each actuator; columns of :mod:`sepipe.analysis.transit_metrics` and
:mod:`sepipe.analysis.control_metrics`, thesis units), as a table and one comparison per actuator. Wording:
``templates/control.md`` (blocks ``transit.*``)."""
from __future__ import annotations

import math

import pandas as pd

from ...analysis.catalog_rows import ACTUATORS
from ..markdown import fmt, md_table
from .prose import fill

T = "control"
CASE = "control_transit"
HEADERS = ("run", "actuator", "gain", "largest oscillation (km)", "left after arrival (km)", "left at the end (km)",
           "peak stroke (km)",
           "peak rate (m/s)", "peak power (kW)", "actuator work (GJ)", "drive work (GJ)")


def _f(row, key) -> float:
    try:
        return float(row[key])
    except (KeyError, TypeError, ValueError):
        return math.nan


def _label(row) -> str:
    return str(row.get("path", "")).rsplit("/", 1)[-1].removesuffix(".nc") or str(row.get("control_actuator"))


def transit_section(cat: pd.DataFrame) -> list[str]:
    """Heading, introduction, run table and the comparison of each actuator's run with the free one."""
    rows = cat[cat["case"] == CASE] if "case" in cat else cat.iloc[:0]
    out = [fill(T, "transit.heading")]
    actuator = rows["control_actuator"].astype(str) if "control_actuator" in rows else pd.Series(dtype=str)
    free = rows[actuator == "none"]
    if rows.empty or free.empty:
        return out + [fill(T, "transit.not_computed")]
    f = free.iloc[0]
    arrival = _f(f, "transit_end_h")
    out.append(fill(T, "transit.intro", mass_t=_f(f, "climber_mass_kg") / 1e3, speed_km_h=_f(f, "climber_speed_km_h"),
                    after_h=_f(f, "duration_h") - arrival, arrival_h=arrival))
    order = {"none": 0, "anchor": 1, "counterweight": 2}
    table = []
    for _, r in sorted(rows.iterrows(), key=lambda kv: order.get(str(kv[1].get("control_actuator")), 9)):
        table.append([_label(r), str(r.get("control_actuator")), fmt(_f(r, "control_gain"), "{:.3g}"),
                      fmt(_f(r, "peak_dynamic_km"), "{:.3f}"), fmt(_f(r, "residual_amplitude_km"), "{:.3f}"),
                      fmt(_f(r, "amplitude_end_km"), "{:.4f}"),
                      fmt(_f(r, "peak_stroke_km"), "{:.2f}"), fmt(_f(r, "peak_rate_m_s"), "{:.2f}"),
                      fmt(_f(r, "peak_power_kW"), "{:.0f}"), fmt(_f(r, "actuator_work_GJ"), "{:+.4f}"),
                      fmt(_f(r, "drive_work_GJ"), "{:.2f}")])
    out.append(md_table(HEADERS, table))
    left_free, peak_free = _f(f, "residual_amplitude_km"), _f(f, "peak_dynamic_km")
    for name in ACTUATORS:
        ctl = rows[actuator == name]
        if ctl.empty or not (left_free > 0 and peak_free > 0):
            continue
        c = ctl.iloc[0]
        out.append(fill(T, "transit.compare", name=name, ratio_pct=100 * _f(c, "residual_amplitude_km") / left_free,
                        left=_f(c, "residual_amplitude_km"), free=left_free, end=_f(c, "amplitude_end_km"),
                        end_free=_f(f, "amplitude_end_km"),
                        peak_pct=100 * _f(c, "peak_dynamic_km") / peak_free, stroke=_f(c, "peak_stroke_km"),
                        rate=_f(c, "peak_rate_m_s"), power=_f(c, "peak_power_kW")))
    return out
