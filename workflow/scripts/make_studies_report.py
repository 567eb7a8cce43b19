"""Snakemake rule make_studies_report: report/STUDIES.md, sepipe's studies beyond the thesis.

Inputs: ``metrics`` (the per-case run tables of the transit cases) and the figures of rule plot_transit
(``timeline``, ``amplitude``, ``stress``); ``control_metrics`` (the control cases' run tables), ``locus`` and
``best`` (rule compute_control_locus: the closed-loop branches and the optimal gain ``best_gain``) and the
figures of rule plot_control (``damping``, ``controlled``). Figures are linked relative to the report's folder;
the control section follows the transit section (``studies_report(..., extra_sections=...)``). The report is
written atomically: an interrupted rule leaves the previous one, never half a file.
"""
import logging
import math
import os
from pathlib import Path

import pandas as pd
import xarray as xr

from sepipe.analysis.catalog import read_table, read_tables
from sepipe.pipeline.files import atomic_output
from sepipe.rendering.control_figures import run_limits
from sepipe.rendering.report.control import control_markdown
from sepipe.rendering.report.transit import studies_report


def control_settings(cat: pd.DataFrame) -> dict:
    """The control settings (stroke and rate limits, centering) stored in the first controlled run's file;
    empty (the schema's defaults) if there is none or it cannot be read."""
    rows = cat[cat["control_actuator"].astype(str) == "anchor"] if "control_actuator" in cat else cat.iloc[:0]
    for path in rows.get("path", []):
        try:
            with xr.open_dataset(path, engine="netcdf4") as ds:
                return run_limits(ds)
        except (OSError, ValueError):
            logging.warning("cannot read the control settings of %s", path)
    return {}


def relative(names, out: Path) -> dict:
    return {name: Path(os.path.relpath(getattr(sm.input, name), out.parent)).as_posix() for name in names}


sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
out = Path(sm.output.report)
cat = read_tables(sm.input.metrics)
control = read_tables(sm.input.control_metrics)
best = read_table(sm.input.best, "optimal gain")
best_gain = float(best["best_gain"].iloc[0]) if "best_gain" in best and len(best) else math.nan
locus = read_table(sm.input.locus, "locus")
figures = relative(("timeline", "amplitude", "stress"), out)
control_figures = relative(("damping", "controlled"), out)
section = control_markdown(control, locus, best_gain, control_figures, control_settings(control))
text = studies_report(cat, figures, extra_sections=[section])
with atomic_output(out) as tmp:
    tmp.write_text(text, encoding="utf-8")
logging.info("%d transit runs of cases %s, %d control runs of cases %s, optimal gain %s, figures %s -> %s",
             len(cat), sorted(cat["case"].unique()), len(control), sorted(control["case"].unique()), best_gain,
             {**figures, **control_figures}, out)
