"""The converged sensor-delay study (issue 27) read as plain records, for its part of the control section of
``report/STUDIES.md`` (:mod:`sepipe.rendering.report.control_delay` words them) and for the verdict's caveat.

Inputs: the tables of rule compute_control_delay (:mod:`sepipe.analysis.delay_study`: ``converged``,
``resolution``, ``first``; :mod:`sepipe.analysis.control_margins`: ``margins``). Growth and decay rates in 1/h,
delays and lags in s, periods in min, deviations and margins in % (margins as fractions in the tables).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = ["BELOW_PCT", "ELEMENTS_TAU_S", "RESOLUTION_DELAY_S", "TOLERANCE_PCT", "Controller", "Converged",
           "ConvergedCaveat", "FirstModes", "Margins", "ResolutionCompare", "controller", "converged",
           "converged_caveat", "first_modes", "margins", "pct", "predictions", "resolution"]

TOLERANCE_PCT = 2.0  # "converged": also three meshes within 2 % of each other (delay_study.TOLERANCE otherwise)
BELOW_PCT = -5.0  # a converged limit more than 5 % below the continuum's: the long-delay regime
ELEMENTS_TAU_S = 20000.0  # elements per segment x tau (s) that resolve the band (delay_study.MESH_TAU_S' finest)
RESOLUTION_DELAY_S = 10.0  # the delay of the resolution table (delay_study.RESOLUTION_DELAY_S)


def pct(a, b) -> float:
    """a against b in % (a / b - 1)."""
    return 100.0 * (a / b - 1.0)


def predictions(c: pd.DataFrame) -> tuple:
    """(actuator, the continuum's largest growth rate 1/h, its e-folding time min) from the converged table."""
    lim = c.groupby("actuator", sort=False)["predicted_per_h"].first()
    return tuple((s, lim[s], 60 / lim[s]) for s in lim.index)


@dataclass(frozen=True)
class Converged:
    """The largest growth against the delay on the refined meshes. ``rows``: (actuator, delay, meshes, growth on
    each, Richardson limit, order, converged, continuum, limit vs continuum %, its period, the continuum's
    period); converged: the table says so, or three meshes within :data:`TOLERANCE_PCT` of each other.
    ``agree``: |deviation| % of the converged rows not more than :data:`BELOW_PCT` below the continuum;
    ``unconverged``: dicts (name, delay, growth on the finest mesh) of the others, with ``need`` the mesh that
    resolves the shortest of them (None without); ``long``: dicts (name, delay, growth = limit) of the converged
    rows below the continuum by more than BELOW_PCT; ``mesh_max``: the finest mesh of the table."""
    rows: tuple
    agree: tuple
    unconverged: tuple
    long: tuple
    mesh_max: int
    need: float | None


def converged(c: pd.DataFrame) -> Converged:
    rows, agree, unconv, long = [], [], [], []
    for (site, d), g in c.groupby(["actuator", "delay_s"], sort=False):
        g = g.sort_values("n_elements")
        r = g.iloc[-1]
        vals = g["max_growth_per_h"].to_numpy()
        spread = np.ptp(vals) / abs(vals[-1]) if vals[-1] else math.inf  # oscillating but within 2 % of each other
        ok = bool(r["converged"]) or (len(vals) >= 3 and spread <= TOLERANCE_PCT / 100.0)
        dev = pct(r["limit_per_h"], r["predicted_per_h"])
        rows.append((site, d, tuple(int(n) for n in g["n_elements"]), tuple(g["max_growth_per_h"]), r["limit_per_h"],
                     r["order"], ok, r["predicted_per_h"], dev, r["growth_period_min"], r["predicted_period_min"]))
        if ok and dev > BELOW_PCT:
            agree.append(abs(dev))
        elif not ok:
            unconv.append({"name": site, "delay": d, "growth": r["max_growth_per_h"]})
        if ok and dev <= BELOW_PCT:
            long.append({"name": site, "delay": d, "growth": r["limit_per_h"]})
    return Converged(rows=tuple(rows), agree=tuple(agree), unconverged=tuple(unconv), long=tuple(long),
                     mesh_max=int(c["n_elements"].max()),
                     need=ELEMENTS_TAU_S / min(u["delay"] for u in unconv) if unconv else None)


@dataclass(frozen=True)
class ResolutionCompare:
    """The largest growth at :data:`RESOLUTION_DELAY_S` against the resolution. ``rows``: (method, basis, N, per
    actuator anchor, counterweight: (growth 1/h, servo lag s) or None); ``compare``: the anchor's finest sine
    basis against its finest FEM (``n_sine``, ``sine``, ``n_fem``, ``fem``, ``diff_pct``) and ``above`` ("above"
    if both exceed the converged ``limit``, else "about"); None without the three."""
    delay: float
    rows: tuple
    compare: dict | None


def resolution(res: pd.DataFrame, c: pd.DataFrame) -> ResolutionCompare:
    d = RESOLUTION_DELAY_S
    rows = []
    for (method, basis, n), g in res.groupby(["method", "basis", "resolution"], sort=False):
        by = {r["actuator"]: r for _, r in g.iterrows()}
        rows.append((method, basis, int(n), *(None if (r := by.get(site)) is None else
                                              (r["max_growth_per_h"], r["servo_lag_s"])
                                              for site in ("anchor", "counterweight"))))
    a = res[res["actuator"] == "anchor"]
    sine, fem = a[a["basis"] == "sine"], a[a["method"] == "fem"]
    lim = c[(c["actuator"] == "anchor") & np.isclose(c["delay_s"], d)]["limit_per_h"]
    compare = None
    if len(sine) and len(fem) and len(lim):
        s, f = sine.iloc[-1], fem.iloc[-1]
        limit = float(lim.iloc[0])
        compare = dict(n_sine=int(s["resolution"]), sine=s["max_growth_per_h"], n_fem=int(f["resolution"]),
                       fem=f["max_growth_per_h"], diff_pct=abs(pct(s["max_growth_per_h"], f["max_growth_per_h"])),
                       above="above" if min(s["max_growth_per_h"], f["max_growth_per_h"]) > limit else "about",
                       limit=limit)
    return ResolutionCompare(delay=d, rows=tuple(rows), compare=compare)


@dataclass(frozen=True)
class FirstModes:
    """The first mode against the delay at the finest N of the table, ``n``: ``lags`` (actuator -> servo lag s
    of the ``legendre_log`` basis at that N); ``servo``: the changes (%) of the decay rate with the lagging and
    the ideal servo at 1 s and 3 s (``a1_lag``, ``a1_ideal``, ``a3_lag``, ``a3_ideal``, ``c1_lag``, ``c1_ideal``)
    and ``cw_lag``; ``rows``: (actuator, delay, decay rate with 4 lags and the lagging servo 1/h, its change %,
    with 4 lags and the ideal servo %, with 1 lag and the ideal servo %), each change against the ideal sensor's
    (0 at delay 0 for the ideal servo)."""
    n: int
    lags: dict
    servo: dict
    rows: tuple


def first_modes(first: pd.DataFrame, res: pd.DataFrame) -> FirstModes:
    n = int(first["n_modes"].max())
    f = first[first["n_modes"] == n]

    def rate(site, d, k, servo):
        r = f[(f["actuator"] == site) & np.isclose(f["delay_s"], d) & (f["stages"] == k) & (f["servo"] == servo)]
        return float(r["decay_rate_per_h"].iloc[0]) if len(r) else math.nan

    def rel(site, d, k, servo):
        return pct(rate(site, d, k, servo), rate(site, 0.0, 4, "lagged"))

    leg = res[(res["basis"] == "legendre_log") & (res["resolution"] == n)]
    lag = {r["actuator"]: r["servo_lag_s"] for _, r in leg.iterrows()}
    servo = dict(a1_lag=rel("anchor", 1, 4, "lagged"), a1_ideal=rel("anchor", 1, 4, "ideal"),
                 a3_lag=rel("anchor", 3, 4, "lagged"), a3_ideal=rel("anchor", 3, 4, "ideal"),
                 cw_lag=lag.get("counterweight", math.nan), c1_lag=rel("counterweight", 1, 4, "lagged"),
                 c1_ideal=rel("counterweight", 1, 4, "ideal"))
    rows = []
    for site in ("anchor", "counterweight"):
        for d in sorted(f["delay_s"].unique()):
            rows.append((site, d, rate(site, d, 4, "lagged"),
                         *(rel(site, d, k, s) if d > 0 or s == "lagged" else 0.0
                           for k, s in ((4, "lagged"), (4, "ideal"), (1, "ideal")))))
    return FirstModes(n=n, lags=lag, servo=servo, rows=tuple(rows))


@dataclass(frozen=True)
class Controller:
    """The one-lag sensor (ideal servo, finest N): ``check``: its largest growth (``worst``) over 0 ..
    ``delay_max`` s against the four lags' smallest converged limit (``four`` at ``delay_four``; NaN without),
    None without one-lag rows; ``records``: dicts (name, delay, keep_pct: the first mode's decay in % of the
    ideal sensor's) at 10, 100 and 1000 s."""
    check: dict | None
    records: tuple


def controller(first: pd.DataFrame, c: pd.DataFrame) -> Controller:
    n = int(first["n_modes"].max())
    f = first[(first["n_modes"] == n) & (first["servo"] == "ideal")]
    one = f[f["stages"] == 1]
    four = c.groupby(["actuator", "delay_s"]).last().reset_index()
    four = four[four["converged"] > 0]
    check = (dict(worst=one["max_growth_per_h"].max(), delay_max=one["delay_s"].max(),
                  four=four["limit_per_h"].min() if len(four) else math.nan,
                  delay_four=four.loc[four["limit_per_h"].idxmin(), "delay_s"] if len(four) else math.nan)
             if len(one) else None)
    base = first[(first["n_modes"] == n) & (first["delay_s"] == 0)].groupby("actuator")["decay_rate_per_h"].first()
    records = []
    for site, g in one.groupby("actuator", sort=False):
        for d in (10.0, 100.0, 1000.0):
            r = g[np.isclose(g["delay_s"], d)]
            if len(r) and site in base:
                records.append({"name": site, "delay": d, "keep_pct": 100 * r["decay_rate_per_h"].iloc[0] / base[site]})
    return Controller(check=check, records=tuple(records))


@dataclass(frozen=True)
class Margins:
    """The margins against a wrong k_b or tension gain: the resolutions ``ns``; ``records``: per actuator at the
    finest N the k_b margin (low, %) and the tension-gain margin (high, %) as dicts (name, kb, tg; NaN
    without); ``rows``: (actuator, error, low, N, margin % or NaN: stable) of every table row."""
    ns: tuple
    records: tuple
    rows: tuple


def margins(m: pd.DataFrame) -> Margins:
    fin = m[m["n_modes"] == m["n_modes"].max()]
    records = []
    for site, g in fin.groupby("actuator", sort=False):
        kb = g[(g["error"] == "kb_error") & (g["sign"] < 0)]["margin"]
        tg = g[(g["error"] == "sensor_gain_error") & (g["sign"] > 0)]["margin"]
        records.append({"name": site, "kb": 100 * float(kb.iloc[0]) if len(kb) else math.nan,
                        "tg": 100 * float(tg.iloc[0]) if len(tg) else math.nan})
    rows = tuple((r["actuator"], r["error"], bool(r["sign"] < 0), int(r["n_modes"]),
                  100 * r["margin"] if math.isfinite(r["margin"]) else math.nan) for _, r in m.iterrows())
    return Margins(ns=tuple(int(n) for n in sorted(m["n_modes"].unique())), records=tuple(records), rows=rows)


@dataclass(frozen=True)
class ConvergedCaveat:
    """What the converged study says about a real sensor, for the verdict: ``rates``: per actuator the converged
    limits' range (``lo``, ``hi`` 1/h), the fastest e-folding (``efold`` min) and the delays' range (``d_lo``,
    ``d_hi`` s); ``keep``: (actuator, the one-lag sensor's first-mode decay at 100 s in % of the ideal sensor's);
    ``margins``: (k_b margin low %, actuator) at the finest N."""
    rates: tuple
    keep: tuple
    margins: tuple


def converged_caveat(tables: dict | None) -> ConvergedCaveat | None:
    """None without the tables ``converged``, ``first``, ``margins``."""
    if not tables or any(tables.get(k) is None or tables[k].empty for k in ("converged", "first", "margins")):
        return None
    c = tables["converged"]
    c = c[c["converged"] > 0] if "converged" in c else c
    rates = tuple({"name": site, "lo": g["limit_per_h"].min(), "hi": g["limit_per_h"].max(),
                   "efold": 60.0 / g["limit_per_h"].max(), "d_lo": g["delay_s"].min(), "d_hi": g["delay_s"].max()}
                  for site, g in c.groupby("actuator", sort=False))
    f = tables["first"]
    f = f[(f["n_modes"] == f["n_modes"].max())]
    keep = []
    for site, g in f.groupby("actuator", sort=False):
        base = g[g["delay_s"] == 0]["decay_rate_per_h"]
        one = g[(g["stages"] == 1) & (g["servo"] == "ideal") & np.isclose(g["delay_s"], 100.0)]["decay_rate_per_h"]
        if len(base) and len(one):
            keep.append((site, 100 * one.iloc[0] / base.iloc[0]))
    m = tables["margins"]
    m = m[(m["n_modes"] == m["n_modes"].max()) & (m["error"] == "kb_error") & (m["sign"] < 0)]
    return ConvergedCaveat(rates=rates, keep=tuple(keep),
                           margins=tuple((100 * r["margin"], r["actuator"]) for _, r in m.iterrows()))
