"""Report section "Figures 4.1-4.14": each thesis figure's caption numbers beside ours, with links to the
pipeline's figures (:data:`sepipe.rendering.figure_catalog.CATALOG`), then the figures inline, every preset's."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ...analysis.tables import unless_at_rest
from ...analysis.verdicts import PRESETS, pick
from ..figure_catalog import CATALOG, ThesisFigure
from ..markdown import NOT_APPLICABLE, md_table
from .prose import fill

__all__ = ["figures_markdown", "gallery_markdown"]

T = "figures"
# design checks quoted for Fig. 4.13 (sepipe.analysis.sensitivity.design_table quantities)
EQ_4_6 = ("eq_4_6_printed_ratio", "eq_4_6_ratio", "climber_altitude_km")


def _ours(fig: ThesisFigure, row, design: dict | None) -> str:
    """Our numbers for one figure and preset: a catalog row, or the design checks of Fig. 4.13."""
    if fig.drawing == "counterweight_ratio":
        if design is None or not np.all(np.isfinite(list(design.values()))):
            return NOT_APPLICABLE
        return fill(T, "ours.counterweight_ratio", **design)
    if row is None:
        return NOT_APPLICABLE
    if fig.drawing in ("lower_ribbon", "upper_ribbon"):
        return fill(T, f"ours.{fig.drawing}", **row)
    period = unless_at_rest(row["station_period_h"], row["station_amplitude_km"])
    return fill(T, "ours.station", **{**row, "station_period_h": period})


def figures_markdown(cat: pd.DataFrame, design: pd.DataFrame, figure_paths=(), own_figures=()) -> str:
    """The figure table and the report's own figures.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog.
    design : pandas.DataFrame
        :func:`sepipe.analysis.sensitivity.design_table` (Fig. 4.13's numbers).
    figure_paths : iterable of str
        The pipeline's figures that exist (``figures/{preset}/fig_4_XX.png``), linked from the table.
    own_figures : iterable of (str, path)
        The report's own figures (name, path), embedded below the table.

    Returns
    -------
    str
    """
    have = {str(p) for p in figure_paths}
    d = design.set_index(["preset", "quantity"])["ours"] if not design.empty else pd.Series(dtype=float)
    rows = []
    for fig in CATALOG:
        cells = [f"4.{fig.number}", fig.caption, fig.numbers]
        links = []
        case, where = fig.row_selector()
        for preset in PRESETS:
            row = pick(cat, preset, case, **where) if case is not None else None
            checks = {q: d.get((preset, q), np.nan) for q in EQ_4_6} if fig.drawing == "counterweight_ratio" \
                else None
            cells.append(_ours(fig, None if row is None else row.to_dict(), checks))
            path = f"figures/{preset}/fig_{fig.id}.png"
            links.append(f"[{preset}](../{path})" if path in have else f"{preset}: not generated")
        cells.append(", ".join(links))
        rows.append(cells)
    text = md_table(["fig.", "thesis caption", "thesis numbers", "ours: thesis preset", "ours: consistent preset",
                     "our figure"], rows)
    own = "\n\n".join(f"![{name}](figures/{Path(path).name})" for name, path in own_figures)
    return text + ("\n\n" + own if own else "") + gallery_markdown(figure_paths)


def gallery_markdown(figure_paths=()) -> str:
    """The thesis figures inline: per figure its caption line and the image of every preset that has it, in the
    order of ``figure_paths`` (``figures/{preset}/fig_4_XX.png``); empty without figures."""
    paths = [str(p) for p in figure_paths]
    parts = []
    for fig in CATALOG:
        mine = [p for p in paths if Path(p).name == f"fig_{fig.id}.png"]
        if not mine:
            continue
        images = " ".join(f"![Fig. 4.{fig.number}, {Path(p).parent.name} preset](../{p})" for p in mine)
        parts.append(fill(T, "gallery.figure", number=fig.number, caption=fig.caption, numbers=fig.numbers)
                     + "\n\n" + images)
    return "\n\n" + "\n\n".join([fill(T, "gallery.head"), *parts]) if parts else ""
