"""The reproduction report's numbers and verdicts as plain data: thesis tables in long form, the convergence
verdict and the verdicts on the thesis' conclusions (section 5.1).

Frames in, records and frames out; no text beyond row labels and verdict words. ``cat`` is a run catalog (the
per-case metrics tables of rule ``extract_metrics``, :mod:`sepipe.analysis.catalog`'s columns), ``sens`` and
``design`` come from :mod:`sepipe.analysis.sensitivity`. Tables 4.1-4.4 are :mod:`sepipe.analysis.tables`' and
the convergence verdict is :mod:`sepipe.analysis.convergence`'s. :mod:`sepipe.rendering.report` writes them.

Deviation convention: ``100 (ours / published - 1)`` % (:func:`deviation`). Amplitude = half peak-to-peak
(km); period = best-fit sinusoid of the window (``station_period_h``) and first linear mode
(``first_mode_period_h``).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import convergence as cv
from . import published as pub
from . import tables
from .tables import NOISE_KM, at_rest

__all__ = ["CONVERGED_PCT", "LONG_FORM", "PRESETS", "TANGENT_KM", "attribution_value", "conclusions",
           "convergence_table", "convergence_verdict", "crossing_km", "design_value", "deviation", "pick",
           "sensitivity_row", "thesis_tables"]

PRESETS = ("thesis", "consistent")
CONVERGED_PCT = cv.TOL_PCT  # "converged" = changes below 0.1 %
TANGENT_KM = 1.0  # a trajectory that passes its start by less than 1 km counts as tangent to it (thesis 4.4)
REPRODUCED, PARTLY, NOT_REPRODUCED = "reproduced", "partly", "not reproduced"


def pick(cat: pd.DataFrame, preset: str, case: str, **where) -> pd.Series | None:
    """The one catalog row of ``preset``/``case`` whose columns equal ``where`` (floats to 1e-6), or None if no
    row matches. Raises KeyError for a column the catalog does not have."""
    missing = [col for col in where if col not in cat]
    if missing:
        raise KeyError(f"pick: the catalog has no column {missing}")
    m = (cat["preset"] == preset) & (cat["case"] == case)
    for col, val in where.items():
        m &= np.isclose(cat[col].astype(float), float(val), rtol=1e-6, atol=1e-9)
    rows = cat[m]
    return None if rows.empty else rows.iloc[0]


def sensitivity_row(sens: pd.DataFrame, label: str) -> pd.Series | None:
    """The row of sensitivity item ``label`` (:func:`sepipe.analysis.sensitivity.sensitivity_table`), or None."""
    s = sens.set_index("label")
    return s.loc[label] if label in s.index else None


def attribution_value(attr: pd.DataFrame, direction: str, change: str, col: str) -> float:
    """Column ``col`` of the attribution row ``direction``/``change``
    (:func:`sepipe.analysis.sensitivity.attribution_table`), NaN if there is none."""
    r = attr[(attr["direction"] == direction) & (attr["change"] == change)]
    return float(r[col].iloc[0]) if len(r) else math.nan


def design_value(design: pd.DataFrame, preset: str, quantity: str) -> float:
    """Our value of a design check (:func:`sepipe.analysis.sensitivity.design_table`), NaN if absent."""
    r = design[(design["preset"] == preset) & (design["quantity"] == quantity)]
    return float(r["ours"].iloc[0]) if len(r) else math.nan


def deviation(ours, published) -> float:
    """:func:`sepipe.analysis.tables.deviation_pct` of one value (%), also NaN where ``ours`` is not finite."""
    return float(tables.deviation_pct(ours, published)) if np.isfinite(ours) else math.nan


# ------------------------------------------------------------------------------------------- thesis tables
# sepipe.analysis.tables' Tables 4.1-4.4 in long form: table -> (quantity, published column, our column)
PERIOD_DOMINANT = ("T_s dominant (h)", "T_s_thesis_h", "T_s_h")
PERIOD_LINEAR = ("T_1 linear (h)", "T_s_thesis_h", "first_mode_period_h")
STATION_AMPLITUDE = ("A_s (km)", "A_s_thesis_km", "A_s_km")
COUNTERWEIGHT_AMPLITUDE = ("A_c (km)", "A_c_thesis_km", "A_c_km")
LONG_FORM = {"4.1": [PERIOD_DOMINANT, PERIOD_LINEAR], "4.2": [STATION_AMPLITUDE], "4.3": [STATION_AMPLITUDE],
             "4.4": [PERIOD_DOMINANT, PERIOD_LINEAR, STATION_AMPLITUDE, COUNTERWEIGHT_AMPLITUDE]}


def _row_label(table: str, r) -> str:
    if table == "4.3":
        return f"m_e = {r['m_e_kg']:g} kg"
    if table == "4.4" and r["m_c_thesis_t"] != pub.NOMINAL_COUNTERWEIGHT_T:
        return f"m_c = {r['m_c_thesis_t']:g} t (x{r['m_c_thesis_t'] / pub.NOMINAL_COUNTERWEIGHT_T:.3f})"
    return f"m_s = {r['m_s_t']:g} t"


def thesis_tables(cat: pd.DataFrame) -> pd.DataFrame:
    """Tables 4.1-4.4 (:mod:`sepipe.analysis.tables`) in long form: table, preset, row, quantity, published,
    ours, deviation_pct. Rows without a published value are left out; a table whose case has no runs is absent."""
    out = []
    for preset in PRESETS:
        runs = {case: cat[(cat["preset"] == preset) & (cat["case"] == case)]
                for case in ("station_mass", "counterweight_mass", "climber_mass")}
        sm, cw, cl = runs["station_mass"], runs["counterweight_mass"], runs["climber_mass"]
        built = {}
        if len(sm):
            built["4.1"], built["4.2"] = tables.table_4_1(sm), tables.table_4_2(sm)
        if len(cl):
            built["4.3"] = tables.table_4_3(cl)
        if len(sm) or len(cw):
            built["4.4"] = tables.table_4_4(sm, cw)
        for table, df in built.items():
            for _, r in df.iterrows():
                for quantity, published, ours in LONG_FORM[table]:
                    if np.isfinite(r[published]):
                        out.append({"table": table, "preset": preset, "row": _row_label(table, r),
                                    "quantity": quantity, "published": r[published], "ours": r[ours],
                                    "deviation_pct": float(tables.deviation_pct(r[ours], r[published]))})
    return pd.DataFrame(out)


# ------------------------------------------------------------------------------------------- convergence
def convergence_table(cat: pd.DataFrame, linear: pd.DataFrame) -> pd.DataFrame:
    """:func:`sepipe.analysis.convergence.convergence_table` of each preset (column ``preset``): the
    assumed-modes runs over N of the sine basis (case ``convergence``) and of the Legendre basis
    (``convergence_legendre``), the FEM runs over elements (``convergence_fem``) and the FEM linear modes of
    ``linear`` (m_s = 200 t, as in the cases)."""
    parts = []
    for preset in PRESETS:
        runs = cat[cat["preset"] == preset]
        am, fem = runs[runs["case"] == "convergence"], runs[runs["case"] == "convergence_fem"]
        legendre = runs[runs["case"] == "convergence_legendre"]
        if am.empty:
            continue
        lin = linear[(linear["preset"] == preset) & (linear["method"] == "fem")
                     & np.isclose(linear["station_mass_t"], 200.0)]
        modes = pd.DataFrame({"n_elements": lin["n"].astype(int), "first_mode_period_h": lin["first_mode_period_h"]})
        t = cv.convergence_table(am, fem, modes, legendre_runs=legendre)
        t.insert(0, "preset", preset)
        t["resolution"] = t["resolution"].astype(int)
        parts.append(t)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def convergence_verdict(conv: pd.DataFrame) -> pd.DataFrame:
    """:func:`sepipe.analysis.convergence.converged_n` of each preset (first_n, sustained_n, within_n, gaps),
    the FEM reference (``target``; ``target_source`` and ``target_resolution`` say which FEM, None and NaN if
    there is none), the gap at the thesis' N = 5 (%) and the mode-lock note
    (:func:`sepipe.analysis.convergence.mode_lock_note`, on the station period only). Quantities without motion
    (the station at rest) are left out."""
    rows = []
    for preset, basis in [(p, b) for p in PRESETS for b in cv.SIMULATED]:
        t = conv[conv["preset"] == preset] if not conv.empty else conv
        source = cv.SIMULATED[basis]
        if t.empty or not (t["source"] == source).any():
            continue
        am = t[t["source"] == source]
        note = cv.mode_lock_note(t, source)
        for _, r in cv.converged_n(t, CONVERGED_PCT, source).iterrows():
            q = r["quantity"]
            if np.isnan(r["first_n"]) and np.isnan(r["gap_at_max_n_pct"]):
                continue  # no motion to converge
            ref = cv.reference_row(t, q)
            n5 = am.loc[am["resolution"] == pub.CONVERGED_N, f"gap_{q}_pct"]
            if q == "station_period_h" and note:  # FEM's fit took the other mode: no meaningful gap
                n5 = n5.iloc[:0]
            rows.append({"preset": preset, "basis": basis, **r.to_dict(),
                         "target": float(ref[q]) if ref is not None else math.nan,
                         "target_source": ref["source"] if ref is not None else None,
                         "target_resolution": float(ref["resolution"]) if ref is not None else math.nan,
                         "gap_n5_pct": float(n5.iloc[0]) if len(n5) else math.nan,
                         "note": note if q == "station_period_h" and note else ""})
    return pd.DataFrame(rows)


# ------------------------------------------------------------------------------------------- conclusions
def _monotone(x) -> bool:
    x = np.asarray(x, float)
    return bool(x.size > 1 and np.all(np.isfinite(x)) and np.all(np.diff(x) > 0))


def _series(cat, preset, case, col, by):
    s = cat[(cat["preset"] == preset) & (cat["case"] == case)].sort_values(by)
    return s[by].to_numpy(float), s[col].to_numpy(float)


def crossing_km(row) -> float:
    """How far the station goes to the 'wrong' side of its start (the thesis' GEO): min(max, -min) (km)."""
    return float(min(row["station_max_km"], -row["station_min_km"]))


def _verdict(ok: bool, partly: bool = False) -> str:
    return REPRODUCED if ok else (PARTLY if partly else NOT_REPRODUCED)


def conclusions(cat: pd.DataFrame, sens: pd.DataFrame, design: pd.DataFrame, verdict: pd.DataFrame) -> list[dict]:
    """Verdicts on section 5.1 items 1-6, the 'never crosses GEO' statement (3b), section 4.7 and the
    convergence claim (4.1), each with the numbers that decide it.

    Returns
    -------
    list of dict
        One record per item that the inputs allow: ``item`` (the thesis' item), ``verdict`` ("reproduced",
        "partly", "not reproduced"), the item's numbers and, where the evidence is per preset or per run,
        ``parts`` (records of numbers). :mod:`sepipe.rendering.report.conclusions` writes claim and evidence.
    """
    out = []
    # 1) period increases with m_s
    parts = []
    for preset in PRESETS:
        ms, t1 = _series(cat, preset, "station_mass", "first_mode_period_h", "station_mass_t")
        if ms.size:
            parts.append({"preset": preset, "station_mass_t": ms, "first_mode_period_h": t1,
                          "monotone": _monotone(t1), "sweep_change_pct": deviation(t1[-1], t1[0])})
    if parts:
        out.append({"item": "1", "verdict": _verdict(all(p["monotone"] for p in parts)), "parts": parts,
                    "thesis_change_pct": deviation(pub.TABLE_4_1_PERIOD_H[500.0], pub.TABLE_4_1_PERIOD_H[50.0])})
    # 2) amplitude increases with m_s
    parts = []
    for preset in PRESETS:
        ms, a = _series(cat, preset, "station_mass", "station_amplitude_km", "station_mass_t")
        if ms.size:
            parts.append({"preset": preset, "station_amplitude_km": a, "monotone": _monotone(a),
                          "max_amplitude_km": float(np.max(a))})
    if parts:
        res = {p["preset"]: p for p in parts}
        th, co = (res.get(p, {"monotone": False, "max_amplitude_km": 0.0}) for p in ("thesis", "consistent"))
        out.append({"item": "2", "verdict": _verdict(th["monotone"] and co["monotone"], th["monotone"]),
                    "parts": parts, "consistent_at_rest": bool(at_rest(co["max_amplitude_km"])),
                    "noise_m": NOISE_KM * 1e3})
    # 3) counterweight -/+ gives one-sided motion toward earth / space, tangent at GEO
    parts = []
    for preset in PRESETS:
        for scale in sorted(cat.loc[(cat["preset"] == preset) & (cat["case"] == "counterweight_mass"),
                                    "counterweight_scale"].unique()):
            r = pick(cat, preset, "counterweight_mass", counterweight_scale=scale)
            toward = "earth" if r["station_mean_km"] < 0 else "space"
            parts.append({"preset": preset, "counterweight_mass_t": r["counterweight_mass_t"],
                          "station_min_km": r["station_min_km"], "station_max_km": r["station_max_km"],
                          "toward": toward, "expected_direction": toward == ("earth" if scale < 1 else "space"),
                          "crossing_km": crossing_km(r)})
    if parts:
        good = all(p["expected_direction"] for p in parts)
        cross = [p["crossing_km"] for p in parts]
        out.append({"item": "3", "verdict": _verdict(good and max(cross) < TANGENT_KM, good), "parts": parts})
        out.append({"item": "3b", "verdict": _verdict(not max(cross) >= TANGENT_KM), "max_crossing_km": max(cross),
                    "min_crossing_km": min(cross), "n_runs": len(cross)})
    # 4) lower vs upper ribbon amplitude
    parts = []
    for preset in PRESETS:
        for ms in (50.0, 500.0):
            r = pick(cat, preset, "station_mass", station_mass_t=ms)
            if r is not None and not at_rest(r["station_amplitude_km"]):
                parts.append({"kind": "station_mass", "preset": preset, "station_mass_t": ms,
                              **{k: r[k] for k in ("station_amplitude_km", "upper_amplitude_km",
                                                   "counterweight_amplitude_km")}})
        r = pick(cat, preset, "counterweight_mass", counterweight_scale=300.0 / 330.0)
        if r is not None:
            parts.append({"kind": "counterweight_mass", "preset": preset,
                          **{k: r[k] for k in ("counterweight_mass_t", "station_amplitude_km",
                                               "upper_amplitude_km")}})
    if parts:
        ratios = [p["upper_amplitude_km"] / p["station_amplitude_km"] for p in parts]
        out.append({"item": "4", "verdict": _verdict(max(ratios) < 0.1), "parts": parts,
                    "ratio_min": min(ratios), "ratio_max": max(ratios),
                    "thesis_ratio": pub.UPPER_AMPLITUDE_50T_KM / pub.TABLE_4_2_AMPLITUDE_KM[50.0]})
    # 5) climber mass
    parts = []
    for preset in PRESETS:
        me, a = _series(cat, preset, "climber_mass", "station_amplitude_km", "climber_mass_kg")
        base = pick(cat, preset, "station_mass", station_mass_t=200.0)
        if me.size:
            parts.append({"preset": preset, "climber_mass_kg": me, "station_amplitude_km": a,
                          "monotone": _monotone(a),
                          "slope_km_per_t": (a[-1] - a[0]) / (me[-1] - me[0]) * 1e3 if me.size > 1 else math.nan,
                          "no_climber_amplitude_km": base["station_amplitude_km"] if base is not None else None})
    if parts:
        t = pub.TABLE_4_3_AMPLITUDE_KM
        out.append({"item": "5", "verdict": _verdict(all(p["monotone"] for p in parts)), "parts": parts,
                    "thesis_slope_km_per_t": (t[1000.0] - t[100.0]) / 0.9})
    # 6) eq. 4.6
    d = design.set_index(["preset", "quantity"])["ours"] if not design.empty else None
    if d is not None and ("consistent", "eq_4_6_ratio") in d.index:
        ratio, printed = d[("consistent", "eq_4_6_ratio")], d.get(("consistent", "eq_4_6_printed_ratio"), math.nan)
        out.append({"item": "6", "verdict": PARTLY, "eq_4_5_ratio": ratio, "eq_4_6_printed_ratio": printed,
                    "altitude_km": d.get(("consistent", "climber_altitude_km"), math.nan),
                    "shift_km": d[("consistent", "climber_station_shift_km")],
                    "shift_eq_4_5_km": d[("consistent", "climber_station_shift_compensated_km")],
                    "shift_eq_4_6_printed_km": d.get(("consistent", "climber_station_shift_printed_km"), math.nan),
                    "increment_eq_4_5_kg": ratio * 1000, "increment_eq_4_6_printed_kg": printed * 1000,
                    "increment_elastic_kg": d[("consistent", "climber_increment_elastic_kg")]})
    # section 4.7 and the convergence claim
    s = sens.set_index("label") if not sens.empty else None
    if s is not None and "offset_static_load" in s.index:
        r = s.loc["offset_static_load"]
        out.append({"item": "4.7", "verdict": _verdict(r["station_min_km"] < 0 < r["station_max_km"]),
                    **{k: r[k] for k in ("station_max_km", "station_min_km", "station_amplitude_km")},
                    "amplitude_deviation_pct": deviation(r["station_amplitude_km"], pub.OFFSET_AMPLITUDE_KM)})
    v = verdict[(verdict["preset"] == "thesis") & (verdict["quantity"] == "first_mode_period_h")] \
        if not verdict.empty else verdict
    if not v.empty:
        v = v.iloc[0]
        out.append({"item": "4.1", "verdict": _verdict(abs(v["gap_n5_pct"]) < CONVERGED_PCT),
                    "converged_n": pub.CONVERGED_N, "tol_pct": CONVERGED_PCT,
                    **{k: v[k] for k in ("gap_n5_pct", "target_source", "target_resolution", "max_n",
                                         "gap_at_max_n_pct", "within_n", "first_n", "sustained_n")}})
    return out
