"""The closed-loop locus of each actuator read for the control section of ``report/STUDIES.md``: the locus rows
of one actuator, the row of a mode at the grid gain nearest a given one, e-folding times, the first mode at the
optimal gain and the slowest mode there. Input: the tables of rule compute_control_locus
(:mod:`sepipe.analysis.control_locus`: gains, periods in h, damping ratios, decay rates in 1/h).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

__all__ = ["DELAY", "LOCUS", "at", "first_at", "locus_of", "slowest_mode", "tau"]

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
