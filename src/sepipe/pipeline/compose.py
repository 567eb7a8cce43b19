"""Compose a case from ``conf/`` with Hydra overrides, validate it, and fingerprint it (YAML, hash)."""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

from hydra import compose as _hydra_compose
from hydra import initialize_config_dir
from omegaconf import DictConfig, OmegaConf

from . import schema  # noqa: F401  (registers the schema in Hydra's ConfigStore)
from .validation import validate


def conf_dir() -> Path:
    """The ``conf/`` directory: $SEPIPE_CONF_DIR, else the repository's own (editable install)."""
    env = os.environ.get("SEPIPE_CONF_DIR")
    path = Path(env) if env else Path(__file__).resolve().parents[3] / "conf"
    if not (path / "config.yaml").is_file():
        raise FileNotFoundError(f"sepipe: no conf/config.yaml at {path}; install the repository editable "
                                "(make setup) or set SEPIPE_CONF_DIR to its conf/ folder")
    return path


def compose(overrides: list[str] | None = None, config_name: str = "config") -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, e.g. ``["constants=thesis", "station.mass_t=50"]``.

    :func:`~sepipe.pipeline.validation.validate` writes the derived settings (``climber.start_at`` / ``end_at``,
    ``sim.after_arrival_h``) into the config first. Raises ValueError (naming the key) on out-of-range values;
    Hydra raises on unknown keys and types.
    """
    with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
        cfg = _hydra_compose(config_name=config_name, overrides=list(overrides or []))
    validate(cfg)
    return cfg


def to_yaml(cfg: DictConfig) -> str:
    """The resolved config as YAML (what every NetCDF stores)."""
    return OmegaConf.to_yaml(cfg, resolve=True)


def config_hash(cfg: DictConfig) -> str:
    """Short SHA-256 of the resolved config, excluding the output path."""
    c = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    c.pop("output", None)
    text = OmegaConf.to_yaml(OmegaConf.create(c))
    return hashlib.sha256(text.encode()).hexdigest()[:16]
