# @package _global_
# Issue 12, item 5: libration against the climber's mass (Cohen and Misra 2009: proportional to it), ground to
# station at 500 km/h. 4 t is below the 6.3 t whose weight equals the 61.6 kN tension at the ground.
name: planar_transit_mass
title: "Planar model: libration against the climber mass"
station:
  mass_t: 200.0
climber:
  motion: transit
  mass_kg: 1000.0
  start_at: ground
  end_at: station
  speed_km_h: 500.0
  ramp_min: 10.0
model:
  dynamics: planar
  basis: legendre_log
  n_modes: 6
sim:
  initial: equilibrium
  output_step_min: 10.0
  after_arrival_h: 24.0
sweep:
  key: climber.mass_kg
  values: [500.0, 1000.0, 2000.0, 4000.0]
