"""The transit study's numbers and verdicts as plain records, for the section "Moving climbers (thesis 5.2)" of
``report/STUDIES.md`` (:mod:`sepipe.rendering.report.transit` words them).

Input: the run catalog of the five transit cases (:mod:`sepipe.analysis.transit_metrics`' columns, thesis units:
masses in kg, speeds in km/h, times in h, amplitudes and positions in km, forces in kN, powers in kW, work in GJ).
Every function returns a frozen dataclass whose fields are numbers, labels, flags and tuples of table rows, or
None when its case is missing. The field names are the template fields of ``templates/transit.md``; a label
field (``law``) names the template block that words it. The drive, the energy balance and the Coriolis estimate
over all transit runs are :mod:`.transit_drive`'s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .catalog_rows import case_rows

__all__ = ["G0", "HALF_PERIOD_TOLERANCE", "LINEAR_TOLERANCE", "REFERENCE_MASS_KG", "REFERENCE_SPEED_KM_H",
           "SLOW_PERIODS", "Departure", "MassStudy", "Pair", "SpeedStudy", "Upper", "departure", "exponent", "law",
           "mass", "pair", "reference", "speed", "upper"]

G0 = 9.80665  # m/s^2, standard gravity: the climber's weight at the ground, for the slack estimate
LINEAR_TOLERANCE = 0.15  # |power-law exponent - 1| called "about linear"
HALF_PERIOD_TOLERANCE = 0.1  # best pair spacing within this many periods of 1/2: "cancels"
SLOW_PERIODS = 3.0  # every trip at least this many first-mode periods long: "slow against the oscillation"
REFERENCE_SPEED_KM_H = 200.0  # the reference trip of case transit_speed (ground -> station)
REFERENCE_MASS_KG = 1000.0


def reference(cat: pd.DataFrame):
    """The single-climber trip ground -> station at 200 km/h, 1000 kg (case transit_speed), or None."""
    speed = case_rows(cat, "transit_speed")
    if speed.empty:
        return None
    ref = speed[np.isclose(speed["climber_speed_km_h"], REFERENCE_SPEED_KM_H)
                & np.isclose(speed["climber_mass_kg"], REFERENCE_MASS_KG)]
    return ref.iloc[0] if not ref.empty else None


def exponent(x, y) -> float:
    """Slope of log y against log x (least squares); NaN with fewer than two positive points."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0]) if ok.sum() >= 2 else math.nan


def law(exp: float) -> str:
    """"linear" within :data:`LINEAR_TOLERANCE` of exponent 1, else "sub" or "super" (NaN: "super")."""
    if abs(exp - 1.0) <= LINEAR_TOLERANCE:
        return "linear"
    return "sub" if exp < 1.0 else "super"


@dataclass(frozen=True)
class SpeedStudy:
    """Case ``transit_speed``: the residual against the cruise speed, its power-law ``exponent`` and ``law``;
    the trip in h and in first-mode periods; ``slow``: every trip at least :data:`SLOW_PERIODS` periods long;
    ``rows``: (speed, trip h, trip / T_1, peak km, residual km, residual per 100 km/h, largest station
    displacement km, drive peak power kW)."""
    mass_kg: float
    speed_lo: float
    speed_hi: float
    speed_ratio: float
    residual_ratio: float
    n: int
    exponent: float
    law: str
    trip_fast: float
    trip_slow: float
    periods_fast: float
    periods_slow: float
    slow: bool
    peak_over_residual_pct: float
    rows: tuple


def speed(cat: pd.DataFrame) -> SpeedStudy | None:
    g = case_rows(cat, "transit_speed", "climber_speed_km_h")
    if g.empty:
        return None
    v, res = g["climber_speed_km_h"].values, g["residual_amplitude_km"].values
    trip = (g["transit_end_h"] - g["climber_depart_h"]).values
    periods = trip / g["first_mode_period_h"].values
    exp = exponent(v, res)
    rows = tuple((r.climber_speed_km_h, r.transit_end_h - r.climber_depart_h, p, r.peak_dynamic_km,
                  r.residual_amplitude_km, 100.0 * r.residual_amplitude_km / r.climber_speed_km_h,
                  r.peak_displacement_km, r.drive_peak_power_kW) for r, p in zip(g.itertuples(), periods))
    return SpeedStudy(mass_kg=g["climber_mass_kg"].iloc[0], speed_lo=v[0], speed_hi=v[-1], speed_ratio=v[-1] / v[0],
                      residual_ratio=res[-1] / res[0], n=len(g), exponent=exp, law=law(exp), trip_fast=trip[-1],
                      trip_slow=trip[0], periods_fast=periods[-1], periods_slow=periods[0],
                      slow=bool(periods.min() >= SLOW_PERIODS),
                      peak_over_residual_pct=100.0 * float(np.max(g["peak_dynamic_km"].values / res - 1.0)),
                      rows=rows)


@dataclass(frozen=True)
class MassStudy:
    """Case ``transit_mass``: a run is valid unless the ribbon goes slack somewhere (compression, which a
    ribbon cannot carry); ``mass_bad``/``n_bad``: the lightest invalid climber and how many (None/0 if all are
    valid); the power-law exponent over all runs and over the valid ones (``law`` from the latter); residual per
    tonne over the valid runs (None without one) and at the heaviest; the first mass that makes the ribbon
    slack, and that passes the stress margin (None: never); ``slack_tension_kN``/``slack_mass_t``: the ground's
    design tension and the mass it carries when that mass lies between the heaviest climber without slack and
    the first with it (None otherwise); ``rows``: (mass kg, peak km, residual km, residual per tonne km, max
    stress / design, slack, stress exceeded, valid)."""
    speed_kmh: float
    mass_lo: float
    mass_hi: float
    n: int
    exponent: float
    exponent_ok: float
    n_ok: int
    law: str
    mass_bad: float | None
    n_bad: int
    per_tonne_lo: float | None
    per_tonne_hi: float | None
    per_tonne_max: float
    slack_at: float | None
    stress_at: float | None
    slack_tension_kN: float | None
    slack_mass_t: float | None
    stress_ratio_lo: float
    stress_ratio_hi: float
    rows: tuple


def _slack_bracket(g: pd.DataFrame, t0: float) -> tuple:
    """(ground tension kN, the mass it carries t) if that mass separates the clear from the slack runs."""
    slack, clear = g[g["ribbon_slack"] > 0], g[g["ribbon_slack"] <= 0]
    if not np.isfinite(t0) or slack.empty or clear.empty:
        return None, None
    m0 = t0 / G0
    if not clear["climber_mass_kg"].max() < m0 < slack["climber_mass_kg"].min():
        return None, None
    return t0 / 1e3, m0 / 1e3


def mass(cat: pd.DataFrame, ground_tension_n: float = math.nan) -> MassStudy | None:
    """``ground_tension_n``: the design tension at the ground (N) of the runs' preset, for the slack bracket."""
    g = case_rows(cat, "transit_mass", "climber_mass_kg")
    if g.empty:
        return None
    m, res = g["climber_mass_kg"].values, g["residual_amplitude_km"].values
    invalid = g["ribbon_slack"] > 0  # compression somewhere: invalid until a tension-only cable model exists
    ok, bad = g[~invalid], g[invalid]
    per_tonne_ok = ok["residual_amplitude_km"] / (ok["climber_mass_kg"] / 1e3)
    first = {col: (hit["climber_mass_kg"].iloc[0] if not (hit := g[g[col] > 0]).empty else None)
             for col in ("ribbon_slack", "stress_exceeded")}
    exp_ok = exponent(ok["climber_mass_kg"], ok["residual_amplitude_km"])
    tension, carried = _slack_bracket(g, ground_tension_n)
    rows = tuple((r.climber_mass_kg, r.peak_dynamic_km, r.residual_amplitude_km,
                  r.residual_amplitude_km / (r.climber_mass_kg / 1e3), r.max_stress_ratio, bool(r.ribbon_slack > 0),
                  bool(r.stress_exceeded > 0), not r.ribbon_slack > 0) for r in g.itertuples())
    return MassStudy(speed_kmh=g["climber_speed_km_h"].iloc[0], mass_lo=m[0], mass_hi=m[-1], n=len(g),
                     exponent=exponent(m, res), exponent_ok=exp_ok, n_ok=len(ok), law=law(exp_ok),
                     mass_bad=bad["climber_mass_kg"].min() if len(bad) else None, n_bad=len(bad),
                     per_tonne_lo=per_tonne_ok.min() if len(ok) else None,
                     per_tonne_hi=per_tonne_ok.max() if len(ok) else None, per_tonne_max=res[-1] / (m[-1] / 1e3),
                     slack_at=first["ribbon_slack"], stress_at=first["stress_exceeded"], slack_tension_kN=tension,
                     slack_mass_t=carried, stress_ratio_lo=g["max_stress_ratio"].iloc[0],
                     stress_ratio_hi=g["max_stress_ratio"].iloc[-1], rows=rows)


def _member(row) -> str:
    """'ascend' / 'descend' from the run file's name, else the direction."""
    name = str(getattr(row, "path", "")).rsplit("/", 1)[-1].removesuffix(".nc")
    return name or ("up" if row.climber_end_km > row.climber_start_km else "down")


@dataclass(frozen=True)
class Upper:
    """Case ``transit_upper``: residual span and the largest drive force; ``braking``: the drive's work is
    negative going up and positive coming down (``work_up``, ``work_down``; else None), ``works``: each run's
    work (GJ); against the reference trip ground -> station (``grounded``; the other fields None without it):
    residual ratios, its residual, the trips' length ratio, its drive force; ``rows``: (member, from km, to km,
    trip h, peak km, residual km, drive peak force kN, drive work GJ)."""
    mass_kg: float
    speed_kmh: float
    residual_lo: float
    residual_hi: float
    force_hi: float
    braking: bool
    work_up: float | None
    work_down: float | None
    works: tuple
    grounded: bool
    ratio_lo: float | None
    ratio_hi: float | None
    residual_ground: float | None
    length_ratio: float | None
    force_ground: float | None
    rows: tuple


def upper(cat: pd.DataFrame) -> Upper | None:
    g = case_rows(cat, "transit_upper")
    if g.empty:
        return None
    up = g[g["climber_end_km"] > g["climber_start_km"]]
    down = g[g["climber_end_km"] < g["climber_start_km"]]
    braking = bool(len(up) and len(down) and up["drive_work_GJ"].iloc[0] < 0 < down["drive_work_GJ"].iloc[0])
    ref, res = reference(cat), g["residual_amplitude_km"]
    ground = {}
    if ref is not None:
        length = (g["climber_end_km"] - g["climber_start_km"]).abs().mean()
        ground = dict(ratio_lo=res.min() / ref["residual_amplitude_km"],
                      ratio_hi=res.max() / ref["residual_amplitude_km"],
                      residual_ground=ref["residual_amplitude_km"],
                      length_ratio=length / abs(ref["climber_end_km"] - ref["climber_start_km"]),
                      force_ground=ref["drive_peak_force_kN"])
    rows = tuple((_member(r), r.climber_start_km, r.climber_end_km, r.transit_end_h - r.climber_depart_h,
                  r.peak_dynamic_km, r.residual_amplitude_km, r.drive_peak_force_kN, r.drive_work_GJ)
                 for r in g.itertuples())
    return Upper(mass_kg=g["climber_mass_kg"].iloc[0], speed_kmh=g["climber_speed_km_h"].iloc[0],
                 residual_lo=res.min(), residual_hi=res.max(), force_hi=g["drive_peak_force_kN"].max(),
                 braking=braking, work_up=up["drive_work_GJ"].iloc[0] if braking else None,
                 work_down=down["drive_work_GJ"].iloc[0] if braking else None, works=tuple(g["drive_work_GJ"]),
                 grounded=ref is not None, **{k: ground.get(k) for k in ("ratio_lo", "ratio_hi", "residual_ground",
                                                                         "length_ratio", "force_ground")},
                 rows=rows)


@dataclass(frozen=True)
class Departure:
    """Case ``transit_departure``: the smallest and largest residual (km) and their departure phases (in T_1),
    their spread, half sum and half difference; against the same climber from the equilibrium (``single_km``;
    None without it, and then ``spread_ratio`` and ``step`` too): the spread in units of it and the phase step
    (None with one run); ``rows``: (departure h, departure / T_1, peak km, residual km)."""
    mass_kg: float
    speed_kmh: float
    residual_lo: float
    phase_lo: float
    residual_hi: float
    phase_hi: float
    spread: float
    half_sum: float
    half_spread: float
    single_km: float | None
    spread_ratio: float | None
    step: float | None
    rows: tuple


def departure(cat: pd.DataFrame) -> Departure | None:
    g = case_rows(cat, "transit_departure", "climber_depart_h")
    if g.empty:
        return None
    phase = (g["climber_depart_h"] / g["first_mode_period_h"]).values
    res = g["residual_amplitude_km"].values
    lo, hi = int(np.argmin(res)), int(np.argmax(res))
    ref = reference(cat)
    single = None if ref is None else ref["residual_amplitude_km"]
    rows = tuple((r.climber_depart_h, p, r.peak_dynamic_km, r.residual_amplitude_km)
                 for r, p in zip(g.itertuples(), phase))
    return Departure(mass_kg=g["climber_mass_kg"].iloc[0], speed_kmh=g["climber_speed_km_h"].iloc[0],
                     residual_lo=res[lo], phase_lo=phase[lo], residual_hi=res[hi], phase_hi=phase[hi],
                     spread=res[hi] - res[lo], half_sum=0.5 * (res[hi] + res[lo]),
                     half_spread=0.5 * (res[hi] - res[lo]), single_km=single,
                     spread_ratio=None if ref is None else (res[hi] - res[lo]) / single,
                     step=float(np.median(np.diff(phase))) if ref is not None and len(phase) > 1 else None,
                     rows=rows)


@dataclass(frozen=True)
class Pair:
    """Case ``transit_pair``: the smallest and largest residual (km) and their spacings (in T_1, the smallest's
    also in h); ``single_km``: one climber alone (NaN without the reference trip; ``has_single``), the extremes in
    units of it; ``half_period``: the best spacing within :data:`HALF_PERIOD_TOLERANCE` of half a period;
    ``rows``: (spacing h, spacing / T_1, peak km, residual km, residual / one climber's)."""
    mass_kg: float
    speed_kmh: float
    residual_lo: float
    spacing_lo_periods: float
    spacing_lo_h: float
    residual_hi: float
    spacing_hi_periods: float
    has_single: bool
    single_km: float
    ratio_lo: float
    ratio_hi: float
    half_period: bool
    rows: tuple


def pair(cat: pd.DataFrame) -> Pair | None:
    g = case_rows(cat, "transit_pair", "climber_spacing_h")
    if g.empty:
        return None
    periods = (g["climber_spacing_h"] / g["first_mode_period_h"]).values
    res = g["residual_amplitude_km"].values
    lo, hi = int(np.argmin(res)), int(np.argmax(res))
    ref = reference(cat)
    single_km = ref["residual_amplitude_km"] if ref is not None else math.nan
    rows = tuple((r.climber_spacing_h, p, r.peak_dynamic_km, r.residual_amplitude_km,
                  r.residual_amplitude_km / single_km) for r, p in zip(g.itertuples(), periods))
    return Pair(mass_kg=g["climber_mass_kg"].iloc[0], speed_kmh=g["climber_speed_km_h"].iloc[0],
                residual_lo=res[lo], spacing_lo_periods=periods[lo], spacing_lo_h=g["climber_spacing_h"].iloc[lo],
                residual_hi=res[hi], spacing_hi_periods=periods[hi], has_single=ref is not None,
                single_km=single_km, ratio_lo=res[lo] / single_km, ratio_hi=res[hi] / single_km,
                half_period=bool(abs(periods[lo] - 0.5) <= HALF_PERIOD_TOLERANCE), rows=rows)
