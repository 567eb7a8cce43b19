"""The planar study's numbers and verdicts as plain records, for the section "The ribbon in the equatorial plane"
of ``report/STUDIES.md`` (:mod:`sepipe.rendering.report.planar` words them).

Inputs: the run catalog of the planar cases (:mod:`sepipe.analysis.planar_metrics`' columns: masses in kg,
speeds in km/h, times in h, angles in deg, lengths in km) and the tables of rule ``compute_planar_modes``
(:mod:`sepipe.analysis.planar_study`: periods in h). Every function returns a frozen dataclass whose fields are
numbers, labels and tuples of table rows (numbers, None for a missing cell), or None when its inputs are
missing. The field names are the template fields of ``templates/planar.md``; the units are the thesis units of
the column each field comes from (t for masses, converted from kg).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .catalog_rows import case_rows

__all__ = ["TOL_PCT", "AngularMomentumBudget", "LibrationConvergence", "MassLinearity", "MassPeriods",
           "ModePeriods", "PairPhasing", "PendulumConvergence", "TransitTime", "budget", "converged_index",
           "finest_modes", "libration_convergence", "mass_linearity", "mass_periods", "mode_periods",
           "pair_phasing", "pendulum_convergence", "transit_time"]

TOL_PCT = 0.1  # "converged": the change to the next resolution stays below this (percent)
PERIOD_COLUMNS = ("pendulum_period_h", "rigid_pendulum_period_h", "out_of_plane_pendulum_period_h",
                  "longitudinal_period_h", "longitudinal_model_period_h")  # the columns of MassPeriods' tables


def converged_index(values, tol_pct: float = TOL_PCT) -> int | None:
    """Index of the first value from which every change to the next stays below ``tol_pct`` of it.

    Parameters
    ----------
    values : array_like
        A quantity at increasing resolution (any unit).
    tol_pct : float
        Threshold on ``|v[k+1] - v[k]| / |v[k+1]|`` (percent).

    Returns
    -------
    int or None
        The index, None if even the last change is not below the threshold (or there is no change).
    """
    values = np.asarray(values, dtype=float)
    rel = np.abs(np.diff(values)) / np.abs(values[1:]) * 100.0
    for i in range(rel.size):
        if np.all(rel[i:] < tol_pct):
            return i
    return None


@dataclass(frozen=True)
class ModePeriods:
    """Longest periods of the ribbon with the baseline station (h); ``station`` in t."""
    station: float
    pendulum: float
    out_pendulum: float
    rigid: float
    no_coriolis: float
    lon_model: float
    lon_planar: float


def mode_periods(periods: pd.DataFrame, station_t: float) -> ModePeriods | None:
    """The period-table row of station mass ``station_t`` (t), None if there is none."""
    row = periods[(periods["parameter"] == "station_mass_t") & np.isclose(periods["value"], station_t)]
    if row.empty:
        return None
    r = row.iloc[0]
    return ModePeriods(station=station_t, pendulum=r["pendulum_period_h"],
                       out_pendulum=r["out_of_plane_pendulum_period_h"], rigid=r["rigid_pendulum_period_h"],
                       no_coriolis=r["lateral_no_coriolis_period_h"], lon_model=r["longitudinal_model_period_h"],
                       lon_planar=r["longitudinal_period_h"])


@dataclass(frozen=True)
class PendulumConvergence:
    """Convergence of the pendulum period: ``n_conv`` legendre_log functions per segment from which every
    change stays below ``tol`` (%), None if never; ``fem_diff``: relative difference of the finest FEM mesh
    (``fem_elements`` per segment) from the finest legendre_log; ``rows``: (resolution, legendre_log period h,
    FEM period h), None where a method has no such resolution."""
    n_conv: int | None
    tol: float
    fem_elements: int
    fem_diff: float
    rows: tuple


def pendulum_convergence(conv: pd.DataFrame, tol_pct: float = TOL_PCT) -> PendulumConvergence | None:
    """From the mode-convergence table; None without two legendre_log resolutions and one FEM mesh."""
    pend = conv[conv["label"] == "pendulum"]
    leg = pend[pend["method"] == "legendre_log"].sort_values("resolution")
    fem = pend[pend["method"] == "fem"].sort_values("resolution")
    if len(leg) <= 1 or fem.empty:
        return None
    i = converged_index(leg["period_h"].values, tol_pct)
    table = leg.merge(fem, how="outer", on=["resolution"], suffixes=("_leg", "_fem")).sort_values("resolution")
    rows = tuple((int(res), a, b) for res, a, b in zip(table["resolution"], table["period_h_leg"],
                                                       table["period_h_fem"]))
    return PendulumConvergence(n_conv=None if i is None else int(leg["resolution"].iloc[i]), tol=tol_pct,
                               fem_elements=int(fem["resolution"].iloc[-1]),
                               fem_diff=abs(fem["period_h"].iloc[-1] / leg["period_h"].iloc[-1] - 1.0), rows=rows)


def finest_modes(conv: pd.DataFrame) -> tuple:
    """(mode, label, plane, period h) of every mode at the finest legendre_log resolution; empty without one."""
    lab = conv[conv["method"] == "legendre_log"]
    if lab.empty:
        return ()
    finest = lab[lab["resolution"] == lab["resolution"].max()].sort_values("mode")
    return tuple((int(m), lb, p, v) for m, lb, p, v in
                 zip(finest["mode"], finest["label"], finest["plane"], finest["period_h"]))


@dataclass(frozen=True)
class LibrationConvergence:
    """Case ``planar_convergence``: the N from which the peak and the end libration change by less than
    ``tol`` (%) (None if never) and the N the other cases use; ``rows``: (N, peak deg, residual deg, energy
    balance, angular-momentum balance, along-track peak km)."""
    mass: float
    speed: float
    duration: float
    tol: float
    n_peak: int | None
    n_end: int | None
    n_used: int | None
    rows: tuple


def libration_convergence(cat: pd.DataFrame, tol_pct: float = TOL_PCT) -> LibrationConvergence | None:
    df = case_rows(cat, "planar_convergence", "n_modes")
    if df.empty:
        return None
    peak, end = df["libration_peak_deg"].values, df["libration_residual_pendulum_deg"].values
    i, j = converged_index(peak, tol_pct), converged_index(end, tol_pct)
    n = df["n_modes"].astype(int).values
    used = case_rows(cat, "planar_transit_time")
    r = df.iloc[0]
    rows = tuple((int(k), a, b, c, e, d) for k, a, b, c, e, d in
                 zip(n, peak, end, df["energy_drift_relative"], df["angular_momentum_balance_relative"],
                     df["along_track_peak_km"]))
    return LibrationConvergence(mass=r["climber_mass_kg"] / 1e3, speed=r["climber_speed_km_h"],
                                duration=r["duration_h"], tol=tol_pct, n_peak=None if i is None else int(n[i]),
                                n_end=None if j is None else int(n[j]),
                                n_used=None if used.empty else int(used["n_modes"].iloc[0]), rows=rows)


@dataclass(frozen=True)
class TransitTime:
    """Case ``planar_transit_time``: the smallest and largest residual libration (deg) and their transit times
    in pendulum periods; ``rows``: (speed km/h, transit / pendulum period, peak deg, residual at the station
    deg, residual at the counterweight deg)."""
    mass: float
    best: float
    best_ratio: float
    worst: float
    worst_ratio: float
    rows: tuple


def transit_time(cat: pd.DataFrame) -> TransitTime | None:
    df = case_rows(cat, "planar_transit_time", "climber_speed_km_h")
    if df.empty:
        return None
    ratio = ((df["transit_end_h"] - df["climber_depart_h"]) / df["pendulum_period_h"]).values
    res = df["libration_residual_pendulum_deg"].values
    rows = tuple(zip(df["climber_speed_km_h"], ratio, df["libration_peak_deg"], res,
                     df["libration_residual_pendulum_counterweight_deg"]))
    return TransitTime(mass=df["climber_mass_kg"].iloc[0] / 1e3, best=res.min(), best_ratio=ratio[res.argmin()],
                       worst=res.max(), worst_ratio=ratio[res.argmax()], rows=rows)


@dataclass(frozen=True)
class MassLinearity:
    """Case ``planar_transit_mass``: residual libration per tonne (deg/t) at each climber mass (t) and the ratio
    of the heaviest's to the lightest's (1 for a libration proportional to the mass); ``rows``: (mass t, peak
    deg, residual deg, along-track peak km)."""
    speed: float
    per_tonne: tuple
    masses: tuple
    linearity: float
    rows: tuple


def mass_linearity(cat: pd.DataFrame) -> MassLinearity | None:
    df = case_rows(cat, "planar_transit_mass", "climber_mass_kg")
    if df.empty:
        return None
    t = df["climber_mass_kg"].values / 1e3
    per = df["libration_residual_pendulum_deg"].values / t
    rows = tuple(zip(t, df["libration_peak_deg"], df["libration_residual_pendulum_deg"], df["along_track_peak_km"]))
    return MassLinearity(speed=df["climber_speed_km_h"].iloc[0], per_tonne=tuple(float(x) for x in per),
                         masses=tuple(float(x) for x in t), linearity=per[-1] / per[0], rows=rows)


@dataclass(frozen=True)
class PairPhasing:
    """Case ``planar_pair``: the residual libration (deg) with the second departure nearest half a pendulum
    period and nearest zero after the first, and the former in percent of the latter; ``rows``: (spacing h,
    spacing / pendulum period, peak deg, residual deg)."""
    mass: float
    speed: float
    half: float
    zero: float
    half_pct: float
    rows: tuple


def pair_phasing(cat: pd.DataFrame) -> PairPhasing | None:
    df = case_rows(cat, "planar_pair", "climber_spacing_h")
    if df.empty:
        return None
    ratio = (df["climber_spacing_h"] / df["pendulum_period_h"]).values
    res = df["libration_residual_pendulum_deg"].values
    half, zero = int(np.argmin(np.abs(ratio - 0.5))), int(np.argmin(np.abs(ratio)))
    rows = tuple(zip(df["climber_spacing_h"], ratio, df["libration_peak_deg"], res))
    return PairPhasing(mass=df["climber_mass_kg"].iloc[0] / 1e3, speed=df["climber_speed_km_h"].iloc[0],
                       half=res[half], zero=res[zero], half_pct=100.0 * res[half] / res[zero], rows=rows)


@dataclass(frozen=True)
class MassPeriods:
    """Periods against the station and counterweight masses (thesis 5.2): the lightest and heaviest station (t)
    with their pendulum and radial-only first periods (h), the smallest and largest counterweight scale with
    their pendulum periods (None without counterweight rows), the climb of the libration cases (``mass`` t,
    ``speed`` km/h; None without such runs). ``station_rows`` and ``counterweight_rows``: (mass or scale,
    :data:`PERIOD_COLUMNS` in h, residual libration of that climb in deg or None), empty without such rows."""
    mass: float | None
    speed: float | None
    light: float
    heavy: float
    light_period: float
    heavy_period: float
    light_lon: float
    heavy_lon: float
    cw_lo: float | None
    cw_hi: float | None
    cw_lo_period: float | None
    cw_hi_period: float | None
    station_rows: tuple
    counterweight_rows: tuple


def _mass_rows(periods: pd.DataFrame, cat: pd.DataFrame, param: str, case: str) -> tuple:
    tab = periods[periods["parameter"] == param].sort_values("value")
    lib = case_rows(cat, case)
    rows = []
    for _, r in tab.iterrows():
        hit = lib[np.isclose(lib[param].astype(float), r["value"])] if not lib.empty else lib
        rows.append((r["value"], *(r[c] for c in PERIOD_COLUMNS),
                     hit["libration_residual_pendulum_deg"].iloc[0] if not hit.empty else None))
    return tuple(rows)


def mass_periods(cat: pd.DataFrame, periods: pd.DataFrame) -> MassPeriods | None:
    """From the period table and the cases ``planar_station_mass``, ``planar_counterweight``; None without a
    period table."""
    if periods.empty:
        return None
    st = periods[periods["parameter"] == "station_mass_t"].sort_values("value")
    runs = pd.concat([case_rows(cat, "planar_station_mass"), case_rows(cat, "planar_counterweight")])
    ref = runs.iloc[0] if not runs.empty else None
    cw = periods[periods["parameter"] == "counterweight_scale"].sort_values("value")
    light, heavy = st.iloc[0], st.iloc[-1]
    lo, hi = (cw.iloc[0], cw.iloc[-1]) if not cw.empty else (None, None)
    get = lambda r, col: None if r is None else r[col]  # noqa: E731
    return MassPeriods(mass=None if ref is None else ref["climber_mass_kg"] / 1e3,
                       speed=get(ref, "climber_speed_km_h"), light=light["value"], heavy=heavy["value"],
                       light_period=light["pendulum_period_h"], heavy_period=heavy["pendulum_period_h"],
                       light_lon=light["longitudinal_model_period_h"], heavy_lon=heavy["longitudinal_model_period_h"],
                       cw_lo=get(lo, "value"), cw_hi=get(hi, "value"), cw_lo_period=get(lo, "pendulum_period_h"),
                       cw_hi_period=get(hi, "pendulum_period_h"),
                       station_rows=_mass_rows(periods, cat, "station_mass_t", "planar_station_mass"),
                       counterweight_rows=_mass_rows(periods, cat, "counterweight_scale", "planar_counterweight"))


@dataclass(frozen=True)
class AngularMomentumBudget:
    """The planar climbs at the study's resolution ``n`` (the most common N): range of the climbers'
    angular-momentum change in units of m Omega (r_end^2 - r_start^2), and the worst relative balance of
    ribbon and climbers against the anchor's integrated torque."""
    gain_min: float
    gain_max: float
    n: int
    balance: float


def budget(cat: pd.DataFrame) -> AngularMomentumBudget | None:
    """Over the planar climbs at the most common N (the coarsest convergence runs miss the identity of eq. P5
    by their discretization error); None without a planar climb."""
    planar = cat[cat["dynamics"] == "planar"] if "dynamics" in cat else cat.iloc[0:0]
    planar = planar[planar["climber_angular_momentum_gain"].notna()] if not planar.empty else planar
    if planar.empty:
        return None
    planar = planar[planar["n_modes"] == planar["n_modes"].mode().iloc[0]]
    gain = planar["climber_angular_momentum_gain"]
    return AngularMomentumBudget(gain_min=gain.min(), gain_max=gain.max(), n=int(planar["n_modes"].iloc[0]),
                                 balance=planar["angular_momentum_balance_relative"].max())
