"""The tides study (issue 22, item 3): Pearson's taper-ratio claim and the detuning of the out-of-plane pendulum.

Pearson (1975, quoted in the thesis, chapter 1): "to avoid the tidal excitations of the moon on the tower, the
taper ratio should not be lower than three". For each taper ratio (set through ``constants.char_height_km``,
the counterweight from eq. 2.13 with the station as configured), the linear planar ribbon's first longitudinal,
in-plane pendulum, first lateral (the in-plane mode after the pendulum), out-of-plane pendulum and second out-of-plane periods (:mod:`sepipe.physics.planar.modes`) and its steady
response at every tidal line (:mod:`sepipe.physics.planar.forced`: the generalized tide of a year of DE421
split into the lines, one complex solve per line), at the station and the counterweight, radial, along-track and
out-of-plane, at two resolutions (the convergence check). The detuning table gives the same response against
``counterweight.scale`` and ``ribbon.length_km``, and the values that halve the largest out-of-plane line.
Frames in SI-free thesis units: h, km, t.
"""
from __future__ import annotations

import logging
import math

import numpy as np
import pandas as pd
from omegaconf import OmegaConf
from scipy.optimize import brentq

from ..physics import forces
from ..physics.longitudinal.statics import solve_equilibrium
from ..physics.params import HOUR, KM
from ..physics.planar import forced
from ..physics.planar import modes as planar_modes
from ..pipeline import ephemeris
from ..pipeline.build import build_model
from ..pipeline.compose import compose
from ..pipeline.parameters import to_params

YEAR_H = 8760.0  # the span the forcing is split over: it separates every line, K1 from P1 included
SERIES = (("station", "radial"), ("station", "along_track"), ("station", "out_of_plane"),
          ("counterweight", "radial"), ("counterweight", "along_track"), ("counterweight", "out_of_plane"))
LABELS = {"longitudinal": "longitudinal_h", "pendulum": "pendulum_h", "lateral": "lateral_h",
          "out_of_plane_pendulum": "out_of_plane_h", "out_of_plane": "out_of_plane_2_h"}


def char_height_km(taper: float, R_km: float, R_G_km: float, eps0: float) -> float:
    """The characteristic height (km) of a taper ratio, eq. 2.12 solved for h."""
    x = R_km / R_G_km
    return R_km * (1.0 - x) ** 2 * (1.0 + 0.5 * x) / ((1.0 + eps0) * math.log(taper))


class Forcing:
    """A year of the Moon's and the Sun's positions from the config's epoch and longitude (built once)."""

    def __init__(self, cfg):
        env = cfg.environment
        self.block = ephemeris.tide_block(env.epoch, float(env.longitude_deg), YEAR_H * HOUR, True, True)
        self.t = np.arange(0.0, YEAR_H * HOUR, HOUR)

    def response(self, cfg) -> tuple[dict, dict]:
        """(periods by label in h, {(point, direction, line): amplitude km}) of the ribbon of ``cfg``."""
        p = to_params(cfg).with_(tide=None)
        model = build_model(cfg, p)
        q = solve_equilibrium(model).q
        pm = planar_modes.planar_modes(model, q, 6)
        periods = {}
        for lab, col in LABELS.items():
            periods[col] = float(pm.period[list(pm.label).index(lab)] / HOUR)
        fp = forces.field(p.Omega, p.mu, p.j2, p.j2_radius, self.block)
        F = forced.tidal_force(model, fp, self.t)
        names, omegas, F_lines = forced.split(F, self.t, p.Omega)
        Q = forced.line_response(model, q, omegas, F_lines)
        probes = {"station": model.probes["station"], "counterweight": model.probes["counterweight"]}
        amp = {}
        for k, line in enumerate(names):
            for point, direction in SERIES:
                c = ("radial", "along_track", "out_of_plane").index(direction)
                amp[(point, direction, line)] = float(abs(probes[point] @ Q[k, c]) / KM)
        periods["lines"] = {line: float(2 * np.pi / w / HOUR) for line, w in zip(names, omegas)}
        return periods, amp


def pearson_table(overrides, tapers, resolutions=(8, 12)) -> pd.DataFrame:
    """Rows (taper_ratio, char_height_km, counterweight_t, n_modes, longitudinal_h, pendulum_h, out_of_plane_h,
    point, direction, line, line_period_h, amplitude_km) for every taper ratio, resolution, series and line."""
    base = compose(list(overrides))
    p0 = to_params(base)
    forcing = Forcing(base)
    rows = []
    for taper in tapers:
        h = char_height_km(taper, p0.R / KM, p0.R_G / KM, p0.eps0)
        for n in resolutions:
            cfg = compose([*overrides, f"constants.char_height_km={h!r}", f"model.n_modes={n}"])
            periods, amp = forcing.response(cfg)
            lines = periods.pop("lines")
            m_c = to_params(cfg).m_c / 1e3
            logging.getLogger(__name__).info("taper %.3g N %d: %s", taper, n, periods)
            for (point, direction, line), a in amp.items():
                rows.append({"taper_ratio": taper, "char_height_km": h, "counterweight_t": m_c, "n_modes": n,
                             "preset": str(base.constants.name), "station_t": float(base.station.mass_t),
                             "epoch": str(base.environment.epoch),
                             **periods, "point": point, "direction": direction, "line": line,
                             "line_period_h": lines[line], "amplitude_km": a})
    return pd.DataFrame(rows)


def detuning_table(overrides, keys: dict, n_modes: int = 8, point="station", direction="out_of_plane",
                   line="K1") -> pd.DataFrame:
    """The ``line`` response of ``point`` in ``direction`` against each key of ``keys`` (key -> values), with the
    out-of-plane pendulum's period; rows (key, value, baseline (the case's value), out_of_plane_h, amplitude_km,
    halving: 1 for the value, found by root search, that halves the case's response)."""
    base = compose([*overrides, f"model.n_modes={n_modes}"])
    forcing = Forcing(base)
    seen: dict = {}

    def at(key, x) -> tuple[dict, float]:
        """The periods and the response with ``key`` = x (each value computed once: the grid, the root search
        and the halving row share them)."""
        if (key, x) not in seen:
            periods, amp = forcing.response(compose([*overrides, f"model.n_modes={n_modes}", f"{key}={x!r}"]))
            seen[(key, x)] = periods, amp[(point, direction, line)]
        return seen[(key, x)]

    def row(key, x, halving: int) -> dict:
        periods, amp = at(key, x)
        return {"key": key, "value": float(x), "baseline": float(OmegaConf.select(base, key)),
                "out_of_plane_h": periods["out_of_plane_h"], "amplitude_km": amp, "halving": halving}

    out = pd.DataFrame([row(key, v, 0) for key, values in keys.items() for v in values])
    _, amp0 = forcing.response(base)
    target = 0.5 * amp0[(point, direction, line)]
    extra = []
    for key, grp in out.groupby("key", sort=False):
        v, a = grp["value"].to_numpy(), grp["amplitude_km"].to_numpy()
        for i in range(len(v) - 1):
            if (a[i] - target) * (a[i + 1] - target) < 0:
                x = brentq(lambda x, key=key: at(key, x)[1] - target, v[i], v[i + 1], xtol=1e-4 * abs(v[i + 1] - v[i]))
                extra.append(row(key, x, 1))
    return pd.concat([out, pd.DataFrame(extra)], ignore_index=True).sort_values(["key", "value"], kind="stable")
