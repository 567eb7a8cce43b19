"""Range checks of every config key, before any computation: ValueError naming the key and its range."""
from __future__ import annotations

from omegaconf import DictConfig

from ..physics.integrate import BACKENDS, CYRK_NEEDS
from ..physics.params import check_range
from .parameters import geometry_checks
from .schema import SOLVERS, Method


def _check(key: str, value, lo=None, hi=None, lo_open=False):
    check_range(key, value, lo, hi, lo_open)


def validate(cfg: DictConfig) -> None:
    """Range checks of every key, before any computation. Raises ValueError naming the key."""
    c = cfg.constants
    for key in ("earth_radius_km", "mu_km3_s2", "day_h", "char_height_km", "area_max_mm2",
                "youngs_modulus_gpa"):
        _check(f"constants.{key}", c[key], 0.0, lo_open=True)
    _check("constants.prestrain", c.prestrain, 0.0, 1.0, lo_open=True)
    for key in ("geo_radius_km", "gravity_m_s2"):
        if c[key] is not None:
            _check(f"constants.{key}", c[key], 0.0, lo_open=True)
    _check("station.mass_t", cfg.station.mass_t, 0.0)
    if cfg.counterweight.mass_t is not None:
        _check("counterweight.mass_t", cfg.counterweight.mass_t, 0.0)
    _check("counterweight.scale", cfg.counterweight.scale, 0.0)
    _check("climber.mass_kg", cfg.climber.mass_kg, 0.0)
    m = cfg.model
    _check("model.n_modes", m.n_modes, 1, 200)
    _check("model.n_elements", m.n_elements, 2, 100000)
    if m.n_quad is not None:
        _check("model.n_quad", m.n_quad, m.n_modes + 4, 100000)
    _check("model.n_xi", m.n_xi, 2, 10000)
    _check("model.n_linear_modes", m.n_linear_modes, 1, 1000)
    s = cfg.sim
    _check("sim.duration_h", s.duration_h, 0.0, 24.0 * 365, lo_open=True)
    _check("sim.output_step_min", s.output_step_min, 0.0, s.duration_h * 60.0, lo_open=True)
    _check("sim.rtol", s.rtol, 1e-14, 1e-2)
    _check("sim.atol_m", s.atol_m, 0.0, 1e3, lo_open=True)
    _check("sim.initial_station_offset_km", s.initial_station_offset_km, -1000.0, 1000.0)
    if s.backend not in BACKENDS:
        raise ValueError(f"sim.backend: must be one of {', '.join(BACKENDS)} (got {s.backend!r})")
    if s.backend == "cyrk" and (Method(m.method) is not Method.assumed_modes or s.solver != "DOP853"):
        raise ValueError(f"sim.backend: {CYRK_NEEDS} (got {Method(m.method).value}, {s.solver})")
    steps = s.duration_h * 60.0 / s.output_step_min
    if abs(steps - round(steps)) > 1e-9 * max(steps, 1.0):
        raise ValueError(f"sim.output_step_min: must divide sim.duration_h * 60 = {s.duration_h * 60:g} min "
                         f"(got {s.output_step_min:g})")
    if s.solver not in SOLVERS:
        raise ValueError(f"sim.solver: must be one of {', '.join(SOLVERS)} (got {s.solver!r})")
    # geometry: needs the derived GEO radius, so it is checked on the SI parameters
    geometry_checks(cfg)
