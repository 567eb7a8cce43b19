"""The places ``sepipe-run`` writes: ``output`` and Hydra's run and sweep folders, checked before any run.

Each check raises a ValueError naming the key (``output``, ``hydra.run.dir``, ``hydra.sweep.dir``), so a path
that cannot be written is one line and exit 2 before anything is computed, not an OSError afterwards.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

from . import files


def check_output(value, probe: bool = True) -> None:
    """``output``: null, or a file name ending in .nc in an existing folder this process can write in.

    The folder is not created (a typo must not make folders, at ``/`` when run as root). ``probe``: create and
    remove the temporary once, which also catches what permissions do not show (a read-only file system, root).
    Raises ValueError naming ``output``.
    """
    if value is None:
        return
    text = str(value)
    if not text.strip():
        raise ValueError("output: empty; give a file name ending in .nc, or output=null for the default "
                         "(run.nc in Hydra's run folder)")
    path = Path(text)
    if path.is_dir():
        raise ValueError(f"output: {text!r} is a folder; give a file name ending in .nc, "
                         f"e.g. output={path / 'run.nc'}")
    if path.suffix.lower() != ".nc":
        raise ValueError(f"output: must be a file name ending in .nc (a NetCDF file), got {text!r}")
    folder = path.parent
    if not folder.exists():
        raise ValueError(f"output: the folder {str(folder)!r} does not exist; create it first (got {text!r})")
    if not folder.is_dir():
        raise ValueError(f"output: {str(folder)!r} is not a folder (got {text!r})")
    if path.exists() and not path.is_file():
        raise ValueError(f"output: {text!r} exists and is not a regular file")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ValueError(f"output: cannot write in the folder {str(folder)!r} (permission denied)")
    if probe:
        try:
            files.probe_writable(path)
        except OSError as exc:
            raise ValueError(f"output: cannot write in the folder {str(folder)!r} "
                             f"({exc.strerror or exc})") from None


def _nearest_existing(path: Path) -> Path:
    path = Path(os.path.abspath(path))
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def check_run_dir(key: str, value: str, probe: bool = True) -> None:
    """``hydra.run.dir`` / ``hydra.sweep.dir``: Hydra creates the folder and its parents, so the nearest
    existing one must be a folder this process can create folders in (``probe``: create and remove one,
    which also catches a read-only file system and root's limits). Raises ValueError naming ``key``."""
    if "${" in value:  # an interpolation (Hydra's default ${now:...}): resolved by Hydra, not a user's path
        return
    if not value.strip():
        raise ValueError(f"{key}: empty; give a folder, e.g. {key}=outputs/mine")
    path = Path(value)
    if path.exists() and not path.is_dir():
        raise ValueError(f"{key}: {value!r} exists and is not a folder")
    base = _nearest_existing(path)
    if not base.is_dir():
        raise ValueError(f"{key}: cannot create {value!r}: {str(base)!r} is not a folder")
    if not os.access(base, os.W_OK | os.X_OK):
        raise ValueError(f"{key}: cannot create {value!r}: no permission to write in {str(base)!r}")
    if probe:
        try:
            os.rmdir(tempfile.mkdtemp(prefix=".sepipe-probe-", dir=base))
        except OSError as exc:
            raise ValueError(f"{key}: cannot create {value!r} in {str(base)!r} ({exc.strerror or exc})") from None


def check_run_dirs(overrides, multirun: bool, probe: bool = True) -> None:
    """:func:`check_run_dir` of the ``hydra.run.dir`` (a single run) or ``hydra.sweep.dir`` (``-m``) given
    among ``overrides``; the other one is not used by the run and not checked."""
    wanted = "hydra.sweep.dir" if multirun else "hydra.run.dir"
    for o in overrides:
        key, sep, value = o.lstrip("+").partition("=")
        if sep and key.strip() == wanted:
            check_run_dir(wanted, value.strip().strip("'\""), probe=probe)
