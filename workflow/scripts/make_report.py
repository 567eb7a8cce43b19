"""Snakemake rule make_report: report/REPRODUCTION.md, its figures and the tables behind it.

Run metrics come from the per-case tables of extract_metrics (rerun whenever sepipe.metrics changes).
"""
import logging
from pathlib import Path

import pandas as pd

import sepipe
from sepipe.pipeline.provenance import git_commit
from sepipe.rendering import report

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
cat = pd.concat([pd.read_csv(p) for p in sm.input.runs], ignore_index=True)
sens = pd.read_csv(sm.input.sensitivity)
attr = pd.read_csv(sm.input.attribution)
design = pd.read_csv(sm.input.design)
linear = pd.read_csv(sm.input.linear)
forensic = pd.read_csv(sm.input.printed)
balance = pd.read_csv(sm.input.climber_balance)
tab = report.thesis_tables(cat)
conv = report.convergence_table(cat, linear)
own = [("Tables 4.1-4.2: published vs ours", report.plot_station_mass(tab, sm.output.fig_station_mass)),
       ("Convergence of the first period", report.plot_convergence(conv, sm.output.fig_convergence))]
text = report.build_report(cat, sens, attr, design, linear, figure_paths=list(sm.input.figures), own_figures=own,
                           meta={"version": sepipe.__version__, "commit": git_commit()}, forensic=forensic, balance=balance)
Path(sm.output.tables).parent.mkdir(parents=True, exist_ok=True)
tab.to_csv(sm.output.tables, index=False)
conv.to_csv(sm.output.convergence, index=False)
out = Path(sm.output.report)
out.write_text(text)
logging.info("%d runs, %d figures linked -> %s", len(cat), len(sm.input.figures), out)
