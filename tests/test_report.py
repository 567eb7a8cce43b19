"""The reproduction report's numbers, regenerated on a reduced grid and compared with committed references.

The reduced grid (``sepipe.analysis.regression.REDUCED``: N = 3, 12 h runs, a few sweep members and sensitivity
items, FEM with 50 elements) takes about 30 s. Its tables are compared with ``data/reference/report_*.csv``;
after an intended change of the physics regenerate them with
``.venv/bin/python -m sepipe.analysis.regression --write-reference`` and commit the diff together with the change.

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

from sepipe.analysis import convergence as cv
from sepipe.analysis import published, regression, sensitivity, verdicts
from sepipe.pipeline.provenance import git_commit
from sepipe.rendering import report
from sepipe.rendering.labels import fem_name

RTOL, ATOL = 1e-6, 1e-5


@pytest.fixture(scope="module")
def reduced(tmp_path_factory):
    inputs = regression.reduced_inputs(tmp_path_factory.mktemp("reduced"))
    return inputs, regression.reduced_frames(inputs)


@pytest.mark.parametrize("name", list(regression.COMPARED))
def test_reduced_grid_matches_reference(reduced, name):
    _, frames = reduced
    problems = regression.compare(name, frames[name], regression.read_reference(name), RTOL, ATOL)
    assert not problems, "\n".join(problems[:20])


def test_report_markdown_is_complete(reduced):
    inputs, _ = reduced
    text = report.build_report(inputs["cat"], inputs["sens"], inputs["attr"], inputs["design"], inputs["linear"])
    for heading in ("## Verdicts", "### Table 4.1", "### Table 4.3", "### Table 4.4", "## Figures 4.1-4.14",
                    "## Why the thesis", "## Sensitivity", "## Convergence", "## Chapter-2 numbers"):
        assert heading in text
    assert not re.search(r"\bnan\b", text, re.I)  # every number was filled in or marked "—"
    assert "{" not in text.replace("{preset}", "").replace("{case}", "")  # no unfilled template field
    # no version or commit in the report (an unchanged result leaves it unchanged): they go to provenance.yaml
    commit = git_commit().removesuffix("-dirty")
    assert "commit `" not in text and (commit == "unknown" or commit not in text)
    assert "`data/report/provenance.yaml`" in text


def test_changed_physics_fails(reduced):
    """A sidereal instead of a solar day must show up as a mismatch against the reference baseline row."""
    ref = regression.read_reference("sensitivity")
    items = [("baseline", [f"constants.day_h={sensitivity.SIDEREAL_DAY_H}"])]
    new = sensitivity.sensitivity_table(items, extra=regression.REDUCED["extra"])
    assert regression.compare("sensitivity", new, ref[ref["label"] == "baseline"], RTOL, ATOL)
    same = sensitivity.sensitivity_table([("baseline", [])], extra=regression.REDUCED["extra"])
    assert not regression.compare("sensitivity", same, ref[ref["label"] == "baseline"], RTOL, ATOL)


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


def test_day_break_keeps_the_24_h_geo_radius(reduced):
    """Breaking the day in the consistent preset keeps R_G at its 24 h value, so R_G is no longer the synchronous
    radius and the station's equilibrium moves; a sidereal day with R_G derived from it would move nothing."""
    attr = reduced[0]["attr"].set_index(["direction", "change"])
    none, day = attr.loc[("break one in consistent", "none")], attr.loc[("break one in consistent", "day")]
    assert day["geo_radius_km"] == pytest.approx(none["geo_radius_km"], rel=1e-14)
    assert day["synchronous_radius_km"] < day["geo_radius_km"] - 50.0  # sidereal: about 77 km lower
    assert day["station_equilibrium_km"] > 1.0


def test_missing_reference_or_column_raises():
    with pytest.raises(KeyError, match="climber_1000kg"):  # its reference item is not among the items
        sensitivity.sensitivity_table([("climber_1000kg_inertia", [])])
    cat = pd.DataFrame({"preset": ["thesis"], "case": ["station_mass"], "station_mass_t": [50.0]})
    assert verdicts.pick(cat, "thesis", "station_mass", station_mass_t=100.0) is None  # no matching row
    with pytest.raises(KeyError, match="climber_mass_kg"):
        verdicts.pick(cat, "thesis", "station_mass", climber_mass_kg=100.0)


def test_thesis_tables_deviation_and_selection():
    """Deviation = 100 (ours / published - 1); rows are picked by preset, case and parameter."""
    cat = pd.DataFrame({"preset": ["thesis"], "case": ["station_mass"], "station_mass_t": [50.0],
                        "station_period_h": [4.53 * 1.1], "first_mode_period_h": [4.53], "station_amplitude_km": [2.2],
                        "counterweight_amplitude_km": [1.0], "counterweight_scale": [1.0],
                        "counterweight_mass_t": [330.0], "climber_mass_kg": [0.0], "climber_position_km": [20000.0]})
    tab = verdicts.thesis_tables(cat).set_index(["table", "quantity"])
    assert tab.loc[("4.1", "T_s dominant (h)"), "deviation_pct"] == pytest.approx(10.0)
    assert tab.loc[("4.1", "T_1 linear (h)"), "deviation_pct"] == pytest.approx(0.0)
    assert tab.loc[("4.4", "A_c (km)"), "deviation_pct"] == pytest.approx(100 * (1.0 / 2.0 - 1))
    assert set(tab.reset_index()["table"]) == {"4.1", "4.2", "4.4"}  # no climber / counterweight rows given


def test_convergence_verdict_is_sepipe_convergence():
    """The report's convergence verdict is sepipe.analysis.convergence.converged_n on that module's table.

    T_1 over N = 1..7: changes 10, 4.5, 0.04, 0.02, 0.77, 0.01 %: a single change below 0.1 % first at N = 4,
    every further change below 0.1 % only from N = 7; FEM (linear modes, 1000 el.) 1.16 h: within 0.1 % of it
    from N = 6 (gap -0.086 %)."""
    t1 = [1.0, 1.1, 1.1495, 1.15, 1.1502, 1.159, 1.15911]
    rows = [{"preset": "thesis", "case": "convergence", "n_modes": n, "n_elements": 200, "first_mode_period_h": t,
             "station_period_h": t, "station_amplitude_km": 3.0, "counterweight_amplitude_km": 4.0}
            for n, t in zip(range(1, 8), t1)]
    rows.append({**rows[0], "case": "convergence_fem", "n_modes": 5, "n_elements": 100, "first_mode_period_h": 1.159,
                 "station_period_h": 1.159})
    cat = pd.DataFrame(rows)
    linear = pd.DataFrame({"preset": ["thesis"], "station_mass_t": [200.0], "method": ["fem"], "n": [1000],
                           "first_mode_period_h": [1.16]})
    conv = verdicts.convergence_table(cat, linear)
    verdict = verdicts.convergence_verdict(conv).set_index("quantity")
    table = cv.convergence_table(cat[cat["case"] == "convergence"], cat[cat["case"] == "convergence_fem"],
                                 pd.DataFrame({"n_elements": [1000], "first_mode_period_h": [1.16]}))
    expected = cv.converged_n(table).set_index("quantity")
    for col in ("first_n", "sustained_n", "within_n", "gap_at_max_n_pct"):
        np.testing.assert_array_equal(verdict[col], expected.loc[verdict.index, col])
    v = verdict.loc["first_mode_period_h"]
    assert (v["first_n"], v["sustained_n"], v["within_n"]) == (4, 7, 6)
    assert v["target"] == 1.16 and (v["target_source"], v["target_resolution"]) == ("fem_linear_modes", 1000)
    assert fem_name(v["target_source"], v["target_resolution"]) == "1000-element FEM (linear modes)"
    assert v["gap_n5_pct"] == pytest.approx(100 * (t1[published.CONVERGED_N - 1] / 1.16 - 1))
    text = report.convergence_markdown(conv, verdict.reset_index(), linear)
    assert "first at N = 4 and stays below for every further N from N = 7" in text
    assert "within 0.1 % only from N = 6" in text
    assert np.isnan(cv.converged_n(table.assign(change_first_mode_period_h_pct=10.0))
                    .set_index("quantity").loc["first_mode_period_h", "sustained_n"])  # never below: NaN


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
    assert verdicts.crossing_km(cat.iloc[-1]) == 30.0
    items = verdicts.conclusions(cat, pd.DataFrame(), pd.DataFrame(), pd.DataFrame())
    out = {c["item"]: c["verdict"] for c in items}
    assert out["1"] == "reproduced" and out["2"] == "partly"  # no consistent-preset rows: thesis trend only
    assert out["3"] == "partly" and out["3b"] == "not reproduced"
    assert out["4"] == "reproduced"  # upper / lower = 0.01
    # the records carry numbers, the report words them (templates/conclusions.md)
    assert all(isinstance(c["verdict"], str) and "evidence" not in c for c in items)
    text = report.conclusions_markdown(items)
    assert "crosses the start by 30.0 km" in text and "largest excursion to the other side" in text
