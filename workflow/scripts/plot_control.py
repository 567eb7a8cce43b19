"""Snakemake rule plot_control: the oscillation-control study's figures for report/STUDIES.md (PNG).

Inputs: ``metrics``, the per-case run tables of the control cases (rule extract_metrics; the run files are
opened from their ``path`` column); ``locus``, the closed-loop branches against the gain, and ``best``, a
one-row table with the optimal gain ``best_gain`` (rule compute_control_locus). Outputs: ``damping`` (the
locus) and ``controlled`` (free and controlled runs of control_offset, else the free and controlled run of the
control_counterweight scale farthest from 1). A missing input or case gives a placeholder PNG; it does not fail.
"""
import logging
import math

import numpy as np
import pandas as pd
import xarray as xr

from sepipe.analysis.catalog import read_table, read_tables
from sepipe.rendering.control_figures import plot_controlled, plot_damping
from sepipe.rendering.style import placeholder

GAIN_TOLERANCE = 0.05  # a run within 5 % of the optimal gain is labelled "optimal"


def best_gain(path) -> float:
    """The optimal gain of the one-row table ``path`` (NaN if missing)."""
    table = read_table(path, "optimal gain")
    return float(table["best_gain"].iloc[0]) if "best_gain" in table and len(table) else math.nan


def controlled(row) -> bool:
    return str(row.get("control_actuator", "none")) not in ("none", "nan", "")


def label(row, best: float) -> str:
    if not controlled(row):
        return "free"
    gain = float(row["control_gain"])
    optimal = math.isfinite(best) and abs(gain / best - 1.0) <= GAIN_TOLERANCE
    return f"anchor, g = {gain:.3g}{' (optimal)' if optimal else ''}"


def runs_to_plot(cat: pd.DataFrame) -> pd.DataFrame:
    """control_offset's runs, free first then by gain; else a free/controlled pair of control_counterweight."""
    if "case" not in cat:
        return cat.iloc[:0]
    rows = cat[cat["case"] == "control_offset"]
    if rows.empty:
        cw = cat[cat["case"] == "control_counterweight"]
        if cw.empty or "counterweight_scale" not in cw:
            return cw
        far = cw.loc[(cw["counterweight_scale"] - 1.0).abs().idxmax(), "counterweight_scale"]
        rows = cw[np.isclose(cw["counterweight_scale"], far)]
    order = [(controlled(r), float(r.get("control_gain", 0.0)) if controlled(r) else 0.0) for _, r in rows.iterrows()]
    return rows.iloc[sorted(range(len(rows)), key=lambda i: order[i])]


def main(metrics, locus, best, damping, controlled_png) -> None:
    g = best_gain(best)
    table = read_table(locus, "locus")
    if table.empty:
        placeholder(damping, "not computed: no closed-loop locus (rule compute_control_locus)")
    else:
        plot_damping(table, g, damping)
    logging.info("damping: %d locus rows, optimal gain %s -> %s", len(table), g, damping)
    cat = read_tables(metrics)
    rows = runs_to_plot(cat)
    if rows.empty:
        placeholder(controlled_png, "not computed: no control_offset or control_counterweight run in the catalog")
    else:
        plot_controlled([xr.load_dataset(p, engine="netcdf4") for p in rows["path"]],
                        [label(r, g) for _, r in rows.iterrows()], controlled_png)
    logging.info("controlled: %s -> %s", list(rows["path"]) if len(rows) else [], controlled_png)


if "snakemake" in globals():  # run by Snakemake (importable without it, for a by-hand run)
    sm = snakemake  # noqa: F821  (injected by Snakemake)
    logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
    main(list(sm.input.metrics), sm.input.locus, sm.input.best, sm.output.damping, sm.output.controlled)
