# sepipe: full reproduction of the thesis' Tables 4.1-4.4 and Figures 4.1-4.14 (`snakemake -j2`).
# This file holds the configuration, the includes and `rule all`; the rules live by stage in rules/*.smk
# (docs/architecture.md draws the data flow). Settings: workflow/pipeline.yaml, validated at start against
# workflow/schemas/pipeline.schema.yaml (rules/common.smk).
configfile: "workflow/pipeline.yaml"
# one BLAS thread for Snakemake's own process and what it starts outside a job's thread setting, unless the
# caller set it (Snakemake sets OMP/OPENBLAS_NUM_THREADS of each job to the job's threads)
import os as _os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")


include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/tables.smk"
include: "rules/figures.smk"
include: "rules/report.smk"
include: "rules/studies.smk"


rule all:
    input:
        rules.collect_catalog.output,
        TABLE_FILES,
        FIGURE_FILES,
        expand(rules.plot_convergence.output, preset=PRESETS),
        rules.plot_design_figures.output,
        rules.make_report.output,
        rules.plot_transit.output,
        rules.plot_control.output,
        rules.plot_planar.output,
        rules.plot_tides.output,
        rules.make_studies_report.output,
