"""The closed-loop linear analysis in the control section (:mod:`sepipe.rendering.report.control`): the gain
locus of each actuator (its table, the paragraph per actuator and their comparison) and the sensor-delay table
with the onset of growth, its dependence on the resolution, the first mode's decay against the delay and the
time-domain runs with a delay; the inputs are the tables of :mod:`sepipe.analysis.control_locus`.
"""
from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np
import pandas as pd

from ...analysis import locus_verdicts as lv
from ...analysis.control_metrics import SETTLED_KM
from ...analysis.control_runs import duration as _duration
from ...analysis.locus_verdicts import CRITICAL, DELAY, LOCUS, MOVED  # noqa: F401
from ...physics.control.actuator import SENSOR_STAGES
from ..markdown import fmt, md_table
from .control_runs import T, _num, _order, _settled
from .prose import fill, join

BARELY = 0.10  # a delay "barely" affects the first mode: its decay rate within 10 % of the ideal sensor's
RESOLUTION = 2.0  # growth rates at two resolutions "depend on it": a sign change or more than this factor


# --- the locus ---------------------------------------------------------------------------------------------
def _locus_actuator(v: lv.LocusActuator | None, name: str) -> str:
    if v is None:
        return fill(T, "locus.actuator_not_computed", name=name)
    fields = asdict(v)
    other_text = (fill(T, "locus.others.less" if v.others_less else "locus.others",
                       modes=join(T, "locus.other", v.others)) if v.others else "")
    fields.update(periods=list(v.periods), critical=fill(T, "critical" if v.critical else "underdamped"),
                  shape=fill(T, f"locus.{v.shape}", **fields), one="" if v.one is None else fill(T, "locus.one", **v.one),
                  large=fill(T, f"locus.{v.large}", **fields), others=other_text)
    return fill(T, "locus.text", **fields)


def _locus(locus, bests: dict) -> list[str]:
    rec = lv.locus_summary(locus, bests)
    if rec is None:
        return [fill(T, "locus.not_computed")]
    table = []
    for row in rec.rows:
        if len(row) == 1:
            table.append([row[0]] + ["—"] * (6 + len(rec.modes)))
            continue
        a, gain, period, zeta, rate, efold, top, zetas = row
        table.append([a, fmt(gain, "{:.4g}"), "overdamped" if period == math.inf else fmt(period, "{:.4g}"),
                      fmt(zeta, "{:.4f}"), fmt(rate, "{:.3f}"), fmt(efold, "{:.2f}"),
                      "—" if top is None else f"{fmt(top[0], '{:.3f}')} (g = {fmt(top[1], '{:.3g}')})"]
                     + [fmt(z, "{:.3f}") for z in zetas])
    head = (["actuator", "optimal gain g*", "period at g* (h)", "zeta at g*", "decay rate at g* (1/h)",
             "e-folding time (h)", "largest first-mode zeta"] + [f"mode {m}: zeta at g*" for m in rec.modes])
    parts = [fill(T, "locus.summary") + "\n\n" + md_table(head, table)]
    parts += [_locus_actuator(lv.locus_actuator(lv.locus_of(locus, a), bests.get(a), a), a) for a in rec.names]
    if rec.compare is not None:
        parts.append(fill(T, "locus.compare", **rec.compare))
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

