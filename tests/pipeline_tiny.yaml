# Tiny configuration of the DAG test (tests/test_pipeline.py): every rule runs, on short coarse runs.
# The sweeps keep the members the figures need (m_s = 50 and 500 t, all counterweights and climbers);
# climber_position feeds no table or figure and is left out.
presets: [thesis, consistent]
cases: [baseline, station_mass, counterweight_mass, climber_mass, station_offset, convergence, convergence_legendre, convergence_fem]
overrides: [model.n_modes=2, sim.duration_h=2, sim.output_step_min=5]
sweep_values:
  station_mass: [50.0, 200.0, 500.0]
  convergence: [1, 2, 3]
  convergence_legendre: [1, 2, 3]
  convergence_fem: [25, 50]
  transit_speed: [500.0]
  transit_mass: [1000.0]
  transit_upper: [descend]
  transit_departure: [0.0, 2.877]
  transit_pair: [0.0, 2.877]
  control_offset: [free, anchor, counterweight]
  control_counterweight: [free_cw-0.95, anchor_cw-0.95]
  control_transit: [free, counterweight]
  planar_convergence: [2, 3]
  planar_transit_time: [400.0, 800.0]
  planar_transit_mass: [1000.0]
  planar_pair: [0.0, 85.35]
  planar_station_mass: [200.0]
  planar_counterweight: [1.0]
  tides_month: [8]
# the studies on short trips: 3000 km below the station (upper ribbon: 1000 km below the counterweight)
studies:
  transit:
    preset: thesis
    cases: [transit_speed, transit_mass, transit_upper, transit_departure, transit_pair]
    overrides: [climber.start_at=null, climber.start_km=31617, sim.after_arrival_h=6]
  control:
    preset: consistent
    cases: [control_offset, control_counterweight, control_transit]
    case_overrides:  # the transit case on a short trip
      control_transit: [climber.end_km=3000, sim.after_arrival_h=1]
  planar:  # 3000 km climbs, 1 h after the arrival
    preset: consistent
    cases: [planar_convergence, planar_transit_time, planar_transit_mass, planar_pair, planar_station_mass,
            planar_counterweight]
    overrides: [climber.end_at=null, climber.end_km=3000, sim.after_arrival_h=1]
  tides:  # 30 h: M2, K1 and M3 separated
    preset: earth
    cases: [tides_month]
    overrides: [sim.duration_h=30]
analysis:
  convergence:
    fem_modes_elements: [100, 200]
  control_delay:  # two long delays on coarse meshes (dense spectra)
    delays_s: [300.0, 1000.0]
    mesh_max: 160
    fem_elements: [40, 80]
    n_modes: [8, 12]
  tides:  # two taper ratios, N = 3 and 4, one detuning key
    tapers: [2.0, 5.676]
    resolutions: [3, 4]
    detuning:
      counterweight.scale: [1.0, 4.0]
