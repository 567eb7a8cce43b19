"""Report section "Oscillation control at the anchor (Edwards' claim)" of ``report/STUDIES.md``.

The section formats the run catalog of the cases control_offset and control_counterweight (thesis units, the
columns of :mod:`sepipe.analysis.control_metrics`), the closed-loop locus against the gain
(:mod:`sepipe.analysis.control_locus`: gain, mode, period_h, damping, decay_rate_per_h) and the optimal gain;
its wording is ``templates/control.md``. Every number in the text comes from these inputs or from the runs'
control settings (``settings``; default: the schema's defaults). The verdict is decided here from the numbers:
each controlled run is compared with the free run of the same case and counterweight. A missing case, locus or
free run gives a "not computed" line.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ...analysis.control_metrics import SETTLED_KM
from ...pipeline.schema import ControlConfig
from ..markdown import fmt, md_table
from .prose import fill, join

__all__ = ["CASES", "control_markdown", "default_settings"]

T = "control"
CASES = ("control_offset", "control_counterweight")
SETTINGS = ("max_stroke_km", "max_rate_m_s", "centering_h")
GAIN_TOLERANCE = 0.05  # a run within 5 % of the optimal gain is "at the optimum"
ELIMINATED = 0.01  # "eliminated": 72 h amplitude at most this fraction of the free run's, and settled
DAMPED = 0.5  # "damped": 72 h amplitude at most this fraction of the free run's
CRITICAL = 0.99  # first-mode zeta called "critically damped"
TWIN_KEYS = ("counterweight_scale", "initial_station_offset_km", "station_mass_t")  # a free twin matches these


def default_settings() -> dict:
    """``max_stroke_km``, ``max_rate_m_s``, ``centering_h``: the defaults of ``control`` in the config schema."""
    c = ControlConfig()
    return {k: float(getattr(c, k)) for k in SETTINGS}


def _rows(cat: pd.DataFrame, case: str) -> pd.DataFrame:
    return cat[cat["case"] == case] if "case" in cat else cat.iloc[:0]


def _controlled(rows: pd.DataFrame) -> pd.Series:
    act = rows["control_actuator"] if "control_actuator" in rows else pd.Series(np.nan, index=rows.index)
    return act.notna() & ~act.astype(str).isin(["none", ""])


def _name(row) -> str:
    """The run's member name (its file's stem), else its actuator."""
    stem = Path(str(row.get("path", "") or "")).stem
    return stem or str(row.get("control_actuator", "run"))


def _num(row, key) -> float:
    try:
        return float(row.get(key, math.nan))
    except (TypeError, ValueError):
        return math.nan


def _twin(cat: pd.DataFrame, row):
    """The free run of ``row``'s case with the same counterweight, offset and station (or None)."""
    rows = _rows(cat, row["case"])
    free = rows[~_controlled(rows)]
    for key in TWIN_KEYS:
        if key in free and math.isfinite(_num(row, key)):
            free = free[np.isclose(free[key].astype(float), _num(row, key))]
    return free.iloc[0] if len(free) else None


def _pairs(cat: pd.DataFrame) -> pd.DataFrame:
    """One row per controlled run of :data:`CASES`: its metrics, name, and its free twin's amplitudes."""
    out = []
    for case in CASES:
        rows = _rows(cat, case)
        for _, r in rows[_controlled(rows)].iterrows():
            free = _twin(cat, r)
            rec = {k: _num(r, k) for k in ("control_gain", "closed_loop_damping", "amplitude_24h_km",
                                            "amplitude_72h_km", "time_below_1km_h", "peak_stroke_km",
                                            "peak_rate_m_s", "peak_power_kW", "anchor_work_GJ", "stroke_exceeded",
                                            "rate_exceeded", "energy_drift_relative", "first_mode_period_h",
                                            "duration_h", "counterweight_scale")}
            rec.update(case=case, name=_name(r), free_24=math.nan if free is None else _num(free, "amplitude_24h_km"),
                       free_72=math.nan if free is None else _num(free, "amplitude_72h_km"))
            out.append(rec)
    df = pd.DataFrame(out)
    if not df.empty:
        df["ratio_24"] = df["amplitude_24h_km"] / df["free_24"]
        df["ratio_72"] = df["amplitude_72h_km"] / df["free_72"]
    return df


def _settled(t, duration) -> str:
    return fmt(t, "{:.1f}") if math.isfinite(t) else f"> {fmt(duration, '{:g}')}"


def _exceeded(r) -> str:
    hit = [f"{what} {fmt(v, spec)} {unit}" for what, flag, v, spec, unit in
           (("stroke", r["stroke_exceeded"], r["peak_stroke_km"], "{:.1f}", "km"),
            ("rate", r["rate_exceeded"], r["peak_rate_m_s"], "{:.1f}", "m/s")) if flag > 0]
    return ", ".join(hit) or "no"


# --- the locus ---------------------------------------------------------------------------------------------
def _at(locus: pd.DataFrame, mode: int, gain: float):
    """The locus row of ``mode`` at the grid gain nearest ``gain`` (in log gain; gains > 0)."""
    b = locus[(locus["mode"] == mode) & (locus["gain"] > 0)]
    return b.iloc[int(np.argmin(np.abs(np.log(b["gain"].values / gain))))] if len(b) else None


def _tau(rate) -> float:
    return 1.0 / rate if rate > 0 else math.nan


def _locus(locus: pd.DataFrame, best: float, s: dict) -> str:
    if locus is None or locus.empty or not math.isfinite(best) or best <= 0 or _at(locus, 1, best) is None:
        return fill(T, "locus.not_computed")
    open_loop = locus[locus["gain"] == 0].sort_values("mode")
    period1 = float(open_loop["period_h"].iloc[0]) if len(open_loop) else math.nan
    b1 = locus[(locus["mode"] == 1) & (locus["gain"] > 0)].sort_values("gain")
    opt, lo, one, hi = _at(locus, 1, best), _at(locus, 1, best / 10.0), _at(locus, 1, 1.0), b1.iloc[-1]
    over = b1[~np.isfinite(b1["period_h"])]
    overdamped = (fill(T, "locus.overdamped", over_lo=over["gain"].min(), over_hi=over["gain"].max(),
                       over_rate=over["decay_rate_per_h"].iloc[-1]) if len(over) else fill(T, "locus.never_over"))
    large = "locus.anchor_mode" if math.isfinite(hi["period_h"]) and hi["period_h"] > 10 * period1 else "locus.large"
    others = []
    for mode in sorted(int(m) for m in locus["mode"].unique() if m != 1):
        row, b = _at(locus, mode, best), locus[(locus["mode"] == mode) & (locus["gain"] > 0)]
        top = b.loc[b["damping"].idxmax()]
        others.append({"mode": mode, "period": open_loop.loc[open_loop["mode"] == mode, "period_h"].max(),
                           "zeta": row["damping"], "tau": _tau(row["decay_rate_per_h"]), "zeta_max": top["damping"],
                           "gain_max": top["gain"]})
    less = all(o["zeta"] < opt["damping"] for o in others)
    other_text = (fill(T, "locus.others.less" if less else "locus.others", modes=join(T, "locus.other", others))
                  if others else "")
    return fill(T, "locus.text", periods=list(open_loop["period_h"]), best=best, grid_gain=opt["gain"],
                zeta=opt["damping"], critical=fill(T, "critical" if opt["damping"] >= CRITICAL else "underdamped"),
                rate=opt["decay_rate_per_h"], tau_h=_tau(opt["decay_rate_per_h"]),
                tau_min=60.0 * _tau(opt["decay_rate_per_h"]), tau_periods=_tau(opt["decay_rate_per_h"]) / period1,
                lo_gain=lo["gain"], lo_zeta=lo["damping"], lo_tau=_tau(lo["decay_rate_per_h"]),
                overdamped=overdamped, one_gain=one["gain"], one_zeta=one["damping"],
                one_rate=one["decay_rate_per_h"], one_slower=opt["decay_rate_per_h"] / one["decay_rate_per_h"],
                large=fill(T, large, hi_gain=hi["gain"], hi_period=hi["period_h"], hi_zeta=hi["damping"],
                           hi_rate=hi["decay_rate_per_h"], hi_tau=_tau(hi["decay_rate_per_h"]),
                           centering_h=s["centering_h"]),
                others=other_text)


# --- the two cases -----------------------------------------------------------------------------------------
def _offset(cat: pd.DataFrame, pairs: pd.DataFrame) -> str:
    rows = _rows(cat, "control_offset")
    free = rows[~_controlled(rows)]
    ctl = pairs[pairs["case"] == "control_offset"].sort_values("control_gain") if len(pairs) else pairs
    if rows.empty or free.empty or ctl.empty:
        return fill(T, "not_computed", case="control_offset", what="free and controlled runs")
    f = free.iloc[0]
    text = fill(T, "offset.text", offset_km=_num(f, "initial_station_offset_km"), n=len(ctl),
                gains=list(ctl["control_gain"]), duration_h=_num(f, "duration_h"),
                free_24=_num(f, "amplitude_24h_km"), free_72=_num(f, "amplitude_72h_km"))
    head = [[_name(f), "—", "—", fmt(_num(f, "amplitude_24h_km"), "{:.3f}"),
             fmt(_num(f, "amplitude_72h_km"), "{:.3f}"), "1",
             _settled(_num(f, "time_below_1km_h"), _num(f, "duration_h"))] + ["—"] * 5]
    body = [[r.name, fmt(r.control_gain, "{:.4f}"), fmt(r.closed_loop_damping, "{:.4f}"),
             fmt(r.amplitude_24h_km, "{:.3f}"), fmt(r.amplitude_72h_km, "{:.4f}"), fmt(r.ratio_72, "{:.1e}"),
             _settled(r.time_below_1km_h, r.duration_h), fmt(r.peak_stroke_km, "{:.1f}"),
             fmt(r.peak_rate_m_s, "{:.1f}"), fmt(r.peak_power_kW, "{:.0f}"), fmt(r.anchor_work_GJ, "{:+.3f}"),
             _exceeded(r._asdict())] for r in ctl.itertuples()]
    return text + "\n\n" + md_table(["run", "gain", "zeta", "amplitude 24 h (km)", "amplitude 72 h (km)",
                                     "72 h / free", f"below {SETTLED_KM:g} km after (h)", "peak stroke (km)",
                                     "peak rate (m/s)", "peak power (kW)", "anchor work (GJ)", "limit exceeded"],
                                    head + body)


def _counterweight(cat: pd.DataFrame, pairs: pd.DataFrame) -> str:
    ctl = pairs[pairs["case"] == "control_counterweight"] if len(pairs) else pairs
    if _rows(cat, "control_counterweight").empty or ctl.empty:
        return fill(T, "not_computed", case="control_counterweight", what="controlled runs")
    ctl = ctl.sort_values("counterweight_scale")
    rows = _rows(cat, "control_counterweight")
    mass = {round(float(r["counterweight_scale"]), 6): _num(r, "counterweight_mass_t") for _, r in rows.iterrows()}
    text = fill(T, "counterweight.text", scales=list(ctl["counterweight_scale"]),
                mass_lo=min(mass.values()), mass_hi=max(mass.values()), initial=rows["initial"].iloc[0]
                if "initial" in rows else "—", gain_lo=ctl["control_gain"].min(), gain_hi=ctl["control_gain"].max(),
                duration_h=ctl["duration_h"].max())
    table = [[fmt(r.counterweight_scale, "{:.3f}"), fmt(mass.get(round(r.counterweight_scale, 6)), "{:.1f}"),
              fmt(r.first_mode_period_h, "{:.3f}"), fmt(r.control_gain, "{:.4f}"), fmt(r.free_24, "{:.1f}"),
              fmt(r.free_72, "{:.1f}"), fmt(r.amplitude_24h_km, "{:.3f}"), fmt(r.amplitude_72h_km, "{:.4f}"),
              _settled(r.time_below_1km_h, r.duration_h), fmt(r.peak_stroke_km, "{:.1f}"),
              fmt(r.peak_rate_m_s, "{:.1f}"), fmt(r.peak_power_kW, "{:.0f}"), _exceeded(r._asdict())]
             for r in ctl.itertuples()]
    return text + "\n\n" + md_table(["scale", "counterweight (t)", "T_1 (h)", "gain", "free 24 h (km)",
                                     "free 72 h (km)", "anchor 24 h (km)", "anchor 72 h (km)",
                                     f"below {SETTLED_KM:g} km after (h)", "peak stroke (km)", "peak rate (m/s)",
                                     "peak power (kW)", "limit exceeded"], table)


def _energy(cat: pd.DataFrame, pairs: pd.DataFrame) -> str:
    if pairs.empty or not np.isfinite(pairs["energy_drift_relative"]).any():
        return fill(T, "energy.not_computed")
    worst = pairs.loc[pairs["energy_drift_relative"].idxmax()]
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    free = runs[~_controlled(runs)]
    return fill(T, "energy", n=len(pairs), drift=worst["energy_drift_relative"], worst=worst["name"],
                n_free=len(free), free_drift=free["energy_drift_relative"].max() if len(free) else None)


# --- the verdict -------------------------------------------------------------------------------------------
def _verdict(pairs: pd.DataFrame, best: float, s: dict) -> str:
    compared = pairs.dropna(subset=["ratio_72"]) if len(pairs) else pairs
    if compared.empty:
        return fill(T, "verdict.not_computed")
    near = np.abs(compared["control_gain"] / best - 1.0) <= GAIN_TOLERANCE if math.isfinite(best) else False
    opt = compared[near] if np.any(near) else compared
    rest = compared[~near] if np.any(near) else compared.iloc[:0]
    settled = np.isfinite(opt["time_below_1km_h"])
    key = ("eliminates" if (opt["ratio_72"] <= ELIMINATED).all() and settled.all()
           else "reduces" if (opt["ratio_72"] <= DAMPED).all() else "fails")
    t = opt["time_below_1km_h"][settled]
    periods = (t / opt["first_mode_period_h"][settled])
    speed = (fill(T, "verdict.settle", t_lo=t.min(), t_hi=t.max(), p_lo=periods.min(), p_hi=periods.max(),
                  settled_km=SETTLED_KM, never=fill(T, "verdict.never", k=int((~settled).sum()))
                  if (~settled).any() else "") if len(t) else fill(T, "verdict.never_all", settled_km=SETTLED_KM))
    big = {k: opt.loc[opt[k].idxmax()] for k in ("peak_stroke_km", "peak_rate_m_s", "peak_power_kW")}
    work = opt["anchor_work_GJ"]
    cost = fill(T, "verdict.cost", stroke=big["peak_stroke_km"]["peak_stroke_km"],
                stroke_run=big["peak_stroke_km"]["name"], rate=big["peak_rate_m_s"]["peak_rate_m_s"],
                rate_run=big["peak_rate_m_s"]["name"], power=big["peak_power_kW"]["peak_power_kW"],
                power_run=big["peak_power_kW"]["name"],
                work=fill(T, "verdict.work.out" if (work < 0).all() else "verdict.work", work_lo=work.min(),
                          work_hi=work.max()))
    hit = pairs[(pairs["stroke_exceeded"] > 0) | (pairs["rate_exceeded"] > 0)]
    records = [{"name": r["name"], "what": _exceeded(r)} for _, r in hit.iterrows()]
    limits = fill(T, "verdict.limits.some" if records else "verdict.limits.none", n=len(pairs),
                  max_stroke_km=s["max_stroke_km"], max_rate_m_s=s["max_rate_m_s"],
                  runs=join(T, "verdict.limit_run", records), n_hit=len(records))
    opt_hit = opt["name"].isin(hit["name"])
    claim = (fill(T, f"verdict.claim.{key}.within") if not opt_hit.any() else
             fill(T, f"verdict.claim.{key}.partly", within=", ".join(opt["name"][~opt_hit]) or "none of them",
                  beyond=", ".join(opt["name"][opt_hit])))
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
    gains = (fill(T, "verdict.at_optimum", best=best, tolerance_pct=100 * GAIN_TOLERANCE) if np.any(near)
             else fill(T, "verdict.all_gains"))
    return fill(T, f"verdict.{key}", n=len(opt), runs=", ".join(opt["name"]), gains=gains,
                r24_lo=100 * opt["ratio_24"].min(), r24_hi=100 * opt["ratio_24"].max(),
                r72_lo=100 * opt["ratio_72"].min(), r72_hi=100 * opt["ratio_72"].max(),
                free72_lo=opt["free_72"].min(), free72_hi=opt["free_72"].max(),
                a72_lo=opt["amplitude_72h_km"].min(), a72_hi=opt["amplitude_72h_km"].max(),
                eliminated_pct=100 * ELIMINATED, damped_pct=100 * DAMPED, settled_km=SETTLED_KM,
                speed=speed, cost=cost, others=others, limits=limits, claim=claim)


def control_markdown(cat: pd.DataFrame, locus: pd.DataFrame | None, best_gain: float | None,
                     figures: dict | None = None, settings: dict | None = None) -> str:
    """Section "Oscillation control at the anchor (Edwards' claim)": the law, the gain locus, the +40 km start,
    the counterweight changes, the energy balance and the verdict.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog (one row per run, thesis units) of any subset of :data:`CASES`; other rows are ignored.
    locus : pandas.DataFrame or None
        Closed-loop branches (``gain``, ``mode``, ``period_h``, ``damping``, ``decay_rate_per_h``).
    best_gain : float or None
        The optimal gain (fastest first-mode decay).
    figures : dict of str to str, optional
        ``"damping"``, ``"controlled"`` -> the PNG's path relative to the report; a missing one is not embedded.
    settings : dict, optional
        The runs' ``max_stroke_km``, ``max_rate_m_s``, ``centering_h``; missing keys: :func:`default_settings`.

    Returns
    -------
    str
    """
    figures, s = figures or {}, {**default_settings(), **(settings or {})}
    best = math.nan if best_gain is None else float(best_gain)
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    parts = [fill(T, "heading")]
    if runs.empty:
        return "\n\n".join(parts + [fill(T, "nothing")])
    first = runs.iloc[0]
    pairs = _pairs(runs)
    parts.append(fill(T, "intro", preset=first.get("preset", "—"), station_mass_t=_num(first, "station_mass_t"),
                      n_modes=first.get("n_modes"), method=first.get("method", "—"),
                      period_h=_num(first, "first_mode_period_h"), settled_km=SETTLED_KM, **s))
    parts += [fill(T, "locus.heading"), _locus(locus, best, s)]
    if "damping" in figures:
        parts.append(f"![closed-loop damping against the anchor's gain]({figures['damping']})")
    parts += [fill(T, "offset.heading"), _offset(runs, pairs)]
    offset = _rows(runs, "control_offset")
    if "controlled" in figures and not offset.empty:
        km = fmt(_num(offset.iloc[0], "initial_station_offset_km"), "{:+g}")
        parts.append(f"![station oscillation and anchor motion after the {km} km start]({figures['controlled']})")
    parts += [fill(T, "counterweight.heading"), _counterweight(runs, pairs), _energy(runs, pairs),
              fill(T, "verdict.heading"), _verdict(pairs, best, s), fill(T, "verdict.counterweight")]
    return "\n\n".join(parts)
