"""sepipe: longitudinal oscillations of a space-elevator ribbon with a GEO station (thesis reproduction).

Public interface::

    import sepipe
    cfg = sepipe.compose(["constants=thesis", "station.mass_t=200"])
    sepipe.design(cfg); sepipe.modes(cfg); sepipe.simulate(cfg)

Subpackages, imports flowing one way (docs/architecture.md): ``rendering`` -> ``forensics`` ->
``analysis`` -> ``pipeline`` -> ``physics``.
"""
from ._version import __version__
from .pipeline.api import build_model, design, modes, simulate
from .pipeline.compose import compose

__all__ = ["compose", "design", "modes", "simulate", "build_model", "__version__"]
