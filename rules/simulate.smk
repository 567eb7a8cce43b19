# Stage 1, simulation: every sweep member of a case under a preset -> data/runs/{preset}/{case}/*.nc and
# their list runs.csv; stage 2, metrics: periods and amplitudes per run -> data/metrics/{preset}/{case}.csv
# (three jobs, one per group of cases); the catalog of every run -> data/catalog.csv.


# Scheduling (Snakemake starts the ready jobs of highest priority first): a job's priority is about its
# job-seconds on the 2-core machine (docs/performance.md), so that the long ones start early and the last minute
# of a reproduction holds only short ones; the metric extractions come first once ready, since the tables,
# figures and reports wait for them. Cases not listed: 4 (a few one-minute runs).
SIMULATE_PRIORITY = {"control_transit": 50, "control_offset": 50, "control_counterweight": 45, "convergence_fem": 40,
                     "transit_mass": 40, "transit_departure": 35, "transit_pair": 25, "transit_speed": 22,
                     "convergence_legendre": 15, "transit_upper": 15, "convergence": 10, "climber_position": 8,
                     "planar_convergence": 30, "planar_transit_time": 28, "planar_pair": 12, "planar_transit_mass": 10,
                     "planar_station_mass": 10, "planar_counterweight": 10}
METRICS_PRIORITY = 60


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
    priority: lambda wildcards: SIMULATE_PRIORITY.get(wildcards.case, 4)
    params:
        overrides=overrides_for,
        values=lambda wc: SWEEP_VALUES.get(wc.case),
    script:
        "../workflow/scripts/simulate_case.py"


# the per-case metrics table (and its NetCDF), data/metrics/{preset}/{case}.csv, read by tables, report, studies
METRICS_CSV = "data/metrics/{preset}/{case}.csv"
# the cases of the convergence study (rule compute_convergence reads their metrics), and the other thesis cases
CONVERGENCE_CASES = [c for c in CASES if c in ("convergence", "convergence_legendre", "convergence_fem")]
TABLE_RUNS = [(p, c) for p in PRESETS for c in CASES if c not in CONVERGENCE_CASES]
CONVERGENCE_RUNS = [(p, c) for p in PRESETS for c in CONVERGENCE_CASES]


# Metric extraction in three jobs (workflow/scripts/extract_metrics.py), not one per case: a job's interpreter
# start-up (about 2 s: sepipe imports xarray, hydra, scipy, numba) was most of its time. The three groups follow
# the readers, so an edited case re-extracts only its group: the thesis cases (tables, figures, report), the
# convergence study's cases (its tables), the studies' cases (report/STUDIES.md).
rule extract_metrics:
    input:
        runs=[f"data/runs/{p}/{c}/runs.csv" for p, c in TABLE_RUNS],
        code=METRICS_CODE,
    output:
        **metrics_outputs(TABLE_RUNS),
    log:
        "logs/extract_metrics/thesis.log",
    priority: METRICS_PRIORITY
    script:
        "../workflow/scripts/extract_metrics.py"


rule extract_convergence_metrics:
    input:
        runs=[f"data/runs/{p}/{c}/runs.csv" for p, c in CONVERGENCE_RUNS],
        code=METRICS_CODE,
    output:
        **metrics_outputs(CONVERGENCE_RUNS),
    log:
        "logs/extract_metrics/convergence.log",
    priority: METRICS_PRIORITY
    script:
        "../workflow/scripts/extract_metrics.py"


rule extract_study_metrics:
    input:
        runs=[f"data/runs/{p}/{c}/runs.csv" for p, c in STUDY_RUNS],
        code=METRICS_CODE,
    output:
        **metrics_outputs(STUDY_RUNS),
    log:
        "logs/extract_metrics/studies.log",
    priority: METRICS_PRIORITY
    script:
        "../workflow/scripts/extract_metrics.py"


rule collect_catalog:
    input:
        metrics_of(TABLE_RUNS + CONVERGENCE_RUNS + STUDY_RUNS),
    output:
        "data/catalog.csv",
        "data/catalog.nc",
    log:
        "logs/collect_catalog.log",
    script:
        "../workflow/scripts/collect_catalog.py"
