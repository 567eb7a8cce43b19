# Stage 4, figures: the thesis' Figures 4.1-4.14 per preset, the convergence figure and the chapter-2 design
# curves -> figures/{preset}/, figures/design/ (PNG and PDF). The PNGs are items of `snakemake --report`
# (captions in workflow/report/), by preset and case.


rule plot_figures:
    input:
        config=[CONF, CONSTANTS],
        cases=expand("conf/case/{case}.yaml", case=FIGURE_CASES),
        runs=expand(rules.simulate_case.output[0], case=FIGURE_CASES, allow_missing=True),
        code=ANALYSIS_CODE + RENDERING_CODE + SIM_CODE,
    output:
        [report_figure(f"figures/{{preset}}/fig_{fig}.png", fig) if ext == "png"
         else f"figures/{{preset}}/fig_{fig}.{ext}" for fig in FIGURES for ext in ("png", "pdf")],
    log:
        "logs/plot_figures/{preset}.log",
    priority: 10  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    params:
        figures=FIGURES,
        outdir="figures/{preset}",
    script:
        "../workflow/scripts/plot_figures.py"


rule plot_convergence:
    input:
        csv=rules.compute_convergence.output.csv,
        code=ANALYSIS_CODE + RENDERING_CODE,
    output:
        png=report("figures/{preset}/convergence.png", caption="../workflow/report/convergence_figure.rst",
                   category="{preset}", subcategory="convergence", labels={"figure": "convergence"}),
        pdf="figures/{preset}/convergence.pdf",
    log:
        "logs/plot_convergence/{preset}.log",
    script:
        "../workflow/scripts/plot_convergence.py"


rule plot_design_figures:
    input:
        CONF,
        expand(CONSTANTS, preset=DESIGN_PRESETS),
        ANALYSIS_CODE + RENDERING_CODE + SIM_CODE,
    output:
        area_tension_png=report_design("figures/design/area_tension.png", "area and tension along the ribbon"),
        area_tension_pdf="figures/design/area_tension.pdf",
        counterweight_png=report_design("figures/design/counterweight_mass.png", "counterweight mass vs ribbon length"),
        counterweight_pdf="figures/design/counterweight_mass.pdf",
    log:
        "logs/plot_design_figures.log",
    priority: 5  # about its job-seconds (rules/simulate.smk: SIMULATE_PRIORITY)
    params:
        presets=DESIGN_PRESETS,
    script:
        "../workflow/scripts/plot_design_figures.py"
