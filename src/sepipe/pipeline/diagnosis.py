"""Which key made a run impossible: a case with no static equilibrium, an unstable one, or an integration that
fails, reported as bad input (a ValueError) naming the key, not the numerical error of the solver.

The candidates are the keys (the physical ones of :data:`KEYS` first) whose value differs from the case as shipped (the
``case`` and ``constants`` preset the config names, composed without overrides). Each is put back to the case's
value alone: a key whose own value breaks the equilibrium is the one named, with the limit where the
equilibrium stops being stable or found (searched between the two values, :func:`_limit`). An integration
that fails about a sound equilibrium names every changed key (which one is not known without integrating
again).
"""
from __future__ import annotations

import copy
import math
import time

import numpy as np
from omegaconf import DictConfig, OmegaConf

KEYS = ("constants.earth_radius_km", "constants.mu_km3_s2", "constants.day_h", "constants.geo_radius_km",
        "constants.gravity_m_s2", "constants.char_height_km", "constants.area_max_mm2",
        "constants.youngs_modulus_gpa", "constants.prestrain", "ribbon.length_km", "ribbon.lower_length_km",
        "ribbon.upper_length_km", "station.mass_t", "counterweight.mass_t", "counterweight.scale",
        "climber.mass_kg", "climber.position_km")
IGNORED = ("name", "title", "output", "sweep", "ignored", "constants.name")  # not inputs of the physics
SEARCH_STEPS = 10  # bisections of the limit: a factor 2^(-10) of the interval (in log where both are > 0)
SLOW_CHECK_S = 1.0  # a model this slow to check gets no limit search


def reference(cfg: DictConfig) -> DictConfig | None:
    """The case as shipped: ``case=<cfg.name>`` and ``constants=<cfg.constants.name>``, no override (None if
    the names are not files of conf/)."""
    from .compose import compose

    try:
        return compose([f"case={cfg.name}", f"constants={cfg.constants.name}"])
    except (ValueError, TypeError):
        return None


def _leaves(node, prefix="") -> list[str]:
    out = []
    for k in node.keys():
        key = f"{prefix}{k}"
        if key in IGNORED:
            continue
        v = node._get_node(k)
        out += _leaves(v, f"{key}.") if isinstance(v, DictConfig) else [key]
    return out


def changed(cfg: DictConfig, ref: DictConfig) -> list[tuple[str, object, object]]:
    """(key, value, the case's value) of every key that differs: those of :data:`KEYS` (the physical ones)
    first, then the others (``model.*``, ``sim.*``, ...), in the config's order."""
    keys = [*KEYS, *(k for k in _leaves(cfg) if k not in KEYS)]
    out = []
    for key in keys:
        value, was = OmegaConf.select(cfg, key), OmegaConf.select(ref, key)
        if value != was:
            out.append((key, getattr(value, "value", value), getattr(was, "value", was)))
    return out


def _with(cfg: DictConfig, key: str, value) -> DictConfig:
    c = copy.deepcopy(cfg)
    OmegaConf.update(c, key, value, merge=False)
    return c


def statics_fail(cfg: DictConfig) -> str | None:
    """None if the static equilibrium of ``cfg`` is found and stable, else why not (one line)."""
    from ..physics.longitudinal.modal import linear_modes
    from ..physics.longitudinal.statics import solve_equilibrium
    from .build import build_model
    from .validation import validate

    try:
        with np.errstate(all="ignore"):
            validate(cfg)
            model = build_model(cfg)
            eq = solve_equilibrium(model)
            linear_modes(model, eq.q, 1)
    except (RuntimeError, ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        text = str(exc).strip().splitlines()
        return text[0] if text else type(exc).__name__
    return None


def _limit(cfg: DictConfig, key: str, bad: float, good: float) -> float | None:
    """The value between ``good`` (the case's, sound) and ``bad`` where the statics stop being sound (an integer
    key, ``model.n_modes``, is bisected over the integers: the schema refuses a float there)."""
    if isinstance(bad, int) and isinstance(good, int):
        while abs(bad - good) > 1:
            mid = (bad + good) // 2
            if statics_fail(_with(cfg, key, mid)) is None:
                good = mid
            else:
                bad = mid
        return float(good)
    if good == 0.0 and bad != 0.0:  # from 0: first the decade below ``bad`` that is sound
        lo = bad
        for _ in range(12):
            lo /= 10.0
            if statics_fail(_with(cfg, key, lo)) is None:
                good = lo
                break
        else:
            return None
    log = good > 0.0 and bad > 0.0
    a, b = (math.log(good), math.log(bad)) if log else (good, bad)
    for _ in range(SEARCH_STEPS):
        mid = 0.5 * (a + b)
        if statics_fail(_with(cfg, key, math.exp(mid) if log else mid)) is None:
            a = mid
        else:
            b = mid
    return math.exp(a) if log else a


def _fmt(value) -> str:
    if value is None:
        return "null"
    return f"{value:g}" if isinstance(value, float) else str(value)


def explain(cfg: DictConfig, exc: BaseException) -> ValueError | None:
    """The bad-input error for a run of ``cfg`` that failed with ``exc`` (a solver's RuntimeError), or None
    when no key differs from the case as shipped (then it is not the input's doing)."""
    ref = reference(cfg)
    if ref is None:
        return None
    diffs = changed(cfg, ref)
    if not diffs:
        return None
    why = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    own = statics_fail(cfg)  # the first check also pays for imports and compiled kernels: not timed
    if own is not None:  # the statics fail: find the key whose own value makes them fail
        for key, value, was in diffs:
            start = time.monotonic()
            if statics_fail(_with(cfg, key, was)) is not None:
                continue
            slow = time.monotonic() - start > SLOW_CHECK_S
            text = f"{key}: no stable static equilibrium with {key} = {_fmt(value)} ({own})"
            numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (value, was))
            integer = all(isinstance(v, int) for v in (value, was))
            limit = None if slow or not numeric else _limit(cfg, key, *((value, was) if integer else
                                                                         (float(value), float(was))))
            if limit is not None:
                side = "at most" if value > was else "at least"
                text += (f"; {side} {limit:.0f}" if integer else f"; {side} about {limit:.2g}") + \
                    " with the other keys as given"
            return ValueError(f"{text} (the case has {_fmt(was)})")
    listed = ", ".join(f"{k} = {_fmt(v)}" for k, v, _ in diffs)
    what = own or why
    return ValueError(f"{diffs[0][0]}: no run is possible with {listed} ({what}); the case has "
                      f"{', '.join(f'{k} = {_fmt(w)}' for k, _, w in diffs)}")
