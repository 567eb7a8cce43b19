"""Snakemake rule make_studies_report: report/STUDIES.md, sepipe's studies beyond the thesis.

Inputs: ``metrics`` (the per-case run tables of the studies' cases) and the figures of rule plot_transit
(``timeline``, ``amplitude``, ``stress``), linked relative to the report's folder. The report is written
atomically: an interrupted rule leaves the previous one, never half a file.
"""
import logging
import os
from pathlib import Path

import pandas as pd

from sepipe.pipeline.files import atomic_output
from sepipe.rendering.report.transit import studies_report

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
frames = []
for p in sm.input.metrics:
    try:
        frames.append(pd.read_csv(p))
    except pd.errors.EmptyDataError:
        logging.warning("no metrics in %s", p)
cat = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["case"])
out = Path(sm.output.report)
figures = {name: Path(os.path.relpath(getattr(sm.input, name), out.parent)).as_posix()
           for name in ("timeline", "amplitude", "stress")}
text = studies_report(cat, figures)
with atomic_output(out) as tmp:
    tmp.write_text(text, encoding="utf-8")
logging.info("%d runs of cases %s, figures %s -> %s", len(cat), sorted(cat["case"].unique()), figures, out)
