"""The convergence figure: assumed modes over N against the FEM reference (:mod:`sepipe.analysis.convergence`).

One function, two layouts of the same table (:func:`sepipe.analysis.convergence.convergence_table`, with a
``preset`` column for the report's form, :func:`sepipe.analysis.verdicts.convergence_table`):

* the pipeline's figure of one preset (rule ``plot_convergence``, ``figures/{preset}/convergence.png``): first
  linear period and station amplitude over N with every FEM series' finest value, and the change from N-1 to N;
* the report's summary (``compact=True``, ``report/figures/convergence.png``): the first linear period over N of
  every preset against its finest FEM reference, the thesis' N = 5 marked.
"""
from __future__ import annotations

import pandas as pd

from ..analysis import convergence as cv
from ..analysis import published as pub
from .labels import fem_name
from .style import column, figure

__all__ = ["convergence_figure"]

AM = "assumed_modes_simulated"
_QUANTITIES = (("first_mode_period_h", "first linear period (h)"),
               ("station_amplitude_km", "station amplitude A_s (km)"))


def convergence_figure(table: pd.DataFrame, preset: str | None = None, *, compact: bool = False,
                       presets=("thesis", "consistent")):
    """The convergence study as a figure.

    Parameters
    ----------
    table : pandas.DataFrame
        Rows of :func:`sepipe.analysis.convergence.convergence_table` (columns ``source``, ``resolution``, the
        quantities and their ``change_*_pct``); for ``compact`` also ``preset``.
    preset : str, optional
        The preset named in the title (full layout).
    compact : bool
        The report's one-panel summary of every preset of ``presets`` instead of the three-panel figure.
    presets : sequence of str
        Presets drawn by the compact layout, in this order: the first with circles, the second with triangles.

    Returns
    -------
    matplotlib.figure.Figure
    """
    return _summary(table, presets) if compact else _full(table, preset)


def _full(table: pd.DataFrame, preset: str | None):
    """First period, station amplitude and their change vs N-1 for the assumed modes, FEM as reference."""
    fig, axes = column(3, height=2.8)
    am = table[table["source"] == AM]
    fe = table[table["source"] == "fem_simulated"]
    fm = table[table["source"] == "fem_linear_modes"]
    for ax, (q, label) in zip(axes[:2], _QUANTITIES):
        ax.plot(am["resolution"], am[q], "o-", ms=3, lw=1.0, label="assumed modes (simulated)")
        for sub, style, name in ((fe, ":", "FEM simulated"), (fm, "--", "FEM linear modes")):
            sub = sub[sub[q].notna()]
            if len(sub):
                last = sub.iloc[-1]
                ax.axhline(last[q], ls=style, color="k", lw=0.8,
                           label=f"{name}, {int(last['resolution'])} elements: {last[q]:.4g}")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    ax = axes[2]
    for q, label in (*_QUANTITIES, ("station_period_h", "station period T_s")):
        ch = am[f"change_{q}_pct"]
        if ch.notna().any():
            ax.semilogy(am["resolution"], ch, "o-", ms=3, lw=1.0, label=label)
    ax.axhline(cv.TOL_PCT, color="k", ls="--", lw=0.8, label=f"{cv.TOL_PCT:g} %")
    ax.set_ylabel("change vs N-1 (%)")
    ax.set_xlabel("N, assumed modes per ribbon segment")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle(f"Convergence in N, m_s = 200 t from rest ({preset} preset); "
                 f"thesis 4.1: converges by N = {pub.CONVERGED_N}", fontsize=9.5)
    return fig


def _summary(conv: pd.DataFrame, presets):
    """First linear period vs N (assumed modes) with the finest FEM reference of each preset."""
    fig, ax = figure(figsize=(5.5, 3.4))
    for preset, marker in zip(presets, ("o-", "^-")):
        t = conv[conv["preset"] == preset] if not conv.empty else conv
        if t.empty:
            continue
        c = t[t["source"] == AM]
        ax.plot(c["resolution"], c["first_mode_period_h"], marker, ms=3, label=f"assumed modes, {preset}")
        r = cv.reference_row(t, "first_mode_period_h")
        if r is not None:
            ax.axhline(r["first_mode_period_h"], ls="--", lw=0.8,
                       label=f"{fem_name(r['source'], r['resolution'])}, {preset}")
    ax.axvline(pub.CONVERGED_N, color="k", lw=0.5)
    ax.set_xlabel("N (modes per ribbon segment)")
    ax.set_ylabel("first linear period T_1 (h)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return fig
