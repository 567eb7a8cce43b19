"""The reproduction report: thesis tables beside ours, verdicts and the markdown of ``report/REPRODUCTION.md``.

Pure functions of DataFrames: ``cat`` is a run catalog (the per-case ``catalog.csv`` of
:func:`sepipe.runner.run_case`), ``sens``, ``attr``, ``design`` and ``linear`` come from :mod:`sepipe.sensitivity`.
Tables 4.1-4.4 are :mod:`sepipe.tables`' in long form and the convergence verdict is :mod:`sepipe.convergence`'s.
Every result in the text is formatted from these frames and every published result from :mod:`sepipe.published`;
the only numbers typed into the text are the thesis' inputs that name a preset or a case (R_G = 42164 km,
m_c = 330 t, d_e = 20000 km, ...).

Deviation convention: ``100 (ours / published - 1)`` %. Amplitude = half peak-to-peak (km); period = best-fit
sinusoid of the window (``station_period_h``) and first linear mode (``first_mode_period_h``).

CI regression: ``pytest tests/test_report.py`` rebuilds the tables on a reduced grid (:data:`REDUCED`) and
compares them with ``data/reference/report_*.csv``. After an intended physics change regenerate them with::

    .venv/bin/python -m sepipe.report --write-reference
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import convergence as cv
from ..analysis import published as pub
from ..analysis import tables
from ..analysis.tables import NOISE_KM, at_rest, unless_at_rest

PRESETS = ("thesis", "consistent")
CONVERGED_PCT = cv.TOL_PCT  # "converged" = changes below 0.1 %
TANGENT_KM = 1.0  # a trajectory that passes its start by less than 1 km counts as tangent to it (thesis 4.4)
REFERENCE_DIR = Path(__file__).resolve().parents[3] / "data" / "reference"


# ----------------------------------------------------------------------------------------------- selection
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


def _dev(ours, published) -> float:
    return 100.0 * (ours / published - 1.0) if published and np.isfinite(ours) else float("nan")


# -------------------------------------------------------------------------------------------- thesis tables
# sepipe.tables' Tables 4.1-4.4 in long form: table -> (quantity, published column, our column)
_T_S = ("T_s dominant (h)", "T_s_thesis_h", "T_s_h")
_T_1 = ("T_1 linear (h)", "T_s_thesis_h", "first_mode_period_h")
_A_S = ("A_s (km)", "A_s_thesis_km", "A_s_km")
LONG_FORM = {"4.1": [_T_S, _T_1], "4.2": [_A_S], "4.3": [_A_S],
             "4.4": [_T_S, _T_1, _A_S, ("A_c (km)", "A_c_thesis_km", "A_c_km")]}


def _row_label(table: str, r) -> str:
    if table == "4.3":
        return f"m_e = {r['m_e_kg']:g} kg"
    if table == "4.4" and r["m_c_thesis_t"] != pub.NOMINAL_COUNTERWEIGHT_T:
        return f"m_c = {r['m_c_thesis_t']:g} t (x{r['m_c_thesis_t'] / pub.NOMINAL_COUNTERWEIGHT_T:.3f})"
    return f"m_s = {r['m_s_t']:g} t"


def thesis_tables(cat: pd.DataFrame) -> pd.DataFrame:
    """Tables 4.1-4.4 (:mod:`sepipe.tables`) in long form: table, preset, row, quantity, published, ours,
    deviation_pct. Rows without a published value are left out; a table whose case has no runs is absent."""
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
    """:func:`sepipe.convergence.convergence_table` of each preset (column ``preset``): the assumed-modes runs
    over N (case ``convergence``), the FEM runs over elements (``convergence_fem``) and the FEM linear modes of
    ``linear`` (m_s = 200 t, as in both cases)."""
    parts = []
    for preset in PRESETS:
        runs = cat[cat["preset"] == preset]
        am, fem = runs[runs["case"] == "convergence"], runs[runs["case"] == "convergence_fem"]
        if am.empty:
            continue
        lin = linear[(linear["preset"] == preset) & (linear["method"] == "fem")
                     & np.isclose(linear["station_mass_t"], 200.0)]
        modes = pd.DataFrame({"n_elements": lin["n"].astype(int), "first_mode_period_h": lin["first_mode_period_h"]})
        t = cv.convergence_table(am, fem, modes)
        t.insert(0, "preset", preset)
        t["resolution"] = t["resolution"].astype(int)
        parts.append(t)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def _fem_name(row) -> str:
    kind = "linear modes" if row["source"] == "fem_linear_modes" else "simulated"
    return f"{int(row['resolution'])}-element FEM ({kind})"


def convergence_verdict(conv: pd.DataFrame) -> pd.DataFrame:
    """:func:`sepipe.convergence.converged_n` of each preset (first_n, sustained_n, within_n, gaps), the FEM
    reference (``target``, ``target_is``), the gap at the thesis' N = 5 (%) and the mode-lock note. Quantities
    without motion (the station at rest) are left out."""
    rows = []
    for preset in PRESETS:
        t = conv[conv["preset"] == preset] if not conv.empty else conv
        if t.empty:
            continue
        am = t[t["source"] == "assumed_modes_simulated"]
        note = cv.mode_lock_note(t)
        for _, r in cv.converged_n(t, CONVERGED_PCT).iterrows():
            q = r["quantity"]
            if np.isnan(r["first_n"]) and np.isnan(r["gap_at_max_n_pct"]):
                continue  # no motion to converge
            ref = cv.reference_row(t, q)
            n5 = am.loc[am["resolution"] == pub.CONVERGED_N, f"gap_{q}_pct"]
            if q == "station_period_h" and note:  # FEM's fit took the other mode: no meaningful gap
                n5 = n5.iloc[:0]
            rows.append({"preset": preset, **r.to_dict(),
                         "target": float(ref[q]) if ref is not None else float("nan"),
                         "target_is": _fem_name(ref) if ref is not None else "no FEM",
                         "gap_n5_pct": float(n5.iloc[0]) if len(n5) else float("nan"),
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


def conclusions(cat: pd.DataFrame, sens: pd.DataFrame, design: pd.DataFrame, verdict: pd.DataFrame) -> list[dict]:
    """Section 5.1 items 1-6 and the 'never crosses GEO' statement: claim, verdict, evidence (text)."""
    out = []

    def add(item, claim, verdict_, evidence):
        out.append({"item": item, "claim": claim, "verdict": verdict_, "evidence": evidence})

    def fmt(x, f="{:.2f}"):
        return ", ".join(f.format(v) for v in x)

    # 1) period increases with m_s
    ev, ok = [], []
    for preset in PRESETS:
        ms, t1 = _series(cat, preset, "station_mass", "first_mode_period_h", "station_mass_t")
        if ms.size:
            ok.append(_monotone(t1))
            rise = _dev(pub.TABLE_4_1_PERIOD_H[500.0], pub.TABLE_4_1_PERIOD_H[50.0])
            ev.append(f"{preset}: T_1 = {fmt(t1, '{:.3f}')} h for m_s = {fmt(ms, '{:g}')} t "
                      f"({_dev(t1[-1], t1[0]):+.1f} % over the sweep; thesis {rise:+.1f} % from 50 to 500 t)")
    if ok:
        add("1", "Period increases with the station mass", "reproduced" if all(ok) else "not reproduced",
            "; ".join(ev) + ". Absolute periods are longer than the thesis' (Table 4.1).")
    # 2) amplitude increases with m_s
    ev, res = [], {}
    for preset in PRESETS:
        ms, a = _series(cat, preset, "station_mass", "station_amplitude_km", "station_mass_t")
        if ms.size:
            res[preset] = (_monotone(a), float(np.max(a)))
            ev.append(f"{preset}: A_s = {fmt(a, '{:.3g}')} km")
    if res:
        th, co = res.get("thesis", (False, 0.0)), res.get("consistent", (False, 0.0))
        v = "reproduced" if th[0] and co[0] else ("partly" if th[0] else "not reproduced")
        note = (f" In the consistent preset the station does not move (A_s < {NOISE_KM * 1e3:g} m): the m_s "
                "dependence exists only because the printed constants shift the equilibrium." if at_rest(co[1])
                else "")
        add("2", "Amplitude increases with the station mass", v, "; ".join(ev) + "." + note)
    # 3) counterweight -/+ gives one-sided motion toward earth / space, tangent at GEO
    ev, good = [], []
    for preset in PRESETS:
        for scale in sorted(cat.loc[(cat["preset"] == preset) & (cat["case"] == "counterweight_mass"),
                                    "counterweight_scale"].unique()):
            r = pick(cat, preset, "counterweight_mass", counterweight_scale=scale)
            toward = "earth" if r["station_mean_km"] < 0 else "space"
            good.append(toward == ("earth" if scale < 1 else "space"))
            ev.append(f"{preset} m_c = {r['counterweight_mass_t']:.1f} t: {r['station_min_km']:+.1f} .. "
                      f"{r['station_max_km']:+.1f} km (toward {toward}, crosses the start by {crossing_km(r):.1f} km)")
    if good:
        cross = [crossing_km(pick(cat, p, "counterweight_mass", counterweight_scale=s)) for p in PRESETS
                 for s in cat.loc[(cat["preset"] == p) & (cat["case"] == "counterweight_mass"),
                                  "counterweight_scale"].unique()]
        v = "reproduced" if all(good) and max(cross) < TANGENT_KM else ("partly" if all(good) else "not reproduced")
        add("3", "Lighter counterweight: motion toward earth with maxima at GEO; heavier: toward space with minima"
            " at GEO", v, "; ".join(ev) + ". The direction follows the sign of the counterweight error, but the "
            "trajectory is not tangent to its start: higher modes carry it across.")
        add("3b", "No counterweight choice makes the trajectory cross GEO",
            "not reproduced" if max(cross) >= TANGENT_KM else "reproduced",
            f"largest excursion to the other side of the start position: {max(cross):.1f} km "
            f"(smallest {min(cross):.1f} km) over the {len(cross)} counterweight runs.")
    # 4) lower vs upper ribbon amplitude
    ev, ratios = [], []
    for preset in PRESETS:
        for ms in (50.0, 500.0):
            r = pick(cat, preset, "station_mass", station_mass_t=ms)
            if r is not None and not at_rest(r["station_amplitude_km"]):
                ratios.append(r["upper_amplitude_km"] / r["station_amplitude_km"])
                ev.append(f"{preset} m_s = {ms:g} t: station {r['station_amplitude_km']:.2f} km, upper ribbon "
                          f"(u_2) {r['upper_amplitude_km']:.2f} km, counterweight {r['counterweight_amplitude_km']:.2f} km")
        r = pick(cat, preset, "counterweight_mass", counterweight_scale=300.0 / 330.0)
        if r is not None:
            ratios.append(r["upper_amplitude_km"] / r["station_amplitude_km"])
            ev.append(f"{preset} m_c = {r['counterweight_mass_t']:.1f} t: station {r['station_amplitude_km']:.1f} km,"
                      f" upper {r['upper_amplitude_km']:.1f} km")
    if ratios:
        th = pub.UPPER_AMPLITUDE_50T_KM / pub.TABLE_4_2_AMPLITUDE_KM[50.0]
        add("4", "The lower ribbon oscillates much more than the upper ribbon; the counterweight follows the "
            "station", "reproduced" if max(ratios) < 0.1 else "not reproduced",
            "; ".join(ev) + f". Upper/lower ratio {min(ratios):.2f}..{max(ratios):.2f} (thesis {th:.3f}).")
    # 5) climber mass
    ev, ok = [], []
    for preset in PRESETS:
        me, a = _series(cat, preset, "climber_mass", "station_amplitude_km", "climber_mass_kg")
        base = pick(cat, preset, "station_mass", station_mass_t=200.0)
        if me.size:
            ok.append(_monotone(a))
            slope = (a[-1] - a[0]) / (me[-1] - me[0]) * 1e3 if me.size > 1 else float("nan")
            b = f", {base['station_amplitude_km']:.3g} km without a climber" if base is not None else ""
            ev.append(f"{preset}: A_s = {fmt(a, '{:.3g}')} km for m_e = {fmt(me, '{:g}')} kg{b} "
                      f"({slope:.2f} km per tonne)")
    if ok:
        t = pub.TABLE_4_3_AMPLITUDE_KM
        slope_t = (t[1000.0] - t[100.0]) / 0.9
        add("5", "A heavier climber increases the amplitude (by a small percentage)",
            "reproduced" if all(ok) else "not reproduced",
            "; ".join(ev) + f". Thesis: {slope_t:.2f} km per tonne.")
    # 6) eq. 4.6
    d = design.set_index(["preset", "quantity"])["ours"] if not design.empty else None
    if d is not None and ("consistent", "eq_4_6_ratio") in d.index:
        ratio = d[("consistent", "eq_4_6_ratio")]
        shift = d[("consistent", "climber_station_shift_km")]
        comp = d[("consistent", "climber_station_shift_compensated_km")]
        need = d[("consistent", "climber_increment_elastic_kg")]
        printed = d.get(("consistent", "eq_4_6_printed_ratio"), float("nan"))
        pcomp = d.get(("consistent", "climber_station_shift_printed_km"), float("nan"))
        alt = d.get(("consistent", "climber_altitude_km"), float("nan"))
        add("6", "The counterweight increment of eq. 4.6 balances a climber", "partly",
            f"For the climber at d_e = 20000 km, i.e. at the altitude (1 + eps0) d_e = {alt:.0f} km where the model "
            "puts it (d_e is the unstretched material coordinate), the printed eq. 4.6 gives Delta m_c / m_e = "
            f"{printed:.3f}, eq. 4.5 solved as in sepipe.design {ratio:.3f} (rigid-ribbon force balance). "
            "In the elastic model (consistent preset, "
            f"1000 kg) the climber moves the station's equilibrium by {shift:+.2f} km; adding {printed * 1000:.0f} kg"
            f" leaves it at {pcomp:+.2f} km, adding {ratio * 1000:.0f} kg at {comp:+.2f} km; {need:.0f} kg "
            "restores it. The needed increment exists and is small, as the thesis says, but a rigid force balance "
            "does not give the value that keeps the station in place.")
    # section 4.7 and the convergence claim
    s = sens.set_index("label") if not sens.empty else None
    if s is not None and "offset_static_load" in s.index:
        r = s.loc["offset_static_load"]
        add("4.7", f"Started {pub.OFFSET_START_KM:g} km above GEO: crosses GEO, +{pub.OFFSET_MAX_ABOVE_KM:g} / "
            f"-{pub.OFFSET_MAX_BELOW_KM:g} km, amplitude {pub.OFFSET_AMPLITUDE_KM:g} km",
            "reproduced" if r["station_min_km"] < 0 < r["station_max_km"] else "not reproduced",
            f"thesis preset: {r['station_max_km']:+.1f} / {r['station_min_km']:+.1f} km, amplitude "
            f"{r['station_amplitude_km']:.1f} km ({_dev(r['station_amplitude_km'], pub.OFFSET_AMPLITUDE_KM):+.0f} %)")
    v = verdict[(verdict["preset"] == "thesis") & (verdict["quantity"] == "first_mode_period_h")] \
        if not verdict.empty else verdict
    if not v.empty:
        v = v.iloc[0]
        n5, tol = pub.CONVERGED_N, f"{CONVERGED_PCT:g} %"
        add("4.1", f"The system converges by N = {n5}",
            "not reproduced" if not abs(v["gap_n5_pct"]) < CONVERGED_PCT else "reproduced",
            f"first linear period at N = {n5} is {_f(v['gap_n5_pct'], '{:+.2f}')} % from the {v['target_is']}, at "
            f"N = {v['max_n']:g} {v['gap_at_max_n_pct']:+.2f} %; within {tol} of it "
            + (f"from N = {v['within_n']:g}" if np.isfinite(v["within_n"]) else f"at no N <= {v['max_n']:g}")
            + f"; the change from N-1 to N is below {tol} first at N = {_f(v['first_n'], '{:g}')} and for every "
            f"further N from N = {_f(v['sustained_n'], '{:g}')}")
    return out


# ---------------------------------------------------------------------------------------------- markdown
def _f(x, fmt="{:.3f}") -> str:
    try:
        return "—" if x is None or not np.isfinite(float(x)) else fmt.format(float(x))
    except (TypeError, ValueError):
        return str(x)


def md_table(headers, rows) -> str:
    """A GitHub markdown table of preformatted cells, written by :func:`sepipe.tables.markdown` (unpadded)."""
    return tables.markdown(pd.DataFrame(list(rows), columns=list(headers)), pad=False).rstrip("\n")


def tables_markdown(tab: pd.DataFrame) -> str:
    """Tables 4.1-4.4: published, thesis preset, consistent preset, deviations side by side."""
    titles = {"4.1": "Table 4.1 — period of the station oscillation vs m_s",
              "4.2": "Table 4.2 — amplitude of the station oscillation vs m_s",
              "4.3": "Table 4.3 — station amplitude vs climber mass (d_e = 20000 km, m_s = 200 t)",
              "4.4": "Table 4.4 — summary: station period, station and counterweight amplitude"}
    out = []
    for table, title in titles.items():
        t = tab[tab["table"] == table]
        if t.empty:
            continue
        rows = []
        for (row, qty), g in t.groupby(["row", "quantity"], sort=False):
            cells = [row, qty, _f(g["published"].iloc[0], "{:g}")]
            for preset in PRESETS:
                r = g[g["preset"] == preset]
                cells += [_f(r["ours"].iloc[0], "{:.4g}"), _f(r["deviation_pct"].iloc[0], "{:+.1f}")] if len(r) \
                    else ["—", "—"]
            rows.append(cells)
        out.append(f"### {title}\n\n" + md_table(
            ["row", "quantity", "published", "thesis preset", "dev. %", "consistent preset", "dev. %"], rows))
    return "\n\n".join(out)


# (figure, thesis caption, case, selector, published numbers from the caption or its paragraph): captions name
# the case as the thesis does; the published numbers come from sepipe.published.
_T, _A, _CW = pub.TABLE_4_1_PERIOD_H, pub.TABLE_4_2_AMPLITUDE_KM, pub.COUNTERWEIGHT_ROWS
_MC = pub.NOMINAL_COUNTERWEIGHT_T
FIGURES = [
    (1, "Lower ribbon, m_s = 50 t", "station_mass", {"station_mass_t": 50.0}, f"A ≈ {_A[50.0]:g} km"),
    (2, "Upper ribbon, m_s = 50 t", "station_mass", {"station_mass_t": 50.0},
     f"A(u_2) ≈ {pub.UPPER_AMPLITUDE_50T_KM:g} km"),
    (3, "Station u_1, m_s = 50 t", "station_mass", {"station_mass_t": 50.0},
     f"T_s = {_T[50.0]:.2f} h, A_s = {_A[50.0]:g} km"),
    (4, "Station u_1, m_s = 500 t", "station_mass", {"station_mass_t": 500.0},
     f"T_s = {_T[500.0]:.2f} h, A_s = {_A[500.0]:g} km"),
    (5, f"u_1H, m_s = 200 t, m_c = {_MC:g} t", "station_mass", {"station_mass_t": 200.0},
     f"A_s = {_A[200.0]:g} km, max at GEO"),
    (6, "u_1H, m_c = 300 t (-10 %)", "counterweight_mass", {"counterweight_scale": 300 / _MC},
     f"A_s ≈ {_CW[300.0][1]:g} km, max at GEO"),
    (7, "u_1H, m_c = 360 t (+10 %)", "counterweight_mass", {"counterweight_scale": 360 / _MC},
     f"A_s ≈ {_CW[360.0][1]:g} km, min at GEO"),
    (8, "u_1H, m_c = 313.5 t (-5 %)", "counterweight_mass", {"counterweight_scale": 313.5 / _MC},
     f"A_s ≈ {_CW[313.5][1]:g} km, max at GEO"),
    (9, "u_1H, m_c = 346.5 t (+5 %; caption misprinted 313.5 t)", "counterweight_mass",
     {"counterweight_scale": 346.5 / _MC}, f"A_s ≈ {_CW[346.5][1]:g} km, min at GEO"),
    *[(10 + k, f"u_1H, m_e = {me:g} kg", "climber_mass", {"climber_mass_kg": me}, f"A_s = {a_s:g} km")
      for k, (me, a_s) in enumerate(sorted(pub.TABLE_4_3_AMPLITUDE_KM.items()))],
    (13, "eq. 4.6: Delta m_c / m_e vs d_e", "climber_position", {}, "analytic curve"),
    (14, f"Station started {pub.OFFSET_START_KM:g} km above GEO", "station_offset", {},
     f"+{pub.OFFSET_MAX_ABOVE_KM:g} / -{pub.OFFSET_MAX_BELOW_KM:g} km, A_s = {pub.OFFSET_AMPLITUDE_KM:g} km"),
]


def _figure_numbers(num, row, design) -> str:
    if num == 13:
        if design is None or not np.all(np.isfinite(design)):
            return "—"
        return (f"Delta m_c / m_e for d_e = 20000 km (altitude {design[2]:.0f} km): {design[0]:.3f} (printed "
                f"eq. 4.6), {design[1]:.3f} (eq. 4.5)")
    if row is None:
        return "—"
    if num == 2:
        return f"A(u_2) = {row['upper_amplitude_km']:.3g} km"
    if num == 1:
        return f"A = {row['station_amplitude_km']:.3g} km"
    t = unless_at_rest(row["station_period_h"], row["station_amplitude_km"])
    return (f"T = {_f(t, '{:.2f}')} h (T_1 {row['first_mode_period_h']:.2f} h), A_s = {row['station_amplitude_km']:.3g} km,"
            f" {row['station_min_km']:+.3g} .. {row['station_max_km']:+.3g} km")


def figures_markdown(cat, design, figure_paths, own_figures) -> str:
    """Each thesis figure's caption numbers beside ours and links to the pipeline's figures."""
    have = {str(p) for p in figure_paths}
    d = design.set_index(["preset", "quantity"])["ours"] if not design.empty else pd.Series(dtype=float)
    rows = []
    for num, caption, case, where, numbers in FIGURES:
        cells = [f"4.{num}", caption, numbers]
        links = []
        for preset in PRESETS:
            row = pick(cat, preset, case, **where) if case != "climber_position" else None
            ratio = tuple(d.get((preset, q), np.nan) for q in ("eq_4_6_printed_ratio", "eq_4_6_ratio",
                                                               "climber_altitude_km")) if num == 13 else None
            cells.append(_figure_numbers(num, row, ratio))
            path = f"figures/{preset}/fig_4_{num:02d}.png"
            links.append(f"[{preset}](../{path})" if path in have else f"{preset}: not generated")
        cells.append(", ".join(links))
        rows.append(cells)
    text = md_table(["fig.", "thesis caption", "thesis numbers", "ours: thesis preset", "ours: consistent preset",
                     "our figure"], rows)
    own = "\n\n".join(f"![{name}](figures/{Path(path).name})" for name, path in own_figures)
    return text + ("\n\n" + own if own else "")


def _row(sens, label):
    s = sens.set_index("label")
    return s.loc[label] if label in s.index else None


def _attr(attr, direction, change, col):
    r = attr[(attr["direction"] == direction) & (attr["change"] == change)]
    return float(r[col].iloc[0]) if len(r) else float("nan")


def _design(design, preset, quantity) -> float:
    r = design[(design["preset"] == preset) & (design["quantity"] == quantity)]
    return float(r["ours"].iloc[0]) if len(r) else float("nan")


def cause_markdown(sens, attr, design) -> str:
    """Why the thesis' station oscillates from rest, and which printed constant dominates (from the numbers)."""
    fix, brk = "fix one in thesis", "break one in consistent"
    eq0 = _attr(attr, fix, "none", "station_equilibrium_km")
    res_c = _attr(attr, brk, "none", "residual_at_zero_N")
    cons = _row(sens, "all_consistent")
    base = _row(sens, "baseline")
    names = {"day": "the day (solar 24 h vs sidereal)", "geo_radius": "R_G (printed 42164 km vs derived)",
             "lengths": "L01, L02 (printed vs eqs. 2.15-2.16)", "counterweight": "m_c (330 t vs eq. 2.13)",
             "gravity": "g (9.81 m/s^2 vs mu / R^2)"}
    fixes = {c: _attr(attr, fix, c, "station_equilibrium_km") for c in names}
    breaks = {c: _attr(attr, brk, c, "station_equilibrium_km") for c in names}
    best = min(fixes, key=lambda c: abs(fixes[c]))
    worst = max(breaks, key=lambda c: abs(breaks[c]))
    rows = [[names[c], _f(fixes[c], "{:+.3f}"), _f(breaks[c], "{:+.3f}"),
             _f(_attr(attr, fix, c, "counterweight_mass_t"), "{:.2f}"),
             _f(_attr(attr, brk, c, "counterweight_mass_t"), "{:.2f}")] for c in names]
    rows.insert(0, ["none", _f(eq0, "{:+.3f}"), _f(_attr(attr, brk, "none", "station_equilibrium_km"), "{:+.3f}"),
                    _f(_attr(attr, fix, "none", "counterweight_mass_t"), "{:.2f}"),
                    _f(_attr(attr, brk, "none", "counterweight_mass_t"), "{:.2f}")])
    table = md_table(["printed value changed", "offset: thesis with it fixed (km)",
                      "offset: consistent with it broken (km)", "m_c, thesis with it fixed (t)",
                      "m_c, consistent with it broken (t)"], rows)
    sync = _design(design, "thesis", "synchronous_radius_km")
    rg = _attr(attr, fix, "none", "geo_radius_km")
    sync_sid = _attr(attr, fix, "day", "synchronous_radius_km")
    ref = _attr(attr, fix, "none", "station_reference_radius_km")
    alt = _design(design, "thesis", "geo_altitude_implied_by_L01_km")
    mc0 = _design(design, "thesis", "zero_offset_counterweight_t")
    motion_um = cons["station_amplitude_km"] * 1e9 if cons is not None else float("nan")
    n_coord = 2 * int(cons["n_modes"]) if cons is not None and "n_modes" in cons else 0
    tol_um = cons["atol_m"] * 1e6 if cons is not None else float("nan")  # the run's sim.atol_m
    p = [
        "**Consistent preset.** With R_G, g, L01, L02 and m_c derived, q = 0 is an exact static equilibrium: the "
        f"generalized force there is |Q(0)| = {_f(res_c, '{:.1e}')} N and the station, started from rest, moves "
        f"{_f(motion_um, '{:.2g}')} µm (half peak-to-peak), "
        + (f"below the integrator's absolute tolerance ({tol_um:g} µm per coordinate)" if motion_um < tol_um else
           f"{motion_um / tol_um:.1f} times the integrator's absolute tolerance of {tol_um:g} µm per coordinate"
           + (f" ({n_coord} coordinates)" if n_coord else ""))
        + ": integration error, no oscillation to explain.",
        "**Thesis preset.** The printed constants do not fit together. R_G = "
        f"{rg:.0f} km is the synchronous radius of the sidereal day ({sync_sid:.1f} km), while the thesis' "
        f"Omega = 2 pi / 24 h puts it at {sync:.1f} km. L01 = {_attr(attr, fix, 'none', 'lower_length_km'):.0f} km "
        f"matches neither eq. 2.15 value ({_design(design, 'thesis', 'lower_length_km'):.1f} km with 42164 km, "
        f"{_design(design, 'consistent', 'lower_length_km'):.1f} km with {sync:.1f} km): it implies R_G - R = "
        f"{alt:.1f} km, i.e. the station at r = {ref:.1f} km. m_c = 330 t is not eq. 2.13 for these lengths "
        f"({_design(design, 'thesis', 'counterweight_mass_t'):.2f} t). So q = 0 is not an equilibrium: "
        f"|Q(0)| = {_f(base['residual_at_zero_N'] if base is not None else float('nan'), '{:.3g}')} N, the static "
        f"equilibrium of the station lies {eq0:+.3f} km from its start, and the run from rest is the free "
        f"oscillation about it: A_s = {_f(base['station_amplitude_km'] if base is not None else float('nan'))} km,"
        f" between {_f(base['station_min_km'] if base is not None else float('nan'), '{:+.3f}')} and "
        f"{_f(base['station_max_km'] if base is not None else float('nan'), '{:+.3f}')} km — one-sided toward "
        "the earth with its maximum at the start, exactly the thesis' observation (section 4.1).",
        f"**Which inconsistency dominates.** Fixing one printed value at a time in the thesis preset, "
        f"{names[best]} brings the offset from {eq0:+.3f} km to {fixes[best]:+.3f} km "
        f"({100 * (1 - abs(fixes[best]) / abs(eq0)):.1f} % removed); breaking one at a time in the consistent "
        f"preset, {names[worst]} produces the largest offset ({breaks[worst]:+.3f} km). "
        + ("Both directions single out the same value: " + names[best] + ". " if best == worst else
           "Both directions single out the same mismatch, R_G against the rotation rate, of which the day and R_G "
           "are the two sides: in the consistent preset a sidereal day with the 24 h R_G gives "
           f"{breaks['day']:+.3f} km, the printed R_G with the 24 h day {breaks['geo_radius']:+.3f} km (R_G above "
           "or below the synchronous radius). " if {best, worst} == {"day", "geo_radius"} else
           "The two directions disagree, so the effects interact. ")
        + "The taper (eqs. 2.5, 2.12) and eq. 2.13 are built around R_G, so a ribbon designed for one rotation "
        "rate spins at another; the station being tens of kilometres off the synchronous radius costs little "
        "(a point mass near GEO feels almost no net force). The effects are not additive: the printed 330 t "
        "partly offsets the R_G error. The thesis' own explanation — the counterweight 'should have been placed "
        f"at a higher value by a small percentage' — is quantitatively right: m_c = {mc0:.2f} t "
        f"({_dev(mc0, pub.NOMINAL_COUNTERWEIGHT_T):+.2f} %) makes q = 0 the equilibrium of the thesis preset.",
    ]
    return "\n\n".join(p) + "\n\n" + table


SENS_TEXT = {
    "baseline": "Baseline (thesis preset, m_s = 200 t, from rest, N = 5): A_s = {A:.3f} km about an equilibrium "
                "{eq:+.3f} km from the start; dominant period {T:.3f} h, first linear mode {T1:.3f} h; the start "
                "(reference) position lies {ref_sync:+.1f} km from the synchronous radius.",
    "day_sidereal": "Sidereal day: A_s = {A:.3f} km ({dA:+.0f} %), equilibrium {eq:+.3f} km (baseline {eq0:+.3f}), "
                    "T = {T:.3f} h, T_1 = {T1:.3f} h ({dT1:+.2f} %). R_G = 42164 km is now the synchronous radius, "
                    "but the printed L01 puts the station {ref_sync:+.1f} km from it and eq. 2.13 for this design "
                    "(it does not depend on Omega) is {mc_sid:.2f} t, not 330 t: the offset {grows}.",
    "geo_radius_derived": "R_G derived ({RG:.1f} km, consistent with Omega = 2 pi / 24 h): the offset goes from "
                          "{eq0:+.3f} to {eq:+.3f} km and A_s from {A0:.3f} to {A:.3f} km ({dA:+.0f} %), although "
                          "the station still starts {ref_sync:+.1f} km from the synchronous radius (printed L01). "
                          "T_1 = {T1:.3f} h ({dT1:+.2f} %).",
    "lengths_eq_2_15": "L01, L02 from eqs. 2.15-2.16 (L01 = {L01:.1f} km with the printed R_G): the start moves "
                       "to {ref_sync:+.1f} km from the synchronous radius; offset {eq:+.3f} km, A_s = {A:.3f} km "
                       "({dA:+.0f} %): the printed L01 is not what makes the thesis oscillate.",
    "counterweight_eq_2_13": "m_c from eq. 2.13 ({mc:.2f} t instead of 330 t): offset {eq:+.3f} km, A_s = "
                             "{A:.3f} km ({dA:+.0f} %). With the printed R_G and a 24 h day eq. 2.13 is not the "
                             "equilibrium counterweight; {mc0:.2f} t would be.",
    "gravity_derived": "g = mu / R^2 instead of 9.81 m/s^2 (lighter ribbon, gamma = sigma / (g h)): offset "
                       "{eq:+.3f} km, A_s = {A:.3f} km ({dA:+.0f} %), T_1 {dT1:+.2f} %.",
    "n_modes_10": "N = 10: A_s = {A:.3f} km ({dA:+.1f} %), T = {T:.3f} h ({dT:+.2f} %), T_1 = {T1:.3f} h "
                  "({dT1:+.2f} %), offset {eq:+.3f} km: N = 5 is {conv} at the 0.1 % level.",
    "n_modes_20": "N = 20: A_s = {A:.3f} km ({dA:+.1f} %), T = {T:.3f} h ({dT:+.2f} %), T_1 = {T1:.3f} h "
                  "({dT1:+.2f} %), offset {eq:+.3f} km: N = 5 is {conv} at the 0.1 % level.",
    "climber_1000kg": "A 1000 kg climber at d_e = 20000 km (no radial inertia, as eq. 3.11): offset {eq:+.3f} km "
                      "({deq:+.3f} km), A_s = {A:.3f} km ({dA:+.0f} %), T_1 {dT1:+.3f} %.",
    "climber_1000kg_inertia": "Keeping the climber's radial inertia changes A_s by {dA:+.3f} % and T_1 by "
                              "{dT1:+.4f} % against the same climber without it: {negl}.",
    "rtol_1e-6": "rtol = 1e-6: A_s changes by {dA:+.1e} %, T by {dT:+.1e} %, the offset by {deq:+.1e} km.",
    "rtol_1e-12": "rtol = 1e-12: A_s changes by {dA:+.1e} %, T by {dT:+.1e} %: the default 1e-9 is converged.",
    "offset_static_load": "Section 4.7 start, 40 km above the reference in the static-load shape: {max:+.1f} / "
                          "{min:+.1f} km, A_s = {A:.2f} km ({dpub:+.0f} % against the thesis' {A_pub:g} km), "
                          "T = {T:.3f} h.",
    "offset_first_mode": "Same offset in the first-mode shape: {max:+.1f} / {min:+.1f} km, A_s = {A:.2f} km "
                         "({dA:+.1f} % against the static-load shape, {dpub:+.0f} % against {A_pub:g} km), "
                         "T = {T:.3f} h.",
    "all_consistent": "All consistent (derived R_G, g, L01, L02, m_c): |Q(0)| = {res:.1e} N and the station moves "
                      "{A_um:.2g} µm: from rest there is no oscillation; T_1 = {T1:.3f} h ({dT1:+.2f} %).",
}


def sensitivity_markdown(sens, attr, design) -> str:
    """Sensitivity table and one paragraph per item, written from the measured numbers."""
    rows = []
    for _, r in sens.iterrows():
        rows.append([r["label"], f"`{r['overrides']}`", _f(r["station_amplitude_km"], "{:.4g}"),
                     _f(r["amplitude_change_pct"], "{:+.1f}"), _f(r["station_period_h"], "{:.3f}"),
                     _f(r["first_mode_period_h"], "{:.4f}"), _f(r["station_equilibrium_km"], "{:+.3f}"),
                     _f(r["station_equilibrium_above_sync_km"], "{:+.2f}"), _f(r["residual_at_zero_N"], "{:.3g}")])
    table = md_table(["item", "overrides (on constants=thesis case=baseline)", "A_s (km)", "vs ref. %",
                      "T dominant (h)", "T_1 linear (h)", "equilibrium offset (km)",
                      "equilibrium - sync. radius (km)", "|Q(0)| (N)"], rows)
    s = sens.set_index("label")
    paras = []
    for label, r in s.iterrows():
        b = s.loc[r["reference"]]  # sensitivity_table guarantees the reference row
        ctx = {"A": r["station_amplitude_km"], "A0": b["station_amplitude_km"], "dA": r["amplitude_change_pct"],
               "T": r["station_period_h"], "dT": r["period_change_pct"], "T1": r["first_mode_period_h"],
               "dT1": r["first_mode_change_pct"], "eq": r["station_equilibrium_km"],
               "eq0": b["station_equilibrium_km"], "deq": r["equilibrium_change_km"],
               "ref_sync": r["station_reference_above_sync_km"], "mc": r["counterweight_mass_t"],
               "RG": r["geo_radius_km"], "L01": r["lower_length_km"], "res": r["residual_at_zero_N"],
               "A_um": r["station_amplitude_km"] * 1e9, "max": r["station_max_km"], "min": r["station_min_km"],
               "dpub": _dev(r["station_amplitude_km"], pub.OFFSET_AMPLITUDE_KM), "A_pub": pub.OFFSET_AMPLITUDE_KM,
               "mc_sid": _design(design, "thesis", "counterweight_mass_t"),  # eq. 2.13, thesis design
               "mc0": _design(design, "thesis", "zero_offset_counterweight_t"),
               "grows": "grows" if abs(r["station_equilibrium_km"]) > abs(b["station_equilibrium_km"]) else "shrinks",
               "conv": "converged" if abs(r["first_mode_change_pct"]) < CONVERGED_PCT
               and abs(r["amplitude_change_pct"]) < CONVERGED_PCT else "not converged",
               "negl": "negligible" if abs(r["amplitude_change_pct"]) < 1.0 else "not negligible"}
        if label in SENS_TEXT:
            paras.append(f"- **{label}.** " + SENS_TEXT[label].format(**ctx))
    return table + "\n\n" + "\n".join(paras)


SOURCE_NAMES = {"assumed_modes_simulated": "assumed modes", "fem_simulated": "FEM simulated",
                "fem_linear_modes": "FEM linear modes"}


def convergence_markdown(conv, verdict, linear) -> str:
    """Verdict on 'converges by N = 5' (:func:`sepipe.convergence.converged_n`), the N-series and the FEM
    cross-check."""
    out = []
    tol = f"{CONVERGED_PCT:g} %"
    n5 = pub.CONVERGED_N
    names = {"first_mode_period_h": "T_1 linear", "station_period_h": "T dominant", "station_amplitude_km": "A_s"}
    rows = [[v["preset"], names[v["quantity"]], _f(v["first_n"], "{:g}"), _f(v["sustained_n"], "{:g}"),
             _f(v["within_n"], "{:g}"), f"{v['target_is']}: {_f(v['target'], '{:.4f}')}",
             _f(v["gap_n5_pct"], "{:+.2f}"), _f(v["gap_at_max_n_pct"], "{:+.2f}")] for _, v in verdict.iterrows()]
    out.append(md_table(["preset", "quantity", f"N: first change < {tol}", f"N: every further change < {tol}",
                         f"N: within {tol} of FEM from here on", "FEM reference", f"N = {n5} vs FEM %",
                         "N_max vs FEM %"], rows))
    notes = [f"- {v['preset']}: {v['note']}" for _, v in verdict.iterrows() if v["note"]]
    out.append("Change = relative change of the quantity from N-1 to N; the definitions are "
               "`sepipe.convergence.converged_n`'s, as in the pipeline's `data/tables/{preset}/convergence.md`."
               + ("\n\n" + "\n".join(notes) if notes else ""))
    t = verdict[(verdict["preset"] == "thesis") & (verdict["quantity"] == "first_mode_period_h")] \
        if not verdict.empty else verdict
    lin = linear[np.isclose(linear["station_mass_t"], 200.0) & (linear["preset"] == "thesis")]
    if len(t) and len(lin):
        v = t.iloc[0]
        fem = lin[lin["method"] == "fem"].sort_values("n")
        am = lin[lin["method"] == "assumed_modes"].sort_values("n")
        gaps = ", ".join(f"N = {int(r['n'])}: {_dev(r['first_mode_period_h'], v['target']):+.2f} %"
                         for _, r in am.iterrows())
        fem_gap = _dev(fem["first_mode_period_h"].iloc[0], fem["first_mode_period_h"].iloc[-1]) if len(fem) > 1 \
            else float("nan")
        n = v["within_n"]
        out.append(
            f"**Verdict.** The change of T_1 from N-1 to N falls below {tol} first at N = {_f(v['first_n'], '{:g}')}"
            f" and stays below for every further N from N = {_f(v['sustained_n'], '{:g}')}, but the steps are "
            f"small because the series creeps, not because it has arrived: against the {v['target_is']}, "
            f"T_1 = {v['target']:.4f} h ({int(fem['n'].iloc[0])} elements differ from it by "
            f"{_f(fem_gap, '{:+.1e}')} %), the assumed-modes first period is off by {gaps}. "
            + (f"It is within {tol} only from N = {n:g}. " if np.isfinite(n) else
               f"No N up to {v['max_n']:g} of the simulated series is within {tol}. ")
            + f"The thesis' 'converges by N = {n5}' holds only for a loose tolerance. The slow, algebraic "
            "convergence has a structural cause: every basis function sin((i - 1/2) pi xi) has zero slope at "
            "xi = 1, so the strain perturbation is forced to zero at the station end of the lower ribbon and at the"
            " counterweight, where the point masses load the ribbon.")
    if not conv.empty:
        for preset in PRESETS:
            c = conv[conv["preset"] == preset]
            if c.empty:
                continue
            rows = [[SOURCE_NAMES[r["source"]], int(r["resolution"]), _f(r["first_mode_period_h"], "{:.4f}"),
                     _f(r["station_period_h"], "{:.4f}"), _f(r["station_amplitude_km"], "{:.4g}"),
                     _f(r["change_first_mode_period_h_pct"], "{:.3f}"),
                     _f(r["change_station_amplitude_km_pct"], "{:.3f}"),
                     _f(r["gap_first_mode_period_h_pct"], "{:+.3f}")] for _, r in c.iterrows()]
            out.append(f"<details><summary>{preset} preset: runs over N and elements</summary>\n\n" + md_table(
                ["source", "N / elements", "T_1 (h)", "T dominant (h)", "A_s (km)", "T_1 change %",
                 "A_s change %", "T_1 vs FEM %"], rows) + "\n\n</details>")
    return "\n\n".join(out)


def conclusions_markdown(items) -> str:
    rows = [[c["item"], c["claim"], f"**{c['verdict']}**", c["evidence"]] for c in items]
    return md_table(["thesis", "claim", "verdict", "deciding numbers"], rows)


DESIGN_NAMES = {
    "counterweight_mass_t": "m_c for L = 100000 km (eq. 2.13)", "ribbon_mass_t": "ribbon mass",
    "taper_ratio": "taper ratio A_m / A_0", "tension_geo_kN": "tension at GEO",
    "lower_length_km": "L01 (eq. 2.15)", "upper_length_km": "L02 (eq. 2.16)",
    "geo_altitude_implied_by_L01_km": "R_G - R implied by L01 = 34617 km", "synchronous_radius_km":
    "synchronous radius (mu / Omega^2)^(1/3)", "counterweight_144000_km_t": "m_c for L = 144000 km (eq. 2.13)",
    "length_for_50t_km": "L for m_c = 50 t (eq. 2.13)", "length_for_1t_km": "L for m_c = 1 t (eq. 2.13)",
    "uniform_cable_length_km": "balance length, uniform cable, no counterweight",
    "first_period_no_station_am_h": "first period, no station (assumed modes)",
    "first_period_no_station_fem_h": "first period, no station (FEM)",
}


def design_markdown(design) -> str:
    """Chapter-2 numbers, the 144,000 km question and the no-station period."""
    rows = []
    for q, name in DESIGN_NAMES.items():
        g = design[design["quantity"] == q]
        if g.empty:
            continue
        cells = [name, _f(g["published"].iloc[0], "{:g}"), g["unit"].iloc[0]]
        for preset in PRESETS:
            r = g[g["preset"] == preset]
            cells += [_f(r["ours"].iloc[0], "{:.5g}"), _f(r["deviation_pct"].iloc[0], "{:+.2f}")] if len(r) \
                else ["—", "—"]
        rows.append(cells + [g["note"].iloc[0]])
    table = md_table(["quantity", "published", "unit", "thesis preset", "dev. %", "consistent preset", "dev. %",
                      "how"], rows)
    c = lambda q: _design(design, "consistent", q)  # noqa: E731
    text = (
        f"**144,000 km.** Eq. 2.13 gives m_c = {c('counterweight_144000_km_t'):.1f} t at L = 144,000 km (consistent"
        f" preset; thesis: about 50 t), and 50 t only at L = {c('length_for_50t_km'):.0f} km. Eq. 2.13 has no "
        "finite zero: its numerator is proportional to exp F(L0) > 0 and its denominator is positive once "
        "R + L > R_G, so m_c falls monotonically and reaches 0 only as L -> infinity (1 t at "
        f"L = {c('length_for_1t_km'):.0f} km). Pearson's 144,000 km is a different design: a cable of uniform cross-"
        "section, rigid (strain-free), with a free top, balances when the integral of Omega^2 r - mu / r^2 over "
        f"its length vanishes, at L = {c('uniform_cable_length_km'):.0f} km here. For a constant-stress taper the "
        "top tension sigma A(L) never vanishes, so some counterweight is always needed. "
        f"**Without a station** the first longitudinal period is {c('first_period_no_station_fem_h'):.3f} h (FEM) "
        f"and {c('first_period_no_station_am_h'):.3f} h (assumed modes), against Pearson's and Cohen & Misra's "
        f"{pub.FIRST_PERIOD_NO_STATION_H:g} h.")
    return table + "\n\n" + text


def printed_markdown(forensic: pd.DataFrame) -> str:
    """Section on the printed equations: which reading of section 3.3 gives the published numbers."""
    if forensic is None or forensic.empty:
        return "_Not computed (rule `compute_printed_variant`)._"
    hyps = list(dict.fromkeys(forensic["hypothesis"]))
    rows = []
    for (quantity, case), grp in forensic.groupby(["quantity", "case"], sort=False):
        vals = grp.set_index("hypothesis")["value"]
        pub_v = float(grp["published"].iloc[0])
        cells = []
        for h in hyps:
            v = float(vals.get(h, float("nan")))
            cells.append(f"{_f(v)} ({_dev(v, pub_v):+.1f} %)" if math.isfinite(v) else "—")
        rows.append([case, quantity, _f(pub_v)] + cells)
    lit = forensic[forensic["hypothesis"] == hyps[1]]
    ref = forensic[forensic["hypothesis"] == hyps[0]]

    def rms(df, quantity):
        d = df[df["quantity"] == quantity]
        return float(np.sqrt(np.mean((100 * (d["value"] / d["published"] - 1)) ** 2)))

    text = (
        "The thesis prints its equations of motion in nondimensional matrix form (3.57-3.86). "
        "`sepipe.printed` types them in term by term, with one switch per typo (docs/printed_equations.md); with "
        "every switch off it is the same system as `sepipe.model` (tested to 1e-13). The printed upper-ribbon "
        "entries use the global index j = N+1..2N inside phi_j(xi_2), (-1)^(j+1) and (j - 1/2); coded as written, "
        "the upper ribbon is described by sin((j - 1/2) pi xi_2) with j = N+1..2N, i.e. without its N lowest "
        "shapes, and it becomes about (N + 1/2)^2 / (1/2)^2 times stiffer. That single reading reproduces the "
        f"published periods: RMS deviation of T_s from Tables 4.1 and 4.4 {rms(lit, 'T_s dominant (h)'):.1f} % "
        f"against {rms(ref, 'T_s dominant (h)'):.1f} % for the corrected equations. The amplitudes of Table 4.2 "
        "then sit about 1 km high at every mass, a static offset that a 0.1 % change of the counterweight "
        "removes (third column, fitted). Thesis preset, N = 5, 24 h from rest. The same reading is a basis option "
        "of the energy-derived model (`model.upper_basis=printed_index`, preset `thesis_printed`; both "
        "implementations agree to 1e-12 on the period), and the pipeline writes all thesis tables for it to "
        "`data/tables/thesis_printed/`.\n\n")
    return text + md_table(["case", "quantity", "published"] + hyps, rows)


def balance_markdown(bal: pd.DataFrame | None) -> str:
    """Section on the climber balance (sepipe.climber_balance): elastic increment vs the rigid formulas."""
    if bal is None or bal.empty:
        return "_Not computed (rule `compute_climber_balance`)._"
    lower = bal[bal["on"] == "lower ribbon"]
    rel = 100 * (bal["ratio_eq_4_5"] / bal["ratio_elastic"] - 1)
    peak = lower.loc[lower["ratio_elastic"].idxmax()]
    picks = bal[bal["position_km"].isin([2000.0, 6000.0, 10000.0, 20000.0, 30000.0, 40000.0, 60000.0, 90000.0])]
    rows = [[_f(r["position_km"], "{:.0f}"), _f(r["altitude_km"], "{:.0f}"), r["on"],
             _f(r["station_shift_per_tonne_km"], "{:+.3f}"), _f(r["ratio_elastic"]), _f(r["ratio_eq_4_5"]),
             _f(r["ratio_eq_4_6_printed"])] for _, r in picks.iterrows()]
    text = (
        "Thesis 4.6 sizes the counterweight increment that balances a climber by a rigid force balance (eq. 4.5, "
        "printed as 4.6 without a square) and plots it (Fig. 4.13) for a climber below GEO; its future work asks for "
        "the climber above GEO. `sepipe.climber_balance` asks the elastic model instead: which increment keeps the "
        "station at its climber-free equilibrium? (Consistent preset, static solutions of the 500-element FEM, the "
        "climber anywhere on the ribbon.) On the upper ribbon the rigid balance is close: it differs from the elastic answer by "
        f"{rel[bal['on'] == 'upper ribbon'].abs().max():.1f} % at most. On the lower ribbon it is not: the ribbon is "
        "anchored at the ground, which carries part of the climber's weight, so the station needs less. The rigid "
        f"balance overestimates by up to {rel[bal['on'] == 'lower ribbon'].max():.0f} % (near the ground); the "
        f"elastic increment peaks at {_f(peak['ratio_elastic'], '{:.2f}')} m_e for a climber at "
        f"{peak['altitude_km']:.0f} km altitude. The printed eq. 4.6 is "
        f"{'below' if (lower['ratio_eq_4_6_printed'] < lower['ratio_elastic']).all() else 'not always below'} the "
        "elastic answer on the lower ribbon.\n\n")
    return (text + md_table(["d_e (km, unstretched)", "altitude (km)", "on", "station shift (km per t of climber)",
                              "Delta m_c / m_e elastic", "eq. 4.5 solved", "eq. 4.6 printed"], rows)
            + "\n\n![climber balance](figures/climber_balance.png)")


def build_report(cat, sens, attr, design, linear, figure_paths=(), own_figures=(), meta=None,
                 forensic=None, balance=None) -> str:
    """The whole ``REPRODUCTION.md`` as a string."""
    tab = thesis_tables(cat)
    conv = convergence_table(cat, linear)
    verdict = convergence_verdict(conv)
    concl = conclusions(cat, sens, design, verdict)
    meta = meta or {}
    head = (
        "# Reproduction report: Longitudinal Oscillations of the Space Elevator Ribbon\n\n"
        "Generated by the Snakemake rule `make_report` (`workflow/scripts/make_report.py`, `sepipe.report`); "
        "do not edit by hand. Inputs: the pipeline's runs `data/runs/{preset}/{case}/*.nc`, their periods and "
        "amplitudes `data/metrics/{preset}/{case}.csv` (rule `extract_metrics`, `sepipe.metrics`) and "
        "`data/report/*.csv` (rules `compute_sensitivity`, `compute_printed_variant`). "
        f"sepipe {meta.get('version', '?')}, commit `{meta.get('commit', 'unknown')}`.\n\n"
        "Presets: **thesis** = the printed numbers (R_G = 42164 km, g = 9.81 m/s^2, L01 = 34617 km, L02 = 62001 km,"
        " m_c = 330 t, Omega = 2 pi / 24 h); **consistent** = R_G, g, L01, L02, m_c derived (eqs. 2.13-2.16). "
        "Amplitude = half peak-to-peak (km); T dominant = period of the best-fit sinusoid over the 24 h window; "
        "T_1 = first linear mode about the static equilibrium. Deviation = 100 (ours / published - 1) %. "
        "'—' = not applicable (no oscillation: the consistent preset from rest stays at its exact equilibrium).")
    parts = [
        head,
        "## Verdicts on the thesis' conclusions (section 5.1)\n\n" + conclusions_markdown(concl),
        "## Tables 4.1-4.4\n\n" + tables_markdown(tab),
        "## Figures 4.1-4.14\n\nThe thesis text carries no images; its caption and paragraph numbers are set beside "
        "ours from the same runs as the tables.\n\n" + figures_markdown(cat, design, figure_paths, own_figures),
        "## Where the published numbers come from: the printed equations\n\n" + printed_markdown(forensic),
        "## Why the thesis' station oscillates when started from rest\n\n" + cause_markdown(sens, attr, design),
        "## Sensitivity of the thesis baseline (one change at a time)\n\n" + sensitivity_markdown(sens, attr, design),
        "## Convergence: 'the system converges by N = 5'\n\n" + convergence_markdown(conv, verdict, linear),
        "## Chapter-2 numbers\n\n" + design_markdown(design),
        "## Beyond the thesis: balancing a climber anywhere on the ribbon\n\n" + balance_markdown(balance),
        "## Regenerating\n\n`.venv/bin/snakemake -j2 report/REPRODUCTION.md` reruns what changed. The CI check "
        "`tests/test_report.py` rebuilds these tables on a reduced grid and compares them with "
        "`data/reference/report_*.csv`; after an intended physics change: "
        "`.venv/bin/python -m sepipe.report --write-reference`.",
    ]
    return "\n\n".join(parts) + "\n"


# ----------------------------------------------------------------------------------------------- figures
def plot_station_mass(tab: pd.DataFrame, path) -> Path:
    """Table 4.1 / 4.2: published vs ours (both presets) against m_s."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4), constrained_layout=True)
    for ax, (table, qty, ylabel) in zip(axes, (("4.1", "T_1 linear (h)", "period (h)"),
                                               ("4.2", "A_s (km)", "station amplitude (km)"))):
        t = tab[(tab["table"] == table) & (tab["quantity"] == qty)]
        ms = [float(r.split("=")[1].split()[0]) for r in t[t["preset"] == "thesis"]["row"]]
        ax.plot(ms, t[t["preset"] == "thesis"]["published"], "ko-", label="thesis (published)")
        for preset, style in (("thesis", "s--"), ("consistent", "^:")):
            g = t[t["preset"] == preset]
            ax.plot([float(r.split("=")[1].split()[0]) for r in g["row"]], g["ours"], style, label=f"ours, {preset}")
        if table == "4.1":
            g = tab[(tab["table"] == "4.1") & (tab["quantity"] == "T_s dominant (h)") & (tab["preset"] == "thesis")]
            ax.plot([float(r.split("=")[1].split()[0]) for r in g["row"]], g["ours"], "x", label="ours, thesis, dominant")
        ax.set_xlabel("station mass m_s (t)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_convergence(conv: pd.DataFrame, path) -> Path:
    """First linear period vs N (assumed modes) with the FEM reference, both presets (:func:`convergence_table`)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 3.4), constrained_layout=True)
    for preset, style in (("thesis", "o-"), ("consistent", "^-")):
        t = conv[conv["preset"] == preset] if not conv.empty else conv
        if t.empty:
            continue
        c = t[t["source"] == "assumed_modes_simulated"]
        ax.plot(c["resolution"], c["first_mode_period_h"], style, ms=3, label=f"assumed modes, {preset}")
        r = cv.reference_row(t, "first_mode_period_h")
        if r is not None:
            ax.axhline(r["first_mode_period_h"], ls="--", lw=0.8, label=f"{_fem_name(r)}, {preset}")
    ax.axvline(pub.CONVERGED_N, color="k", lw=0.5)
    ax.set_xlabel("N (modes per ribbon segment)")
    ax.set_ylabel("first linear period T_1 (h)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# ------------------------------------------------------------------------------- reduced grid (CI check)
REDUCED = {
    "extra": ["model.n_modes=3", "sim.duration_h=12"],
    "members": {"station_mass": ["mass_t-50", "mass_t-200", "mass_t-500"],
                "counterweight_mass": ["scale-0.909091", "scale-1.09091"],
                "climber_mass": ["mass_kg-100", "mass_kg-1000"], "station_offset": ["run"],
                "convergence": ["n_modes-1", "n_modes-2", "n_modes-3"], "convergence_fem": ["n_elements-25"]},
    "sensitivity": ["baseline", "day_sidereal", "geo_radius_derived", "offset_static_load", "all_consistent"],
}
# Columns compared with the references, per frame: (key columns, value columns)
COMPARED = {
    "tables": (["table", "preset", "row", "quantity"], ["ours", "deviation_pct"]),
    "convergence": (["preset", "source", "resolution"], ["first_mode_period_h", "station_period_h",
                                                          "station_amplitude_km"]),
    "sensitivity": (["label"], ["station_amplitude_km", "station_min_km", "station_max_km", "station_period_h",
                                "first_mode_period_h", "station_equilibrium_km", "station_equilibrium_above_sync_km",
                                "residual_at_zero_N", "counterweight_mass_t", "upper_amplitude_km",
                                "counterweight_amplitude_km"]),
    "attribution": (["direction", "change"], ["station_equilibrium_km", "counterweight_equilibrium_km",
                                              "counterweight_mass_t", "synchronous_radius_km"]),
    "design": (["preset", "quantity"], ["ours"]),
    "linear": (["preset", "station_mass_t", "method", "n"], ["first_mode_period_h"]),
}


def reduced_inputs(workdir) -> dict:
    """Runs, sensitivity and checks on the reduced grid (:data:`REDUCED`): the frames ``build_report`` takes."""
    from ..analysis import sensitivity as S
    from ..analysis.catalog import catalog_case

    workdir = Path(workdir)
    for preset in PRESETS:
        for case, labels in REDUCED["members"].items():
            catalog_case([f"constants={preset}", f"case={case}", *REDUCED["extra"]], workdir / preset / case,
                         only=labels)
    cat = pd.concat([pd.read_csv(workdir / p / c / "catalog.csv") for p in PRESETS for c in REDUCED["members"]],
                    ignore_index=True)
    items = [it for it in S.ITEMS if it[0] in REDUCED["sensitivity"]]
    return {"cat": cat, "sens": S.sensitivity_table(items, extra=REDUCED["extra"]),
            "attr": S.attribution_table(extra=REDUCED["extra"][:1]),
            "design": S.design_table(n_elements=50, n_modes=5),
            "linear": S.linear_periods(station_masses=(200.0,), n_modes=(3,), n_elements=(50,))}


def reduced_frames(inputs: dict) -> dict:
    """The frames that are compared with ``data/reference/report_<name>.csv``."""
    return {"tables": thesis_tables(inputs["cat"]), "convergence": convergence_table(inputs["cat"], inputs["linear"]),
            "sensitivity": inputs["sens"], "attribution": inputs["attr"], "design": inputs["design"],
            "linear": inputs["linear"]}


def compare(name: str, new: pd.DataFrame, ref: pd.DataFrame, rtol: float, atol: float) -> list[str]:
    """Mismatches of frame ``name`` against its reference: missing rows and values outside rtol / atol."""
    keys, values = COMPARED[name]
    a = new.set_index(keys)[values]
    b = ref.set_index(keys)[values]
    problems = [f"{name}: row {k} missing" for k in b.index.difference(a.index)]
    problems += [f"{name}: row {k} not in the reference" for k in a.index.difference(b.index)]
    common = b.index.intersection(a.index)
    for col in values:
        x, y = a.loc[common, col].to_numpy(float), b.loc[common, col].to_numpy(float)
        bad = ~np.isclose(x, y, rtol=rtol, atol=atol, equal_nan=True)
        problems += [f"{name}: {k} {col} = {xv!r}, reference {yv!r}" for k, xv, yv in
                     zip(common[bad], x[bad], y[bad])]
    return problems


def write_reference(frames: dict, folder=REFERENCE_DIR) -> list[Path]:
    """Write ``report_<name>.csv`` for every frame (only the compared columns)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, df in frames.items():
        keys, values = COMPARED[name]
        path = folder / f"report_{name}.csv"
        df[keys + values].to_csv(path, index=False, float_format="%.12g")
        paths.append(path)
    return paths


def read_reference(name: str, folder=REFERENCE_DIR) -> pd.DataFrame:
    return pd.read_csv(Path(folder) / f"report_{name}.csv", dtype={"table": str})


def main(argv=None) -> int:
    """``python -m sepipe.report --write-reference``: recompute the reduced grid and overwrite the references."""
    import tempfile

    ap = argparse.ArgumentParser(prog="python -m sepipe.report", description=main.__doc__)
    ap.add_argument("--write-reference", action="store_true", help="overwrite data/reference/report_*.csv")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        frames = reduced_frames(reduced_inputs(tmp))
    if args.write_reference:
        for p in write_reference(frames):
            print(p)
        return 0
    problems = [m for name, df in frames.items() for m in compare(name, df, read_reference(name), 1e-6, 1e-5)]
    print("\n".join(problems) or "reduced grid matches the references")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
