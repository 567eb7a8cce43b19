"""Figures 4.1-4.14 of the thesis, the design curves of chapter 2 and the convergence study (matplotlib Agg).

One function per figure; each takes a run dataset (:mod:`sepipe.dataset`, time in h, km) or SI
:class:`~sepipe.params.Params` and returns a Figure; :func:`save` writes PNG and PDF. Titles quote the thesis
caption with its numbers, then ours measured on the plotted series (:func:`sepipe.metrics.oscillation`).
:data:`FIGURES` maps every thesis figure to the case and sweep value it is drawn from.
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..analysis import published as pub  # noqa: E402
from ..analysis.metrics import oscillation  # noqa: E402
from ..analysis.tables import NOISE_KM, at_rest  # noqa: E402
from ..physics.design import area, counterweight_increment_ratio, counterweight_mass, taper_ratio, tension_geo  # noqa: E402

KM = 1e3


def _figure(n_rows: int = 1, height: float = 4.2):
    fig, axes = plt.subplots(n_rows, 1, figsize=(8.0, height * n_rows ** 0.8), squeeze=False,
                             layout="constrained")
    return fig, axes[:, 0]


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
    fig, (ax,) = _figure()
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
    fig, (ax,) = _figure()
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
    fig, (ax,) = _figure()
    t, x = ds["time"].values, ds["station_extension"].values
    ax.plot(t, x, lw=1.2)
    ax.set_ylabel("u_1, lower-ribbon extension at the station (km)")
    _floor_ylim(ax, x)
    _time_axis(ax)
    _title(fig, thesis, _ours(t, x, preset))
    return fig


def station_u1h(ds, preset: str, thesis: str):
    """Figs. 4.5-4.12: station displacement from its reference position u_1H (km)."""
    fig, (ax,) = _figure()
    _station_u1h(ds, ax)
    ax.legend(fontsize=8, loc="best")
    ours = _ours(ds["time"].values, ds["station_displacement"].values, preset)
    _title(fig, thesis, f"{ours}; m_c = {float(ds.attrs['counterweight_mass_t']):.1f} t simulated")
    return fig


def station_offset(ds, preset: str, thesis: str):
    """Fig. 4.14: u_1H from a start 40 km above the reference, zero velocities; extremes marked."""
    fig, (ax,) = _figure()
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
    fig, (ax,) = _figure()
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


def _cw(m_c: float) -> float:
    """Counterweight scale of a thesis mass m_c (t): the sweep value of case counterweight_mass."""
    return m_c / pub.NOMINAL_COUNTERWEIGHT_T


_T1, _A2 = pub.TABLE_4_1_PERIOD_H, pub.TABLE_4_2_AMPLITUDE_KM
_CW = pub.COUNTERWEIGHT_ROWS
_u1h = "Relative oscillation of the station w.r.t. GEO (u_1H), m_s = 200 t"
FIGURES: dict[str, FigureSpec] = {
    "4_01": FigureSpec(lower_ribbon, "station_mass", 50.0,
                       f"Fig. 4.1: Longitudinal oscillation of the lower ribbon, m_s = 50 t "
                       f"(thesis: A_s = {_A2[50.0]} km)"),
    "4_02": FigureSpec(upper_ribbon, "station_mass", 50.0,
                       f"Fig. 4.2: Longitudinal oscillation of the upper ribbon, m_s = 50 t "
                       f"(thesis: amplitude about {pub.UPPER_AMPLITUDE_50T_KM} km)"),
    "4_03": FigureSpec(station_u1, "station_mass", 50.0,
                       f"Fig. 4.3: station u_1, m_s = 50 t (thesis: T_s = {_T1[50.0]} h, A_s = {_A2[50.0]} km)"),
    "4_04": FigureSpec(station_u1, "station_mass", 500.0,
                       f"Fig. 4.4: station u_1, m_s = 500 t (thesis: T_s = {_T1[500.0]} h, "
                       f"A_s = {_A2[500.0]} km)"),
    "4_05": FigureSpec(station_u1h, "baseline", None,
                       f"Fig. 4.5: {_u1h}, m_c = 330 t (thesis: T_s = {_T1[200.0]} h, A_s = {_A2[200.0]} km)"),
    "4_06": FigureSpec(station_u1h, "counterweight_mass", _cw(300.0),
                       f"Fig. 4.6: {_u1h}, m_c = 300 t, 10% decrease (thesis: A_s = {_CW[300.0][1]:g} km)"),
    "4_07": FigureSpec(station_u1h, "counterweight_mass", _cw(360.0),
                       f"Fig. 4.7: {_u1h}, m_c = 360 t, 10% increase (thesis: A_s = {_CW[360.0][1]:g} km)"),
    "4_08": FigureSpec(station_u1h, "counterweight_mass", _cw(313.5),
                       f"Fig. 4.8: {_u1h}, m_c = 313.5 t, 5% decrease (thesis: A_s = {_CW[313.5][1]:g} km)"),
    "4_09": FigureSpec(station_u1h, "counterweight_mass", _cw(346.5),
                       f"Fig. 4.9: {_u1h}, m_c = 346.5 t, 5% increase (thesis: A_s = {_CW[346.5][1]:g} km; "
                       f"its caption repeats 313.5 t, a typo)"),
    "4_10": FigureSpec(station_u1h, "climber_mass", 100.0,
                       f"Fig. 4.10: station relative to GEO, m_e = 100 kg at d_e = 20000 km "
                       f"(thesis: A_s = {pub.TABLE_4_3_AMPLITUDE_KM[100.0]} km)"),
    "4_11": FigureSpec(station_u1h, "climber_mass", 500.0,
                       f"Fig. 4.11: station relative to GEO, m_e = 500 kg at d_e = 20000 km "
                       f"(thesis: A_s = {pub.TABLE_4_3_AMPLITUDE_KM[500.0]} km)"),
    "4_12": FigureSpec(station_u1h, "climber_mass", 1000.0,
                       f"Fig. 4.12: station relative to GEO, m_e = 1000 kg at d_e = 20000 km "
                       f"(thesis: A_s = {pub.TABLE_4_3_AMPLITUDE_KM[1000.0]} km)"),
    "4_13": FigureSpec(counterweight_ratio, None, None,
                       "Fig. 4.13: r_e^Δc = Δm_c / m_e versus d_e, eq. (4.6)"),
    "4_14": FigureSpec(station_offset, "station_offset", None,
                       f"Fig. 4.14: station relative to GEO, start {pub.OFFSET_START_KM:g} km above (thesis: "
                       f"max above {pub.OFFSET_MAX_ABOVE_KM:g} km, below {pub.OFFSET_MAX_BELOW_KM:g} km, "
                       f"A_s = {pub.OFFSET_AMPLITUDE_KM:g} km)"),
}


def design_profiles(params: dict):
    """Area A(s) (mm^2, eqs. 2.10-2.11) and design tension sigma A(s) (kN) versus altitude, per preset."""
    fig, (ax_a, ax_t) = _figure(2, height=3.4)
    for name, p in params.items():
        s = np.linspace(0.0, p.L0, 2001)
        alt = s * (1.0 + p.eps0) / KM
        a = area(p, s)
        ax_a.plot(alt, a * 1e6, lw=1.2, label=f"{name}: taper ratio {taper_ratio(p):.2f}")
        ax_t.plot(alt, p.sigma * a / 1e3, lw=1.2, label=f"{name}: {tension_geo(p) / 1e3:.0f} kN at the station")
        for ax in (ax_a, ax_t):
            ax.axvline((p.R_G - p.R) / KM, color="k", lw=0.6, ls="--")
    ax_a.set_ylabel("A, cross-section (mm^2)")
    ax_t.set_ylabel("T = sigma A, design tension (kN)")
    ax_t.set_xlabel("altitude (1 + eps0) s (km); dashed: GEO")
    for ax in (ax_a, ax_t):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Tapered ribbon (chapter 2): thesis taper ratio about {pub.DESIGN['taper_ratio']:g}, "
                 f"{pub.DESIGN['tension_geo_kN']:g} kN at GEO", fontsize=9.5)
    return fig


def counterweight_vs_length(params: dict):
    """Counterweight mass for equilibrium versus stretched ribbon length L, eq. (2.13), per preset (t)."""
    fig, (ax,) = _figure()
    for name, p in params.items():
        L = np.linspace((p.R_G - p.R) * 1.05, 160000.0 * KM, 800)
        m = np.array([counterweight_mass(p, x) for x in L])
        ax.semilogy(L / KM, m / 1e3, lw=1.2,
                    label=f"{name}: {counterweight_mass(p, 100000 * KM) / 1e3:.1f} t at 100000 km, "
                          f"{counterweight_mass(p, 144000 * KM) / 1e3:.1f} t at 144000 km")
    ax.plot([100000.0, 144000.0], [pub.DESIGN["counterweight_mass_t"], pub.COUNTERWEIGHT_144000_KM_T], "ks",
            ms=5, label="thesis 2.2.2: 330 t, 50 t")
    ax.set_xlabel("L, stretched ribbon length (km)")
    ax.set_ylabel("m_c, counterweight mass (t)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle("Counterweight mass for equilibrium versus ribbon length, eq. (2.13)", fontsize=9.5)
    return fig


def convergence(table, preset: str):
    """First period, station amplitude and their change vs N-1 for the assumed modes, FEM as reference."""
    fig, axes = _figure(3, height=2.8)
    am = table[table["source"] == "assumed_modes_simulated"]
    fe = table[table["source"] == "fem_simulated"]
    fm = table[table["source"] == "fem_linear_modes"]
    quantities = (("first_mode_period_h", "first linear period (h)"),
                  ("station_amplitude_km", "station amplitude A_s (km)"))
    for ax, (q, label) in zip(axes[:2], quantities):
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
    for q, label in (*quantities, ("station_period_h", "station period T_s")):
        ch = am[f"change_{q}_pct"]
        if ch.notna().any():
            ax.semilogy(am["resolution"], ch, "o-", ms=3, lw=1.0, label=label)
    ax.axhline(0.1, color="k", ls="--", lw=0.8, label="0.1 %")
    ax.set_ylabel("change vs N-1 (%)")
    ax.set_xlabel("N, assumed modes per ribbon segment")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle(f"Convergence in N, m_s = 200 t from rest ({preset} preset); "
                 f"thesis 4.1: converges by N = {pub.CONVERGED_N}", fontsize=9.5)
    return fig


def save(fig, stem) -> list[Path]:
    """Write ``stem``.png (150 dpi) and ``stem``.pdf without timestamps, close the figure, return paths."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    png, pdf = stem.with_suffix(".png"), stem.with_suffix(".pdf")
    fig.savefig(png, dpi=150, metadata={"Software": None})
    fig.savefig(pdf, metadata={"CreationDate": None, "Creator": None, "Producer": None})
    plt.close(fig)
    return [png, pdf]
