"""sepipe: longitudinal oscillations of a space-elevator ribbon with a GEO station (thesis reproduction).

Public interface::

    import sepipe
    cfg = sepipe.compose(["constants=thesis", "station.mass_t=200"])
    sepipe.design(cfg); sepipe.modes(cfg); sepipe.simulate(cfg)
"""
__version__ = "0.1.0"

from .api import build_model, design, modes, simulate  # noqa: E402
from .config import compose  # noqa: E402

__all__ = ["compose", "design", "modes", "simulate", "build_model", "__version__"]
