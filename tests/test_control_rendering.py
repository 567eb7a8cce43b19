"""The oscillation-control study's rendering: the report section's numbers come from the catalog and the locus,
missing cases read "not computed", the verdict follows the numbers, and the figures draw from a real (tiny)
controlled run and from the Snakemake script's placeholders.

The catalog and locus here are synthetic (plausible consistent-preset numbers, not results); the tiny runs are
the +40 km start of case control_offset with N = 4 for 6 h, free and controlled, about a second each.
"""
from __future__ import annotations

import math
import runpy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import sepipe
from sepipe.rendering.control_figures import plot_controlled, plot_damping, run_limits
from sepipe.rendering.report.control import control_markdown, default_settings
from sepipe.rendering.report.transit import studies_report

BEST = 0.1779
PERIOD_H = 5.758
FIGURES = {"damping": "../figures/studies/control_damping.png",
           "controlled": "../figures/studies/control_controlled.png"}
SCRIPT = Path(__file__).resolve().parents[1] / "workflow" / "scripts" / "plot_control.py"


def _run(case, name, gain=None, scale=1.0, a24=0.2, a72=0.01, settle=8.0, stroke=20.0, rate=14.0, offset=40.0,
         free24=39.1, free72=33.0):
    """One catalog row: controlled if ``gain`` is given, else free (with the free amplitudes)."""
    ctl = gain is not None
    return dict(case=case, preset="consistent", method="assumed_modes", n_modes=12, station_mass_t=200.0,
                counterweight_scale=scale, counterweight_mass_t=329.66 * scale, initial="rest",
                initial_station_offset_km=offset, duration_h=72.0, first_mode_period_h=PERIOD_H * scale ** 0.17,
                control_actuator="anchor" if ctl else "none", control_gain=gain if ctl else math.nan,
                closed_loop_damping=(0.99998 if ctl and abs(gain / BEST - 1) < 0.05 else 0.5) if ctl else math.nan,
                amplitude_24h_km=a24 if ctl else free24, amplitude_72h_km=a72 if ctl else free72,
                time_below_1km_h=settle if ctl else math.nan, peak_stroke_km=stroke if ctl else math.nan,
                peak_rate_m_s=rate if ctl else math.nan, peak_power_kW=900.0 * rate / 14.0 if ctl else math.nan,
                anchor_work_GJ=-0.13 if ctl else math.nan, stroke_exceeded=float(stroke > 100) if ctl else math.nan,
                rate_exceeded=float(rate > 20) if ctl else math.nan,
                energy_drift_relative=2e-11 if ctl else 4e-10, path=f"/x/{case}/{name}.nc")


def catalog() -> pd.DataFrame:
    rows = [_run("control_offset", "free"), _run("control_offset", "anchor", gain=0.17793),
            _run("control_offset", "anchor_gain_0.05", gain=0.05, a24=1.12, a72=0.066, settle=20.3, stroke=10.0,
                 rate=5.4),
            _run("control_offset", "anchor_gain_1", gain=1.0, a24=0.79, a72=0.0206, settle=13.7, stroke=34.9,
                 rate=22.6)]
    for scale, free, stroke, rate in ((0.909, 120.0, 100.7, 33.2), (0.95, 66.0, 55.7, 18.3), (1.05, 63.0, 56.4, 18.2)):
        rows += [_run("control_counterweight", f"free_cw-{scale:g}", scale=scale, offset=0.0, free24=free,
                      free72=free * 1.15),
                 _run("control_counterweight", f"anchor_cw-{scale:g}", gain=BEST * (1 + 0.005 * (1 - scale)),
                      scale=scale, offset=0.0, a24=0.3, a72=0.016, settle=13.0, stroke=stroke, rate=rate)]
    return pd.DataFrame(rows)


def locus() -> pd.DataFrame:
    """Three branches: mode 1 critically damped at BEST, overdamped above, the anchor's slow mode at g = 10."""
    table = {0.0: [(5.758, 0.0, 0.0), (2.122, 0.0, 0.0), (1.024, 0.0, 0.0)],
             0.01778: [(5.77, 0.083, 0.09), (2.12, 0.01, 0.03), (1.02, 0.004, 0.02)],
             0.17783: [(130.6, 0.9992, 1.204), (2.32, 0.106, 0.289), (1.03, 0.033, 0.202)],
             0.3: [(math.inf, 1.0, 0.33), (2.4, 0.08, 0.2), (1.05, 0.05, 0.3)],
             1.0: [(154.0, 0.805, 0.054), (2.5, 0.03, 0.08), (1.1, 0.035, 0.2)],
             10.0: [(306.0, 0.255, 0.0054), (2.55, 0.003, 0.0074), (1.13, 0.0036, 0.02)]}
    return pd.DataFrame([dict(gain=g, mode=k + 1, period_h=p, damping=z, decay_rate_per_h=r)
                         for g, rows in table.items() for k, (p, z, r) in enumerate(rows)])


def text(cat, loc=None, best=BEST) -> str:
    return control_markdown(cat, locus() if loc is None else loc, best, FIGURES)


def test_numbers_come_from_the_inputs():
    base = text(catalog())
    assert "## Oscillation control at the anchor (Edwards' claim)" in base
    assert "optimal gain g* = 0.1779, where it is critically damped (zeta = 0.9992" in base
    assert "decays at 1.204 1/h, an e-folding time of 0.83 h (50 min" in base
    assert "periods 5.758, 2.122, 1.024 h" in base and "From g = 0.300 to 0.300 the first mode is overdamped" in base
    assert "at g = 10 its period is 306 h" in base and "mode 2 (T = 2.122 h at g = 0) has zeta = 0.106" in base
    assert "| anchor_gain_1 | 1.0000 | 0.5000 | 0.790 | 0.0206 |" in base  # the offset table's row
    assert "| 0.909 | 299.7 |" in base and "started 40 km above its equilibrium" in base
    assert "100 km of travel and 20 m/s" in base and "time constant 24 h" in base  # the schema's defaults
    assert "![closed-loop damping against the anchor's gain](../figures/studies/control_damping.png)" in base
    cat = catalog()
    cat.loc[cat["path"].str.endswith("/anchor.nc"), "time_below_1km_h"] = 6.25
    changed = text(cat)
    assert "after 6.2 to 13.0 h" in changed and "after 8.0 to 13.0 h" in base
    loc = locus()
    loc.loc[(loc["gain"] == 0.17783) & (loc["mode"] == 1), "decay_rate_per_h"] = 2.0
    assert "decays at 2.000 1/h, an e-folding time of 0.50 h (30 min" in text(catalog(), loc)
    settings = control_markdown(catalog(), locus(), BEST, settings={"max_rate_m_s": 40.0})
    assert "100 km of travel and 40 m/s" in settings
    assert default_settings() == {"max_stroke_km": 100.0, "max_rate_m_s": 20.0, "centering_h": 24.0}


def test_energy_balance_is_the_largest_drift():
    cat = catalog()
    cat.loc[cat["path"].str.endswith("anchor_cw-0.95.nc"), "energy_drift_relative"] = 7.3e-10
    out = text(cat)
    assert "to 7.3e-10 of max |W| at most" in out and "the worst is anchor_cw-0.95" in out
    assert "the 4 free runs conserve it to 4.0e-10" in out


def test_verdict_follows_the_numbers():
    cat = catalog()
    out = text(cat)
    assert "**Yes, in this model the anchor eliminates the oscillation.**" in out
    assert "In the 4 runs at the optimal gain" in out and "namely anchor, anchor_cw-0.909" in out
    # amplitude ratios at 24 h and 72 h against each run's free twin
    ratios = [0.2 / 39.1] + [0.3 / free for free in (120.0, 66.0, 63.0)]
    assert f"at 24 h is {100 * min(ratios):.2g} to {100 * max(ratios):.2g} %" in out
    assert "exceeded in 2 of the 6 controlled runs: anchor_gain_1 (rate 22.6 m/s); anchor_cw-0.909 (stroke " \
           "100.7 km, rate 33.2 m/s)" in out
    assert "within the assumed actuator only for anchor, anchor_cw-0.95, anchor_cw-1.05; anchor_cw-0.909 " \
           "needed more" in out
    assert "At the other gains it settles more slowly" in out and "g = 0.05 (anchor_gain_0.05)" in out
    assert "up to 100.7 km of anchor travel (anchor_cw-0.909)" in out
    assert "The counterweight half of the claim" in out and "not implemented" in out
    # within the limits everywhere
    calm = cat.assign(stroke_exceeded=cat["stroke_exceeded"] * 0, rate_exceeded=cat["rate_exceeded"] * 0)
    assert "suffices in all 6 controlled runs" in text(calm) and "holds in this model, within the assumed" in text(calm)
    # an oscillation that is only damped, then one that is not
    damped = cat.copy()
    damped.loc[damped["path"].str.endswith("/anchor.nc"), "amplitude_72h_km"] = 3.3  # 10 % of the free run's
    assert "**The anchor damps the oscillation but does not eliminate it within the run.**" in text(damped)
    kept = cat.copy()
    kept.loc[kept["path"].str.endswith("/anchor.nc"), ["amplitude_72h_km", "time_below_1km_h"]] = [30.0, math.nan]
    out = text(kept)
    assert "**No: the anchor does not remove the oscillation.**" in out and "never within the run in 1 of them" in out
    assert "| anchor | 0.1779 | 1.0000 | 0.200 | 30.0000 | 9.1e-01 | > 72 |" in out


def test_missing_cases_read_not_computed():
    cat = catalog()
    offset_only = text(cat[cat["case"] == "control_offset"])
    assert "_Not computed: case `control_counterweight` has no controlled runs in the catalog._" in offset_only
    assert "namely anchor, the oscillation" in offset_only  # the verdict from what is there
    cw_only = text(cat[cat["case"] == "control_counterweight"])
    assert "_Not computed: case `control_offset` has no free and controlled runs" in cw_only
    assert "control_controlled.png" not in cw_only
    no_locus = text(cat, pd.DataFrame(), best=None)
    assert "_Not computed: the closed-loop locus or the optimal gain" in no_locus
    assert "no run at the optimal gain: all controlled runs" in no_locus
    free_only = text(cat[cat["control_actuator"] == "none"])
    assert "_Not computed: the verdict needs a controlled run" in free_only
    assert "_Not computed: the energy balance" in free_only
    assert "no control case" in text(pd.DataFrame({"case": ["baseline"]})) and "no control case" in text(pd.DataFrame())


def test_studies_report_appends_extra_sections():
    empty = pd.DataFrame({"case": []})
    plain = studies_report(empty)
    section = text(catalog())
    doc = studies_report(empty, extra_sections=[section])
    assert doc.startswith(plain.rstrip("\n")) and doc.endswith(section + "\n")
    assert doc.index("## Moving climbers") < doc.index("## Oscillation control at the anchor")


@pytest.fixture(scope="module")
def tiny_runs():
    base = ["constants=consistent", "case=control_offset", "model.n_modes=4", "sim.duration_h=6"]
    return [sepipe.simulate(sepipe.compose(base + [f"control.actuator={a}"])) for a in ("none", "anchor")]


def test_figures_draw(tmp_path, tiny_runs):
    free, ctl = tiny_runs
    assert "anchor_displacement" in ctl and "anchor_displacement" not in free
    assert run_limits(ctl) == {"max_stroke_km": 100.0, "max_rate_m_s": 20.0, "centering_h": 24.0}
    paths = [plot_controlled([free, ctl], ["free", "anchor"], tmp_path / "controlled.png"),
             plot_controlled([free], ["free"], tmp_path / "free_only.png"),
             plot_damping(locus(), BEST, tmp_path / "damping.png"),
             plot_damping(pd.DataFrame(), math.nan, tmp_path / "damping_empty.png")]
    for p in paths:
        assert p.is_file() and p.stat().st_size > 10_000, p
    assert np.isfinite(ctl["anchor_rate"].values).all()


def test_script_draws_placeholders_for_missing_inputs(tmp_path):
    script = runpy.run_path(str(SCRIPT))  # no Snakemake object: defines the functions only
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    script["main"]([str(empty)], str(tmp_path / "no_locus.csv"), str(empty), tmp_path / "d.png", tmp_path / "c.png")
    assert (tmp_path / "d.png").stat().st_size > 3_000 and (tmp_path / "c.png").stat().st_size > 3_000
    cat = catalog()
    rows = script["runs_to_plot"](cat)
    assert list(rows["path"].str.rsplit("/", n=1).str[-1]) == ["free.nc", "anchor_gain_0.05.nc", "anchor.nc",
                                                                 "anchor_gain_1.nc"]
    assert [script["label"](r, BEST) for _, r in rows.iterrows()][:3] == ["free", "anchor, g = 0.05",
                                                                           "anchor, g = 0.178 (optimal)"]
    pair = script["runs_to_plot"](cat[cat["case"] == "control_counterweight"])
    assert set(pair["counterweight_scale"]) == {0.909} and len(pair) == 2
