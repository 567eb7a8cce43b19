"""Figures of the delayed tension loop (issue 27): the largest growth rate against the sensor delay on refined
meshes beside the continuum prediction, and the trade-off between the first mode's decay and the delay for a
sensor of four lags and of one (tables of :mod:`sepipe.analysis.delay_study`)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .style import figure, save

COLORS = {"anchor": "tab:blue", "counterweight": "tab:red"}


def plot_delay(converged: pd.DataFrame, path) -> Path:
    """Largest growth (1/h) against the delay (s): each mesh (thin, lighter for coarser), the Richardson limit
    (markers) and the prediction ln|r|max / T_rt (dashed), per actuator."""
    fig, ax = figure(figsize=(8.0, 4.6))
    for site, g in converged.groupby("actuator", sort=False):
        c = COLORS.get(site, "k")
        g = g.sort_values(["delay_s", "n_elements"])
        per = g.groupby("delay_s")
        for level in range(3):
            pts = per.nth(level)
            ax.plot(pts["delay_s"], pts["max_growth_per_h"], "-", color=c, alpha=0.25 + 0.25 * level, lw=1,
                    label=f"{site}: meshes (coarse to fine: light to dark)" if level == 2 else None)
        lim = per.first()
        ok = lim["converged"] > 0
        ax.plot(lim.index[ok], lim["limit_per_h"][ok], "o", color=c, label=f"{site}: converged limit (< 2 %)")
        ax.plot(lim.index[~ok], lim["limit_per_h"][~ok], "o", mfc="none", color=c,
                label=f"{site}: extrapolated, not converged" if (~ok).any() else None)
        ax.plot(lim.index, lim["predicted_per_h"], "--", color=c, label=f"{site}: continuum ln|r|max / T_rt")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("sensor delay tau (s)")
    ax.set_ylabel("largest growth rate (1/h)")
    ax.set_title("Fastest-growing closed-loop mode, FEM meshes refined, ideal servo")
    ax.legend(fontsize=7)
    return save(fig, Path(path).with_suffix(""), formats=("png",), dpi=120)[0]


def plot_tradeoff(first: pd.DataFrame, path) -> Path:
    """First-mode decay rate (1/h) against the delay (s) for 4 lags and 1 lag (ideal servo, finest N), with
    the delays at which the 4-lag loop has a growing mode marked (every delay > 0 in the converged limit)."""
    n = first["n_modes"].max()
    fig, axes = figure(1, 2, figsize=(9.0, 4.0))
    for ax, (site, g) in zip(np.atleast_1d(axes), first[first["n_modes"] == n].groupby("actuator", sort=False)):
        zero = g[g["delay_s"] == 0]["decay_rate_per_h"].iloc[0]
        for k, style in ((4, "o-"), (1, "s-")):
            h = g[(g["stages"] == k) & ((g["servo"] == "ideal") | (g["delay_s"] == 0))].sort_values("delay_s")
            x = h["delay_s"].where(h["delay_s"] > 0, 0.3)
            ax.plot(x, h["decay_rate_per_h"] / zero, style, color=COLORS.get(site, "k"), mfc="none" if k == 4 else None,
                    label=f"{k} lag{'s' if k > 1 else ''}: " + ("some mode grows at every delay" if k == 4
                                                              else "every mode decays (passive)"))
        ax.set_xscale("log")
        ax.set_xlabel("sensor delay tau (s; 0 plotted at 0.3)")
        ax.set_ylabel("first-mode decay / ideal sensor's")
        ax.set_title(f"{site}, N = {n}")
        ax.legend(fontsize=7)
    return save(fig, Path(path).with_suffix(""), formats=("png",), dpi=120)[0]
