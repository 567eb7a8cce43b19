"""Report section "Oscillation control at the anchor and the counterweight (Edwards' claim)" of
``report/STUDIES.md``.

The section formats the run catalog of the cases control_offset and control_counterweight (thesis units, the
columns of :mod:`sepipe.analysis.control_metrics`, plus the runs' own settings :data:`RUN_SETTINGS` where the
caller read them from the files, :func:`sepipe.rendering.control_figures.with_run_settings`), the closed-loop
locus of each actuator against its gain, the per-actuator optimal gains and the sensor-delay table of
:mod:`sepipe.analysis.control_locus`; its wording is ``templates/control.md``. Every number in the text comes
from these inputs, from the runs' control settings (``settings``; default: the most common value among the
runs, else the schema's defaults) or from the model's constants (:mod:`sepipe.physics.actuator`). The verdict
is decided here from the numbers, per actuator: each of its runs at the optimal gain, with an ideal sensor and
the assumed limits, is compared with the free run of the same case and counterweight. A missing case, locus,
gain table, delay table or free run gives a "not computed" line.

A run is "at the optimal gain" if its file says so (``control_gain_optimal``) or its gain is within
:data:`GAIN_TOLERANCE` of its actuator's optimal gain; without the columns ``max_stroke_km`` /
``max_rate_m_s`` every run is taken to have the assumed limits.
"""
from __future__ import annotations

import math
from numbers import Real
from pathlib import Path

import numpy as np
import pandas as pd

from ...analysis.control_metrics import SETTLED_KM
from ...physics.actuator import SENSOR_STAGES, STROKE_ZONE
from ...pipeline.schema import ControlConfig
from ..control_figures import ACTUATORS, RUN_SETTINGS, best_gains
from ..markdown import fmt, md_table
from .prose import fill, join

__all__ = ["ACTUATORS", "CASES", "RUN_SETTINGS", "best_rows", "control_markdown", "default_settings", "nominal",
           "reference_settings"]

T = "control"
CASES = ("control_offset", "control_counterweight")
SETTINGS = ("max_stroke_km", "max_rate_m_s", "centering_h")
GAIN_TOLERANCE = 0.05  # a run within 5 % of its actuator's optimal gain is "at the optimum"
ELIMINATED = 0.01  # "eliminated": 72 h amplitude at most this fraction of the free run's, and settled
DAMPED = 0.5  # "damped": 72 h amplitude at most this fraction of the free run's
CRITICAL = 0.99  # first-mode zeta called "critically damped"
SAME = 0.05  # two times (strokes, rates, powers) within 5 % of each other are "the same"
BARELY = 0.10  # a delay "barely" affects the first mode: its decay rate within 10 % of the ideal sensor's
RESOLUTION = 2.0  # growth rates at two resolutions "depend on it": a sign change or more than this factor
MOVED = 0.05  # the first mode's period "moves" between a held and a free actuator: by more than 5 %
TWIN_KEYS = ("counterweight_scale", "initial_station_offset_km", "station_mass_t")  # a free twin matches these
METRICS = ("control_gain", "control_delay_s", "closed_loop_damping", "closed_loop_max_growth_per_s",
           "amplitude_24h_km", "amplitude_72h_km", "time_below_1km_h", "peak_stroke_km", "peak_rate_m_s",
           "peak_power_kW", "rate_limited_fraction", "stroke_limited_fraction", "stroke_exceeded", "rate_exceeded",
           "energy_drift_relative", "first_mode_period_h", "duration_h", "counterweight_scale",
           "counterweight_mass_t", "initial_station_offset_km", "n_modes")
RECORD = ("case", "name", "actuator", *METRICS, "delay", "work", "stroke_limit", "rate_limit", "optimal",
          "default_limits", "nominal", "free_24", "free_72", "ratio_24", "ratio_72")
LOCUS = {"actuator", "gain", "mode", "period_h", "damping", "decay_rate_per_h"}
DELAY = {"actuator", "delay_s", "n_modes", "damping", "decay_rate_per_h", "max_growth_per_h", "growth_period_min"}


def default_settings() -> dict:
    """``max_stroke_km``, ``max_rate_m_s``, ``centering_h``: the defaults of ``control`` in the config schema."""
    c = ControlConfig()
    return {k: float(getattr(c, k)) for k in SETTINGS}


def _num(row, key) -> float:
    try:
        return float(row.get(key, math.nan))
    except (TypeError, ValueError):
        return math.nan


def _actuator(row) -> str:
    a = str(row.get("control_actuator", "none"))
    return "none" if a in ("", "nan", "None") else a


def _controlled(rows: pd.DataFrame) -> pd.Series:
    act = rows["control_actuator"] if "control_actuator" in rows else pd.Series(np.nan, index=rows.index)
    return act.notna() & ~act.astype(str).isin(["none", "", "nan"])


def _rows(cat: pd.DataFrame, case: str) -> pd.DataFrame:
    return cat[cat["case"] == case] if "case" in cat else cat.iloc[:0]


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


# --- the locus ---------------------------------------------------------------------------------------------
def _locus_of(locus, name: str) -> pd.DataFrame:
    if locus is None or locus.empty or not LOCUS <= set(locus.columns):
        return pd.DataFrame(columns=sorted(LOCUS))
    return locus[locus["actuator"].astype(str) == name]


def _at(rows: pd.DataFrame, mode: int, gain: float):
    """The locus row of ``mode`` at the grid gain nearest ``gain`` (in log gain; gains > 0)."""
    b = rows[(rows["mode"] == mode) & (rows["gain"] > 0)]
    return b.iloc[int(np.argmin(np.abs(np.log(b["gain"].values / gain))))] if len(b) and gain > 0 else None


def _tau(rate) -> float:
    return 1.0 / rate if rate > 0 else math.nan


def _first(rows: pd.DataFrame, best: dict) -> dict:
    """The first mode at the optimal gain: the gain table's, else the locus' nearest grid point."""
    at = _at(rows, 1, best["best_gain"])
    out = {k: best.get(k, math.nan) for k in ("period_h", "damping", "decay_rate_per_h")}
    for k in out:
        if not math.isfinite(out[k]) and at is not None:
            out[k] = float(at[k])
    return out


def _locus_actuator(rows: pd.DataFrame, best: dict | None, name: str) -> str:
    if rows.empty or best is None or _at(rows, 1, best["best_gain"]) is None:
        return fill(T, "locus.actuator_not_computed", name=name)
    g, first = best["best_gain"], _first(rows, best)
    open_loop = rows[rows["gain"] == 0].sort_values("mode")
    period1 = float(open_loop["period_h"].iloc[0]) if len(open_loop) else math.nan
    b1 = rows[(rows["mode"] == 1) & (rows["gain"] > 0)].sort_values("gain")
    lo, hi = _at(rows, 1, g / 10.0), b1.iloc[-1]
    over = b1[~np.isfinite(b1["period_h"])]
    top = b1.loc[b1["damping"].idxmax()]
    if len(over):
        shape = fill(T, "locus.overdamped", over_lo=over["gain"].min(), over_hi=over["gain"].max(),
                     over_rate=over["decay_rate_per_h"].iloc[-1])
    elif (b1["gain"].iloc[0] < top["gain"] < b1["gain"].iloc[-1] and top["damping"] < CRITICAL
          and math.isfinite(period1) and abs(hi["period_h"] / period1 - 1.0) > MOVED):
        shape = fill(T, "locus.tuned", name=name, zeta_max=top["damping"], gain_max=top["gain"], period_0=period1,
                     period_hi=hi["period_h"], gain_hi=hi["gain"])
    else:
        shape = fill(T, "locus.peak", zeta_max=top["damping"], gain_max=top["gain"])
    one = _at(rows, 1, 1.0)
    one_text = ("" if one is None or abs(g - 1.0) <= GAIN_TOLERANCE else
                fill(T, "locus.one", one_zeta=one["damping"], one_rate=one["decay_rate_per_h"],
                     one_slower=first["decay_rate_per_h"] / one["decay_rate_per_h"]))
    large = ("locus.anchor_mode" if math.isfinite(hi["period_h"]) and hi["period_h"] > 10 * period1
             else "locus.large")
    others = []
    for mode in sorted(int(m) for m in rows["mode"].unique() if m != 1):
        row, b = _at(rows, mode, g), rows[(rows["mode"] == mode) & (rows["gain"] > 0)]
        peak = b.loc[b["damping"].idxmax()]
        others.append({"mode": mode, "period": open_loop.loc[open_loop["mode"] == mode, "period_h"].max(),
                       "zeta": row["damping"], "tau": _tau(row["decay_rate_per_h"]), "zeta_max": peak["damping"],
                       "gain_max": peak["gain"]})
    less = all(o["zeta"] < first["damping"] for o in others)
    other_text = (fill(T, "locus.others.less" if less else "locus.others", modes=join(T, "locus.other", others))
                  if others else "")
    rate = first["decay_rate_per_h"]
    return fill(T, "locus.text", name=name, periods=list(open_loop["period_h"]), best=g, zeta=first["damping"],
                critical=fill(T, "critical" if first["damping"] >= CRITICAL else "underdamped"), rate=rate,
                tau_h=_tau(rate), tau_min=60.0 * _tau(rate), tau_periods=_tau(rate) / period1, lo_gain=lo["gain"],
                lo_zeta=lo["damping"], lo_tau=_tau(lo["decay_rate_per_h"]), shape=shape, one=one_text,
                large=fill(T, large, name=name, hi_gain=hi["gain"], hi_period=hi["period_h"], hi_zeta=hi["damping"],
                           hi_rate=hi["decay_rate_per_h"], hi_tau=_tau(hi["decay_rate_per_h"])),
                others=other_text)


def _locus(locus, bests: dict) -> list[str]:
    names = sorted(set(bests) | (set(locus["actuator"].astype(str)) if locus is not None and not locus.empty
                                 and LOCUS <= set(locus.columns) else set()), key=lambda a: (_order(a), a))
    if not names:
        return [fill(T, "locus.not_computed")]
    modes = sorted({int(m) for a in names for m in _locus_of(locus, a)["mode"].unique() if m != 1})
    table = []
    for a in names:
        rows, best = _locus_of(locus, a), bests.get(a)
        if best is None:
            table.append([a] + ["—"] * (6 + len(modes)))
            continue
        first = _first(rows, best)
        b1 = rows[(rows["mode"] == 1) & (rows["gain"] > 0)]
        top = b1.loc[b1["damping"].idxmax()] if len(b1) else None
        period = first["period_h"]
        table.append([a, fmt(best["best_gain"], "{:.4g}"),
                      "overdamped" if period == math.inf else fmt(period, "{:.4g}"), fmt(first["damping"], "{:.4f}"),
                      fmt(first["decay_rate_per_h"], "{:.3f}"), fmt(_tau(first["decay_rate_per_h"]), "{:.2f}"),
                      "—" if top is None else f"{fmt(top['damping'], '{:.3f}')} (g = {fmt(top['gain'], '{:.3g}')})"]
                     + [fmt(None if (r := _at(rows, m, best["best_gain"])) is None else r["damping"], "{:.3f}")
                        for m in modes])
    head = (["actuator", "optimal gain g*", "period at g* (h)", "zeta at g*", "decay rate at g* (1/h)",
             "e-folding time (h)", "largest first-mode zeta"] + [f"mode {m}: zeta at g*" for m in modes])
    parts = [fill(T, "locus.summary") + "\n\n" + md_table(head, table)]
    parts += [_locus_actuator(_locus_of(locus, a), bests.get(a), a) for a in names]
    rates = {a: _first(_locus_of(locus, a), bests[a])["decay_rate_per_h"] for a in names if a in bests}
    rates = {a: r for a, r in rates.items() if r > 0}
    if len(rates) >= 2:
        fast, slow = max(rates, key=rates.get), min(rates, key=rates.get)
        parts.append(fill(T, "locus.compare", fast=fast, slow=slow, ratio=rates[fast] / rates[slow],
                          fast_tau=_tau(rates[fast]), slow_tau=_tau(rates[slow])))
    return parts


# --- the sensor delay --------------------------------------------------------------------------------------
def _growth_cells(row) -> list[str]:
    grows = row is not None and row["max_growth_per_h"] > 0
    return ["—", "—"] if row is None else [fmt(row["max_growth_per_h"], "{:+.2g}"),
                                           fmt(row["growth_period_min"], "{:.3g}") if grows else "—"]


def _delay(delay, recs: pd.DataFrame) -> str:
    if delay is None or delay.empty or not DELAY <= set(delay.columns):
        return fill(T, "delay.not_computed")
    d = delay.copy()
    d["actuator"] = d["actuator"].astype(str)
    ns = sorted(int(n) for n in d["n_modes"].unique())
    names = sorted(d["actuator"].unique(), key=lambda a: (_order(a), a))
    pick = {(r["actuator"], float(r["delay_s"]), int(r["n_modes"])): r for _, r in d.iterrows()}
    delays = {a: sorted(float(x) for x in d.loc[d["actuator"] == a, "delay_s"].unique()) for a in names}
    table = []
    for a in names:
        for x in delays[a]:
            rows = [pick.get((a, x, n)) for n in ns]
            gain = next((_num(r, "gain") for r in rows if r is not None), math.nan)
            cells = [a, fmt(x, "{:g}"), fmt(gain, "{:.4g}")]
            for r in rows:
                cells += (["—", "—"] if r is None else
                          [fmt(r["damping"], "{:.4f}"), fmt(r["decay_rate_per_h"], "{:.4f}")])
            for r in rows:
                cells += _growth_cells(r)
            table.append(cells)
    head = (["actuator", "delay (s)", "gain"]
            + [h for n in ns for h in (f"zeta_1, N = {n}", f"decay rate_1 (1/h), N = {n}")]
            + [h for n in ns for h in (f"max growth (1/h), N = {n}", f"its period (min), N = {n}")])
    parts = [fill(T, "delay.text", stages=SENSOR_STAGES, resolutions=ns), md_table(head, table)]
    # where a mode starts to grow
    duration_h = _duration(recs)
    onsets = []
    for a in names:
        for n in ns:
            grow = _growing(pick, a, delays[a], n, 0.0)
            if grow:
                r, fast = pick[(a, grow[0], n)], _growing(pick, a, delays[a], n, 1.0 / duration_h)
                fast_text = (fill(T, "delay.onset.fast", duration_h=duration_h, delay=fast[0],
                                  growth=pick[(a, fast[0], n)]["max_growth_per_h"])
                             if fast and fast[0] != grow[0] else "")
                onsets.append(fill(T, "delay.onset", name=a, n=n, delay=grow[0], growth=r["max_growth_per_h"],
                                   period=r["growth_period_min"], fast=fast_text))
            else:
                onsets.append(fill(T, "delay.stable", name=a, n=n, delay=max(delays[a])))
    onset_text = fill(T, "delay.onsets", records="; ".join(onsets))
    # how the growth depends on the resolution
    resolution = ""
    if len(ns) >= 2:
        lo_n, hi_n, pairs = ns[0], ns[-1], []
        for a in names:
            differ = []
            for x in delays[a]:
                lo, hi = pick.get((a, x, lo_n)), pick.get((a, x, hi_n))
                if lo is None or hi is None or x <= 0:
                    continue
                g_lo, g_hi = lo["max_growth_per_h"], hi["max_growth_per_h"]
                if (g_lo > 0) != (g_hi > 0) or (g_lo > 0 and max(g_lo, g_hi) > RESOLUTION * min(g_lo, g_hi)):
                    differ.append((max(g_lo, g_hi), x, g_lo, g_hi))
            if differ:
                _, x, g_lo, g_hi = max(differ)
                pairs.append({"name": a, "delay": x, "growth_lo": g_lo, "growth_hi": g_hi, "n_lo": lo_n,
                              "n_hi": hi_n})
        resolution = (fill(T, "delay.resolution", records="; ".join(fill(T, "delay.resolution.pair", **p)
                                                                    for p in pairs)) if pairs
                      else fill(T, "delay.resolution.same", resolutions=ns))
    parts.append(fill(T, "delay.explain", onsets=onset_text, resolution=resolution,
                      first=_delay_first(pick, names, delays, ns[0], recs)))
    runs = _delay_runs(recs)
    if runs:
        parts.append(runs)
    return "\n\n".join(parts)


def _duration(recs: pd.DataFrame) -> float:
    """The runs' length (h; NaN without runs): the reference for a growth "within the runs"."""
    d = recs["duration_h"].max() if len(recs) else math.nan
    return float(d) if math.isfinite(d) and d > 0 else math.nan


def _growing(pick, name: str, delays, n: int, rate: float) -> list[float]:
    """The delays > 0 at which the fastest mode of ``name`` at resolution ``n`` grows faster than ``rate`` (1/h;
    NaN: none)."""
    return [x for x in delays if x > 0 and (name, x, n) in pick and pick[(name, x, n)]["max_growth_per_h"] > rate]


def _delay_first(pick, names, delays, n: int, recs: pd.DataFrame) -> str:
    """The first mode's decay rate against the delay, relative to the ideal sensor's, at resolution ``n``."""
    run_delays = sorted({x for x in recs["delay"] if x > 0}) if len(recs) else []
    short, long, within, beyond = [], [], [], []
    for a in names:
        ideal = pick.get((a, 0.0, n))
        if ideal is None or not ideal["decay_rate_per_h"] > 0:
            continue
        rel = {x: pick[(a, x, n)]["decay_rate_per_h"] / ideal["decay_rate_per_h"] - 1.0
               for x in delays[a] if x > 0 and (a, x, n) in pick}
        if not rel:
            continue
        shown = [x for x in run_delays if x in rel] or [min(rel)]  # the runs' delays, else the shortest
        short += [{"name": a, "delay": x, "change": 100 * rel[x]} for x in shown]
        beyond += [{"name": a, "delay": x} for x in shown if abs(rel[x]) > BARELY]
        ok = [x for x in sorted(rel) if all(abs(rel[y]) <= BARELY for y in rel if y <= x)]
        within.append({"name": a, "delay": max(ok) if ok else 0.0})
        if max(rel) not in shown:
            long.append({"name": a, "delay": max(rel), "change": 100 * rel[max(rel)]})
    if not short:
        return ""
    long_text = fill(T, "delay.first.long", changes=join(T, "delay.change", long, sep=", ")) if long else ""
    text = join(T, "delay.change", short, sep=", ")
    if beyond:
        return fill(T, "delay.first.affected", changes=text, barely_pct=100 * BARELY,
                    beyond=join(T, "delay.within", beyond, sep=", "), long=long_text)
    return fill(T, "delay.first.barely", changes=text, barely_pct=100 * BARELY,
                within=join(T, "delay.within", within, sep=", "), long=long_text)


def _delay_runs(recs: pd.DataFrame) -> str:
    """The time-domain runs with a delay against the same actuator's ideal-sensor run of the same case."""
    if recs.empty:
        return ""
    records = []
    for _, r in recs[(recs["delay"] > 0) & recs["optimal"] & recs["default_limits"]].iterrows():
        ref = recs[recs["nominal"] & (recs["actuator"] == r["actuator"]) & (recs["case"] == r["case"])
                   & np.isclose(recs["counterweight_scale"].fillna(1.0), r["counterweight_scale"]
                                if math.isfinite(r["counterweight_scale"]) else 1.0)]
        if ref.empty:
            continue
        ref = ref.iloc[0]
        growth_h = r["closed_loop_max_growth_per_s"] * 3600.0
        growth = (fill(T, "delay.run.grows", growth_h=growth_h, factor=math.exp(growth_h * r["duration_h"]),
                       duration_h=r["duration_h"]) if growth_h > 0 else
                  fill(T, "delay.run.decays", growth_h=growth_h) if math.isfinite(growth_h) else "")
        records.append({"delay": r["delay"], "name": r["actuator"], "run": r["name"], "settled_km": SETTLED_KM,
                        "t": _settled(r["time_below_1km_h"], r["duration_h"]),
                        "t0": _settled(ref["time_below_1km_h"], ref["duration_h"]), "a72": r["amplitude_72h_km"],
                        "a72_0": ref["amplitude_72h_km"], "growth": growth, "n_modes": r["n_modes"]})
    if not records:
        return ""
    n = sorted({int(x["n_modes"]) for x in records if math.isfinite(x["n_modes"])})
    return fill(T, "delay.runs", n_modes=", ".join(map(str, n)) or "—", records=join(T, "delay.run", records))


# --- the limits --------------------------------------------------------------------------------------------
def _limits_section(recs: pd.DataFrame) -> str:
    if recs.empty:
        return fill(T, "limits.not_computed")
    variants = []
    for _, r in recs[recs["optimal"] & (recs["delay"] == 0) & ~recs["default_limits"]].iterrows():
        ref = recs[recs["nominal"] & (recs["actuator"] == r["actuator"]) & (recs["case"] == r["case"])]
        if ref.empty:
            continue
        ref = ref.iloc[0]
        stroke_changed = not np.isclose(r["stroke_limit"], ref["stroke_limit"])
        rate_changed = not np.isclose(r["rate_limit"], ref["rate_limit"])
        what = fill(T, "limits.both" if stroke_changed and rate_changed else
                    "limits.stroke" if stroke_changed else "limits.rate",
                    stroke=r["stroke_limit"], rate=r["rate_limit"])
        t, t0 = r["time_below_1km_h"], ref["time_below_1km_h"]
        if not math.isfinite(t):
            verdict = fill(T, "limits.never", name=r["actuator"])
        elif not math.isfinite(t0) or t < t0 * (1 - SAME):
            verdict = fill(T, "limits.faster", name=r["actuator"], factor=t0 / t if math.isfinite(t0) else math.nan)
        elif t > t0 * (1 + SAME):
            verdict = fill(T, "limits.slower", name=r["actuator"], factor=t / t0)
        else:
            verdict = fill(T, "limits.same", name=r["actuator"])
        variants.append({"verdict": verdict, "what": what, "run": r["name"], "ref": ref["name"],
                         "ref_limits": (f"{fmt(ref['stroke_limit'], '{:g}')} km and "
                                        f"{fmt(ref['rate_limit'], '{:g}')} m/s"),
                         "settled_km": SETTLED_KM, "t": _settled(t, r["duration_h"]),
                         "t0": _settled(t0, ref["duration_h"]), "a24": r["amplitude_24h_km"],
                         "a24_0": ref["amplitude_24h_km"], "a72": r["amplitude_72h_km"],
                         "a72_0": ref["amplitude_72h_km"], "stroke": r["peak_stroke_km"],
                         "stroke_0": ref["peak_stroke_km"], "rate": r["peak_rate_m_s"], "rate_0": ref["peak_rate_m_s"],
                         "power": r["peak_power_kW"], "power_0": ref["peak_power_kW"],
                         "rate_pct": 100 * r["rate_limited_fraction"],
                         "stroke_pct": 100 * r["stroke_limited_fraction"]})
    variant_text = " ".join(fill(T, "limits.variant", **v) for v in variants) or fill(T, "limits.no_variants")
    clip = recs["rate_limited_fraction"].fillna(0) + recs["stroke_limited_fraction"].fillna(0)
    hit = recs[clip > 0]
    if len(hit):
        worst = recs.loc[clip.idxmax()]
        nom = recs[recs["nominal"]]
        nom_hit = nom[clip[nom.index] > 0]
        at_limits = (fill(T, "limits.clipped.at_limits", n_nominal=len(nom_hit), n_all=len(nom),
                          runs=", ".join(nom_hit["name"]), pct=100 * clip[nom_hit.index].max()) if len(nom_hit) else "")
        clipped = fill(T, "limits.clipped", n_hit=len(hit), n=len(recs), worst=worst["name"],
                       worst_pct=100 * worst["rate_limited_fraction"],
                       worst_stroke_pct=100 * worst["stroke_limited_fraction"], at_limits=at_limits)
    else:
        clipped = fill(T, "limits.clipped.none", n=len(recs))
    over = recs[(recs["stroke_exceeded"] > 0) | (recs["rate_exceeded"] > 0)]
    beyond = (fill(T, "limits.beyond.some", runs=join(T, "limits.beyond.run",
                                                      [{"name": r["name"], "what": _exceeded(r)}
                                                       for _, r in over.iterrows()]))
              if len(over) else fill(T, "limits.beyond.none"))
    return fill(T, "limits.text", variants=variant_text, clipped=clipped, beyond=beyond)


# --- the verdict -------------------------------------------------------------------------------------------
def _verdict_actuator(recs: pd.DataFrame, name: str, best: dict | None):
    """(key or None, paragraph) of the verdict on ``name``: key "eliminates", "reduces" or "fails"."""
    mine = recs[recs["actuator"] == name].dropna(subset=["ratio_72"]) if len(recs) else recs
    opt = mine[mine["nominal"]] if len(mine) else mine
    if opt.empty:
        return None, fill(T, "verdict.not_computed", name=name)
    rest = mine[~mine["optimal"] & (mine["delay"] == 0) & mine["default_limits"]]
    settled = np.isfinite(opt["time_below_1km_h"])
    key = ("eliminates" if (opt["ratio_72"] <= ELIMINATED).all() and settled.all()
           else "reduces" if (opt["ratio_72"] <= DAMPED).all() else "fails")
    t = opt["time_below_1km_h"][settled]
    periods = t / opt["first_mode_period_h"][settled]
    tau = _tau(best["decay_rate_per_h"]) if best is not None else math.nan
    never = fill(T, "verdict.never", k=int((~settled).sum())) if (~settled).any() else ""
    speed = (fill(T, "verdict.settle" if math.isfinite(tau) else "verdict.settle.no_tau", tau=tau, t_lo=t.min(),
                  t_hi=t.max(), p_lo=periods.min(), p_hi=periods.max(), settled_km=SETTLED_KM, never=never)
             if len(t) else fill(T, "verdict.never_all", settled_km=SETTLED_KM))
    big = {k: opt.loc[opt[k].idxmax()] for k in ("peak_stroke_km", "peak_rate_m_s", "peak_power_kW")}
    work = opt["work"]
    cost = fill(T, "verdict.cost", stroke=big["peak_stroke_km"]["peak_stroke_km"],
                stroke_run=big["peak_stroke_km"]["name"], rate=big["peak_rate_m_s"]["peak_rate_m_s"],
                rate_run=big["peak_rate_m_s"]["name"], power=big["peak_power_kW"]["peak_power_kW"],
                power_run=big["peak_power_kW"]["name"],
                work=fill(T, "verdict.work.out" if (work < 0).all() else "verdict.work", name=name,
                          work_lo=work.min(), work_hi=work.max()))
    clip = opt["rate_limited_fraction"].fillna(0) + opt["stroke_limited_fraction"].fillna(0)
    clipped = (fill(T, "verdict.clipped", runs=join(T, "verdict.clipped.run",
                                                    [{"name": r["name"], "pct": 100 * c}
                                                     for (_, r), c in zip(opt.iterrows(), clip) if c > 0], sep=", "))
               if (clip > 0).any() else fill(T, "verdict.clipped.none"))
    others = ""
    if len(rest):
        def reference(case):  # the optimal run's settling time in the same case, else the fastest
            same = opt.loc[settled & (opt["case"] == case), "time_below_1km_h"]
            return same.min() if len(same) else t.min()

        slower = len(t) > 0 and all(not math.isfinite(r.time_below_1km_h) or r.time_below_1km_h > reference(r.case)
                                    for r in rest.itertuples())
        records = [{"name": r["name"], "gain": r["control_gain"], "ratio": r["ratio_72"],
                    "t": _settled(r["time_below_1km_h"], r["duration_h"])} for _, r in rest.iterrows()]
        others = fill(T, "verdict.others.slower" if slower else "verdict.others",
                      runs=join(T, "verdict.other", records))
    runs = fill(T, "verdict.runs", n=len(opt), runs=", ".join(opt["name"]),
                r24_lo=100 * opt["ratio_24"].min(), r24_hi=100 * opt["ratio_24"].max(),
                r72_lo=100 * opt["ratio_72"].min(), r72_hi=100 * opt["ratio_72"].max(),
                free72_lo=opt["free_72"].min(), free72_hi=opt["free_72"].max(),
                a72_lo=opt["amplitude_72h_km"].min(), a72_hi=opt["amplitude_72h_km"].max())
    return key, fill(T, f"verdict.{key}", name=name, runs=runs, eliminated_pct=100 * ELIMINATED,
                     damped_pct=100 * DAMPED, settled_km=SETTLED_KM, speed=speed, cost=cost, clipped=clipped,
                     others=others)


def _word(a: float, b: float, smaller: str, larger: str) -> str:
    return fill(T, "equal") if _close(a, b) else fill(T, smaller if a < b else larger)


def _compare(recs: pd.DataFrame, bests: dict) -> tuple[str, dict]:
    """The two actuators' optimal runs after the same start (control_offset): the paragraph, and ``fast``,
    ``slow``, ``factor`` (of the settling times) if one settles faster."""
    if recs.empty:
        return "", {}
    opt = recs[recs["nominal"] & (recs["case"] == "control_offset") & np.isfinite(recs["time_below_1km_h"])]
    first = {a: g.iloc[0] for a, g in opt.groupby("actuator", sort=False)}
    if len(first) < 2:
        return "", {}
    fast, slow = sorted(first, key=lambda a: first[a]["time_below_1km_h"])[:2]
    f, w = first[fast], first[slow]
    offset_km = f["initial_station_offset_km"]
    if _close(f["time_below_1km_h"], w["time_below_1km_h"]):
        return fill(T, "verdict.compare.same", offset_km=offset_km, t=f["time_below_1km_h"]), {}
    tau = {a: _tau(bests[a]["decay_rate_per_h"]) if a in bests else math.nan for a in (fast, slow)}
    factor = w["time_below_1km_h"] / f["time_below_1km_h"]
    return fill(T, "verdict.compare", offset_km=offset_km, fast=fast, slow=slow,
                factor=factor, t_fast=f["time_below_1km_h"],
                t_slow=w["time_below_1km_h"], tau_fast=tau[fast], tau_slow=tau[slow],
                stroke_cmp=_word(f["peak_stroke_km"], w["peak_stroke_km"], "less", "more"),
                stroke_fast=f["peak_stroke_km"], stroke_slow=w["peak_stroke_km"],
                rate_cmp=_word(f["peak_rate_m_s"], w["peak_rate_m_s"], "lower", "higher"),
                rate_fast=f["peak_rate_m_s"], rate_slow=w["peak_rate_m_s"],
                power_cmp=_word(f["peak_power_kW"], w["peak_power_kW"], "less", "more"),
                power_fast=f["peak_power_kW"], power_slow=w["peak_power_kW"]), {"fast": fast, "slow": slow,
                                                                                 "factor": factor}


def _delay_caveat(delay, duration_h: float) -> str:
    if delay is None or delay.empty or not DELAY <= set(delay.columns):
        return ""
    n = int(delay["n_modes"].max())
    d = delay[(delay["n_modes"] == n) & (delay["delay_s"] > 0)]
    grows = d[d["max_growth_per_h"] > 0]
    if len(grows):
        fast = grows[grows["max_growth_per_h"] > 1.0 / duration_h] if math.isfinite(duration_h) else grows.iloc[:0]
        fast_text = (fill(T, "verdict.delay.fast", delay=fast["delay_s"].min(), duration_h=duration_h)
                     if len(fast) and fast["delay_s"].min() > grows["delay_s"].min() else "")
        return fill(T, "verdict.delay", delay=grows["delay_s"].min(), n=n, fast=fast_text)
    return fill(T, "verdict.delay.none", delay=d["delay_s"].max()) if len(d) else ""


def _verdict(recs: pd.DataFrame, bests: dict, delay) -> list[str]:
    names = sorted(set(ACTUATORS) | set(recs["actuator"]), key=lambda a: (_order(a), a))
    keys, parts = {}, []
    for name in names:
        keys[name], text = _verdict_actuator(recs, name, bests.get(name))
        parts.append(text)
    compare, fastest = _compare(recs, bests)
    if compare:
        parts.append(compare)
    caveat = _delay_caveat(delay, _duration(recs))
    key = next(iter(set(keys.values()))) if len(set(keys.values())) == 1 else None
    if key is not None and len(keys) >= 2:
        faster = fill(T, "verdict.claim.faster", **fastest) if fastest and key != "fails" else ""
        parts.append(fill(T, f"verdict.claim.all.{key}", faster=faster, delay=caveat,
                          names=(" nor the " if key == "fails" else " and the ").join(names)))
    else:
        claims = [fill(T, f"verdict.claim.{keys[a]}" if keys[a] else "verdict.claim.not_computed", name=a,
                       half=fill(T, f"verdict.half.{a}") if a in ACTUATORS else a) for a in names]
        parts.append(fill(T, "verdict.claim", claims="; ".join(claims), delay=caveat))
    return parts


def control_markdown(cat: pd.DataFrame, locus: pd.DataFrame | None, best, figures: dict | None = None,
                     settings: dict | None = None, delay: pd.DataFrame | None = None) -> str:
    """Section "Oscillation control at the anchor and the counterweight (Edwards' claim)": the law, the gain locus
    of each actuator, the +40 km start, the counterweight changes, the sensor delay, the limits, the energy balance
    and the verdict on each actuator.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog (one row per run, thesis units) of any subset of :data:`CASES`; other rows are ignored.
        Optional columns :data:`RUN_SETTINGS` (each run's limits and whether its gain was its model's optimum).
    locus : pandas.DataFrame or None
        Closed-loop branches (``actuator``, ``gain``, ``mode``, ``period_h``, ``damping``, ``decay_rate_per_h``).
    best : pandas.DataFrame, dict or None
        The optimal gains, one row per actuator (``actuator``, ``best_gain``, ``period_h``, ``damping``,
        ``decay_rate_per_h``), or a mapping actuator -> gain.
    figures : dict of str to str, optional
        ``"damping"``, ``"controlled"`` -> the PNG's path relative to the report; a missing one is not embedded.
    settings : dict, optional
        The assumed ``max_stroke_km``, ``max_rate_m_s``, ``centering_h``; missing keys:
        :func:`reference_settings`.
    delay : pandas.DataFrame, optional
        The sensor-delay table (``actuator``, ``delay_s``, ``n_modes``, ``gain``, ``period_h``, ``damping``,
        ``decay_rate_per_h``, ``max_growth_per_h``, ``growth_period_min``).

    Returns
    -------
    str
    """
    if isinstance(best, Real):
        raise TypeError("control_markdown: best must be the per-actuator table (actuator, best_gain, ...) "
                        f"or a mapping actuator -> gain, not the single gain {best!r}")
    figures = figures or {}
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    parts = [fill(T, "heading")]
    if runs.empty:
        return "\n\n".join(parts + [fill(T, "nothing")])
    s = reference_settings(runs, settings)
    bests = best_rows(best)
    recs = _records(runs, {a: r["best_gain"] for a, r in bests.items()}, s)
    first = runs.iloc[0]
    parts.append(fill(T, "intro", preset=first.get("preset", "—"), station_mass_t=_num(first, "station_mass_t"),
                      n_modes=first.get("n_modes"), method=first.get("method", "—"),
                      period_h=_num(first, "first_mode_period_h"), settled_km=SETTLED_KM,
                      zone_pct=100 * STROKE_ZONE, stages=SENSOR_STAGES, **s))
    parts += [fill(T, "locus.heading"), *_locus(locus, bests)]
    if "damping" in figures:
        parts.append(f"![closed-loop damping of the anchor and the counterweight against their gains]"
                     f"({figures['damping']})")
    parts += [fill(T, "offset.heading"), _offset(runs, recs)]
    offset = _rows(runs, "control_offset")
    if "controlled" in figures and not offset.empty:
        km = fmt(_num(offset.iloc[0], "initial_station_offset_km"), "{:+g}")
        parts.append(f"![station oscillation and the actuators' motion after the {km} km start]"
                     f"({figures['controlled']})")
    parts += [fill(T, "counterweight.heading"), _counterweight(runs, recs),
              fill(T, "delay.heading"), _delay(delay, recs),
              fill(T, "limits.heading"), _limits_section(recs),
              _energy(runs, recs), fill(T, "verdict.heading"), *_verdict(recs, bests, delay)]
    return "\n\n".join(parts)
