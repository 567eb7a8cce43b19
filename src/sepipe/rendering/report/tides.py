"""Report section "The Moon's and the Sun's tides" of ``report/STUDIES.md`` (issue 22): :func:`tides_markdown`.

Inputs: the taper and detuning tables of rule compute_tides (:mod:`sepipe.analysis.tide_study`), the month
run's metrics and figure paths relative to the report. The numbers and verdicts are the records of
:mod:`sepipe.analysis.tide_verdicts`; this module only words them with ``templates/tides.md``.
"""
from __future__ import annotations

from dataclasses import asdict

import pandas as pd

from ...analysis import tide_verdicts as tv
from .prose import fill, join

T = "tides"
DIRECTION_WORDS = {"radial": "radially", "along_track": "along-track", "out_of_plane": "out of the plane"}
PRESET_TAPER = 5.676  # the earth preset's own taper ratio (eq. 2.12 with h = 2750 km)


def _records(block: str, recs) -> str:
    return join(T, block, [asdict(r) for r in recs])


def tides_markdown(pearson: pd.DataFrame, detuning: pd.DataFrame, month: pd.DataFrame | None, figures: dict) -> str:
    """The section from the taper table, the detuning table, the month run's metrics (None: not computed) and the
    figures' paths (``periods``, ``response``)."""
    first = pearson.iloc[0]
    preset, station_t, epoch = str(first["preset"]), float(first["station_t"]), str(first["epoch"])
    conv = tv.convergence(pearson)
    cr = tv.crossings(pearson)
    verdict = tv.pearson(pearson, PRESET_TAPER)
    tapers = pearson["taper_ratio"]
    parts = [fill(T, "head", preset=preset, station=station_t, epoch=epoch), fill(T, "method", **asdict(conv))]
    parts.append(fill(T, "crossings", records=_records("crossings.record", cr)) if cr else
                 fill(T, "crossings.none", lo=tapers.min(), hi=tapers.max()))
    parts.append(fill(T, "largest", records=join(T, "largest.record", [
        {**asdict(r), "direction": DIRECTION_WORDS[r.direction]} for r in verdict.largest])))
    below = (fill(T, "verdict.below", records=_records("crossings.record", verdict.below)) if verdict.below
             else fill(T, "verdict.below.none"))
    above = (fill(T, "verdict.above", records=_records("crossings.record", verdict.above)) if verdict.above
             else fill(T, "verdict.above.none"))
    block = "verdict" if verdict.k1_dominates and verdict.below_k1 and verdict.k1_growth > 1.0 else "verdict.other"
    parts.append(fill(T, block, station=station_t, k1_growth=verdict.k1_growth, below=below, above=above))
    for name, alt in (("periods", "periods against the taper ratio, tidal lines"),
                      ("response", "steady tidal response against the taper ratio")):
        if name in figures:
            parts.append(fill(T, "figure", alt=alt, path=figures[name]))
    det = tv.detuning(detuning)
    n_det = int(pearson["n_modes"].min())
    words = " ".join(fill(T, "detuning.record" if d.value is not None else "detuning.none", **asdict(d))
                     for d in det)
    parts.append(fill(T, "detuning", n_modes=n_det, amplitude_km=det[0].amplitude_km if det else float("nan"),
                      records=words))
    m = tv.month(month) if month is not None and not month.empty else pd.DataFrame()
    if m.empty:
        parts.append(fill(T, "month.none"))
    else:
        fine = m.drop(index="change", errors="ignore").iloc[-1]
        change = float(m.loc["change"].max()) if "change" in m.index else float("nan")
        parts.append(fill(T, "month", station=station_t, n_modes=int(m.drop(index="change", errors="ignore").index[-1]),
                          change=change, detuning_pct=verdict.preset_detuning_pct, beat_days=verdict.preset_beat_days,
                          days=float(month["duration_h"].max()) / 24.0 if "duration_h" in month else float("nan"),
                          **{k: float(fine[k]) for k in fine.index if not k.endswith("_K1")}))
    return "\n\n".join(parts)
