# Reproduction report (issue "Reproduction report"): included from the Snakefile, which defines PRESETS and
# REPORT_TARGETS before the include and puts REPORT_TARGETS into rule all.
REPORT_CASES = [c for c in ["station_mass", "counterweight_mass", "climber_mass", "station_offset",
                             "convergence", "convergence_fem"] if c in CASES]
REPORT_CONFIG = ["conf/config.yaml", "conf/constants/thesis.yaml", "conf/constants/consistent.yaml",
                 "conf/case/baseline.yaml", "conf/case/station_offset.yaml"]

# Library modules each rule calls, so editing them reruns it. CORE_CODE (Snakefile): the physics modules
# (model, statics, params, ...) that the sensitivity runs and the printed-equations variant build on.
REPORT_CODE = expand("src/sepipe/{module}.py", module=["rendering/report", "analysis/tables", "analysis/convergence",
                                                      "analysis/published"])
SENSITIVITY_CODE = CORE_CODE + expand("src/sepipe/analysis/{module}.py", module=["sensitivity", "tables", "published"])
PRINTED_CODE = CORE_CODE + ["src/sepipe/forensics/transcription.py"]

REPORT_TARGETS.append("report/REPRODUCTION.md")
# plot_figures' figures/{preset}/fig_4_XX.png, linked from the report
REPORT_FIGURES = [f for f in FIGURE_FILES if f.endswith(".png")]


rule compute_sensitivity:
    input:
        REPORT_CONFIG,
        SENSITIVITY_CODE,
    output:
        sensitivity="data/report/sensitivity.csv",
        attribution="data/report/attribution.csv",
        design_checks="data/report/design_checks.csv",
        linear_periods="data/report/linear_periods.csv",
    log:
        "logs/compute_sensitivity.log",
    params:
        overrides=OVERRIDES,  # the pipeline's overrides (a tiny DAG test shrinks the runs with them)
    script:
        "../workflow/scripts/compute_sensitivity.py"


rule compute_printed_variant:
    input:
        REPORT_CONFIG,
        PRINTED_CODE,
    output:
        "data/report/printed_variant.csv",
    log:
        "logs/compute_printed_variant.log",
    script:
        "../workflow/scripts/compute_printed_variant.py"


rule compute_climber_balance:
    input:
        REPORT_CONFIG,
        CORE_CODE,
        "src/sepipe/analysis/climber_balance.py",
    output:
        csv="data/report/climber_balance.csv",
        png="report/figures/climber_balance.png",
    log:
        "logs/compute_climber_balance.log",
    params:
        overrides=OVERRIDES,
    script:
        "../workflow/scripts/compute_climber_balance.py"


rule make_report:
    input:
        config=REPORT_CONFIG,
        code=REPORT_CODE,
        runs=expand("data/metrics/{preset}/{case}.csv", preset=PRESETS, case=REPORT_CASES),
        sensitivity="data/report/sensitivity.csv",
        attribution="data/report/attribution.csv",
        design="data/report/design_checks.csv",
        linear="data/report/linear_periods.csv",
        printed="data/report/printed_variant.csv",
        climber_balance="data/report/climber_balance.csv",
        figures=REPORT_FIGURES,
    output:
        report="report/REPRODUCTION.md",
        fig_station_mass="report/figures/station_mass.png",
        fig_convergence="report/figures/convergence.png",
        tables="data/report/thesis_tables.csv",
        convergence="data/report/convergence.csv",
    log:
        "logs/make_report.log",
    script:
        "../workflow/scripts/make_report.py"
