"""sepipe: longitudinal oscillations of a space-elevator ribbon with a GEO station (thesis reproduction).

Public interface::

    import sepipe
    cfg = sepipe.compose(["constants=thesis", "station.mass_t=200"])
    sepipe.design(cfg); sepipe.modes(cfg); sepipe.simulate(cfg)

Subpackages, imports flowing one way (docs/architecture.md): ``rendering`` -> ``forensics`` ->
``analysis`` -> ``pipeline`` -> ``physics``.
"""
import os as _os

from ._version import __version__

if _os.environ.get("SEPIPE_SNAKEMAKE"):  # a DAG job: end with the Snakemake that started it (pipeline.jobguard)
    from .pipeline import jobguard as _jobguard

    _jobguard.start_from_environment()

__all__ = ["compose", "design", "modes", "simulate", "build_model", "__version__"]


def __getattr__(name):
    """The public functions, imported on first use: ``import sepipe`` stays light, so that ``sepipe-run``
    handles an interrupt from its first few milliseconds (issue 13)."""
    if name in ("build_model", "design", "modes", "simulate"):
        from .pipeline import api

        return getattr(api, name)
    if name == "compose":
        from .pipeline.compose import compose

        return compose
    raise AttributeError(f"module 'sepipe' has no attribute {name!r}")
