"""Report section "The ribbon in the equatorial plane" of ``report/STUDIES.md`` (issue 12): :func:`planar_markdown`.

Inputs: the run catalog of the planar cases (:mod:`sepipe.analysis.planar_metrics`' columns, thesis units), the
mode-convergence and period tables of :mod:`sepipe.analysis.planar_study`, and figure paths relative to the report.
Every number comes from these inputs, except the checks quoted in the head, which are the tests' measured
agreement (tests/test_planar*.py); the wording is ``templates/planar.md``. A missing case gives a
"not computed" line in its place.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...analysis.catalog_rows import case_rows as _case
from ..markdown import fmt, md_table
from .prose import fill

T = "planar"
TOL_PCT = 0.1  # "converged": the change to the next resolution stays below this (percent)
MISSING = "_Not computed: case {} is not in the catalog._"


def _converged(values: np.ndarray, tol_pct: float = TOL_PCT) -> int | None:
    """Index of the first value from which every change to the next stays below tol_pct of it."""
    rel = np.abs(np.diff(values)) / np.abs(values[1:]) * 100.0
    for i in range(rel.size):
        if np.all(rel[i:] < tol_pct):
            return i
    return None


def modes_text(periods: pd.DataFrame, conv: pd.DataFrame, station_t: float) -> str:
    row = periods[(periods["parameter"] == "station_mass_t") & np.isclose(periods["value"], station_t)]
    if row.empty:
        return "_Not computed: no period table row for the baseline station._"
    r = row.iloc[0]
    text = fill(T, "modes", station=station_t, pendulum=r["pendulum_period_h"],
                out_pendulum=r["out_of_plane_pendulum_period_h"], rigid=r["rigid_pendulum_period_h"],
                no_coriolis=r["lateral_no_coriolis_period_h"], lon_model=r["longitudinal_model_period_h"],
                lon_planar=r["longitudinal_period_h"])
    pend = conv[conv["label"] == "pendulum"]
    leg = pend[pend["method"] == "legendre_log"].sort_values("resolution")
    fem = pend[pend["method"] == "fem"].sort_values("resolution")
    if len(leg) > 1 and not fem.empty:
        i = _converged(leg["period_h"].values)
        text += "\n\n" + fill(T, "modes_convergence", n_conv=None if i is None else int(leg["resolution"].iloc[i]),
                              tol=TOL_PCT, fem_elements=int(fem["resolution"].iloc[-1]),
                              fem_diff=abs(fem["period_h"].iloc[-1] / leg["period_h"].iloc[-1] - 1.0))
        table = leg.merge(fem, how="outer", on=["resolution"], suffixes=("_leg", "_fem")).sort_values("resolution")
        rows = [(int(res), fmt(a, "{:.6f}"), fmt(b, "{:.6f}"))
                for res, a, b in zip(table["resolution"], table["period_h_leg"], table["period_h_fem"])]
        text += "\n\n" + md_table(["N or elements per segment", "pendulum (h), legendre_log", "pendulum (h), FEM"],
                                  rows)
    lab = conv[(conv["method"] == "legendre_log")]
    if not lab.empty:
        finest = lab[lab["resolution"] == lab["resolution"].max()].sort_values("mode")
        text += "\n\n" + md_table(["mode", "character", "plane", "period (h)"],
                                  [(int(m), l, p, fmt(v, "{:.4f}")) for m, l, p, v in
                                   zip(finest["mode"], finest["label"], finest["plane"], finest["period_h"])])
    return text


def libration_convergence_text(cat: pd.DataFrame) -> str:
    df = _case(cat, "planar_convergence", "n_modes")
    if df.empty:
        return MISSING.format("planar_convergence")
    peak = df["libration_peak_deg"].values
    end = df["libration_residual_pendulum_deg"].values
    i, j = _converged(peak), _converged(end)
    n = df["n_modes"].astype(int).values
    used = int(_case(cat, "planar_transit_time")["n_modes"].iloc[0]) if not _case(cat, "planar_transit_time").empty \
        else None
    r = df.iloc[0]
    text = fill(T, "libration_convergence", mass=r["climber_mass_kg"] / 1e3, speed=r["climber_speed_km_h"],
                duration=r["duration_h"], tol=TOL_PCT, n_peak=None if i is None else int(n[i]),
                n_end=None if j is None else int(n[j]), n_used=used)
    rows = [(int(k), fmt(a, "{:.5f}"), fmt(b, "{:.5f}"), fmt(c, "{:.2e}"), fmt(e, "{:.1e}"), fmt(d, "{:.1f}"))
            for k, a, b, c, e, d in zip(n, peak, end, df["energy_drift_relative"],
                                        df["angular_momentum_balance_relative"], df["along_track_peak_km"])]
    return text + "\n\n" + md_table(["N", "peak libration (deg)", "residual pendulum libration (deg)",
                                     "energy balance", "angular-momentum balance", "along-track peak (km)"], rows)


def transit_time_text(cat: pd.DataFrame) -> str:
    df = _case(cat, "planar_transit_time", "climber_speed_km_h")
    if df.empty:
        return MISSING.format("planar_transit_time")
    ratio = (df["transit_end_h"] - df["climber_depart_h"]) / df["pendulum_period_h"]
    res = df["libration_residual_pendulum_deg"].values
    text = fill(T, "transit_time", mass=df["climber_mass_kg"].iloc[0] / 1e3, best=res.min(),
                best_ratio=ratio.values[res.argmin()], worst=res.max(), worst_ratio=ratio.values[res.argmax()])
    rows = [(fmt(v, "{:g}"), fmt(x, "{:.2f}"), fmt(a, "{:.4f}"), fmt(b, "{:.4f}"), fmt(c, "{:.4f}"))
            for v, x, a, b, c in zip(df["climber_speed_km_h"], ratio, df["libration_peak_deg"], res,
                                     df["libration_residual_pendulum_counterweight_deg"])]
    return text + "\n\n" + md_table(["speed (km/h)", "transit / pendulum period", "peak libration (deg)",
                                     "residual, station (deg)", "residual, counterweight (deg)"], rows)


def mass_text(cat: pd.DataFrame) -> str:
    df = _case(cat, "planar_transit_mass", "climber_mass_kg")
    if df.empty:
        return MISSING.format("planar_transit_mass")
    t = df["climber_mass_kg"].values / 1e3
    per = df["libration_residual_pendulum_deg"].values / t
    text = fill(T, "mass", speed=df["climber_speed_km_h"].iloc[0], per_tonne=[float(x) for x in per],
                masses=[float(x) for x in t], linearity=per[-1] / per[0])
    rows = [(fmt(m, "{:g}"), fmt(a, "{:.4f}"), fmt(b, "{:.4f}"), fmt(c, "{:.1f}"))
            for m, a, b, c in zip(t, df["libration_peak_deg"], df["libration_residual_pendulum_deg"],
                                  df["along_track_peak_km"])]
    return text + "\n\n" + md_table(["climber (t)", "peak libration (deg)", "residual, station (deg)",
                                     "along-track peak (km)"], rows)


def pair_text(cat: pd.DataFrame) -> str:
    df = _case(cat, "planar_pair", "climber_spacing_h")
    if df.empty:
        return MISSING.format("planar_pair")
    ratio = df["climber_spacing_h"] / df["pendulum_period_h"]
    res = df["libration_residual_pendulum_deg"].values
    half = int(np.argmin(np.abs(ratio.values - 0.5)))
    zero = int(np.argmin(np.abs(ratio.values)))
    text = fill(T, "pair", mass=df["climber_mass_kg"].iloc[0] / 1e3, speed=df["climber_speed_km_h"].iloc[0],
                half=res[half], zero=res[zero], half_pct=100.0 * res[half] / res[zero])
    rows = [(fmt(s, "{:g}"), fmt(x, "{:.3f}"), fmt(a, "{:.4f}"), fmt(b, "{:.4f}"))
            for s, x, a, b in zip(df["climber_spacing_h"], ratio, df["libration_peak_deg"], res)]
    return text + "\n\n" + md_table(["second departure (h)", "/ pendulum period", "peak libration (deg)",
                                     "residual, station (deg)"], rows)


def masses_text(cat: pd.DataFrame, periods: pd.DataFrame) -> str:
    if periods.empty:
        return "_Not computed: no period table._"
    st = periods[periods["parameter"] == "station_mass_t"].sort_values("value")
    runs = pd.concat([_case(cat, "planar_station_mass"), _case(cat, "planar_counterweight")])
    ref = runs.iloc[0] if not runs.empty else None
    cw = periods[periods["parameter"] == "counterweight_scale"].sort_values("value")
    light, heavy = st.iloc[0], st.iloc[-1]
    lo, hi = (cw.iloc[0], cw.iloc[-1]) if not cw.empty else (None, None)
    get = lambda r, col: None if r is None else r[col]  # noqa: E731
    text = fill(T, "masses", mass=None if ref is None else ref["climber_mass_kg"] / 1e3,
                speed=None if ref is None else ref["climber_speed_km_h"], light=light["value"], heavy=heavy["value"],
                light_period=light["pendulum_period_h"], heavy_period=heavy["pendulum_period_h"],
                light_lon=light["longitudinal_model_period_h"], heavy_lon=heavy["longitudinal_model_period_h"],
                cw_lo=get(lo, "value"), cw_hi=get(hi, "value"), cw_lo_period=get(lo, "pendulum_period_h"),
                cw_hi_period=get(hi, "pendulum_period_h"))
    cols = ["pendulum_period_h", "rigid_pendulum_period_h", "out_of_plane_pendulum_period_h",
            "longitudinal_period_h", "longitudinal_model_period_h"]
    heads = ["pendulum (h)", "rigid estimate (h)", "out-of-plane pendulum (h)", "first longitudinal, planar (h)",
             "first longitudinal, radial-only (h)"]
    out = [text]
    for param, head, case, key in (("station_mass_t", "station (t)", "planar_station_mass", "station_mass_t"),
                                   ("counterweight_scale", "counterweight scale", "planar_counterweight",
                                    "counterweight_scale")):
        tab = periods[periods["parameter"] == param].sort_values("value")
        if tab.empty:
            out.append(f"_Not computed: no {head} rows in the period table._")
            continue
        lib = _case(cat, case)
        rows = []
        for _, r in tab.iterrows():
            hit = lib[np.isclose(lib[key].astype(float), r["value"])] if not lib.empty else lib
            rows.append([fmt(r["value"], "{:g}")] + [fmt(r[c], "{:.3f}") for c in cols]
                        + [fmt(hit["libration_residual_pendulum_deg"].iloc[0], "{:.4f}") if not hit.empty else "—"])
        out.append(md_table([head, *heads, "residual libration of the climb (deg)"], rows))
    return "\n\n".join(out)


def budget_text(cat: pd.DataFrame) -> str:
    """The angular-momentum budget over the planar climbs at the study's resolution (the most common N: the
    coarsest convergence runs miss the identity of eq. P5 by their discretization error, see that table)."""
    planar = cat[cat["dynamics"] == "planar"] if "dynamics" in cat else cat.iloc[0:0]
    planar = planar[planar["climber_angular_momentum_gain"].notna()] if not planar.empty else planar
    if planar.empty:
        return "_Not computed: no planar climb in the catalog._"
    planar = planar[planar["n_modes"] == planar["n_modes"].mode().iloc[0]]
    gain = planar["climber_angular_momentum_gain"]
    return fill(T, "budget", gain_min=gain.min(), gain_max=gain.max(), n=int(planar["n_modes"].iloc[0]),
                balance=planar["angular_momentum_balance_relative"].max())


def planar_markdown(cat: pd.DataFrame, conv: pd.DataFrame, periods: pd.DataFrame, figures: dict,
                    preset: str = "consistent", station_t: float = 200.0) -> str:
    """The planar section: head, modes, convergence, climbs, masses, budget, with the figures."""
    fig = lambda name, alt: f"![{alt}]({figures[name]})" if name in figures else ""  # noqa: E731
    parts = [fill(T, "head", preset=preset, station=station_t), modes_text(periods, conv, station_t),
             libration_convergence_text(cat), fig("libration", "libration during and after climbs"),
             transit_time_text(cat), mass_text(cat), pair_text(cat), fig("residual", "residual libration"),
             masses_text(cat, periods), fig("periods", "planar periods against masses"), budget_text(cat)]
    return "\n\n".join(p for p in parts if p)
