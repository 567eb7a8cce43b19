"""The design curves of chapter 2: taper and tension along the ribbon, counterweight mass versus length.

Each function takes ``{preset name: Params}`` (SI, :mod:`sepipe.physics.params`) and returns a Figure;
:func:`sepipe.rendering.style.save` writes it (rule ``plot_design_figures``: ``figures/design/``).
"""
from __future__ import annotations

import numpy as np

from ..analysis import published as pub
from ..physics.design import area, counterweight_mass, taper_ratio, tension_geo
from ..physics.params import KM
from .style import column

__all__ = ["counterweight_vs_length", "design_profiles"]


def design_profiles(params: dict):
    """Area A(s) (mm^2, eqs. 2.10-2.11) and design tension sigma A(s) (kN) versus altitude, per preset."""
    fig, (ax_a, ax_t) = column(2, height=3.4)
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
    fig, (ax,) = column()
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
