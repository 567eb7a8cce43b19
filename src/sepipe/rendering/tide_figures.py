"""Figures of the tides study (issue 22, :mod:`sepipe.analysis.tide_study`), for ``report/STUDIES.md``.

:func:`plot_periods`: the linear planar ribbon's periods against the taper ratio with the tidal lines' periods
as horizontal lines (where a curve meets a line, the mode is in resonance with that tide); :func:`plot_response`:
the steady response at the strongest lines, at the station and the counterweight. Both read the finest
resolution of the taper table and save a PNG (:func:`sepipe.rendering.style.save`).
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..analysis.tide_verdicts import MODES
from .style import figure, save

__all__ = ["plot_periods", "plot_response"]
SHOWN_LINES = ("M2", "S2", "N2", "K1", "O1", "P1", "M3")
RESPONSE = (("out_of_plane", "K1"), ("out_of_plane", "O1"), ("out_of_plane", "P1"), ("along_track", "M2"),
            ("radial", "M2"), ("along_track", "S2"))


def _fine(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["n_modes"] == table["n_modes"].max()]


def plot_periods(table: pd.DataFrame, path) -> Path:
    """Periods (h, log) of the modes of :data:`sepipe.analysis.tide_verdicts.MODES` against the taper ratio."""
    fine = _fine(table)
    modes = fine.groupby("taper_ratio")[[c for c in MODES if c in fine]].first().sort_index()
    lines = fine.groupby("line")["line_period_h"].first()
    fig, ax = figure(1, 1, figsize=(8.0, 5.2))
    for col, name in MODES.items():
        if col in modes:
            ax.plot(modes.index, modes[col], marker="o", ms=3, lw=1.2, label=name)
    for line in SHOWN_LINES:
        if line in lines:
            ax.axhline(lines[line], color="0.55", lw=0.6, ls="--")
            ax.text(modes.index.max(), lines[line], f" {line}", va="center", fontsize=7, color="0.35")
    ax.axvline(3.0, color="tab:red", lw=0.8, ls=":", label="Pearson's taper ratio 3")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("taper ratio A_m / A_0")
    ax.set_ylabel("period (h)")
    ax.legend(fontsize=7, loc="upper left")
    return save(fig, path)


def plot_response(table: pd.DataFrame, path) -> Path:
    """The steady amplitude (km, log) at the strongest lines against the taper ratio, station and counterweight."""
    fine = _fine(table)
    fig, axes = figure(1, 2, figsize=(10.0, 4.4))
    for ax, point in zip(axes, ("station", "counterweight")):
        sel = fine[fine["point"] == point]
        for direction, line in RESPONSE:
            s = sel[(sel["direction"] == direction) & (sel["line"] == line)].sort_values("taper_ratio")
            ax.plot(s["taper_ratio"], s["amplitude_km"], marker="o", ms=3, lw=1.1,
                    label=f"{line}, {direction.replace('_', '-')}")
        ax.axvline(3.0, color="tab:red", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("taper ratio A_m / A_0")
        ax.set_title(point, fontsize=9)
    axes[0].set_ylabel("steady amplitude (km)")
    axes[1].legend(fontsize=7)
    return save(fig, path)
