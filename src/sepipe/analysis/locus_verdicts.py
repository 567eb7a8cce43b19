"""The closed-loop locus of each actuator read for the control section of ``report/STUDIES.md``: the locus rows
of one actuator, the row of a mode at the grid gain nearest a given one, e-folding times, the first mode at the
optimal gain and the slowest mode there, and the records (:class:`LocusActuator`, :class:`LocusSummary`) that
:mod:`sepipe.rendering.report.control_locus` words. Input: the tables of rule compute_control_locus
(:mod:`sepipe.analysis.control_locus`: gains, periods in h, damping ratios, decay rates in 1/h) and the optimal
gains of :func:`sepipe.analysis.control_runs.best_rows`. Label fields (``shape``, ``large``) name template blocks.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .control_runs import GAIN_TOLERANCE, order

__all__ = ["CRITICAL", "DELAY", "LOCUS", "MOVED", "LocusActuator", "LocusSummary", "at", "first_at",
           "locus_actuator", "locus_of", "locus_summary", "slowest_mode", "tau"]

CRITICAL = 0.99  # first-mode zeta called "critically damped"
MOVED = 0.05  # the first mode's period "moves" between a held and a free actuator: by more than 5 %

LOCUS = {"actuator", "gain", "mode", "period_h", "damping", "decay_rate_per_h"}
DELAY = {"actuator", "delay_s", "n_modes", "damping", "decay_rate_per_h", "max_growth_per_h", "growth_period_min"}


def locus_of(locus, name: str) -> pd.DataFrame:
    """The locus rows of actuator ``name`` (none, with the columns :data:`LOCUS`, without a usable locus)."""
    if locus is None or locus.empty or not LOCUS <= set(locus.columns):
        return pd.DataFrame(columns=sorted(LOCUS))
    return locus[locus["actuator"].astype(str) == name]


def at(rows: pd.DataFrame, mode: int, gain: float):
    """The locus row of ``mode`` at the grid gain nearest ``gain`` (in log gain; gains > 0), or None."""
    b = rows[(rows["mode"] == mode) & (rows["gain"] > 0)]
    return b.iloc[int(np.argmin(np.abs(np.log(b["gain"].values / gain))))] if len(b) and gain > 0 else None


def tau(rate) -> float:
    """The e-folding time 1 / rate (h), NaN for a rate that does not decay."""
    return 1.0 / rate if rate > 0 else math.nan


def first_at(rows: pd.DataFrame, best: dict) -> dict:
    """``period_h``, ``damping``, ``decay_rate_per_h`` of the first mode at the optimal gain: the gain table's,
    else the locus' nearest grid point."""
    row = at(rows, 1, best["best_gain"])
    out = {k: best.get(k, math.nan) for k in ("period_h", "damping", "decay_rate_per_h")}
    for k in out:
        if not math.isfinite(out[k]) and row is not None:
            out[k] = float(row[k])
    return out


def slowest_mode(locus, name: str, best) -> dict | None:
    """The slowest-decaying of the locus' modes 1-3 at the optimal gain, if it is not mode 1: ``name``, ``mode``,
    its and mode 1's decay rates (``rate``, ``first``, 1/h); None if mode 1 is the slowest or without two modes."""
    if best is None or locus is None:
        return None
    rows = [(at(locus_of(locus, name), m, best["best_gain"]), m) for m in (1, 2, 3)]
    rows = [(r, m) for r, m in rows if r is not None]
    if len(rows) < 2:
        return None
    r, m = min(rows, key=lambda x: x[0]["decay_rate_per_h"])
    return None if m == 1 else {"name": name, "mode": m, "rate": r["decay_rate_per_h"],
                                "first": rows[0][0]["decay_rate_per_h"]}


@dataclass(frozen=True)
class LocusActuator:
    """The locus of one actuator read at its optimal gain ``best``: the open-loop periods (h; ``period_0`` the
    first's), the first mode there (``zeta``, ``critical``: zeta >= :data:`CRITICAL`, decay ``rate`` 1/h, its
    e-folding time in h, min and first-mode periods) and at a tenth of it (``lo_*``). ``shape``: "overdamped"
    (over the gains ``over_lo`` .. ``over_hi``, the slower root's rate at the largest), "tuned" (the damping peaks
    inside the gain range below critical while the period moves by more than :data:`MOVED` between the held and
    the nearly free actuator, ``period_hi`` at ``gain_hi``) or "peak"; ``zeta_max`` at ``gain_max``: the first
    mode's largest damping. ``one``: at g = 1 (``one_zeta``, ``one_rate``, ``one_slower``: how many times slower
    than at the optimum), None if g* is within GAIN_TOLERANCE of 1 or the locus lacks it. ``large``:
    "anchor_mode" (at the largest gain the first branch's period is over ten open-loop first periods) or
    "large", with ``hi_*`` there. ``others``: per higher mode a dict (mode, open-loop period, zeta and tau at g*,
    its largest zeta and gain); ``others_less``: each is damped less than the first mode at g*."""
    name: str
    periods: tuple
    period_0: float
    best: float
    zeta: float
    critical: bool
    rate: float
    tau_h: float
    tau_min: float
    tau_periods: float
    lo_gain: float
    lo_zeta: float
    lo_tau: float
    shape: str
    over_lo: float
    over_hi: float
    over_rate: float
    zeta_max: float
    gain_max: float
    period_hi: float
    gain_hi: float
    one: dict | None
    large: str
    hi_gain: float
    hi_period: float
    hi_zeta: float
    hi_rate: float
    hi_tau: float
    others: tuple
    others_less: bool


def locus_actuator(rows: pd.DataFrame, best: dict | None, name: str) -> LocusActuator | None:
    """From the locus rows of ``name`` (:func:`locus_of`) and its optimal-gain row; None without either or
    without a first-mode point."""
    if rows.empty or best is None or at(rows, 1, best["best_gain"]) is None:
        return None
    g, first = best["best_gain"], first_at(rows, best)
    open_loop = rows[rows["gain"] == 0].sort_values("mode")
    period1 = float(open_loop["period_h"].iloc[0]) if len(open_loop) else math.nan
    b1 = rows[(rows["mode"] == 1) & (rows["gain"] > 0)].sort_values("gain")
    lo, hi = at(rows, 1, g / 10.0), b1.iloc[-1]
    over = b1[~np.isfinite(b1["period_h"])]
    top = b1.loc[b1["damping"].idxmax()]
    shape = ("overdamped" if len(over) else
             "tuned" if (b1["gain"].iloc[0] < top["gain"] < b1["gain"].iloc[-1] and top["damping"] < CRITICAL
                         and math.isfinite(period1) and abs(hi["period_h"] / period1 - 1.0) > MOVED) else "peak")
    one = at(rows, 1, 1.0)
    others = []
    for mode in sorted(int(m) for m in rows["mode"].unique() if m != 1):
        row, b = at(rows, mode, g), rows[(rows["mode"] == mode) & (rows["gain"] > 0)]
        peak = b.loc[b["damping"].idxmax()]
        others.append({"mode": mode, "period": open_loop.loc[open_loop["mode"] == mode, "period_h"].max(),
                       "zeta": row["damping"], "tau": tau(row["decay_rate_per_h"]), "zeta_max": peak["damping"],
                       "gain_max": peak["gain"]})
    rate = first["decay_rate_per_h"]
    return LocusActuator(
        name=name, periods=tuple(open_loop["period_h"]), period_0=period1, best=g, zeta=first["damping"],
        critical=bool(first["damping"] >= CRITICAL), rate=rate, tau_h=tau(rate), tau_min=60.0 * tau(rate),
        tau_periods=tau(rate) / period1, lo_gain=lo["gain"], lo_zeta=lo["damping"],
        lo_tau=tau(lo["decay_rate_per_h"]), shape=shape,
        over_lo=over["gain"].min() if len(over) else math.nan, over_hi=over["gain"].max() if len(over) else math.nan,
        over_rate=over["decay_rate_per_h"].iloc[-1] if len(over) else math.nan, zeta_max=top["damping"],
        gain_max=top["gain"], period_hi=hi["period_h"], gain_hi=hi["gain"],
        one=(None if one is None or abs(g - 1.0) <= GAIN_TOLERANCE else
             {"one_zeta": one["damping"], "one_rate": one["decay_rate_per_h"],
              "one_slower": first["decay_rate_per_h"] / one["decay_rate_per_h"]}),
        large="anchor_mode" if math.isfinite(hi["period_h"]) and hi["period_h"] > 10 * period1 else "large",
        hi_gain=hi["gain"], hi_period=hi["period_h"], hi_zeta=hi["damping"], hi_rate=hi["decay_rate_per_h"],
        hi_tau=tau(hi["decay_rate_per_h"]), others=tuple(others),
        others_less=all(o["zeta"] < first["damping"] for o in others))


@dataclass(frozen=True)
class LocusSummary:
    """Every actuator with a locus or an optimal gain (``names``, report order) and the higher ``modes`` of the
    locus. ``rows``: per actuator (name, g*, period at g* h (inf: overdamped), zeta, decay rate 1/h, e-folding h,
    (largest first-mode zeta, its gain) or None, zeta at g* of each higher mode or None), or (name,) without an
    optimal gain. ``compare``: the actuator whose first mode decays fastest at its optimum against the slowest
    (``fast``, ``slow``, ``ratio`` of the rates, their e-folding times h), None with fewer than two decaying."""
    names: tuple
    modes: tuple
    rows: tuple
    compare: dict | None


def locus_summary(locus, bests: dict) -> LocusSummary | None:
    """None without a locus and without optimal gains."""
    names = sorted(set(bests) | (set(locus["actuator"].astype(str)) if locus is not None and not locus.empty
                                 and LOCUS <= set(locus.columns) else set()), key=lambda a: (order(a), a))
    if not names:
        return None
    modes = sorted({int(m) for a in names for m in locus_of(locus, a)["mode"].unique() if m != 1})
    rows = []
    for a in names:
        b, best = locus_of(locus, a), bests.get(a)
        if best is None:
            rows.append((a,))
            continue
        first = first_at(b, best)
        b1 = b[(b["mode"] == 1) & (b["gain"] > 0)]
        top = b1.loc[b1["damping"].idxmax()] if len(b1) else None
        rows.append((a, best["best_gain"], first["period_h"], first["damping"], first["decay_rate_per_h"],
                     tau(first["decay_rate_per_h"]), None if top is None else (top["damping"], top["gain"]),
                     tuple(None if (r := at(b, m, best["best_gain"])) is None else r["damping"] for m in modes)))
    rates = {a: first_at(locus_of(locus, a), bests[a])["decay_rate_per_h"] for a in names if a in bests}
    rates = {a: r for a, r in rates.items() if r > 0}
    compare = None
    if len(rates) >= 2:
        fast, slow = max(rates, key=rates.get), min(rates, key=rates.get)
        compare = {"fast": fast, "slow": slow, "ratio": rates[fast] / rates[slow], "fast_tau": tau(rates[fast]),
                   "slow_tau": tau(rates[slow])}
    return LocusSummary(names=tuple(names), modes=tuple(modes), rows=tuple(rows), compare=compare)
