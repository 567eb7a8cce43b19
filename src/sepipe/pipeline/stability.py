"""Linear modes of a composed case, with an unstable equilibrium reported as bad input naming its keys."""
from __future__ import annotations

import numpy as np
from omegaconf import DictConfig

from ..physics.longitudinal.modal import Modes, linear_modes


def checked_modes(cfg: DictConfig, model, q_eq, n_modes: int | None) -> Modes:
    """:func:`sepipe.physics.longitudinal.modal.linear_modes`; an unstable equilibrium (omega^2 <= 0) is a ValueError that
    names the keys that make it so (a ribbon barely longer than the GEO altitude, a very heavy station)."""
    try:
        return linear_modes(model, q_eq, n_modes)
    except np.linalg.LinAlgError as exc:  # a mass matrix not positive definite: model.n_modes=200 with legendre
        from .diagnosis import explain

        named = explain(cfg, exc)
        raise (named or exc) from exc
    except RuntimeError as exc:
        if "unstable" not in str(exc):
            raise
        from .diagnosis import explain

        named = explain(cfg, exc)  # the key changed from the case that makes it so
        if named is not None:
            raise named from exc
        raise ValueError(f"ribbon.length_km: the equilibrium of a {cfg.ribbon.length_km:g} km ribbon with a "
                         f"{cfg.station.mass_t:g} t station (station.mass_t) and counterweight.scale = "
                         f"{cfg.counterweight.scale:g} is unstable ({exc}); lengthen the ribbon or lighten the "
                         "station") from exc
