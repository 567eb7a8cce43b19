"""Figures of the moving-climber study (``climber.motion=transit``, thesis 5.2), for ``report/STUDIES.md``.

Each function draws one PNG from run datasets (:mod:`sepipe.pipeline.transit_run`: time in h, positions in km,
stress in Pa) or from the run catalog (thesis units, :mod:`sepipe.analysis.transit_metrics`' columns), saves
it with :func:`sepipe.rendering.style.save` and returns its path.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from matplotlib.colors import TwoSlopeNorm

from ..analysis.catalog_rows import case_rows as _case
from ..analysis.transit_verdicts import REFERENCE_MASS_KG, REFERENCE_SPEED_KM_H  # the pair's comparison trip
from .style import column, figure, save

__all__ = ["plot_amplitudes", "plot_stress", "plot_timeline"]


def _lower_length_km(ds) -> float | None:
    """Unstretched lower-ribbon length L01 (km): the station's coordinate s, from the stored config."""
    try:
        return float(yaml.safe_load(ds.attrs["config_yaml"])["ribbon"]["lower_length_km"])
    except (KeyError, TypeError, ValueError, yaml.YAMLError):
        return None


def _mark_station(ax, ds, **kw) -> None:
    """Horizontal line at the station's coordinate s = L01 (km), if the config names it."""
    l01 = _lower_length_km(ds)
    if l01 is not None:
        ax.axhline(l01, color="0.4", lw=0.8, ls=":", label=f"station, s = L01 = {l01:.0f} km", **kw)


def plot_timeline(datasets, labels, path) -> Path:
    """Station motion and climber positions against time for a few transit runs.

    Top: station displacement minus its initial value (solid) and its quasi-static part (dashed, the
    equilibrium with the climbers held where they are), km. Bottom: each climber's unstretched coordinate s
    (km) with the station's coordinate marked.

    Parameters
    ----------
    datasets : sequence of xarray.Dataset
        Transit runs (``station_displacement``, ``station_quasi_static``, ``climber_position``).
    labels : sequence of str
        Legend label of each run, e.g. ``"200 km/h"``.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, (top, bottom) = column(2, height=3.6)
    for i, (ds, label) in enumerate(zip(datasets, labels)):
        color = f"C{i % 10}"
        t = ds["time"].values
        x0 = float(ds["station_displacement"].values[0])
        top.plot(t, ds["station_displacement"].values - x0, color=color, lw=0.8, label=label)
        top.plot(t, ds["station_quasi_static"].values - x0, color=color, lw=1.2, ls="--")
        for k, pos in enumerate(ds["climber_position"].transpose("climber", "time").values):
            bottom.plot(t, pos, color=color, lw=1.2, label=label if k == 0 else None)
    top.plot([], [], color="k", ls="--", lw=1.2, label="quasi-static part (dashed)")
    top.set_ylabel("station displacement\nfrom its start (km)")
    top.set_title("Station motion during climber transits: full (solid) and quasi-static (dashed)", fontsize=10)
    if len(datasets):
        _mark_station(bottom, datasets[0])
    bottom.set_ylabel("climber position s (km, unstretched)")
    for ax in (top, bottom):
        ax.set_xlabel("time (h)")
        ax.set_xlim(left=0.0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    return save(fig, path, formats=("png",), dpi=120)[0]


def _amplitude_panel(ax, df: pd.DataFrame, x, xlabel: str, title: str, case: str) -> bool:
    """Peak dynamic and residual amplitude (km) against ``x``; a note instead if ``df`` is empty."""
    ax.set_title(title, fontsize=9.5)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("station oscillation (km)")
    ax.grid(True, alpha=0.3)
    if df.empty:
        ax.text(0.5, 0.5, f"not computed\n(case {case} not in the catalog)", transform=ax.transAxes,
                ha="center", va="center", fontsize=9, color="0.4")
        return False
    order = np.argsort(np.asarray(x, dtype=float))
    x = np.asarray(x, dtype=float)[order]
    ax.plot(x, df["peak_dynamic_km"].values[order], "o-", label="peak dynamic")
    ax.plot(x, df["residual_amplitude_km"].values[order], "s--", label="residual after arrival")
    return True


def plot_amplitudes(catalog: pd.DataFrame, path) -> Path:
    """Peak dynamic and residual station oscillation (km) of the five transit studies, four panels.

    (a) against the cruise speed (case ``transit_speed``); (b) against the climber's mass, log axis, runs with
    a slack ribbon or an exceeded stress flagged (``transit_mass``); (c) against the departure phase
    ``climber_depart_h / first_mode_period_h`` (``transit_departure``); (d) two climbers against their spacing
    in first-mode periods (``transit_pair``), with the residual of the single climber of the same trip
    (``transit_speed`` at 200 km/h, 1000 kg) as a horizontal line. A case missing from ``catalog`` leaves its
    panel empty with a note.

    Parameters
    ----------
    catalog : pandas.DataFrame
        Run catalog (one row per run) of any subset of the five cases.
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    fig, axes = figure(2, 2, figsize=(10.0, 7.0))
    (a, b), (c, d) = axes
    speed = _case(catalog, "transit_speed")
    _amplitude_panel(a, speed, speed.get("climber_speed_km_h", []), "cruise speed (km/h)",
                     "(a) 1 climber ground -> station: speed", "transit_speed")

    mass = _case(catalog, "transit_mass")
    if _amplitude_panel(b, mass, mass.get("climber_mass_kg", []), "climber mass (kg)",
                        "(b) ground -> station: climber mass", "transit_mass"):
        b.set_xscale("log")
        b.set_yscale("log")
        for flag, marker, label in (("ribbon_slack", "o", "ribbon slack"),
                                    ("stress_exceeded", "x", "stress above (1 + margin) E eps0")):
            hit = mass[mass[flag] > 0]
            if not hit.empty:
                b.plot(hit["climber_mass_kg"], hit["peak_dynamic_km"], marker, ms=12, mfc="none", mew=1.5,
                       color="C3" if flag == "ribbon_slack" else "k", ls="none", label=label)

    dep = _case(catalog, "transit_departure")
    _amplitude_panel(c, dep, dep.get("climber_depart_h", pd.Series(dtype=float))
                     / dep.get("first_mode_period_h", 1.0), "departure time / first-mode period (-)",
                     "(c) departure phase, station already oscillating", "transit_departure")

    pair = _case(catalog, "transit_pair")
    if _amplitude_panel(d, pair, pair.get("climber_spacing_h", pd.Series(dtype=float))
                        / pair.get("first_mode_period_h", 1.0), "spacing / first-mode period (-)",
                        "(d) two climbers: spacing", "transit_pair"):
        ref = speed[np.isclose(speed["climber_speed_km_h"], REFERENCE_SPEED_KM_H)
                    & np.isclose(speed["climber_mass_kg"], REFERENCE_MASS_KG)] if not speed.empty else speed
        if not ref.empty:
            d.axhline(float(ref["residual_amplitude_km"].iloc[0]), color="0.3", ls=":", lw=1.2,
                      label="residual of one climber alone")
    for ax in axes.flat:
        if ax.lines:
            ax.legend(fontsize=8, loc="best")
    return save(fig, path, formats=("png",), dpi=120)[0]


def _stress_norm(ratio: np.ndarray):
    """Diverging colour scale centred on the design stress when the ratio lies on both sides of 1."""
    lo, hi = float(np.nanmin(ratio)), float(np.nanmax(ratio))
    return TwoSlopeNorm(vcenter=1.0, vmin=lo, vmax=hi) if lo < 1.0 < hi else None


def plot_stress(ds, path) -> Path:
    """Ribbon stress over the design stress E eps0 along the ribbon and in time, with the climbers' track.

    Top: ``ribbon_stress / design_stress_Pa`` as a colour map over the snapshot times ``stress_time`` (h) and
    the unstretched coordinate s
    (km), the climbers' positions overlaid, contours where the ribbon goes slack (ratio 0) or passes the flag
    level 1 + ``stress_margin``. Bottom: ``max_stress / design_stress_Pa`` against time with that flag level.

    Parameters
    ----------
    ds : xarray.Dataset
        A transit run (``ribbon_stress``, ``max_stress``, ``climber_position``; attributes
        ``design_stress_Pa``, ``stress_margin``).
    path : str or pathlib.Path
        The PNG.

    Returns
    -------
    pathlib.Path
    """
    design = float(ds.attrs["design_stress_Pa"])
    flag = 1.0 + float(ds.attrs.get("stress_margin", 0.0))
    t, s = ds["stress_time"].values, ds["s"].values  # the stress snapshots (pipeline.transit_run)
    ratio = ds["ribbon_stress"].transpose("stress_time", "s").values / design
    fig, (top, bottom) = figure(2, 1, figsize=(8.0, 6.4), squeeze=True)
    fig.get_layout_engine().set(h_pad=0.05)
    top.sharex(bottom)
    mesh = top.pcolormesh(t, s, ratio.T, shading="auto", cmap="RdBu_r", norm=_stress_norm(ratio),
                          rasterized=True)
    bar = fig.colorbar(mesh, ax=[top, bottom], label="ribbon stress / design stress E eps0 (-)", shrink=0.9)
    if isinstance(mesh.norm, TwoSlopeNorm):  # its two halves have different scales: tick both ends
        lo, hi = mesh.norm.vmin, mesh.norm.vmax
        bar.set_ticks(np.unique(np.r_[np.linspace(lo, 1.0, 5), np.linspace(1.0, hi, 4)]))
        bar.ax.yaxis.set_major_formatter("{x:.3f}")
    for level, style in ((0.0, "-"), (flag, "--")):
        if ratio.min() < level < ratio.max():
            top.contour(t, s, ratio.T, levels=[level], colors="k", linewidths=0.9, linestyles=style)
    for k, pos in enumerate(ds["climber_position"].transpose("climber", "time").values):
        top.plot(ds["time"].values, pos, color="k", lw=1.4, label="climber" if k == 0 else None)
    _mark_station(top, ds)
    top.set_ylabel("s, unstretched coordinate (km)")
    mass = ds.attrs.get("config_yaml") and yaml.safe_load(ds.attrs["config_yaml"])["climber"]["mass_kg"]
    top.set_title(f"Ribbon stress during the transit{f' of a {mass:g} kg climber' if mass else ''} "
                  f"(contours: slack = 0, flag = {flag:g})", fontsize=10)
    top.legend(fontsize=8, loc="upper right")
    bottom.plot(t, ds["max_stress"].values / design, color="C0", lw=1.2, marker=".",
                label="largest stress on the ribbon (snapshots)")
    bottom.axhline(float(ds.attrs["max_stress_Pa"]) / design, color="C0", ls=":", lw=0.8,
                   label="bound over the run (quasi-static + largest dynamic)")
    bottom.axhline(flag, color="C3", ls="--", lw=1.0, label=f"flag: 1 + stress margin = {flag:g}")
    bottom.axhline(1.0, color="0.5", ls=":", lw=0.8, label="design stress")
    bottom.set_ylabel("max stress / design (-)")
    bottom.set_xlabel("time (h)")
    bottom.set_xlim(t[0], t[-1])
    bottom.grid(True, alpha=0.3)
    bottom.legend(fontsize=8, loc="best")
    return save(fig, path, formats=("png",), dpi=120)[0]
