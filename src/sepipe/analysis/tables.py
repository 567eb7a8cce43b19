"""Thesis Tables 4.1-4.4 and the design table: our numbers beside the published ones.

Pure functions: run-catalog DataFrames (one row per run, columns of :mod:`sepipe.analysis.catalog`) in, tables out.
Units are the thesis' (t, kg, km, h); ``deviation_pct`` is 100 (ours / thesis - 1). :data:`CAPTIONS` and
:data:`NOTES` go with each table; :func:`sepipe.rendering.markdown.markdown` writes them as markdown.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from . import published as pub

# Below this half peak-to-peak (km) a run is at rest up to round-off (the consistent preset starts in exact
# equilibrium, ~1e-7 km); the fitted period of round-off noise means nothing and is reported as NaN.
# The one definition of "at rest" for the tables, the convergence study, the figures and the report.
NOISE_KM = 1e-3

CAPTIONS = {
    "table_4_1": "Table 4.1: Period of Space Station Oscillation versus its Mass.",
    "table_4_2": "Table 4.2: Amplitude of Space Station Oscillation (A_s) versus its Mass (m_s).",
    "table_4_3": "Table 4.3: Amplitude of the Space Station Oscillation (A_s) Versus the Mass of the Climber "
                 "(m_e), d_e = 20000 km, m_s = 200 t.",
    "table_4_4": "Table 4.4: Summary of the Results for the Oscillation of Space Station and Counterweight.",
    "design": "Design numbers of chapter 2 (sections 2.2.1-2.2.4).",
}
NOTE_STATION_AMPLITUDE = "A_s: half peak-to-peak of the station displacement u_1H over the run."
NOTE_DOMINANT_PERIOD = ("T_s_h: period of the best-fit sinusoid of u_1H over the run "
                        "(sepipe.analysis.metrics.dominant_period);"
      f" n/a where the station is at rest (A_s < {NOISE_KM:g} km).")
NOTE_LINEAR_PERIOD = "first_mode_period_h: first linear mode about the static equilibrium."
NOTES = {
    "table_4_1": [NOTE_DOMINANT_PERIOD, NOTE_LINEAR_PERIOD],
    "table_4_2": [NOTE_STATION_AMPLITUDE],
    "table_4_3": [NOTE_STATION_AMPLITUDE],
    "table_4_4": [NOTE_DOMINANT_PERIOD, NOTE_LINEAR_PERIOD, NOTE_STATION_AMPLITUDE,
                  "A_c: half peak-to-peak of the counterweight displacement U_c.",
                  "m_c_t: the counterweight simulated (thesis preset: 330 t printed x scale; consistent preset: "
                  "eq. 2.13 x scale)."],
    "design": ["counterweight_mass_t: the mass simulated; counterweight_mass_eq_2_13_t: eq. 2.13 for the "
               "preset's L;", "counterweight_mass_144000km_t: eq. 2.13 with L = 144000 km (thesis 2.2.2: about "
               "50 t)."],
}


def deviation_pct(ours, published):
    """100 (ours / published - 1) (%); NaN where the published value is missing or zero."""
    ours = np.asarray(ours, dtype=float)
    published = np.asarray(published, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = 100.0 * (ours / published - 1.0)
    return np.where(np.isfinite(published) & (published != 0.0), out, np.nan)


def at_rest(amplitude_km):
    """True where the station's half peak-to-peak (km, scalar or array) is below :data:`NOISE_KM`."""
    return np.asarray(amplitude_km, dtype=float) < NOISE_KM


def unless_at_rest(value, amplitude_km):
    """``value`` (a fitted period, an amplitude), NaN where the station is at rest (:func:`at_rest`).

    A Series stays a Series; a scalar gives a float."""
    rest = at_rest(amplitude_km)
    if isinstance(value, pd.Series):
        return value.mask(rest)
    out = np.where(rest, np.nan, np.asarray(value, dtype=float))
    return float(out) if out.ndim == 0 else out


def station_period(df: pd.DataFrame) -> pd.Series:
    """``station_period_h`` (dominant sinusoid of u_1H), NaN where the station is at rest (< NOISE_KM)."""
    return unless_at_rest(df["station_period_h"], df["station_amplitude_km"])


def _lookup(mapping: Mapping, keys, ndigits: int = 6) -> list[float]:
    """Published value for each key (matched after rounding, so 313.49999 finds 313.5), NaN if absent."""
    table = {round(float(k), ndigits): v for k, v in mapping.items()}
    return [table.get(round(float(k), ndigits), math.nan) for k in keys]


def table_4_1(station_mass: pd.DataFrame) -> pd.DataFrame:
    """T_s versus m_s: thesis, ours (dominant period of u_1H) and our first linear mode (h)."""
    df = station_mass.sort_values("station_mass_t")
    thesis = _lookup(pub.TABLE_4_1_PERIOD_H, df["station_mass_t"])
    ours = station_period(df).to_numpy()
    mode1 = df["first_mode_period_h"].to_numpy()
    return pd.DataFrame({
        "m_s_t": df["station_mass_t"].to_numpy(),
        "T_s_thesis_h": thesis,
        "T_s_h": ours,
        "T_s_deviation_pct": deviation_pct(ours, thesis),
        "first_mode_period_h": mode1,
        "first_mode_deviation_pct": deviation_pct(mode1, thesis),
    })


def table_4_2(station_mass: pd.DataFrame) -> pd.DataFrame:
    """A_s versus m_s: thesis and ours (half peak-to-peak of u_1H, km)."""
    df = station_mass.sort_values("station_mass_t")
    thesis = _lookup(pub.TABLE_4_2_AMPLITUDE_KM, df["station_mass_t"])
    ours = df["station_amplitude_km"].to_numpy()
    return pd.DataFrame({
        "m_s_t": df["station_mass_t"].to_numpy(),
        "A_s_thesis_km": thesis,
        "A_s_km": ours,
        "A_s_deviation_pct": deviation_pct(ours, thesis),
    })


def table_4_3(climber_mass: pd.DataFrame) -> pd.DataFrame:
    """A_s versus the climber mass m_e at d_e = 20000 km, m_s = 200 t: thesis and ours (km)."""
    df = climber_mass.sort_values("climber_mass_kg")
    thesis = _lookup(pub.TABLE_4_3_AMPLITUDE_KM, df["climber_mass_kg"])
    ours = df["station_amplitude_km"].to_numpy()
    return pd.DataFrame({
        "m_e_kg": df["climber_mass_kg"].to_numpy(),
        "d_e_km": df["climber_position_km"].to_numpy(),
        "A_s_thesis_km": thesis,
        "A_s_km": ours,
        "A_s_deviation_pct": deviation_pct(ours, thesis),
    })


def thesis_counterweight_t(scale) -> np.ndarray:
    """The thesis' m_c (t) for a counterweight scale: scale x 330 t, rounded to 0.1 t as printed."""
    return np.round(np.asarray(scale, dtype=float) * pub.NOMINAL_COUNTERWEIGHT_T, 1)


def table_4_4(station_mass: pd.DataFrame, counterweight_mass: pd.DataFrame) -> pd.DataFrame:
    """Summary: m_c, m_s, T_s, A_s, A_c (counterweight U_c), thesis beside ours, thesis row order.

    Station-mass rows first (nominal counterweight), then the counterweight rows (m_s = 200 t) by m_c.
    ``m_c_t`` is the counterweight actually simulated (eq. 2.13 in the consistent preset, 330 t printed);
    ``first_mode_period_h`` is our first linear period beside the dominant one (``T_s_h``).
    """
    sm = station_mass.sort_values("station_mass_t")
    cw = counterweight_mass.sort_values("counterweight_scale")
    sm_rows = pd.DataFrame({
        "m_c_thesis_t": pub.NOMINAL_COUNTERWEIGHT_T,
        "m_c_t": sm["counterweight_mass_t"].to_numpy(),
        "m_s_t": sm["station_mass_t"].to_numpy(),
        "T_s_thesis_h": _lookup(pub.TABLE_4_1_PERIOD_H, sm["station_mass_t"]),
        "T_s_h": station_period(sm).to_numpy(),
        "first_mode_period_h": sm["first_mode_period_h"].to_numpy(),
        "A_s_thesis_km": _lookup(pub.TABLE_4_2_AMPLITUDE_KM, sm["station_mass_t"]),
        "A_s_km": sm["station_amplitude_km"].to_numpy(),
        "A_c_thesis_km": _lookup(pub.TABLE_4_4_CW_AMPLITUDE_KM, sm["station_mass_t"]),
        "A_c_km": sm["counterweight_amplitude_km"].to_numpy(),
    })
    mc = thesis_counterweight_t(cw["counterweight_scale"])
    rows = [pub.COUNTERWEIGHT_ROWS.get(float(m), (math.nan,) * 3) for m in mc]
    cw_rows = pd.DataFrame({
        "m_c_thesis_t": mc,
        "m_c_t": cw["counterweight_mass_t"].to_numpy(),
        "m_s_t": cw["station_mass_t"].to_numpy(),
        "T_s_thesis_h": [r[0] for r in rows],
        "T_s_h": station_period(cw).to_numpy(),
        "first_mode_period_h": cw["first_mode_period_h"].to_numpy(),
        "A_s_thesis_km": [r[1] for r in rows],
        "A_s_km": cw["station_amplitude_km"].to_numpy(),
        "A_c_thesis_km": [r[2] for r in rows],
        "A_c_km": cw["counterweight_amplitude_km"].to_numpy(),
    })
    return pd.concat([sm_rows, cw_rows], ignore_index=True)


# design-summary key -> (published key in sepipe.analysis.published.DESIGN, unit)
DESIGN_ROWS = {
    "counterweight_mass_t": ("counterweight_mass_t", "t"),
    "counterweight_mass_eq_2_13_t": ("counterweight_mass_t", "t"),
    "counterweight_mass_144000km_t": (None, "t"),
    "ribbon_mass_t": ("ribbon_mass_t", "t"),
    "taper_ratio": ("taper_ratio", "-"),
    "tension_geo_kN": ("tension_geo_kN", "kN"),
    "lower_length_km": ("lower_length_km", "km"),
    "upper_length_km": ("upper_length_km", "km"),
    "total_length_km": (None, "km"),
    "geo_radius_km": (None, "km"),
    "station_reference_radius_km": (None, "km"),
    "density_kg_m3": (None, "kg/m^3"),
}
PUBLISHED_EXTRA = {"counterweight_mass_144000km_t": pub.COUNTERWEIGHT_144000_KM_T}


def design_table(summary: Mapping[str, float]) -> pd.DataFrame:
    """Design numbers (:func:`sepipe.physics.design.summary`, plus ``counterweight_mass_144000km_t`` if given) vs
    the thesis' chapter-2 numbers (:data:`sepipe.analysis.published.DESIGN`)."""
    rows = []
    for key, (pub_key, unit) in DESIGN_ROWS.items():
        if key not in summary:
            continue
        thesis = pub.DESIGN.get(pub_key, math.nan) if pub_key else PUBLISHED_EXTRA.get(key, math.nan)
        rows.append({"quantity": key, "unit": unit, "thesis": float(thesis), "ours": float(summary[key])})
    df = pd.DataFrame(rows)
    df["deviation_pct"] = deviation_pct(df["ours"], df["thesis"])
    return df
