"""The moving-climber study's rendering: the report section's numbers come from the catalog, missing cases read
"not computed", and the three figures draw from a real (tiny) transit run.

The catalog here is synthetic (plausible thesis-preset numbers, not results); the tiny run is a 500 km/h trip
over the last 4617 km to the station, N = 2, about a second.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import sepipe
from sepipe.physics.params import HOUR
from sepipe.rendering.report.transit import spin_rate, studies_report, transit_markdown
from sepipe.rendering.transit_figures import plot_amplitudes, plot_stress, plot_timeline

PERIOD_H = 5.754
OMEGA = 2.0 * math.pi / (24.0 * HOUR)  # thesis preset: one turn per 24 h
FIGURES = {"timeline": "../figures/studies/transit_timeline.png",
           "amplitude": "../figures/studies/transit_amplitude.png",
           "stress": "../figures/studies/transit_stress.png"}


def _row(case, speed=200.0, mass=1000.0, depart=0.0, spacing=0.0, count=1, start=0.0, end=34617.0,
         residual=None, path=""):
    """One catalog row; the residual defaults to 0.95 km per tonne and per 200 km/h (about linear)."""
    if residual is None:
        residual = 0.95 * (mass / 1000.0) * (speed / 200.0)
    trip = abs(end - start) / speed + 1.0 / 6.0
    force = mass * 9.86e-3 if start == 0.0 else mass * 0.62e-3
    return dict(case=case, preset="thesis", method="assumed_modes", n_modes=8, station_mass_t=200.0,
                climber_speed_km_h=speed, climber_mass_kg=mass, climber_depart_h=depart,
                climber_spacing_h=spacing, climber_count=count, climber_start_km=start, climber_end_km=end,
                first_mode_period_h=PERIOD_H, transit_end_h=depart + (count - 1) * spacing + trip,
                duration_h=depart + (count - 1) * spacing + trip + 24.0, peak_dynamic_km=1.02 * residual,
                residual_amplitude_km=residual, peak_displacement_km=6.75 * mass / 1000.0,
                max_stress_ratio=1.006 + 5e-6 * mass, stress_exceeded=0.0, ribbon_slack=0.0,
                drive_peak_force_kN=force, drive_peak_power_kW=force * speed / 3.6,
                drive_work_GJ=count * 48.45 * mass / 1000.0 * (1 if end > start else -1) * (1 if start == 0 else 0.4),
                energy_drift_relative=3e-12, path=path)


def catalog() -> pd.DataFrame:
    rows = [_row("transit_speed", speed=v) for v in (50.0, 100.0, 200.0, 500.0)]
    rows += [_row("transit_mass", mass=m) for m in (100.0, 1000.0, 5000.0, 10000.0, 20000.0)]
    rows += [_row("transit_upper", start=34617.0, end=96618.0, residual=0.258, path="/x/ascend.nc"),
             _row("transit_upper", start=96618.0, end=34617.0, residual=0.264, path="/x/descend.nc")]
    rows += [_row("transit_departure", depart=f * PERIOD_H, residual=4.26 + 0.9 * math.cos(2 * math.pi * f))
             for f in (0.0, 0.25, 0.5, 0.75)]
    rows += [_row("transit_pair", count=2, spacing=f * PERIOD_H, residual=r)
             for f, r in ((0.0, 1.91), (0.25, 1.33), (0.5, 0.104), (0.75, 1.40), (1.0, 1.86))]
    cat = pd.DataFrame(rows)
    heavy = cat["case"].eq("transit_mass") & cat["climber_mass_kg"].ge(10000.0)
    cat.loc[heavy, "ribbon_slack"] = 1.0
    cat.loc[cat["case"].eq("transit_mass") & cat["climber_mass_kg"].eq(20000.0), "stress_exceeded"] = 1.0
    return cat


def text(cat) -> str:
    return transit_markdown(cat, FIGURES, omega_rad_s=OMEGA)


def test_numbers_come_from_the_catalog():
    cat = catalog()
    base = text(cat)
    assert "## Moving climbers (thesis 5.2)" in base
    # the best pair spacing and its residual: the row of the least residual
    assert "smallest, 0.104 km, at a spacing of 0.50 T_1" in base
    # a changed value shows in the text, and what is derived from it follows
    cat.loc[cat["case"].eq("transit_pair") & cat["climber_spacing_h"].eq(0.25 * PERIOD_H),
            "residual_amplitude_km"] = 0.0123
    changed = text(cat)
    assert "smallest, 0.012 km, at a spacing of 0.25 T_1" in changed and "0.104 km, at" not in changed
    # residual vs speed: ratio and power-law exponent computed, not assumed
    assert "from 50 to 500 km/h (x10) it grows x10" in base and "exponent 1.00, about linear" in base
    cat.loc[cat["case"].eq("transit_speed") & cat["climber_speed_km_h"].eq(500.0), "residual_amplitude_km"] = 9.5
    assert "it grows x40" in text(cat) and "more than linear" in text(cat)


def test_flags_best_phase_and_energy_balance():
    cat = catalog()
    out = text(cat)
    assert "goes slack (a compressive stress somewhere) first at 10000 kg" in out
    assert "design stress at 20000 kg" in out
    cat.loc[cat["case"].eq("transit_mass") & cat["climber_mass_kg"].eq(5000.0), "ribbon_slack"] = 1.0
    assert "first at 5000 kg" in text(cat)
    # departure: least residual at phase 0.5 (cos = -1), most at 0; spread 1.8 km
    assert "from 3.360 km (departing at 0.500 T_1) to 5.160 km (at 0.000 T_1), a spread of 1.800 km" in out
    cat["energy_drift_relative"] = 3e-12
    cat.loc[cat.index[3], "energy_drift_relative"] = 4.5e-9
    assert "to 4.5e-09 of the work at most" in text(cat)


def test_coriolis_force_of_the_reference_climber():
    out = text(catalog())
    coriolis = 2.0 * 1000.0 * OMEGA * 200.0 / 3.6  # N: 2 m Omega v, v = 200 km/h
    assert f"it is {coriolis:.2f} N" in out and "along-track (lateral)" in out
    assert f"{coriolis / 9860.0:.1e} of the drive's peak radial force" in out


def test_spin_rate_from_the_preset():
    omega, source = spin_rate("thesis")
    assert omega == pytest.approx(OMEGA, rel=1e-12) and "thesis" in source  # day_h = 24 in the thesis preset
    omega, source = spin_rate("no_such_preset")
    assert omega == pytest.approx(7.2921e-5, rel=1e-4) and "sidereal" in source


def test_missing_cases_read_not_computed():
    cat = catalog()
    partial = text(cat[cat["case"].isin(["transit_mass"])])
    for case in ("transit_speed", "transit_upper", "transit_departure", "transit_pair"):
        assert f"_Not computed: case `{case}` is not in the catalog._" in partial
    assert "`transit_mass` is not in" not in partial and "first at 10000 kg" in partial
    assert "timeline.png" not in partial  # no figure of a case that is absent
    assert "no transit case" in text(pd.DataFrame({"case": ["baseline"]}))
    assert "no transit case" in text(pd.DataFrame())


def test_studies_report_has_head_and_figures():
    doc = studies_report(catalog(), FIGURES)
    assert doc.startswith("# Studies beyond the thesis") and "make_studies_report" in doc
    assert "snakemake -j2" in doc
    for path in FIGURES.values():
        assert f"]({path})" in doc


@pytest.fixture(scope="module")
def tiny_run():
    cfg = sepipe.compose(["constants=thesis", "case=transit_speed", "model.n_modes=2", "climber.start_at=null",
                          "climber.start_km=30000", "climber.speed_km_h=500", "sim.after_arrival_h=1"])
    return sepipe.simulate(cfg)


def test_figures_draw(tmp_path, tiny_run):
    ds = tiny_run
    assert ds.attrs["climber_motion"] == "transit" and float(ds["climber_position"].max()) == pytest.approx(34617.0)
    cat = catalog()
    paths = [plot_timeline([ds, ds], ["500 km/h", "again"], tmp_path / "timeline.png"),
             plot_amplitudes(cat, tmp_path / "amplitude.png"),
             plot_amplitudes(cat[cat["case"].eq("transit_upper")], tmp_path / "amplitude_empty.png"),
             plot_stress(ds, tmp_path / "stress.png")]
    for p in paths:
        assert p.is_file() and p.stat().st_size > 10_000, p
    assert np.isfinite(ds["ribbon_stress"].values).all()
