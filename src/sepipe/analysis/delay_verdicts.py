"""The sensor-delay table of the control study read as a plain record, for the control section of
``report/STUDIES.md`` (:mod:`sepipe.rendering.report.control_locus` words it): where a mode starts to grow, how
that depends on the resolution, what the delay does to the first mode, and the time-domain runs with a delay.

Inputs: the sensor-delay table of rule compute_control_locus (``actuator``, ``delay_s``, ``n_modes``, ``gain``,
``damping``, ``decay_rate_per_h``, ``max_growth_per_h`` in 1/h, ``growth_period_min``) and the run records of
:func:`sepipe.analysis.control_runs.run_records` (thesis units). The converged delay study is
:mod:`.delay_study`'s and is read elsewhere.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .catalog_rows import cell
from .control_runs import duration, order
from .locus_verdicts import DELAY

__all__ = ["BARELY", "RESOLUTION", "DelayFirst", "DelayTable", "delay_first", "delay_runs", "delay_table"]

BARELY = 0.10  # a delay "barely" affects the first mode: its decay rate within 10 % of the ideal sensor's
RESOLUTION = 2.0  # growth rates at two resolutions "depend on it": a sign change or more than this factor


def _growing(pick, name: str, delays, n: int, rate: float) -> list[float]:
    """The delays > 0 at which the fastest mode of ``name`` at resolution ``n`` grows faster than ``rate`` (1/h;
    NaN: none)."""
    return [x for x in delays if x > 0 and (name, x, n) in pick and pick[(name, x, n)]["max_growth_per_h"] > rate]


@dataclass(frozen=True)
class DelayFirst:
    """The first mode's decay rate against the delay at the coarsest resolution, relative to the ideal sensor's
    (changes in %): ``short``: at the runs' delays (else the shortest), ``beyond``: those more than
    :data:`BARELY` away (``affected``: any), ``within``: per actuator the longest delay up to which every change
    stays within it, ``long``: the longest delay's change where it is not shown already. Each a tuple of dicts
    (``name``, ``delay`` s, ``change`` %)."""
    short: tuple
    beyond: tuple
    within: tuple
    long: tuple
    affected: bool


def delay_first(pick, names, delays, n: int, recs: pd.DataFrame) -> DelayFirst | None:
    """None without an actuator whose ideal-sensor first mode decays and that has a delay > 0."""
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
        return None
    return DelayFirst(short=tuple(short), beyond=tuple(beyond), within=tuple(within), long=tuple(long),
                      affected=bool(beyond))


def delay_runs(recs: pd.DataFrame) -> tuple:
    """The time-domain runs with a delay (at the optimal gain, the assumed limits) against the same actuator's
    nominal run of the same case and counterweight: dicts of ``delay`` s, ``name`` (actuator), ``run``, settling
    ``t`` and ``t0`` (h, NaN: not within ``duration``/``ref_duration``), ``a72``/``a72_0`` (km), ``growth_h``
    (its model's fastest mode, 1/h), ``growth`` ("grows", "decays", or None for no finite rate), ``factor`` (the
    growth over the run), ``n_modes``."""
    if recs.empty:
        return ()
    out = []
    for _, r in recs[(recs["delay"] > 0) & recs["optimal"] & recs["default_limits"]].iterrows():
        ref = recs[recs["nominal"] & (recs["actuator"] == r["actuator"]) & (recs["case"] == r["case"])
                   & np.isclose(recs["counterweight_scale"].fillna(1.0), r["counterweight_scale"]
                                if math.isfinite(r["counterweight_scale"]) else 1.0)]
        if ref.empty:
            continue
        ref = ref.iloc[0]
        growth_h = r["closed_loop_max_growth_per_s"] * 3600.0
        out.append({"delay": r["delay"], "name": r["actuator"], "run": r["name"], "t": r["time_below_1km_h"],
                    "duration": r["duration_h"], "t0": ref["time_below_1km_h"], "ref_duration": ref["duration_h"],
                    "a72": r["amplitude_72h_km"], "a72_0": ref["amplitude_72h_km"], "growth_h": growth_h,
                    "growth": "grows" if growth_h > 0 else "decays" if math.isfinite(growth_h) else None,
                    "factor": math.exp(growth_h * r["duration_h"]) if growth_h > 0 else math.nan,
                    "n_modes": r["n_modes"]})
    return tuple(out)


@dataclass(frozen=True)
class DelayTable:
    """The sensor-delay table read at its resolutions ``ns`` for the actuators ``names``. ``rows``: (actuator,
    delay s, gain, per N the first mode's (damping, decay rate 1/h) or None, per N the fastest mode's (growth
    1/h, its period min, grows) or None). ``onsets``: per actuator and N a dict: ``grows`` with the first delay
    that makes a mode grow (``delay``, its ``growth``, ``period``) and ``fast`` (the first delay from which one
    e-folds within the runs' ``duration_h``, with its growth; None if that is the same delay or never), or not
    (``delay``: the longest computed). ``resolution``: None with one N, else the actuators whose growth at the
    coarsest and finest N differs in sign or by more than :data:`RESOLUTION` (dicts at the delay where it is
    largest; empty: about the same). ``first``: :class:`DelayFirst` (None). ``runs``: :func:`delay_runs`,
    ``runs_n``: their resolutions."""
    ns: tuple
    names: tuple
    rows: tuple
    duration_h: float
    onsets: tuple
    resolution: tuple | None
    first: DelayFirst | None
    runs: tuple
    runs_n: tuple


def _resolution(pick, names, delays, ns) -> tuple | None:
    if len(ns) < 2:
        return None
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
            pairs.append({"name": a, "delay": x, "growth_lo": g_lo, "growth_hi": g_hi, "n_lo": lo_n, "n_hi": hi_n})
    return tuple(pairs)


def delay_table(delay, recs: pd.DataFrame) -> DelayTable | None:
    """None without a usable delay table (the columns :data:`sepipe.analysis.locus_verdicts.DELAY`)."""
    if delay is None or delay.empty or not DELAY <= set(delay.columns):
        return None
    d = delay.copy()
    d["actuator"] = d["actuator"].astype(str)
    ns = sorted(int(n) for n in d["n_modes"].unique())
    names = sorted(d["actuator"].unique(), key=lambda a: (order(a), a))
    pick = {(r["actuator"], float(r["delay_s"]), int(r["n_modes"])): r for _, r in d.iterrows()}
    delays = {a: sorted(float(x) for x in d.loc[d["actuator"] == a, "delay_s"].unique()) for a in names}
    rows = []
    for a in names:
        for x in delays[a]:
            got = [pick.get((a, x, n)) for n in ns]
            rows.append((a, x, next((cell(r, "gain") for r in got if r is not None), math.nan),
                         tuple(None if r is None else (r["damping"], r["decay_rate_per_h"]) for r in got),
                         tuple(None if r is None else (r["max_growth_per_h"], r["growth_period_min"],
                                                       bool(r["max_growth_per_h"] > 0)) for r in got)))
    duration_h = duration(recs)
    onsets = []
    for a in names:
        for n in ns:
            grow = _growing(pick, a, delays[a], n, 0.0)
            if not grow:
                onsets.append({"name": a, "n": n, "grows": False, "delay": max(delays[a])})
                continue
            r, fast = pick[(a, grow[0], n)], _growing(pick, a, delays[a], n, 1.0 / duration_h)
            onsets.append({"name": a, "n": n, "grows": True, "delay": grow[0], "growth": r["max_growth_per_h"],
                           "period": r["growth_period_min"],
                           "fast": ({"delay": fast[0], "growth": pick[(a, fast[0], n)]["max_growth_per_h"]}
                                    if fast and fast[0] != grow[0] else None)})
    runs = delay_runs(recs)
    return DelayTable(ns=tuple(ns), names=tuple(names), rows=tuple(rows), duration_h=duration_h,
                      onsets=tuple(onsets), resolution=_resolution(pick, names, delays, ns),
                      first=delay_first(pick, names, delays, ns[0], recs), runs=runs,
                      runs_n=tuple(sorted({int(x["n_modes"]) for x in runs if math.isfinite(x["n_modes"])})))
