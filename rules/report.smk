# Stage 5, report: sensitivity of the thesis baseline, the printed-equations variant, the climber balance and
# the reproduction report report/REPRODUCTION.md (with the tables and figures behind it).
# `snakemake --report report.html` collects the results marked report(...) in rules/*.smk into one browsable HTML
# file, by preset and case (captions: workflow/report/); this stage's own items are in the category
# "reproduction report".
report: "../workflow/report/workflow.rst"


REPORT_CASES = [c for c in ["station_mass", "counterweight_mass", "climber_mass", "station_offset",
                             "convergence", "convergence_legendre", "convergence_fem"] if c in CASES]
REPORT_CONFIG = ["conf/config.yaml", "conf/constants/thesis.yaml", "conf/constants/consistent.yaml",
                 "conf/case/baseline.yaml", "conf/case/station_offset.yaml"]
# Library code each rule calls (rules/common.smk globs each subpackage), so editing it reruns the rule.
REPORT_CODE = ANALYSIS_CODE + RENDERING_CODE
SENSITIVITY_CODE = SIM_CODE + ANALYSIS_CODE
PRINTED_CODE = SIM_CODE + ANALYSIS_CODE + FORENSICS_CODE
# plot_figures' figures/{preset}/fig_4_XX.png, linked from the report
REPORT_FIGURES = [f for f in FIGURE_FILES if f.endswith(".png")]
# plot_convergence's figures/{preset}/convergence.png, shown in the convergence section
REPORT_CONVERGENCE_FIGURES = expand("figures/{preset}/convergence.png", preset=PRESETS)


rule compute_sensitivity:
    input:
        REPORT_CONFIG,
        SENSITIVITY_CODE,
    output:
        sensitivity=report_item("data/report/sensitivity.csv", "sensitivity", "sensitivity of the baseline"),
        attribution=report_item("data/report/attribution.csv", "sensitivity", "attribution of the deviations"),
        design_checks=report_item("data/report/design_checks.csv", "sensitivity", "design checks"),
        linear_periods=report_item("data/report/linear_periods.csv", "sensitivity", "linear periods"),
    log:
        "logs/compute_sensitivity.log",
    priority: 17  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    params:
        overrides=OVERRIDES,  # the pipeline's overrides (a tiny DAG test shrinks the runs with them)
    script:
        "../workflow/scripts/compute_sensitivity.py"


rule compute_printed_variant:
    input:
        REPORT_CONFIG,
        PRINTED_CODE,
    output:
        variant=report_item("data/report/printed_variant.csv", "printed equations", "printed-equations variant"),
    log:
        "logs/compute_printed_variant.log",
    priority: 30  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    script:
        "../workflow/scripts/compute_printed_variant.py"


# its own rule, so that it runs beside compute_printed_variant (each about 45-100 s on one core)


rule compute_printed_explanations:
    input:
        REPORT_CONFIG,
        PRINTED_CODE,
    output:
        # competing stiff-upper explanations (sepipe.forensics.explanations): tidy table and per-explanation scores
        explanations="data/report/printed_explanations.csv",
        scores=report_item("data/report/printed_explanation_scores.csv", "printed equations",
                           "scores of the stiff-upper explanations"),
    log:
        "logs/compute_printed_explanations.log",
    priority: 60  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    params:
        overrides=OVERRIDES,  # the pipeline's overrides (a tiny DAG test shrinks the explanations' runs)
    script:
        "../workflow/scripts/compute_printed_explanations.py"


rule compute_climber_balance:
    input:
        REPORT_CONFIG,
        SIM_CODE + ANALYSIS_CODE + RENDERING_CODE,
    output:
        csv="data/report/climber_balance.csv",
        png=report_item("report/figures/climber_balance.png", "figures", "climber balance (Fig. 4.13 extended)"),
    log:
        "logs/compute_climber_balance.log",
    priority: 23  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    params:
        overrides=OVERRIDES,
        balance=ANALYSIS["climber_balance"],  # workflow/pipeline.yaml: preset, FEM mesh, positions
    script:
        "../workflow/scripts/compute_climber_balance.py"


rule make_report:
    input:
        config=REPORT_CONFIG,
        code=REPORT_CODE,
        runs=expand(METRICS_CSV, preset=PRESETS, case=REPORT_CASES),
        sensitivity=rules.compute_sensitivity.output.sensitivity,
        attribution=rules.compute_sensitivity.output.attribution,
        design=rules.compute_sensitivity.output.design_checks,
        linear=rules.compute_sensitivity.output.linear_periods,
        printed=rules.compute_printed_variant.output.variant,
        printed_explanations=rules.compute_printed_explanations.output.scores,
        climber_balance=rules.compute_climber_balance.output.csv,
        figures=REPORT_FIGURES,
        convergence_figures=REPORT_CONVERGENCE_FIGURES,
    output:
        report=report_item("report/REPRODUCTION.md", "report", "REPRODUCTION.md"),
        fig_station_mass=report_item("report/figures/station_mass.png", "figures",
                                     "Tables 4.1-4.2 against the station mass, three presets"),
        fig_convergence=report_item("report/figures/convergence.png", "figures", "convergence of the first period"),
        tables=report_item("data/report/thesis_tables.csv", "tables", "Tables 4.1-4.4, published and ours"),
        convergence=report_item("data/report/convergence.csv", "tables", "convergence"),
        # sepipe version, git commit and time of this build (not committed; the report names no commit)
        provenance="data/report/provenance.yaml",
    log:
        "logs/make_report.log",
    script:
        "../workflow/scripts/make_report.py"
