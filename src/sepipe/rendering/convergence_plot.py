"""The convergence figure: both assumed-modes bases over N against the FEM (:mod:`sepipe.analysis.convergence`).

One function, two layouts of the same table (:func:`sepipe.analysis.convergence.convergence_table`, with a
``preset`` column for the report's form, :func:`sepipe.analysis.verdicts.convergence_table`):

* the pipeline's figure of one preset (rule ``plot_convergence``, ``figures/{preset}/convergence.png``): the
  relative error of the first three linear periods and of the station amplitude over N, log axis, for each
  basis and for the FEM with as many elements per segment;
* the report's summary (``compact=True``, ``report/figures/convergence.png``): the first period's relative
  error over N of both bases' simulated runs for every preset, the thesis' N = 5 marked.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.ticker import MaxNLocator

from ..analysis import convergence as cv
from ..analysis import published as pub
from .labels import SOURCE_NAMES
from .style import figure

__all__ = ["convergence_figure"]

_PANELS = (("first_mode_period_h", "first period T_1"), ("second_mode_period_h", "second period T_2"),
           ("third_mode_period_h", "third period T_3"), ("station_amplitude_km", "station amplitude A_s (24 h)"))
_SERIES = {  # quantity kind -> (source, line style) drawn in its panel
    "period": [(cv.linear_source("sine"), "o-"), (cv.linear_source("legendre"), "s-"),
               (cv.linear_source("legendre_log"), "^-"), ("fem_linear_modes", "k.:")],
    "amplitude": [(cv.SIMULATED["sine"], "o-"), (cv.SIMULATED["legendre"], "s-")],
}
_FLOOR = 1e-12  # relative errors below this (round-off of the reference) are drawn at it


def convergence_figure(table: pd.DataFrame, preset: str | None = None, *, compact: bool = False,
                       presets=("thesis", "consistent")):
    """The convergence study as a figure.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows of :func:`sepipe.analysis.convergence.convergence_table` (columns ``source``, ``resolution``, the
        quantities and their ``gap_*_pct``); for ``compact`` also ``preset``.
    preset : str, optional
        The preset named in the title (full layout).
    compact : bool
        The report's one-panel summary of every preset of ``presets`` instead of the four-panel figure.
    presets : sequence of str
        Presets drawn by the compact layout.

    Returns
    -------
    matplotlib.figure.Figure
    """
    return _summary(table, presets) if compact else _full(table, preset)


def _error(rows: pd.DataFrame, q: str) -> tuple[np.ndarray, np.ndarray]:
    """(N, |relative error|) of ``rows`` in ``q`` against the table's FEM reference, NaN rows dropped."""
    rows = rows[rows[f"gap_{q}_pct"].notna() & (rows["resolution"] <= 20)]
    return rows["resolution"].to_numpy(float), np.maximum(np.abs(rows[f"gap_{q}_pct"].to_numpy(float)) / 100, _FLOOR)


def _short_reference(ref) -> str:
    """The FEM reference of a panel in a few words (the legend of :func:`~.labels.fem_name` is too long)."""
    if ref is None:
        return "none"
    n = int(ref["resolution"])
    return {"fem_extrapolated": f"FEM extrapolated to h -> 0 from {n} elements",
            "fem_linear_modes": f"FEM linear modes, {n} elements"}.get(ref["source"], f"FEM simulated, {n} elements")


def _axis(ax, ylabel: str) -> None:
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.axvline(pub.CONVERGED_N, color="0.5", lw=0.6)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", alpha=0.3)


def _full(table: pd.DataFrame, preset: str | None):
    """Relative error of T_1, T_2, T_3 and A_s over N (= elements per segment for the FEM)."""
    fig, axes = figure(2, 2, figsize=(9.0, 6.4))
    for ax, (q, label) in zip(axes.ravel(), _PANELS):
        kind = "amplitude" if q == "station_amplitude_km" else "period"
        drawn = 0
        for source, style in _SERIES[kind]:
            n, err = _error(table[table["source"] == source], q)
            if n.size:
                ax.plot(n, err, style, ms=3, lw=1.0, label=SOURCE_NAMES[source])
                drawn += 1
        ref = cv.reference_row(table, q)
        _axis(ax, f"|relative error| of {label}")
        ax.set_xlim(0.5, 20.5)
        ax.set_title(f"reference: {_short_reference(ref)}", fontsize=8)
        if drawn:
            ax.legend(fontsize=7, loc="lower left")
        else:
            ax.text(0.5, 0.5, "no motion (the station is at rest)", ha="center", transform=ax.transAxes, fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("N, functions (FEM: elements) per ribbon segment")
    fig.suptitle(f"Convergence in N, m_s = 200 t from rest ({preset} preset); "
                 f"thesis 4.1: converges by N = {pub.CONVERGED_N}", fontsize=9.5)
    return fig


def _summary(conv: pd.DataFrame, presets):
    """Relative error of the first period over N, both bases, every preset."""
    fig, ax = figure(figsize=(5.5, 3.6))
    for preset, marker in zip(presets, ("-", "--", ":", "-.")):
        t = conv[conv["preset"] == preset] if not conv.empty else conv
        for source, symbol in ((cv.SIMULATED["sine"], "o"), (cv.SIMULATED["legendre"], "s")):
            n, err = _error(t[t["source"] == source], "first_mode_period_h")
            if n.size:
                ax.plot(n, err, symbol + marker, ms=3, lw=0.9, label=f"{SOURCE_NAMES[source]}, {preset}")
    _axis(ax, "|relative error| of T_1")
    ax.set_xlabel("N (functions per ribbon segment)")
    ax.legend(fontsize=6.5)
    return fig
