# Stage 1, simulation: every sweep member of a case under a preset -> data/runs/{preset}/{case}/*.nc and
# their list runs.csv; stage 2, metrics: periods and amplitudes per run -> data/metrics/{preset}/{case}.csv;
# the catalog of every run -> data/catalog.csv.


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
        overrides=overrides_for,
        values=lambda wc: SWEEP_VALUES.get(wc.case),
    script:
        "../workflow/scripts/simulate_case.py"


rule extract_metrics:
    input:
        runs=rules.simulate_case.output[0],
        code=METRICS_CODE,
    output:
        csv="data/metrics/{preset}/{case}.csv",
        nc="data/metrics/{preset}/{case}.nc",
    log:
        "logs/extract_metrics/{preset}/{case}.log",
    script:
        "../workflow/scripts/extract_metrics.py"


rule collect_catalog:
    input:
        expand(rules.extract_metrics.output.csv, preset=PRESETS, case=CASES),
        metrics_of(STUDY_RUNS),
    output:
        "data/catalog.csv",
        "data/catalog.nc",
    log:
        "logs/collect_catalog.log",
    script:
        "../workflow/scripts/collect_catalog.py"
