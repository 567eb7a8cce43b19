"""The planar section of report/STUDIES.md and its figures (rendering/report/planar.py, rendering/planar_figures.py)
on a small synthetic catalog: every number in the text is the catalog's, missing cases say so. The numbers and
verdicts themselves are checked by value in tests/test_planar_verdicts.py."""
from __future__ import annotations

import pandas as pd

from sepipe.rendering import planar_figures
from sepipe.rendering.report import planar


def _catalog() -> pd.DataFrame:
    T = 170.7
    rows = []
    for n, peak in zip((2, 3, 4, 5, 6), (0.15, 0.189, 0.1903, 0.19054, 0.19058)):
        rows.append(dict(case="planar_convergence", n_modes=n, libration_peak_deg=peak,
                         libration_residual_pendulum_deg=peak / 2, climber_mass_kg=2000.0, climber_speed_km_h=200.0,
                         duration_h=240.0, energy_drift_relative=1e-11, along_track_peak_km=119.0))
    for v, res in ((100.0, 0.05), (200.0, 0.02), (800.0, 0.3)):
        end = 34650.0 / v + 1 / 6
        rows.append(dict(case="planar_transit_time", n_modes=6, climber_speed_km_h=v, climber_depart_h=0.0,
                         transit_end_h=end, pendulum_period_h=T, libration_peak_deg=2 * res,
                         libration_residual_pendulum_deg=res, libration_residual_pendulum_counterweight_deg=0.9 * res,
                         climber_mass_kg=2000.0))
    for m in (500.0, 1000.0, 2000.0):
        rows.append(dict(case="planar_transit_mass", climber_mass_kg=m, climber_speed_km_h=500.0,
                         libration_peak_deg=m * 1e-4, libration_residual_pendulum_deg=m * 1e-4,
                         along_track_peak_km=m / 100, pendulum_period_h=T, transit_end_h=70.0, climber_depart_h=0.0,
                         libration_residual_pendulum_counterweight_deg=m * 0.9e-4))
    for s, res in ((0.0, 0.2), (T / 2, 0.01)):
        rows.append(dict(case="planar_pair", climber_spacing_h=s, pendulum_period_h=T, climber_mass_kg=1000.0,
                         climber_speed_km_h=500.0, libration_peak_deg=0.3, libration_residual_pendulum_deg=res,
                         libration_residual_pendulum_counterweight_deg=res))
    cat = pd.DataFrame(rows)
    cat["dynamics"] = "planar"
    cat["climber_angular_momentum_gain"] = 1.0001
    cat["angular_momentum_balance_relative"] = 2e-5
    cat["n_modes"] = cat["n_modes"].fillna(6)
    return cat


def _tables():
    conv = pd.DataFrame([dict(method=m, resolution=r, mode=1, label="pendulum", plane="in", period_h=p)
                         for m, r, p in (("legendre_log", 4, 170.62), ("legendre_log", 6, 170.6999),
                                         ("legendre_log", 8, 170.70033), ("fem", 400, 170.6976))])
    periods = pd.DataFrame([dict(parameter="station_mass_t", value=v, pendulum_period_h=170.7 + (v - 200.0) / 100,
                                 out_of_plane_pendulum_period_h=23.71, longitudinal_period_h=5.18,
                                 rigid_pendulum_period_h=132.5, lateral_no_coriolis_period_h=154.2,
                                 longitudinal_model_period_h=5.758, lateral_2_period_h=11.3,
                                 counterweight_mass_t=329.7) for v in (50.0, 200.0, 1000.0)])
    return conv, periods


def test_section_numbers_come_from_the_inputs():
    conv, periods = _tables()
    text = planar.planar_markdown(_catalog(), conv, periods, {"libration": "f/lib.png"})
    assert "170.70 h" in text and "23.71 h" in text and "132.49" not in text and "132.50 h" in text
    assert "5.758 h" in text and "5.180 h" in text  # the Coriolis shift of the first longitudinal period
    assert "from N = 5 on" in text  # peak libration: 4 -> 5 changes 0.13 %, 5 -> 6 0.02 %
    assert "5.0 % of the 0.2000 deg" in text  # the pair at half a period
    assert "![libration during and after climbs](f/lib.png)" in text
    assert "1.00010 to 1.00010" in text
    assert "from 50 t to 1000 t of station the pendulum period goes from 169.2 h to 178.7 h".lower() in text.lower()
    assert "no counterweight scale rows" in text


def test_no_unfilled_fields():
    conv, periods = _tables()
    for cat in (_catalog(), pd.DataFrame({"case": []})):
        text = planar.planar_markdown(cat, conv, periods, {"libration": "f/lib.png"})
        assert "{" not in text and "}" not in text and "nan" not in text.lower().split()


def test_missing_cases_are_named():
    conv, periods = _tables()
    text = planar.planar_markdown(pd.DataFrame({"case": []}), conv, periods, {})
    for case in ("planar_convergence", "planar_transit_time", "planar_transit_mass", "planar_pair"):
        assert f"case {case} is not in the catalog" in text


def test_figures(tmp_path):
    conv, periods = _tables()
    assert planar_figures.plot_residual(_catalog(), tmp_path / "r.png").stat().st_size > 1000
    assert planar_figures.plot_periods(periods, tmp_path / "p.png").stat().st_size > 1000
    assert planar_figures.plot_libration([], [], tmp_path / "l.png").stat().st_size > 1000
