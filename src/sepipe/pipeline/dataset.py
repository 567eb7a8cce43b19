"""xarray datasets of runs and modes with CF-style variable attributes.

Units at this edge are the thesis': km, h, t. Attributes are strings or numbers only (netCDF4 rejects
bool, dict and datetime attributes).

CF-1.8 (checked by the IOOS compliance-checker in tests/test_cf_compliance.py): every variable has ``units`` and
``long_name``; no ``standard_name``, since none of the CF table's names describes a ribbon's displacement,
its modes or a run's elapsed time. ``time`` is the time since the start of the run in hours, a plain
coordinate (CF's ``standard_name: time`` needs a reference date, ``hours since ...``, which a simulation
from t = 0 has not). Coordinate variables carry no ``_FillValue`` (CF 2.5.1) and integer coordinates are
written as 32-bit ``int`` (CF-1.8's integer type; xarray would write int64): :func:`cf_coordinate`.
"""
from __future__ import annotations

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from ..physics.params import HOUR, KM
from .compose import config_hash, to_yaml
from .provenance import provenance


def _var(dims, data, units, long_name):
    return (dims, np.asarray(data), {"units": units, "long_name": long_name})


def cf_coordinate(name, data, attrs) -> tuple:
    """A coordinate variable as CF wants it on disk: no ``_FillValue`` (CF 2.5.1), integers as 32-bit ``int``."""
    data = np.asarray(data)
    encoding = {"_FillValue": None}
    if data.dtype.kind in "iu":
        encoding["dtype"] = "int32"
    return (name, data, attrs, encoding)


def modes_dataset(model, mo) -> xr.Dataset:
    """``period`` (h) along ``mode`` and shapes along ``xi`` normalised to unit peak (-)."""
    lower = (model.fields["lower"] @ mo.shapes).T
    upper = (model.fields["upper"] @ mo.shapes).T
    peak = np.maximum(np.abs(lower).max(axis=1), np.abs(upper).max(axis=1))[:, None]
    sign = np.sign(model.probes["station"] @ mo.shapes)[:, None]
    sign[sign == 0] = 1.0
    k = np.arange(1, mo.period.size + 1)
    return xr.Dataset(
        {
            "period": _var("mode", mo.period / HOUR, "h", "period of the linear mode"),
            "mode_shape_lower": _var(("mode", "xi"), sign * lower / peak, "1", "mode shape, lower ribbon"),
            "mode_shape_upper": _var(("mode", "xi"), sign * upper / peak, "1",
                                     "mode shape, upper ribbon relative to the station"),
        },
        coords={"mode": cf_coordinate("mode", k, {"units": "1", "long_name": "mode number, longest period first"}),
                "xi": cf_coordinate("xi", model.xi, {"units": "1", "long_name": "s / segment length"})},
    )


def run_dataset(cfg: DictConfig, model, eq, mo, traj, energy=None) -> xr.Dataset:
    """One run: time series (km) of the station, upper ribbon, counterweight, fields along xi, modes.

    ``energy``: the rotating-frame energy (J) along time when the system is more than ``model`` (climbers in
    transit); default: ``model.energy`` of each state."""
    p = model.params
    t_h = traj.t / HOUR
    pr = model.probes
    station = pr["station"] @ traj.q
    upper = pr["upper"] @ traj.q
    if energy is None:
        energy = np.array([model.energy(q, v, t) for q, v, t in zip(traj.q.T, traj.qdot.T, traj.t)])
    energy = np.asarray(energy, dtype=float)
    data = {
        "station_displacement": _var("time", station / KM, "km",
                                     "station displacement from its reference radius R + (1 + eps0) L01 "
                                     "(thesis u_1H; = displacement from GEO when the reference is at R_G)"),
        "station_extension": _var("time", (p.eps0 * p.L01 + station) / KM, "km",
                                  "lower-ribbon extension at the station (u_1)"),
        "station_above_geo": _var("time", (p.station_radius + station - p.R_G) / KM, "km",
                                  "station radius minus R_G"),
        "upper_displacement": _var("time", upper / KM, "km",
                                   "upper-ribbon displacement at the counterweight relative to the station, "
                                   "u_2(L02) - eps0 L02"),
        "counterweight_displacement": _var("time", (station + upper) / KM, "km",
                                           "counterweight displacement from its reference position (U_c)"),
        "q": _var(("time", "coord"), traj.q.T / KM, "km", "generalized coordinates"),
        "lower_field": _var(("time", "xi"), (model.fields["lower"] @ traj.q).T / KM, "km",
                            "lower-ribbon displacement u_1 - eps0 s_1 along xi_1"),
        "upper_field": _var(("time", "xi"), (model.fields["upper"] @ traj.q).T / KM, "km",
                            "upper-ribbon displacement u_2 - eps0 s_2 along xi_2"),
        "energy_change": _var("time", energy - energy[0], "J", "rotating-frame energy minus its initial value"),
    }
    if "climber" in pr:
        data["climber_displacement"] = _var("time", pr["climber"] @ traj.q / KM, "km",
                                            "climber displacement from its reference position")
    ds = xr.Dataset(data, coords={
        "time": cf_coordinate("time", t_h, {"units": "h", "long_name": "time since the start of the run"}),
        "coord": ("coord", model.coord_names, {"long_name": "generalized coordinate"}),
    })
    if mo is not None:  # a planar run merges its own modes (pipeline.planar_run)
        ds = ds.merge(modes_dataset(model, mo))
    ke_max = float(np.max([0.5 * v @ (model.M @ v) for v in traj.qdot.T]))
    drift = float(np.abs(energy - energy[0]).max())
    ds.attrs.update(provenance(cfg))
    ds.attrs.update({
        "case": str(cfg.name),
        "preset": str(cfg.constants.name),
        "method": str(model.method),
        "n_coordinates": int(model.n),
        "rhs_evaluations": int(traj.nfev),
        "residual_at_zero_N": float(eq.residual_at_zero),
        "equilibrium_residual_N": float(eq.residual),
        "station_equilibrium_km": float(pr["station"] @ eq.q / KM),
        "energy_drift_J": drift,
        "kinetic_energy_max_J": ke_max,
        "energy_drift_relative": drift / ke_max if ke_max >= 1.0 else float("nan"),  # NaN: at rest
        "integrator": traj.integrator,
        "counterweight_mass_t": p.m_c / 1e3,
        "station_mass_t": p.m_s / 1e3,
        "climber_mass_kg": p.m_e,
        "geo_radius_km": p.R_G / KM,
    })
    ds.attrs["config_hash"] = config_hash(cfg)
    ds.attrs["config_yaml"] = to_yaml(cfg)
    return ds
