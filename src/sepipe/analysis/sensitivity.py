"""One-at-a-time sensitivity of the thesis baseline and the static / linear checks of the reproduction report.

Every number of ``report/REPRODUCTION.md`` that is not read from the pipeline's runs is computed here:

* :func:`sensitivity_table`: change ONE modelling or input choice of the thesis baseline (m_s = 200 t, from
  rest, N = 5, 24 h) and simulate; :data:`ITEMS` lists the choices as (label, Hydra overrides).
* :func:`attribution_table`: static equilibrium offset of the station for each printed constant made
  consistent in the thesis preset, or made thesis-like in the consistent preset (no time integration).
* :func:`design_checks`: chapter-2 numbers (330 t, 990 t, taper ratio, 350 kN, 144,000 km, ...) and the
  first period without a station (Pearson; Cohen & Misra), eq. (4.6) checked against the elastic statics.
* :func:`linear_periods`: first linear period, assumed modes against finite elements.

Results are DataFrames in thesis units (km, t, h, N); :mod:`sepipe.rendering.report` turns them into markdown.
``extra`` overrides (e.g. ``["model.n_modes=3", "sim.duration_h=12"]``) shrink every run for the CI check.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from ..physics.design import counterweight_increment_ratio, counterweight_mass, summary
from ..physics.longitudinal.modal import linear_modes
from ..physics.params import KM, SIDEREAL_DAY_H, TONNE, geo_radius
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.api import build_model, simulate
from ..pipeline.compose import compose
from ..pipeline.parameters import to_params
from . import published
from .metrics import run_metrics
from .tables import deviation_pct, unless_at_rest

BASELINE = ["constants=thesis", "case=baseline"]

# (label, overrides applied to BASELINE); a group override such as "constants=..." replaces the baseline's.
ITEMS: list[tuple[str, list[str]]] = [
    ("baseline", []),
    ("day_sidereal", [f"constants.day_h={SIDEREAL_DAY_H}"]),
    ("geo_radius_derived", ["constants.geo_radius_km=null"]),
    ("lengths_eq_2_15", ["ribbon.lower_length_km=null", "ribbon.upper_length_km=null"]),
    ("counterweight_eq_2_13", ["counterweight.mass_t=null"]),
    ("gravity_derived", ["constants.gravity_m_s2=null"]),
    ("n_modes_10", ["model.n_modes=10"]),
    ("n_modes_20", ["model.n_modes=20"]),
    ("climber_1000kg", ["climber.mass_kg=1000", "climber.radial_inertia=false"]),
    ("climber_1000kg_inertia", ["climber.mass_kg=1000", "climber.radial_inertia=true"]),
    ("rtol_1e-6", ["sim.rtol=1e-6"]),
    ("rtol_1e-12", ["sim.rtol=1e-12"]),
    ("offset_static_load", ["case=station_offset", "sim.initial_station_offset_km=40",
                            "sim.initial_shape=static_load"]),
    ("offset_first_mode", ["case=station_offset", "sim.initial_station_offset_km=40",
                           "sim.initial_shape=first_mode"]),
    ("all_consistent", ["constants=consistent"]),
]
# Row each item is compared with (default: the baseline)
REFERENCE = {"climber_1000kg_inertia": "climber_1000kg", "offset_first_mode": "offset_static_load"}

# Printed thesis value -> derived value: (label, override that makes it consistent, override that breaks it).
# "{R_G}" stands for the preset's own R_G (km): the consistent preset derives R_G from the day, so a sidereal
# day alone would stay consistent; breaking the day keeps R_G at its 24 h value.
INCONSISTENCIES = [
    ("day", [f"constants.day_h={SIDEREAL_DAY_H}"],
     [f"constants.day_h={SIDEREAL_DAY_H}", "constants.geo_radius_km={R_G}"]),
    ("geo_radius", ["constants.geo_radius_km=null"], ["constants.geo_radius_km=42164"]),
    ("lengths", ["ribbon.lower_length_km=null", "ribbon.upper_length_km=null"],
     ["ribbon.lower_length_km=34617", "ribbon.upper_length_km=62001"]),
    ("counterweight", ["counterweight.mass_t=null"], ["counterweight.mass_t=330"]),
    ("gravity", ["constants.gravity_m_s2=null"], ["constants.gravity_m_s2=9.81"]),
]


def merge(base: list[str], overrides: list[str]) -> list[str]:
    """``base`` with ``overrides`` applied; an override replaces a base entry with the same key."""
    keys = [o.split("=", 1)[0] for o in overrides]
    return [b for b in base if b.split("=", 1)[0] not in keys] + list(overrides)


def synchronous_radius_km(cfg) -> float:
    """(mu / Omega^2)^(1/3) of the case (km): where gravity and centrifugal force balance for its Omega."""
    p = to_params(cfg)
    return geo_radius(p.mu, p.Omega) / KM


def station_metrics(cfg, ds) -> dict:
    """Station metrics of one run (km, h) plus the equilibrium offsets and the residual at q = 0 (N)."""
    m = run_metrics(ds)
    p = to_params(cfg)
    ref_radius = p.station_radius / KM
    sync = synchronous_radius_km(cfg)
    keep = ["station_amplitude_km", "station_min_km", "station_max_km", "station_period_h",
            "station_crossing_period_h", "first_mode_period_h", "station_equilibrium_km",
            "counterweight_amplitude_km", "upper_amplitude_km"]
    out = {k: m[k] for k in keep}
    for k in ("station_period_h", "station_crossing_period_h"):  # no period of round-off noise at rest
        out[k] = unless_at_rest(out[k], out["station_amplitude_km"])
    out.update({
        "station_equilibrium_above_sync_km": ref_radius + m["station_equilibrium_km"] - sync,
        "station_reference_above_sync_km": ref_radius - sync,
        "residual_at_zero_N": float(ds.attrs["residual_at_zero_N"]),
        "counterweight_mass_t": p.m_c / TONNE,
        "geo_radius_km": p.R_G / KM,
        "lower_length_km": p.L01 / KM,
        "energy_drift_relative": float(ds.attrs["energy_drift_relative"]),
    })
    return out


def sensitivity_table(items=None, base=None, extra=()) -> pd.DataFrame:
    """Simulate every (label, overrides) of ``items`` (default :data:`ITEMS`) on ``base`` + ``extra``.

    Returns one row per item: its station metrics, the integrator's ``atol_m``, the row it is compared with
    (``reference``, :data:`REFERENCE`) and the changes against it: ``amplitude_change_pct``,
    ``period_change_pct``, ``first_mode_change_pct`` (%) and ``equilibrium_change_km``. Raises KeyError when
    an item's reference is not among ``items``.
    """
    items = ITEMS if items is None else items
    base = BASELINE if base is None else base
    labels = [label for label, _ in items]
    missing = sorted({REFERENCE.get(label, "baseline") for label in labels} - set(labels))
    if missing:
        raise KeyError(f"sensitivity_table: reference item(s) {missing} not among the items")
    rows = []
    for label, overrides in items:
        cfg = compose(merge(merge(base, list(extra)), overrides))
        row = {"label": label, "overrides": " ".join(overrides) or "(none)",
               "reference": REFERENCE.get(label, "baseline"), "n_modes": int(cfg.model.n_modes),
               "atol_m": float(cfg.sim.atol_m)}
        row.update(station_metrics(cfg, simulate(cfg)))
        rows.append(row)
    df = pd.DataFrame(rows).set_index("label", drop=False)
    ref = df.loc[df["reference"]]
    for col, name in (("station_amplitude_km", "amplitude_change_pct"), ("station_period_h", "period_change_pct"),
                      ("first_mode_period_h", "first_mode_change_pct")):
        df[name] = deviation_pct(df[col].values, ref[col].values)
    df["equilibrium_change_km"] = df["station_equilibrium_km"].values - ref["station_equilibrium_km"].values
    return df.reset_index(drop=True)


def equilibrium(cfg, params=None) -> dict:
    """Static equilibrium of a case: station and counterweight offsets (km), residual |Q(0)| (N)."""
    model = build_model(cfg, params)
    eq = solve_equilibrium(model)
    return {"station_equilibrium_km": float(model.probes["station"] @ eq.q / KM),
            "counterweight_equilibrium_km": float(model.probes["counterweight"] @ eq.q / KM),
            "residual_at_zero_N": float(eq.residual_at_zero)}


def attribution_table(extra=()) -> pd.DataFrame:
    """Station equilibrium offset with each printed constant fixed (thesis preset) or broken (consistent).

    Rows: ``direction`` "fix one in thesis" / "break one in consistent", the inconsistency, the offset (km)
    and the counterweight mass the case uses (t). Starting from rest at q = 0, the station oscillates about
    this offset, so the offset sets the size of the motion.
    """
    rows = []
    for direction, preset, k in (("fix one in thesis", "thesis", 1), ("break one in consistent", "consistent", 2)):
        cfg = compose(merge([f"constants={preset}", "case=baseline"], list(extra)))
        rows.append({"direction": direction, "change": "none", **_case_numbers(cfg)})
        rg_km = repr(to_params(cfg).R_G / KM)
        for item in INCONSISTENCIES:
            c = compose(merge([f"constants={preset}", "case=baseline", *extra],
                              [o.replace("{R_G}", rg_km) for o in item[k]]))
            rows.append({"direction": direction, "change": item[0], **_case_numbers(c)})
    return pd.DataFrame(rows)


def _case_numbers(cfg) -> dict:
    p = to_params(cfg)
    return {"counterweight_mass_t": p.m_c / TONNE, "geo_radius_km": p.R_G / KM, "lower_length_km": p.L01 / KM,
            "synchronous_radius_km": synchronous_radius_km(cfg),
            "station_reference_radius_km": p.station_radius / KM, **equilibrium(cfg)}


def zero_offset_counterweight_t(cfg) -> float:
    """Counterweight mass (t) that puts the station's static equilibrium at its reference position."""
    p = to_params(cfg)
    f = lambda mc_t: equilibrium(cfg, p.with_(m_c=mc_t * TONNE))["station_equilibrium_km"]  # noqa: E731
    lo, hi = 0.9 * p.m_c / TONNE, 1.1 * p.m_c / TONNE
    return float(brentq(f, lo, hi, xtol=1e-6))


def first_period_h(cfg) -> float:
    """First linear period about the static equilibrium (h), as :func:`sepipe.modes`."""
    model = build_model(cfg)
    eq = solve_equilibrium(model)
    return float(linear_modes(model, eq.q, 3).period[0] / 3600.0)


def linear_periods(presets=("thesis", "consistent", "earth"), station_masses=(200.0, 0.0), n_modes=(5, 20, 40),
                   n_elements=(500, 3000)) -> pd.DataFrame:
    """First linear period (h) by assumed modes (N) and linear FEM (elements) for each preset and m_s."""
    rows = []
    for preset in presets:
        for ms in station_masses:
            base = [f"constants={preset}", "case=baseline", f"station.mass_t={ms}"]
            for n in n_modes:
                cfg = compose(base + [f"model.n_modes={n}"])
                rows.append({"preset": preset, "station_mass_t": ms, "method": "assumed_modes", "n": n,
                             "first_mode_period_h": first_period_h(cfg)})
            for n in n_elements:
                cfg = compose(base + ["model.method=fem", f"model.n_elements={n}"])
                rows.append({"preset": preset, "station_mass_t": ms, "method": "fem", "n": n,
                             "first_mode_period_h": first_period_h(cfg)})
    return pd.DataFrame(rows)


def uniform_cable_length_km(cfg) -> float:
    """Length (km) at which a uniform, strain-free cable balances with a free top, no counterweight.

    integral_R^r_t (Omega^2 r - mu / r^2) dr = 0 gives r_t^2 + R r_t - 2 R_S^3 / R = 0 with R_S the synchronous
    radius; the tapered design of eq. (2.13) has no such length (m_c > 0 for every finite L).
    """
    p = to_params(cfg)
    rs = geo_radius(p.mu, p.Omega)
    r_top = 0.5 * (-p.R + math.sqrt(p.R**2 + 8.0 * rs**3 / p.R))
    return (r_top - p.R) / KM


def design_checks(preset: str, n_elements: int = 500, n_modes: int = 20) -> list[dict]:
    """Chapter-2 and section-4.6 numbers of one preset: (quantity, published, ours, unit, note) rows."""
    cfg = compose([f"constants={preset}", "case=baseline"])
    p = to_params(cfg)
    s = summary(p)
    mc_of_L = lambda L_km: counterweight_mass(p, L=L_km * KM) / TONNE  # noqa: E731
    D = published.DESIGN
    rows = [
        ("counterweight_mass_t", D["counterweight_mass_t"], s["counterweight_mass_eq_2_13_t"], "t",
         "eq. 2.13 for this preset's L01, L02"),
        ("ribbon_mass_t", D["ribbon_mass_t"], s["ribbon_mass_t"], "t", "integral of eq. 2.4"),
        ("taper_ratio", D["taper_ratio"], s["taper_ratio"], "-", "eq. 2.12"),
        ("tension_geo_kN", D["tension_geo_kN"], s["tension_geo_kN"], "kN", "sigma A at the station"),
        ("lower_length_km", D["lower_length_km"], (p.R_G - p.R) / (1 + p.eps0) / KM, "km",
         "eq. 2.15 with this preset's R_G"),
        ("upper_length_km", D["upper_length_km"], s["upper_length_km"], "km", "eq. 2.16 (or printed)"),
        ("geo_altitude_implied_by_L01_km", float("nan"), D["lower_length_km"] * (1 + p.eps0), "km",
         "R_G - R that eq. 2.15 needs for L01 = 34617 km"),
        ("synchronous_radius_km", float("nan"), geo_radius(p.mu, p.Omega) / KM, "km", "(mu / Omega^2)^(1/3)"),
        ("counterweight_144000_km_t", published.COUNTERWEIGHT_144000_KM_T, mc_of_L(144000.0), "t",
         "eq. 2.13 at L = 144,000 km"),
        ("length_for_50t_km", 144000.0, brentq(lambda L: mc_of_L(L) - 50.0, 1.0e5, 1.0e6), "km",
         "L at which eq. 2.13 gives 50 t"),
        ("length_for_1t_km", float("nan"), brentq(lambda L: mc_of_L(L) - 1.0, 1.0e5, 1.0e6), "km",
         "eq. 2.13 reaches 0 only as L -> infinity"),
        ("uniform_cable_length_km", 144000.0, uniform_cable_length_km(cfg), "km",
         "uniform strain-free cable, free top (Pearson's case)"),
    ]
    no_station = [f"constants={preset}", "case=baseline", "station.mass_t=0"]
    rows += [
        ("first_period_no_station_am_h", published.FIRST_PERIOD_NO_STATION_H,
         first_period_h(compose(no_station + [f"model.n_modes={n_modes}"])), "h", f"assumed modes N = {n_modes}"),
        ("first_period_no_station_fem_h", published.FIRST_PERIOD_NO_STATION_H,
         first_period_h(compose(no_station + ["model.method=fem", f"model.n_elements={n_elements}"])), "h",
         f"FEM {n_elements} elements"),
        ("first_period_station_200t_fem_h", published.TABLE_4_1_PERIOD_H[200.0],
         first_period_h(compose([f"constants={preset}", "case=baseline", "station.mass_t=200", "model.method=fem",
                                 f"model.n_elements={n_elements}"])), "h",
         f"m_s = 200 t, FEM {n_elements} elements (published: Table 4.1)"),
    ]
    # eq. 4.6: the rigid-body counterweight increment for a 1000 kg climber at d_e = 20000 km. d_e
    # (climber.position_km) is the unstretched material coordinate; the model puts the climber at radius
    # R + (1 + eps0) d_e, so eq. 4.6 is evaluated at that altitude.
    climb = compose([f"constants={preset}", "case=baseline", "climber.mass_kg=1000", "climber.position_km=20000"])
    pc = to_params(climb)
    alt = (1.0 + pc.eps0) * pc.d_e
    ratio = float(counterweight_increment_ratio(pc, alt))
    printed = float(counterweight_increment_ratio(pc, alt, printed=True))  # eq. (4.6) as printed
    printed_comp = equilibrium(climb, pc.with_(m_c=pc.m_c + printed * pc.m_e))["station_equilibrium_km"]
    with_climber = equilibrium(climb)["station_equilibrium_km"]
    compensated = equilibrium(climb, pc.with_(m_c=pc.m_c + ratio * pc.m_e))["station_equilibrium_km"]
    no_climber = equilibrium(cfg)["station_equilibrium_km"]
    f = lambda dm: equilibrium(climb, pc.with_(m_c=pc.m_c + dm))["station_equilibrium_km"] - no_climber  # noqa
    rows += [
        ("climber_altitude_km", float("nan"), alt / KM, "km", "(1 + eps0) d_e: the climber's altitude in the model"),
        ("eq_4_6_ratio", float("nan"), ratio, "-", "Delta m_c / m_e at that altitude, sepipe.physics.design"),
        ("eq_4_6_printed_ratio", float("nan"), printed, "-", "the same, eq. 4.6 as printed"),
        ("climber_station_shift_printed_km", 0.0, printed_comp, "km", "m_c + printed eq. 4.6 increment"),
        ("station_equilibrium_no_climber_km", float("nan"), no_climber, "km", "station equilibrium offset"),
        ("climber_station_shift_km", float("nan"), with_climber, "km", "station equilibrium, 1000 kg climber"),
        ("climber_station_shift_compensated_km", 0.0, compensated, "km", "same with m_c + eq. 4.6 increment"),
        ("climber_increment_elastic_kg", float("nan"), brentq(f, 0.0, 2.0 * ratio * pc.m_e, xtol=1e-6), "kg",
         "increment that restores the no-climber station position"),
        ("zero_offset_counterweight_t", float("nan"), zero_offset_counterweight_t(cfg), "t",
         "m_c that makes q = 0 the station's equilibrium"),
    ]
    out = []
    for q, pub, ours, unit, note in rows:
        dev = float(deviation_pct(ours, pub)) if pub and np.isfinite(pub) else float("nan")
        out.append({"preset": preset, "quantity": q, "published": pub, "ours": float(ours), "unit": unit,
                    "deviation_pct": dev, "note": note})
    return out


def design_table(presets=("thesis", "consistent", "earth"), n_elements: int = 500, n_modes: int = 20) -> pd.DataFrame:
    """:func:`design_checks` of every preset as one DataFrame (``earth``: the consistent derivation with the
    sidereal day, beside ``consistent``)."""
    return pd.DataFrame([r for pr in presets for r in design_checks(pr, n_elements, n_modes)])
