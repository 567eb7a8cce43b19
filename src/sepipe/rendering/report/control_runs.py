"""The run records behind the control section (:mod:`sepipe.rendering.report.control`) and the tables of its
time-domain runs.

The records: one per controlled run of :data:`CASES` (thesis units, the columns of
:mod:`sepipe.analysis.control_metrics`, plus the runs' own settings :data:`RUN_SETTINGS` where the caller read
them from the files, :func:`sepipe.rendering.control_figures.with_run_settings`), each classified against its
actuator's optimal gain and the assumed limits (:func:`reference_settings`; default: the most common value among
the runs, else the schema's defaults, :func:`default_settings`) and paired with the free run of the same case and
counterweight. Here too: the per-case run tables (control_offset, control_counterweight), the energy balance
line, and the small helpers and formatters the other control modules share.

A run is "at the optimal gain" if its file says so (``control_gain_optimal``) or its gain is within
:data:`GAIN_TOLERANCE` of its actuator's optimal gain; without the columns ``max_stroke_km`` /
``max_rate_m_s`` every run is taken to have the assumed limits.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ...analysis.control_metrics import SETTLED_KM
from ...pipeline.schema import ControlConfig
from ...analysis.catalog_rows import ACTUATORS
from ...analysis.catalog_rows import case_rows as _rows
from ...analysis.catalog_rows import cell as _num
from ..control_figures import RUN_SETTINGS, best_gains
from ..markdown import fmt, md_table
from .prose import fill, join

__all__ = ["ACTUATORS", "CASES", "RUN_SETTINGS", "best_rows", "default_settings", "nominal", "reference_settings"]

T = "control"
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


def default_settings() -> dict:
    """``max_stroke_km``, ``max_rate_m_s``, ``centering_h``: the defaults of ``control`` in the config schema."""
    c = ControlConfig()
    return {k: float(getattr(c, k)) for k in SETTINGS}


def _actuator(row) -> str:
    a = str(row.get("control_actuator", "none"))
    return "none" if a in ("", "nan", "None") else a


def _controlled(rows: pd.DataFrame) -> pd.Series:
    act = rows["control_actuator"] if "control_actuator" in rows else pd.Series(np.nan, index=rows.index)
    return act.notna() & ~act.astype(str).isin(["none", "", "nan"])


def _name(row) -> str:
    """The run's member name (its file's stem), else its actuator."""
    stem = Path(str(row.get("path", "") or "")).stem
    return stem or str(row.get("control_actuator", "run"))


def _order(name: str) -> int:
    return ACTUATORS.index(name) if name in ACTUATORS else len(ACTUATORS)


def _close(a: float, b: float, tolerance: float = SAME) -> bool:
    return math.isfinite(a) and math.isfinite(b) and abs(a - b) <= tolerance * max(abs(a), abs(b))


def reference_settings(cat: pd.DataFrame, settings: dict | None = None) -> dict:
    """The assumed settings (:data:`SETTINGS`): the schema's defaults, replaced by the most common value among the
    controlled runs' columns of the same name, replaced by ``settings``."""
    out = default_settings()
    runs = cat[_controlled(cat)] if len(cat) else cat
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
    free = rows[~_controlled(rows)]
    for key in TWIN_KEYS:
        if key in free and math.isfinite(_num(row, key)):
            free = free[np.isclose(free[key].astype(float), _num(row, key))]
    return free.iloc[0] if len(free) else None


def _records(cat: pd.DataFrame, gains: dict, s: dict) -> pd.DataFrame:
    """One row per controlled run of :data:`CASES`: its metrics, name, settings and its free twin's amplitudes."""
    out = []
    for case in CASES:
        rows = _rows(cat, case)
        for _, r in rows[_controlled(rows)].iterrows():
            free = _twin(cat, r)
            work = _num(r, "actuator_work_GJ")
            rec = {k: _num(r, k) for k in METRICS}
            rec.update(case=case, name=_name(r), actuator=_actuator(r), delay=_delay_of(r),
                       work=work if math.isfinite(work) else _num(r, "anchor_work_GJ"),
                       free_24=math.nan if free is None else _num(free, "amplitude_24h_km"),
                       free_72=math.nan if free is None else _num(free, "amplitude_72h_km"), **_classify(r, gains, s))
            rec.update(ratio_24=rec["amplitude_24h_km"] / rec["free_24"],
                       ratio_72=rec["amplitude_72h_km"] / rec["free_72"])
            out.append(rec)
    df = pd.DataFrame(out, columns=list(RECORD))
    for key in ("optimal", "default_limits", "nominal"):
        df[key] = df[key].astype(bool)
    return df.iloc[sorted(range(len(df)), key=lambda i: _order(df["actuator"].iloc[i]))]


def _settled(t, duration) -> str:
    return fmt(t, "{:.1f}") if math.isfinite(t) else f"> {fmt(duration, '{:g}')}"


def _pct(fraction) -> str:
    return fmt(100.0 * fraction, "{:.2g}")


def _exceeded(r) -> str:
    hit = [f"{what} {fmt(v, spec)} {unit}" for what, flag, v, spec, unit in
           (("stroke", r["stroke_exceeded"], r["peak_stroke_km"], "{:.1f}", "km"),
            ("rate", r["rate_exceeded"], r["peak_rate_m_s"], "{:.1f}", "m/s")) if flag > 0]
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
    if recs.empty or not np.isfinite(recs["energy_drift_relative"]).any():
        return fill(T, "energy.not_computed")
    worst = recs.loc[recs["energy_drift_relative"].idxmax()]
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    free = runs[~_controlled(runs)]
    drift = pd.to_numeric(free.get("energy_drift_relative", pd.Series(dtype=float)), errors="coerce")
    return fill(T, "energy", n=len(recs), drift=worst["energy_drift_relative"], worst=worst["name"],
                n_free=len(free), free_drift=drift.max() if len(free) else None)
