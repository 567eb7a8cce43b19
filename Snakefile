# sepipe: full reproduction of the thesis' Tables 4.1-4.4 and Figures 4.1-4.14 (`snakemake -j2`).
# Rules are verb_noun; each rule's script has the rule's name (workflow/scripts/<rule>.py) and calls
# library functions. Config files are rule inputs, so editing a case reruns only what depends on it; so are
# the library modules a rule calls (src/sepipe/*.py), so editing the physics reruns the simulations and
# editing a table or figure module reruns only the tables or figures.
# Outputs: data/runs/{preset}/{case}/ (NetCDF + runs.csv), data/metrics/{preset}/{case}.csv (periods and
# amplitudes per run), data/catalog.csv, data/tables/{preset}/,
# figures/{preset}/ (fig_4_01..fig_4_14, convergence), figures/design/.
import os
import sys
from pathlib import Path

configfile: "workflow/pipeline.yaml"

PRESETS = config["presets"]
CASES = config["cases"]
OVERRIDES = list(config.get("overrides", []))
SWEEP_VALUES = dict(config.get("sweep_values") or {})  # case -> sweep values to run (tiny config)
FEM_MODES_ELEMENTS = list(config.get("fem_modes_elements", [500, 3000]))
# presets with their own constants, for the design figures (thesis_printed shares the thesis' constants)
DESIGN_PRESETS = [p for p in config.get("design_presets", PRESETS) if p in PRESETS]
PY = sys.executable  # the interpreter for shell: rules, never a bare `python` from PATH
# Every sepipe.compose() of the jobs reads this workflow's conf/, the files declared as inputs below
# (envvars: also passes it on to cluster jobs).
os.environ["SEPIPE_CONF_DIR"] = str(Path(workflow.basedir) / "conf")

envvars:
    "SEPIPE_CONF_DIR",

FIGURES = [f"4_{k:02d}" for k in range(1, 15)]
TABLES = ["table_4_1", "table_4_2", "table_4_3", "table_4_4", "design"]
FIGURE_CASES = ["baseline", "station_mass", "counterweight_mass", "climber_mass", "station_offset"]
CONF = "conf/config.yaml"
CONSTANTS = "conf/constants/{preset}.yaml"
RUNS = "data/runs/{preset}"
# simulate_case depends on every module of the physics and pipeline packages (globbed, so a new module
# cannot be left out); analysis and rendering modules are listed by the rules that use them.
CORE_CODE = sorted(str(p) for d in ("physics", "pipeline") for p in Path("src/sepipe", d).glob("*.py")) + \
    ["src/sepipe/__init__.py", "src/sepipe/_version.py"]
SIM_CODE = CORE_CODE
# metric extraction is its own rule: editing it re-extracts without re-simulating
METRICS_CODE = ["src/sepipe/analysis/metrics.py", "src/sepipe/analysis/catalog.py"]
METRICS = "data/metrics/{preset}"
TABLE_CODE = expand("src/sepipe/{module}.py", module=["analysis/tables", "analysis/published", "physics/design"])
PLOT_CODE = expand("src/sepipe/{module}.py", module=["rendering/figures", "analysis/published", "analysis/tables",
                                                     "physics/design"])
# Products of this file, for included rules to depend on (e.g. the report's figures input)
FIGURE_FILES = expand("figures/{preset}/fig_{fig}.{ext}", preset=PRESETS, fig=FIGURES, ext=["png", "pdf"])
TABLE_FILES = expand("data/tables/{preset}/{table}.{ext}", preset=PRESETS, table=TABLES + ["convergence"],
                     ext=["csv", "md"])
# rules/report.smk (the reproduction report) adds its targets to this list; rule all asks for them.
REPORT_TARGETS = []

wildcard_constraints:
    preset="|".join(PRESETS),
    case="|".join(CASES),

localrules: all, extract_metrics, collect_catalog, make_tables


rule all:
    input:
        "data/catalog.csv",
        TABLE_FILES,
        FIGURE_FILES,
        expand("figures/{preset}/convergence.{ext}", preset=PRESETS, ext=["png", "pdf"]),
        expand("figures/design/{name}.{ext}", name=["area_tension", "counterweight_mass"], ext=["png", "pdf"]),
        lambda wc: REPORT_TARGETS,


rule simulate_case:
    input:
        CONF,
        CONSTANTS,
        "conf/case/{case}.yaml",
        SIM_CODE,
    output:
        "data/runs/{preset}/{case}/runs.csv",
    log:
        "logs/simulate_case/{preset}/{case}.log",
    params:
        overrides=OVERRIDES,
        values=lambda wc: SWEEP_VALUES.get(wc.case),
    script:
        "workflow/scripts/simulate_case.py"


rule extract_metrics:
    input:
        runs="data/runs/{preset}/{case}/runs.csv",
        code=METRICS_CODE,
    output:
        csv="data/metrics/{preset}/{case}.csv",
        nc="data/metrics/{preset}/{case}.nc",
    log:
        "logs/extract_metrics/{preset}/{case}.log",
    script:
        "workflow/scripts/extract_metrics.py"


rule collect_catalog:
    input:
        expand("data/metrics/{preset}/{case}.csv", preset=PRESETS, case=CASES),
    output:
        "data/catalog.csv",
        "data/catalog.nc",
    log:
        "logs/collect_catalog.log",
    script:
        "workflow/scripts/collect_catalog.py"


rule make_tables:
    input:
        CONF,
        CONSTANTS,
        station_mass=f"{METRICS}/station_mass.csv",
        counterweight_mass=f"{METRICS}/counterweight_mass.csv",
        climber_mass=f"{METRICS}/climber_mass.csv",
        code=TABLE_CODE,
    output:
        **{f"{t}_{ext}": f"data/tables/{{preset}}/{t}.{ext}" for t in TABLES for ext in ("csv", "md")},
    log:
        "logs/make_tables/{preset}.log",
    script:
        "workflow/scripts/make_tables.py"


rule compute_convergence:
    input:
        CONF,
        CONSTANTS,
        "conf/case/convergence_fem.yaml",
        convergence=f"{METRICS}/convergence.csv",
        convergence_fem=f"{METRICS}/convergence_fem.csv",
        code=["src/sepipe/analysis/convergence.py", "src/sepipe/analysis/tables.py", *CORE_CODE],  # FEM modes use the core
    output:
        csv="data/tables/{preset}/convergence.csv",
        md="data/tables/{preset}/convergence.md",
        summary="data/tables/{preset}/convergence_summary.csv",
    log:
        "logs/compute_convergence/{preset}.log",
    params:
        overrides=OVERRIDES,
        fem_modes_elements=FEM_MODES_ELEMENTS,
        tol_pct=0.1,
    script:
        "workflow/scripts/compute_convergence.py"


rule plot_convergence:
    input:
        csv="data/tables/{preset}/convergence.csv",
        code=PLOT_CODE,
    output:
        png="figures/{preset}/convergence.png",
        pdf="figures/{preset}/convergence.pdf",
    log:
        "logs/plot_convergence/{preset}.log",
    script:
        "workflow/scripts/plot_convergence.py"


rule plot_figures:
    input:
        config=[CONF, CONSTANTS],
        cases=expand("conf/case/{case}.yaml", case=FIGURE_CASES),
        runs=expand("data/runs/{{preset}}/{case}/runs.csv", case=FIGURE_CASES),
        code=PLOT_CODE,
    output:
        expand("figures/{{preset}}/fig_{fig}.{ext}", fig=FIGURES, ext=["png", "pdf"]),
    log:
        "logs/plot_figures/{preset}.log",
    params:
        figures=FIGURES,
        outdir="figures/{preset}",
    script:
        "workflow/scripts/plot_figures.py"


rule plot_design_figures:
    input:
        CONF,
        expand(CONSTANTS, preset=DESIGN_PRESETS),
        PLOT_CODE,
    output:
        area_tension_png="figures/design/area_tension.png",
        area_tension_pdf="figures/design/area_tension.pdf",
        counterweight_png="figures/design/counterweight_mass.png",
        counterweight_pdf="figures/design/counterweight_mass.pdf",
    log:
        "logs/plot_design_figures.log",
    params:
        presets=DESIGN_PRESETS,
    script:
        "workflow/scripts/plot_design_figures.py"


if Path(workflow.basedir, "rules/report.smk").exists():

    include: "rules/report.smk"
