"""The tables of the control section's time-domain runs (:mod:`sepipe.rendering.report.control`): the per-case
run tables (control_offset, control_counterweight), the energy balance line, and the small formatters the other
control modules share.

The run records themselves (one per controlled run, classified against its actuator's optimal gain and the
assumed limits and paired with its free twin) are :mod:`sepipe.analysis.control_runs`'; their public names are
importable from here too.
"""
from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np
import pandas as pd

from ...analysis import control_limits as cl
from ...analysis.catalog_rows import case_rows as _rows
from ...analysis.catalog_rows import cell as _num
from ...analysis.control_metrics import SETTLED_KM
from ...analysis.control_runs import (ACTUATORS, CASES, GAIN_TOLERANCE, METRICS, RECORD, SAME,  # noqa: F401
                                      SETTINGS, TWIN_KEYS, best_rows, default_settings, nominal, reference_settings)
from ...analysis.control_runs import close as _close  # noqa: F401
from ...analysis.control_runs import controlled as _controlled
from ...analysis.control_runs import order as _order  # noqa: F401
from ...analysis.control_runs import run_name as _name
from ...analysis.control_runs import run_records as _records  # noqa: F401
from ..control_figures import RUN_SETTINGS  # noqa: F401
from ..markdown import fmt, md_table
from .prose import fill, join

__all__ = ["ACTUATORS", "CASES", "RUN_SETTINGS", "best_rows", "default_settings", "nominal", "reference_settings"]

T = "control"


def _settled(t, duration) -> str:
    return fmt(t, "{:.1f}") if math.isfinite(t) else f"> {fmt(duration, '{:g}')}"


def _pct(fraction) -> str:
    return fmt(100.0 * fraction, "{:.2g}")


def _exceeded(stroke_hit: bool, stroke: float, rate_hit: bool, rate: float) -> str:
    """The limits a run's motion goes beyond, with its peak (\"no\" if none)."""
    hit = [f"{what} {fmt(v, spec)} {unit}" for what, flag, v, spec, unit in
           (("stroke", stroke_hit, stroke, "{:.1f}", "km"), ("rate", rate_hit, rate, "{:.1f}", "m/s")) if flag]
    return ", ".join(hit) or "no"


# --- the run tables ----------------------------------------------------------------------------------------
HEAD = ["run", "actuator", "gain", "zeta", "delay (s)", "limits (km, m/s)", "amplitude 24 h (km)",
        "amplitude 72 h (km)", "72 h / free", f"below {SETTLED_KM:g} km after (h)", "peak stroke (km)",
        "peak rate (m/s)", "peak power (kW)", "work (GJ)", "rate-limited (%)", "stroke-limited (%)"]


def _free_cells(f) -> list[str]:
    return ([_name(f), "none", "—", "—", "—", "—", fmt(_num(f, "amplitude_24h_km"), "{:.3f}"),
             fmt(_num(f, "amplitude_72h_km"), "{:.3f}"), "1",
             _settled(_num(f, "time_below_1km_h"), _num(f, "duration_h"))] + ["—"] * 6)


def _cells(r) -> list[str]:
    return [r["name"], r["actuator"], fmt(r["control_gain"], "{:.4g}"), fmt(r["closed_loop_damping"], "{:.4f}"),
            fmt(r["delay"], "{:g}"), f"{fmt(r['stroke_limit'], '{:g}')}, {fmt(r['rate_limit'], '{:g}')}",
            fmt(r["amplitude_24h_km"], "{:.3f}"), fmt(r["amplitude_72h_km"], "{:.4f}"), fmt(r["ratio_72"], "{:.1e}"),
            _settled(r["time_below_1km_h"], r["duration_h"]), fmt(r["peak_stroke_km"], "{:.1f}"),
            fmt(r["peak_rate_m_s"], "{:.1f}"), fmt(r["peak_power_kW"], "{:.0f}"), fmt(r["work"], "{:+.3f}"),
            _pct(r["rate_limited_fraction"]), _pct(r["stroke_limited_fraction"])]


def _gains(values) -> list[float]:
    return sorted({float(f"{v:.4g}") for v in values if math.isfinite(v)})


def _offset(cat: pd.DataFrame, recs: pd.DataFrame) -> str:
    rows = _rows(cat, "control_offset")
    free = rows[~_controlled(rows)]
    ctl = recs[recs["case"] == "control_offset"]
    if rows.empty or free.empty or ctl.empty:
        return fill(T, "not_computed", case="control_offset", what="free and controlled runs")
    f = free.iloc[0]
    groups = [{"name": a, "n": len(g), "gains": _gains(g["control_gain"]), "delays": sorted(set(g["delay"]))}
              for a, g in ctl.groupby("actuator", sort=False)]
    text = fill(T, "offset.text", offset_km=_num(f, "initial_station_offset_km"), duration_h=_num(f, "duration_h"),
                actuators=join(T, "offset.actuator", groups), free_24=_num(f, "amplitude_24h_km"),
                free_72=_num(f, "amplitude_72h_km"))
    return text + "\n\n" + md_table(HEAD, [_free_cells(f)] + [_cells(r) for _, r in ctl.iterrows()])


def _counterweight(cat: pd.DataFrame, recs: pd.DataFrame) -> str:
    rows = _rows(cat, "control_counterweight")
    ctl = recs[recs["case"] == "control_counterweight"]
    if rows.empty or ctl.empty or "counterweight_scale" not in rows:
        return fill(T, "not_computed", case="control_counterweight", what="controlled runs")
    free = rows[~_controlled(rows)]
    mass = pd.to_numeric(rows.get("counterweight_mass_t", pd.Series(dtype=float)), errors="coerce")
    groups = [{"name": a, "gain_lo": g["control_gain"].min(), "gain_hi": g["control_gain"].max()}
              for a, g in ctl.groupby("actuator", sort=False)]
    scales = sorted(set(np.round(rows["counterweight_scale"].astype(float), 6)))
    text = fill(T, "counterweight.text", scales=scales, mass_lo=mass.min(), mass_hi=mass.max(),
                initial=rows["initial"].iloc[0] if "initial" in rows else "—",
                actuators=join(T, "counterweight.actuator", groups, sep=" and "),
                duration_h=pd.to_numeric(rows["duration_h"], errors="coerce").max() if "duration_h" in rows else None)
    def prefix(r) -> list[str]:
        return [fmt(_num(r, "counterweight_scale"), "{:.3f}"), fmt(_num(r, "counterweight_mass_t"), "{:.1f}"),
                fmt(_num(r, "first_mode_period_h"), "{:.3f}")]

    table = []
    for scale in scales:
        here = free[np.isclose(free["counterweight_scale"].astype(float), scale)]
        table += [prefix(f) + _free_cells(f) for _, f in here.iterrows()]
        table += [prefix(r) + _cells(r) for _, r in ctl[np.isclose(ctl["counterweight_scale"], scale)].iterrows()]
    return text + "\n\n" + md_table(["scale", "counterweight (t)", "T_1 (h)"] + HEAD, table)


def _energy(cat: pd.DataFrame, recs: pd.DataFrame) -> str:
    rec = cl.energy(cat, recs)
    return fill(T, "energy.not_computed") if rec is None else fill(T, "energy", **asdict(rec))
