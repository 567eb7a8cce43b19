"""Command line ``sepipe-run`` (a Hydra app); ``sepipe-collect`` is :func:`sepipe.analysis.catalog.main`.

``sepipe-run`` composes and validates every requested run (all combinations of a ``-m`` sweep) before Hydra
starts, so a bad value exits with status 2, one line naming the key, and no output file.
"""
from __future__ import annotations

import itertools
import sys
from pathlib import Path

import hydra
from hydra._internal.utils import get_args_parser
from hydra.core.hydra_config import HydraConfig
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException
from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from .compose import compose, conf_dir
from .runner import run_one
from .validation import validate


def one_line(exc: BaseException) -> str:
    """A one-line message naming the offending key, from Hydra, OmegaConf or our own ValueError."""
    e = exc
    while e is not None:
        key = getattr(e, "full_key", None)
        if key:
            msg = str(getattr(e, "msg", "") or e).strip().splitlines()[0]
            return f"{key}: {msg}"
        e = e.__cause__ or e.__context__
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def expand(overrides: list[str]) -> list[list[str]]:
    """Every combination of a sweep (``key=a,b`` or ``range()``), ``hydra.*`` overrides dropped."""
    parsed = OverridesParser.create().parse_overrides(
        [o for o in overrides if not o.lstrip("+~").startswith("hydra")])
    choices = []
    for ov in parsed:
        if ov.is_sweep_override():
            choices.append([f"{ov.get_key_element()}={v}" for v in ov.sweep_string_iterator()])
        else:
            choices.append([ov.input_line])
    return [list(c) for c in itertools.product(*choices)]


BAD_INPUT = (ValueError, HydraException, OmegaConfBaseException)


def prevalidate(argv: list[str]) -> None:
    """Compose and validate every run before any computation; raises on the first bad one.

    The command line is parsed by Hydra's own argument parser, so ``-cn``/``--config-name`` and the other
    flags are understood as Hydra understands them.
    """
    args = get_args_parser().parse_args(argv)
    combos = expand(list(args.overrides))
    for combo in combos:
        cfg = compose(combo, config_name=args.config_name or "config")
        if len(combos) > 1 and cfg.output is not None:
            raise ValueError("output: must be null in a sweep (each job writes run.nc in its own directory)")


@hydra.main(config_path=str(conf_dir()), config_name="config", version_base="1.3")
def _task(cfg: DictConfig) -> None:
    try:
        validate(cfg)
        out = cfg.output or Path(HydraConfig.get().runtime.output_dir) / "run.nc"
        path = run_one(cfg, out)
    except BAD_INPUT as exc:  # found only once the model is built (an unstable equilibrium): same one line
        print(f"sepipe-run: error: {one_line(exc)}", file=sys.stderr)
        sys.exit(2)
    print(path)


def run() -> None:
    """``sepipe-run [overrides]``: one run, or a sweep with ``-m``."""
    argv = sys.argv[1:]
    if not any(a in ("-h", "--help", "--hydra-help", "--cfg", "-c", "--info", "-i") or a.startswith("--cfg")
               for a in argv):
        try:
            prevalidate(argv)
        except BAD_INPUT as exc:  # one clear line, exit 2, nothing written
            print(f"sepipe-run: error: {one_line(exc)}", file=sys.stderr)
            sys.exit(2)
    _task()
