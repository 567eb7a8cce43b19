"""Figures of the planar study (``model.dynamics=planar``, issue 12), for ``report/STUDIES.md``.

Each function draws one PNG from run datasets (:mod:`sepipe.pipeline.planar_run`: time in h, libration in
degrees), the run catalog (:mod:`sepipe.analysis.planar_metrics`' columns) or the period table
(:func:`sepipe.analysis.planar_study.period_table`), saves it with :func:`sepipe.rendering.style.save` and
returns its path. A missing case leaves its panel empty with a note.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .style import figure, save

__all__ = ["plot_libration", "plot_residual", "plot_periods"]


def _empty(ax, note: str) -> None:
    ax.text(0.5, 0.5, note, ha="center", va="center", transform=ax.transAxes, color="0.4")


def plot_libration(datasets, labels, path) -> Path:
    """Station and counterweight libration (deg) against time for a few climbs, arrival marked."""
    fig, axes = figure(2, 1, figsize=(8.0, 6.4))
    for ds, label in zip(datasets, labels):
        t = ds["time"].values
        line, = axes[0].plot(t, ds["libration_station"].values, lw=1.1, label=label)
        axes[1].plot(t, ds["libration_counterweight"].values, lw=1.1, color=line.get_color())
        pos = ds["climber_position"].values[-1]
        arrived = np.nonzero(np.isclose(pos, pos[-1]) & (np.arange(pos.size) > 0))[0]
        if arrived.size:
            for ax in axes:
                ax.axvline(t[arrived[0]], color=line.get_color(), lw=0.6, ls=":")
    if not datasets:
        _empty(axes[0], "not computed: no planar transit run")
    axes[0].set_ylabel("station libration (deg, + east)")
    axes[1].set_ylabel("counterweight libration (deg)")
    axes[1].set_xlabel("time (h)")
    axes[0].set_title("Libration during and after a ground-to-station climb (dotted: arrival)")
    if datasets:
        axes[0].legend(fontsize=8, ncol=3)
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.axhline(0.0, color="0.3", lw=0.6)
    return save(fig, Path(path), formats=("png",))[0]


def plot_residual(cat: pd.DataFrame, path) -> Path:
    """Residual pendulum libration after the arrival: against the transit time over the pendulum period
    (planar_transit_time), the climber mass (planar_transit_mass) and the second climber's departure delay
    over the pendulum period (planar_pair)."""
    fig, axes = figure(1, 3, figsize=(11.0, 3.8))
    panels = (("planar_transit_time", "transit_end_h", "transit time / pendulum period", True),
              ("planar_transit_mass", "climber_mass_kg", "climber mass (t)", False),
              ("planar_pair", "climber_spacing_h", "second departure / pendulum period", True))
    for ax, (case, col, xlabel, per_period) in zip(axes, panels):
        df = cat[cat["case"] == case].copy()
        if df.empty:
            _empty(ax, f"not computed: case {case}")
        else:
            x = df[col] / df["pendulum_period_h"] if per_period else df[col] / 1e3
            if case == "planar_transit_time":  # the trip's duration, not its end time
                x = (df["transit_end_h"] - df["climber_depart_h"]) / df["pendulum_period_h"]
            order = np.argsort(x.values)
            ax.plot(x.values[order], df["libration_residual_pendulum_deg"].values[order], "o-", label="station")
            ax.plot(x.values[order], df["libration_residual_pendulum_counterweight_deg"].values[order], "s--",
                    label="counterweight")
            ax.legend(fontsize=8)
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("residual pendulum libration (deg)")
    fig.suptitle("Free libration left after the last arrival (pendulum mode, modal projection)")
    return save(fig, Path(path), formats=("png",))[0]


def plot_periods(periods: pd.DataFrame, path) -> Path:
    """In-plane and out-of-plane periods against the station mass and the counterweight scale."""
    fig, axes = figure(1, 2, figsize=(11.0, 4.0))
    curves = (("pendulum_period_h", "pendulum (in-plane)", "o-"),
              ("rigid_pendulum_period_h", "rigid-body estimate (P9)", "--"),
              ("lateral_no_coriolis_period_h", "lateral, no Coriolis", ":"),
              ("out_of_plane_pendulum_period_h", "out-of-plane pendulum", "s-"),
              ("longitudinal_period_h", "first longitudinal (planar)", "^-"),
              ("longitudinal_model_period_h", "first longitudinal (radial-only model)", "v:"))
    for ax, (param, xlabel) in zip(axes, (("station_mass_t", "station mass (t)"),
                                          ("counterweight_scale", "counterweight / design value (eq. 2.13)"))):
        df = periods[periods["parameter"] == param].sort_values("value")
        if df.empty:
            _empty(ax, f"not computed: {param}")
            continue
        for col, label, style in curves:
            ax.plot(df["value"], df[col], style, label=label, ms=4)
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_xscale("symlog", linthresh=50.0)  # 0 t and 10000 t on one axis
    station = periods.loc[periods["parameter"] == "station_mass_t", "value"]
    if not station.empty:
        axes[0].set_xlim(0.0, 1.5 * station.max())
    axes[0].set_ylabel("period (h)")
    axes[0].legend(fontsize=7)
    fig.suptitle("Planar periods against the station and counterweight masses")
    return save(fig, Path(path), formats=("png",))[0]
