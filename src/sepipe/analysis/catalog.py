"""Run catalog: one row per NetCDF run (parameters and metrics), and the ``sepipe-collect`` command.

A catalog is made of a folder of runs (pipeline output or a Hydra multirun, :func:`collect`) or while a case
runs (:func:`catalog_case`).
"""
from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
import yaml

from ..pipeline.files import atomic_output
from ..pipeline.provenance import provenance
from .control_metrics import COLUMNS as CONTROL_COLUMNS
from .control_metrics import SETTINGS as CONTROL_SETTINGS
from .control_metrics import control_metrics
from .metrics import run_metrics
from .planar_metrics import COLUMNS as PLANAR_COLUMNS
from .planar_metrics import planar_metrics
from .transit_metrics import COLUMNS as TRANSIT_COLUMNS
from .transit_metrics import transit_metrics

PARAMETERS = {  # column -> dotted config key
    "preset": "constants.name",
    "method": "model.method",
    "n_modes": "model.n_modes",
    "n_elements": "model.n_elements",
    "n_quad": "model.n_quad",
    "station_mass_t": "station.mass_t",
    "counterweight_scale": "counterweight.scale",
    "climber_mass_kg": "climber.mass_kg",
    "climber_position_km": "climber.position_km",
    "climber_radial_inertia": "climber.radial_inertia",
    "climber_motion": "climber.motion",
    "climber_start_km": "climber.start_km",
    "climber_end_km": "climber.end_km",
    "climber_speed_km_h": "climber.speed_km_h",
    "climber_depart_h": "climber.depart_h",
    "climber_count": "climber.count",
    "climber_spacing_h": "climber.spacing_h",
    "dynamics": "model.dynamics",
    "initial": "sim.initial",
    "initial_station_offset_km": "sim.initial_station_offset_km",
    "initial_shape": "sim.initial_shape",
    "duration_h": "sim.duration_h",
    "solver": "sim.solver",
    "backend": "sim.backend",
    "rtol": "sim.rtol",
    "atol_m": "sim.atol_m",
}


# Columns by the kind of run they describe (issue 25, item 9): a catalog is ordered identity, every run's
# columns, then the transit, control and planar ones, then provenance; each variable of catalog.nc carries its
# `kind`. A column of another kind is empty (NaN) for a run.
IDENTITY = ("case", "kind", "preset")
PROVENANCE = ("n_coordinates", "energy_drift_relative", "rhs_evaluations", "integrator", "config_hash", "path")
TRANSIT_PARAMETERS = ("climber_motion", "climber_start_km", "climber_end_km", "climber_speed_km_h",
                      "climber_depart_h", "climber_count", "climber_spacing_h")
KIND_COLUMNS = {
    "transit": (*TRANSIT_PARAMETERS, *TRANSIT_COLUMNS, "stress_exceeded", "ribbon_slack"),
    "control": (*CONTROL_COLUMNS, *CONTROL_SETTINGS),
    "planar": PLANAR_COLUMNS,
}
# yes/no columns, written to catalog.nc as CF flags (byte 0 / 1, flag_values, flag_meanings; _FillValue -1 where
# the run is of a kind that does not check it)
FLAGS = ("climber_radial_inertia", "stress_exceeded", "ribbon_slack", "stroke_exceeded", "rate_exceeded",
         "control_gain_optimal")


def column_kind(name: str) -> str:
    """``all``, ``transit``, ``control``, ``planar`` or ``provenance``: which runs the column describes."""
    if name in PROVENANCE:
        return "provenance"
    return next((kind for kind, cols in KIND_COLUMNS.items() if name in cols), "all")


def run_kind(cfg: dict) -> str:
    """The kind of a run from its config: planar, control, transit or longitudinal (the thesis' model)."""
    if str(_get(cfg, "model.dynamics")) == "planar":
        return "planar"
    if str(_get(cfg, "control.actuator") or "none") != "none":
        return "control"
    return "transit" if str(_get(cfg, "climber.motion")) == "transit" else "longitudinal"


def ordered(df: pd.DataFrame) -> pd.DataFrame:
    """The columns of ``df`` grouped: identity, every run's, transit, control, planar, provenance (each group in
    its present order)."""
    order = ["identity", "all", "transit", "control", "planar", "provenance"]
    rank = {c: order.index("identity" if c in IDENTITY else column_kind(c)) for c in df.columns}
    cols = sorted(df.columns, key=lambda c: (rank[c], IDENTITY.index(c) if c in IDENTITY else 0))
    return df[cols]


UNITS = {"_km_h": "km/h", "_m_s": "m/s", "_per_h": "1/h", "_km": "km", "_h": "h", "_t": "t", "_kg": "kg",
         "_m": "m", "_pct": "%", "_kN": "kN", "_kW": "kW", "_GJ": "GJ"}  # first matching suffix wins


# libyaml's parser where PyYAML has it (the same safe constructor and resolver, so the same objects; 9 ms -> 1 ms
# for a run's config)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _get(cfg: dict, dotted: str):
    for part in dotted.split("."):
        cfg = cfg.get(part) if isinstance(cfg, dict) else None
    return cfg


def row(path: Path, ds: xr.Dataset | None = None) -> dict:
    """Case, key parameters and extracted metrics of one run file (``ds``: its dataset, if already loaded)."""
    ds = xr.load_dataset(path, engine="netcdf4") if ds is None else ds
    cfg = yaml.load(ds.attrs["config_yaml"], Loader=_YAML_LOADER)
    out = {"case": ds.attrs["case"], "kind": run_kind(cfg)}
    out.update({col: _get(cfg, key) for col, key in PARAMETERS.items()})
    out["counterweight_mass_t"] = ds.attrs["counterweight_mass_t"]
    out.update(run_metrics(ds))
    out.update(transit_metrics(ds))
    out.update(control_metrics(ds))
    out.update(planar_metrics(ds))
    out["n_coordinates"] = ds.attrs["n_coordinates"]
    out["energy_drift_relative"] = ds.attrs["energy_drift_relative"]
    out["rhs_evaluations"] = ds.attrs["rhs_evaluations"]
    out["integrator"] = ds.attrs.get("integrator", "")
    # transits only (sepipe.pipeline.transit_run): the stress flags; NaN where the run did not check them
    for flag in ("stress_exceeded", "ribbon_slack"):
        out[flag] = float(ds.attrs.get(flag, float("nan")))
    out["config_hash"] = ds.attrs["config_hash"]
    out["path"] = str(path)
    return out


def read_table(path, what: str = "table") -> pd.DataFrame:
    """The CSV at ``path``; an empty frame (with a logged warning) if it is missing or empty."""
    try:
        return pd.read_csv(path)
    except (FileNotFoundError, pd.errors.EmptyDataError):
        logging.getLogger(__name__).warning("no %s in %s", what, path)
        return pd.DataFrame()


def read_tables(paths, columns=("case", "path")) -> pd.DataFrame:
    """Per-case tables (e.g. rule extract_metrics') concatenated; missing or empty files are skipped, and with
    none left the frame is empty with ``columns``."""
    frames = [f for f in (read_table(p, "metrics") for p in paths) if not f.empty]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=list(columns))


def is_run(path: Path) -> bool:
    """True for a sepipe run file (it carries its config); False for catalogs and other NetCDF files."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return "config_yaml" in ds.attrs and "time" in ds.dims


def find_runs(folder, exclude=()) -> list[Path]:
    """Every sepipe run NetCDF below ``folder``, sorted; hidden temporaries, ``exclude`` and non-runs skipped.

    Raises ValueError naming a file that netCDF4 cannot open.
    """
    skip = {Path(p).resolve() for p in exclude}
    runs = []
    for p in sorted(Path(folder).rglob("*.nc")):
        if p.name.startswith(".") or p.resolve() in skip:
            continue
        try:
            if is_run(p):
                runs.append(p)
        except OSError as exc:
            raise ValueError(f"{p}: not a readable NetCDF file ({exc})") from exc
    return runs


def write(df: pd.DataFrame, output, title: str) -> None:
    """Write a catalog as ``output`` (CSV) and the same name with ``.nc``; both replaced only if both wrote."""
    output = Path(output)
    df = ordered(df)
    ds = xr.Dataset.from_dataframe(df.rename_axis("run"))
    # CF-1.8 (tests/test_cf_compliance.py): units and long_name on every variable, no standard_name (no CF name
    # fits these parameters and metrics), integers written as 32-bit int (CF-1.8 has no int64), the run index a
    # coordinate without _FillValue
    ds["run"].attrs.update({"units": "1", "long_name": "run number in the catalog"})
    ds["run"].encoding.update({"dtype": "int32", "_FillValue": None})
    for name in ds.data_vars:  # units from the column names' suffixes (thesis units)
        unit = next((u for suffix, u in UNITS.items() if name.endswith(suffix)), None)
        if unit:
            ds[name].attrs["units"] = unit
        ds[name].attrs["long_name"] = name.replace("_", " ")
        ds[name].attrs["kind"] = "all" if name in IDENTITY else column_kind(name)
        if name in FLAGS:
            yes_no = {True: 1.0, False: 0.0, "True": 1.0, "False": 0.0, "true": 1.0, "false": 0.0}
            values = pd.to_numeric(df[name].map(lambda v: yes_no.get(v, v) if isinstance(v, (bool, str)) else v),
                                   errors="coerce")
            ds[name] = ("run", values.to_numpy(float), ds[name].attrs)
            ds[name].attrs.update({"flag_values": np.array([0, 1], np.int8), "flag_meanings": "false true"})
            ds[name].attrs.pop("units", None)
            ds[name].encoding.update({"dtype": "int8", "_FillValue": np.int8(-1)})
            continue
        if ds[name].dtype.kind in "iu":  # a count beyond int32 is written as double (exact to 2**53)
            fits = ds[name].size == 0 or abs(ds[name]).max() < 2**31
            ds[name].encoding["dtype"] = "int32" if fits else "float64"
    ds.attrs.update(provenance())
    ds.attrs["title"] = title
    with atomic_output(output) as tmp_csv, atomic_output(output.with_suffix(".nc")) as tmp_nc:
        df.to_csv(tmp_csv, index=False)
        ds.to_netcdf(tmp_nc, engine="netcdf4")


def collect(folder, output=None) -> pd.DataFrame:
    """Catalog of ``folder`` as a DataFrame; with ``output`` (``.csv``) also writes CSV and NetCDF beside it."""
    exclude = [] if output is None else [Path(output).with_suffix(".nc")]
    runs = find_runs(folder, exclude)
    if not runs:
        raise FileNotFoundError(f"no run NetCDF files under {folder}")
    df = pd.DataFrame([row(p) for p in runs])
    if output is not None:
        write(df, output, f"sepipe run catalog of {folder}")
    return df


def catalog_case(overrides: list[str], outdir, only: list[str] | None = None) -> list[Path]:
    """:func:`~sepipe.pipeline.runner.run_case`, then ``outdir/catalog.csv`` and ``catalog.nc`` of its runs."""
    from ..pipeline.runner import run_case  # here, not at the top: the metric and catalog jobs never simulate

    rows = []
    paths = run_case(overrides, outdir, only=only, on_run=lambda path, ds: rows.append(row(path, ds)))
    write(pd.DataFrame(rows), Path(outdir) / "catalog.csv", f"sepipe run catalog of {outdir}")
    return paths


def main(argv: list[str] | None = None) -> None:
    """``sepipe-collect DIR [-o catalog.csv]``: one row per run found under DIR, CSV and NetCDF."""
    ap = argparse.ArgumentParser(prog="sepipe-collect", description=main.__doc__)
    ap.add_argument("folder", type=Path)
    ap.add_argument("-o", "--output", type=Path, default=None, help="CSV path (default DIR/catalog.csv)")
    args = ap.parse_args(argv)
    try:
        df = collect(args.folder, args.output or args.folder / "catalog.csv")
    except (FileNotFoundError, ValueError, KeyError) as exc:
        print(f"sepipe-collect: error: {exc}", file=sys.stderr)
        sys.exit(2)
    print(f"{len(df)} runs -> {args.output or args.folder / 'catalog.csv'}")
