"""The actuators' limits and the energy balance of the control study as plain records, for the control section of
``report/STUDIES.md`` (:mod:`sepipe.rendering.report.control` words them). Input: the run records of
:func:`sepipe.analysis.control_runs.run_records` (thesis units: km, h, m/s, kW; fractions of the run's time).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .control_runs import CASES, SAME, controlled

__all__ = ["EnergyBalance", "LimitVariant", "Limits", "energy", "limits"]


@dataclass(frozen=True)
class LimitVariant:
    """A run at the optimal gain with an ideal sensor whose limits differ from the assumed ones, against the
    nominal run of its actuator and case (``ref``; fields ``*_0``, ``ref_*``). ``change``: "stroke", "rate" or
    "both" (which limit differs); ``speed``: "never" (it does not settle), "faster", "slower" (by ``factor``) or
    "same" (settling times within :data:`sepipe.analysis.control_runs.SAME`). Times in h (NaN: never settles,
    with the run's ``duration``), amplitudes and strokes in km, rates in m/s, powers in kW, clipped shares in %."""
    actuator: str
    run: str
    ref: str
    change: str
    speed: str
    factor: float
    stroke_limit: float
    rate_limit: float
    ref_stroke_limit: float
    ref_rate_limit: float
    t: float
    duration: float
    t0: float
    ref_duration: float
    a24: float
    a24_0: float
    a72: float
    a72_0: float
    stroke: float
    stroke_0: float
    rate: float
    rate_0: float
    power: float
    power_0: float
    rate_pct: float
    stroke_pct: float


def _variant(r, ref) -> LimitVariant:
    stroke_changed = not np.isclose(r["stroke_limit"], ref["stroke_limit"])
    rate_changed = not np.isclose(r["rate_limit"], ref["rate_limit"])
    t, t0 = r["time_below_1km_h"], ref["time_below_1km_h"]
    if not math.isfinite(t):
        speed, factor = "never", math.nan
    elif not math.isfinite(t0) or t < t0 * (1 - SAME):
        speed, factor = "faster", t0 / t if math.isfinite(t0) else math.nan
    elif t > t0 * (1 + SAME):
        speed, factor = "slower", t / t0
    else:
        speed, factor = "same", math.nan
    return LimitVariant(
        actuator=r["actuator"], run=r["name"], ref=ref["name"],
        change="both" if stroke_changed and rate_changed else "stroke" if stroke_changed else "rate", speed=speed,
        factor=factor, stroke_limit=r["stroke_limit"], rate_limit=r["rate_limit"],
        ref_stroke_limit=ref["stroke_limit"], ref_rate_limit=ref["rate_limit"], t=t, duration=r["duration_h"], t0=t0,
        ref_duration=ref["duration_h"], a24=r["amplitude_24h_km"], a24_0=ref["amplitude_24h_km"],
        a72=r["amplitude_72h_km"], a72_0=ref["amplitude_72h_km"], stroke=r["peak_stroke_km"],
        stroke_0=ref["peak_stroke_km"], rate=r["peak_rate_m_s"], rate_0=ref["peak_rate_m_s"],
        power=r["peak_power_kW"], power_0=ref["peak_power_kW"], rate_pct=100 * r["rate_limited_fraction"],
        stroke_pct=100 * r["stroke_limited_fraction"])


@dataclass(frozen=True)
class Limits:
    """The limits over the ``n`` controlled runs: the ``variants`` (:class:`LimitVariant`); the ``n_hit`` runs
    whose command is clipped (rate limit or end stop), the most clipped (``worst``, its rate and stroke shares
    in %; "" and NaN if none); the ``n_nominal_hit`` of the ``n_nominal`` nominal runs clipped (their names, the
    largest clipped share in %); ``beyond``: (run, stroke exceeded, peak stroke km, rate exceeded, peak rate m/s)
    of the runs whose motion goes beyond a limit."""
    n: int
    variants: tuple
    n_hit: int
    worst: str
    worst_pct: float
    worst_stroke_pct: float
    n_nominal: int
    n_nominal_hit: int
    nominal_hit: tuple
    nominal_pct: float
    beyond: tuple


def limits(recs: pd.DataFrame) -> Limits | None:
    """None without a controlled run."""
    if recs.empty:
        return None
    variants = []
    for _, r in recs[recs["optimal"] & (recs["delay"] == 0) & ~recs["default_limits"]].iterrows():
        ref = recs[recs["nominal"] & (recs["actuator"] == r["actuator"]) & (recs["case"] == r["case"])]
        if not ref.empty:
            variants.append(_variant(r, ref.iloc[0]))
    clip = recs["rate_limited_fraction"].fillna(0) + recs["stroke_limited_fraction"].fillna(0)
    hit = recs[clip > 0]
    worst = recs.loc[clip.idxmax()] if len(hit) else None
    nom = recs[recs["nominal"]]
    nom_hit = nom[clip[nom.index] > 0]
    over = recs[(recs["stroke_exceeded"] > 0) | (recs["rate_exceeded"] > 0)]
    return Limits(n=len(recs), variants=tuple(variants), n_hit=len(hit), worst="" if worst is None else worst["name"],
                  worst_pct=math.nan if worst is None else 100 * worst["rate_limited_fraction"],
                  worst_stroke_pct=math.nan if worst is None else 100 * worst["stroke_limited_fraction"],
                  n_nominal=len(nom), n_nominal_hit=len(nom_hit), nominal_hit=tuple(nom_hit["name"]),
                  nominal_pct=100 * clip[nom_hit.index].max() if len(nom_hit) else math.nan,
                  beyond=tuple((r["name"], bool(r["stroke_exceeded"] > 0), r["peak_stroke_km"],
                                bool(r["rate_exceeded"] > 0), r["peak_rate_m_s"]) for _, r in over.iterrows()))


@dataclass(frozen=True)
class EnergyBalance:
    """The energy balance max |E - E0 - W| / max |W| (W: the actuator's work): the worst of the ``n`` controlled
    runs (``drift``, ``worst``) and the worst of the ``n_free`` free runs of the same cases (None without one)."""
    n: int
    drift: float
    worst: str
    n_free: int
    free_drift: float | None


def energy(runs: pd.DataFrame, recs: pd.DataFrame) -> EnergyBalance | None:
    """From the catalog rows of the control cases and their run records; None without a finite balance."""
    if recs.empty or not np.isfinite(recs["energy_drift_relative"]).any():
        return None
    worst = recs.loc[recs["energy_drift_relative"].idxmax()]
    runs = runs[runs["case"].isin(CASES)] if "case" in runs else runs.iloc[:0]
    free = runs[~controlled(runs)]
    drift = pd.to_numeric(free.get("energy_drift_relative", pd.Series(dtype=float)), errors="coerce")
    return EnergyBalance(n=len(recs), drift=worst["energy_drift_relative"], worst=worst["name"], n_free=len(free),
                         free_drift=drift.max() if len(free) else None)
