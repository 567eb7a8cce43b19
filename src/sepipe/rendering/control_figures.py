"""Figures of the oscillation-control study (``control.actuator=anchor|counterweight``, Edwards' claim), for
``report/STUDIES.md``.

:func:`plot_damping` draws the closed-loop root locus of each actuator against its gain (the table of
:func:`sepipe.analysis.control_locus.locus_table`, with its ``actuator`` column) and marks each actuator's
optimal gain (the per-actuator rows of its ``best`` table); :func:`plot_controlled` draws free and controlled
runs (:mod:`sepipe.pipeline.control_run`: time in h, displacements in km, actuator rate in m/s). Each saves one
PNG with :func:`sepipe.rendering.style.save` and returns its path. :func:`run_settings` and
:func:`with_run_settings` read the settings the run catalog does not carry (the actuator's limits, whether the
gain was the run's own optimum) from the runs' files.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from ..analysis.catalog_rows import ACTUATORS
from ..analysis.catalog_rows import number as _float
from ..analysis.control_metrics import SETTLED_KM, station_oscillation
from ..analysis.control_runs import best_gains  # noqa: F401  (the optimal gains, also for the figures' callers)
from .style import figure, save

__all__ = ["ACTUATORS", "RUN_SETTINGS", "best_gains", "plot_controlled", "plot_damping", "run_limits",
           "run_settings", "with_run_settings"]

LIMIT_KEYS = ("max_stroke_km", "max_rate_m_s", "centering_h")
RUN_SETTINGS = LIMIT_KEYS + ("control_gain_optimal",)  # the columns :func:`with_run_settings` adds
COLORS = {"none": "0.25", "anchor": "C0", "counterweight": "C3"}  # a run's colour by its actuator
OTHER_COLORS = ("C2", "C1", "C4", "C5", "C6", "C8", "C9")
QUIET = 0.01  # the actuator panels end once every run's rate stays below this share of its peak (x 1.25)


def run_limits(ds) -> dict:
    """The run's ``control`` settings from its stored config (``max_stroke_km``, ``max_rate_m_s``,
    ``centering_h``); empty if the run does not name them."""
    try:
        control = yaml.safe_load(ds.attrs["config_yaml"]).get("control") or {}
    except (KeyError, AttributeError, TypeError, yaml.YAMLError):
        return {}
    return {k: float(v) for k, v in control.items() if k in LIMIT_KEYS and v is not None}


def run_settings(ds) -> dict:
    """:func:`run_limits` plus ``control_gain_optimal`` (1.0: the run used its own model's optimal gain, 0.0: a
    given gain), for a controlled run; empty for a free one."""
    if str(ds.attrs.get("control_actuator", "none")) in ("none", ""):
        return {}
    out = run_limits(ds)
    if "control_gain_optimal" in ds.attrs:
        out["control_gain_optimal"] = float(ds.attrs["control_gain_optimal"])
    return out


def with_run_settings(cat: pd.DataFrame, opener=None) -> pd.DataFrame:
    """``cat`` with the columns :data:`RUN_SETTINGS` filled from each controlled run's file (its ``path``), where
    the catalog has no value yet; a file that cannot be read leaves NaN.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog with ``path`` and ``control_actuator``.
    opener : callable, optional
        ``path -> context manager of an xarray.Dataset``; default :func:`xarray.open_dataset` (netCDF4).

    Returns
    -------
    pandas.DataFrame
        A copy of ``cat``.
    """
    import xarray as xr

    out = cat.copy()
    for key in RUN_SETTINGS:
        if key not in out:
            out[key] = np.nan
    if "path" not in out or "control_actuator" not in out:
        return out
    opener = opener or (lambda p: xr.open_dataset(p, engine="netcdf4"))
    for i, row in out.iterrows():
        if str(row["control_actuator"]) in ("none", "nan", "") or row[list(RUN_SETTINGS)].notna().all():
            continue
        try:
            with opener(row["path"]) as ds:
                found = run_settings(ds)
        except (OSError, ValueError, KeyError):
            continue
        for key, value in found.items():
            if not np.isfinite(_float(out.at[i, key])):
                out.at[i, key] = value
    return out



# --- the locus ---------------------------------------------------------------------------------------------
def _branch(locus: pd.DataFrame, mode: int) -> pd.DataFrame:
    rows = locus[(locus["mode"] == mode) & (locus["gain"] > 0)]
    return rows.sort_values("gain")


def plot_damping(locus: pd.DataFrame, best, path) -> Path:
    """Closed-loop damping ratio and decay rate of the first modes against the gain, one column per actuator.

    Top row: the damping ratio zeta (1: overdamped) of each mode in ``locus`` against the gain (log axis);
    bottom row: the decay rate -Re(lambda) (1/h, log axis). The actuator's optimal gain (fastest first-mode
    decay) is marked by a dotted line and, on the first mode, a star; g = 1 (the dashpot matched to the ribbon's
    impedance at the actuator) by a dash-dotted line. An actuator missing from ``locus`` gets a "not computed"
    note in its column.

    Parameters
    ----------
    locus : pandas.DataFrame
        Columns ``actuator``, ``gain``, ``mode``, ``period_h`` (inf: overdamped), ``damping``,
        ``decay_rate_per_h``; the rows of gain 0 (the fixed actuator) cannot be drawn on the log axis and are left
        out. Without an ``actuator`` column nothing is drawn.
    best : pandas.DataFrame or dict or None
        The per-actuator optimal gains (:func:`best_gains`; a missing one is not marked).
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    gains = best_gains(best)
    has = locus is not None and not locus.empty and {"actuator", "gain", "mode", "damping",
                                                     "decay_rate_per_h"} <= set(locus.columns)
    names = list(ACTUATORS) + sorted((set(locus["actuator"].astype(str)) if has else set()) - set(ACTUATORS))
    fig, axes = figure(2, len(names), figsize=(5.0 * len(names), 6.6), squeeze=False)
    for j, name in enumerate(names):
        top, bottom = axes[0, j], axes[1, j]
        top.sharex(bottom)
        if j:
            top.sharey(axes[0, 0])
            bottom.sharey(axes[1, 0])
        rows = locus[locus["actuator"].astype(str) == name] if has else pd.DataFrame()
        modes = sorted(int(m) for m in rows["mode"].unique()) if len(rows) else []
        for m in modes:
            b = _branch(rows, m)
            color, width = f"C{(m - 1) % 10}", 1.8 if m == 1 else 1.1
            top.plot(b["gain"], b["damping"], color=color, lw=width, label=f"mode {m}")
            rate = b["decay_rate_per_h"].where(b["decay_rate_per_h"] > 0)
            bottom.plot(b["gain"], rate, color=color, lw=width, label=f"mode {m}")
        g = gains.get(name, math.nan)
        first = _branch(rows, 1) if modes else pd.DataFrame()
        if np.isfinite(g):
            for ax in (top, bottom):
                ax.axvline(g, color="k", lw=1.0, ls=":", label=f"optimum g* = {g:.3g}" if ax is top else None)
            if isinstance(best, pd.DataFrame) and {"damping", "decay_rate_per_h"} <= set(best.columns):
                row = best[best["actuator"].astype(str) == name].iloc[0]
                top.plot([g], [row["damping"]], marker="*", ms=11, color="k", ls="none")
                if row["decay_rate_per_h"] > 0:
                    bottom.plot([g], [row["decay_rate_per_h"]], marker="*", ms=11, color="k", ls="none")
            elif len(first):
                at = first.iloc[int(np.argmin(np.abs(np.log(first["gain"].values / g))))]
                top.plot([g], [at["damping"]], marker="*", ms=11, color="k", ls="none")
        for ax in (top, bottom):
            ax.axvline(1.0, color="0.5", lw=0.8, ls="-.", label="g = 1 (matched impedance)" if ax is top else None)
            ax.set_xscale("log")
            ax.grid(True, alpha=0.3, which="both")
        if modes:
            bottom.set_yscale("log")
            top.legend(fontsize=8, loc="center left")
        else:
            for ax in (top, bottom):
                ax.text(0.5, 0.5, f"not computed: no locus of the {name}", transform=ax.transAxes, ha="center",
                        color="0.4")
        top.set_ylim(-0.02, 1.05)
        top.set_title(f"{name}: closed-loop modes against its gain", fontsize=10)
        bottom.set_xlabel(f"{name} gain g (-)")
        if j == 0:
            top.set_ylabel("damping ratio zeta (-)\n(1: overdamped)")
            bottom.set_ylabel("decay rate -Re(lambda) (1/h)")
        else:
            top.tick_params(labelleft=False)
            bottom.tick_params(labelleft=False)
    return save(fig, path, formats=("png",), dpi=120)[0]


# --- the runs ----------------------------------------------------------------------------------------------
def _envelope(ds, osc: np.ndarray) -> np.ndarray:
    """Largest |oscillation| over the past first-mode period (the amplitude of
    :func:`sepipe.analysis.control_metrics.control_metrics`), at each sample."""
    t = ds["time"].values
    step = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    period = float(ds["period"].values[0]) if "period" in ds else step
    window = max(round(period / step), 1)
    return pd.Series(osc).rolling(window, min_periods=1).max().to_numpy()


def _colors(datasets) -> list[str]:
    """One colour per run: by its actuator for the first run of each, then the others in turn."""
    seen, spare, out = set(), iter(OTHER_COLORS * 4), []
    for ds in datasets:
        act = str(ds.attrs.get("control_actuator", "none")) if "actuator_displacement" in ds else "none"
        out.append(COLORS[act] if act in COLORS and act not in seen else next(spare))
        seen.add(act)
    return out


def plot_controlled(datasets, labels, path) -> Path:
    """Station oscillation and the actuators' motion against time for free and controlled runs.

    Top: |station oscillation| (km, log axis; thin: each sample, bold: its largest value over the past
    first-mode period): the station's displacement minus its equilibrium for the current actuator position
    (:func:`sepipe.analysis.control_metrics.station_oscillation`), the 1 km level marked. Middle: the actuator's
    displacement (km; the anchor's or the counterweight's tether); bottom: its rate (m/s), with the actuators'
    limits (the runs' ``control.max_stroke_km`` / ``max_rate_m_s``, where all controlled runs share them)
    dashed. Free runs have no actuator motion. Colours: free dark grey, the anchor blue, the counterweight red.

    Parameters
    ----------
    datasets : sequence of xarray.Dataset
        Runs (``time``, ``station_displacement``; controlled: ``station_quasi_static``,
        ``actuator_displacement``, ``actuator_rate``).
    labels : sequence of str
        Legend label of each run, e.g. ``"free"``, ``"anchor, g* = 0.178"``.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, (top, mid, bottom) = figure(3, 1, figsize=(8.0, 8.8), squeeze=True)
    bottom.sharex(mid)
    limits, controlled, lowest, highest, quiet, t_max = [], 0, np.inf, 0.0, 0.0, 0.0
    for ds, label, color in zip(datasets, labels, _colors(datasets)):
        t = ds["time"].values
        osc = np.abs(station_oscillation(ds))
        top.plot(t, np.where(osc > 0, osc, np.nan), color=color, lw=0.5, alpha=0.3)
        envelope = _envelope(ds, osc)
        top.plot(t, envelope, color=color, lw=1.6, label=label)
        lowest = min(lowest, float(np.nanmin(envelope, initial=np.inf)))
        highest = max(highest, float(np.nanmax(envelope, initial=0.0)))
        t_max = max(t_max, float(t[-1]) if t.size else 0.0)
        if "actuator_displacement" in ds:
            rate = np.abs(ds["actuator_rate"].values)
            moving = np.nonzero(rate > QUIET * np.nanmax(rate, initial=0.0))[0]
            quiet = max(quiet, float(t[moving[-1]]) if moving.size else 0.0)
            mid.plot(t, ds["actuator_displacement"].values, color=color, lw=1.0, label=label)
            bottom.plot(t, ds["actuator_rate"].values, color=color, lw=1.0, label=label)
            limits.append(run_limits(ds))
            controlled += 1
    top.axhline(SETTLED_KM, color="0.3", lw=0.8, ls=":", label=f"{SETTLED_KM:g} km")
    top.set_yscale("log")
    if 0.0 < lowest < np.inf:  # the samples' zero crossings would stretch the axis down to nothing
        top.set_ylim(bottom=0.3 * lowest)
    if highest > 0.0:  # room for the legend above the free run
        top.set_ylim(top=highest * (highest / lowest) ** 0.25 if 0.0 < lowest < highest else 10.0 * highest)
    top.set_ylabel("|station oscillation| (km)\nbold: largest over T_1")
    top.set_title("Station oscillation, free and with the actuator paying out in proportion to the tension",
                  fontsize=10)
    for ax, key, unit in ((mid, "max_stroke_km", "km"), (bottom, "max_rate_m_s", "m/s")):
        values = {lim.get(key) for lim in limits}
        if controlled and len(values) == 1 and None not in values:
            value = values.pop()
            for sign in (1.0, -1.0):
                ax.axhline(sign * value, color="k", lw=0.9, ls="--",
                           label=f"limit ±{value:g} {unit}" if sign > 0 else None)
        ax.axhline(0.0, color="0.6", lw=0.6)
        if not controlled:
            ax.text(0.5, 0.5, "no controlled run", transform=ax.transAxes, ha="center", color="0.4")
    mid.set_ylabel("actuator displacement (km)\nanchor / counterweight tether")
    bottom.set_ylabel("actuator rate (m/s)")
    top.set_xlabel("time (h)")
    end = min(t_max, 1.25 * quiet) if controlled and 0.0 < quiet < 0.8 * t_max else t_max
    shown = f"time (h; the actuators' first {end:.0f} h, after which they barely move)" if end < t_max else "time (h)"
    bottom.set_xlabel(shown)
    top.set_xlim(0.0, t_max or None)
    mid.set_xlim(0.0, end or None)
    for ax in (top, mid, bottom):
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="upper right", ncol=2 if ax is top else 1)
    return save(fig, path, formats=("png",), dpi=120)[0]
