"""Compose a case from ``conf/`` with Hydra overrides, validate it, and fingerprint it (YAML, hash)."""
from __future__ import annotations

import copy
import functools
import hashlib
import os
import re
from pathlib import Path

from hydra import compose as _hydra_compose
from hydra import initialize_config_dir
from hydra.errors import ConfigCompositionException, HydraException, MissingConfigException, OverrideParseException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import ConfigAttributeError, ConfigKeyError, OmegaConfBaseException

from . import inert, schema  # noqa: F401  (schema: registers the schema in Hydra's ConfigStore)
from .validation import validate


def conf_dir() -> Path:
    """The ``conf/`` directory: $SEPIPE_CONF_DIR, else the repository's own (editable install)."""
    env = os.environ.get("SEPIPE_CONF_DIR")
    path = Path(env) if env else Path(__file__).resolve().parents[3] / "conf"
    if not (path / "config.yaml").is_file():
        raise FileNotFoundError(f"sepipe: no conf/config.yaml at {path}; install the repository editable "
                                "(make setup) or set SEPIPE_CONF_DIR to its conf/ folder")
    return path


class ConfigError(ConfigCompositionException, ValueError):
    """A bad override, in one line naming the key (the error of Hydra or OmegaConf is its ``__cause__``).

    Both a ``ValueError`` (like the range checks) and Hydra's ``ConfigCompositionException``."""


def _first_line(exc: BaseException) -> str:
    text = str(getattr(exc, "msg", None) or exc).strip().splitlines()
    return text[0].strip() if text else ""


def explain(exc: BaseException) -> str:
    """One line saying why Hydra or OmegaConf refused an override, naming the key.

    Hydra wraps the reason (``Error merging override ...``, ``Could not override ...``) around OmegaConf's error,
    which names the key: the chain is unwrapped to the first error that has one.
    """
    e = exc
    seen = set()
    while e is not None and id(e) not in seen:
        seen.add(id(e))
        key = getattr(e, "full_key", None)
        if isinstance(e, ConfigError):
            return _first_line(e)
        if key and isinstance(e, (ConfigAttributeError, ConfigKeyError)):
            parent = getattr(e, "parent_node", None)
            keys = [str(k) for k in (parent.keys() if hasattr(parent, "keys") else []) if k != "hydra"]
            where = key.rsplit(".", 1)[0] if "." in key else "the config"
            listed = ", ".join(keys[:12]) + (", ..." if len(keys) > 12 else "")
            return f"{key}: no such key" + (f"; {where} has {listed}" if keys else "")
        if key:
            return f"{key}: {_first_line(e)}"
        if isinstance(e, MissingConfigException) and getattr(e, "missing_cfg_file", None):
            group, _, name = str(e.missing_cfg_file).rpartition("/")
            options = getattr(e, "options", None)
            if group and options:
                return f"{group}: no option {name!r}; one of {', '.join(map(str, options))}"
            return _first_line(e)
        if isinstance(e, OverrideParseException):
            inner = e.__cause__ or e.__context__
            why = _first_line(inner) if inner is not None else ""
            return f"{_first_line(e)}{f' ({why})' if why else ''}; an override is key=value, e.g. station.mass_t=50"
        e = e.__cause__ or e.__context__
    return _first_line(exc) or type(exc).__name__


def compose(overrides: list[str] | None = None, config_name: str = "config", strict: bool = False) -> DictConfig:
    """Compose ``conf/config.yaml`` with Hydra overrides, e.g. ``["constants=thesis", "station.mass_t=50"]``.

    :func:`~sepipe.pipeline.validation.validate` writes the derived settings (``climber.start_at`` / ``end_at``,
    ``sim.after_arrival_h``) into the config first. Raises ValueError (naming the key) on out-of-range values,
    :class:`ConfigError` (a ValueError, one line naming the key) on unknown keys, types and options, and
    TypeError if ``overrides`` is not a list of strings. ``strict`` (``sepipe-run``): an override of a key the chosen
    model does not read is a :class:`ConfigError` (:mod:`sepipe.pipeline.inert`); by default it is only recorded
    in the config's ``ignored`` list, as one from a preset or case file is (the DAG's and the analyses' overrides
    apply to every case they compose).
    """
    if isinstance(overrides, (str, bytes)):
        raise TypeError(f"compose: pass a list of overrides, e.g. compose([{overrides!r}]), not a string")
    overrides = list(overrides or [])
    bad = [o for o in overrides if not isinstance(o, str)]
    if bad:
        raise TypeError(f"compose: every override is a string key=value, e.g. 'station.mass_t=50' (got {bad[0]!r})")
    check_added_keys(overrides)
    cfg = _with_values(overrides, config_name)
    if cfg is None:  # anything but group choices and plain key=value overrides: Hydra composes all of it
        try:
            cfg = _hydra(config_name, tuple(overrides))
        except (HydraException, OmegaConfBaseException) as exc:
            raise ConfigError(explain(exc)) from exc
    try:
        validate(cfg, linear=True)  # a run's own checks (a controlled FEM ribbon) follow in simulate / sepipe-run
    except OmegaConfBaseException as exc:  # e.g. a section deleted with ~station
        raise ConfigError(explain(exc)) from exc
    asked = inert.explicit(overrides, inert.inert(cfg)) if strict else None
    if asked is not None:  # asked for by name and never read: refused (a preset's or case's is only recorded)
        raise ConfigError(f"{asked[0]}: {asked[1]}; remove it or change the model")
    return cfg


@functools.lru_cache(maxsize=1)
def _schema() -> DictConfig:
    return OmegaConf.structured(schema.Config)


def _unknown_key(key: str) -> str | None:
    """None if ``key`` (dotted) is a key of the schema or lies inside one of its free-form dicts
    (``sweep.members``); else the one-line error naming it and what its section has."""
    node, path = _schema(), []
    for part in key.split("."):
        if OmegaConf.get_type(node) is dict:  # a Dict[str, ...] of the schema: any key
            return None
        if not isinstance(node, DictConfig) or part not in node:
            where = ".".join(path) or "the config"
            keys = [str(k) for k in node.keys()] if isinstance(node, DictConfig) else []
            listed = ", ".join(keys[:12]) + (", ..." if len(keys) > 12 else "")
            return (f"{key}: no such key" + (f"; {where} has {listed}" if keys else f"; {where} is a value")
                    + " (+ and ++ cannot add keys: sepipe reads only the schema's)")
        node, path = node[part], [*path, part]
    return None


def check_added_keys(overrides: list[str]) -> None:
    """``+key=value`` / ``++key=value`` of a key the schema does not have: :class:`ConfigError` naming it.

    Hydra adds such keys even to a structured config, and nothing would read them: a typo (``+staton.mass_t``)
    would pass silently. ``hydra.*`` keys and config groups (``+case=...``) are Hydra's to judge.
    """
    from hydra.core.override_parser.overrides_parser import OverridesParser

    added = [o for o in overrides if o.lstrip().startswith("+")]
    if not added:
        return
    try:
        parsed = OverridesParser.create().parse_overrides(added)
    except HydraException:  # a syntax error: Hydra's own message, from the composition
        return
    groups = {p.name for p in conf_dir().iterdir() if p.is_dir()}
    for ov in parsed:
        key = ov.key_or_group
        if key.split(".", 1)[0] in groups | {"hydra"} or ov.package is not None:
            continue
        why = _unknown_key(key)
        if why:
            raise ConfigError(why)


def _hydra(config_name: str, overrides: tuple[str, ...]) -> DictConfig:
    """Hydra's composition of ``conf/<config_name>.yaml`` with ``overrides`` (not validated).

    Also inside a running Hydra app (``sepipe-run``'s task composes the case as shipped to name a bad key,
    :mod:`sepipe.pipeline.diagnosis`): the app's Hydra state is set aside and put back."""
    from hydra.core.global_hydra import GlobalHydra
    from hydra.initialize import get_gh_backup, restore_gh_from_backup

    app = get_gh_backup() if GlobalHydra.instance().is_initialized() else None
    if app is not None:
        GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
            return _hydra_compose(config_name=config_name, overrides=list(overrides))
    finally:
        if app is not None:
            restore_gh_from_backup(app)


@functools.lru_cache(maxsize=64)
def _groups_only(config_name: str, groups: tuple[str, ...], conf_stamp: tuple) -> DictConfig:
    """:func:`_hydra` with only the group choices, cached per state of the conf/ files (``conf_stamp``)."""
    return _hydra(config_name, groups)


_PLAIN_VALUE = re.compile(r"[A-Za-z_][\w.]*=")  # key.path=value: no +, ~, @package, not a group choice


def _with_values(overrides: list[str], config_name: str) -> DictConfig | None:
    """The composition of ``overrides`` from a cached composition of their group choices (``case=...``,
    ``constants=...``) with their ``key=value`` overrides applied as Hydra applies them, in order, after the
    defaults: the same config as :func:`_hydra` (a sweep composes each member with the same group choices;
    Hydra's composition takes 0.15-0.3 s, the overrides about 1 ms). None (compose with Hydra) if an override is
    anything else or Hydra refuses one, so that its own error is raised."""
    from hydra._internal.config_loader_impl import ConfigLoaderImpl
    from hydra.core.override_parser.overrides_parser import OverridesParser

    conf = conf_dir()
    groups = {p.name for p in conf.iterdir() if p.is_dir()} | {"hydra"}
    choices, values = [], []
    for o in overrides:
        if not _PLAIN_VALUE.match(o):
            return None
        (choices if o.split("=", 1)[0].split(".", 1)[0] in groups else values).append(o)
    if any("." in o.split("=", 1)[0] for o in choices):
        return None
    stamp = tuple(sorted((str(p), p.stat().st_mtime_ns, p.stat().st_size) for p in conf.rglob("*.yaml")))
    try:
        parsed = OverridesParser.create().parse_overrides(values)
        if any(o.is_sweep_override() for o in parsed):
            return None
        cfg = copy.deepcopy(_groups_only(config_name, tuple(choices), stamp))
        ConfigLoaderImpl._apply_overrides_to_config(parsed, cfg)
    except (HydraException, OmegaConfBaseException):
        return None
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
