"""The closed-loop linear analysis in the control section (:mod:`sepipe.rendering.report.control`): the gain
locus of each actuator (its table, the paragraph per actuator and their comparison) and the sensor-delay table
with the onset of growth, its dependence on the resolution, the first mode's decay against the delay and the
time-domain runs with a delay. The readings are the records of :mod:`sepipe.analysis.locus_verdicts` and
:mod:`sepipe.analysis.delay_verdicts` (on the tables of :mod:`sepipe.analysis.control_locus`); this module only
words them with ``templates/control.md`` and lays out their tables.
"""
from __future__ import annotations

import math
from dataclasses import asdict

import pandas as pd

from ...analysis import delay_verdicts as dv
from ...analysis import locus_verdicts as lv
from ...analysis.control_metrics import SETTLED_KM
from ...analysis.delay_verdicts import BARELY, RESOLUTION  # noqa: F401
from ...analysis.locus_verdicts import CRITICAL, DELAY, LOCUS, MOVED  # noqa: F401
from ...physics.control.actuator import SENSOR_STAGES
from ..markdown import fmt, md_table
from .control_runs import T, _settled
from .prose import fill, join


# --- the locus ---------------------------------------------------------------------------------------------
def _locus_actuator(v: lv.LocusActuator | None, name: str) -> str:
    if v is None:
        return fill(T, "locus.actuator_not_computed", name=name)
    fields = asdict(v)
    other_text = (fill(T, "locus.others.less" if v.others_less else "locus.others",
                       modes=join(T, "locus.other", v.others)) if v.others else "")
    fields.update(periods=list(v.periods), critical=fill(T, "critical" if v.critical else "underdamped"),
                  shape=fill(T, f"locus.{v.shape}", **fields),
                  one="" if v.one is None else fill(T, "locus.one", **v.one),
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
def _first_text(f: dv.DelayFirst | None) -> str:
    """The first mode's decay against the delay (:func:`sepipe.analysis.delay_verdicts.delay_first`)."""
    if f is None:
        return ""
    long_text = fill(T, "delay.first.long", changes=join(T, "delay.change", f.long, sep=", ")) if f.long else ""
    text = join(T, "delay.change", f.short, sep=", ")
    if f.affected:
        return fill(T, "delay.first.affected", changes=text, barely_pct=100 * dv.BARELY,
                    beyond=join(T, "delay.within", f.beyond, sep=", "), long=long_text)
    return fill(T, "delay.first.barely", changes=text, barely_pct=100 * dv.BARELY,
                within=join(T, "delay.within", f.within, sep=", "), long=long_text)


def _runs_text(rec: dv.DelayTable) -> str:
    """The time-domain runs with a delay against the ideal sensor's ("" without)."""
    if not rec.runs:
        return ""
    records = []
    for r in rec.runs:
        growth = (fill(T, "delay.run.grows", growth_h=r["growth_h"], factor=r["factor"], duration_h=r["duration"])
                  if r["growth"] == "grows" else
                  fill(T, "delay.run.decays", growth_h=r["growth_h"]) if r["growth"] == "decays" else "")
        records.append({**r, "settled_km": SETTLED_KM, "t": _settled(r["t"], r["duration"]),
                        "t0": _settled(r["t0"], r["ref_duration"]), "growth": growth})
    return fill(T, "delay.runs", n_modes=", ".join(map(str, rec.runs_n)) or "—",
                records=join(T, "delay.run", records))


def _delay(delay, recs: pd.DataFrame) -> str:
    rec = dv.delay_table(delay, recs)
    if rec is None:
        return fill(T, "delay.not_computed")
    table = []
    for a, x, gain, firsts, growths in rec.rows:
        cells = [a, fmt(x, "{:g}"), fmt(gain, "{:.4g}")]
        for f in firsts:
            cells += ["—", "—"] if f is None else [fmt(f[0], "{:.4f}"), fmt(f[1], "{:.4f}")]
        for g in growths:
            cells += ["—", "—"] if g is None else [fmt(g[0], "{:+.2g}"), fmt(g[1], "{:.3g}") if g[2] else "—"]
        table.append(cells)
    ns = list(rec.ns)
    head = (["actuator", "delay (s)", "gain"]
            + [h for n in ns for h in (f"zeta_1, N = {n}", f"decay rate_1 (1/h), N = {n}")]
            + [h for n in ns for h in (f"max growth (1/h), N = {n}", f"its period (min), N = {n}")])
    parts = [fill(T, "delay.text", stages=SENSOR_STAGES, resolutions=ns), md_table(head, table)]
    onsets = []
    for o in rec.onsets:
        if not o["grows"]:
            onsets.append(fill(T, "delay.stable", **o))
            continue
        fast = ("" if o["fast"] is None else
                fill(T, "delay.onset.fast", duration_h=rec.duration_h, **o["fast"]))
        onsets.append(fill(T, "delay.onset", **{**o, "fast": fast}))
    onset_text = fill(T, "delay.onsets", records="; ".join(onsets))
    resolution = ("" if rec.resolution is None else
                  fill(T, "delay.resolution", records="; ".join(fill(T, "delay.resolution.pair", **p)
                                                                for p in rec.resolution)) if rec.resolution
                  else fill(T, "delay.resolution.same", resolutions=ns))
    parts.append(fill(T, "delay.explain", onsets=onset_text, resolution=resolution, first=_first_text(rec.first)))
    runs = _runs_text(rec)
    if runs:
        parts.append(runs)
    return "\n\n".join(parts)
