# Stage 6, studies beyond the thesis (report/STUDIES.md), each under its study's preset (workflow/pipeline.yaml:
# studies): moving climbers (thesis 5.2, issue 10) and oscillation control at the anchor and the counterweight
# (Edwards' claim, issue 11). The runs come from simulate_case/extract_metrics.

TRANSIT_METRICS = metrics_of(TRANSIT_RUNS)
CONTROL_METRICS = metrics_of(CONTROL_RUNS)
TRANSIT_FIGURES = {name: f"figures/studies/transit_{name}.png" for name in ("timeline", "amplitude", "stress")}
CONTROL_FIGURES = {name: f"figures/studies/control_{name}.png" for name in ("damping", "controlled")}


rule plot_transit:
    input:
        metrics=TRANSIT_METRICS,
        code=RENDERING_CODE,
    output:
        **TRANSIT_FIGURES,
    log:
        "logs/plot_transit.log",
    script:
        "../workflow/scripts/plot_transit.py"


rule compute_control_locus:
    input:
        CONF,
        f"conf/constants/{CONTROL['preset']}.yaml",
        f"conf/case/{CONTROL_CASES[0]}.yaml",
        code=SIM_CODE + ANALYSIS_CODE,
    output:
        locus="data/studies/control_locus.csv",
        best="data/studies/control_best_gain.csv",
        delay="data/studies/control_delay.csv",
    log:
        "logs/compute_control_locus.log",
    params:
        overrides=[f"constants={CONTROL['preset']}", f"case={CONTROL_CASES[0]}", *OVERRIDES, *CONTROL["overrides"]],
    script:
        "../workflow/scripts/compute_control_locus.py"


rule plot_control:
    input:
        metrics=CONTROL_METRICS,
        locus=rules.compute_control_locus.output.locus,
        best=rules.compute_control_locus.output.best,
        code=RENDERING_CODE,
    output:
        **CONTROL_FIGURES,
    log:
        "logs/plot_control.log",
    script:
        "../workflow/scripts/plot_control.py"


rule make_studies_report:
    input:
        metrics=TRANSIT_METRICS,
        **TRANSIT_FIGURES,
        control_metrics=CONTROL_METRICS,
        locus=rules.compute_control_locus.output.locus,
        best=rules.compute_control_locus.output.best,
        delay=rules.compute_control_locus.output.delay,
        **CONTROL_FIGURES,
        code=ANALYSIS_CODE + RENDERING_CODE,
    output:
        report="report/STUDIES.md",
    log:
        "logs/make_studies_report.log",
    script:
        "../workflow/scripts/make_studies_report.py"
