"""Hydra structured configuration: the schema of every key (thesis units in the key names).

The dataclasses below are registered in Hydra's ConfigStore as ``base_config``; ``conf/config.yaml`` starts
from it, so Hydra itself rejects unknown keys and wrong types. Value ranges are checked by
:mod:`sepipe.pipeline.validation`; composition is :mod:`sepipe.pipeline.compose`.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from enum import Enum
from typing import Any, Dict, List, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import OmegaConf


class Method(str, Enum):
    assumed_modes = "assumed_modes"
    fem = "fem"


class UpperBasis(str, Enum):
    lowest = "lowest"  # phi_j, j = 1..N on the upper ribbon (the derivation)
    printed_index = "printed_index"  # j = N+1..2N, section 3.3 read literally (reproduces the thesis)


class Basis(str, Enum):
    sine = "sine"  # sin((i - 1/2) pi xi), the thesis (eqs. 3.3-3.4)
    legendre = "legendre"  # xi + integrated Legendre bubbles (sepipe.physics.discretization.bases; docs/derivation.md)
    legendre_log = "legendre_log"  # the same polynomials in ln(r0), fastest convergence (same docs)


class Dynamics(str, Enum):
    longitudinal = "longitudinal"  # radial motion only, the thesis (default)
    planar = "planar"  # radial + along-track (+ out-of-plane) fields, Coriolis (sepipe.physics.planar.model)


class Motion(str, Enum):
    static = "static"  # the thesis' climber at climber.position_km
    transit = "transit"  # climbers moving from climber.start_km to climber.end_km (sepipe.physics.transit.climbers)


class Place(str, Enum):
    """Named points of the ribbon for ``climber.start_at`` / ``end_at`` (unstretched coordinates 0, L01, L0)."""
    ground = "ground"
    station = "station"
    counterweight = "counterweight"


class Actuator(str, Enum):
    none = "none"  # no control (default)
    anchor = "anchor"  # the ground end moves radially (sepipe.physics.control.actuator)
    counterweight = "counterweight"  # a winch at the top moves the counterweight along the ribbon (same)


class ControlLaw(str, Enum):
    tension = "tension"  # winch velocity from the tension where it acts over the wave impedance (AC5)


class Face(str, Enum):
    """Which way the flat ribbon's face looks in the reference state (the normal of the sunlit face)."""
    along_track = "along_track"  # normal east-west: the face takes the Sun each morning and evening, all year
    out_of_plane = "out_of_plane"  # normal north-south: lit only by the Sun's declination (0 at the equinoxes)


class Initial(str, Enum):
    rest = "rest"  # q = 0, qdot = 0 (thesis 4.1)
    equilibrium = "equilibrium"  # q = q*, the static solution


class Shape(str, Enum):
    static_load = "static_load"  # static response to a radial point load at the station
    first_mode = "first_mode"  # first linear mode


@dataclass
class ConstantsConfig:
    name: str = "consistent"
    earth_radius_km: float = 6378.0
    mu_km3_s2: float = 398600.44
    day_h: float = 24.0  # Omega = 2 pi / day ("2 pi rad / 24 h", thesis 2.1)
    geo_radius_km: Optional[float] = None  # null: (mu / Omega^2)^(1/3)
    gravity_m_s2: Optional[float] = None  # null: mu / R^2
    char_height_km: float = 2750.0
    area_max_mm2: float = 10.0
    youngs_modulus_gpa: float = 1000.0
    prestrain: float = 0.035


@dataclass
class RibbonConfig:
    length_km: float = 100000.0  # stretched total length L
    lower_length_km: Optional[float] = None  # null: eq. 2.15
    upper_length_km: Optional[float] = None  # null: eq. 2.16
    # the flat ribbon's width (m), read only by the surface force (environment.solar_pressure): area weights are
    # quadrature weight x width. 1 m is a round illustrative width (of the order popular accounts give for
    # Edwards' ribbon; not taken from a checked source); the pressure per unit mass, P w / (gamma A(s)),
    # scales linearly with it
    width_m: float = 1.0


@dataclass
class StationConfig:
    mass_t: float = 200.0


@dataclass
class CounterweightConfig:
    mass_t: Optional[float] = None  # null: eq. 2.13
    scale: float = 1.0


@dataclass
class ClimberConfig:
    mass_kg: float = 0.0
    position_km: float = 20000.0  # unstretched coordinate from the ground (thesis d_e, eq. 3.6)
    radial_inertia: bool = False  # the thesis omits it (eq. 3.11); a transit always has it
    motion: Motion = Motion.static
    # transit: unstretched coordinates from the ground (like position_km), cruise speed, speed ramps at
    # both ends, departure of the first climber, rest at the end; `count` climbers leave `spacing_h` apart
    start_km: float = 20000.0
    end_km: float = 30000.0
    # a named point instead of start_km / end_km (ground | station | counterweight); compose() writes the
    # coordinate into start_km / end_km, so a stored config always carries the number
    start_at: Optional[Place] = None
    end_at: Optional[Place] = None
    speed_km_h: float = 200.0
    ramp_min: float = 10.0
    depart_h: float = 0.0
    dwell_h: float = 0.0
    count: int = 1
    spacing_h: float = 0.0
    allow_unfinished: bool = False  # true: a trip that ends after sim.duration_h is wanted


@dataclass
class ModelConfig:
    method: Method = Method.assumed_modes
    n_modes: int = 5
    n_elements: int = 200
    n_quad: Optional[int] = None  # Gauss points per segment; null: 2 N + 16
    n_xi: int = 41
    n_linear_modes: int = 6
    upper_basis: UpperBasis = UpperBasis.lowest  # assumed modes only
    basis: Basis = Basis.sine  # assumed modes only: shape-function family of both segments
    dynamics: Dynamics = Dynamics.longitudinal  # planar: in-plane motion with Coriolis (docs/derivation.md 11)
    out_of_plane: bool = False  # planar only: add the out-of-plane (north) field


@dataclass
class SimConfig:
    duration_h: float = 24.0
    output_step_min: float = 2.0
    max_output_mb: float = 1000.0  # refuse a run whose output is estimated larger (sepipe.pipeline.size)
    initial: Initial = Initial.rest
    initial_station_offset_km: float = 0.0
    initial_shape: Shape = Shape.static_load
    initial_along_track_km: float = 0.0  # planar: station offset east, static shape of a point load
    initial_out_of_plane_km: float = 0.0  # planar with model.out_of_plane: station offset north
    solver: str = "DOP853"
    backend: str = "auto"  # auto | scipy | cyrk (compiled DOP853, assumed modes only)
    rtol: float = 1e-9
    atol_m: float = 1e-4
    stress_margin: float = 0.1  # flag a run whose ribbon stress exceeds (1 + margin) E eps0
    # transit: run until the last climber has arrived (and dwelt) plus this many hours; compose() writes the
    # total into duration_h (null: duration_h as given)
    after_arrival_h: Optional[float] = None


@dataclass
class ControlConfig:
    actuator: Actuator = Actuator.none
    law: ControlLaw = ControlLaw.tension
    # dimensionless; null: the gain of fastest first-mode decay, computed per run
    # (sepipe.physics.control.closed_loop.optimal_gain)
    gain: Optional[float] = None
    max_stroke_km: float = 100.0  # travel the actuator has, +- from rest (enforced: the command ramps to 0, AC11)
    max_rate_m_s: float = 20.0  # winch speed it has (enforced: the command is clipped, AC11)
    delay_s: float = 0.0  # mean sensor delay (s), 0 .. 3600: four first-order lags of delay/4 (AC10)
    # first-order lags that make up the sensor's delay, 1 .. 64 (AC10): 4 stands for a transport delay; 1 is a
    # sensor whose only dynamics is one low-pass of time constant delay_s, which keeps the loop passive (AC24)
    sensor_stages: int = 4
    centering_h: float = 24.0  # time constant of the slow return to the rest position


@dataclass
class EnvironmentConfig:
    """Forces beyond the thesis' spherical Earth (sepipe.physics.forces), each off by default."""
    j2: bool = False  # Earth's oblateness, the J2 zonal term (EGM2008 J2 and reference radius)
    moon: bool = False  # the Moon's tide: third-body gravity, exact (sepipe.physics.thirdbody), DE421 positions
    sun: bool = False  # the Sun's tide, the same way
    # the instant of the run's t = 0 (ISO 8601, UTC): fixed, so runs are reproducible; within DE421's span
    epoch: str = "2030-01-01T00:00:00"
    longitude_deg: float = 0.0  # the anchor's longitude east (deg): sets the tides' phases, not their amplitudes
    # sunlight's pressure on the flat ribbon (sepipe.physics.solarpressure): a surface force, per unit area, on
    # ribbon.width_m; flat plate (Montenbruck and Gill 2000, eq. 3.75), 1361 W/m^2 at 1 AU (Kopp and Lean
    # 2011), the Earth's conical shadow; the Sun from the tides' DE421 table (the same epoch and longitude)
    solar_pressure: bool = False
    # the face's normal in the reference state. along_track (default): the face meets the Sun every morning
    # and evening all year (the larger load of the two, and the one with a radial part every day);
    # out_of_plane: lit only through the Sun's declination, nothing at the equinoxes
    srp_face: Face = Face.along_track
    # reflectivities of the face (-), each in [0, 1], their sum <= 1 (the rest is absorbed). A carbon-nanotube
    # ribbon is very black: 0 specular and 0.1 diffuse, a round illustrative value for a dark carbon surface of
    # solar absorptance about 0.9; the force changes by at most a factor 2 over the whole range
    srp_specular: float = 0.0
    srp_diffuse: float = 0.1


@dataclass
class SweepConfig:
    key: Optional[str] = None  # a dotted config key swept by the pipeline
    values: List[Any] = field(default_factory=list)
    # or named members, label -> Hydra overrides (e.g. ascend: [climber.start_at=station, ...]); used when
    # non-empty, instead of key / values
    members: Dict[str, List[str]] = field(default_factory=dict)


@dataclass
class Config:
    name: str = "baseline"
    title: str = ""
    output: Optional[str] = None  # NetCDF path; null: run.nc in Hydra's output directory
    constants: ConstantsConfig = field(default_factory=ConstantsConfig)
    ribbon: RibbonConfig = field(default_factory=RibbonConfig)
    station: StationConfig = field(default_factory=StationConfig)
    counterweight: CounterweightConfig = field(default_factory=CounterweightConfig)
    climber: ClimberConfig = field(default_factory=ClimberConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    control: ControlConfig = field(default_factory=ControlConfig)
    environment: EnvironmentConfig = field(default_factory=EnvironmentConfig)
    sweep: SweepConfig = field(default_factory=SweepConfig)
    # written by validate(): the keys set away from their default that this model does not read
    # (sepipe.pipeline.inert), so a stored config says what was not applied
    ignored: List[str] = field(default_factory=list)


SOLVERS = ("RK45", "DOP853", "Radau", "BDF", "LSODA", "RK23")


def register() -> None:
    """Register the schema as ``base_config`` and the ``sepipe_pid`` and ``sepipe_subdir`` resolvers (idempotent).

    ``sepipe_pid`` makes Hydra's default run/sweep folders unique per process, so two runs started in the
    same second never share a folder.
    """
    ConfigStore.instance().store(name="base_config", node=Config)
    if not OmegaConf.has_resolver("sepipe_pid"):
        OmegaConf.register_new_resolver("sepipe_pid", lambda: str(os.getpid()))
    if not OmegaConf.has_resolver("sepipe_subdir"):
        OmegaConf.register_new_resolver("sepipe_subdir", sweep_subdir)


def sweep_subdir(num, overrides="") -> str:
    """A multirun job's folder: its number and the overrides that differ between jobs (``sepipe-run`` leaves the
    others out of Hydra's ``override_dirname``), e.g. ``1-station.mass_t=100``; no ``/``, at most 120 characters."""
    text = str(overrides or "").replace("/", "_").replace(os.sep, "_")
    name = f"{num}-{text}" if text else str(num)
    return name if len(name) <= 120 else name[:120]


register()
