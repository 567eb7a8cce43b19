"""climber.motion=transit through the pipeline: validation of every transit key, the run's variables and
flags, the catalog row and the command line (the physics itself: tests/test_transit*.py)."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import sepipe
from sepipe.analysis.catalog import row
from sepipe.analysis.sensitivity import merge

TRANSIT = ["climber.motion=transit", "climber.mass_kg=10000", "climber.start_km=20000", "climber.end_km=21000",
           "climber.speed_km_h=200", "sim.duration_h=6", "sim.initial=equilibrium", "model.basis=legendre",
           "model.n_modes=8"]


def with_(*changes):
    return merge(TRANSIT, list(changes))


@pytest.mark.parametrize("change, key", [
    (["climber.mass_kg=0"], "climber.mass_kg"),
    (["climber.speed_km_h=0"], "climber.speed_km_h"),
    (["climber.speed_km_h=-50"], "climber.speed_km_h"),
    (["climber.end_km=200000"], "climber.end_km"),
    (["climber.start_km=-5"], "climber.start_km"),
    (["climber.end_km=20000"], "climber.end_km"),  # no trip
    (["climber.ramp_min=400"], "climber.ramp_min"),  # 400 min at 200 km/h = 1333 km of ramps for 1000 km
    (["climber.end_km=30000"], "sim.duration_h"),  # 50 h trip in a 6 h run, not declared
    (["sim.solver=RK45"], "sim.solver"),
    (["sim.backend=cyrk", "model.method=fem"], "sim.backend"),
    (["climber.count=0"], "climber.count"),
])
def test_bad_transit_input_names_the_key(change, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.compose(with_(*change))


def test_an_unfinished_trip_is_accepted_when_said():
    cfg = sepipe.compose(with_("climber.end_km=30000", "climber.allow_unfinished=true"))
    assert cfg.climber.allow_unfinished


@pytest.fixture(scope="module")
def run():
    return sepipe.simulate(sepipe.compose(TRANSIT))


def test_transit_run_carries_the_climber_and_its_drive(run):
    for name, unit in (("climber_position", "km"), ("climber_speed", "km/h"), ("drive_force", "N"),
                       ("drive_work", "J"), ("energy_change", "J"), ("max_stress", "Pa")):
        assert run[name].attrs["units"] == unit and run[name].attrs["long_name"], name
    pos, speed = run["climber_position"].values[0], run["climber_speed"].values[0]
    # 1000 km at 200 km/h with 10 min ramps: arrives after 5 h 10 min, inside the 6 h run
    assert pos[0] == 20000.0 and pos[-1] == pytest.approx(21000.0, abs=1e-9)
    assert speed.max() == pytest.approx(200.0, rel=1e-12) and speed[-1] == 0.0
    # the rotating-frame energy of ribbon and climber changes by the drive's work (MC11), to the integrator's
    # tolerance (rtol 1e-9: measured 2.6e-9 of max |W|)
    work = run["drive_work"].values.sum(axis=0)
    np.testing.assert_allclose(run["energy_change"].values, work, atol=1e-7 * np.abs(work).max())
    assert run.attrs["energy_balance_relative"] < 1e-7
    # lifting 10 t by 1000 km against net gravity takes about m g_eff h: 3.9e9 J here
    assert 1e9 < work[-1] < 1e10


def test_stress_flags_follow_the_margin(run):
    # the 10 t climber raises the largest ribbon stress 0.55 % above E eps0 (35 GPa): no flag at the default
    # 10 % margin, a flag at 0.1 %
    assert run.attrs["design_stress_Pa"] == pytest.approx(35e9)
    assert 1.0 < run.attrs["max_stress_Pa"] / run.attrs["design_stress_Pa"] < 1.1
    assert run.attrs["stress_exceeded"] == 0 and run.attrs["ribbon_slack"] == 0
    tight = sepipe.simulate(sepipe.compose(with_("sim.stress_margin=0.001", "sim.duration_h=1",
                                                 "climber.end_km=20100")))
    assert tight.attrs["stress_exceeded"] == 1


def test_catalog_row_names_the_motion_and_the_flags(run, tmp_path):
    path = tmp_path / "transit.nc"
    run.to_netcdf(path, engine="netcdf4")
    r = row(path)
    assert r["climber_motion"] == "transit" and r["stress_exceeded"] == 0.0 and r["ribbon_slack"] == 0.0
    assert xr.load_dataset(path, engine="netcdf4")["climber_position"].dims == ("climber", "time")


def test_command_line_rejects_a_bad_transit_in_one_line(tmp_path):
    exe = shutil.which("sepipe-run", path=str(Path(sys.executable).parent)) or "sepipe-run"
    out = tmp_path / "x.nc"
    res = subprocess.run([exe, *with_("climber.speed_km_h=0"), f"output={out}"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    lines = [ln for ln in res.stderr.strip().splitlines() if ln]
    assert res.returncode == 2 and len(lines) == 1 and "climber.speed_km_h" in lines[0], res.stderr
    assert not out.exists()
