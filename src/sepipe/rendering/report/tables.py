"""Report sections "Tables 4.1-4.4" and "Chapter-2 numbers": published beside both presets, with deviations."""
from __future__ import annotations

import pandas as pd

from ...analysis import published as pub
from ...analysis.verdicts import PRESETS, design_value
from ..markdown import NOT_APPLICABLE, fmt, md_table
from .prose import fill

__all__ = ["DESIGN_NAMES", "design_markdown", "tables_markdown"]

T = "tables"
THESIS_TABLES = ("4.1", "4.2", "4.3", "4.4")
# the design checks shown (sepipe.analysis.sensitivity.design_table quantities) -> their row label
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
    "first_period_station_200t_fem_h": "first period, m_s = 200 t (FEM)",
}
# quantities of the design text (templates/tables.md, block "design"), consistent preset
DESIGN_TEXT_QUANTITIES = ("counterweight_144000_km_t", "length_for_50t_km", "length_for_1t_km",
                          "uniform_cable_length_km", "first_period_no_station_fem_h", "first_period_no_station_am_h")


def _by_preset(g: pd.DataFrame, ours: str, deviation: str, presets=PRESETS) -> list[str]:
    """Our value and deviation of each preset (``—`` where the preset has no row)."""
    cells = []
    for preset in presets:
        r = g[g["preset"] == preset]
        cells += [fmt(r["ours"].iloc[0], ours), fmt(r["deviation_pct"].iloc[0], deviation)] if len(r) \
            else [NOT_APPLICABLE, NOT_APPLICABLE]
    return cells


def tables_markdown(tab: pd.DataFrame) -> str:
    """Tables 4.1-4.4: published, thesis preset, consistent preset, deviations side by side.

    Parameters
    ----------
    tab : pandas.DataFrame
        :func:`sepipe.analysis.verdicts.thesis_tables`.

    Returns
    -------
    str
        One ``###`` subsection per table that has rows.
    """
    out = []
    for table in THESIS_TABLES:
        t = tab[tab["table"] == table]
        if t.empty:
            continue
        rows = [[row, qty, fmt(g["published"].iloc[0], "{:g}"), *_by_preset(g, "{:.4g}", "{:+.1f}")]
                for (row, qty), g in t.groupby(["row", "quantity"], sort=False)]
        out.append(f"### {fill(T, f'title.{table}')}\n\n" + md_table(
            ["row", "quantity", "published", "thesis preset", "dev. %", "consistent preset", "dev. %"], rows))
    return "\n\n".join(out)


def design_markdown(design: pd.DataFrame) -> str:
    """Chapter-2 numbers, the 144,000 km question and the no-station period.

    Parameters
    ----------
    design : pandas.DataFrame
        :func:`sepipe.analysis.sensitivity.design_table`.

    Returns
    -------
    str
        The table and the text below it.
    """
    rows = []
    presets = [*PRESETS, *(["earth"] if (design["preset"] == "earth").any() else [])]
    for q, name in DESIGN_NAMES.items():
        g = design[design["quantity"] == q]
        if g.empty:
            continue
        rows.append([name, fmt(g["published"].iloc[0], "{:g}"), g["unit"].iloc[0],
                     *_by_preset(g, "{:.5g}", "{:+.2f}", presets), g["note"].iloc[0]])
    table = md_table(["quantity", "published", "unit",
                      *[h for pr in presets for h in (f"{pr} preset", "dev. %")], "how"], rows)
    numbers = {q: design_value(design, "consistent", q) for q in DESIGN_TEXT_QUANTITIES}
    text = fill(T, "design", **numbers, first_period_no_station_published_h=pub.FIRST_PERIOD_NO_STATION_H)
    return table + "\n\n" + text
