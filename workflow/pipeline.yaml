# Snakemake settings of the full reproduction (`snakemake -j2`), validated against
# workflow/schemas/pipeline.schema.yaml at start. The DAG test overrides them with tests/pipeline_tiny.yaml
# (N = 2, short runs, reduced sweeps).
# thesis_printed = thesis constants + the printed equations' upper index read literally (reproduces the
# published periods; see docs/printed_equations.md)
presets: [thesis, consistent, thesis_printed]
# presets drawn in the design figures (area, tension, counterweight vs length): those with own constants
design_presets: [thesis, consistent]
cases: [baseline, station_mass, counterweight_mass, climber_mass, climber_position, station_offset,
        convergence, convergence_legendre, convergence_fem]
# Hydra overrides appended to every simulation (empty for the full reproduction)
overrides: []
# case -> the sweep values to run, a subset of the case's sweep.values (empty: every member)
sweep_values: {}
# studies beyond the thesis (report/STUDIES.md), each under one preset
studies:
  transit:  # moving climbers (thesis 5.2): speed, mass, upper ribbon, departure phase, two-climber spacing
    preset: thesis
    cases: [transit_speed, transit_mass, transit_upper, transit_departure, transit_pair]
    overrides: []
  control:  # Edwards' claim: anchor and counterweight winch; gain locus, delay, +40 km, counterweight, transit
    preset: consistent
    cases: [control_offset, control_counterweight, control_transit]
    overrides: []
  planar:  # the ribbon in the plane (issue 12): convergence, libration of climbs (time, mass, phasing, masses)
    preset: consistent
    cases: [planar_convergence, planar_transit_time, planar_transit_mass, planar_pair, planar_station_mass,
            planar_counterweight]
    overrides: []
  tides:  # the Moon's and the Sun's tides (issue 22): a lunar month in and out of the plane, earth preset
    preset: earth
    cases: [tides_month]
    overrides: []
# parameters of the analysis rules
analysis:
  convergence:
    # FEM meshes (elements per ribbon segment) whose linear modes are the convergence study's reference;
    # the two finest are Richardson-extrapolated (linear FEM: error ~ h^2)
    fem_modes_elements: [3000, 6000]
    # "converged": the change from N-1 to N stays below this (percent)
    tol_pct: 0.1
  climber_balance:
    # unstretched climber positions (km from the ground): start, stop (inclusive), step
    positions_km: [1000.0, 96000.0, 1000.0]
    # the converged static response: FEM with this many elements per segment (N = 5 assumed modes are
    # 17 % off at 2000 km), consistent preset (q = 0 exact equilibrium)
    preset: consistent
    n_elements: 500
  control_delay:
    # issue 27: the largest closed-loop growth against the sensor delay on three halved FEM meshes per delay
    # (the finest 20000 s / tau elements per segment, at most mesh_max) beside the continuum prediction; the
    # growth against the resolution at 10 s (FEM fem_elements; assumed modes, sine basis, n_modes, and
    # legendre_log N = 12, 24, 48)
    # (0.1 s is left out: its band needs about 200000 elements per segment, ten times mesh_max, and at the cap the
    # shift-invert search took 4 min per actuator for an unconverged number; the discrete rate depends on the mesh
    # through n_elements x tau, so 1 s at 20000 elements stands for 0.1 s at 200000)
    delays_s: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
    mesh_max: 20000
    fem_elements: [500, 1000, 2000, 4000]
    n_modes: [24, 48, 96, 150]
  tides:
    # issue 22: the linear planar ribbon's periods and steady tidal response against the taper ratio (through
    # constants.char_height_km; 5.676 is the earth preset's own), at two resolutions, and the out-of-plane
    # pendulum's detuning (K1 at the station) against the counterweight and the ribbon's length
    tapers: [1.5, 2.0, 2.5, 3.0, 4.0, 5.676, 8.0, 10.0, 12.0]
    resolutions: [8, 12]
    detuning:
      counterweight.scale: [0.8, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
      ribbon.length_km: [70000.0, 80000.0, 90000.0, 100000.0, 110000.0, 120000.0]
