# Snakemake settings of the full reproduction (`snakemake -j2`). The DAG test overrides these with
# tests/pipeline_tiny.yaml (N = 2, short runs, reduced sweeps).
# thesis_printed = thesis constants + the printed equations' upper index read literally (reproduces the
# published periods; see docs/printed_equations.md)
presets: [thesis, consistent, thesis_printed]
# presets drawn in the design figures (area, tension, counterweight vs length): those with own constants
design_presets: [thesis, consistent]
cases: [baseline, station_mass, counterweight_mass, climber_mass, climber_position, station_offset,
        convergence, convergence_fem]
# Hydra overrides appended to every simulation (empty for the full reproduction)
overrides: []
# case -> the sweep values to run, a subset of the case's sweep.values (empty: every member)
sweep_values: {}
# FEM meshes (elements per ribbon segment) whose linear modes are the convergence study's reference
fem_modes_elements: [500, 3000]
