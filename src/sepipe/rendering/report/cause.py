"""Report sections "Why the thesis' station oscillates when started from rest" and "Sensitivity of the thesis
baseline", from :mod:`sepipe.analysis.sensitivity`'s tables, worded by ``templates/cause.md`` and
``templates/sensitivity.md``."""
from __future__ import annotations

import math

import pandas as pd

from ...analysis import published as pub
from ...analysis.verdicts import CONVERGED_PCT, attribution_value, design_value, deviation, sensitivity_row
from ..markdown import fmt, md_table
from .prose import blocks, fill

__all__ = ["cause_markdown", "sensitivity_markdown"]

FIX, BREAK = "fix one in thesis", "break one in consistent"  # attribution_table directions
CHANGES = ("day", "geo_radius", "lengths", "counterweight", "gravity")  # its changes, in table order


def _consistent(sens, attr) -> str:
    cons = sensitivity_row(sens, "all_consistent")
    motion_um = cons["station_amplitude_km"] * 1e9 if cons is not None else math.nan
    n_coord = 2 * int(cons["n_modes"]) if cons is not None and "n_modes" in cons else 0
    tol_um = cons["atol_m"] * 1e6 if cons is not None else math.nan  # the run's sim.atol_m
    fields = {"residual_N": attribution_value(attr, BREAK, "none", "residual_at_zero_N"), "motion_um": motion_um,
              "tol_um": tol_um, "tolerance_ratio": motion_um / tol_um, "n_coordinates": n_coord}
    tolerance = ("tolerance.below" if motion_um < tol_um else
                 "tolerance.above.coordinates" if n_coord else "tolerance.above")
    return fill("cause", "consistent", **fields, tolerance=fill("cause", tolerance, **fields))


def _thesis(sens, attr, design) -> str:
    base = sensitivity_row(sens, "baseline")

    def b(col):
        return base[col] if base is not None else math.nan

    return fill("cause", "thesis", geo_radius_km=attribution_value(attr, FIX, "none", "geo_radius_km"),
                sync_sidereal_km=attribution_value(attr, FIX, "day", "synchronous_radius_km"),
                sync_km=design_value(design, "thesis", "synchronous_radius_km"),
                lower_length_km=attribution_value(attr, FIX, "none", "lower_length_km"),
                lower_length_thesis_km=design_value(design, "thesis", "lower_length_km"),
                lower_length_consistent_km=design_value(design, "consistent", "lower_length_km"),
                geo_altitude_km=design_value(design, "thesis", "geo_altitude_implied_by_L01_km"),
                reference_radius_km=attribution_value(attr, FIX, "none", "station_reference_radius_km"),
                counterweight_eq_2_13_t=design_value(design, "thesis", "counterweight_mass_t"),
                residual_N=b("residual_at_zero_N"),
                offset_km=attribution_value(attr, FIX, "none", "station_equilibrium_km"),
                amplitude_km=b("station_amplitude_km"), min_km=b("station_min_km"), max_km=b("station_max_km"))


def _dominance(attr, design) -> str:
    names = blocks("cause")
    eq0 = attribution_value(attr, FIX, "none", "station_equilibrium_km")
    fixes = {c: attribution_value(attr, FIX, c, "station_equilibrium_km") for c in CHANGES}
    breaks = {c: attribution_value(attr, BREAK, c, "station_equilibrium_km") for c in CHANGES}
    best = min(fixes, key=lambda c: abs(fixes[c]))
    worst = max(breaks, key=lambda c: abs(breaks[c]))
    agreement = ("agreement.same_value" if best == worst else
                 "agreement.day_and_geo_radius" if {best, worst} == {"day", "geo_radius"} else "agreement.disagree")
    mc0 = design_value(design, "thesis", "zero_offset_counterweight_t")
    fields = {"best": names[f"value.{best}"], "worst": names[f"value.{worst}"], "offset_km": eq0,
              "best_offset_km": fixes[best], "removed_pct": 100 * (1 - abs(fixes[best]) / abs(eq0)),
              "worst_offset_km": breaks[worst], "day_offset_km": breaks["day"],
              "geo_radius_offset_km": breaks["geo_radius"], "zero_offset_counterweight_t": mc0,
              "zero_offset_change_pct": deviation(mc0, pub.NOMINAL_COUNTERWEIGHT_T)}
    return fill("cause", "dominance", **fields, agreement=fill("cause", agreement, **fields))


def cause_markdown(sens: pd.DataFrame, attr: pd.DataFrame, design: pd.DataFrame) -> str:
    """Why the thesis' station oscillates from rest, and which printed constant dominates.

    Parameters
    ----------
    sens, attr, design : pandas.DataFrame
        :func:`sepipe.analysis.sensitivity.sensitivity_table`, ``attribution_table`` and ``design_table``.

    Returns
    -------
    str
        Three paragraphs and the attribution table.
    """
    names = blocks("cause")

    def cells(change):
        return [names[f"value.{change}"],
                fmt(attribution_value(attr, FIX, change, "station_equilibrium_km"), "{:+.3f}"),
                fmt(attribution_value(attr, BREAK, change, "station_equilibrium_km"), "{:+.3f}"),
                fmt(attribution_value(attr, FIX, change, "counterweight_mass_t"), "{:.2f}"),
                fmt(attribution_value(attr, BREAK, change, "counterweight_mass_t"), "{:.2f}")]

    table = md_table(["printed value changed", "offset: thesis with it fixed (km)",
                      "offset: consistent with it broken (km)", "m_c, thesis with it fixed (t)",
                      "m_c, consistent with it broken (t)"], [cells(c) for c in ("none", *CHANGES)])
    return "\n\n".join([_consistent(sens, attr), _thesis(sens, attr, design), _dominance(attr, design)]) \
        + "\n\n" + table


def _fields(r, b, design) -> dict:
    """The fields of a sensitivity sentence: item row ``r``, its reference row ``b``."""
    return {"A": r["station_amplitude_km"], "A0": b["station_amplitude_km"], "dA": r["amplitude_change_pct"],
            "T": r["station_period_h"], "dT": r["period_change_pct"], "T1": r["first_mode_period_h"],
            "dT1": r["first_mode_change_pct"], "eq": r["station_equilibrium_km"],
            "eq0": b["station_equilibrium_km"], "deq": r["equilibrium_change_km"],
            "ref_sync": r["station_reference_above_sync_km"], "mc": r["counterweight_mass_t"],
            "RG": r["geo_radius_km"], "L01": r["lower_length_km"], "res": r["residual_at_zero_N"],
            "A_um": r["station_amplitude_km"] * 1e9, "max": r["station_max_km"], "min": r["station_min_km"],
            "dpub": deviation(r["station_amplitude_km"], pub.OFFSET_AMPLITUDE_KM), "A_pub": pub.OFFSET_AMPLITUDE_KM,
            "mc_sid": design_value(design, "thesis", "counterweight_mass_t"),  # eq. 2.13, thesis design
            "mc0": design_value(design, "thesis", "zero_offset_counterweight_t"),
            "grows": "grows" if abs(r["station_equilibrium_km"]) > abs(b["station_equilibrium_km"]) else "shrinks",
            "conv": "converged" if abs(r["first_mode_change_pct"]) < CONVERGED_PCT
            and abs(r["amplitude_change_pct"]) < CONVERGED_PCT else "not converged",
            "negl": "negligible" if abs(r["amplitude_change_pct"]) < 1.0 else "not negligible"}


def sensitivity_markdown(sens: pd.DataFrame, attr: pd.DataFrame, design: pd.DataFrame) -> str:
    """The sensitivity table and one sentence per item, written from the measured numbers.

    Parameters
    ----------
    sens, attr, design : pandas.DataFrame
        As :func:`cause_markdown` (``attr`` is not used).

    Returns
    -------
    str
    """
    rows = [[r["label"], f"`{r['overrides']}`", fmt(r["station_amplitude_km"], "{:.4g}"),
             fmt(r["amplitude_change_pct"], "{:+.1f}"), fmt(r["station_period_h"], "{:.3f}"),
             fmt(r["first_mode_period_h"], "{:.4f}"), fmt(r["station_equilibrium_km"], "{:+.3f}"),
             fmt(r["station_equilibrium_above_sync_km"], "{:+.2f}"), fmt(r["residual_at_zero_N"], "{:.3g}")]
            for _, r in sens.iterrows()]
    table = md_table(["item", "overrides (on constants=thesis case=baseline)", "A_s (km)", "vs ref. %",
                      "T dominant (h)", "T_1 linear (h)", "equilibrium offset (km)",
                      "equilibrium - sync. radius (km)", "|Q(0)| (N)"], rows)
    s = sens.set_index("label")
    sentences = blocks("sensitivity")
    paras = [f"- **{label}.** " + fill("sensitivity", label, **_fields(r, s.loc[r["reference"]], design))
             for label, r in s.iterrows() if label in sentences]  # sensitivity_table guarantees the reference
    return table + "\n\n" + "\n".join(paras)
