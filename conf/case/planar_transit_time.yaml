# @package _global_
# Issue 12, item 5: the libration a 2 t climber leaves after a ground-to-station climb against the trip's
# duration relative to the pendulum period (170.7 h in this preset): 100 km/h is 2.0 periods, 800 km/h 0.25.
name: planar_transit_time
title: "Planar model: residual libration against the transit time"
station:
  mass_t: 200.0
climber:
  motion: transit
  mass_kg: 2000.0
  start_at: ground
  end_at: station
  speed_km_h: 200.0
  ramp_min: 10.0
model:
  dynamics: planar
  basis: legendre_log
  n_modes: 6  # converged to 0.1 % on the libration (case planar_convergence)
sim:
  initial: equilibrium
  output_step_min: 10.0
  after_arrival_h: 24.0
sweep:
  key: climber.speed_km_h
  values: [100.0, 135.0, 200.0, 400.0, 800.0]
