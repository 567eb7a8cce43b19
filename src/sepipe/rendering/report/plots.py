"""The report's own figures (``report/figures/``): Tables 4.1-4.2 against m_s (three presets), the convergence
summary and the climber balance. Each function draws, saves one PNG and returns its path.

They keep matplotlib's PNG metadata (``software_tag``), which they have carried since they were first
committed, so that they stay byte-identical on the same matplotlib.
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from ...analysis.verdicts import thesis_tables
from ..convergence_plot import convergence_figure
from ..style import figure, save

__all__ = ["plot_climber_balance", "plot_convergence", "plot_station_mass", "printed_tables"]

PRINTED = "thesis_printed"  # the preset that reproduces the published periods (docs/printed_equations.md)


def _masses(rows) -> list[float]:
    """m_s (t) of thesis_tables' row labels "m_s = 50 t"."""
    return [float(r.split("=")[1].split()[0]) for r in rows]


def printed_tables(cat: pd.DataFrame) -> pd.DataFrame:
    """:func:`sepipe.analysis.verdicts.thesis_tables` of the ``thesis_printed`` preset's runs in ``cat`` (that
    function covers the thesis and consistent presets), with ``preset`` = ``thesis_printed``; empty without
    such runs."""
    runs = cat[cat["preset"] == PRINTED].assign(preset="thesis")
    tab = thesis_tables(runs) if len(runs) else pd.DataFrame(columns=["table", "preset", "row", "quantity"])
    return tab.assign(preset=PRINTED)


def plot_station_mass(tab: pd.DataFrame, path, cat: pd.DataFrame | None = None) -> Path:
    """Table 4.1 / 4.2: published vs ours (thesis, consistent and, with ``cat``, thesis_printed) against m_s.

    Parameters
    ----------
    tab : pandas.DataFrame
        :func:`sepipe.analysis.verdicts.thesis_tables`.
    path : str or pathlib.Path
        The PNG.
    cat : pandas.DataFrame, optional
        The run catalog: its ``thesis_printed`` runs (the preset that reproduces the published numbers) are
        drawn too (:func:`printed_tables`).

    Returns
    -------
    pathlib.Path
    """
    if cat is not None:
        tab = pd.concat([tab, printed_tables(cat)], ignore_index=True)
    fig, axes = figure(1, 2, figsize=(9, 3.4))
    for ax, (table, qty, ylabel) in zip(axes, (("4.1", "T_1 linear (h)", "period (h)"),
                                               ("4.2", "A_s (km)", "station amplitude (km)"))):
        t = tab[(tab["table"] == table) & (tab["quantity"] == qty)]
        ax.plot(_masses(t[t["preset"] == "thesis"]["row"]), t[t["preset"] == "thesis"]["published"], "ko-",
                label="thesis (published)")
        for preset, style in (("thesis", "s--"), ("consistent", "^:"), (PRINTED, "D-.")):
            g = t[t["preset"] == preset]
            if g.empty:
                continue
            ax.plot(_masses(g["row"]), g["ours"], style, label=f"ours, {preset}")
        if table == "4.1":
            for preset, style in (("thesis", "x"), (PRINTED, "+")):
                g = tab[(tab["table"] == "4.1") & (tab["quantity"] == "T_s dominant (h)") & (tab["preset"] == preset)]
                if len(g):
                    ax.plot(_masses(g["row"]), g["ours"], style, ms=8, label=f"ours, {preset}, dominant")
        ax.set_xlabel("station mass m_s (t)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return save(fig, path, formats=("png",), dpi=110, software_tag=True)[0]


def plot_convergence(conv: pd.DataFrame, path) -> Path:
    """First linear period vs N (assumed modes) with the FEM reference, both presets.

    Parameters
    ----------
    conv : pandas.DataFrame
        :func:`sepipe.analysis.verdicts.convergence_table`.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    return save(convergence_figure(conv, compact=True), path, formats=("png",), dpi=110, software_tag=True)[0]


def plot_climber_balance(df: pd.DataFrame, path) -> Path:
    """Fig. 4.13 extended: the three ratios against the climber's altitude, lower and upper ribbon.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`sepipe.analysis.climber_balance.balance_table`.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, ax = figure(figsize=(8, 4.5), layout=None)
    x = df["altitude_km"] / 1e3
    ax.plot(x, df["ratio_elastic"], "k-", lw=2, label="elastic model: keeps the station in place (E1)")
    ax.plot(x, df["ratio_eq_4_5"], "C0--", label="rigid balance, eq. 4.5 solved")
    ax.plot(x, df["ratio_eq_4_6_printed"], "C3:", label="eq. 4.6 as printed")
    ax.axhline(0, color="0.6", lw=0.8)
    ax.set_xlabel("climber altitude (1000 km)")
    ax.set_ylabel(r"$\Delta m_c / m_e$")
    ax.set_title("Counterweight increment that balances a climber (thesis Fig. 4.13, extended)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return save(fig, path, formats=("png",), dpi=120, software_tag=True)[0]
