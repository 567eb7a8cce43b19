"""Figures 4.1-4.14 of the thesis, one drawing function per kind of figure.

Each function takes a run dataset (:mod:`sepipe.pipeline.dataset`, time in h, km) or SI
:class:`~sepipe.physics.params.Params`, the preset's name and the thesis caption, and returns a Figure;
:func:`sepipe.rendering.style.save` writes it. Titles quote the thesis caption with its numbers, then ours
measured on the plotted series (:func:`sepipe.analysis.metrics.oscillation`). :data:`FIGURES` maps every
thesis figure of :data:`sepipe.rendering.figure_catalog.CATALOG` to its drawing function, case and sweep value.
The chapter-2 design curves are :mod:`sepipe.rendering.design_figures`, the convergence figure
:mod:`sepipe.rendering.convergence_plot`.
"""
from __future__ import annotations

import textwrap
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..analysis.metrics import oscillation
from ..analysis.tables import NOISE_KM, at_rest
from ..physics.design import counterweight_increment_ratio
from ..physics.params import KM
from .figure_catalog import CATALOG
from .style import column

__all__ = ["FIGURES", "FigureSpec", "counterweight_ratio", "lower_ribbon", "station_offset", "station_u1",
           "station_u1h", "upper_ribbon"]


def _title(fig, thesis: str, ours: str) -> None:
    """Thesis caption with its numbers, then ours; long lines wrapped to the figure width."""
    lines = textwrap.wrap(thesis, 105) + textwrap.wrap(f"ours: {ours}", 105)
    fig.suptitle("\n".join(lines), fontsize=9.5)


def _ours(t, x, preset: str, period: bool = True) -> str:
    """'T_s = .. h, A_s = .. km' of a series, or 'at rest' below NOISE_KM."""
    m = oscillation(t, x)
    if at_rest(m["amplitude"]):
        return f"{preset} preset: at rest (A_s = {m['amplitude']:.1e} km < {NOISE_KM:g} km)"
    text = f"{preset} preset: A_s = {m['amplitude']:.3g} km"
    return text + (f", T_s = {m['period']:.3g} h" if period else "")


def _floor_ylim(ax, x, half: float = 1.0) -> None:
    """At least +-``half`` km around the mean, so round-off (1e-7 km) is drawn as the flat line it is."""
    x = np.asarray(x)
    if np.ptp(x) < 2 * half:
        mid = 0.5 * (x.max() + x.min())
        ax.set_ylim(mid - half, mid + half)


def _time_axis(ax) -> None:
    ax.set_xlabel("time (h)")
    ax.grid(True, alpha=0.3)
    ax.set_xlim(left=0.0)


def _station_u1h(ds, ax, label="station u_1H") -> None:
    t, x = ds["time"].values, ds["station_displacement"].values
    ax.plot(t, x, lw=1.2, label=label)
    ax.axhline(0.0, color="k", lw=0.7, ls="--", label="reference position (GEO in the thesis)")
    ax.set_ylabel("u_1H, station displacement (km)")
    _floor_ylim(ax, x)
    _time_axis(ax)


def lower_ribbon(ds, preset: str, thesis: str):
    """Fig. 4.1: lower-ribbon displacement u_1 - eps0 s_1 (km) at xi_1 = 0.25, 0.5, 0.75, 1 (station)."""
    fig, (ax,) = column()
    t = ds["time"].values
    for xi in (0.25, 0.5, 0.75, 1.0):
        ax.plot(t, ds["lower_field"].sel(xi=xi, method="nearest").values, lw=1.0, label=f"xi_1 = {xi:g}")
    ax.set_ylabel("u_1 - eps0 s_1, lower ribbon (km)")
    _floor_ylim(ax, ds["lower_field"].values)
    _time_axis(ax)
    ax.legend(fontsize=8)
    _title(fig, thesis, _ours(t, ds["station_displacement"].values, preset) + " (at the station)")
    return fig


def upper_ribbon(ds, preset: str, thesis: str):
    """Fig. 4.2: upper-ribbon displacement relative to the station u_2 (km), at xi_2 = 0.5 and 1."""
    fig, (ax,) = column()
    t = ds["time"].values
    ax.plot(t, ds["upper_field"].sel(xi=0.5, method="nearest").values, lw=1.0, label="xi_2 = 0.5")
    ax.plot(t, ds["upper_displacement"].values, lw=1.2, label="xi_2 = 1 (counterweight)")
    ax.set_ylabel("u_2 - eps0 s_2, upper ribbon (km)")
    _floor_ylim(ax, ds["upper_field"].values)
    _time_axis(ax)
    ax.legend(fontsize=8)
    ours = _ours(t, ds["upper_displacement"].values, preset, period=False).replace("A_s", "A_2")
    _title(fig, thesis, ours + " (at the counterweight)")
    return fig


def station_u1(ds, preset: str, thesis: str):
    """Figs. 4.3-4.4: absolute station displacement u_1 = eps0 L01 + u_1H (km)."""
    fig, (ax,) = column()
    t, x = ds["time"].values, ds["station_extension"].values
    ax.plot(t, x, lw=1.2)
    ax.set_ylabel("u_1, lower-ribbon extension at the station (km)")
    _floor_ylim(ax, x)
    _time_axis(ax)
    _title(fig, thesis, _ours(t, x, preset))
    return fig


def station_u1h(ds, preset: str, thesis: str):
    """Figs. 4.5-4.12: station displacement from its reference position u_1H (km)."""
    fig, (ax,) = column()
    _station_u1h(ds, ax)
    ax.legend(fontsize=8, loc="best")
    ours = _ours(ds["time"].values, ds["station_displacement"].values, preset)
    _title(fig, thesis, f"{ours}; m_c = {float(ds.attrs['counterweight_mass_t']):.1f} t simulated")
    return fig


def station_offset(ds, preset: str, thesis: str):
    """Fig. 4.14: u_1H from a start 40 km above the reference, zero velocities; extremes marked."""
    fig, (ax,) = column()
    _station_u1h(ds, ax)
    t, x = ds["time"].values, ds["station_displacement"].values
    for k in (int(np.argmax(x)), int(np.argmin(x))):
        ax.plot(t[k], x[k], "o", ms=4, color="C3")
        ax.annotate(f"{x[k]:+.1f} km", (t[k], x[k]), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.legend(fontsize=8, loc="best")
    m = oscillation(t, x)
    _title(fig, thesis, f"{preset} preset: start {x[0]:+.1f} km, max above {m['max']:.1f} km, "
                        f"max below {-m['min']:.1f} km, A_s = {m['amplitude']:.3g} km, T_s = {m['period']:.3g} h")
    return fig


def counterweight_ratio(p, preset: str, thesis: str):
    """Fig. 4.13: Delta m_c / m_e that balances a climber at altitude d_e, eq. (4.6), d_e in [0, L]."""
    fig, (ax,) = column()
    d_e = np.linspace(0.0, p.L, 2001)
    r = counterweight_increment_ratio(p, d_e)
    ax.plot(d_e / KM, r, lw=1.4, label="eq. (4.6)")
    ax.axhline(0.0, color="k", lw=0.7)
    geo = (p.R_G - p.R) / KM
    ax.axvline(geo, color="k", lw=0.7, ls="--", label=f"GEO altitude {geo:.0f} km")
    r20 = float(counterweight_increment_ratio(p, 20000.0 * KM))
    ax.plot(20000.0, r20, "o", color="C3", ms=4, label=f"d_e = 20000 km: {r20:.3f}")
    ax.set_xlabel("d_e, climber altitude (km)")
    ax.set_ylabel("r_e^Δc = Δm_c / m_e (-)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    _title(fig, thesis, f"{preset} preset: r(0) = {float(r[0]):.3f}, r(20000 km) = {r20:.3f}, "
                        f"r(L) = {float(r[-1]):.3f}, L = {p.L / KM:.0f} km")
    return fig


@dataclass(frozen=True)
class FigureSpec:
    """A thesis figure: the case (and sweep value) it shows, the drawing function and its caption."""

    draw: Callable
    case: str | None  # None: drawn from the preset's parameters alone
    value: float | None  # sweep value of the member shown; None for a case without a sweep
    caption: str


# the drawing function named by each ThesisFigure.drawing
_DRAWINGS = {f.__name__: f for f in (lower_ribbon, upper_ribbon, station_u1, station_u1h, station_offset,
                                     counterweight_ratio)}
# "4_01" .. "4_14" -> what workflow/scripts/plot_figures.py draws, from the one catalogue
FIGURES: dict[str, FigureSpec] = {f.id: FigureSpec(_DRAWINGS[f.drawing], f.case, f.value, f.title)
                                  for f in CATALOG}
