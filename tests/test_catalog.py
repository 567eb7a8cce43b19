"""sepipe.analysis.catalog: the config parser (libyaml where PyYAML has it) gives yaml.safe_load's objects, and a
written catalog reads back."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

import sepipe
from sepipe.analysis import catalog
from sepipe.pipeline.compose import to_yaml


def frame() -> pd.DataFrame:
    """Columns of every kind a catalog has: floats with NaN, ints, bools, strings, None in an object column."""
    return pd.DataFrame({
        "case": ["baseline", "station_mass", "transit_speed"],
        "n_modes": [5, 5, 12],
        "station_period_h": [5.6, np.nan, 5.75],
        "climber_radial_inertia": [True, False, True],
        "climber_motion": ["static", None, "transit"],
        "stress_exceeded": [np.nan, np.nan, 0.0],
        "path": ["a.nc", "b.nc", "c.nc"],
    })


def test_written_catalog_reads_back(tmp_path):
    catalog.write(frame(), tmp_path / "c.csv", "test")
    back = xr.load_dataset(tmp_path / "c.nc", engine="netcdf4")
    assert back.sizes["run"] == 3 and back["station_period_h"].attrs["units"] == "h"
    assert pd.read_csv(tmp_path / "c.csv")["case"].tolist() == ["baseline", "station_mass", "transit_speed"]


@pytest.mark.parametrize("overrides", [["constants=thesis"], ["constants=consistent", "case=transit_pair"],
                                       ["constants=thesis_printed", "case=convergence_fem"]])
def test_config_parser_gives_safe_loads_objects(overrides):
    text = to_yaml(sepipe.compose(overrides))
    ours = yaml.load(text, Loader=catalog._YAML_LOADER)
    assert ours == yaml.safe_load(text) and repr(ours) == repr(yaml.safe_load(text))


def test_columns_are_grouped_by_kind_and_flags_are_cf_flags_in_the_netcdf(tmp_path):
    # issue 25, item 9: a catalog's columns by the kind of run they describe; yes/no columns as flags
    df = frame().assign(kind=["longitudinal", "longitudinal", "transit"], preset="thesis",
                        pendulum_period_h=np.nan, peak_stroke_km=np.nan, residual_amplitude_km=[np.nan, np.nan, 0.1])
    catalog.write(df, tmp_path / "c.csv", "test")
    cols = list(pd.read_csv(tmp_path / "c.csv").columns)
    assert cols[:3] == ["case", "kind", "preset"] and cols[-1] == "path"
    kinds = [catalog.column_kind(c) for c in cols[3:-1]]
    assert kinds == sorted(kinds, key=["all", "transit", "control", "planar"].index)  # contiguous groups
    assert {"climber_motion", "residual_amplitude_km", "stress_exceeded"} <= set(
        c for c in cols if catalog.column_kind(c) == "transit")
    raw = xr.open_dataset(tmp_path / "c.nc", engine="netcdf4", mask_and_scale=False)
    for flag, values in (("stress_exceeded", [-1, -1, 0]), ("climber_radial_inertia", [1, 0, 1])):
        assert raw[flag].dtype == np.int8 and raw[flag].values.tolist() == values
        assert raw[flag].attrs["flag_meanings"] == "false true" and list(raw[flag].attrs["flag_values"]) == [0, 1]
    assert raw["stress_exceeded"].attrs["kind"] == "transit" and raw["pendulum_period_h"].attrs["kind"] == "planar"
    assert raw["station_period_h"].attrs["kind"] == "all"
    raw.close()


def test_a_run_row_says_its_kind():
    assert catalog.run_kind({"model": {"dynamics": "planar"}}) == "planar"
    assert catalog.run_kind({"model": {"dynamics": "longitudinal"}, "control": {"actuator": "anchor"}}) == "control"
    assert catalog.run_kind({"model": {}, "control": {"actuator": "none"}, "climber": {"motion": "transit"}}) == "transit"
    assert catalog.run_kind({"model": {}, "control": {"actuator": "none"}, "climber": {"motion": "static"}}) == \
        "longitudinal"
