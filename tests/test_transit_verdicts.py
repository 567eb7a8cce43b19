"""The transit section's numbers and verdicts (sepipe.analysis.transit_verdicts, sepipe.analysis.transit_drive)
by value, on a small hand-made catalog whose answers are worked out by hand beside each assertion; and the rendering of the same records
leaves no template field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import transit_drive as td
from sepipe.analysis import transit_verdicts as tv
from sepipe.rendering.report.transit import transit_markdown


def _row(case, **kw) -> dict:
    base = dict(case=case, climber_mass_kg=1000.0, climber_speed_km_h=200.0, climber_depart_h=0.0, transit_end_h=5.0,
                first_mode_period_h=4.0, climber_start_km=0.0, climber_end_km=50.0, residual_amplitude_km=1.0,
                peak_dynamic_km=1.1, peak_displacement_km=10.0, drive_peak_force_kN=4.0, drive_peak_power_kW=100.0,
                drive_work_GJ=10.0, ribbon_slack=0.0, stress_exceeded=0.0, max_stress_ratio=0.5,
                energy_drift_relative=1e-9, climber_spacing_h=0.0, path="")
    return {**base, **kw}


def _catalog() -> pd.DataFrame:
    rows = []
    # speed: residual proportional to v (exponent 1); trips 10, 5, 2.5 h = 2.5, 1.25, 0.625 T_1 (T_1 = 4 h)
    for v, res, power in ((400.0, 2.0, 300.0), (100.0, 0.5, 50.0), (200.0, 1.0, 100.0)):
        rows.append(_row("transit_speed", climber_speed_km_h=v, transit_end_h=1000.0 / v, residual_amplitude_km=res,
                         peak_dynamic_km=1.1 * res, drive_peak_power_kW=power, drive_work_GJ=10.0 + v / 1000))
    # mass: the 4000 kg run goes slack (invalid) and passes the stress margin
    for m, res, slack in ((2000.0, 0.2, 0.0), (4000.0, 0.8, 1.0), (1000.0, 0.1, 0.0)):
        rows.append(_row("transit_mass", climber_mass_kg=m, residual_amplitude_km=res, ribbon_slack=slack,
                         stress_exceeded=slack, max_stress_ratio=m / 1e4, drive_peak_force_kN=m / 100))
    rows.append(_row("transit_upper", climber_start_km=100.0, climber_end_km=200.0, residual_amplitude_km=0.3,
                     drive_work_GJ=-1.0, path="/x/ascend.nc"))
    rows.append(_row("transit_upper", climber_start_km=200.0, climber_end_km=100.0, residual_amplitude_km=0.5,
                     drive_work_GJ=2.0, path="/x/descend.nc"))
    for d, res in ((3.0, 5.0), (0.0, 3.0), (1.0, 1.0), (2.0, 2.0)):  # phases 0, 0.25, 0.5, 0.75
        rows.append(_row("transit_departure", climber_depart_h=d, residual_amplitude_km=res))
    for s, res in ((4.0, 1.9), (0.0, 2.0), (2.2, 0.1)):  # spacings 0, 0.55, 1 T_1
        rows.append(_row("transit_pair", climber_spacing_h=s, residual_amplitude_km=res))
    return pd.DataFrame(rows)


def test_reference_exponent_and_law():
    ref = tv.reference(_catalog())
    assert (ref["climber_speed_km_h"], ref["residual_amplitude_km"]) == (200.0, 1.0)
    assert tv.reference(_catalog().query("case != 'transit_speed'")) is None
    assert tv.exponent([1, 2, 4], [3, 12, 48]) == pytest.approx(2.0)
    assert math.isnan(tv.exponent([1, 2], [0, 1]))  # one positive point
    assert (tv.law(1.15), tv.law(0.8), tv.law(1.2), tv.law(math.nan)) == ("linear", "sub", "super", "super")


def test_speed():
    s = tv.speed(_catalog())
    assert (s.speed_lo, s.speed_hi, s.speed_ratio, s.n, s.law) == (100.0, 400.0, 4.0, 3, "linear")
    assert s.exponent == pytest.approx(1.0) and s.residual_ratio == 4.0
    assert (s.trip_slow, s.trip_fast, s.periods_slow, s.periods_fast) == (10.0, 2.5, 2.5, 0.625)
    assert not s.slow  # the fastest trip is 0.625 T_1, under 3
    assert s.peak_over_residual_pct == pytest.approx(10.0)
    assert s.rows[0] == (100.0, 10.0, 2.5, pytest.approx(0.55), 0.5, 0.5, 10.0, 50.0)
    assert tv.speed(pd.DataFrame({"case": []})) is None


def test_mass_validity_fit_and_slack_bracket():
    m = tv.mass(_catalog(), ground_tension_n=3000.0 * tv.G0)
    assert (m.mass_lo, m.mass_hi, m.n, m.n_ok, m.mass_bad, m.n_bad) == (1000.0, 4000.0, 3, 2, 4000.0, 1)
    # valid runs: 0.1 km at 1 t, 0.2 km at 2 t (exponent 1); all: y = 0, ln 2, 3 ln 2 at x = 0, ln 2, 2 ln 2 -> 1.5
    assert m.exponent_ok == pytest.approx(1.0) and m.law == "linear" and m.exponent == pytest.approx(1.5)
    assert (m.per_tonne_lo, m.per_tonne_hi, m.per_tonne_max) == (pytest.approx(0.1), pytest.approx(0.1), 0.2)
    assert (m.slack_at, m.stress_at, m.stress_ratio_lo, m.stress_ratio_hi) == (4000.0, 4000.0, 0.1, 0.4)
    # 3 t carried by the ground tension lies between the heaviest clear climber (2 t) and the first slack one (4 t)
    assert m.slack_mass_t == pytest.approx(3.0) and m.slack_tension_kN == pytest.approx(3.0 * tv.G0)
    assert m.rows[-1][-3:] == (True, True, False) and m.rows[0][-3:] == (False, False, True)
    assert tv.mass(_catalog(), 5000.0 * tv.G0).slack_mass_t is None  # 5 t is above the first slack climber
    assert tv.mass(_catalog()).slack_tension_kN is None  # no ground tension
    clear = tv.mass(_catalog().query("climber_mass_kg < 3000 or case != 'transit_mass'"))
    assert (clear.n_bad, clear.mass_bad, clear.slack_at) == (0, None, None)


def test_upper_departure_pair():
    u = tv.upper(_catalog())
    assert u.braking and (u.work_up, u.work_down, u.works) == (-1.0, 2.0, (-1.0, 2.0))
    # the reference trip: 1 km residual over 50 km; the upper trips 100 km
    assert u.grounded and (u.ratio_lo, u.ratio_hi, u.residual_ground, u.length_ratio) == (0.3, 0.5, 1.0, 2.0)
    assert u.rows[0][:3] == ("ascend", 100.0, 200.0)
    lone = tv.upper(_catalog().query("case == 'transit_upper'"))
    assert not lone.grounded and lone.ratio_lo is None
    d = tv.departure(_catalog())
    assert (d.residual_lo, d.phase_lo, d.residual_hi, d.phase_hi) == (1.0, 0.25, 5.0, 0.75)
    assert (d.spread, d.half_sum, d.half_spread, d.single_km, d.spread_ratio, d.step) == (4.0, 3.0, 2.0, 1.0, 4.0, 0.25)
    assert tv.departure(_catalog().query("case == 'transit_departure'")).spread_ratio is None
    p = tv.pair(_catalog())
    assert (p.residual_lo, p.spacing_lo_h, p.spacing_lo_periods, p.residual_hi, p.spacing_hi_periods) == \
        (0.1, 2.2, 0.55, 2.0, 0.0)
    assert p.half_period and p.has_single and (p.ratio_lo, p.ratio_hi) == (0.1, 2.0)  # 0.55 within 0.1 of 1/2
    alone = tv.pair(_catalog().query("case == 'transit_pair'"))
    assert not alone.has_single and math.isnan(alone.ratio_lo) and math.isnan(alone.rows[0][-1])


def test_drive_energy_coriolis():
    cat = _catalog()
    dr = td.drive(cat)
    assert dr.n == len(cat) and (dr.force_max, dr.force_max_mass) == (40.0, 4000.0)
    assert (dr.power_max, dr.power_max_mass, dr.power_max_speed) == (300.0, 1000.0, 400.0)
    r = dr.reference
    assert (r["force_kn"], r["force_per_kg"], r["power_lo"], r["power_hi"]) == (4.0, 4.0, 50.0, 300.0)
    # works 10.1, 10.2, 10.4 GJ: spread 0.3 / 10.4
    assert r["work_spread_pct"] == pytest.approx(100 * 0.3 / 10.4)
    assert dr.rows[0][:2] == ("transit_speed", 3) and dr.rows[1][2] == 40.0
    assert td.drive(cat.query("case == 'transit_mass'")).reference is None
    assert td.energy(cat) == td.EnergyBalance(drift_max=1e-9, n=len(cat))
    c = td.coriolis_limit(cat, omega=1e-4)
    # 2 x 1000 kg x 1e-4 rad/s x 200 km/h / 3.6 = 11.11 N, against 4 kN
    assert c.coriolis_n == pytest.approx(100 / 9) and c.coriolis_ratio == pytest.approx(100 / 9 / 4000)
    assert td.coriolis_limit(cat.iloc[:0], 1e-4) is None


def test_the_rendering_fills_every_field():
    text = transit_markdown(_catalog(), omega_rad_s=1e-4)
    assert "{" not in text and "}" not in text
    for drop in ("transit_speed", "transit_mass"):  # the blocks without a reference trip, without a valid run
        text = transit_markdown(_catalog().query(f"case != '{drop}'"), omega_rad_s=1e-4)
        assert "{" not in text and "}" not in text
