"""Run catalog: one row per NetCDF run found under a folder (pipeline output or a Hydra multirun)."""
from __future__ import annotations

from pathlib import Path

import pandas as pd
import xarray as xr
import yaml

from .dataset import provenance, write_netcdf
from .metrics import run_metrics

PARAMETERS = {  # column -> dotted config key
    "preset": "constants.name",
    "method": "model.method",
    "n_modes": "model.n_modes",
    "n_elements": "model.n_elements",
    "station_mass_t": "station.mass_t",
    "counterweight_scale": "counterweight.scale",
    "climber_mass_kg": "climber.mass_kg",
    "climber_position_km": "climber.position_km",
    "initial_station_offset_km": "sim.initial_station_offset_km",
    "duration_h": "sim.duration_h",
}


def _get(cfg: dict, dotted: str):
    for part in dotted.split("."):
        cfg = cfg.get(part) if isinstance(cfg, dict) else None
    return cfg


def row(path: Path, ds: xr.Dataset | None = None) -> dict:
    """Case, key parameters and extracted metrics of one run file (``ds``: its dataset, if already loaded)."""
    ds = xr.load_dataset(path, engine="netcdf4") if ds is None else ds
    cfg = yaml.safe_load(ds.attrs["config_yaml"])
    out = {"case": ds.attrs["case"]}
    out.update({col: _get(cfg, key) for col, key in PARAMETERS.items()})
    out["counterweight_mass_t"] = ds.attrs["counterweight_mass_t"]
    out.update(run_metrics(ds))
    out["energy_drift_relative"] = ds.attrs["energy_drift_relative"]
    out["rhs_evaluations"] = ds.attrs["rhs_evaluations"]
    out["config_hash"] = ds.attrs["config_hash"]
    out["path"] = str(path)
    return out


def find_runs(folder) -> list[Path]:
    """Every run NetCDF below ``folder`` (catalog files and temporaries excluded), sorted."""
    folder = Path(folder)
    return sorted(p for p in folder.rglob("*.nc") if p.name != "catalog.nc" and not p.name.startswith("."))


def write(df: pd.DataFrame, output, title: str) -> None:
    """Write a catalog as ``output`` (CSV) and the same name with ``.nc``, each atomically."""
    output = Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    tmp = output.with_name(f".{output.name}.tmp")
    df.to_csv(tmp, index=False)
    tmp.replace(output)
    ds = xr.Dataset.from_dataframe(df.rename_axis("run"))
    ds.attrs.update(provenance())
    ds.attrs["title"] = title
    write_netcdf(ds, output.with_suffix(".nc"))


def collect(folder, output=None) -> pd.DataFrame:
    """Catalog of ``folder`` as a DataFrame; with ``output`` (``.csv``) also writes CSV and NetCDF beside it."""
    runs = find_runs(folder)
    if not runs:
        raise FileNotFoundError(f"no run NetCDF files under {folder}")
    df = pd.DataFrame([row(p) for p in runs])
    if output is not None:
        write(df, output, f"sepipe run catalog of {folder}")
    return df
