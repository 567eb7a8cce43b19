"""The in-process runner and the file writers: atomic, readable outputs; a reduced sweep is checked."""
import os
import stat

import pandas as pd
import pytest
import xarray as xr

from sepipe.analysis.catalog import catalog_case
from sepipe.pipeline.files import atomic_output, write_netcdf
from sepipe.pipeline.runner import run_case

TINY = ["sim.duration_h=0.5", "sim.output_step_min=5", "model.n_modes=2"]


def test_run_case_writes_the_requested_members_and_their_catalog(tmp_path):
    paths = catalog_case(["constants=thesis", "case=station_mass", *TINY], tmp_path, only=["mass_t-50", "mass_t-500"])
    assert sorted(p.name for p in paths) == ["mass_t-50.nc", "mass_t-500.nc"]
    cat = pd.read_csv(tmp_path / "catalog.csv")
    assert sorted(cat["station_mass_t"]) == [50.0, 500.0]
    assert set(cat["integrator"].str.split().str[0]) <= {"CyRK", "scipy"}
    assert xr.load_dataset(tmp_path / "catalog.nc", engine="netcdf4").sizes["run"] == 2


@pytest.mark.parametrize("only", [["mass_t-77"], []])
def test_run_case_rejects_unknown_or_empty_member_lists_before_running(tmp_path, only):
    with pytest.raises(ValueError, match="sweep.values"):
        run_case(["constants=thesis", "case=station_mass", *TINY], tmp_path, only=only)
    assert not list(tmp_path.iterdir())


def test_outputs_get_the_usual_permissions(tmp_path):
    # mkstemp-style 0600 files would be unreadable by the group; outputs follow the umask like open() does
    umask = os.umask(0o022)
    try:
        path = write_netcdf(xr.Dataset({"x": ("t", [1.0])}), tmp_path / "x.nc")
    finally:
        os.umask(umask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


def test_atomic_output_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "out.csv"
    with pytest.raises(RuntimeError):
        with atomic_output(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("killed")
    assert list(tmp_path.iterdir()) == []
