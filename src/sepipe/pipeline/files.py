"""Atomic file output: a result file is either complete or absent.

A result is written to a hidden temporary ``.<name>.<pid>.tmp`` beside it and renamed when complete. What
removes a temporary:

- a failure or ``KeyboardInterrupt`` inside :func:`atomic_output` (its ``finally``);
- ``sepipe-run``'s interrupt handling (:mod:`sepipe.pipeline.cli`), which learns the names from
  :func:`watch_temporaries` / :func:`active_temporaries`, also when the writer is stuck in compiled code;
- the next write of the same file, for a temporary left by a process that no longer runs (SIGKILL, a power
  cut): :func:`remove_stale_temporaries`.

:func:`write_netcdf` also defers SIGINT during the NetCDF write (only when the default SIGINT handler is
installed, in the main thread): interrupted inside ``to_netcdf``, xarray can wait forever on a lock of its file
manager. The interrupt is raised as soon as the write returns, and the temporary is removed.
"""
from __future__ import annotations

import glob
import os
import signal
import threading
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

from . import testhooks

if TYPE_CHECKING:
    import xarray as xr

_ACTIVE: set[Path] = set()  # temporaries of this process that may exist on disk
_LISTENER: Callable[[str, Path], None] | None = None  # told "+" before a temporary is created, "-" when gone


def temporary_path(path, pid: int | None = None) -> Path:
    """The temporary of ``path`` written by process ``pid`` (default: this one): ``.<name>.<pid>.tmp`` beside it."""
    path = Path(path)
    return path.with_name(f".{path.name}.{os.getpid() if pid is None else pid}.tmp")


def active_temporaries() -> list[Path]:
    """Temporaries this process has announced and not yet renamed or removed."""
    return sorted(_ACTIVE)


def watch_temporaries(listener: Callable[[str, Path], None] | None) -> None:
    """Call ``listener("+", tmp)`` before each temporary is created and ``listener("-", tmp)`` once it is renamed
    or removed (None: stop). ``sepipe-run`` forwards these to its supervising process."""
    global _LISTENER
    _LISTENER = listener


def _announce(op: str, tmp: Path) -> None:
    (_ACTIVE.add if op == "+" else _ACTIVE.discard)(tmp)
    if _LISTENER is not None:
        _LISTENER(op, tmp)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def remove_stale_temporaries(path) -> list[Path]:
    """Remove the temporaries of ``path`` (``.<name>.<pid>.tmp``) whose process no longer runs on this machine.

    A temporary of a running process (another writer of the same file) is left alone. Returns what was removed.
    """
    path = Path(path)
    prefix = f".{path.name}."
    removed = []
    for tmp in path.parent.glob(glob.escape(prefix) + "*.tmp"):
        pid = tmp.name[len(prefix):-len(".tmp")]
        if not pid.isdigit() or int(pid) == os.getpid() or _pid_alive(int(pid)):
            continue
        try:
            tmp.unlink()
        except FileNotFoundError:
            continue
        removed.append(tmp)
    return removed


@contextmanager
def atomic_output(path):
    """Yield a temporary path beside ``path``; on success give it the usual permissions and rename it.

    A failure or an interrupt removes the temporary; a kill leaves at most a hidden ``.<name>.<pid>.tmp``, which
    the next write of ``path`` removes (:func:`remove_stale_temporaries`). Never a file that looks complete.
    Nest two of these to replace two files only when both were written. The parent folder is created if missing
    (``sepipe-run`` refuses a missing folder before it gets here).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path)
    tmp = temporary_path(path)
    _announce("+", tmp)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
        _announce("-", tmp)


def probe_writable(path) -> None:
    """Create and remove the temporary of ``path`` once: raises OSError if it cannot be written there (also what
    permission bits do not show: a read-only file system, a folder root may not write in)."""
    tmp = temporary_path(path)
    _announce("+", tmp)
    try:
        os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
    finally:
        tmp.unlink(missing_ok=True)
        _announce("-", tmp)


@contextmanager
def sigint_deferred():
    """Hold back SIGINT inside the block and raise ``KeyboardInterrupt`` right after it.

    Only when the default handler is installed and in the main thread (elsewhere, or under another handler, it
    does nothing): code that cannot be interrupted safely, such as xarray's ``to_netcdf``, finishes first.
    """
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGINT) is not signal.default_int_handler):
        yield
        return
    received = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: received.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if received:
            raise KeyboardInterrupt


def write_netcdf(ds: xr.Dataset, path) -> Path:
    """Write ``ds`` atomically (:func:`atomic_output`) with the netCDF4 engine; SIGINT waits for the write
    (:func:`sigint_deferred`), then removes the temporary."""
    with atomic_output(path) as tmp, sigint_deferred(), testhooks.write_events(tmp):
        ds.to_netcdf(tmp, engine="netcdf4")
    return Path(path)


def outdated_run_lists(folder) -> list[Path]:
    """The ``runs.csv`` under ``folder`` (``data/runs/<preset>/<case>/``) whose run files are missing or no longer
    have the size recorded when they were written (truncated, replaced), each set to the epoch's mtime, so that
    Snakemake, which sees only ``runs.csv``, reruns the case (rules/common.smk calls this at every start).
    A list without the ``bytes`` column (written before it existed) is checked for missing files only."""
    import csv

    marked = []
    for runs in sorted(Path(folder).glob("*/*/runs.csv")):
        try:
            with runs.open(newline="") as fh:
                rows = list(csv.DictReader(fh))
        except OSError:
            continue
        for row in rows:
            path = Path(row.get("path", ""))
            size = row.get("bytes")
            if not path.is_file() or (size not in (None, "") and path.stat().st_size != int(size)):
                os.utime(runs, (0, 0))
                marked.append(runs)
                break
    return marked
