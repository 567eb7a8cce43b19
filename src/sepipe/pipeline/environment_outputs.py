"""What a run with an environment carries (issue 22, item 2): the environment's forces it applied, per unit
mass, at the station and the counterweight, and the response's amplitude at each tidal line.

* ``station_environment_accel``, ``counterweight_environment_accel`` (time x direction, m/s^2): the
  environment's part of the body force (J2 and the tides: the field minus a spherical Earth's) at the
  station's and the counterweight's reference positions on the x axis, in the rotating frame, plus sunlight's
  pressure per unit mass of the ribbon there, width x P / (gamma A(s)) with the local cross-section (the
  ribbon's last element at the counterweight, s = L01 and s = L0); attribute ``applied`` says which directions
  the model feels (a radial model: radial only);
* ``station_pressure_accel``, ``counterweight_pressure_accel`` (time x direction, m/s^2): that pressure's part
  alone, when it is on;
* ``tide_amplitude`` (series x line, km) and ``tide_phase`` (series x line, deg; y = A cos(w t - phase)) of
  each displacement series of the run (``station_displacement``, ``counterweight_displacement`` and, in the
  plane, the along-track and out-of-plane ones) at the lines the run's length separates
  (:func:`sepipe.physics.tidal_lines.fit`), coordinates ``line`` and ``line_period_h``; attributes
  ``tide_lines_blended`` (line -> the line it is blended into) and the fit's residual per series.
"""
from __future__ import annotations

import json

import numpy as np
import xarray as xr

from ..physics import design, forces, thirdbody, tidal_lines
from ..physics.params import HOUR

DIRECTIONS = ("radial", "along_track", "out_of_plane")
SERIES = ("station_displacement", "counterweight_displacement", "station_along_track",
          "counterweight_along_track", "station_out_of_plane", "counterweight_out_of_plane")


def active(p) -> bool:
    """Whether the case has an environment force (J2, a tide or sunlight's pressure)."""
    return p.j2 != 0.0 or p.tide is not None or p.srp is not None


def _tides_on(p) -> bool:
    """A tide is on (the third-body table alone, GMs 0, is only the Sun's position for the pressure)."""
    return p.tide is not None and (p.tide[thirdbody.GMM] != 0.0 or p.tide[thirdbody.GMS] != 0.0)


def pressure_accelerations(p, t_s) -> dict[str, np.ndarray]:
    """Sunlight's pressure per unit mass of the ribbon (time, 3) (m/s^2) at the station's and the
    counterweight's reference positions: width x P(x, t) / (gamma A(s)), s = L01 and L0 (the local area and
    density); zeros when it is off."""
    fp = p.field
    out = {}
    for name, x, s in (("station", p.station_radius, p.L01), ("counterweight", p.R + (1.0 + p.eps0) * p.L0, p.L0)):
        per_mass = p.width / float(design.linear_density(p, s))  # m^2/kg
        out[name] = np.array([np.multiply(per_mass, forces.pressure3(x, 0.0, 0.0, t, fp)) for t in t_s])
    return out


def applied_accelerations(p, t_s) -> dict[str, np.ndarray]:
    """The environment's body force (time, 3) (m/s^2) at the station's and the counterweight's reference
    positions (:func:`sepipe.physics.forces.accel3` of the case's field minus that of a spherical Earth)."""
    fp, bare = p.field, forces.field(p.Omega, p.mu)
    out = {}
    for name, x in (("station", p.station_radius), ("counterweight", p.R + (1.0 + p.eps0) * p.L0)):
        out[name] = np.array([np.subtract(forces.accel3(x, 0.0, 0.0, t, fp), forces.accel3(x, 0.0, 0.0, t, bare))
                              for t in t_s])
    if p.srp is not None:
        for name, a in pressure_accelerations(p, t_s).items():
            out[name] = out[name] + a
    return out


def tide_work(model, traj) -> np.ndarray:
    """The work (J) of the tides' explicit time dependence along a free longitudinal run, the cumulative
    trapezoid of :meth:`sepipe.physics.discretization.model.Model.potential_rate`: the change of the run's
    rotating-frame energy (``energy_change``) equals it up to the integrator's and the quadrature's error."""
    rate = np.array([model.potential_rate(q, t) for q, t in zip(traj.q.T, traj.t)])
    return np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(traj.t))])


def add(ds: xr.Dataset, p, planar: bool) -> xr.Dataset:
    """``ds`` with the environment's variables (module docstring) when the case has an environment."""
    if not active(p):
        return ds
    t_s = ds["time"].values * HOUR
    acc = applied_accelerations(p, t_s)
    applied = "radial, along_track, out_of_plane" if planar else "radial"
    for name, a in acc.items():
        ds[f"{name}_environment_accel"] = (("time", "direction"), a, {
            "units": "m s-2", "applied": applied,
            "long_name": f"environment's force per unit mass (J2, tides, sunlight's pressure) at the {name}'s "
                         "reference position"})
    if p.srp is not None:
        for name, a in pressure_accelerations(p, t_s).items():
            ds[f"{name}_pressure_accel"] = (("time", "direction"), a, {
                "units": "m s-2", "applied": applied,
                "long_name": f"sunlight's pressure per unit mass of the ribbon at the {name}'s reference position "
                             "(width P / (gamma A) with the local area)"})
    ds = ds.assign_coords(direction=("direction", list(DIRECTIONS), {"long_name": "rotating-frame direction"}))
    if not _tides_on(p):
        return ds
    return _lines(ds, p, t_s)


def _lines(ds: xr.Dataset, p, t_s) -> xr.Dataset:
    own = 2 * np.pi / (ds["period"].values * HOUR) if "period" in ds else ()
    series = [k for k in SERIES if k in ds]
    fits = {}
    for k in series:
        try:
            fits[k] = tidal_lines.fit(t_s, ds[k].values, p.Omega, own_omegas=own)
        except ValueError:  # too short a run for any line: no amplitudes, said in the attributes
            ds.attrs["tide_lines"] = f"none: a run of {t_s[-1] / HOUR:g} h separates no tidal line"
            return ds
    first = fits[series[0]]
    ds = ds.assign_coords(line=("line", list(first.lines), {"long_name": "tidal line (Doodson's name)"}),
                          line_period_h=("line", 2 * np.pi / first.omega / HOUR,
                                         {"units": "h", "long_name": "the line's period in the rotating frame"}),
                          series=("series", series, {"long_name": "displacement series fitted"}))
    ds["tide_amplitude"] = (("series", "line"), np.array([fits[k].amplitude for k in series]), {
        "units": "km", "long_name": "amplitude of the displacement at each tidal line (harmonic fit)"})
    ds["tide_phase"] = (("series", "line"), np.degrees(np.array([fits[k].phase for k in series])), {
        "units": "degree", "long_name": "phase at each tidal line, y = A cos(w t - phase), t from the epoch"})
    ds.attrs["tide_lines_blended"] = json.dumps(first.blended)
    ds.attrs["tide_fit_residual_km"] = json.dumps({k: fits[k].residual_rms for k in series})
    return ds


__all__ = ["DIRECTIONS", "SERIES", "active", "applied_accelerations", "pressure_accelerations", "tide_work",
           "add"]
