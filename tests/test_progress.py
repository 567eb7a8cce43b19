"""Progress of long runs on stderr (issue 13, item 6): the clock the integrators write (sepipe.physics.runtime.clock),
sepipe.pipeline.progress and the reports of ``sepipe-run`` and the DAG's ``run_case``."""
from __future__ import annotations

import io
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from sepipe import build_model, compose, simulate
from sepipe.physics.runtime import clock
from sepipe.pipeline import progress
from sepipe.physics.longitudinal.integrate import integrate

EXE = str(Path(sys.executable).with_name("sepipe-run"))


class _Tty(io.StringIO):
    def isatty(self):
        return True


@pytest.mark.parametrize("value, stream, expected", [
    ("on", io.StringIO(), True), ("1", io.StringIO(), True), ("TRUE", io.StringIO(), True),
    ("off", _Tty(), False), ("0", _Tty(), False), ("false", _Tty(), False),
    ("auto", _Tty(), True), ("auto", io.StringIO(), False), (None, _Tty(), True), (None, io.StringIO(), False),
])
def test_wanted_reads_on_off_and_auto_as_stderr_is_a_terminal(value, stream, expected):
    env = {} if value is None else {progress.ENV: value}
    assert progress.wanted(env, stream) is expected


@pytest.mark.parametrize("env, key", [({progress.ENV: "maybe"}, "SEPIPE_PROGRESS"),
                                      ({progress.ENV_EVERY: "0"}, "SEPIPE_PROGRESS_EVERY_S"),
                                      ({progress.ENV_EVERY: "soon"}, "SEPIPE_PROGRESS_EVERY_S"),
                                      ({progress.ENV_EVERY: "1e6"}, "SEPIPE_PROGRESS_EVERY_S")])
def test_a_bad_setting_is_an_error_naming_the_variable_and_its_range(env, key):
    with pytest.raises(ValueError, match=key):
        progress.from_environment("x", 1.0, env)


def test_every_defaults_and_reads_seconds():
    assert progress.every({}) == progress.EVERY_S
    assert progress.every({progress.ENV_EVERY: "2.5"}) == 2.5


def test_the_line_says_setting_up_then_the_rate_from_the_first_motion_then_the_stage():
    rep = progress.Report("m", duration_h=10.0, enabled=False)
    with rep:
        t0 = time.monotonic()
        assert rep.line(t0).endswith("0.0 of 10 h simulated (0 %), setting up")
        clock.CLOCK[0] = 3600.0  # first motion seen at t0 + 5 s: the rate counts from here
        assert "integrating" in rep.line(t0 + 5.0)
        clock.CLOCK[0] = 3 * 3600.0  # 2 simulated hours in 4 wall seconds: 0.5 h per s, 7 h left = 14 s
        assert rep.line(t0 + 9.0) == "3.0 of 10 h simulated (30 %), 0.5 h per s, about 14 s left"
        clock.reached(36000.0)
        rep.stage("writing the NetCDF")
        assert rep.line(t0 + 30.0) == "10.0 of 10 h simulated (100 %), writing the NetCDF"


def test_a_report_prints_after_its_first_interval_and_closes_with_the_wall_time():
    out = io.StringIO()
    with progress.Report("case-a", duration_h=1.0, stream=out, every_s=0.05) as rep:
        deadline = time.monotonic() + 30.0  # wait for two lines, not for a time (a busy machine is slow)
        while rep.lines < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
    lines = out.getvalue().splitlines()
    assert rep.lines == len(lines) >= 3
    assert all(line.startswith("sepipe-run [case-a]: ") for line in lines)
    assert lines[-1].startswith("sepipe-run [case-a]: done in ")


def test_a_short_run_prints_nothing():
    out = io.StringIO()
    with progress.Report("quick", duration_h=1.0, stream=out):
        pass
    assert out.getvalue() == ""


def _watch(job):
    """Run ``job`` while a thread samples the clock; return the values seen strictly inside the run."""
    seen, done = [], threading.Event()

    def sample():
        while not done.is_set():
            seen.append(float(clock.CLOCK[0]))
            time.sleep(0.005)

    thread = threading.Thread(target=sample)
    clock.CLOCK[0] = 0.0
    thread.start()
    try:
        job()
    finally:
        done.set()
        thread.join()
    return seen


@pytest.mark.parametrize("backend", ["cyrk", "scipy"])
def test_the_integrators_write_the_clock_while_they_run(backend):
    """The compiled kernel (C callback, no GIL held by the solver) and the Python right-hand side both store the
    time they evaluate; a second thread sees it move during the solve, and the clock ends at the duration."""
    model = build_model(compose(["model.n_modes=20"]))
    duration = (400 if backend == "cyrk" else 40) * 3600.0
    q0 = np.zeros(model.n)
    q0[0] = 1e3
    seen = _watch(lambda: integrate(model, q0, np.zeros(model.n), duration, 401, backend=backend))
    inside = [t for t in seen if 0.0 < t < duration]
    assert len(set(inside)) >= 2, f"{backend}: the clock did not move during the solve ({len(seen)} samples)"
    assert np.all(np.diff(inside) > -duration / 10)  # stages run a step ahead at most, never back to the start
    assert clock.CLOCK[0] == duration


def test_the_planar_and_transit_kernels_write_the_clock():
    for case in (["case=planar_convergence", "sweep.values=[4]", "sim.duration_h=48",
                  "climber.allow_unfinished=true"],
                 ["case=transit_speed", "climber.speed_km_h=500", "sim.after_arrival_h=2"]):
        cfg = compose(case)
        seen = _watch(lambda: simulate(cfg))  # noqa: B023 - called at once
        end = cfg.sim.duration_h * 3600.0
        assert any(0.0 < t < end for t in seen), case
        assert clock.CLOCK[0] == end, case


def test_a_report_changes_no_number_of_the_run():
    cfg = compose(["case=planar_convergence", "sweep.values=[4]", "sim.duration_h=24", "climber.allow_unfinished=true"])
    quiet = simulate(cfg)
    with progress.Report("x", 24.0, stream=io.StringIO(), every_s=0.01):
        loud = simulate(cfg)
    for name in quiet.data_vars:
        np.testing.assert_array_equal(quiet[name].values, loud[name].values, err_msg=name)


def test_run_case_reports_each_member_in_its_log_only_when_asked(tmp_path, monkeypatch):
    """What the DAG's simulate_case script does: the report goes to the job's log, silent by default (a log is
    not a terminal), one report per member with SEPIPE_PROGRESS=on."""
    from sepipe.pipeline.runner import run_case

    case = ["case=station_mass", "model.n_modes=20", "sim.duration_h=150"]
    monkeypatch.setenv(progress.ENV_EVERY, "0.1")
    monkeypatch.setenv(progress.ENV, "on")
    with open(tmp_path / "on.log", "a", buffering=1) as log:
        run_case([*case, "sweep.values=[100,200]"], tmp_path / "on", report_to=log)
    text = (tmp_path / "on.log").read_text()
    for label in ("mass_t-100", "mass_t-200"):
        assert f"sepipe-run [{label}]: " in text and "h simulated" in text
        assert f"sepipe-run [{label}]: done in " in text
    monkeypatch.delenv(progress.ENV)
    with open(tmp_path / "auto.log", "a", buffering=1) as log:
        run_case([*case, "sweep.values=[100]"], tmp_path / "auto", report_to=log)
    assert (tmp_path / "auto.log").read_text() == ""


def _sepipe_run(tmp_path, env_extra, *args):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SEPIPE_PROGRESS")}
    env.update(env_extra)
    return subprocess.run([EXE, *args], cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)


def test_sepipe_run_shows_progress_when_asked_and_is_silent_on_a_pipe(tmp_path):
    args = ("model.n_modes=20", "sim.duration_h=150")
    loud = _sepipe_run(tmp_path, {progress.ENV: "on", progress.ENV_EVERY: "0.1"}, *args, f"output={tmp_path / 'a.nc'}")
    assert loud.returncode == 0, loud.stderr
    lines = loud.stderr.splitlines()
    assert any("h per s, about" in line and "left" in line for line in lines), loud.stderr
    assert lines[-1].startswith("sepipe-run [a]: done in "), loud.stderr
    assert loud.stdout.strip() == str(tmp_path / "a.nc")
    quiet = _sepipe_run(tmp_path, {progress.ENV_EVERY: "0.1"}, *args, f"output={tmp_path / 'b.nc'}")
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr
    a, b = xr.open_dataset(tmp_path / "a.nc"), xr.open_dataset(tmp_path / "b.nc")
    np.testing.assert_array_equal(a["station_displacement"].values, b["station_displacement"].values)


def test_sepipe_run_refuses_a_bad_setting_in_one_line_without_a_file(tmp_path):
    res = _sepipe_run(tmp_path, {progress.ENV: "maybe"}, f"output={tmp_path / 'x.nc'}")
    assert res.returncode == 2
    assert res.stderr.strip().splitlines() == [
        "sepipe-run: error: SEPIPE_PROGRESS: must be on, off or auto (or 1, 0, true, false); got 'maybe'"]
    assert not (tmp_path / "x.nc").exists()


def test_the_time_left_follows_the_recent_rate_so_a_slowing_run_does_not_repeat_its_estimate():
    # issue 25, item 9: the rate since the start kept "about 64 s left" on successive lines of a run that slowed
    rep = progress.Report("slow", duration_h=100.0, enabled=False)
    with rep:
        t0 = time.monotonic()
        clock.CLOCK[0] = 3600.0
        rep.line(t0)  # first motion
        lefts = []
        for k, simulated_h in enumerate([11, 12, 13, 14, 15, 16], start=1):  # 1 h/s for 10 s, then 0.1 h/s
            clock.CLOCK[0] = simulated_h * 3600.0
            lefts.append(rep.line(t0 + 10.0 * k).rsplit("about ", 1)[1])
    assert lefts[0] == "89 s left"  # 89 h at 1 h/s
    assert lefts[-1] == "14 min left"  # 84 h at the last 30 s' 0.1 h/s (since the start, 0.25 h/s: 6 min)


def test_auto_on_a_log_or_pipe_is_one_line_after_a_while_and_one_at_the_end():
    # issue 25, item 9: a long run whose stderr is not a terminal printed nothing at all
    quiet = progress.from_environment("x", 24.0, environ={}, stream=io.StringIO())
    assert quiet.enabled and quiet.once and quiet.first_s == progress.QUIET_FIRST_S
    assert not progress.from_environment("x", 24.0, environ={progress.ENV: "off"}, stream=io.StringIO()).enabled
    out = io.StringIO()
    with progress.Report("q", duration_h=1.0, stream=out, first_s=0.01, every_s=0.01, once=True) as rep:
        deadline = time.monotonic() + 30.0
        while rep.lines < 1 and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.1)  # ten intervals: a report that is not `once` would print again in them
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and "h simulated" in lines[0] and lines[1].startswith("sepipe-run [q]: done in ")
