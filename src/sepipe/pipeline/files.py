"""Atomic file output: a result file is either complete or absent."""
from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path

import xarray as xr


@contextmanager
def atomic_output(path):
    """Yield a temporary path beside ``path``; on success give it the usual permissions and rename it.

    A failure (or a kill) leaves at most a hidden ``.<name>.<pid>.tmp``, never a file that looks complete.
    Nest two of these to replace two files only when both were written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_netcdf(ds: xr.Dataset, path) -> Path:
    """Write ``ds`` atomically (:func:`atomic_output`) with the netCDF4 engine."""
    with atomic_output(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4")
    return Path(path)
