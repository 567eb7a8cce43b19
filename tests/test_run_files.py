"""Issue 13, item 2: a deleted, truncated or replaced run file is simulated again by the next `snakemake`
(rules/common.smk: sepipe.pipeline.files.outdated_run_lists), though Snakemake tracks only the case's runs.csv."""
from __future__ import annotations

import subprocess

import xarray as xr

from conftest import copy_workflow, snakemake_command

TARGET = "data/runs/thesis/baseline/runs.csv"
RUN = "data/runs/thesis/baseline/run.nc"


def _run(work, *args):
    cmd, kw = snakemake_command(work, *args)
    out = subprocess.run(cmd, timeout=300, **kw)
    assert out.returncode == 0, out.stdout[-3000:]
    return out.stdout


def test_damaged_run_file_is_simulated_again(tmp_path):
    work = copy_workflow(tmp_path / "wf")
    _run(work, "-j1", TARGET)
    run = work / RUN
    size = run.stat().st_size
    assert "Nothing to be done" in _run(work, "-j1", TARGET)
    with run.open("r+b") as fh:  # truncated, as by a full disk or a killed copy
        fh.truncate(size // 2)
    again = _run(work, "-j1", TARGET)
    assert "missing or changed run file" in again and "simulate_case" in again
    assert run.stat().st_size == size
    xr.open_dataset(run, engine="netcdf4").close()
    run.unlink()
    assert "simulate_case" in _run(work, "-j1", TARGET)
    assert run.is_file()
