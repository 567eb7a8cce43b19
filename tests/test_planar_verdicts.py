"""The planar section's numbers and verdicts (sepipe.analysis.planar_verdicts) by value, on small hand-made
frames whose answers are worked out by hand beside each assertion."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import planar_verdicts as pv


def test_converged_index_needs_every_later_change_below_the_threshold():
    # changes: 10 %, 0.009 %, 0.0009 %: converged from index 1
    assert pv.converged_index([1.0, 1.1, 1.1001, 1.10011]) == 1
    # 0.05 % then 1 %: an early small change does not count when a later one is large
    assert pv.converged_index([1.0, 1.0005, 1.0106, 1.0107]) == 2
    assert pv.converged_index([1.0, 2.0]) is None
    assert pv.converged_index([5.0]) is None
    # the change is relative to the next value: 1 -> 1.0011 is 0.1099 % (not below 0.1 %), 0.2 % threshold passes
    assert pv.converged_index([1.0, 1.0011]) is None
    assert pv.converged_index([1.0, 1.0011], tol_pct=0.2) == 0


def _conv() -> pd.DataFrame:
    rows = [("legendre_log", 6, 1, "pendulum", "in", 170.6999), ("legendre_log", 4, 1, "pendulum", "in", 170.62),
            ("legendre_log", 8, 1, "pendulum", "in", 170.70033), ("fem", 400, 1, "pendulum", "in", 170.6976),
            ("fem", 100, 1, "pendulum", "in", 170.5), ("legendre_log", 8, 2, "out_of_plane_pendulum", "out", 23.7),
            ("legendre_log", 6, 2, "out_of_plane_pendulum", "out", 23.8)]
    return pd.DataFrame(rows, columns=["method", "resolution", "mode", "label", "plane", "period_h"])


def test_pendulum_convergence_and_finest_modes():
    c = pv.pendulum_convergence(_conv())
    # 4 -> 6: 0.0468 %, 6 -> 8: 0.00025 %, both below 0.1 %: converged from N = 4 (the unsorted input sorted)
    assert c.n_conv == 4 and c.tol == 0.1
    assert c.fem_elements == 400  # the finest mesh, not the last row
    assert c.fem_diff == pytest.approx(abs(170.6976 / 170.70033 - 1))
    assert [r[0] for r in c.rows] == [4, 6, 8, 100, 400]
    assert c.rows[0][1] == 170.62 and math.isnan(c.rows[0][2]) and c.rows[-1][2] == 170.6976
    assert pv.pendulum_convergence(_conv(), tol_pct=0.01).n_conv == 6  # 0.0468 % no longer counts
    assert pv.pendulum_convergence(_conv()[lambda d: d["method"] == "legendre_log"]) is None  # no FEM
    assert pv.finest_modes(_conv()) == ((1, "pendulum", "in", 170.70033), (2, "out_of_plane_pendulum", "out", 23.7))
    assert pv.finest_modes(_conv().iloc[:0]) == ()


def _periods() -> pd.DataFrame:
    rows = []
    for param, value, pend in (("station_mass_t", 1000.0, 178.7), ("station_mass_t", 50.0, 169.2),
                               ("station_mass_t", 200.0, 170.7), ("counterweight_scale", 1.5, 150.0),
                               ("counterweight_scale", 0.9, 190.0)):
        rows.append(dict(parameter=param, value=value, pendulum_period_h=pend, out_of_plane_pendulum_period_h=23.7,
                         rigid_pendulum_period_h=pend - 40, lateral_no_coriolis_period_h=pend - 16,
                         longitudinal_period_h=5.18, longitudinal_model_period_h=pend / 30))
    return pd.DataFrame(rows)


def test_mode_periods_pick_the_baseline_station():
    m = pv.mode_periods(_periods(), 200.0)
    assert (m.station, m.pendulum, m.rigid, m.no_coriolis, m.lon_planar) == (200.0, 170.7, 170.7 - 40, 170.7 - 16,
                                                                             5.18)
    assert m.lon_model == pytest.approx(170.7 / 30)
    assert pv.mode_periods(_periods(), 300.0) is None


def _catalog() -> pd.DataFrame:
    rows = []
    for n, peak, end in ((5, 0.19054, 0.5), (2, 0.15, 0.1), (4, 0.1903, 0.3), (3, 0.189, 0.2), (6, 0.19058, 0.5001)):
        rows.append(dict(case="planar_convergence", n_modes=n, libration_peak_deg=peak,
                         libration_residual_pendulum_deg=end, climber_mass_kg=2000.0, climber_speed_km_h=200.0,
                         duration_h=240.0, energy_drift_relative=1e-11, angular_momentum_balance_relative=1e-3,
                         along_track_peak_km=119.0))
    for v, end, res in ((800.0, 50.0, 0.3), (100.0, 350.0, 0.05), (200.0, 175.0, 0.01)):
        rows.append(dict(case="planar_transit_time", n_modes=7, climber_speed_km_h=v, climber_depart_h=10.0,
                         transit_end_h=10.0 + end, pendulum_period_h=175.0, libration_peak_deg=2 * res,
                         libration_residual_pendulum_deg=res, libration_residual_pendulum_counterweight_deg=res,
                         climber_mass_kg=3000.0, angular_momentum_balance_relative=2e-5))
    for m, res in ((2000.0, 0.4), (500.0, 0.1), (1000.0, 0.2)):
        rows.append(dict(case="planar_transit_mass", n_modes=7, climber_mass_kg=m, climber_speed_km_h=500.0,
                         libration_peak_deg=res, libration_residual_pendulum_deg=res, along_track_peak_km=m / 100,
                         angular_momentum_balance_relative=3e-5))
    for s, res in ((175.0, 0.3), (0.0, 0.2), (80.0, 0.01)):
        rows.append(dict(case="planar_pair", n_modes=7, climber_spacing_h=s, pendulum_period_h=175.0,
                         climber_mass_kg=1000.0, climber_speed_km_h=400.0, libration_peak_deg=0.3,
                         libration_residual_pendulum_deg=res, angular_momentum_balance_relative=4e-5))
    for st, res in ((1000.0, 0.07), (50.0, 0.06)):
        rows.append(dict(case="planar_station_mass", n_modes=7, station_mass_t=st, climber_mass_kg=4000.0,
                         climber_speed_km_h=300.0, libration_residual_pendulum_deg=res,
                         angular_momentum_balance_relative=1e-5))
    cat = pd.DataFrame(rows)
    cat["dynamics"] = "planar"
    cat["climber_angular_momentum_gain"] = [1.0 + k * 1e-4 for k in range(len(cat))]
    return cat


def test_libration_convergence():
    r = pv.libration_convergence(_catalog())
    # peak: 2->3 26 %, 3->4 0.69 %, 4->5 0.13 %, 5->6 0.02 %: from N = 5; end: 0.5 -> 0.5001 only: from N = 5
    assert (r.n_peak, r.n_end, r.n_used) == (5, 5, 7)
    assert (r.mass, r.speed, r.duration, r.tol) == (2.0, 200.0, 240.0, 0.1)
    assert [row[0] for row in r.rows] == [2, 3, 4, 5, 6] and r.rows[0][1:3] == (0.15, 0.1)
    cat = _catalog()
    cat.loc[(cat["case"] == "planar_convergence") & (cat["n_modes"] == 6), "libration_peak_deg"] = 0.2
    assert pv.libration_convergence(cat).n_peak is None  # 5 -> 6 now changes 5 %
    assert pv.libration_convergence(cat[cat["case"] != "planar_transit_time"]).n_used is None
    assert pv.libration_convergence(cat[cat["case"] != "planar_convergence"]) is None


def test_transit_time_mass_and_pair():
    t = pv.transit_time(_catalog())
    # rows by speed: 100 (2 periods, 0.05), 200 (1 period, 0.01), 800 (2/7 period, 0.3)
    assert (t.mass, t.best, t.best_ratio, t.worst) == (3.0, 0.01, 1.0, 0.3)
    assert t.worst_ratio == pytest.approx(50.0 / 175.0)
    assert [row[0] for row in t.rows] == [100.0, 200.0, 800.0] and t.rows[0][1] == 2.0
    m = pv.mass_linearity(_catalog())
    assert m.masses == (0.5, 1.0, 2.0) and m.per_tonne == pytest.approx((0.2, 0.2, 0.2)) and m.speed == 500.0
    assert m.linearity == pytest.approx(1.0)
    p = pv.pair_phasing(_catalog())
    # spacings 0, 80, 175 h: 80 / 175 = 0.457 is nearest half a period, 0 nearest zero
    assert (p.half, p.zero, p.mass, p.speed) == (0.01, 0.2, 1.0, 400.0)
    assert p.half_pct == pytest.approx(5.0)
    empty = pd.DataFrame({"case": []})
    assert pv.transit_time(empty) is None and pv.mass_linearity(empty) is None and pv.pair_phasing(empty) is None


def test_mass_periods():
    r = pv.mass_periods(_catalog(), _periods())
    assert (r.light, r.heavy, r.light_period, r.heavy_period) == (50.0, 1000.0, 169.2, 178.7)
    assert (r.cw_lo, r.cw_hi, r.cw_lo_period, r.cw_hi_period) == (0.9, 1.5, 190.0, 150.0)
    assert (r.mass, r.speed) == (4.0, 300.0)  # the climb of the first station-mass run
    assert [row[0] for row in r.station_rows] == [50.0, 200.0, 1000.0]
    assert [row[-1] for row in r.station_rows] == [0.06, None, 0.07]  # 200 t has no run
    assert r.station_rows[0][1:6] == (169.2, 129.2, 23.7, 5.18, pytest.approx(169.2 / 30))
    assert [row[-1] for row in r.counterweight_rows] == [None, None]  # no planar_counterweight runs
    only_station = pv.mass_periods(pd.DataFrame({"case": []}), _periods()[lambda d: d["parameter"] != "counterweight_scale"])
    assert only_station.cw_lo is None and only_station.counterweight_rows == () and only_station.mass is None
    assert pv.mass_periods(_catalog(), _periods().iloc[:0]) is None


def test_budget_uses_the_most_common_n():
    b = pv.budget(_catalog())
    # N = 7 in 11 of the 16 rows (rows 5-15): gains 1.0005 to 1.0015, balance max of 2e-5, 3e-5, 4e-5, 1e-5
    assert b.n == 7
    assert (b.gain_min, b.gain_max) == (pytest.approx(1.0005), pytest.approx(1.0015))
    assert b.balance == 4e-5
    assert pv.budget(pd.DataFrame({"case": []})) is None
    assert pv.budget(_catalog().assign(dynamics="longitudinal")) is None
