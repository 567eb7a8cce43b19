"""Events a run signals to a test that interrupts it, so the test waits for the event, not for a guessed time.

Off unless the environment asks (nothing is imported or started otherwise). Each variable names a marker file
that ``sepipe-run`` creates when the event happens:

- ``SEPIPE_TEST_INTEGRATING``: the integrator has written the progress clock
  (:data:`sepipe.physics.runtime.clock.CLOCK`), i.e. the solver is running (for the compiled path: inside CyRK's
  C call). Polled by a daemon thread every :data:`POLL_S` seconds.
- ``SEPIPE_TEST_WRITE_STARTED``: xarray's NetCDF write has begun, inside ``to_netcdf`` with the temporary on
  disk and xarray's file lock held (where an interrupt once hung); the marker holds the temporary's path. The
  write then *holds* until the marker is removed or :data:`HOLD_S` seconds pass, so a test's signal lands in the
  write however fast the machine writes (tests/test_cli_interrupts.py).
"""
from __future__ import annotations

import os
import threading
import time
from contextlib import contextmanager
from pathlib import Path

INTEGRATING, WRITE_STARTED = "SEPIPE_TEST_INTEGRATING", "SEPIPE_TEST_WRITE_STARTED"
POLL_S = 0.005
HOLD_S = 60.0


def _mark(marker: str, text: str = "") -> None:
    tmp = f"{marker}.{os.getpid()}.part"
    Path(tmp).write_text(text)
    os.replace(tmp, marker)  # the test never sees a half-written marker


def _watch_clock(marker: str, stop: threading.Event) -> None:
    from ..physics.runtime.clock import CLOCK

    while not stop.is_set():
        if float(CLOCK[0]) > 0.0:
            _mark(marker)
            return
        stop.wait(POLL_S)


@contextmanager
def run_events(environ=None):
    """While open: signal ``SEPIPE_TEST_INTEGRATING`` once the clock moves (the clock must have been reset
    to 0 before, as :class:`sepipe.pipeline.progress.Report` does)."""
    marker = (os.environ if environ is None else environ).get(INTEGRATING)
    if not marker:
        yield
        return
    stop = threading.Event()
    thread = threading.Thread(target=_watch_clock, args=(marker, stop), name="sepipe-test-clock", daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join()


@contextmanager
def write_events(tmp: Path, environ=None):
    """While open (around ``to_netcdf``): signal ``SEPIPE_TEST_WRITE_STARTED`` at the first array written into
    the file, then hold the write (see the module's docstring)."""
    marker = (os.environ if environ is None else environ).get(WRITE_STARTED)
    if not marker:
        yield
        return
    from xarray.backends import netCDF4_

    cls = netCDF4_.BaseNetCDF4Array
    real = cls.__setitem__
    fired = []

    def setitem(self, key, value):
        if not fired:
            fired.append(True)
            with self.datastore.lock:  # held by the writer, as inside a real write's critical section
                _mark(marker, str(Path(tmp).resolve()))
                end = time.monotonic() + HOLD_S
                while os.path.exists(marker) and time.monotonic() < end:
                    time.sleep(POLL_S)
        return real(self, key, value)

    cls.__setitem__ = setitem
    try:
        yield
    finally:
        cls.__setitem__ = real
