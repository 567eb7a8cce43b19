"""The oscillation-control study's rendering (anchor and counterweight): the report section's numbers come from
the catalog, the locus, the per-actuator optimal gains and the sensor-delay table; missing inputs read "not
computed", the verdict on each actuator follows the numbers, and the figures draw from real (tiny) controlled
runs, from hand-made datasets and from the Snakemake scripts' placeholders.

The catalog, locus and tables here are synthetic (plausible consistent-preset numbers, not results); the tiny
runs are the +40 km start of case control_offset with N = 4 for 6 h, free and with each actuator, about a second
each.
"""
from __future__ import annotations

import contextlib
import math
import runpy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import sepipe
from sepipe.rendering.control_figures import (best_gains, plot_controlled, plot_damping, run_limits, run_settings,
                                              with_run_settings)
from sepipe.rendering.report.control import best_rows, control_markdown, default_settings, nominal
from sepipe.rendering.report.transit import studies_report

BEST = {"anchor": 0.1779, "counterweight": 1.85}
PERIOD_H = 5.758
FIGURES = {"damping": "../figures/studies/control_damping.png",
           "controlled": "../figures/studies/control_controlled.png"}
SCRIPTS = Path(__file__).resolve().parents[1] / "workflow" / "scripts"
HEADING = "## Oscillation control at the anchor and the counterweight (Edwards' claim)"


def _run(case, name, actuator="none", gain=None, scale=1.0, a24=0.2, a72=0.01, settle=8.0, stroke=20.0, rate=14.0,
         offset=40.0, free24=39.1, free72=33.0, delay=0.0, max_rate=20.0, max_stroke=100.0, rate_frac=0.0,
         stroke_frac=0.0, optimal=None, zeta=None):
    """One catalog row: controlled if ``actuator`` is given (at ``gain``, default its optimum), else free."""
    ctl = actuator != "none"
    gain = (BEST[actuator] if gain is None else gain) if ctl else math.nan
    at_opt = ctl and abs(gain / BEST[actuator] - 1) < 0.05
    nan = math.nan
    return dict(case=case, preset="consistent", method="assumed_modes", n_modes=12, station_mass_t=200.0,
                counterweight_scale=scale, counterweight_mass_t=329.66 * scale, initial="rest",
                initial_station_offset_km=offset, duration_h=72.0, first_mode_period_h=PERIOD_H * scale ** 0.17,
                control_actuator=actuator, control_gain=gain, control_delay_s=delay if ctl else nan,
                closed_loop_damping=(zeta if zeta is not None else (1.0 if actuator == "anchor" else 0.147)
                                     if at_opt else 0.5) if ctl else nan,
                closed_loop_max_growth_per_s=-3e-6 if ctl else nan,
                amplitude_24h_km=a24 if ctl else free24, amplitude_72h_km=a72 if ctl else free72,
                time_below_1km_h=settle if ctl else nan, peak_stroke_km=stroke if ctl else nan,
                peak_rate_m_s=rate if ctl else nan, peak_power_kW=900.0 * rate / 14.0 if ctl else nan,
                actuator_work_GJ=-0.13 if ctl else nan, anchor_work_GJ=-0.13 if actuator == "anchor" else nan,
                rate_limited_fraction=rate_frac if ctl else nan, stroke_limited_fraction=stroke_frac if ctl else nan,
                stroke_exceeded=0.0 if ctl else nan, rate_exceeded=0.0 if ctl else nan,
                energy_drift_relative=2e-11 if ctl else 4e-10, path=f"/x/{case}/{name}.nc",
                max_stroke_km=max_stroke if ctl else nan, max_rate_m_s=max_rate if ctl else nan,
                centering_h=24.0 if ctl else nan,
                control_gain_optimal=(float(at_opt) if optimal is None else float(optimal)) if ctl else nan)


def catalog() -> pd.DataFrame:
    o = "control_offset"
    rows = [_run(o, "free"),
            _run(o, "anchor", "anchor", a24=0.177, a72=0.0097, settle=7.7, stroke=21.6, rate=13.8, rate_frac=0.0023),
            _run(o, "anchor_gain_0.05", "anchor", gain=0.05, a24=1.12, a72=0.066, settle=20.3, stroke=10.0, rate=5.4),
            _run(o, "anchor_gain_1", "anchor", gain=1.0, a24=0.63, a72=0.024, settle=12.3, stroke=39.2, rate=20.0,
                 rate_frac=0.0069),
            _run(o, "anchor_rate_2", "anchor", a24=0.338, a72=0.0111, settle=15.2, stroke=9.2, rate=2.0, max_rate=2.0,
                 rate_frac=0.09),
            _run(o, "anchor_delay_10", "anchor", gain=0.1777, a24=0.172, a72=0.0089, settle=7.7, stroke=21.7,
                 rate=13.6, delay=10.0, optimal=True),
            _run(o, "counterweight", "counterweight", a24=0.93, a72=0.0016, settle=18.3, stroke=41.4, rate=14.7),
            _run(o, "counterweight_gain_5", "counterweight", gain=5.0, a24=6.3, a72=0.059, settle=37.0, stroke=59.8,
                 rate=20.0, rate_frac=0.0069),
            _run(o, "counterweight_rate_2", "counterweight", a24=11.8, a72=0.0047, settle=36.3, stroke=11.2, rate=2.0,
                 max_rate=2.0, rate_frac=0.24)]
    c = "control_counterweight"
    for scale, free, stroke, cw_gain in ((0.909, 120.8, 83.5, 1.985), (0.95, 66.0, 55.2, 1.921),
                                         (1.05, 63.0, 56.0, 1.786)):
        rows += [_run(c, f"free_cw-{scale:g}", scale=scale, offset=0.0, free24=free, free72=free * 1.15),
                 _run(c, f"anchor_cw-{scale:g}", "anchor", gain=BEST["anchor"] * (1 + 0.005 * (1 - scale)),
                      scale=scale, offset=0.0, a24=0.3, a72=0.013, settle=12.5, stroke=stroke, rate=19.0),
                 _run(c, f"counterweight_cw-{scale:g}", "counterweight", gain=cw_gain, scale=scale, offset=0.0,
                      a24=0.1 * free, a72=0.003, settle=30.0, stroke=stroke * 0.9, rate=20.0, rate_frac=0.058,
                      optimal=True, zeta=0.14)]
    return pd.DataFrame(rows)


def locus() -> pd.DataFrame:
    """The anchor: mode 1 critically damped at its optimum, overdamped above, the anchor's slow mode at g = 10. The
    counterweight: a tuned damper, mode 1's zeta at most 0.148 inside the gains, its period 5.758 -> 4.541 h."""
    anchor = {0.0: [(5.758, 0.0, 0.0), (2.122, 0.0, 0.0), (1.024, 0.0, 0.0)],
              0.01778: [(5.77, 0.083, 0.09), (2.12, 0.01, 0.03), (1.02, 0.004, 0.02)],
              0.17783: [(130.6, 0.9992, 1.204), (2.32, 0.106, 0.289), (1.03, 0.033, 0.202)],
              0.3: [(math.inf, 1.0, 0.33), (2.4, 0.08, 0.2), (1.05, 0.05, 0.3)],
              1.0: [(154.0, 0.805, 0.054), (2.5, 0.03, 0.08), (1.1, 0.035, 0.2)],
              10.0: [(306.0, 0.255, 0.0054), (2.55, 0.003, 0.0074), (1.13, 0.0036, 0.02)]}
    counterweight = {0.0: [(5.758, 0.0, 0.0), (2.122, 0.0, 0.0), (1.024, 0.0, 0.0)],
                     0.185: [(5.7, 0.023, 0.025), (2.1, 0.05, 0.15), (1.02, 0.04, 0.25)],
                     1.0: [(5.549, 0.115, 0.131), (1.886, 0.25, 0.859), (0.908, 0.238, 1.694)],
                     1.6788: [(5.17, 0.148, 0.1818), (1.585, 0.163, 0.654), (0.806, 0.096, 0.75)],
                     1.8836: [(5.06, 0.1464, 0.1837), (1.567, 0.141, 0.572), (0.805, 0.082, 0.642)],
                     10.0: [(4.541, 0.035, 0.0485), (1.523, 0.024, 0.1), (0.804, 0.0137, 0.107)]}
    return pd.DataFrame([dict(actuator=a, gain=g, mode=k + 1, period_h=p, damping=z, decay_rate_per_h=r)
                         for a, table in (("anchor", anchor), ("counterweight", counterweight))
                         for g, rows in table.items() for k, (p, z, r) in enumerate(rows)])


def best() -> pd.DataFrame:
    return pd.DataFrame([dict(actuator="anchor", best_gain=0.1779, period_h=890.0, damping=0.99998,
                              decay_rate_per_h=1.205),
                         dict(actuator="counterweight", best_gain=1.85, period_h=5.079, damping=0.1469,
                              decay_rate_per_h=0.1838)])


def delay() -> pd.DataFrame:
    """Per actuator and delay, N = 12 and 24: (zeta_1, decay_1, growth N=12, period, growth N=24, period)."""
    table = {"anchor": {0.0: (1.0, 1.205, -0.0123, 7.4, -0.0015, 1.22), 10.0: (1.0, 1.1395, -0.0122, 7.4, 18.5, 0.246),
                        60.0: (1.0, 1.0643, 1.99, 2.13, 0.774, 1.81), 1200.0: (0.36, 0.7804, 0.185, 40.6, 0.185, 40.6)},
             "counterweight": {0.0: (0.1469, 0.1838, -6.3e-6, 1.02, -1.2e-7, 0.246),
                               10.0: (0.1463, 0.1830, 8.5e-6, 1.02, 58.0, 0.818),
                               60.0: (0.1433, 0.1791, 18.7, 3.51, 14.6, 2.22),
                               1200.0: (0.0914, 0.1135, 0.581, 32.9, 0.573, 32.7)}}
    rows = []
    for a, by_delay in table.items():
        for d, (z, r, g12, p12, g24, p24) in by_delay.items():
            for n, g, p in ((12, g12, p12), (24, g24, p24)):
                rows.append(dict(actuator=a, delay_s=d, n_modes=n, gain=BEST[a], period_h=5.0, damping=z,
                                 decay_rate_per_h=r, max_growth_per_h=g, growth_period_min=p))
    return pd.DataFrame(rows)


def text(cat, loc=None, gains=None, delays=None, **kw) -> str:
    return control_markdown(cat, locus() if loc is None else loc, best() if gains is None else gains, FIGURES,
                            delay=delay() if delays is None else delays, **kw)


def _set(cat, name, **values):
    cat = cat.copy()
    for k, v in values.items():
        cat.loc[cat["path"].str.endswith(f"/{name}.nc"), k] = v
    return cat


def test_numbers_come_from_the_inputs():
    base = text(catalog())
    assert base.startswith(HEADING)
    assert "ramps to zero over the last 10 % of its ±100 km stroke" in base and "clipped to ±20 m/s" in base
    assert "time constant 24 h" in base and "is 4 first-order lags" in base
    # the locus summary, one row per actuator, from the per-actuator best table
    assert "| anchor | 0.1779 | 890 | 1.0000 | 1.205 | 0.83 | 1.000 (g = 0.3) | 0.106 | 0.033 |" in base
    assert "| counterweight | 1.85 | 5.079 | 0.1469 | 0.184 | 5.44 | 0.148 (g = 1.68) | 0.141 | 0.082 |" in base
    assert "**The anchor.** At g = 0 it is held fixed and the modes are undamped, periods 5.758, 2.122, 1.024 h" in base
    assert "decays fastest at g* = 0.1779, where it is critically damped (zeta = 1.0000)" in base
    assert "From g = 0.3 to 0.3 the first mode is overdamped" in base and "at g = 10 its period is 306 h" in base
    assert "g* = 1.85, where it is still underdamped (zeta = 0.1469): it decays at 0.184 1/h" in base
    assert ("rises to at most zeta = 0.148 at g = 1.68 and falls again" in base
            and "from 5.758 h at g = 0 (the counterweight held) to 4.541 h at g = 10" in base
            and "works as a tuned damper" in base)
    assert "the anchor's first mode decays 6.6 times faster than the counterweight's" in base
    # the two-actuator tables
    assert "| free | none | —   | —   | —   | —   | 39.100 | 33.000 | 1   | > 72 |" in base
    assert ("| anchor_rate_2 | anchor | 0.1779 | 1.0000 | 0   | 100, 2 | 0.338 | 0.0111 | 3.4e-04 | 15.2 | 9.2 | "
            "2.0 | 129 | -0.130 | 9   | 0   |") in base
    assert "| anchor_delay_10 | anchor | 0.1777 | 1.0000 | 10  | 100, 20 |" in base
    assert "| counterweight_gain_5 | counterweight | 5   | 0.5000 | 0   | 100, 20 | 6.300 |" in base
    assert "| 0.909 | 299.7 | 5.665 | counterweight_cw-0.909 | counterweight | 1.985 | 0.1400 |" in base
    assert "the anchor at g = 0.1779 to 0.1780 and the counterweight at g = 1.7860 to 1.9850" in base
    assert "5 runs with the anchor at gains 0.05, 0.1777, 0.1779, 1 and sensor delays 0, 10 s" in base
    assert "(../figures/studies/control_damping.png)" in base and "after the +40 km start](../figures" in base
    # a changed input changes the text
    changed = text(_set(catalog(), "counterweight", time_below_1km_h=9.5))
    assert "the anchor settles 1.2 times faster than the counterweight (7.7 h against 9.5 h" in changed
    assert "the anchor settles 2.4 times faster than the counterweight (7.7 h against 18.3 h" in base
    assert default_settings() == {"max_stroke_km": 100.0, "max_rate_m_s": 20.0, "centering_h": 24.0}
    assert "clipped to ±40 m/s" in text(catalog(), settings={"max_rate_m_s": 40.0})


def test_best_gains_are_per_actuator():
    assert best_gains(best()) == BEST and best_rows(best())["counterweight"]["decay_rate_per_h"] == 0.1838
    assert best_gains(pd.DataFrame({"best_gain": [0.1779]})) == {}  # the old one-row format
    assert best_gains({"anchor": 0.2, "counterweight": float("nan")}) == {"anchor": 0.2}
    with pytest.raises(TypeError, match="per-actuator table"):
        control_markdown(catalog(), locus(), 0.1779)
    # the counterweight's optimum moved: its runs are no longer at it, unless their files say so
    moved = best().assign(best_gain=[0.1779, 3.0])
    cat = catalog().drop(columns="control_gain_optimal")
    out = text(cat, gains=moved)
    assert "| counterweight | 3   | 5.079 |" in out
    assert "_Not computed: the verdict on the counterweight needs a run of the counterweight" in out
    assert "**The anchor: yes, in this model it eliminates the oscillation.**" in out
    assert "the counterweight half is not verified (no run)" in out
    # one actuator's row missing
    only_anchor = text(catalog(), gains=best().iloc[:1])
    assert "_Not computed: the locus or the optimal gain of the counterweight._" in only_anchor
    assert "| counterweight | —   |" in only_anchor
    # the nominal runs, as the plot script picks them
    flags = nominal(catalog(), best())
    names = catalog()["path"][flags].str.rsplit("/", n=1).str[-1].str[:-3]
    assert list(names) == ["anchor", "counterweight", "anchor_cw-0.909", "counterweight_cw-0.909",
                           "anchor_cw-0.95", "counterweight_cw-0.95", "anchor_cw-1.05", "counterweight_cw-1.05"]


def test_sensor_delay_table_and_text():
    out = text(catalog())
    assert "### A sensor delay" in out
    assert ("| anchor | 10  | 0.1779 | 1.0000 | 1.1395 | 1.0000 | 1.1395 | -0.012 | —   | +18 | 0.246 |" in out)
    assert "| counterweight | 60  | 1.85 | 0.1433 | 0.1791 | 0.1433 | 0.1791 | +19 | 3.51 | +15 | 2.22 |" in out
    assert "(Datko 1986)" in out
    assert "the anchor at N = 12 from 60 s on (2 1/h, a mode of period 2.13 min)" in out
    assert ("the counterweight at N = 12 from 10 s on (8.5e-06 1/h, a mode of period 1.02 min), faster than one "
            "e-folding in the runs' 72 h from 60 s on (18.7 1/h)") in out
    assert ("at 10 s the anchor's fastest mode has the growth rate -0.0122 1/h at N = 12 and +18.5 1/h at N = 24"
            in out)
    assert "The first mode is barely affected: its decay rate changes by -5.4 % for the anchor at 10 s" in out
    assert "stays within 10 % of the ideal sensor's up to 10 s for the anchor, 60 s for the counterweight" in out
    assert "(-35.2 % for the anchor at 1200 s, -38.2 % for the counterweight at 1200 s)" in out
    assert ("with a 10 s delay the anchor (anchor_delay_10) settles below 1 km after 7.7 h (against 7.7 h without)"
            in out)
    assert "every mode of its model decays" in out
    assert ("with a delay of 10 s or more a short mode of the N = 24 model grows, and from 10 s on" not in out
            and "with a delay of 10 s or more a short mode of the N = 24 model grows (the sensor" in out)
    # the first mode hit harder: no "barely"
    hit = delay()
    hit.loc[(hit["actuator"] == "anchor") & (hit["delay_s"] == 10.0), "decay_rate_per_h"] = 0.9
    affected = text(catalog(), delays=hit)
    assert "The first mode is affected: its decay rate changes by -25.3 % for the anchor at 10 s" in affected
    assert "more than 10 % for 10 s for the anchor" in affected
    # one resolution: nothing said about the resolution; the same growth at both: "about the same"
    one = text(catalog(), delays=delay()[delay()["n_modes"] == 12])
    assert "depends on the resolution" not in one and "about the same" not in one
    same = delay()
    same["max_growth_per_h"] = same["delay_s"].map({0.0: -1.0, 10.0: 1.0, 60.0: 1.0, 1200.0: 1.0})
    assert "The growth is about the same at the resolutions N = 12, 24." in text(catalog(), delays=same)
    # a run whose model grows
    grows = _set(catalog(), "anchor_delay_10", closed_loop_max_growth_per_s=1e-6)
    assert "its model's fastest mode grows at 0.0036 1/h, a factor 1.29589 over the run's 72 h" in text(grows)
    assert "_Not computed: the sensor-delay table" in text(catalog(), delays=pd.DataFrame())
    assert "_Not computed: the sensor-delay table" in control_markdown(catalog(), locus(), best())


def test_limits_compare_the_runs():
    out = text(catalog())
    assert ("The anchor settles 2.0 times more slowly with a rate limit of 2 m/s (anchor_rate_2): the station is below "
            "1 km after 15.2 h (against 7.7 h with 100 km and 20 m/s, anchor)") in out
    assert ("The counterweight settles 2.0 times more slowly with a rate limit of 2 m/s (counterweight_rate_2)" in out
            and "its command is clipped 24 % of the time by the rate" in out)
    assert "The command is clipped in 8 of the 14 controlled runs, most in counterweight_rate_2" in out
    assert ("and in 4 of the 8 runs at the optimal gain with the assumed limits (anchor, counterweight_cw-0.909, "
            "counterweight_cw-0.95, counterweight_cw-1.05), at most 5.8 % of the time") in out
    assert "No run goes beyond its limits." in out
    stroke = _set(catalog(), "anchor_rate_2", max_rate_m_s=20.0, max_stroke_km=10.0, time_below_1km_h=7.5)
    assert "The anchor settles as fast with a stroke of 10 km (anchor_rate_2)" in text(stroke)
    over = _set(catalog(), "anchor_gain_1", rate_exceeded=1.0)
    assert "The motion goes beyond its limits in anchor_gain_1 (rate 20.0 m/s)" in text(over)
    calm = catalog().assign(rate_limited_fraction=0.0, stroke_limited_fraction=0.0)
    calm = calm[~calm["path"].str.contains("_rate_2")]
    out = text(calm)
    assert "No run differs from the others in its limits only." in out
    assert "The command is never clipped in the 12 controlled runs." in out
    assert "Its command is never clipped in these runs." in out


def test_energy_balance_is_the_largest_drift():
    cat = _set(catalog(), "counterweight_cw-0.95", energy_drift_relative=7.3e-10)
    out = text(cat)
    assert "to 7.3e-10 of max |W| at most" in out and "the worst is counterweight_cw-0.95" in out
    assert "the 4 free runs conserve it to 4.0e-10" in out


def test_verdict_follows_the_numbers():
    cat = catalog()
    out = text(cat)
    assert "**The anchor: yes, in this model it eliminates the oscillation.**" in out
    assert "**The counterweight: yes, in this model it eliminates the oscillation.**" in out
    assert ("In the 4 runs at its optimal gain with an ideal sensor and the assumed limits (anchor, anchor_cw-0.909, "
            "anchor_cw-0.95, anchor_cw-1.05)") in out
    ratios = [0.177 / 39.1] + [0.3 / free for free in (120.8, 66.0, 63.0)]  # against each run's free twin
    assert f"at 24 h is {100 * min(ratios):.2g} to {100 * max(ratios):.2g} % of the free station's" in out
    assert "Its first mode decays with an e-folding time of 0.83 h at g*" in out
    assert "e-folding time of 5.44 h at g*" in out and "stays below 1 km after 18.3 to 30.0 h" in out
    assert "This takes up to 83.5 km of stroke (anchor_cw-0.909)" in out
    assert "At the other gains it settles more slowly: g = 0.05 (anchor_gain_0.05)" in out
    assert ("needs less stroke (21.6 km against 41.4 km), a lower peak rate (13.8 against 14.7 m/s) and less peak "
            "power (887 against 945 kW)") in out
    # issue 27: the settling ratio beside the e-folding ratio (5.44 / 0.83) and the 72 h residuals
    assert "while its first mode e-folds 6.6 times faster (0.83 h against 5.44 h)" in out
    assert "At 72 h the " in out and " times less (" in out
    assert ("So, with an ideal sensor, both halves of Edwards' claim hold in this model: the anchor and the "
            "counterweight each eliminate the oscillation, the anchor 2.4 times faster than the counterweight after "
            "the same start.") in out
    assert "only takes energy out of the ribbon" not in out and "static tension times the net payout" in out
    # the counterweight only damps it, then fails: the claim is worded per actuator
    damped = _set(cat, "counterweight", amplitude_72h_km=3.3)  # 10 % of the free run's
    out = text(damped)
    assert "**The counterweight damps the oscillation but does not eliminate it within the run.**" in out
    assert ("So, in this model: the anchor half of Edwards' claim holds (the anchor eliminates the oscillation); the "
            "counterweight half holds only in part") in out
    kept = _set(cat, "counterweight", amplitude_72h_km=30.0, time_below_1km_h=math.nan)
    out = text(kept)
    assert "**The counterweight: no, it does not remove the oscillation.**" in out
    assert "never within the run in 1 of them" in out and "the counterweight half does not hold" in out
    both = _set(kept, "anchor", amplitude_72h_km=30.0, time_below_1km_h=math.nan)
    assert ("So neither half of Edwards' claim holds in this model: neither the anchor nor the counterweight"
            in text(both))
    # the same settling time: no "faster"
    same = _set(cat, "counterweight", time_below_1km_h=7.8)
    assert "After the same 40 km start both settle after 7.7 h." in text(same)


def test_missing_inputs_read_not_computed():
    cat = catalog()
    offset_only = text(cat[cat["case"] == "control_offset"])
    assert "_Not computed: case `control_counterweight` has no controlled runs in the catalog._" in offset_only
    assert "(anchor), the oscillation" in offset_only  # the verdict from what is there
    cw_only = text(cat[cat["case"] == "control_counterweight"])
    assert "_Not computed: case `control_offset` has no free and controlled runs" in cw_only
    assert "control_controlled.png" not in cw_only and "After the same" not in cw_only
    no_locus = text(cat, pd.DataFrame(), gains=pd.DataFrame())
    assert "_Not computed: the closed-loop locus or the optimal gains (rule `compute_control_locus`) are missing._" \
        in no_locus
    assert "e-folding time of" not in no_locus.split("### Verdict")[1]
    old_locus = text(cat, locus().drop(columns="actuator"))  # the old, anchor-only format
    assert "_Not computed: the locus or the optimal gain of the anchor._" in old_locus
    no_counterweight = cat[cat["control_actuator"] != "counterweight"]
    out = text(no_counterweight)
    assert "_Not computed: the verdict on the counterweight needs a run" in out
    assert "the counterweight half is not verified (no run)" in out
    free_only = text(cat[cat["control_actuator"] == "none"])
    assert "_Not computed: the verdict on the anchor needs a run" in free_only
    assert "_Not computed: the energy balance" in free_only and "_Not computed: the limits" in free_only
    assert "no control case" in text(pd.DataFrame({"case": ["baseline"]})) and "no control case" in text(pd.DataFrame())


def test_studies_report_appends_extra_sections():
    empty = pd.DataFrame({"case": []})
    plain = studies_report(empty)
    section = text(catalog())
    doc = studies_report(empty, extra_sections=[section])
    assert doc.startswith(plain.rstrip("\n")) and doc.endswith(section + "\n")
    assert doc.index("## Moving climbers") < doc.index(HEADING)


def test_report_script_reads_the_rule_inputs(tmp_path):
    script = runpy.run_path(str(SCRIPTS / "make_studies_report.py"))  # no Snakemake object: functions only
    cat, paths = catalog(), {}
    for name, table in (("metrics", cat), ("locus", locus()), ("best", best()), ("delay", delay())):
        paths[name] = tmp_path / f"{name}.csv"
        table.to_csv(paths[name], index=False)
    section = script["control_section"]([paths["metrics"]], paths["locus"], paths["best"], paths["delay"], FIGURES)
    assert section == text(cat)  # the settings are in the catalog: the (fake) run files are not needed
    missing = script["control_section"]([paths["metrics"]], tmp_path / "no.csv", tmp_path / "no.csv",
                                        tmp_path / "no.csv", {})
    assert "_Not computed: the closed-loop locus" in missing and "_Not computed: the sensor-delay table" in missing


def _fake_run(actuator, amplitude, rate_peak, period_h=5.758, hours=48.0):
    t = np.arange(0.0, hours + 1e-9, 1 / 6)
    decay = np.exp(-t / (4.0 if actuator == "anchor" else 10.0)) if actuator != "none" else np.ones_like(t)
    ds = xr.Dataset({"station_displacement": ("time", amplitude * decay * np.cos(2 * np.pi * t / period_h)),
                     "period": ("mode", [period_h * 3600.0 / 3600.0])}, coords={"time": t, "mode": [1]})
    ds.attrs.update(station_equilibrium_km=0.0, control_actuator=actuator,
                    config_yaml="control:\n  max_stroke_km: 100.0\n  max_rate_m_s: 20.0\n  centering_h: 24.0\n")
    if actuator != "none":
        ds["station_quasi_static"] = ("time", np.zeros_like(t))
        ds["actuator_displacement"] = ("time", 20.0 * decay * np.sin(2 * np.pi * t / period_h))
        ds["actuator_rate"] = ("time", rate_peak * decay * np.cos(2 * np.pi * t / period_h))
        ds.attrs["control_gain_optimal"] = 1
    return ds


def test_figures_draw_from_hand_made_runs(tmp_path):
    runs = [_fake_run("none", 40.0, 0.0), _fake_run("anchor", 40.0, 14.0), _fake_run("counterweight", 40.0, 15.0)]
    assert run_settings(runs[1]) == {"max_stroke_km": 100.0, "max_rate_m_s": 20.0, "centering_h": 24.0,
                                     "control_gain_optimal": 1.0}
    assert run_settings(runs[0]) == {}
    paths = [plot_controlled(runs, ["free", "anchor", "counterweight"], tmp_path / "controlled.png"),
             plot_controlled(runs[:1], ["free"], tmp_path / "free_only.png"),
             plot_damping(locus(), best(), tmp_path / "damping.png"),
             plot_damping(locus()[locus()["actuator"] == "anchor"], {"anchor": 0.1779}, tmp_path / "anchor_only.png"),
             plot_damping(pd.DataFrame(), None, tmp_path / "damping_empty.png")]
    for p in paths:
        assert p.is_file() and p.stat().st_size > 10_000, p
    # the catalog's missing settings come from the files
    cat = catalog().drop(columns=["max_stroke_km", "max_rate_m_s", "centering_h", "control_gain_optimal"])
    files = {row["path"]: _fake_run(row["control_actuator"], 1.0, 1.0) for _, row in cat.iterrows()}
    filled = with_run_settings(cat, opener=lambda p: contextlib.nullcontext(files[p]))
    controlled = filled["control_actuator"] != "none"
    assert (filled.loc[controlled, "max_rate_m_s"] == 20.0).all()
    assert filled.loc[~controlled, "max_rate_m_s"].isna().all()
    assert with_run_settings(cat)["max_rate_m_s"].isna().all()  # unreadable files: NaN, no failure


@pytest.fixture(scope="module")
def tiny_runs():
    base = ["constants=consistent", "case=control_offset", "model.n_modes=4", "sim.duration_h=6"]
    return [sepipe.simulate(sepipe.compose(base + [f"control.actuator={a}"])) for a in ("none", "anchor",
                                                                                       "counterweight")]


def test_figures_draw_from_tiny_runs(tmp_path, tiny_runs):
    free, anchor, counterweight = tiny_runs
    assert "actuator_displacement" in anchor and "actuator_displacement" in counterweight
    assert "actuator_displacement" not in free
    assert run_limits(anchor) == {"max_stroke_km": 100.0, "max_rate_m_s": 20.0, "centering_h": 24.0}
    assert run_settings(counterweight)["control_gain_optimal"] == 1.0
    path = plot_controlled(tiny_runs, ["free", "anchor", "counterweight"], tmp_path / "controlled.png")
    assert path.stat().st_size > 10_000
    assert np.isfinite(counterweight["actuator_rate"].values).all()


def test_plot_script_placeholders_and_runs(tmp_path):
    script = runpy.run_path(str(SCRIPTS / "plot_control.py"))  # no Snakemake object: defines the functions only
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    script["main"]([str(empty)], str(tmp_path / "no_locus.csv"), str(empty), tmp_path / "d.png", tmp_path / "c.png")
    assert (tmp_path / "d.png").stat().st_size > 3_000 and (tmp_path / "c.png").stat().st_size > 3_000
    old = tmp_path / "old_locus.csv"
    locus().drop(columns="actuator").to_csv(old, index=False)
    script["main"]([str(empty)], str(old), str(empty), tmp_path / "d2.png", tmp_path / "c2.png")
    assert (tmp_path / "d2.png").stat().st_size > 3_000
    cat = catalog()
    rows = script["runs_to_plot"](cat, best())
    assert list(rows["path"].str.rsplit("/", n=1).str[-1]) == ["free.nc", "anchor.nc", "counterweight.nc"]
    assert [script["label"](r, r["optimal"]) for _, r in rows.iterrows()] == [
        "free", "anchor, g = 0.178 (optimal)", "counterweight, g = 1.85 (optimal)"]
    pair = script["runs_to_plot"](cat[cat["case"] == "control_counterweight"], best())
    assert set(pair["counterweight_scale"]) == {0.909} and len(pair) == 3
    assert list(pair["control_actuator"]) == ["none", "anchor", "counterweight"]
