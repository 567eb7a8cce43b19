"""Tables 4.1-4.4, the design table, the Markdown writer and the convergence summary on synthetic catalogs.

Published numbers are the thesis' (Tables 4.1-4.4, section 2.2) as stored in sepipe.analysis.published; every
expected value below is written out by hand from those tables.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sepipe.analysis import convergence as cv
from sepipe.analysis import tables
from sepipe.rendering.markdown import markdown


def catalog(**columns) -> pd.DataFrame:
    """A run catalog with the columns the tables read; unspecified metrics are filled with 1.0."""
    n = len(next(iter(columns.values())))
    base = {"station_mass_t": [200.0] * n, "counterweight_scale": [1.0] * n, "counterweight_mass_t": [330.0] * n,
            "climber_mass_kg": [0.0] * n, "climber_position_km": [20000.0] * n, "station_period_h": [5.0] * n,
            "first_mode_period_h": [5.5] * n, "station_amplitude_km": [3.0] * n,
            "counterweight_amplitude_km": [4.0] * n}
    base.update(columns)
    return pd.DataFrame(base)


def test_deviation_pct_and_missing_published():
    # 4.8 h against Table 4.1's 4.80 h is 0 %; 5.28 h is +10 %; no published value gives NaN
    out = tables.deviation_pct([4.8, 5.28, 1.0, 1.0], [4.8, 4.8, math.nan, 0.0])
    np.testing.assert_allclose(out[:2], [0.0, 10.0], atol=1e-12)
    assert np.isnan(out[2:]).all()


def test_at_rest_masks_below_noise_km():
    assert tables.at_rest([1e-7, tables.NOISE_KM, 3.0]).tolist() == [True, False, False]
    assert math.isnan(tables.unless_at_rest(5.0, 1e-7)) and tables.unless_at_rest(5.0, 3.0) == 5.0
    s = tables.unless_at_rest(pd.Series([5.0, 6.0], index=[3, 4]), [3.0, 1e-7])
    assert s.index.tolist() == [3, 4] and s[3] == 5.0 and math.isnan(s[4])


def test_table_4_1_sorted_published_and_rest_masked():
    df = catalog(station_mass_t=[500.0, 50.0, 200.0], station_period_h=[6.0, 0.2, 5.28],
                 station_amplitude_km=[4.0, 1e-7, 3.0], first_mode_period_h=[6.05, 5.47, 5.66])
    t = tables.table_4_1(df)
    assert t["m_s_t"].tolist() == [50.0, 200.0, 500.0]
    assert t["T_s_thesis_h"].tolist() == [4.53, 4.80, 5.33]  # Table 4.1
    assert math.isnan(t["T_s_h"][0])  # at rest (1e-7 km): a fitted period of round-off is not reported
    assert t["T_s_deviation_pct"][1] == pytest.approx(10.0)  # 5.28 / 4.80 - 1
    assert t["first_mode_deviation_pct"][2] == pytest.approx(100 * (6.05 / 5.33 - 1))


def test_table_4_2_and_4_3_published_columns():
    t2 = tables.table_4_2(catalog(station_mass_t=[100.0, 400.0], station_amplitude_km=[2.3, 6.8]))
    assert t2["A_s_thesis_km"].tolist() == [2.3, 3.4]  # Table 4.2
    np.testing.assert_allclose(t2["A_s_deviation_pct"], [0.0, 100.0], atol=1e-12)
    t3 = tables.table_4_3(catalog(climber_mass_kg=[1000.0, 100.0, 500.0], station_amplitude_km=[1, 2, 3]))
    assert t3["m_e_kg"].tolist() == [100.0, 500.0, 1000.0]
    assert t3["A_s_thesis_km"].tolist() == [2.65, 3.35, 4.15]  # Table 4.3
    assert t3["A_s_km"].tolist() == [2, 3, 1]


def test_table_4_4_rows_in_thesis_order_with_counterweight_lookup():
    sm = catalog(station_mass_t=[200.0, 50.0])
    cw = catalog(counterweight_scale=[1.0909090909090908, 0.9090909090909091, 0.95, 1.05],
                 counterweight_mass_t=[360.0, 300.0, 313.5, 346.5], station_amplitude_km=[87.0, 90, 52, 47])
    t = tables.table_4_4(sm, cw)
    assert t["m_c_thesis_t"].tolist() == [330.0, 330.0, 300.0, 313.5, 346.5, 360.0]
    assert t["m_s_t"].tolist() == [50.0, 200.0, 200.0, 200.0, 200.0, 200.0]
    # Table 4.4: 50 t -> A_c 2 km; 300 t -> (4.80 h, 90 km, 90 km); 346.5 t -> T_s 4.87 h; 360 t -> A_c 88 km
    assert t["A_c_thesis_km"][0] == 2.0
    assert tuple(t.loc[2, ["T_s_thesis_h", "A_s_thesis_km", "A_c_thesis_km"]]) == (4.80, 90.0, 90.0)
    assert t["T_s_thesis_h"][4] == 4.87 and t["A_c_thesis_km"][5] == 88.0
    assert t["A_s_km"].tolist()[2:] == [90.0, 52.0, 47.0, 87.0]
    assert t["first_mode_period_h"].tolist() == [5.5] * 6  # our first linear period beside T_s


def test_design_table_matches_published_and_skips_absent_keys():
    summary = {"counterweight_mass_t": 330.0, "taper_ratio": 5.7, "ribbon_mass_t": 990.0,
               "counterweight_mass_144000km_t": 75.0, "unknown_key": 1.0}
    t = tables.design_table(summary).set_index("quantity")
    assert list(t.index) == ["counterweight_mass_t", "counterweight_mass_144000km_t", "ribbon_mass_t",
                             "taper_ratio"]
    assert t.loc["taper_ratio", "thesis"] == 6.0  # 2.2.1 "about 6"
    assert t.loc["taper_ratio", "deviation_pct"] == pytest.approx(-5.0)
    assert t.loc["counterweight_mass_144000km_t", "thesis"] == 50.0  # 2.2.2 "about 50 tons"
    assert t.loc["counterweight_mass_144000km_t", "deviation_pct"] == pytest.approx(50.0)


def test_markdown_layout_numbers_and_nan():
    df = pd.DataFrame({"name": ["a|b", "c"], "n": [1, 20], "x": [4.53, math.nan], "y": [1234567.0, 1.5e-7]})
    text = markdown(df, "Table X.", ["a note"], digits=3)
    lines = text.splitlines()
    assert lines[0] == "**Table X.**" and lines[1] == ""
    header, rule, row1, row2 = lines[2:6]
    assert [c.strip() for c in header.strip("|").split("|")] == ["name", "n", "x", "y"]
    assert rule == "| ---- | --: | ---: | -------: |"  # text left-aligned, numbers right-aligned
    assert "a\\|b" in row1 and "4.53" in row1 and "1.23e+06" in row1
    assert "n/a" in row2 and "1.50e-07" in row2
    assert lines[-1] == "- a note"
    assert len({len(line) for line in lines[2:6]}) == 1  # columns padded to one width


def test_relative_change_and_converged_n():
    assert np.isnan(cv.relative_change_pct([1.0])[0])
    np.testing.assert_allclose(cv.relative_change_pct([1.0, 1.1, 1.1])[1:], [10.0, 0.0], atol=1e-12)
    # periods 5.0, 5.5, 5.502 (0.036 %), 5.6 (1.8 %), 5.6028 (0.05 %), 5.6039 (0.02 %): first hit N = 3,
    # sustained from N = 5; FEM reference 5.61
    n = [1, 2, 3, 4, 5, 6]
    am = catalog(station_mass_t=[200.0] * 6, first_mode_period_h=[5.0, 5.5, 5.502, 5.6, 5.6028, 5.6039],
                 station_period_h=[5.0] * 6, station_amplitude_km=[1e-7] * 6)
    am["n_modes"], am["n_elements"] = n, 200
    fem = catalog(station_mass_t=[200.0], first_mode_period_h=[5.609], station_amplitude_km=[1e-7])
    fem["n_modes"], fem["n_elements"] = 5, 200
    modes = pd.DataFrame({"n_elements": [500, 3000], "first_mode_period_h": [5.6099, 5.61]})
    table = cv.convergence_table(am, fem, modes)
    sources = ["assumed_modes_simulated"] * 6 + ["fem_simulated"] + ["fem_linear_modes"] * 2 + ["fem_extrapolated"]
    assert table["source"].tolist() == sources
    # Richardson from 500 and 3000 elements (h^2): 5.61 + (5.61 - 5.6099) / (6^2 - 1), the reference of T_1
    ext = table[table["source"] == "fem_extrapolated"].iloc[0]
    assert ext["first_mode_period_h"] == pytest.approx(5.61 + 0.0001 / 35, rel=1e-12)
    assert ext["resolution"] == 3000
    assert table["station_amplitude_km"].isna().all()  # at rest: no amplitude, no period
    s = cv.converged_n(table).set_index("quantity")
    assert s.loc["first_mode_period_h", "first_n"] == 3
    assert s.loc["first_mode_period_h", "sustained_n"] == 5
    assert math.isnan(s.loc["first_mode_period_h", "within_n"])  # N = 6 is still 0.11 % below 5.61
    ref = 5.61 + 0.0001 / 35
    assert s.loc["first_mode_period_h", "gap_at_max_n_pct"] == pytest.approx(100 * (5.6039 / ref - 1))
    assert math.isnan(s.loc["station_amplitude_km", "first_n"])
    assert cv.mode_lock_note(table) is None


def test_mode_lock_note_when_period_is_a_different_mode():
    am = catalog(station_period_h=[5.7, 5.8], station_amplitude_km=[4.0, 4.1])
    am["n_modes"], am["n_elements"] = [19, 20], 200
    fem = catalog(station_period_h=[2.1], station_amplitude_km=[4.3])
    fem["n_modes"], fem["n_elements"] = 5, 200
    modes = pd.DataFrame({"n_elements": [500], "first_mode_period_h": [5.75]})
    note = cv.mode_lock_note(cv.convergence_table(am, fem, modes))
    assert note is not None and "5.800 h" in note and "2.100 h" in note
