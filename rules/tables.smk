# Stage 3, tables: the thesis' Tables 4.1-4.4 and the design table per preset, and the convergence study
# (both bases in N against FEM) -> data/tables/{preset}/. The CSVs are items of `snakemake --report`
# (workflow/report/thesis_table.rst), by preset and the case each table comes from.


rule make_tables:
    input:
        CONF,
        CONSTANTS,
        station_mass=case_metrics("station_mass"),
        counterweight_mass=case_metrics("counterweight_mass"),
        climber_mass=case_metrics("climber_mass"),
        code=ANALYSIS_CODE + RENDERING_CODE + SIM_CODE,
    output:
        **{f"{t}_{ext}": report_table(f"data/tables/{{preset}}/{t}.csv", t) if ext == "csv"
           else f"data/tables/{{preset}}/{t}.{ext}" for t in TABLES for ext in ("csv", "md")},
    log:
        "logs/make_tables/{preset}.log",
    script:
        "../workflow/scripts/make_tables.py"


rule compute_convergence:
    input:
        CONF,
        CONSTANTS,
        "conf/case/convergence_fem.yaml",
        convergence=case_metrics("convergence"),
        convergence_legendre=case_metrics("convergence_legendre"),
        convergence_fem=case_metrics("convergence_fem"),
        code=ANALYSIS_CODE + RENDERING_CODE + SIM_CODE,  # the FEM reference modes use the core
    output:
        csv=report_table("data/tables/{preset}/convergence.csv", "convergence"),
        md="data/tables/{preset}/convergence.md",
        summary="data/tables/{preset}/convergence_summary.csv",
    log:
        "logs/compute_convergence/{preset}.log",
    params:
        overrides=OVERRIDES,
        fem_modes_elements=ANALYSIS["convergence"]["fem_modes_elements"],
        tol_pct=ANALYSIS["convergence"]["tol_pct"],
    script:
        "../workflow/scripts/compute_convergence.py"
