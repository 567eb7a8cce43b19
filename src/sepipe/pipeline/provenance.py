"""Provenance of every output: CF global attributes, software versions and the git commit of the code."""
from __future__ import annotations

import datetime as _dt
import subprocess
from pathlib import Path

import numpy as np
import scipy
import xarray as xr
from omegaconf import DictConfig

from .._version import __version__

REFERENCES = ("Longitudinal Oscillations of the Space Elevator Ribbon (master's thesis), chapters 2-4; "
              "Cohen & Misra (2007); Pearson (1975)")



def git_commit() -> str:
    """HEAD of the repository holding this package (``-dirty`` if its code or configs have uncommitted
    changes), or "unknown"."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5)
        if out.returncode != 0:
            return "unknown"
        # only the code and configs count: the pipeline's own tracked outputs (report, figures) change by design
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "src", "conf",
                                "Snakefile", "rules", "workflow"], cwd=here.parents[2],
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return out.stdout.strip() + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance(cfg: DictConfig | None = None) -> dict:
    """Global attributes: CF basics and software versions."""
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    title = (cfg.title or cfg.name) if cfg is not None else "sepipe"
    return {
        "Conventions": "CF-1.8",
        "title": f"sepipe: {title}",
        "source": f"sepipe {__version__} (assumed modes / linear FEM; scipy solve_ivp or CyRK DOP853)",
        "history": f"{now}: created by sepipe {__version__}",
        "references": REFERENCES,
        "sepipe_version": __version__,
        "git_commit": git_commit(),
        "numpy_version": np.__version__,
        "scipy_version": scipy.__version__,
        "xarray_version": xr.__version__,
    }
