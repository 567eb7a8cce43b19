"""Hydra structured configuration: schema, composition and value checks.

The dataclasses below are registered in Hydra's ConfigStore as ``base_config``; ``conf/config.yaml`` starts
from it, so Hydra itself rejects unknown keys and wrong types. :func:`validate` checks value ranges before
any computation and raises ``ValueError`` naming the key. Units are in the key names (thesis units).
"""
from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any, List, Optional

from hydra import compose as _hydra_compose
from hydra import initialize_config_dir
from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf


class Method(str, Enum):
    assumed_modes = "assumed_modes"
    fem = "fem"


class UpperBasis(str, Enum):
    lowest = "lowest"  # phi_j, j = 1..N on the upper ribbon (the derivation)
    printed_index = "printed_index"  # j = N+1..2N, section 3.3 read literally (reproduces the thesis)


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
    radial_inertia: bool = False  # the thesis omits it (eq. 3.11)


@dataclass
class ModelConfig:
    method: Method = Method.assumed_modes
    n_modes: int = 5
    n_elements: int = 200
    n_quad: Optional[int] = None  # Gauss points per segment; null: 2 N + 16
    n_xi: int = 41
    n_linear_modes: int = 6
    upper_basis: UpperBasis = UpperBasis.lowest  # assumed modes only


@dataclass
class SimConfig:
    duration_h: float = 24.0
    output_step_min: float = 2.0
    initial: Initial = Initial.rest
    initial_station_offset_km: float = 0.0
    initial_shape: Shape = Shape.static_load
    solver: str = "DOP853"
    backend: str = "auto"  # auto | scipy | cyrk (compiled DOP853, assumed modes only)
    rtol: float = 1e-9
    atol_m: float = 1e-4


@dataclass
class SweepConfig:
    key: Optional[str] = None  # a dotted config key swept by the pipeline
    values: List[Any] = field(default_factory=list)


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
    sweep: SweepConfig = field(default_factory=SweepConfig)


SOLVERS = ("RK45", "DOP853", "Radau", "BDF", "LSODA", "RK23")


def register() -> None:
    """Register the schema as ``base_config`` and the ``sepipe_pid`` resolver (idempotent).

    ``sepipe_pid`` makes Hydra's default run/sweep folders unique per process, so two runs started in the
    same second never share a folder.
    """
    ConfigStore.instance().store(name="base_config", node=Config)
    if not OmegaConf.has_resolver("sepipe_pid"):
        OmegaConf.register_new_resolver("sepipe_pid", lambda: str(os.getpid()))


register()


def conf_dir() -> Path:
    """The ``conf/`` directory: $SEPIPE_CONF_DIR, else the repository's own (editable install)."""
    env = os.environ.get("SEPIPE_CONF_DIR")
    path = Path(env) if env else Path(__file__).resolve().parents[2] / "conf"
    if not (path / "config.yaml").is_file():
        raise FileNotFoundError(f"sepipe: no conf/config.yaml at {path}; install the repository editable "
                                "(make setup) or set SEPIPE_CONF_DIR to its conf/ folder")
    return path


def compose(overrides: list[str] | None = None, config_name: str = "config") -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, e.g. ``["constants=thesis", "station.mass_t=50"]``.

    Raises ValueError (naming the key) on out-of-range values; Hydra raises on unknown keys and types.
    """
    with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
        cfg = _hydra_compose(config_name=config_name, overrides=list(overrides or []))
    validate(cfg)
    return cfg


def _check(key: str, value, lo=None, hi=None, lo_open=False):
    from .params import check_range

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
    from .integrate import BACKENDS, CYRK_NEEDS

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
    from .params_config import geometry_checks

    geometry_checks(cfg)


def to_yaml(cfg: DictConfig) -> str:
    """The resolved config as YAML (what every NetCDF stores)."""
    return OmegaConf.to_yaml(cfg, resolve=True)


def config_hash(cfg: DictConfig) -> str:
    """Short SHA-256 of the resolved config, excluding the output path."""
    c = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    c.pop("output", None)
    text = OmegaConf.to_yaml(OmegaConf.create(c))
    return hashlib.sha256(text.encode()).hexdigest()[:16]
