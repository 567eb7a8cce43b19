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
