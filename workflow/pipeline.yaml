# Snakemake settings of the full reproduction (`snakemake -j2`). The DAG test overrides these with
# tests/pipeline_tiny.yaml (N = 2, short runs).
presets: [thesis, consistent]
cases: [baseline, station_mass, counterweight_mass, climber_mass, climber_position, station_offset,
        convergence, convergence_fem]
# Hydra overrides appended to every simulation (empty for the full reproduction)
overrides: []
