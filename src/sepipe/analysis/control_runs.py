"""The run records of the control study: one per controlled run of :data:`CASES`, classified against its
actuator's optimal gain and the assumed limits, and paired with the free run of the same case and counterweight
(the records behind the control section of ``report/STUDIES.md``, :mod:`sepipe.rendering.report.control`).

Input: the run catalog (thesis units, the columns of :mod:`sepipe.analysis.control_metrics`, plus the runs' own
settings ``max_stroke_km``, ``max_rate_m_s``, ``centering_h``, ``control_gain_optimal`` where the caller read
them from the files, :func:`sepipe.rendering.control_figures.with_run_settings`) and the optimal gains of rule
compute_control_locus. The assumed settings are :func:`reference_settings` (default: the most common value
among the runs, else the schema's defaults, :func:`default_settings`).

A run is "at the optimal gain" if its file says so (``control_gain_optimal``) or its gain is within
:data:`GAIN_TOLERANCE` of its actuator's optimal gain; without the columns ``max_stroke_km`` /
``max_rate_m_s`` every run is taken to have the assumed limits. A run is "nominal" at the optimal gain, with an
ideal sensor and the assumed limits.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..pipeline.schema import ControlConfig
from .catalog_rows import ACTUATORS
from .catalog_rows import case_rows as _rows
from .catalog_rows import cell as _num
from .catalog_rows import number as _float

__all__ = ["ACTUATORS", "CASES", "GAIN_TOLERANCE", "METRICS", "RECORD", "SAME", "SETTINGS", "TWIN_KEYS",
           "best_gains", "best_rows", "close", "controlled", "default_settings", "duration", "nominal", "order",
           "reference_settings", "run_name", "run_records"]

CASES = ("control_offset", "control_counterweight")
SETTINGS = ("max_stroke_km", "max_rate_m_s", "centering_h")
GAIN_TOLERANCE = 0.05  # a run within 5 % of its actuator's optimal gain is "at the optimum"
SAME = 0.05  # two times (strokes, rates, powers) within 5 % of each other are "the same"
TWIN_KEYS = ("counterweight_scale", "initial_station_offset_km", "station_mass_t")  # a free twin matches these
METRICS = ("control_gain", "control_delay_s", "closed_loop_damping", "closed_loop_max_growth_per_s",
           "amplitude_24h_km", "amplitude_72h_km", "time_below_1km_h", "peak_stroke_km", "peak_rate_m_s",
           "peak_power_kW", "rate_limited_fraction", "stroke_limited_fraction", "stroke_exceeded", "rate_exceeded",
           "energy_drift_relative", "first_mode_period_h", "duration_h", "counterweight_scale",
           "counterweight_mass_t", "initial_station_offset_km", "n_modes")
RECORD = ("case", "name", "actuator", *METRICS, "delay", "work", "stroke_limit", "rate_limit", "optimal",
          "default_limits", "nominal", "free_24", "free_72", "ratio_24", "ratio_72")


def best_gains(best) -> dict:
    """Actuator -> its optimal gain (> 0) from the per-actuator table of rule compute_control_locus (columns
    ``actuator``, ``best_gain``; a mapping actuator -> gain is taken as it is). A table without these columns
    (the old one-row format) gives none."""
    if best is None:
        return {}
    if isinstance(best, dict):
        items = best.items()
    elif isinstance(best, pd.DataFrame) and {"actuator", "best_gain"} <= set(best.columns):
        items = zip(best["actuator"].astype(str), best["best_gain"])
    else:
        return {}
    return {str(a): float(g) for a, g in items if np.isfinite(_float(g)) and float(g) > 0}


def default_settings() -> dict:
    """``max_stroke_km``, ``max_rate_m_s``, ``centering_h``: the defaults of ``control`` in the config schema."""
    c = ControlConfig()
    return {k: float(getattr(c, k)) for k in SETTINGS}


def _actuator(row) -> str:
    a = str(row.get("control_actuator", "none"))
    return "none" if a in ("", "nan", "None") else a


def controlled(rows: pd.DataFrame) -> pd.Series:
    act = rows["control_actuator"] if "control_actuator" in rows else pd.Series(np.nan, index=rows.index)
    return act.notna() & ~act.astype(str).isin(["none", "", "nan"])


def run_name(row) -> str:
    """The run's member name (its file's stem), else its actuator."""
    stem = Path(str(row.get("path", "") or "")).stem
    return stem or str(row.get("control_actuator", "run"))


def order(name: str) -> int:
    return ACTUATORS.index(name) if name in ACTUATORS else len(ACTUATORS)


def close(a: float, b: float, tolerance: float = SAME) -> bool:
    return math.isfinite(a) and math.isfinite(b) and abs(a - b) <= tolerance * max(abs(a), abs(b))


def reference_settings(cat: pd.DataFrame, settings: dict | None = None) -> dict:
    """The assumed settings (:data:`SETTINGS`): the schema's defaults, replaced by the most common value among the
    controlled runs' columns of the same name, replaced by ``settings``."""
    out = default_settings()
    runs = cat[controlled(cat)] if len(cat) else cat
    for key in SETTINGS:
        if key in runs:
            values = pd.to_numeric(runs[key], errors="coerce").dropna()
            if len(values):
                out[key] = float(values.mode().iloc[0])
    out.update({k: float(v) for k, v in (settings or {}).items() if v is not None})
    return out


def best_rows(best) -> dict:
    """Actuator -> ``best_gain``, ``period_h``, ``damping``, ``decay_rate_per_h`` (its first mode at the optimal
    gain; NaN where not given) from the per-actuator table of rule compute_control_locus, or from a mapping
    actuator -> gain. The old one-row table (no ``actuator``) gives none."""
    if isinstance(best, pd.DataFrame) and {"actuator", "best_gain"} <= set(best.columns):
        out = {}
        for _, r in best.iterrows():
            g = _num(r, "best_gain")
            if math.isfinite(g) and g > 0:
                out.setdefault(str(r["actuator"]), {"best_gain": g, **{k: _num(r, k) for k in
                                                                      ("period_h", "damping", "decay_rate_per_h")}})
        return out
    return {a: {"best_gain": g, "period_h": math.nan, "damping": math.nan, "decay_rate_per_h": math.nan}
            for a, g in best_gains(best).items()}


def _optimal(row, gains: dict) -> bool:
    if _num(row, "control_gain_optimal") > 0:
        return True
    g, best = _num(row, "control_gain"), gains.get(_actuator(row), math.nan)
    return math.isfinite(g) and math.isfinite(best) and abs(g / best - 1.0) <= GAIN_TOLERANCE


def _limits(row, s: dict) -> tuple[float, float]:
    stroke, rate = _num(row, "max_stroke_km"), _num(row, "max_rate_m_s")
    return (stroke if math.isfinite(stroke) else s["max_stroke_km"], rate if math.isfinite(rate) else s["max_rate_m_s"])


def _delay_of(row) -> float:
    d = _num(row, "control_delay_s")
    return d if math.isfinite(d) else 0.0


def _classify(row, gains: dict, s: dict) -> dict:
    stroke, rate = _limits(row, s)
    default = bool(np.isclose(stroke, s["max_stroke_km"]) and np.isclose(rate, s["max_rate_m_s"]))
    optimal = _optimal(row, gains)
    return {"stroke_limit": stroke, "rate_limit": rate, "optimal": optimal, "default_limits": default,
            "nominal": optimal and default and _delay_of(row) == 0.0}


def nominal(cat: pd.DataFrame, best, settings: dict | None = None) -> pd.Series:
    """For each row of ``cat``: a controlled run at its actuator's optimal gain, with an ideal sensor and the
    assumed limits (:func:`reference_settings`)?"""
    s, gains = reference_settings(cat, settings), {a: r["best_gain"] for a, r in best_rows(best).items()}
    flags = [_actuator(r) != "none" and _classify(r, gains, s)["nominal"] for _, r in cat.iterrows()]
    return pd.Series(flags, index=cat.index, dtype=bool)


def _twin(cat: pd.DataFrame, row):
    """The free run of ``row``'s case with the same counterweight, offset and station (or None)."""
    rows = _rows(cat, row["case"])
    free = rows[~controlled(rows)]
    for key in TWIN_KEYS:
        if key in free and math.isfinite(_num(row, key)):
            free = free[np.isclose(free[key].astype(float), _num(row, key))]
    return free.iloc[0] if len(free) else None


def run_records(cat: pd.DataFrame, gains: dict, s: dict) -> pd.DataFrame:
    """One row per controlled run of :data:`CASES`: its metrics, name, settings and its free twin's amplitudes."""
    out = []
    for case in CASES:
        rows = _rows(cat, case)
        for _, r in rows[controlled(rows)].iterrows():
            free = _twin(cat, r)
            work = _num(r, "actuator_work_GJ")
            rec = {k: _num(r, k) for k in METRICS}
            rec.update(case=case, name=run_name(r), actuator=_actuator(r), delay=_delay_of(r),
                       work=work if math.isfinite(work) else _num(r, "anchor_work_GJ"),
                       free_24=math.nan if free is None else _num(free, "amplitude_24h_km"),
                       free_72=math.nan if free is None else _num(free, "amplitude_72h_km"), **_classify(r, gains, s))
            rec.update(ratio_24=rec["amplitude_24h_km"] / rec["free_24"],
                       ratio_72=rec["amplitude_72h_km"] / rec["free_72"])
            out.append(rec)
    df = pd.DataFrame(out, columns=list(RECORD))
    for key in ("optimal", "default_limits", "nominal"):
        df[key] = df[key].astype(bool)
    return df.iloc[sorted(range(len(df)), key=lambda i: order(df["actuator"].iloc[i]))]


def duration(recs: pd.DataFrame) -> float:
    """The runs' length (h; NaN without runs): the reference for a growth "within the runs"."""
    d = recs["duration_h"].max() if len(recs) else math.nan
    return float(d) if math.isfinite(d) and d > 0 else math.nan
