"""Figures of the oscillation-control study (``control.actuator=anchor``, Edwards' claim), for
``report/STUDIES.md``.

:func:`plot_damping` draws the closed-loop root locus against the anchor's gain (the table of
:func:`sepipe.analysis.control_locus.locus_table`); :func:`plot_controlled` draws free and controlled runs
(:mod:`sepipe.pipeline.control_run`: time in h, displacements in km, anchor rate in m/s). Each saves one PNG
with :func:`sepipe.rendering.style.save` and returns its path.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from ..analysis.control_metrics import SETTLED_KM, station_oscillation
from .style import figure, save

__all__ = ["plot_controlled", "plot_damping", "run_limits"]


def run_limits(ds) -> dict:
    """The run's ``control`` settings from its stored config (``max_stroke_km``, ``max_rate_m_s``, ...);
    empty if the run does not name them."""
    try:
        control = yaml.safe_load(ds.attrs["config_yaml"]).get("control") or {}
    except (KeyError, AttributeError, TypeError, yaml.YAMLError):
        return {}
    return {k: float(v) for k, v in control.items() if k in ("max_stroke_km", "max_rate_m_s", "centering_h")
            and v is not None}


def _branch(locus: pd.DataFrame, mode: int) -> pd.DataFrame:
    rows = locus[(locus["mode"] == mode) & (locus["gain"] > 0)]
    return rows.sort_values("gain")


def plot_damping(locus: pd.DataFrame, best_gain: float, path) -> Path:
    """Closed-loop damping of the first modes against the anchor's gain, and the first mode's decay and period.

    Top: the damping ratio zeta (1: overdamped) of each mode in ``locus`` against the gain (log axis).
    Bottom: the first mode's decay rate -Re(lambda) (1/h, left) and period (h, right; none where overdamped),
    log axes. The optimal gain (fastest first-mode decay) and g = 1 (a uniform bar's impedance) are marked.

    Parameters
    ----------
    locus : pandas.DataFrame
        Columns ``gain``, ``mode``, ``period_h`` (inf: overdamped), ``damping``, ``decay_rate_per_h``; the row
        of gain 0 (the fixed anchor) cannot be drawn on the log axis and is left out.
    best_gain : float
        The optimal gain (marked; NaN: not marked).
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, (top, bottom) = figure(2, 1, figsize=(8.0, 6.4), squeeze=True)
    top.sharex(bottom)
    modes = sorted(int(m) for m in locus["mode"].unique()) if "mode" in locus else []
    for m in modes:
        b = _branch(locus, m)
        top.plot(b["gain"], b["damping"], color=f"C{(m - 1) % 10}", lw=1.4, label=f"mode {m}")
    top.set_ylabel("damping ratio zeta (-)")
    top.set_ylim(-0.02, 1.05)
    top.set_title("Closed-loop modes against the anchor's gain (zeta = 1: overdamped)", fontsize=10)
    first = _branch(locus, 1) if modes else locus.iloc[:0]
    if not first.empty:
        bottom.plot(first["gain"], first["decay_rate_per_h"], color="C0", lw=1.4, label="mode 1: decay rate")
        bottom.set_yscale("log")
        right = bottom.twinx()
        period = first["period_h"].where(np.isfinite(first["period_h"]))
        right.plot(first["gain"], period, color="C3", lw=1.2, ls="--", label="mode 1: period")
        right.set_yscale("log")
        right.set_ylabel("mode 1 period (h; none: overdamped)", color="C3")
        bottom.plot([], [], color="C3", lw=1.2, ls="--", label="mode 1: period (right axis)")
    bottom.set_ylabel("mode 1 decay rate -Re(lambda) (1/h)", color="C0")
    bottom.set_xlabel("anchor gain g (-)")
    for ax in (top, bottom):
        if np.isfinite(best_gain):
            ax.axvline(best_gain, color="k", lw=1.0, ls=":",
                       label=f"optimum g = {best_gain:.4f}" if ax is top else None)
        ax.axvline(1.0, color="0.5", lw=0.8, ls="-.", label="g = 1 (uniform bar's impedance)" if ax is top else None)
        ax.set_xscale("log")
        ax.grid(True, alpha=0.3, which="both")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="best")
    if not modes:
        top.text(0.5, 0.5, "not computed: no locus", transform=top.transAxes, ha="center", color="0.4")
    return save(fig, path, formats=("png",), dpi=120)[0]


def _envelope(ds, osc: np.ndarray) -> np.ndarray:
    """Largest |oscillation| over the past first-mode period (the amplitude of
    :func:`sepipe.analysis.control_metrics.control_metrics`), at each sample."""
    t = ds["time"].values
    step = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    period = float(ds["period"].values[0]) if "period" in ds else step
    window = max(round(period / step), 1)
    return pd.Series(osc).rolling(window, min_periods=1).max().to_numpy()


def plot_controlled(datasets, labels, path) -> Path:
    """Station oscillation and the anchor's motion against time for free and controlled runs.

    Top: |station oscillation| (km, log axis; thin: each sample, bold: its largest value over the past
    first-mode period): the station's displacement minus its equilibrium for the current anchor position
    (:func:`sepipe.analysis.control_metrics.station_oscillation`), the 1 km level marked. Middle: the
    anchor's displacement (km); bottom: its rate (m/s), with the actuator's assumed limits (the run's
    ``control.max_stroke_km`` / ``max_rate_m_s``) dashed. Free runs have no anchor motion.

    Parameters
    ----------
    datasets : sequence of xarray.Dataset
        Runs (``time``, ``station_displacement``; controlled: ``station_quasi_static``,
        ``actuator_displacement``, ``actuator_rate``).
    labels : sequence of str
        Legend label of each run, e.g. ``"free"``, ``"anchor, g = 0.178"``.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, (top, mid, bottom) = figure(3, 1, figsize=(8.0, 8.4), squeeze=True)
    for ax in (mid, bottom):
        ax.sharex(top)
    limits, controlled, lowest = {}, 0, np.inf
    for i, (ds, label) in enumerate(zip(datasets, labels)):
        color = f"C{i % 10}"
        t = ds["time"].values
        osc = np.abs(station_oscillation(ds))
        top.plot(t, np.where(osc > 0, osc, np.nan), color=color, lw=0.5, alpha=0.35)
        envelope = _envelope(ds, osc)
        top.plot(t, envelope, color=color, lw=1.6, label=label)
        lowest = min(lowest, float(np.nanmin(envelope, initial=np.inf)))
        if "actuator_displacement" in ds:
            mid.plot(t, ds["actuator_displacement"].values, color=color, lw=1.0, label=label)
            bottom.plot(t, ds["actuator_rate"].values, color=color, lw=1.0, label=label)
            limits = limits or run_limits(ds)
            controlled += 1
    top.axhline(SETTLED_KM, color="0.3", lw=0.8, ls=":", label=f"{SETTLED_KM:g} km")
    top.set_yscale("log")
    if 0.0 < lowest < np.inf:  # the samples' zero crossings would stretch the axis down to nothing
        top.set_ylim(bottom=0.3 * lowest)
    top.set_ylabel("|station oscillation| (km)\nbold: largest over T_1")
    top.set_title("Station oscillation, free and with the anchor paid out in proportion to its tension",
                  fontsize=10)
    for ax, key, unit in ((mid, "max_stroke_km", "km"), (bottom, "max_rate_m_s", "m/s")):
        if key in limits and controlled:
            for sign in (1.0, -1.0):
                ax.axhline(sign * limits[key], color="k", lw=0.9, ls="--",
                           label=f"assumed limit ±{limits[key]:g} {unit}" if sign > 0 else None)
        ax.axhline(0.0, color="0.6", lw=0.6)
        if not controlled:
            ax.text(0.5, 0.5, "no controlled run", transform=ax.transAxes, ha="center", color="0.4")
    mid.set_ylabel("anchor displacement (km)")
    bottom.set_ylabel("anchor rate (m/s)")
    bottom.set_xlabel("time (h)")
    for ax in (top, mid, bottom):
        ax.set_xlim(left=0.0)
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="best")
    return save(fig, path, formats=("png",), dpi=120)[0]
