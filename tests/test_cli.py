"""The command-line tools: sepipe-run (single run, multirun, bad input) and sepipe-collect."""
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import xarray as xr

BIN = Path(sys.executable).parent
SHORT = ["sim.duration_h=1", "sim.output_step_min=10", "model.n_modes=2"]


def run(args, cwd):
    exe = shutil.which("sepipe-run", path=str(BIN)) or "sepipe-run"
    return subprocess.run([exe, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def test_single_run_writes_netcdf_that_round_trips_with_units(tmp_path):
    res = run(["constants=thesis", "station.mass_t=50", "output=run.nc",
               f"hydra.run.dir={tmp_path / 'hydra'}", *SHORT], tmp_path)
    assert res.returncode == 0, res.stderr
    ds = xr.load_dataset(tmp_path / "run.nc", engine="netcdf4")
    assert ds["time"].attrs["units"] == "h" and float(ds["time"][-1]) == pytest.approx(1.0)
    for name in ("station_displacement", "counterweight_displacement", "upper_displacement", "q", "period"):
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    for key in ("Conventions", "title", "source", "history", "references", "config_yaml", "config_hash",
                "sepipe_version", "git_commit", "numpy_version", "scipy_version", "xarray_version"):
        assert key in ds.attrs, key
    assert ds.attrs["station_mass_t"] == 50.0
    assert "mass_t: 50.0" in ds.attrs["config_yaml"]
    # the thesis preset is not in equilibrium at q = 0: the station moves by a measurable amount in 1 h
    assert float(abs(ds["station_displacement"]).max()) > 0.1


@pytest.mark.parametrize("bad, key", [
    (["station.mass_t=-5"], "station.mass_t"),
    (["station.mass_tt=5"], "station.mass_tt"),
    (["model.n_modes=0"], "model.n_modes"),
    (["station.mass_t=abc"], "station.mass_t"),
    (["ribbon.length_km=30000"], "ribbon.length_km"),
    (["climber.mass_kg=500", "climber.position_km=-3"], "climber.position_km"),
    (["-m", "station.mass_t=50,-1"], "station.mass_t"),
    (["model.method=fem", "sim.backend=cyrk"], "sim.backend"),
    (["sim.output_step_min=7"], "sim.output_step_min"),
    (["-cn", "config", "model.n_modes=0"], "model.n_modes"),
    # issue 13's validation holes: a singular-matrix traceback, Newton's failure, an unstable equilibrium
    # found only once the model is built, and inputs that were accepted
    (["station.mass_t=1e30"], "station.mass_t"),
    (["ribbon.length_km=1e7"], "ribbon.length_km"),
    (["ribbon.length_km=36000"], "ribbon.length_km"),
    (["counterweight.scale=0"], "counterweight.scale"),
    (["climber.position_km=1e9"], "climber.position_km"),
    (["climber.position_km=-5"], "climber.position_km"),
])
def test_bad_input_exits_nonzero_with_one_line_and_no_file(tmp_path, bad, key):
    out = tmp_path / "x.nc"
    args = [*SHORT, *bad] + ([] if "-m" in bad else [f"output={out}"])
    for flag, n in (("-m", 1), ("-cn", 2)):  # Hydra flags go before the overrides
        if flag in args:
            k = args.index(flag)
            args = args[k:k + n] + args[:k] + args[k + n:]
    res = run(args, tmp_path)
    assert res.returncode == 2, res.stderr
    lines = [ln for ln in res.stderr.strip().splitlines() if ln]
    assert len(lines) == 1 and key in lines[0], res.stderr
    assert not out.exists()
    assert not list(tmp_path.rglob("*.nc"))


def test_multirun_gives_one_directory_per_job_and_a_two_row_catalog(tmp_path):
    sweep = tmp_path / "sweep"
    res = run(["-m", "station.mass_t=50,100", f"hydra.sweep.dir={sweep}", *SHORT], tmp_path)
    assert res.returncode == 0, res.stderr
    runs = sorted(sweep.rglob("run.nc"))
    assert len(runs) == 2 and runs[0].parent != runs[1].parent
    exe = shutil.which("sepipe-collect", path=str(BIN)) or "sepipe-collect"
    res = subprocess.run([exe, str(sweep)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    df = pd.read_csv(sweep / "catalog.csv")
    assert sorted(df["station_mass_t"]) == [50.0, 100.0]
    cat_nc = xr.load_dataset(sweep / "catalog.nc", engine="netcdf4")
    assert cat_nc.sizes["run"] == 2
    assert cat_nc["station_amplitude_km"].attrs["units"] == "km"
    assert cat_nc["first_mode_period_h"].attrs["units"] == "h"


def test_collect_on_empty_folder_fails_clearly(tmp_path):
    exe = shutil.which("sepipe-collect", path=str(BIN)) or "sepipe-collect"
    res = subprocess.run([exe, str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and "no run NetCDF" in res.stderr


def test_collect_skips_its_own_catalog_and_foreign_files_and_names_unreadable_ones(tmp_path):
    (tmp_path / "a").mkdir()  # sepipe-run does not create a missing output folder
    res = run(["output=a/run.nc", f"hydra.run.dir={tmp_path / 'hydra'}", *SHORT], tmp_path)
    assert res.returncode == 0, res.stderr
    xr.Dataset({"x": ("t", [1.0, 2.0])}).to_netcdf(tmp_path / "a" / "foreign.nc", engine="netcdf4")
    exe = shutil.which("sepipe-collect", path=str(BIN)) or "sepipe-collect"
    for _ in range(2):  # the second pass must not read the first pass's own x.nc as a run
        res = subprocess.run([exe, str(tmp_path / "a"), "-o", str(tmp_path / "a" / "x.csv")],
                             capture_output=True, text=True, timeout=120)
        assert res.returncode == 0, res.stderr
        assert len(pd.read_csv(tmp_path / "a" / "x.csv")) == 1
    (tmp_path / "a" / "broken.nc").write_text("not netcdf")
    res = subprocess.run([exe, str(tmp_path / "a")], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "broken.nc" in res.stderr and len(res.stderr.strip().splitlines()) == 1
