"""Progress of long runs on stderr: simulated hours, rate and the time left.

Every integrator writes the time it evaluates into :data:`sepipe.physics.runtime.clock.CLOCK` (no arithmetic changes,
so a run's numbers are the same with or without a report). :class:`Report` is a daemon thread that reads the
clock every few seconds and prints one line, from the first :data:`FIRST_S` seconds of wall time on (a short
run prints nothing). The compiled solver
runs without the GIL (CyRK's C entry point through ctypes) and the Python ones release it between calls, so
the thread is served while the solver works.

Whether a run reports is :func:`wanted`: the environment variable ``SEPIPE_PROGRESS`` (``on``/``1``/``true``,
``off``/``0``/``false``, or ``auto``, the default: on when stderr is a terminal). The DAG's jobs write stderr to
their log files (``workflow/scripts/simulate_case.py`` passes its log as the stream), so they write every line
only with ``SEPIPE_PROGRESS=on`` set for the ``snakemake`` command. In ``auto`` on a stream that is not a
terminal a run is quiet, not silent: one line after :data:`QUIET_FIRST_S` seconds and one at the end.
``SEPIPE_PROGRESS_EVERY_S`` sets the seconds between lines (:func:`every`; default :data:`EVERY_S`).
"""
from __future__ import annotations

import os
import sys
import threading
import time
from typing import TextIO

from ..physics.runtime.clock import CLOCK

FIRST_S = 3.0  # no line before this many seconds of wall time
EVERY_S = 10.0  # then one line this often
QUIET_FIRST_S = 30.0  # stderr not a terminal (auto): one line after this long, and one at the end
RECENT_S = 30.0  # the rate behind "about ... left": over about this much recent wall time
ENV, ENV_EVERY = "SEPIPE_PROGRESS", "SEPIPE_PROGRESS_EVERY_S"
_ON, _OFF = ("on", "1", "true", "yes"), ("off", "0", "false", "no")


def from_environment(label: str, duration_h: float, environ=None, stream: TextIO | None = None) -> "Report":
    """The :class:`Report` of one run on ``stream`` (default stderr) as the environment asks (:func:`wanted`
    of that stream, :func:`every`). ``auto`` on a stream that is not a terminal (a log, a pipe) is quiet rather
    than silent: a run that lasts :data:`QUIET_FIRST_S` seconds prints one line then and one at its end."""
    every_s = every(environ)  # a bad value is an error even when nothing is printed
    if wanted(environ, stream):
        return Report(label, duration_h, stream=stream, every_s=every_s)
    value = (os.environ if environ is None else environ).get(ENV, "auto").strip().lower()
    if value in ("auto", ""):
        return Report(label, duration_h, stream=stream, first_s=QUIET_FIRST_S, once=True)
    return Report(label, duration_h, enabled=False, stream=stream)


def wanted(environ=None, stream: TextIO | None = None) -> bool:
    """``SEPIPE_PROGRESS`` read as on / off / auto (stderr a terminal). Raises ValueError on another value."""
    value = (os.environ if environ is None else environ).get(ENV, "auto").strip().lower()
    if value in _ON:
        return True
    if value in _OFF:
        return False
    if value in ("auto", ""):
        stream = sys.stderr if stream is None else stream
        try:
            return bool(stream.isatty())
        except (AttributeError, ValueError):
            return False
    raise ValueError(f"{ENV}: must be on, off or auto (or 1, 0, true, false); got {value!r}")


def every(environ=None) -> float:
    """Seconds between two lines: ``SEPIPE_PROGRESS_EVERY_S`` (a number in [0.1, 86400]; default
    :data:`EVERY_S`). Raises ValueError otherwise."""
    value = (os.environ if environ is None else environ).get(ENV_EVERY, "").strip()
    if not value:
        return EVERY_S
    try:
        seconds = float(value)
    except ValueError:
        seconds = float("nan")
    if not 0.1 <= seconds <= 86400:
        raise ValueError(f"{ENV_EVERY}: must be a number of seconds in [0.1, 86400]; got {value!r}")
    return seconds


def _duration(seconds: float) -> str:
    seconds = max(0.0, seconds)
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


class Report:
    """Context manager: while it is open, one line on ``stream`` (stderr) every ``every_s`` seconds from
    ``first_s`` on (default: :data:`FIRST_S`, or ``every_s`` if shorter), e.g. ``sepipe-run [mass_t-50]: 120.0 of 240 h simulated (50 %), 1.9 h per s, about 1 min left``, and one
    line with the wall time at the end if anything was printed. The rate is measured from the first moment the
    clock moved (the set-up before the integration is not in it). ``stage(text)`` names what follows the
    integration (the write), shown once the clock has reached the end."""

    def __init__(self, label: str, duration_h: float, enabled: bool = True, stream: TextIO | None = None,
                 first_s: float | None = None, every_s: float = EVERY_S, once: bool = False):
        self.label, self.duration_s = label, float(duration_h) * 3600.0
        self.enabled, self.stream = enabled, stream
        self.first_s = min(FIRST_S, every_s) if first_s is None else first_s
        self.every_s = every_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._stage = "computing the diagnostics"
        self._moved: tuple[float, float] | None = None  # (wall time, clock) when the clock first moved
        self._seen: list[tuple[float, float]] = []  # (wall time, clock) of the recent lines, for the rate
        self.once = once  # one line at first_s, then only the closing one
        self.lines = 0

    def __enter__(self) -> "Report":
        CLOCK[0] = 0.0
        self._start = time.monotonic()
        if self.enabled and self.duration_s > 0:
            self._thread = threading.Thread(target=self._loop, name="sepipe-progress", daemon=True)
            self._thread.start()
        return self

    def stage(self, text: str) -> None:
        self._stage = text

    def __exit__(self, exc_type, exc, tb) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
            if self.lines and exc_type is None:
                self._say(f"done in {_duration(time.monotonic() - self._start)}")

    def line(self, now: float | None = None) -> str:
        """The report for the clock's current value at wall time ``now`` (``time.monotonic()``)."""
        now = time.monotonic() if now is None else now
        t = min(max(float(CLOCK[0]), 0.0), self.duration_s)
        head = f"{t / 3600:.1f} of {self.duration_s / 3600:.4g} h simulated ({100 * t / self.duration_s:.0f} %)"
        if t >= self.duration_s:
            return f"{head}, {self._stage}"
        if self._moved is None:
            if t <= 0:
                return f"{head}, setting up"
            self._moved = (now, t)
        # the rate over the recent lines (RECENT_S), not since the start: a run that slows down (a stiffer
        # stretch, a machine that got busy) must not repeat the same "about ... left" line after line
        self._seen = [(w, c) for w, c in self._seen if now - w <= RECENT_S] or self._seen[-1:]
        w0, c0 = self._seen[0] if self._seen and self._seen[0][1] < t else self._moved
        self._seen.append((now, t))
        wall, t0 = now - w0, t - c0
        if wall <= 0 or t0 <= 0:
            return f"{head}, integrating"
        rate = t0 / wall  # simulated s per wall s
        return f"{head}, {rate / 3600:.3g} h per s, about {_duration((self.duration_s - t) / rate)} left"

    def _say(self, text: str) -> None:
        stream = sys.stderr if self.stream is None else self.stream
        try:
            stream.write(f"sepipe-run [{self.label}]: {text}\n")
            stream.flush()
            self.lines += 1
        except (OSError, ValueError):  # a closed log: the run goes on without reports
            self._stop.set()

    def _loop(self) -> None:
        if self._stop.wait(self.first_s):
            return
        while True:
            self._say(self.line())
            if self.once:
                self._stop.wait()
                return
            if self._stop.wait(self.every_s):
                return
