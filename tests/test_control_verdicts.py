"""The control section's run records and verdicts (sepipe.analysis.control_runs, control_verdicts,
control_limits, control_transit) by value, on a small hand-made catalog whose answers are worked out by hand beside each
assertion; and the rendering of the same records leaves no template field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import control_limits as cl
from sepipe.analysis import control_runs as cr
from sepipe.analysis import control_transit as ct
from sepipe.analysis import control_verdicts as cv
from sepipe.rendering.report.control import control_markdown
from sepipe.rendering.report.control_transit import transit_section

NAN = math.nan
BEST = pd.DataFrame({"actuator": ["anchor", "counterweight"], "best_gain": [0.18, 1.8], "period_h": [5.0, 6.0],
                     "damping": [1.0, 0.9], "decay_rate_per_h": [0.5, 0.25]})


def _run(name, actuator, **kw) -> dict:
    base = dict(case="control_offset", path=f"x/{name}.nc", control_actuator=actuator, initial_station_offset_km=40.0,
                counterweight_scale=1.0, station_mass_t=200.0, duration_h=96.0, first_mode_period_h=5.0, n_modes=12,
                energy_drift_relative=1e-8, amplitude_24h_km=40.0, amplitude_72h_km=39.0, time_below_1km_h=NAN)
    if actuator != "none":
        base.update(control_gain=0.18, control_delay_s=0.0, max_stroke_km=60.0, max_rate_m_s=10.0,
                    peak_stroke_km=40.0, peak_rate_m_s=5.0, peak_power_kW=500.0, rate_limited_fraction=0.0,
                    stroke_limited_fraction=0.0, stroke_exceeded=0.0, rate_exceeded=0.0, actuator_work_GJ=-1.0)
    return {**base, **kw}


def _catalog() -> pd.DataFrame:
    return pd.DataFrame([
        _run("free", "none"),
        _run("anchor", "anchor", amplitude_24h_km=0.4, amplitude_72h_km=0.039, time_below_1km_h=10.0,
             energy_drift_relative=1e-6),
        _run("anchor_low", "anchor", control_gain=0.05, amplitude_72h_km=0.39, time_below_1km_h=20.0),
        _run("anchor_stroke", "anchor", max_stroke_km=20.0, amplitude_72h_km=0.05, time_below_1km_h=12.0,
             stroke_limited_fraction=0.1, stroke_exceeded=1.0, peak_stroke_km=20.5),
        _run("counterweight", "counterweight", control_gain=1.8, amplitude_24h_km=8.0, amplitude_72h_km=3.9,
             time_below_1km_h=30.0, peak_rate_m_s=8.0, peak_power_kW=400.0, actuator_work_GJ=0.5),
    ])


def _records(cat=None):
    cat = _catalog() if cat is None else cat
    s = cr.reference_settings(cat)
    return cr.run_records(cat, {a: r["best_gain"] for a, r in cr.best_rows(BEST).items()}, s)


def test_settings_and_run_records():
    s = cr.reference_settings(_catalog())
    assert (s["max_stroke_km"], s["max_rate_m_s"]) == (60.0, 10.0)  # the most common of 60, 60, 20, 60
    assert cr.reference_settings(_catalog(), {"max_stroke_km": 20.0})["max_stroke_km"] == 20.0
    assert cr.best_gains(BEST) == {"anchor": 0.18, "counterweight": 1.8}
    recs = _records().set_index("name")
    assert list(recs.index) == ["anchor", "anchor_low", "anchor_stroke", "counterweight"]  # actuators in order
    assert list(recs["nominal"]) == [True, False, False, True]
    assert list(recs["optimal"]) == [True, False, True, True] and not recs.loc["anchor_stroke", "default_limits"]
    assert recs.loc["anchor", "ratio_72"] == pytest.approx(0.001)  # 0.039 km against the free twin's 39 km
    assert recs.loc["anchor", "free_24"] == 40.0 and recs.loc["anchor", "work"] == -1.0
    assert list(cr.nominal(_catalog(), BEST)) == [False, True, False, False, True]
    assert cr.duration(_records()) == 96.0 and math.isnan(cr.duration(_records().iloc[:0]))


def test_actuator_verdicts():
    recs = _records()
    a = cv.actuator_verdict(recs, "anchor", cr.best_rows(BEST)["anchor"])
    # 0.1 % at 72 h and settled: eliminated; e-folding 1 / 0.5 = 2 h; settled after 10 h = 2 first-mode periods
    assert (a.key, a.n, a.runs, a.r72_lo, a.tau) == ("eliminates", 1, ("anchor",), pytest.approx(0.1), 2.0)
    assert (a.t_lo, a.p_lo, a.n_never, a.work_out, a.clipped) == (10.0, 2.0, 0, True, ())
    assert a.others == (("anchor_low", 0.05, pytest.approx(0.01), 20.0, 96.0),) and a.others_slower  # 20 h > 10 h
    c = cv.actuator_verdict(recs, "counterweight", None)
    assert (c.key, c.r72_hi, c.work_out) == ("reduces", pytest.approx(10.0), False)  # 10 %: above 1, below 50
    assert math.isnan(c.tau) and c.others == ()
    worse = _catalog()
    worse.loc[4, "amplitude_72h_km"] = 30.0  # 77 % of the free amplitude
    assert cv.actuator_verdict(_records(worse), "counterweight", None).key == "fails"
    assert cv.actuator_verdict(recs.iloc[:0], "anchor", None) == cv.ActuatorVerdict(name="anchor", key=None)


def test_comparison_and_verdict():
    v = cv.verdict(_records(), cr.best_rows(BEST))
    assert [x.name for x in v.actuators] == ["anchor", "counterweight"] and v.common is None
    c = v.comparison
    # anchor settles after 10 h, the counterweight after 30 h; e-folding 2 h against 4 h
    assert (c.same, c.fast, c.slow, c.factor, c.efold_ratio) == (False, "anchor", "counterweight", 3.0, 2.0)
    assert (c.residual_less, c.residual_ratio) == ("anchor", pytest.approx(100.0))
    # stroke 40 = 40 km, rate 5 < 8 m/s, power 500 > 400 kW (by more than 5 %)
    assert (c.stroke_cmp, c.rate_cmp, c.power_cmp) == ("equal", "lower", "more") and c.slowest is None
    same = _catalog()
    same.loc[4, "time_below_1km_h"] = 10.4  # within 5 % of 10 h
    assert cv.comparison(_records(same), cr.best_rows(BEST)).same
    both = _catalog()
    both.loc[4, "amplitude_72h_km"] = 0.02
    assert cv.verdict(_records(both), cr.best_rows(BEST)).common == "eliminates"


def test_delay_caveat():
    rows = [("anchor", d, n, g) for n in (12, 24) for d, g in ((0.0, -1.0), (1.0, -0.1), (3.0, 0.001), (10.0, 0.5))]
    delay = pd.DataFrame(rows, columns=["actuator", "delay_s", "n_modes", "max_growth_per_h"]).assign(
        damping=0.5, decay_rate_per_h=0.5, growth_period_min=1.0)
    d = cv.delay_caveat(delay, 96.0)
    # grows from 3 s on; e-folds within 96 h (0.0104 1/h) from 10 s on
    assert (d.grows, d.delay, d.n, d.fast_delay) == (True, 3.0, 24, 10.0)
    assert cv.delay_caveat(delay, NAN).fast_delay is None
    calm = cv.delay_caveat(delay.assign(max_growth_per_h=-1.0), 96.0)
    assert (calm.grows, calm.delay) == (False, 10.0)
    assert cv.delay_caveat(None, 96.0) is None and cv.delay_caveat(delay.drop(columns="damping"), 96.0) is None


def test_limits_and_energy():
    lim = cl.limits(_records())
    (v,) = lim.variants
    # the 20 km stroke settles after 12 h against 10 h: 1.2 times more slowly
    assert (v.run, v.ref, v.change, v.speed, v.factor) == ("anchor_stroke", "anchor", "stroke", "slower", 1.2)
    assert (lim.n, lim.n_hit, lim.worst, lim.worst_stroke_pct, lim.worst_pct) == (4, 1, "anchor_stroke", 10.0, 0.0)
    assert (lim.n_nominal, lim.n_nominal_hit, lim.nominal_hit) == (2, 0, ())
    assert lim.beyond == (("anchor_stroke", True, 20.5, False, 5.0),)
    assert cl.limits(_records().iloc[:0]) is None
    e = cl.energy(_catalog(), _records())
    assert (e.n, e.drift, e.worst, e.n_free, e.free_drift) == (4, 1e-6, "anchor", 1, 1e-8)


def test_the_rendering_fills_every_field():
    for cat in (_catalog(), _catalog().iloc[[0, 1]]):
        text = control_markdown(cat, None, BEST)
        assert "{" not in text and "}" not in text


def _transit() -> pd.DataFrame:
    base = dict(case="control_transit", climber_mass_kg=1000.0, climber_speed_km_h=500.0, duration_h=93.5,
                transit_end_h=69.5, drive_work_GJ=48.45)
    return pd.DataFrame([
        dict(base, path="x/counterweight.nc", control_actuator="counterweight", control_gain=1.85,
             peak_dynamic_km=1.2, residual_amplitude_km=0.3, amplitude_end_km=0.002, peak_stroke_km=3.0),
        dict(base, path="x/free.nc", control_actuator="none", peak_dynamic_km=2.4, residual_amplitude_km=2.0,
             amplitude_end_km=1.9),
        dict(base, path="x/anchor.nc", control_actuator="anchor", control_gain=0.178, peak_dynamic_km=0.8,
             residual_amplitude_km=0.2, amplitude_end_km=0.001, peak_stroke_km=1.9)])


def test_controlled_transit():
    t = ct.controlled_transit(_transit())
    assert (t.mass_t, t.speed_km_h, t.arrival_h, t.after_h) == (1.0, 500.0, 69.5, 24.0)
    assert [r[:2] for r in t.rows] == [("free", "none"), ("anchor", "anchor"), ("counterweight", "counterweight")]
    assert math.isnan(t.rows[0][2]) and t.rows[1][2:5] == (0.178, 0.8, 0.2)  # the free run has no gain
    a, c = t.compare
    # the anchor leaves 0.2 of 2 km (10 %) and peaks at 0.8 of 2.4 km (33 %); the counterweight 15 % and 50 %
    assert (a["name"], a["ratio_pct"], a["peak_pct"]) == ("anchor", pytest.approx(10.0), pytest.approx(100 / 3))
    assert (c["name"], c["ratio_pct"], c["peak_pct"], c["end_free"]) == ("counterweight", pytest.approx(15.0),
                                                                         pytest.approx(50.0), 1.9)
    assert math.isnan(a["power"])  # no such column
    assert ct.controlled_transit(_transit().query("control_actuator != 'none'")) is None
    quiet = _transit().assign(residual_amplitude_km=0.0)
    assert ct.controlled_transit(quiet).compare == ()  # a free run that does not oscillate: nothing to compare
    text = "\n\n".join(transit_section(_transit()))
    assert "{" not in text and "}" not in text
