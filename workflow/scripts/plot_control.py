"""Snakemake rule plot_control: the oscillation-control study's figures for report/STUDIES.md (PNG).

Inputs: ``metrics``, the per-case run tables of the control cases (rule extract_metrics; the run files are
opened from their ``path`` column, for the settings the tables do not carry:
:func:`sepipe.rendering.control_figures.with_run_settings`); ``locus``, the closed-loop branches of each
actuator against its gain, and ``best``, one row per actuator with its optimal gain ``best_gain`` (rule
compute_control_locus). Outputs: ``damping`` (the locus of both actuators) and ``controlled`` (of
control_offset: the free run and each actuator's run at its optimal gain with an ideal sensor and the assumed
limits; without control_offset the same of the control_counterweight scale farthest from 1). A missing input or
case gives a placeholder PNG; it does not fail.
"""
import logging

import numpy as np
import pandas as pd
import xarray as xr

from sepipe.analysis.catalog import read_table, read_tables
from sepipe.rendering.control_figures import ACTUATORS, plot_controlled, plot_damping, with_run_settings
from sepipe.rendering.report.control import nominal
from sepipe.rendering.style import placeholder


def controlled(row) -> bool:
    return str(row.get("control_actuator", "none")) not in ("none", "nan", "")


def label(row, optimal: bool) -> str:
    if not controlled(row):
        return "free"
    return f"{row['control_actuator']}, g = {float(row['control_gain']):.3g}{' (optimal)' if optimal else ''}"


def runs_to_plot(cat: pd.DataFrame, best) -> pd.DataFrame:
    """control_offset's free run, then each actuator's run at its optimal gain (ideal sensor, assumed limits;
    :func:`sepipe.rendering.report.control.nominal`); without control_offset the same of the control_counterweight
    scale farthest from 1. Adds the column ``optimal``."""
    if "case" not in cat:
        return cat.iloc[:0]
    rows = cat[cat["case"] == "control_offset"]
    if rows.empty:
        cw = cat[cat["case"] == "control_counterweight"]
        if cw.empty or "counterweight_scale" not in cw:
            return cw
        far = cw.loc[(cw["counterweight_scale"] - 1.0).abs().idxmax(), "counterweight_scale"]
        rows = cw[np.isclose(cw["counterweight_scale"], far)]
    at_optimum = nominal(rows, best)
    free = rows[[not controlled(r) for _, r in rows.iterrows()]].iloc[:1]
    picked = [free] + [rows[at_optimum & (rows["control_actuator"].astype(str) == a)].iloc[:1] for a in ACTUATORS]
    out = pd.concat(picked)
    return out.assign(optimal=at_optimum.reindex(out.index).fillna(False).astype(bool))


def main(metrics, locus, best, damping, controlled_png) -> None:
    gains = read_table(best, "optimal gains")
    table = read_table(locus, "locus")
    if table.empty or "actuator" not in table:
        placeholder(damping, "not computed: no closed-loop locus per actuator (rule compute_control_locus)")
    else:
        plot_damping(table, gains, damping)
    logging.info("damping: %d locus rows, optimal gains %s -> %s", len(table), gains.to_dict("records"), damping)
    cat = with_run_settings(read_tables(metrics))
    rows = runs_to_plot(cat, gains)
    if rows.empty:
        placeholder(controlled_png, "not computed: no control_offset or control_counterweight run in the catalog")
    else:
        plot_controlled([xr.load_dataset(p, engine="netcdf4") for p in rows["path"]],
                        [label(r, r["optimal"]) for _, r in rows.iterrows()], controlled_png)
    logging.info("controlled: %s -> %s", list(rows["path"]) if len(rows) else [], controlled_png)


if "snakemake" in globals():  # run by Snakemake (importable without it, for a by-hand run)
    sm = snakemake  # noqa: F821  (injected by Snakemake)
    logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
    main(list(sm.input.metrics), sm.input.locus, sm.input.best, sm.output.damping, sm.output.controlled)
