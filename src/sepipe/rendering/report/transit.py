"""Report section "Moving climbers (thesis 5.2)" and the document ``report/STUDIES.md`` that holds it.

The section formats the run catalog of the five transit cases (thesis units, the columns of
:mod:`sepipe.analysis.transit_metrics`) and takes its wording from ``templates/transit.md``. Every number in
the text comes from the catalog, except the spin rate Omega of the Coriolis estimate, which comes from the
preset's composed config. A case missing from the catalog gives a "not computed" line.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ...analysis.catalog_rows import case_rows as _rows
from ..markdown import fmt, md_table
from ..transit_figures import REFERENCE_MASS_KG, REFERENCE_SPEED_KM_H
from .presets import ground_tension, spin_rate
from .prose import fill

__all__ = ["ground_tension", "spin_rate", "studies_report", "transit_markdown"]

T = "transit"
G0 = 9.80665  # m/s^2, standard gravity: the climber's weight at the ground, for the slack estimate
LINEAR_TOLERANCE = 0.15  # |power-law exponent - 1| called "about linear"
HALF_PERIOD_TOLERANCE = 0.1  # best pair spacing within this many periods of 1/2: "cancels"


def _reference(cat: pd.DataFrame):
    """The single-climber trip ground -> station at 200 km/h, 1000 kg (case transit_speed), or None."""
    speed = _rows(cat, "transit_speed")
    if speed.empty:
        return None
    ref = speed[np.isclose(speed["climber_speed_km_h"], REFERENCE_SPEED_KM_H)
                & np.isclose(speed["climber_mass_kg"], REFERENCE_MASS_KG)]
    return ref.iloc[0] if not ref.empty else None


def _exponent(x, y) -> float:
    """Slope of log y against log x (least squares); NaN with fewer than two positive points."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0]) if ok.sum() >= 2 else math.nan


def _law(exponent: float) -> str:
    if abs(exponent - 1.0) <= LINEAR_TOLERANCE:
        return fill(T, "law.linear")
    return fill(T, "law.sub" if exponent < 1.0 else "law.super")


def _km(x) -> str:
    return fmt(x, "{:.3f}")


def _flag(x) -> str:
    return "yes" if x > 0 else "no"


def _speed(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_speed", "climber_speed_km_h")
    if g.empty:
        return fill(T, "not_computed", case="transit_speed")
    v, res = g["climber_speed_km_h"].values, g["residual_amplitude_km"].values
    trip = (g["transit_end_h"] - g["climber_depart_h"]).values
    periods = trip / g["first_mode_period_h"].values
    exponent = _exponent(v, res)
    text = fill(T, "speed.text", mass_kg=g["climber_mass_kg"].iloc[0], speed_lo=v[0], speed_hi=v[-1],
                speed_ratio=v[-1] / v[0], residual_ratio=res[-1] / res[0], n=len(g), exponent=exponent,
                law=_law(exponent), trip_fast=trip[-1], trip_slow=trip[0], periods_fast=periods[-1],
                periods_slow=periods[0], slow=fill(T, "speed.slow") if periods.min() >= 3 else "",
                peak_over_residual_pct=100.0 * float(np.max(g["peak_dynamic_km"].values / res - 1.0)))
    rows = [[fmt(r.climber_speed_km_h, "{:g}"), fmt(r.transit_end_h - r.climber_depart_h, "{:.1f}"),
             fmt(p, "{:.1f}"), _km(r.peak_dynamic_km), _km(r.residual_amplitude_km),
             _km(100.0 * r.residual_amplitude_km / r.climber_speed_km_h), _km(r.peak_displacement_km),
             fmt(r.drive_peak_power_kW, "{:.0f}")] for r, p in zip(g.itertuples(), periods)]
    return text + "\n\n" + md_table(["speed (km/h)", "trip (h)", "trip / T_1", "peak (km)", "residual (km)",
                                     "residual per 100 km/h (km)", "largest station displacement (km)",
                                     "drive peak power (kW)"], rows)


def _slack_reason(g: pd.DataFrame) -> str:
    """Why the ribbon goes slack: the climber's weight against the ground tension (empty if not bracketed)."""
    t0 = ground_tension(g["preset"].iloc[0] if "preset" in g else None)
    slack = g[g["ribbon_slack"] > 0]
    clear = g[g["ribbon_slack"] <= 0]
    if not np.isfinite(t0) or slack.empty or clear.empty:
        return ""
    m0 = t0 / G0
    if not clear["climber_mass_kg"].max() < m0 < slack["climber_mass_kg"].min():
        return ""
    return fill(T, "slack.reason", tension_kN=t0 / 1e3, mass_t=m0 / 1e3)


def _mass(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_mass", "climber_mass_kg")
    if g.empty:
        return fill(T, "not_computed", case="transit_mass")
    m, res = g["climber_mass_kg"].values, g["residual_amplitude_km"].values
    invalid = g["ribbon_slack"] > 0  # compression somewhere: invalid until a tension-only cable model exists
    ok = g[~invalid]
    bad = g[invalid]
    validity = (fill(T, "mass.validity", mass_bad=bad["climber_mass_kg"].min(), n_bad=len(bad), n=len(g))
                if len(bad) else fill(T, "mass.validity.all", n=len(g)))
    per_tonne_ok = ok["residual_amplitude_km"] / (ok["climber_mass_kg"] / 1e3)
    flags = {}
    for name, col in (("slack", "ribbon_slack"), ("stress", "stress_exceeded")):
        hit = g[g[col] > 0]
        flags[name] = (fill(T, f"flag.{name}.at", mass=hit["climber_mass_kg"].iloc[0]) if not hit.empty
                       else fill(T, f"flag.{name}.never"))
    exponent = _exponent(m, res)
    exponent_ok = _exponent(ok["climber_mass_kg"], ok["residual_amplitude_km"])
    text = fill(T, "mass.text", speed_kmh=g["climber_speed_km_h"].iloc[0], mass_lo=m[0], mass_hi=m[-1],
                exponent=exponent, n=len(g), law=_law(exponent_ok), validity=validity,
                exponent_ok=exponent_ok, n_ok=len(ok),
                per_tonne_lo=per_tonne_ok.min() if len(ok) else None,
                per_tonne_hi=per_tonne_ok.max() if len(ok) else None, per_tonne_max=res[-1] / (m[-1] / 1e3),
                slack=" ".join(x for x in (flags["slack"], _slack_reason(g)) if x), stress=flags["stress"],
                stress_ratio_lo=g["max_stress_ratio"].iloc[0],
                stress_ratio_hi=g["max_stress_ratio"].iloc[-1])
    rows = [[fmt(r.climber_mass_kg, "{:g}"), _km(r.peak_dynamic_km), _km(r.residual_amplitude_km),
             _km(r.residual_amplitude_km / (r.climber_mass_kg / 1e3)), fmt(r.max_stress_ratio, "{:.4f}"),
             _flag(r.ribbon_slack), _flag(r.stress_exceeded), "no" if r.ribbon_slack > 0 else "yes"]
            for r in g.itertuples()]
    return text + "\n\n" + md_table(["mass (kg)", "peak (km)", "residual (km)", "residual per tonne (km)",
                                     "max stress / design", "ribbon slack", "stress exceeded", "valid"], rows)


def _member(row) -> str:
    """'ascend' / 'descend' from the run file's name, else the direction."""
    name = str(getattr(row, "path", "")).rsplit("/", 1)[-1].removesuffix(".nc")
    return name or ("up" if row.climber_end_km > row.climber_start_km else "down")


def _upper(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_upper")
    if g.empty:
        return fill(T, "not_computed", case="transit_upper")
    up = g[g["climber_end_km"] > g["climber_start_km"]]
    down = g[g["climber_end_km"] < g["climber_start_km"]]
    braking = len(up) and len(down) and up["drive_work_GJ"].iloc[0] < 0 < down["drive_work_GJ"].iloc[0]
    work = (fill(T, "work.signs", work_up=up["drive_work_GJ"].iloc[0], work_down=down["drive_work_GJ"].iloc[0])
            if braking else fill(T, "work.plain", work=list(g["drive_work_GJ"])))
    ref = _reference(cat)
    res = g["residual_amplitude_km"]
    fields = {"mass_kg": g["climber_mass_kg"].iloc[0], "speed_kmh": g["climber_speed_km_h"].iloc[0],
              "residual_lo": res.min(), "residual_hi": res.max(), "force_hi": g["drive_peak_force_kN"].max(),
              "work": work}
    if ref is None:
        text = fill(T, "upper.text.no_ground", **fields)
    else:
        length = (g["climber_end_km"] - g["climber_start_km"]).abs().mean()
        text = fill(T, "upper.text", **fields, ratio_lo=res.min() / ref["residual_amplitude_km"],
                    ratio_hi=res.max() / ref["residual_amplitude_km"], residual_ground=ref["residual_amplitude_km"],
                    length_ratio=length / abs(ref["climber_end_km"] - ref["climber_start_km"]),
                    force_ground=ref["drive_peak_force_kN"])
    rows = [[_member(r), fmt(r.climber_start_km, "{:.0f}"), fmt(r.climber_end_km, "{:.0f}"),
             fmt(r.transit_end_h - r.climber_depart_h, "{:.1f}"), _km(r.peak_dynamic_km),
             _km(r.residual_amplitude_km), fmt(r.drive_peak_force_kN, "{:.3f}"), fmt(r.drive_work_GJ, "{:+.2f}")]
            for r in g.itertuples()]
    return text + "\n\n" + md_table(["member", "from s (km)", "to s (km)", "trip (h)", "peak (km)",
                                     "residual (km)", "drive peak force (kN)", "drive work (GJ)"], rows)


def _departure(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_departure", "climber_depart_h")
    if g.empty:
        return fill(T, "not_computed", case="transit_departure")
    phase = (g["climber_depart_h"] / g["first_mode_period_h"]).values
    res = g["residual_amplitude_km"].values
    lo, hi = int(np.argmin(res)), int(np.argmax(res))
    ref = _reference(cat)
    single = (fill(T, "departure.single", single_km=ref["residual_amplitude_km"],
                   spread_ratio=(res[hi] - res[lo]) / ref["residual_amplitude_km"],
                   step=float(np.median(np.diff(phase))) if len(phase) > 1 else None)
              if ref is not None else fill(T, "departure.no_single"))
    text = fill(T, "departure.text", mass_kg=g["climber_mass_kg"].iloc[0], speed_kmh=g["climber_speed_km_h"].iloc[0],
                residual_lo=res[lo], phase_lo=phase[lo], residual_hi=res[hi], phase_hi=phase[hi],
                spread=res[hi] - res[lo], half_sum=0.5 * (res[hi] + res[lo]), half_spread=0.5 * (res[hi] - res[lo]),
                single=single)
    rows = [[fmt(r.climber_depart_h, "{:.3f}"), fmt(p, "{:.3f}"), _km(r.peak_dynamic_km),
             _km(r.residual_amplitude_km)] for r, p in zip(g.itertuples(), phase)]
    return text + "\n\n" + md_table(["departure (h)", "departure / T_1", "peak (km)", "residual (km)"], rows)


def _pair(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_pair", "climber_spacing_h")
    if g.empty:
        return fill(T, "not_computed", case="transit_pair")
    periods = (g["climber_spacing_h"] / g["first_mode_period_h"]).values
    res = g["residual_amplitude_km"].values
    lo, hi = int(np.argmin(res)), int(np.argmax(res))
    ref = _reference(cat)
    single_km = ref["residual_amplitude_km"] if ref is not None else math.nan
    single = (fill(T, "pair.single", single_km=single_km, ratio_lo=res[lo] / single_km, ratio_hi=res[hi] / single_km)
              if ref is not None else fill(T, "pair.no_single"))
    text = fill(T, "pair.text", mass_kg=g["climber_mass_kg"].iloc[0], speed_kmh=g["climber_speed_km_h"].iloc[0],
                residual_lo=res[lo], spacing_lo_periods=periods[lo], spacing_lo_h=g["climber_spacing_h"].iloc[lo],
                residual_hi=res[hi], spacing_hi_periods=periods[hi], single=single)
    if abs(periods[lo] - 0.5) <= HALF_PERIOD_TOLERANCE:
        text += " " + fill(T, "pair.half_period")
    rows = [[fmt(r.climber_spacing_h, "{:.3f}"), fmt(p, "{:.2f}"), _km(r.peak_dynamic_km),
             _km(r.residual_amplitude_km), fmt(r.residual_amplitude_km / single_km, "{:.2f}")]
            for r, p in zip(g.itertuples(), periods)]
    return text + "\n\n" + md_table(["spacing (h)", "spacing / T_1", "peak (km)", "residual (km)",
                                     "residual / one climber's"], rows)


def _drive(runs: pd.DataFrame, ref) -> str:
    reference = ""
    if ref is not None:
        speed = _rows(runs, "transit_speed", "climber_speed_km_h")
        work = speed["drive_work_GJ"]
        reference = fill(T, "drive.reference", mass_kg=ref["climber_mass_kg"], speed_kmh=ref["climber_speed_km_h"],
                         force_kn=ref["drive_peak_force_kN"],
                         force_per_kg=1e3 * ref["drive_peak_force_kN"] / ref["climber_mass_kg"],
                         power_kw=ref["drive_peak_power_kW"], work_gj=ref["drive_work_GJ"],
                         work_mj_per_kg=1e3 * ref["drive_work_GJ"] / ref["climber_mass_kg"],
                         work_spread_pct=100.0 * (work.max() - work.min()) / work.abs().max(),
                         power_lo=speed["drive_peak_power_kW"].iloc[0], power_hi=speed["drive_peak_power_kW"].iloc[-1])
    f, p = runs.loc[runs["drive_peak_force_kN"].idxmax()], runs.loc[runs["drive_peak_power_kW"].idxmax()]
    text = fill(T, "drive.text", reference=reference, n=len(runs), force_max=f["drive_peak_force_kN"],
                force_max_mass=f["climber_mass_kg"], power_max=p["drive_peak_power_kW"],
                power_max_mass=p["climber_mass_kg"], power_max_speed=p["climber_speed_km_h"])
    rows = [[case, str(len(g)), fmt(g["drive_peak_force_kN"].max(), "{:.2f}"),
             fmt(g["drive_peak_power_kW"].max(), "{:.0f}"),
             f"{fmt(g['drive_work_GJ'].min(), '{:+.2f}')} .. {fmt(g['drive_work_GJ'].max(), '{:+.2f}')}"]
            for case, g in runs.groupby("case", sort=False)]
    return text.strip() + "\n\n" + md_table(["case", "runs", "largest peak force (kN)", "largest peak power (kW)",
                                     "work (GJ, least .. most)"], rows)


def _limits(runs: pd.DataFrame, ref, omega: float, omega_from: str) -> str:
    row = ref if ref is not None else (runs.iloc[0] if len(runs) else None)
    if row is None:
        return fill(T, "limits.no_run", omega=omega, omega_from=omega_from)
    coriolis = 2.0 * row["climber_mass_kg"] * omega * row["climber_speed_km_h"] / 3.6  # N; km/h -> m/s
    return fill(T, "limits.text", mass_kg=row["climber_mass_kg"], speed_kmh=row["climber_speed_km_h"],
                coriolis_n=coriolis, omega=omega, omega_from=omega_from, force_kn=row["drive_peak_force_kN"],
                coriolis_ratio=coriolis / (1e3 * row["drive_peak_force_kN"]))


CASES = ("transit_speed", "transit_mass", "transit_upper", "transit_departure", "transit_pair")
SUBSECTIONS = (("speed", _speed, "timeline"), ("mass", _mass, "stress"), ("upper", _upper, None),
               ("departure", _departure, None), ("pair", _pair, "amplitude"))
CAPTIONS = {"timeline": "station and climbers against time, speed sweep",
            "stress": "ribbon stress during the heaviest transit without a flag",
            "amplitude": "peak and residual oscillation of the five studies"}


def transit_markdown(cat: pd.DataFrame, figures: dict | None = None, omega_rad_s: float | None = None) -> str:
    """Section "Moving climbers (thesis 5.2)": speed, mass, upper ribbon, departure phase, pair spacing.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog (one row per run, thesis units) of any subset of the five transit cases; other rows are
        ignored.
    figures : dict of str to str, optional
        ``"timeline"``, ``"amplitude"``, ``"stress"`` -> the PNG's path relative to the report; a missing
        figure is not embedded.
    omega_rad_s : float, optional
        Spin rate (rad/s) of the Coriolis estimate; default: the catalog's preset (:func:`spin_rate`).

    Returns
    -------
    str
    """
    figures = figures or {}
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    parts = [fill(T, "heading")]
    if runs.empty:
        return "\n\n".join(parts + [fill(T, "nothing")])
    first = runs.iloc[0]
    parts.append(fill(T, "intro", preset=first.get("preset", "—"), station_mass_t=first.get("station_mass_t"),
                      n_modes=first.get("n_modes"), method=first.get("method", "—"),
                      period_h=first.get("first_mode_period_h")))
    for name, section, figure in SUBSECTIONS:
        parts += [fill(T, f"{name}.heading"), section(runs)]
        # a figure beside its case's numbers; the amplitude summary whichever cases there are
        if figure in figures and (figure == "amplitude" or not _rows(runs, f"transit_{name}").empty):
            parts.append(f"![{CAPTIONS[figure]}]({figures[figure]})")
    ref = _reference(runs)
    omega, omega_from = ((omega_rad_s, "given") if omega_rad_s is not None
                         else spin_rate(first.get("preset")))
    parts += [fill(T, "drive.heading"), _drive(runs, ref),
              fill(T, "energy", drift_max=runs["energy_drift_relative"].max(), n=len(runs)),
              fill(T, "limits.heading"), _limits(runs, ref, omega, omega_from)]
    return "\n\n".join(parts)


def studies_report(cat: pd.DataFrame, figures: dict | None = None, extra_sections: list[str] = ()) -> str:
    """The whole ``report/STUDIES.md``: its head, the transit section, then the later studies' sections.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog of the studies' cases.
    figures : dict of str to str, optional
        Figure name -> path relative to ``report/`` (see :func:`transit_markdown`).
    extra_sections : sequence of str, optional
        Markdown sections appended after the transit section, in order (e.g.
        :func:`sepipe.rendering.report.control.control_markdown`).

    Returns
    -------
    str
    """
    return "\n\n".join([fill(T, "studies.head"), transit_markdown(cat, figures), *extra_sections]) + "\n"
