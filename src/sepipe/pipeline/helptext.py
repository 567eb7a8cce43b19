"""``sepipe-run --help``: the config groups and their options, the main keys with units, defaults and allowed
ranges, and three examples (issue 25, item 8). Hydra's own help is ``--hydra-help``.

The ranges are data (:data:`KEYS`), checked against :mod:`sepipe.pipeline.validation` by tests/test_help.py
(a value at each closed bound is accepted, one beyond it refused), so the help cannot drift from the checks.
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

from omegaconf import OmegaConf


@dataclass(frozen=True)
class Key:
    key: str
    unit: str  # "" for a pure number or a choice
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    note: str = ""  # the range in words when it is not [lo, hi], or the choices


KEYS = (
    Key("station.mass_t", "t", 0.0, 1e5),
    Key("counterweight.mass_t", "t", 0.0, 1e5, note="null: eq. 2.13"),
    Key("counterweight.scale", "", 0.0, 10.0, lo_open=True),
    Key("ribbon.length_km", "km", note="above the GEO altitude, up to 1e6"),
    Key("climber.mass_kg", "kg", 0.0, None),
    Key("climber.position_km", "km", note="on the unstretched ribbon, 0 < d < L0"),
    Key("climber.motion", "", note="static | transit"),
    Key("model.method", "", note="assumed_modes | fem"),
    Key("model.n_modes", "", 1, 200),
    Key("model.n_elements", "", 2, 100000),
    Key("model.basis", "", note="sine | legendre | legendre_log"),
    Key("model.dynamics", "", note="longitudinal | planar"),
    Key("sim.duration_h", "h", 0.0, 24.0 * 365, lo_open=True),
    Key("sim.output_step_min", "min", note="> 0, divides sim.duration_h * 60"),
    Key("sim.max_output_mb", "MB", 0.0, None, lo_open=True),
    Key("sim.initial", "", note="rest | equilibrium"),
    Key("sim.initial_station_offset_km", "km", -1000.0, 1000.0),
    Key("sim.rtol", "", 1e-14, 1e-2),
    Key("control.actuator", "", note="none | anchor | counterweight"),
)

EXAMPLES = (
    ("one run of the thesis' numbers, a 50 t station", "sepipe-run constants=thesis station.mass_t=50 output=run.nc"),
    ("a sweep, one folder per run", "sepipe-run -m station.mass_t=50,100,200 hydra.sweep.dir=sweeps/ms"),
    ("print the composed config of a case, run nothing", "sepipe-run --cfg job case=counterweight_mass"),
)


def _range(k: Key) -> str:
    if k.note and k.lo is None:
        return k.note
    lo = "" if k.lo is None else f"{k.lo:g}"
    hi = "inf" if k.hi is None else f"{k.hi:g}"
    text = f"{'(' if k.lo_open else '['}{lo}, {hi}{')' if k.hi is None else ']'}"
    return f"{text}; {k.note}" if k.note else text


def _default(cfg, key: str) -> str:
    v = OmegaConf.select(cfg, key)
    v = getattr(v, "value", v)
    return "null" if v is None else f"{v:g}" if isinstance(v, float) else str(v)


def text() -> str:
    """The help, from conf/ (the groups' options) and the composed default config (the defaults)."""
    from .compose import compose, conf_dir

    conf = conf_dir()
    cfg = compose([])
    lines = ["sepipe-run: one run (or a sweep with -m) of the space-elevator ribbon model; writes a NetCDF.",
             "", "usage: sepipe-run [-m] [--cfg job] [key=value ...]", "", "config groups (group=option):"]
    for group in sorted(p.name for p in conf.iterdir() if p.is_dir()):
        options = sorted(p.stem for p in (conf / group).glob("*.yaml"))
        if options:
            lines += textwrap.wrap(", ".join(options), 110, initial_indent=f"  {group}: ",
                                   subsequent_indent=" " * (len(group) + 4))
    lines += ["", "main keys (key=value; default, allowed values):"]
    width = max(len(k.key) + len(k.unit) for k in KEYS) + 4
    for k in KEYS:
        name = f"{k.key} ({k.unit})" if k.unit else k.key
        lines.append(f"  {name:<{width}} default {_default(cfg, k.key)}; {_range(k)}")
    lines += [f"  {'output':<{width}} default null (run.nc in Hydra's run folder); a .nc file in an existing folder",
              "", "examples:"]
    for what, cmd in EXAMPLES:
        lines += [f"  {cmd}", f"      {what}"]
    lines += ["", "Every key: sepipe-run --cfg job; the README's 'Configuration'. Bad input: one line naming the key,",
              "exit 2. Hydra's own help: sepipe-run --hydra-help."]
    return "\n".join(lines)
