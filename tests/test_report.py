"""The reproduction report's numbers, regenerated on a reduced grid and compared with committed references.

The reduced grid (``sepipe.report.REDUCED``: N = 3, 12 h runs, a few sweep members and sensitivity items,
FEM with 50 elements) takes about 30 s. Its tables are compared with ``data/reference/report_*.csv``; after an
intended change of the physics regenerate them with ``.venv/bin/python -m sepipe.report --write-reference``
and commit the diff together with the change.

Tolerance: rtol = 1e-6, atol = 1e-5 (in the column's unit: km, h, t, N, %). The runs integrate with
rtol = 1e-9, the linear periods and equilibria are solved to round-off, and amplitudes are extremes of the
same 2-minute samples, so a rebuild on the same software stack reproduces the references to about 1e-9; a
different BLAS changes summation order at the 1e-13 level, which the adaptive integrator amplifies at most to
its own tolerance. 1e-6 leaves a margin of 1000 over that and still flags any change of an input by more
than about one part in a million (``test_changed_physics_fails`` shows that a 4-minute change of the day
does). atol (1 cm for displacements) covers the consistent preset's from-rest "motion": integrator error of
order 1e-6 km about an exact equilibrium (atol_m = 0.1 mm per coordinate), whose value is not a physics
result; its periods are reported as NaN for that reason.
"""
from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from sepipe import published, report, sensitivity

RTOL, ATOL = 1e-6, 1e-5


@pytest.fixture(scope="module")
def reduced(tmp_path_factory):
    inputs = report.reduced_inputs(tmp_path_factory.mktemp("reduced"))
    return inputs, report.reduced_frames(inputs)


@pytest.mark.parametrize("name", list(report.COMPARED))
def test_reduced_grid_matches_reference(reduced, name):
    _, frames = reduced
    problems = report.compare(name, frames[name], report.read_reference(name), RTOL, ATOL)
    assert not problems, "\n".join(problems[:20])


def test_report_markdown_is_complete(reduced):
    inputs, _ = reduced
    text = report.build_report(inputs["cat"], inputs["sens"], inputs["attr"], inputs["design"], inputs["linear"])
    for heading in ("## Verdicts", "### Table 4.1", "### Table 4.3", "### Table 4.4", "## Figures 4.1-4.14",
                    "## Why the thesis", "## Sensitivity", "## Convergence", "## Chapter-2 numbers"):
        assert heading in text
    assert not re.search(r"\bnan\b", text, re.I)  # every number was filled in or marked "—"
    assert "{" not in text.replace("{preset}", "").replace("{case}", "")  # no unfilled template field


def test_changed_physics_fails(reduced):
    """A sidereal instead of a solar day must show up as a mismatch against the reference baseline row."""
    ref = report.read_reference("sensitivity")
    items = [("baseline", [f"constants.day_h={sensitivity.SIDEREAL_DAY_H}"])]
    new = sensitivity.sensitivity_table(items, extra=report.REDUCED["extra"])
    assert report.compare("sensitivity", new, ref[ref["label"] == "baseline"], RTOL, ATOL)
    same = sensitivity.sensitivity_table([("baseline", [])], extra=report.REDUCED["extra"])
    assert not report.compare("sensitivity", same, ref[ref["label"] == "baseline"], RTOL, ATOL)


def test_consistent_preset_has_no_oscillation_from_rest(reduced):
    """q = 0 is an exact equilibrium of the consistent preset: residual ~ round-off, motion < 1 cm.

    The motion is the integrator's error (atol_m = 0.1 mm on each of the 2N coordinates), not an oscillation;
    the thesis preset moves by kilometres in the same run."""
    inputs, _ = reduced
    row = inputs["sens"].set_index("label").loc["all_consistent"]
    assert row["residual_at_zero_N"] < 1e-6
    assert row["station_amplitude_km"] < 1e-5
    assert inputs["sens"].set_index("label").loc["baseline", "station_amplitude_km"] > 1.0
    assert np.isnan(row["station_period_h"])


def test_thesis_tables_deviation_and_selection():
    """Deviation = 100 (ours / published - 1); rows are picked by preset, case and parameter."""
    cat = pd.DataFrame({"preset": ["thesis"], "case": ["station_mass"], "station_mass_t": [50.0],
                        "station_period_h": [4.53 * 1.1], "first_mode_period_h": [4.53], "station_amplitude_km": [2.2],
                        "counterweight_amplitude_km": [1.0]})
    tab = report.thesis_tables(cat).set_index(["table", "quantity"])
    assert tab.loc[("4.1", "T_s dominant (h)"), "deviation_pct"] == pytest.approx(10.0)
    assert tab.loc[("4.1", "T_1 linear (h)"), "deviation_pct"] == pytest.approx(0.0)
    assert tab.loc[("4.4", "A_c (km)"), "deviation_pct"] == pytest.approx(100 * (1.0 / 2.0 - 1))
    assert set(tab.reset_index()["table"]) == {"4.1", "4.2", "4.4"}  # no climber / counterweight rows given


def test_converged_n():
    n = np.arange(1, 8)
    x = np.array([1.0, 1.1, 1.15, 1.1505, 1.1507, 1.1508, 1.1509])
    assert report.converged_n(n, x) == 3  # steps from N = 3 on are below 0.1 %
    assert report.converged_n(n, x, target=1.2) != report.converged_n(n, x, target=1.2)  # NaN: never within
    assert report.converged_n(n, x, target=1.151) == 3
    assert np.isnan(report.converged_n(n, np.full(7, np.nan)))


def test_crossing_and_conclusion_verdicts():
    """Verdict logic on a synthetic catalog: monotone trends reproduce, a crossing trajectory does not."""
    rows = []
    for ms, t1, a in ((50.0, 5.4, 3.0), (500.0, 6.0, 5.0)):
        rows.append({"preset": "thesis", "case": "station_mass", "station_mass_t": ms, "first_mode_period_h": t1,
                     "station_period_h": t1, "station_amplitude_km": a, "station_min_km": -2 * a,
                     "station_max_km": 0.0, "upper_amplitude_km": 0.01 * a, "counterweight_amplitude_km": a,
                     "station_mean_km": -a, "counterweight_scale": 1.0, "counterweight_mass_t": 330.0,
                     "climber_mass_kg": 0.0})
    rows.append({**rows[0], "case": "counterweight_mass", "counterweight_scale": 300 / 330, "station_min_km": -200.0,
                 "station_max_km": 30.0, "station_mean_km": -90.0, "station_amplitude_km": 115.0,
                 "counterweight_mass_t": 300.0})
    cat = pd.DataFrame(rows)
    assert report.crossing_km(cat.iloc[-1]) == 30.0
    out = {c["item"]: c["verdict"] for c in report.conclusions(cat, pd.DataFrame(), pd.DataFrame(), pd.DataFrame())}
    assert out["1"] == "reproduced" and out["2"] == "partly"  # no consistent-preset rows: thesis trend only
    assert out["3"] == "partly" and out["3b"] == "not reproduced"
    assert out["4"] == "reproduced"  # upper / lower = 0.01
    assert published.CONVERGED_N == 5
