# Stage 6, studies beyond the thesis (report/STUDIES.md), each under its study's preset (workflow/pipeline.yaml:
# studies): moving climbers (thesis 5.2, issue 10) and oscillation control at the anchor and the counterweight
# (Edwards' claim, issue 11), the ribbon in the equatorial plane (issue 12). The runs come from
# simulate_case/extract_metrics.

TRANSIT_METRICS = metrics_of(TRANSIT_RUNS)
CONTROL_METRICS = metrics_of(CONTROL_RUNS)
TRANSIT_FIGURES = {name: f"figures/studies/transit_{name}.png" for name in ("timeline", "amplitude", "stress")}
CONTROL_FIGURES = {name: f"figures/studies/control_{name}.png" for name in ("damping", "controlled")}
CONTROL_DELAY_TABLES = {name: f"data/studies/control_delay_{name}.csv"
                        for name in ("converged", "resolution", "first", "margins")}
CONTROL_DELAY_FIGURES = {name: f"figures/studies/control_{name}.png" for name in ("delay_growth", "delay_tradeoff")}
PLANAR_METRICS = metrics_of(PLANAR_RUNS)
PLANAR_FIGURES = {name: f"figures/studies/planar_{name}.png" for name in ("libration", "residual", "periods")}
TIDES_METRICS = metrics_of(TIDES_RUNS)
TIDES_TABLES = {name: f"data/studies/tides_{name}.csv" for name in ("pearson", "detuning")}
TIDES_FIGURES = {name: f"figures/studies/tides_{name}.png" for name in ("periods", "response")}


rule plot_transit:
    input:
        metrics=TRANSIT_METRICS,
        code=RENDERING_CODE,
    output:
        **{name: report_study(path, f"transit ({TRANSIT['preset']} preset)", name)
           for name, path in TRANSIT_FIGURES.items()},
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
        locus=report_study("data/studies/control_locus.csv", f"control ({CONTROL['preset']} preset)", "gain locus"),
        best=report_study("data/studies/control_best_gain.csv", f"control ({CONTROL['preset']} preset)",
                          "optimal gains"),
        delay=report_study("data/studies/control_delay.csv", f"control ({CONTROL['preset']} preset)",
                           "sensor delay"),
    log:
        "logs/compute_control_locus.log",
    params:
        overrides=[f"constants={CONTROL['preset']}", f"case={CONTROL_CASES[0]}", *OVERRIDES, *CONTROL["overrides"]],
    script:
        "../workflow/scripts/compute_control_locus.py"


rule compute_control_delay:
    input:
        CONF,
        f"conf/constants/{CONTROL['preset']}.yaml",
        f"conf/case/{CONTROL_CASES[0]}.yaml",
        code=SIM_CODE + ANALYSIS_CODE,
    output:
        **{name: report_study(path, f"control ({CONTROL['preset']} preset)", f"sensor delay, {name}")
           for name, path in CONTROL_DELAY_TABLES.items()},
    threads: 2  # the converged table's (actuator, delay) units on a process pool
    log:
        "logs/compute_control_delay.log",
    params:
        settings=ANALYSIS["control_delay"],  # workflow/pipeline.yaml: delays, mesh cap, resolutions
        overrides=[f"constants={CONTROL['preset']}", f"case={CONTROL_CASES[0]}", *OVERRIDES, *CONTROL["overrides"]],
    script:
        "../workflow/scripts/compute_control_delay.py"


rule plot_control_delay:
    input:
        converged=rules.compute_control_delay.output.converged,
        first=rules.compute_control_delay.output.first,
        code=RENDERING_CODE,
    output:
        **{name: report_study(path, f"control ({CONTROL['preset']} preset)", name)
           for name, path in CONTROL_DELAY_FIGURES.items()},
    log:
        "logs/plot_control_delay.log",
    script:
        "../workflow/scripts/plot_control_delay.py"


rule plot_control:
    input:
        metrics=CONTROL_METRICS,
        locus=rules.compute_control_locus.output.locus,
        best=rules.compute_control_locus.output.best,
        code=RENDERING_CODE,
    output:
        **{name: report_study(path, f"control ({CONTROL['preset']} preset)", name)
           for name, path in CONTROL_FIGURES.items()},
    log:
        "logs/plot_control.log",
    script:
        "../workflow/scripts/plot_control.py"


rule compute_planar_modes:
    input:
        CONF,
        f"conf/constants/{PLANAR['preset']}.yaml",
        f"conf/case/{PLANAR_CASES[0]}.yaml",
        code=SIM_CODE + ANALYSIS_CODE,
    output:
        convergence=report_study("data/studies/planar_modes_convergence.csv", f"planar ({PLANAR['preset']} preset)",
                                 "mode convergence"),
        periods=report_study("data/studies/planar_periods.csv", f"planar ({PLANAR['preset']} preset)",
                             "periods against masses"),
    log:
        "logs/compute_planar_modes.log",
    params:
        overrides=[f"constants={PLANAR['preset']}", f"case={PLANAR_CASES[0]}", *OVERRIDES, *PLANAR["overrides"]],
    script:
        "../workflow/scripts/compute_planar_modes.py"


rule plot_planar:
    input:
        metrics=PLANAR_METRICS,
        periods=rules.compute_planar_modes.output.periods,
        code=RENDERING_CODE,
    output:
        **{name: report_study(path, f"planar ({PLANAR['preset']} preset)", name)
           for name, path in PLANAR_FIGURES.items()},
    log:
        "logs/plot_planar.log",
    script:
        "../workflow/scripts/plot_planar.py"


rule compute_tides:
    input:
        CONF,
        f"conf/constants/{TIDES['preset']}.yaml",
        f"conf/case/{TIDES_CASES[0]}.yaml",
        code=SIM_CODE + ANALYSIS_CODE,
    output:
        **{name: report_study(path, f"tides ({TIDES['preset']} preset)", name) for name, path in TIDES_TABLES.items()},
    log:
        "logs/compute_tides.log",
    params:
        settings=ANALYSIS["tides"],  # workflow/pipeline.yaml: taper ratios, resolutions, detuning
        overrides=[f"constants={TIDES['preset']}", f"case={TIDES_CASES[0]}", *OVERRIDES, *TIDES["overrides"]],
    script:
        "../workflow/scripts/compute_tides.py"


rule plot_tides:
    input:
        pearson=TIDES_TABLES["pearson"],
        code=RENDERING_CODE,
    output:
        **{name: report_study(path, f"tides ({TIDES['preset']} preset)", name) for name, path in TIDES_FIGURES.items()},
    log:
        "logs/plot_tides.log",
    script:
        "../workflow/scripts/plot_tides.py"


rule make_studies_report:
    input:
        metrics=TRANSIT_METRICS,
        **TRANSIT_FIGURES,
        control_metrics=CONTROL_METRICS,
        locus=rules.compute_control_locus.output.locus,
        best=rules.compute_control_locus.output.best,
        delay=rules.compute_control_locus.output.delay,
        **CONTROL_FIGURES,
        **{f"delay_{name}": path for name, path in CONTROL_DELAY_TABLES.items()},
        **CONTROL_DELAY_FIGURES,
        planar_metrics=PLANAR_METRICS,
        planar_modes=rules.compute_planar_modes.output.convergence,
        planar_period_table=rules.compute_planar_modes.output.periods,
        **{f"planar_{name}": path for name, path in PLANAR_FIGURES.items()},
        tides_metrics=TIDES_METRICS,
        **{f"tides_{name}": path for name, path in TIDES_TABLES.items()},
        **{f"tides_fig_{name}": path for name, path in TIDES_FIGURES.items()},
        code=ANALYSIS_CODE + RENDERING_CODE,
    output:
        report=report_study("report/STUDIES.md", "report", "STUDIES.md"),
    log:
        "logs/make_studies_report.log",
    script:
        "../workflow/scripts/make_studies_report.py"
