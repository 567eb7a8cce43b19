"""Run a case (and its sweep) in-process: one NetCDF per run, written atomically, and their list runs.csv."""
from __future__ import annotations

from pathlib import Path
from typing import TextIO

import pandas as pd
from omegaconf import DictConfig

from . import progress
from .api import simulate
from .compose import compose
from .files import atomic_output, write_netcdf


def member_label(key: str, value) -> str:
    """File-name label of one sweep member, e.g. ``station.mass_t=50`` -> ``mass_t-50``."""
    v = f"{float(value):.6g}" if isinstance(value, float) else str(value)
    return f"{key.split('.')[-1]}-{v}"


def sweep_members(cfg: DictConfig) -> list[tuple[str, list[str]]]:
    """(label, overrides) for every member of the case's sweep (``sweep.members`` if given, else one per value of
    ``sweep.key``); a case without a sweep has one, ``run``."""
    members = dict(cfg.sweep.get("members") or {})
    if members:
        return [(str(label), [str(o) for o in overrides]) for label, overrides in members.items()]
    key, values = cfg.sweep["key"], list(cfg.sweep["values"])
    if not key or not values:
        return [("run", [])]
    return [(member_label(key, v), [f"{key}={v}"]) for v in values]


def run_one(cfg: DictConfig, output) -> Path:
    """Simulate one composed config and write its NetCDF atomically."""
    return write_netcdf(simulate(cfg), output)


def run_case(overrides: list[str], outdir, only: list[str] | None = None, on_run=None,
             report_to: TextIO | None = None) -> list[Path]:
    """Run every sweep member of the case chosen by ``overrides`` into ``outdir/<label>.nc``.

    All members are composed and validated before the first simulation, so a bad value fails before any
    file is written. Then ``outdir/runs.csv`` (label, path, bytes: the file's size, which
    :func:`sepipe.pipeline.files.outdated_run_lists` checks) lists exactly these runs; a file left over from
    an older sweep in the same folder is not in it. ``on_run(path, dataset)`` is called after each write
    (:func:`sepipe.analysis.catalog.catalog_case` uses it to extract metrics without re-reading the file).
    Each run reports its progress on ``report_to`` (default stderr) as :mod:`sepipe.pipeline.progress` says.
    """
    outdir = Path(outdir)
    base = compose(overrides)
    all_members = sweep_members(base)
    if only is not None:
        unknown = sorted(set(only) - {label for label, _ in all_members})
        if unknown or not only:
            raise ValueError(f"sweep.values: no member labelled {', '.join(unknown) or '(none requested)'}; "
                             f"the case has {', '.join(label for label, _ in all_members)}")
    members = [(label, compose(overrides + extra)) for label, extra in all_members
               if only is None or label in only]
    progress.from_environment("", 1.0)  # a bad SEPIPE_PROGRESS fails before the first run
    paths = []
    for label, cfg in members:
        with progress.from_environment(label, cfg.sim.duration_h, stream=report_to) as rep:
            ds = simulate(cfg)
            rep.stage("writing the NetCDF")
            paths.append(write_netcdf(ds, outdir / f"{label}.nc"))
        if on_run is not None:
            on_run(paths[-1], ds)
    with atomic_output(outdir / "runs.csv") as tmp:
        pd.DataFrame({"label": [m[0] for m in members], "path": [str(p) for p in paths],
                      "bytes": [p.stat().st_size for p in paths]}).to_csv(tmp, index=False)
    return paths
