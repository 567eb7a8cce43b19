# Stage 6, studies beyond the thesis (report/STUDIES.md): moving climbers (thesis 5.2, issue 10) under the
# study's preset (workflow/pipeline.yaml: studies.transit). The runs come from simulate_case/extract_metrics.

TRANSIT_METRICS = metrics_of(STUDY_RUNS)
TRANSIT_FIGURES = {name: f"figures/studies/transit_{name}.png" for name in ("timeline", "amplitude", "stress")}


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


rule make_studies_report:
    input:
        metrics=TRANSIT_METRICS,
        **TRANSIT_FIGURES,
        code=ANALYSIS_CODE + RENDERING_CODE,
    output:
        report="report/STUDIES.md",
    log:
        "logs/make_studies_report.log",
    script:
        "../workflow/scripts/make_studies_report.py"
