"""Snakemake rule make_report: report/REPRODUCTION.md, its figures and the tables behind it.

Run metrics come from the per-case tables of extract_metrics (rerun whenever sepipe.analysis.metrics changes).
The report names no version or commit, so an unchanged result leaves the committed report untouched; this
build's provenance (sepipe version, git commit, UTC time) goes to data/report/provenance.yaml (not committed).
"""
import datetime as dt
import logging
from pathlib import Path

import pandas as pd
import yaml

import sepipe
from sepipe.analysis.verdicts import convergence_table, thesis_tables
from sepipe.pipeline.provenance import git_commit
from sepipe.rendering.report import build_report
from sepipe.rendering.report.plots import plot_convergence, plot_station_mass

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
cat = pd.concat([pd.read_csv(p) for p in sm.input.runs], ignore_index=True)
sens = pd.read_csv(sm.input.sensitivity)
attr = pd.read_csv(sm.input.attribution)
design = pd.read_csv(sm.input.design)
linear = pd.read_csv(sm.input.linear)
forensic = pd.read_csv(sm.input.printed)
explanations = pd.read_csv(sm.input.printed_explanations)
balance = pd.read_csv(sm.input.climber_balance)
tab = thesis_tables(cat)
conv = convergence_table(cat, linear)
own = [("Tables 4.1-4.2: published vs ours", plot_station_mass(tab, sm.output.fig_station_mass, cat)),
       ("Convergence of the first period", plot_convergence(conv, sm.output.fig_convergence))]
text = build_report(cat, sens, attr, design, linear, figure_paths=list(sm.input.figures), own_figures=own,
                    meta={"provenance": sm.output.provenance}, forensic=forensic, balance=balance,
                    explanations=explanations)
Path(sm.output.tables).parent.mkdir(parents=True, exist_ok=True)
tab.to_csv(sm.output.tables, index=False)
conv.to_csv(sm.output.convergence, index=False)
out = Path(sm.output.report)
out.write_text(text)
provenance = {"sepipe_version": sepipe.__version__, "git_commit": git_commit(),
              "created_utc": dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
              "report": str(out)}
Path(sm.output.provenance).write_text(yaml.safe_dump(provenance, sort_keys=False))
logging.info("%d runs, %d figures linked -> %s (provenance: %s)", len(cat), len(sm.input.figures), out,
             sm.output.provenance)
