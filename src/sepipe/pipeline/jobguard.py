"""A DAG job ends when the Snakemake that started it is gone (issue 25, item 9).

Killed with SIGKILL, Snakemake cannot stop its jobs: a job script (``python .snakemake/scripts/tmp....py``,
started through a shell) ran on for its whole length, writing files of a run nobody waits for, and
``make reproduce``'s unlock saw it as a Snakemake still running. ``rules/common.smk`` puts its own process in
``SEPIPE_SNAKEMAKE`` (``host:pid:start``, the start time from /proc telling a reused pid apart); every job
imports ``sepipe``, which calls :func:`start_from_environment`: a daemon thread checks every
:data:`POLL_S` seconds that this process still exists and, when it is gone, removes this job's temporaries,
says so in one line on stderr (the job's log) and exits with status 1. On another host (a cluster job) or
without /proc it does nothing.
"""
from __future__ import annotations

import os
import socket
import sys
import threading
from pathlib import Path

ENV = "SEPIPE_SNAKEMAKE"
POLL_S = 0.5
_started = False


def start_time(pid: int) -> str | None:
    """The start time of process ``pid`` (clock ticks since boot, /proc/<pid>/stat field 22); None if gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return None


def stamp(pid: int | None = None) -> str:
    """The value of :data:`ENV` for process ``pid`` (default: this one)."""
    pid = os.getpid() if pid is None else pid
    return f"{socket.gethostname()}:{pid}:{start_time(pid) or ''}"


def _parse(value: str) -> tuple[int, str] | None:
    parts = value.rsplit(":", 2)
    if len(parts) != 3 or not parts[1].isdigit() or not parts[2]:
        return None
    host, pid, start = parts
    if host != socket.gethostname():
        return None
    return int(pid), start


def _watch(pid: int, start: str, stop: threading.Event) -> None:
    while not stop.wait(POLL_S):
        if start_time(pid) != start:
            from . import files

            for tmp in files.active_temporaries():
                try:
                    os.unlink(tmp)
                except OSError:
                    pass
            try:
                os.write(2, f"sepipe: the Snakemake that started this job (pid {pid}) is gone; "
                            "the job stops\n".encode())
            except OSError:
                pass
            os._exit(1)


def start_from_environment(environ=None) -> threading.Event | None:
    """Start the watch of :data:`ENV`'s Snakemake (once per process); returns the event that stops it, or None
    when there is nothing to watch (no variable, another host, this process is that Snakemake, no /proc)."""
    global _started
    value = (os.environ if environ is None else environ).get(ENV)
    if not value or _started or not Path("/proc").is_dir():
        return None
    parsed = _parse(value)
    if parsed is None or parsed[0] == os.getpid():
        return None
    pid, start = parsed
    if start_time(pid) != start:  # already gone when this job started (or a reused pid): nothing to follow
        return None
    _started = True
    stop = threading.Event()
    threading.Thread(target=_watch, args=(pid, start, stop), name="sepipe-jobguard", daemon=True).start()
    return stop


if __name__ == "__main__":  # pragma: no cover - used by tests/test_jobguard.py as a stand-in job
    start_from_environment()
    print("watching", flush=True)
    sys.stdin.read()
