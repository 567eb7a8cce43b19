"""Issue 25, item 9: a ``-m`` sweep's job folders are named by the overrides that differ between its jobs."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import xarray as xr

from sepipe.pipeline.schema import sweep_subdir

BIN = Path(sys.executable).parent


def test_job_folders_carry_the_swept_overrides_and_hold_those_runs(tmp_path):
    exe = shutil.which("sepipe-run", path=str(BIN)) or "sepipe-run"
    sweep = tmp_path / "sw"
    res = subprocess.run([exe, "-m", "station.mass_t=50,100", "model.n_modes=2", "sim.duration_h=1",
                          "sim.output_step_min=10", f"hydra.sweep.dir={sweep}"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    folders = sorted(p.name for p in sweep.iterdir() if p.is_dir())
    assert folders == ["0-station.mass_t=50", "1-station.mass_t=100"]  # the fixed keys are left out
    for name, mass in zip(folders, (50.0, 100.0)):
        assert xr.load_dataset(sweep / name / "run.nc", engine="netcdf4").attrs["station_mass_t"] == mass


def test_a_folder_name_has_no_slash_and_a_bounded_length():
    assert sweep_subdir(3, "") == "3"
    assert sweep_subdir(0, "case=a/b") == "0-case=a_b"
    assert len(sweep_subdir(12, "x" * 500)) == 120
