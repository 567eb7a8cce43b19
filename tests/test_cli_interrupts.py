"""Interrupting sepipe-run (issue 13, item 1): at any moment it ends within a second, with one line on stderr,
exit 128 + the signal (130 for Ctrl-C) and no temporary file; temporaries of dead processes are removed.

The subprocess tests land the signal where it used to go wrong: inside CyRK's compiled integration (which
holds the GIL for seconds: a Python handler would only run once it returns) and inside xarray's NetCDF
write (where an interrupt used to hang on a lock of xarray's file manager, forever).
"""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from sepipe.pipeline import files, testhooks
from sepipe.pipeline.files import atomic_output, remove_stale_temporaries, sigint_deferred, write_netcdf

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="uses /proc and POSIX signals")

EXE = shutil.which("sepipe-run", path=str(Path(sys.executable).parent)) or "sepipe-run"
LONG_INTEGRATION = ["sim.duration_h=8000"]  # CyRK DOP853, about 4 s inside one compiled call
LIMIT_S = 2.0  # measured: 0.04-0.09 s from the signal to the exit


def _default_sigint():
    """A run started from a terminal: SIGINT at its default, also when these tests run in the background
    (nohup, a CI runner), where an ignored SIGINT is inherited and sepipe-run rightly leaves it ignored."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture(autouse=True)
def _python_sigint():
    """In-process tests need Python's own SIGINT handler, whatever the runner inherited."""
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def start(tmp_path, extra, env=None):
    out = tmp_path / "x.nc"
    proc = subprocess.Popen([EXE, f"output={out}", *extra], cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=_default_sigint,
                            env={**os.environ, **(env or {})})
    return proc, out


def event(tmp_path, name):
    """The marker file sepipe-run creates when the event happens (:mod:`sepipe.pipeline.testhooks`), kept out of
    ``tmp_path`` so that the checks of what the run leaves there see only the run's own files."""
    folder = tmp_path.parent / f"{tmp_path.name}-events"
    folder.mkdir(exist_ok=True)
    return folder / name


def wait_for(predicate, proc, timeout=120.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.01)
    proc.kill()
    pytest.fail("timed out waiting for the run to get there")


def children(pid: int) -> list[int]:
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def in_cyrk(pid: int) -> bool:
    """The process has loaded CyRK's solver (imported where the integration starts)."""
    try:
        return "CyRK/cy/pysolver" in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


def interrupt(proc, sig):
    sent = time.monotonic()
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("sepipe-run hung after the interrupt")
    return time.monotonic() - sent, err


def assert_clean_end(proc, err, elapsed, code, tmp_path, worker=None):
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert proc.returncode == code, err
    assert len(lines) == 1 and "interrupted" in lines[0], err
    assert elapsed < LIMIT_S, f"{elapsed:.2f} s"
    assert not [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp") or p.suffix == ".nc"]
    assert not (tmp_path / "outputs").exists()
    if worker is not None:  # killed and reaped, not left running
        assert not Path(f"/proc/{worker}").exists()


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_interrupt_during_the_compiled_integration(tmp_path, sig, code):
    integrating = event(tmp_path, "integrating")
    proc, _ = start(tmp_path, LONG_INTEGRATION, {testhooks.INTEGRATING: str(integrating)})
    wait_for(integrating.exists, proc)  # the solver has written the clock: inside CyRK's solver (one C call)
    worker = next(c for c in children(proc.pid) if in_cyrk(c))
    assert proc.poll() is None and not list(tmp_path.glob(".*.tmp"))  # still integrating, nothing written yet
    elapsed, err = interrupt(proc, sig)
    assert_clean_end(proc, err, elapsed, code, tmp_path, worker)
    assert f"SIG{'INT' if sig == signal.SIGINT else 'TERM'}" in err


def test_ctrl_c_during_the_netcdf_write_ends_at_once_and_removes_the_temporary(tmp_path):
    # the run holds inside to_netcdf (xarray's file lock taken) once it has signalled the write, whatever the
    # machine's speed; waiting for the temporary to appear instead saw the probe of the output's folder, or a
    # write that had finished by the time a fixed sleep ended (issue 25, item 11)
    started = event(tmp_path, "write-started")
    proc, out = start(tmp_path, [], {testhooks.WRITE_STARTED: str(started)})
    wait_for(started.exists, proc)
    tmp = Path(started.read_text())
    assert proc.poll() is None and tmp.exists() and tmp.parent == tmp_path and tmp.stat().st_size > 0
    elapsed, err = interrupt(proc, signal.SIGINT)
    assert_clean_end(proc, err, elapsed, 130, tmp_path)
    assert not out.exists()


def test_a_worker_killed_from_outside_leaves_no_temporary(tmp_path):
    # the OOM killer's SIGKILL: the worker cannot clean up; sepipe-run does, and says so
    started = event(tmp_path, "write-started")
    proc, out = start(tmp_path, [], {testhooks.WRITE_STARTED: str(started)})
    wait_for(started.exists, proc)
    tmp = Path(started.read_text())  # the worker's, not the supervisor's probe of the folder
    assert int(tmp.name.split(".")[-2]) in children(proc.pid)
    os.kill(int(tmp.name.split(".")[-2]), signal.SIGKILL)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 128 + signal.SIGKILL and "SIGKILL" in err and len(err.strip().splitlines()) == 1
    assert not list(tmp_path.glob(".*.tmp")) and not out.exists()


def dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_the_next_write_removes_temporaries_of_dead_processes_only(tmp_path):
    target = tmp_path / "x.nc"
    stale = files.temporary_path(target, dead_pid())
    live = files.temporary_path(target, os.getppid())  # a running process: maybe writing it right now
    other = tmp_path / f".y.nc.{dead_pid()}.tmp"  # another file's temporary: not ours to judge here
    for p in (stale, live, other):
        p.write_bytes(b"half")
    write_netcdf(xr.Dataset({"x": ("t", [1.0])}), target)
    assert not stale.exists() and live.exists() and other.exists()
    assert xr.load_dataset(target, engine="netcdf4")["x"].values.tolist() == [1.0]
    assert remove_stale_temporaries(tmp_path / "y.nc") == [other]


def test_a_temporary_is_announced_while_it_may_exist(tmp_path):
    seen = []
    files.watch_temporaries(lambda op, tmp: seen.append((op, tmp, set(files.active_temporaries()))))
    try:
        with atomic_output(tmp_path / "a.csv") as tmp:
            tmp.write_text("x")
    finally:
        files.watch_temporaries(None)
    assert [op for op, _, _ in seen] == ["+", "-"] and seen[0][1] == tmp and tmp in seen[0][2]
    assert files.active_temporaries() == [] and (tmp_path / "a.csv").read_text() == "x"


def test_sigint_waits_for_the_block_then_interrupts():
    done = []
    with pytest.raises(KeyboardInterrupt), sigint_deferred():
        signal.raise_signal(signal.SIGINT)  # its Python handler runs before the next line: it only takes note
        done.append(True)
    assert done == [True]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_library_write_interrupted_inside_to_netcdf_raises_after_it_and_leaves_nothing(tmp_path, monkeypatch):
    # in-process use (a notebook, a Snakemake script): the interrupt must not reach xarray mid-write
    real = xr.Dataset.to_netcdf

    def interrupted_write(self, *args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)
        return real(self, *args, **kwargs)

    monkeypatch.setattr(xr.Dataset, "to_netcdf", interrupted_write)
    with pytest.raises(KeyboardInterrupt):
        write_netcdf(xr.Dataset({"x": ("t", np.arange(1000.0))}), tmp_path / "x.nc")
    assert list(tmp_path.iterdir()) == []
