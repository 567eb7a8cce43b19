"""The converged sensor-delay part of the control section (issue 27): the largest growth rate against the delay
on refined meshes beside the continuum prediction, the same number against the resolution, the servo lag, the
first mode against the delay, the one-lag sensor that keeps the loop passive, and the margins against a wrong
k_b or tension gain. Inputs: the tables of :mod:`sepipe.analysis.delay_study` and
:mod:`sepipe.analysis.control_margins`; words in ``templates/control_delay.md``.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..markdown import fmt, md_table
from .prose import fill, join

T = "control_delay"
CONTROL = "control"  # the verdict's blocks live in templates/control.md
TABLES = ("converged", "resolution", "first", "margins")
TOLERANCE_PCT = 2.0


def _pct(a, b) -> float:
    return 100.0 * (a / b - 1.0)


def _converged(c: pd.DataFrame) -> tuple[str, list[str]]:
    rows, agree, unconv, long = [], [], [], []
    for (site, d), g in c.groupby(["actuator", "delay_s"], sort=False):
        g = g.sort_values("n_elements")
        r = g.iloc[-1]
        vals = g["max_growth_per_h"].to_numpy()
        spread = np.ptp(vals) / abs(vals[-1]) if vals[-1] else math.inf  # oscillating but within 2 % of each other
        ok = bool(r["converged"]) or (len(vals) >= 3 and spread <= TOLERANCE_PCT / 100.0)
        dev = _pct(r["limit_per_h"], r["predicted_per_h"])
        rows.append([site, fmt(d, "{:g}"), " / ".join(str(int(n)) for n in g["n_elements"]),
                     " / ".join(fmt(x, "{:.4f}") for x in g["max_growth_per_h"]), fmt(r["limit_per_h"], "{:.4f}"),
                     fmt(r["order"], "{:.2f}"), "yes" if ok else "no", fmt(r["predicted_per_h"], "{:.4f}"),
                     fmt(dev, "{:+.1f}"), fmt(r["growth_period_min"], "{:.3g}"),
                     fmt(r["predicted_period_min"], "{:.3g}")])
        if ok and dev > -5.0:
            agree.append(abs(dev))
        elif not ok:
            unconv.append({"name": site, "delay": d, "growth": r["max_growth_per_h"]})
        if ok and dev <= -5.0:
            long.append({"name": site, "delay": d, "growth": r["limit_per_h"]})
    table = md_table(["actuator", "delay (s)", "meshes", "largest growth on each (1/h)", "limit (1/h)", "order",
                      "converged", "continuum (1/h)", "limit vs continuum (%)", "its period (min)",
                      "continuum's period (min)"], rows)
    mesh_max = int(c["n_elements"].max())
    unconv_text = (fill(T, "summary.unconverged", delays=", ".join(sorted({fmt(u["delay"], "{:g}") for u in unconv})),
                        mesh_max=mesh_max, records=join(T, "summary.unconverged.record", unconv, sep=", "),
                        need=fmt(20000.0 / min(u["delay"] for u in unconv), "{:.0f}")) if unconv else "")
    long_text = fill(T, "summary.long", records=join(T, "summary.long.record", long, sep=", ")) if long else ""
    agree_text = (f"{min(agree):.1f} to {max(agree):.1f} %" if agree else "—")
    summary = fill(T, "summary", agree=agree_text, unconverged=unconv_text, long=long_text)
    return table, [summary]


def _resolution(res: pd.DataFrame, c: pd.DataFrame) -> str:
    d = 10.0
    rows = []
    for (method, basis, n), g in res.groupby(["method", "basis", "resolution"], sort=False):
        by = {r["actuator"]: r for _, r in g.iterrows()}
        cells = [method, basis, str(int(n))]
        for site in ("anchor", "counterweight"):
            r = by.get(site)
            cells += (["—", "—"] if r is None else [fmt(r["max_growth_per_h"], "{:+.4g}"),
                                                    fmt(r["servo_lag_s"], "{:.3g}")])
        rows.append(cells)
    table = md_table(["method", "basis", "N or n_elements", "anchor: largest growth (1/h)", "anchor: m_res / C (s)",
                      "counterweight: largest growth (1/h)", "counterweight: m_res / C (s)"], rows)
    a = res[res["actuator"] == "anchor"]
    sine, fem = a[a["basis"] == "sine"], a[a["method"] == "fem"]
    lim = c[(c["actuator"] == "anchor") & np.isclose(c["delay_s"], d)]["limit_per_h"]
    compare = ""
    if len(sine) and len(fem) and len(lim):
        s, f = sine.iloc[-1], fem.iloc[-1]
        limit = float(lim.iloc[0])
        above = "above" if min(s["max_growth_per_h"], f["max_growth_per_h"]) > limit else "about"
        compare = fill(T, "resolution.compare", n_sine=int(s["resolution"]), sine=s["max_growth_per_h"],
                       n_fem=int(f["resolution"]), fem=f["max_growth_per_h"],
                       diff_pct=abs(_pct(s["max_growth_per_h"], f["max_growth_per_h"])), above=above, limit=limit)
    return fill(T, "resolution", delay=d, compare=compare) + "\n\n" + table


def _first(first: pd.DataFrame, res: pd.DataFrame) -> list[str]:
    n = int(first["n_modes"].max())
    f = first[first["n_modes"] == n]

    def rate(site, d, k, servo):
        r = f[(f["actuator"] == site) & np.isclose(f["delay_s"], d) & (f["stages"] == k) & (f["servo"] == servo)]
        return float(r["decay_rate_per_h"].iloc[0]) if len(r) else math.nan

    def rel(site, d, k, servo):
        return _pct(rate(site, d, k, servo), rate(site, 0.0, 4, "lagged"))

    leg = res[(res["basis"] == "legendre_log") & (res["resolution"] == n)]
    lag = {r["actuator"]: r["servo_lag_s"] for _, r in leg.iterrows()}
    lags = ", ".join(f"{lag[s]:.2f} s for the {s}" for s in ("anchor", "counterweight") if s in lag) + \
        f" at N = {n} (`legendre_log`)" if lag else "—"
    servo = fill(T, "servo", lags=lags, n=n, a1_lag=rel("anchor", 1, 4, "lagged"), a1_ideal=rel("anchor", 1, 4, "ideal"),
                 a3_lag=rel("anchor", 3, 4, "lagged"), a3_ideal=rel("anchor", 3, 4, "ideal"),
                 cw_lag=lag.get("counterweight", math.nan), c1_lag=rel("counterweight", 1, 4, "lagged"),
                 c1_ideal=rel("counterweight", 1, 4, "ideal"))
    delays = sorted(f["delay_s"].unique())
    rows = []
    for site in ("anchor", "counterweight"):
        for d in delays:
            cells = [site, fmt(d, "{:g}"), fmt(rate(site, d, 4, "lagged"), "{:.4f}")]
            for k, servo_ in ((4, "lagged"), (4, "ideal"), (1, "ideal")):
                x = rel(site, d, k, servo_) if d > 0 or servo_ == "lagged" else 0.0
                cells.append(fmt(x, "{:+.2f}"))
            rows.append(cells)
    table = md_table(["actuator", "delay (s)", "first-mode decay, 4 lags, lagging servo (1/h)",
                      "change: 4 lags, lagging servo (%)", "4 lags, ideal servo (%)", "1 lag, ideal servo (%)"], rows)
    return [servo, fill(T, "first", n=n), table]


def _controller(first: pd.DataFrame, c: pd.DataFrame) -> str:
    n = int(first["n_modes"].max())
    f = first[(first["n_modes"] == n) & (first["servo"] == "ideal")]
    one = f[f["stages"] == 1]
    four = c.groupby(["actuator", "delay_s"]).last().reset_index()
    four = four[four["converged"] > 0]
    check = (fill(T, "controller.check", worst=one["max_growth_per_h"].max(), delay_max=one["delay_s"].max(),
                  four=four["limit_per_h"].min() if len(four) else math.nan,
                  delay_four=four.loc[four["limit_per_h"].idxmin(), "delay_s"] if len(four) else math.nan)
             if len(one) else "")
    base = first[(first["n_modes"] == n) & (first["delay_s"] == 0)].groupby("actuator")["decay_rate_per_h"].first()
    records = []
    for site, g in one.groupby("actuator", sort=False):
        for d in (10.0, 100.0, 1000.0):
            r = g[np.isclose(g["delay_s"], d)]
            if len(r) and site in base:
                records.append({"name": site, "delay": d, "keep_pct": 100 * r["decay_rate_per_h"].iloc[0] / base[site]})
    return fill(T, "controller", check=check, tradeoff=join(T, "tradeoff.record", records, sep=", "))


def _margins(m: pd.DataFrame) -> str:
    ns = ", ".join(str(int(n)) for n in sorted(m["n_modes"].unique()))
    fin = m[m["n_modes"] == m["n_modes"].max()]
    records = []
    for site, g in fin.groupby("actuator", sort=False):
        kb = g[(g["error"] == "kb_error") & (g["sign"] < 0)]["margin"]
        tg = g[(g["error"] == "sensor_gain_error") & (g["sign"] > 0)]["margin"]
        records.append({"name": site, "kb": 100 * float(kb.iloc[0]) if len(kb) else math.nan,
                        "tg": 100 * float(tg.iloc[0]) if len(tg) else math.nan})
    rows = [[r["actuator"], r["error"], "low" if r["sign"] < 0 else "high", str(int(r["n_modes"])),
             fmt(100 * r["margin"], "{:.2f}") if math.isfinite(r["margin"]) else "stable"] for _, r in m.iterrows()]
    table = md_table(["actuator", "error in", "sign", "N", "loses stability at (%)"], rows)
    return fill(T, "margins", ns=ns, records=join(T, "margins.record", records, sep=", ")) + "\n\n" + table


def delay_markdown(tables: dict | None, figures: dict | None = None, predictions: str = "") -> str:
    """The section from the tables (name -> DataFrame, :data:`TABLES`) and the figures (name -> relative path:
    ``delay_growth``, ``delay_tradeoff``)."""
    if not tables or any(tables.get(k) is None or tables[k].empty for k in TABLES):
        return fill(T, "heading") + "\n\n" + fill(T, "not_computed")
    c, res, first, m = (tables[k] for k in TABLES)
    figures = figures or {}
    lim = c.groupby("actuator", sort=False)["predicted_per_h"].first()
    preds = predictions or "; ".join(f"{lim[s]:.4f} 1/h for the {s} (e-folding {60 / lim[s]:.0f} min)"
                                     for s in lim.index)
    table, summary = _converged(c)
    parts = [fill(T, "heading"), fill(T, "text", predictions=preds, tol_pct=TOLERANCE_PCT), table, *summary]
    if "delay_growth" in figures:
        parts.append(fill(T, "figure", alt="largest growth rate against the sensor delay",
                          path=figures["delay_growth"]))
    parts += [_resolution(res, c), *_first(first, res), _controller(first, c)]
    if "delay_tradeoff" in figures:
        parts.append(fill(T, "figure", alt="first-mode decay against the delay, 4 lags and 1",
                          path=figures["delay_tradeoff"]))
    parts.append(_margins(m))
    return "\n\n".join(p for p in parts if p)


# --- for the verdict (:mod:`.control`) ------------------------------------------------------------------
def converged_caveat(converged: dict | None) -> str:
    """The verdict's caveat from the converged delay tables (:mod:`.control_delay`), or '' without them."""
    if not converged or any(converged.get(k) is None or converged[k].empty for k in ("converged", "first", "margins")):
        return ""
    c = converged["converged"]
    c = c[c["converged"] > 0] if "converged" in c else c
    rates = []
    for site, g in c.groupby("actuator", sort=False):
        lo, hi = g["limit_per_h"].min(), g["limit_per_h"].max()
        efold = 60.0 / hi
        rates.append({"name": site, "efold": f"{efold:.0f} min ({lo:.3g} to {hi:.3g} 1/h over "
                                              f"{g['delay_s'].min():g} to {g['delay_s'].max():g} s)"})
    f = converged["first"]
    n = f["n_modes"].max()
    f = f[(f["n_modes"] == n)]
    keep = []
    for site, g in f.groupby("actuator", sort=False):
        base = g[g["delay_s"] == 0]["decay_rate_per_h"]
        one = g[(g["stages"] == 1) & (g["servo"] == "ideal") & np.isclose(g["delay_s"], 100.0)]["decay_rate_per_h"]
        if len(base) and len(one):
            keep.append(f"the {site}'s first mode decays at {100 * one.iloc[0] / base.iloc[0]:.0f} % of its "
                        f"ideal-sensor rate at 100 s")
    m = converged["margins"]
    m = m[(m["n_modes"] == m["n_modes"].max()) & (m["error"] == "kb_error") & (m["sign"] < 0)]
    margins = " and ".join(f"{100 * r['margin']:.1f} % ({r['actuator']})" for _, r in m.iterrows())
    return fill(CONTROL, "verdict.delay.converged", rates=join(CONTROL, "verdict.delay.rate", rates, sep="; "),
                keep=", ".join(keep) or "—", margins=margins or "—")
