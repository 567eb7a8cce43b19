"""Keys that have no effect in the chosen model (issue 25, item 6).

A key set away from its schema default where the model never reads it (``model.upper_basis=printed_index``
on a FEM ribbon, a transit's speed for a static climber, a gain without an actuator) would be stored in the
run's config as if it had been applied. :func:`inert` lists them; :func:`sepipe.pipeline.validation.validate`
records them in the config's ``ignored`` list (so every run file says what it did not apply), and
:func:`sepipe.pipeline.compose.compose` with ``strict=True`` (``sepipe-run``) refuses one that its overrides set
by name (a user's request that would do nothing). One that comes from a preset or a case file (``constants=thesis_printed`` sets
``model.upper_basis`` for every method, the FEM convergence case included) is harmless: ``sepipe-run``
prints a one-line warning and the run records it.
"""
from __future__ import annotations

import functools

from omegaconf import DictConfig, OmegaConf

from .schema import Actuator, Config, Method, Motion

ASSUMED_MODES_ONLY = ("model.n_modes", "model.n_quad", "model.basis", "model.upper_basis")
FEM_ONLY = ("model.n_elements",)
TRANSIT_ONLY = ("climber.start_km", "climber.end_km", "climber.speed_km_h", "climber.ramp_min", "climber.depart_h",
                "climber.dwell_h", "climber.count", "climber.spacing_h", "climber.allow_unfinished")
STATIC_CLIMBER_ONLY = ("climber.position_km",)
ACTUATOR_ONLY = ("control.law", "control.gain", "control.max_stroke_km", "control.max_rate_m_s",
                 "control.delay_s", "control.sensor_stages", "control.centering_h")
OFFSET_ONLY = ("sim.initial_shape",)
SOLAR_PRESSURE_ONLY = ("ribbon.width_m", "environment.srp_face", "environment.srp_specular", "environment.srp_diffuse")


@functools.lru_cache(maxsize=1)
def _defaults() -> DictConfig:
    return OmegaConf.structured(Config)


def _value(node, key):
    v = OmegaConf.select(node, key)
    return getattr(v, "value", v)  # an enum as its name


def inert(cfg: DictConfig) -> list[tuple[str, str]]:
    """(key, why) of every key that differs from the schema's default and has no effect with the rest of
    ``cfg``, in the order of the groups above."""
    method = Method(cfg.model.method)
    transit = Motion(cfg.climber.motion) is Motion.transit
    rules = [
        (ASSUMED_MODES_ONLY, method is Method.fem, "model.method=fem (assumed modes only)"),
        (FEM_ONLY, method is Method.assumed_modes, "model.method=assumed_modes (FEM only)"),
        (TRANSIT_ONLY, not transit, "climber.motion=static (climbers in transit only)"),
        (STATIC_CLIMBER_ONLY, transit, "climber.motion=transit (the climbers move from climber.start_km)"),
        (ACTUATOR_ONLY, Actuator(cfg.control.actuator) is Actuator.none, "control.actuator=none"),
        (OFFSET_ONLY, cfg.sim.initial_station_offset_km == 0.0,
         "sim.initial_station_offset_km=0 (the shape of the initial offset)"),
        (SOLAR_PRESSURE_ONLY, not bool((cfg.get("environment") or {}).get("solar_pressure", False)),
         "environment.solar_pressure=false (the ribbon's face is read by sunlight's pressure only)"),
    ]
    found = []
    for keys, applies, why in rules:
        if not applies:
            continue
        for key in keys:
            if _value(cfg, key) != _value(_defaults(), key):
                found.append((key, f"no effect with {why}"))
    return found


def record(cfg: DictConfig) -> list[tuple[str, str]]:
    """Write :func:`inert` into ``cfg.ignored`` (``"<key>=<value>: no effect with ..."``); returns it."""
    found = inert(cfg)
    cfg.ignored = [f"{key}={_value(cfg, key)}: {why}" for key, why in found]
    return found


def explicit(overrides: list[str], found: list[tuple[str, str]]) -> tuple[str, str] | None:
    """The first of ``found`` whose key ``overrides`` set by name (``key=value``, ``+key``, ``++key``)."""
    named = {o.lstrip("+~").split("=", 1)[0].strip() for o in overrides if "=" in o}
    return next(((k, why) for k, why in found if k in named), None)
