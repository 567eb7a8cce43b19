"""The converged sensor-delay part of the control section (issue 27): the largest growth rate against the delay
on refined meshes beside the continuum prediction, the same number against the resolution, the servo lag, the
first mode against the delay, the one-lag sensor that keeps the loop passive, and the margins against a wrong
k_b or tension gain. The readings (converged or not, agreement with the continuum, the comparisons) are the
records of :mod:`sepipe.analysis.converged_delay_verdicts` on the tables of :mod:`sepipe.analysis.delay_study`
and :mod:`sepipe.analysis.control_margins`; words in ``templates/control_delay.md``.
"""
from __future__ import annotations

import math

import pandas as pd

from ...analysis import converged_delay_verdicts as cdv
from ...analysis.converged_delay_verdicts import TOLERANCE_PCT  # noqa: F401
from ..markdown import fmt, md_table
from .prose import fill, join

T = "control_delay"
CONTROL = "control"  # the verdict's blocks live in templates/control.md
TABLES = ("converged", "resolution", "first", "margins")


def _converged(c: pd.DataFrame) -> tuple[str, list[str]]:
    rec = cdv.converged(c)
    rows = [[site, fmt(d, "{:g}"), " / ".join(str(n) for n in meshes), " / ".join(fmt(x, "{:.4f}") for x in growths),
             fmt(limit, "{:.4f}"), fmt(order, "{:.2f}"), "yes" if ok else "no", fmt(pred, "{:.4f}"),
             fmt(dev, "{:+.1f}"), fmt(period, "{:.3g}"), fmt(pred_period, "{:.3g}")]
            for site, d, meshes, growths, limit, order, ok, pred, dev, period, pred_period in rec.rows]
    table = md_table(["actuator", "delay (s)", "meshes", "largest growth on each (1/h)", "limit (1/h)", "order",
                      "converged", "continuum (1/h)", "limit vs continuum (%)", "its period (min)",
                      "continuum's period (min)"], rows)
    unconv = rec.unconverged
    unconv_text = (fill(T, "summary.unconverged", delays=", ".join(fmt(d, "{:g}") for d in sorted({u["delay"] for u in unconv})),
                        mesh_max=rec.mesh_max, records=join(T, "summary.unconverged.record", unconv, sep=", "),
                        need=fmt(rec.need, "{:.0f}")) if unconv else "")
    long_text = fill(T, "summary.long", records=join(T, "summary.long.record", rec.long, sep=", ")) if rec.long else ""
    agree_text = (f"{min(rec.agree):.1f} to {max(rec.agree):.1f} %" if rec.agree else "—")
    summary = fill(T, "summary", agree=agree_text, unconverged=unconv_text, long=long_text)
    return table, [summary]


def _resolution(res: pd.DataFrame, c: pd.DataFrame) -> str:
    rec = cdv.resolution(res, c)
    def cells(site) -> list[str]:  # (growth, servo lag) of one actuator
        return ["—", "—"] if site is None else [fmt(site[0], "{:+.4g}"), fmt(site[1], "{:.3g}")]

    rows = [[method, basis, str(n), *cells(anchor), *cells(cw)] for method, basis, n, anchor, cw in rec.rows]
    table = md_table(["method", "basis", "N or n_elements", "anchor: largest growth (1/h)", "anchor: m_res / C (s)",
                      "counterweight: largest growth (1/h)", "counterweight: m_res / C (s)"], rows)
    compare = "" if rec.compare is None else fill(T, "resolution.compare", **rec.compare)
    return fill(T, "resolution", delay=rec.delay, compare=compare) + "\n\n" + table


def _first(first: pd.DataFrame, res: pd.DataFrame) -> list[str]:
    rec = cdv.first_modes(first, res)
    n, lag = rec.n, rec.lags
    lags = ", ".join(f"{lag[s]:.2f} s for the {s}" for s in ("anchor", "counterweight") if s in lag) + \
        f" at N = {n} (`legendre_log`)" if lag else "—"
    servo = fill(T, "servo", lags=lags, n=n, **rec.servo)
    rows = [[site, fmt(d, "{:g}"), fmt(rate, "{:.4f}"), *(fmt(x, "{:+.2f}") for x in changes)]
            for site, d, rate, *changes in rec.rows]
    table = md_table(["actuator", "delay (s)", "first-mode decay, 4 lags, lagging servo (1/h)",
                      "change: 4 lags, lagging servo (%)", "4 lags, ideal servo (%)", "1 lag, ideal servo (%)"], rows)
    return [servo, fill(T, "first", n=n), table]


def _controller(first: pd.DataFrame, c: pd.DataFrame) -> str:
    rec = cdv.controller(first, c)
    check = "" if rec.check is None else fill(T, "controller.check", **rec.check)
    return fill(T, "controller", check=check, tradeoff=join(T, "tradeoff.record", rec.records, sep=", "))


def _margins(m: pd.DataFrame) -> str:
    rec = cdv.margins(m)
    rows = [[site, error, "low" if low else "high", str(n), fmt(x, "{:.2f}") if math.isfinite(x) else "stable"]
            for site, error, low, n, x in rec.rows]
    table = md_table(["actuator", "error in", "sign", "N", "loses stability at (%)"], rows)
    return (fill(T, "margins", ns=", ".join(str(n) for n in rec.ns), records=join(T, "margins.record", rec.records,
                                                                                  sep=", ")) + "\n\n" + table)


def delay_markdown(tables: dict | None, figures: dict | None = None, predictions: str = "") -> str:
    """The section from the tables (name -> DataFrame, :data:`TABLES`) and the figures (name -> relative path:
    ``delay_growth``, ``delay_tradeoff``)."""
    if not tables or any(tables.get(k) is None or tables[k].empty for k in TABLES):
        return fill(T, "heading") + "\n\n" + fill(T, "not_computed")
    c, res, first, m = (tables[k] for k in TABLES)
    figures = figures or {}
    preds = predictions or "; ".join(f"{rate:.4f} 1/h for the {s} (e-folding {efold:.0f} min)"
                                     for s, rate, efold in cdv.predictions(c))
    table, summary = _converged(c)
    parts = [fill(T, "heading"), fill(T, "text", predictions=preds, tol_pct=cdv.TOLERANCE_PCT), table, *summary]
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
    """The verdict's caveat from the converged delay tables, or '' without them."""
    rec = cdv.converged_caveat(converged)
    if rec is None:
        return ""
    rates = [{"name": r["name"], "efold": f"{r['efold']:.0f} min ({r['lo']:.3g} to {r['hi']:.3g} 1/h over "
                                          f"{r['d_lo']:g} to {r['d_hi']:g} s)"} for r in rec.rates]
    keep = [f"the {site}'s first mode decays at {pct:.0f} % of its ideal-sensor rate at 100 s"
            for site, pct in rec.keep]
    margins = " and ".join(f"{pct:.1f} % ({site})" for pct, site in rec.margins)
    return fill(CONTROL, "verdict.delay.converged", rates=join(CONTROL, "verdict.delay.rate", rates, sep="; "),
                keep=", ".join(keep) or "—", margins=margins or "—")
