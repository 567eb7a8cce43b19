"""The climber-transit part of the control section of ``report/STUDIES.md``: the runs of case
``control_transit`` (free and with each actuator), as a table and one comparison per actuator. The numbers and
comparisons are the record of :mod:`sepipe.analysis.control_transit`; wording: ``templates/control.md``
(blocks ``transit.*``)."""
from __future__ import annotations

import pandas as pd

from ...analysis.control_transit import CASE, controlled_transit  # noqa: F401
from ..markdown import fmt, md_table
from .prose import fill

T = "control"
HEADERS = ("run", "actuator", "gain", "largest oscillation (km)", "left after arrival (km)", "left at the end (km)",
           "peak stroke (km)",
           "peak rate (m/s)", "peak power (kW)", "actuator work (GJ)", "drive work (GJ)")
SPECS = ("{:.3g}", "{:.3f}", "{:.3f}", "{:.4f}", "{:.2f}", "{:.2f}", "{:.0f}", "{:+.4f}", "{:.2f}")  # by COLUMNS


def transit_section(cat: pd.DataFrame) -> list[str]:
    """Heading, introduction, run table and the comparison of each actuator's run with the free one."""
    out = [fill(T, "transit.heading")]
    rec = controlled_transit(cat)
    if rec is None:
        return out + [fill(T, "transit.not_computed")]
    out.append(fill(T, "transit.intro", mass_t=rec.mass_t, speed_km_h=rec.speed_km_h, after_h=rec.after_h,
                    arrival_h=rec.arrival_h))
    table = [[label, actuator, *(fmt(x, spec) for x, spec in zip(values, SPECS))]
             for label, actuator, *values in rec.rows]
    out.append(md_table(HEADERS, table))
    out += [fill(T, "transit.compare", **c) for c in rec.compare]
    return out
