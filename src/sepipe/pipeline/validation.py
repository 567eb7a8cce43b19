"""Range checks of every config key, before any computation: ValueError naming the key and its range."""
from __future__ import annotations

import numpy as np
from omegaconf import DictConfig

from ..physics.longitudinal.integrate import BACKENDS
from ..physics.params import KM, check_range
from ..physics.transit.profile import Transit
from . import inert, size
from .parameters import geometry_checks, to_params, unstretched_length_km
from .schema import SOLVERS, Actuator, Dynamics, Method, Motion, Place


def _check(key: str, value, lo=None, hi=None, lo_open=False):
    check_range(key, value, lo, hi, lo_open)


def validate(cfg: DictConfig, linear: bool = False) -> None:
    """Range checks of every key, before any computation. Raises ValueError naming the key. ``linear``: for
    the linear modes only (``sepipe.modes``), where a controlled ribbon may also be a finite-element one.

    Writes the derived transit settings into ``cfg`` on the way (:func:`derive`; idempotent), so that every
    entry point (``compose``, ``sepipe-run``, the API) sees the same numbers."""
    c = cfg.constants
    for key in ("earth_radius_km", "mu_km3_s2", "day_h", "char_height_km", "area_max_mm2",
                "youngs_modulus_gpa"):
        _check(f"constants.{key}", c[key], 0.0, lo_open=True)
    _check("constants.prestrain", c.prestrain, 0.0, 1.0, lo_open=True)
    for key in ("geo_radius_km", "gravity_m_s2"):
        if c[key] is not None:
            _check(f"constants.{key}", c[key], 0.0, lo_open=True)
    _check("station.mass_t", cfg.station.mass_t, 0.0, 1.0e5)
    if cfg.counterweight.mass_t is not None:
        _check("counterweight.mass_t", cfg.counterweight.mass_t, 0.0, 1.0e5)
    _check("counterweight.scale", cfg.counterweight.scale, 0.0, 10.0, lo_open=True)
    _check("ribbon.length_km", cfg.ribbon.length_km, 0.0, 1.0e6, lo_open=True)
    _check("climber.mass_kg", cfg.climber.mass_kg, 0.0)
    m = cfg.model
    _check("model.n_modes", m.n_modes, 1, 200)
    _check("model.n_elements", m.n_elements, 2, 100000)
    if m.n_quad is not None:
        _check("model.n_quad", m.n_quad, m.n_modes + 4, 100000)
    _check("model.n_xi", m.n_xi, 2, 10000)
    _check("model.n_linear_modes", m.n_linear_modes, 1, 1000)
    # geometry: needs the derived GEO radius, so it is checked on the SI parameters
    geometry_checks(cfg)
    derive(cfg)  # climber.start_at / end_at and sim.after_arrival_h written into the keys checked below
    s = cfg.sim
    _check("sim.duration_h", s.duration_h, 0.0, 24.0 * 365, lo_open=True)
    _check("sim.output_step_min", s.output_step_min, 0.0, s.duration_h * 60.0, lo_open=True)
    _check("sim.rtol", s.rtol, 1e-14, 1e-2)
    _check("sim.atol_m", s.atol_m, 0.0, 1e3, lo_open=True)
    _check("sim.initial_station_offset_km", s.initial_station_offset_km, -1000.0, 1000.0)
    if s.backend not in BACKENDS:
        raise ValueError(f"sim.backend: must be one of {', '.join(BACKENDS)} (got {s.backend!r})")
    if s.backend == "cyrk" and (Method(m.method) is not Method.assumed_modes or s.solver != "DOP853"):
        raise ValueError("sim.backend: cyrk needs model.method=assumed_modes and sim.solver=DOP853 "
                         f"(got {Method(m.method).value}, {s.solver})")
    steps = s.duration_h * 60.0 / s.output_step_min
    if abs(steps - round(steps)) > 1e-9 * max(steps, 1.0):
        raise ValueError(f"sim.output_step_min: must divide sim.duration_h * 60 = {s.duration_h * 60:g} min "
                         f"(got {s.output_step_min:g})")
    _check("sim.max_output_mb", s.max_output_mb, 0.0, lo_open=True)
    size.check(cfg)  # before the model is built: a tiny step would fill the memory first
    if s.solver not in SOLVERS:
        raise ValueError(f"sim.solver: must be one of {', '.join(SOLVERS)} (got {s.solver!r})")
    _check("sim.stress_margin", s.stress_margin, 0.0, 10.0)
    if Motion(cfg.climber.motion) is Motion.transit:
        validate_transit(cfg)
    validate_control(cfg, linear)
    validate_dynamics(cfg)
    validate_environment(cfg)
    inert.record(cfg)


def validate_dynamics(cfg: DictConfig) -> None:
    """Checks of ``model.dynamics`` and the keys that only a planar run reads."""
    m, s = cfg.model, cfg.sim
    planar = Dynamics(m.dynamics) is Dynamics.planar
    for key in ("initial_along_track_km", "initial_out_of_plane_km"):
        _check(f"sim.{key}", s[key], -5000.0, 5000.0)
        if s[key] != 0.0 and not planar:
            raise ValueError(f"sim.{key}: only with model.dynamics=planar (got {s[key]:g})")
    if m.out_of_plane and not planar:
        raise ValueError("model.out_of_plane: only with model.dynamics=planar")
    if s.initial_out_of_plane_km != 0.0 and not m.out_of_plane:
        raise ValueError("sim.initial_out_of_plane_km: needs model.out_of_plane=true")
    if not planar:
        return
    if Actuator(cfg.control.actuator) is not Actuator.none:
        raise ValueError("control.actuator: the planar model has no actuator yet (control.actuator must be "
                         f"none with model.dynamics=planar; got {Actuator(cfg.control.actuator).value})")
    if s.solver != "DOP853":
        raise ValueError(f"sim.solver: a planar run integrates with DOP853 (got {s.solver})")
    if Motion(cfg.climber.motion) is Motion.transit and Method(m.method) is not Method.assumed_modes:
        raise ValueError("model.method: a planar transit needs model.method=assumed_modes (a FEM ribbon "
                         "has no compiled planar path; the convergence study runs FEM without climbers)")


def validate_environment(cfg: DictConfig) -> None:
    """Checks of the ``environment`` keys: the anchor's longitude, and for the tides an epoch the ephemeris covers
    for the whole run."""
    env = cfg.environment
    _check("environment.longitude_deg", env.longitude_deg, -180.0, 360.0)
    _check("ribbon.width_m", cfg.ribbon.width_m, 0.0, 1.0e3, lo_open=True)
    if env.solar_pressure:
        validate_solar_pressure(cfg)
    if env.moon or env.sun or env.solar_pressure:
        from . import ephemeris

        why = ephemeris.epoch_error(env.epoch, cfg.sim.duration_h * 3600.0)
        if why is not None:
            raise ValueError(why)


def validate_solar_pressure(cfg: DictConfig) -> None:
    """Reflectivities in [0, 1] summing to at most 1; and no run whose model cannot feel the force at all.

    The plate's force is -P cos(theta) [(1 - rho_s) e + 2 (rho_s cos(theta) + rho_d / 3) n]; its part along the
    normal n is lateral for both faces, so a radial model feels only (1 - rho_s) e_x. Refused: a radial model
    with srp_specular = 1 (a perfect mirror: the force lies along the normal, with no radial part at all), and
    an in-plane planar model (model.out_of_plane=false) with srp_face=out_of_plane and srp_specular = 1 (the
    force is then north-south only, out of the model's plane). Either run would silently be the run without
    sunlight. A radial model with a face whose force also has lateral parts is fine: it takes the radial part."""
    env, m = cfg.environment, cfg.model
    _check("environment.srp_specular", env.srp_specular, 0.0, 1.0)
    _check("environment.srp_diffuse", env.srp_diffuse, 0.0, 1.0)
    if env.srp_specular + env.srp_diffuse > 1.0:
        raise ValueError("environment.srp_diffuse: environment.srp_specular + srp_diffuse must be <= 1 "
                         f"(got {env.srp_specular:g} + {env.srp_diffuse:g})")
    from .schema import Face

    planar = Dynamics(m.dynamics) is Dynamics.planar
    if env.srp_specular == 1.0 and not planar:
        raise ValueError("environment.srp_specular: 1 (a mirror) pushes only along the face's normal, which a radial "
                         "model (model.dynamics=longitudinal) does not feel; use model.dynamics=planar")
    if env.srp_specular == 1.0 and planar and not m.out_of_plane and Face(env.srp_face) is Face.out_of_plane:
        raise ValueError("environment.srp_face: out_of_plane with srp_specular=1 pushes only north-south, which "
                         "the in-plane model does not feel; set model.out_of_plane=true")


def derive(cfg: DictConfig) -> None:
    """Write the derived transit settings into ``cfg`` (before :func:`validate`): ``climber.start_at`` /
    ``end_at`` into ``start_km`` / ``end_km`` (ground 0, station L01, counterweight L0, unstretched), and
    ``sim.after_arrival_h`` into ``sim.duration_h`` (last arrival + dwell + after_arrival_h)."""
    c, s = cfg.climber, cfg.sim
    transit = Motion(c.motion) is Motion.transit
    for key in ("start_at", "end_at", "after_arrival_h"):
        node = s if key == "after_arrival_h" else c
        if node[key] is not None and not transit:
            raise ValueError(f"{'sim' if node is s else 'climber'}.{key}: only with climber.motion=transit")
    if not transit:
        return
    if c.start_at is not None or c.end_at is not None:
        p = to_params(cfg)
        where = {Place.ground: 0.0, Place.station: p.L01 / KM, Place.counterweight: p.L0 / KM}
        for key in ("start", "end"):
            if c[f"{key}_at"] is not None:
                c[f"{key}_km"] = where[Place(c[f"{key}_at"])]
    if s.after_arrival_h is not None:
        _check("sim.after_arrival_h", s.after_arrival_h, 0.0, 1.0e5)
        _check("sim.output_step_min", s.output_step_min, 0.0, 1.0e4, lo_open=True)
        _check_trip(cfg)
        last_min = max(tr.finish_s for tr in transits(cfg)) / 60.0 + s.after_arrival_h * 60.0
        s.duration_h = float(np.ceil(last_min / s.output_step_min - 1e-9) * s.output_step_min / 60.0)


def transits(cfg: DictConfig) -> list[Transit]:
    """The climbers' motions of ``cfg.climber`` (SI): ``count`` transits departing ``spacing_h`` apart."""
    c = cfg.climber
    return [Transit(c.start_km * KM, c.end_km * KM, speed_m_s=c.speed_km_h / 3.6, ramp_s=c.ramp_min * 60.0,
                    depart_s=(c.depart_h + k * c.spacing_h) * 3600.0, dwell_s=c.dwell_h * 3600.0)
            for k in range(int(c.count))]


def _check_trip(cfg: DictConfig) -> None:
    """The climbers' trip alone: mass, on the ribbon, moving, ramps that fit (before a Transit is built)."""
    c = cfg.climber
    if c.mass_kg <= 0.0:
        raise ValueError(f"climber.mass_kg: a transit needs a climber mass > 0 kg (got {c.mass_kg:g})")
    L0_km = unstretched_length_km(cfg)
    for key in ("start_km", "end_km"):
        if not (0.0 <= c[key] <= L0_km + 1e-9):
            raise ValueError(f"climber.{key}: must be in [0, {L0_km:.1f}] km, on the unstretched ribbon "
                             f"(got {c[key]:g})")
    if c.start_km == c.end_km:
        raise ValueError(f"climber.end_km: must differ from climber.start_km = {c.start_km:g} km")
    _check("climber.speed_km_h", c.speed_km_h, 0.0, 1.0e5, lo_open=True)
    _check("climber.ramp_min", c.ramp_min, 0.0, 1.0e6, lo_open=True)
    _check("climber.depart_h", c.depart_h, 0.0, 1.0e5)
    _check("climber.dwell_h", c.dwell_h, 0.0, 1.0e5)
    _check("climber.count", c.count, 1, 100)
    _check("climber.spacing_h", c.spacing_h, 0.0, 1.0e5)
    distance_km = abs(c.end_km - c.start_km)
    ramp_km = c.speed_km_h * c.ramp_min / 60.0  # both ramps together cover speed x ramp
    if ramp_km > distance_km:
        raise ValueError(f"climber.ramp_min: ramps of {c.ramp_min:g} min at {c.speed_km_h:g} km/h need a trip of "
                         f"at least {ramp_km:.1f} km (got {distance_km:.1f} km)")


def validate_transit(cfg: DictConfig) -> None:
    """Checks of ``climber.motion=transit``: on the ribbon, moving, ramps that fit, a trip within the run."""
    c, s = cfg.climber, cfg.sim
    _check_trip(cfg)
    _check("climber.depart_h", c.depart_h, 0.0, s.duration_h)
    if s.solver != "DOP853":
        raise ValueError(f"sim.solver: a transit integrates with DOP853 (got {s.solver})")
    if s.initial_station_offset_km != 0.0:
        raise ValueError("sim.initial_station_offset_km: must be 0 with climber.motion=transit")
    end_h = max(tr.arrival_s for tr in transits(cfg)) / 3600.0
    if end_h > s.duration_h and not c.allow_unfinished:
        raise ValueError(f"sim.duration_h: the last climber arrives at {end_h:.2f} h, after sim.duration_h = "
                         f"{s.duration_h:g} h; lengthen the run or set climber.allow_unfinished=true")


def validate_control(cfg: DictConfig, linear: bool = False) -> None:
    """Checks of ``control.*``: ranges, and the combinations not implemented yet (``linear``: the closed-loop
    modes of any discretization, :mod:`sepipe.pipeline.loop_run`)."""
    c = cfg.control
    actuator = Actuator(c.actuator)
    if actuator is Actuator.none:
        return
    if Motion(cfg.climber.motion) is Motion.transit and c.delay_s != 0.0:
        raise ValueError("control.delay_s: a sensor delay with climber.motion=transit is not implemented yet; "
                         f"must be 0 (got {c.delay_s:g})")
    if Method(cfg.model.method) is not Method.assumed_modes and not linear:
        raise ValueError(f"model.method: a run with the {actuator.value} actuator needs assumed_modes (a dense "
                         "model; sepipe.modes also takes fem)")
    if c.gain is not None:
        _check("control.gain", c.gain, 0.0, 100.0, lo_open=True)
    _check("control.max_stroke_km", c.max_stroke_km, 0.0, 1.0e4, lo_open=True)
    _check("control.max_rate_m_s", c.max_rate_m_s, 0.0, 1.0e4, lo_open=True)
    _check("control.delay_s", c.delay_s, 0.0, 3600.0)
    _check("control.sensor_stages", c.sensor_stages, 1, 64)
    _check("control.centering_h", c.centering_h, 0.0, 1.0e5, lo_open=True)
    if cfg.sim.solver != "DOP853":
        raise ValueError(f"sim.solver: a controlled run integrates with DOP853 (got {cfg.sim.solver})")
