"""The Moon's and the Sun's geocentric positions for a run, from JPL's DE421 (skyfield, skyfield-data).

:func:`tide_block` turns the ``environment`` keys into the third-body block of the force field
(:func:`sepipe.physics.thirdbody.pack`): geometric geocentric positions of the Moon and the Sun in the true
equator and equinox of date (m), one row every :data:`STEP_S` from one step before the run's start to two after
its end, and the angle of the frame's x axis (the anchor's meridian, ``environment.longitude_deg`` east) from
that frame's x axis at the epoch, Greenwich apparent sidereal time plus the longitude. The frame then turns at
the model's own spin rate Omega (``constants.day_h``; the ``earth`` preset's sidereal day is the real one).

DE421 (Folkner, Williams and Boggs 2008) spans 1899-07-29 to 2053-10-09; skyfield-data ships it, so no
download happens. Its time scale is skyfield's built-in one (UT1 - UTC and leap seconds up to its release).
"""
from __future__ import annotations

import datetime as _dt
import functools
import math
import warnings

import numpy as np

from ..physics import thirdbody

STEP_S = 3600.0  # table step (s): the 4-point interpolation's error is below 1e-9 of the tide (tests)
EPHEMERIS = "de421.bsp"


@functools.lru_cache(maxsize=1)
def _load():
    import skyfield_data
    from skyfield.api import Loader

    with warnings.catch_warnings():  # skyfield-data's expiry notice concerns its Earth-orientation file only
        warnings.simplefilter("ignore")
        path = skyfield_data.get_skyfield_data_path()
    loader = Loader(path, verbose=False)
    return loader(EPHEMERIS), loader.timescale(builtin=True)


def span() -> tuple[_dt.datetime, _dt.datetime]:
    """First and last instant (UTC) the ephemeris covers."""
    eph, ts = _load()
    seg = eph.spk.segments[0]
    a, b = ts.tdb_jd(seg.start_jd), ts.tdb_jd(seg.end_jd)
    return a.utc_datetime(), b.utc_datetime()


def parse_epoch(text: str) -> _dt.datetime:
    """An ISO 8601 date and time, UTC (``Z`` or no zone; another zone is converted). Raises ValueError."""
    t = _dt.datetime.fromisoformat(str(text).replace("Z", "+00:00"))
    if t.tzinfo is None:
        t = t.replace(tzinfo=_dt.timezone.utc)
    return t.astimezone(_dt.timezone.utc)


def epoch_error(text: str, duration_s: float) -> str | None:
    """Why ``environment.epoch`` cannot be used for a run of ``duration_s`` (one line), or None."""
    try:
        t = parse_epoch(text)
    except (TypeError, ValueError):
        return f"environment.epoch: must be an ISO 8601 date and time, e.g. 2030-01-01T00:00:00 (got {text!r})"
    lo, hi = span()
    end = t + _dt.timedelta(seconds=float(duration_s) + 2 * STEP_S)
    if t - _dt.timedelta(seconds=STEP_S) < lo or end > hi:
        return (f"environment.epoch: the run ({t:%Y-%m-%dT%H:%M:%S} plus sim.duration_h) must lie within the "
                f"ephemeris DE421's span {lo:%Y-%m-%d} .. {hi:%Y-%m-%d} (got {text})")
    return None


def positions(epoch: str, t_s) -> tuple[np.ndarray, np.ndarray]:
    """Geocentric geometric positions (3, n) (m) of the Moon and the Sun in the true equator and equinox of
    date, at ``t_s`` seconds after ``epoch``."""
    from skyfield import framelib

    eph, ts = _load()
    t0 = parse_epoch(epoch)
    t = ts.from_datetime(t0)
    times = ts.tt_jd(t.tt + np.asarray(t_s, dtype=float) / 86400.0)
    earth = eph["earth"]
    frame = framelib.true_equator_and_equinox_of_date
    moon = (eph["moon"] - earth).at(times).frame_xyz(frame).m
    sun = (eph["sun"] - earth).at(times).frame_xyz(frame).m
    return np.atleast_2d(moon.T).T, np.atleast_2d(sun.T).T


def sidereal_angle(epoch: str) -> float:
    """Greenwich apparent sidereal time at ``epoch`` (rad)."""
    _, ts = _load()
    return float(ts.from_datetime(parse_epoch(epoch)).gast) * math.pi / 12.0


def tide_block(epoch: str, longitude_deg: float, duration_s: float, moon: bool, sun: bool) -> np.ndarray:
    """The third-body block of the force field for a run of ``duration_s`` from ``epoch``."""
    n = int(math.ceil(duration_s / STEP_S)) + 4
    t_s = -STEP_S + STEP_S * np.arange(n)
    xm, xs = positions(epoch, t_s)
    theta0 = sidereal_angle(epoch) + math.radians(longitude_deg)
    table = np.vstack([xm, xs]).T
    return thirdbody.pack(thirdbody.GM_MOON if moon else 0.0, thirdbody.GM_SUN if sun else 0.0, theta0,
                          -STEP_S, STEP_S, table)
