# @package _global_
# Issue 12, item 5: two 1 t climbers, ground to station at 500 km/h, the second departing spacing_h after the
# first. Spacings 0, 1/4, 1/2 and 3/4 of the pendulum period (170.70 h, this preset's; case planar_transit_time):
# at half a period the second climber's libration cancels the first's (Cohen and Misra 2009).
name: planar_pair
title: "Planar model: two climbers phased to cancel the residual libration"
station:
  mass_t: 200.0
climber:
  motion: transit
  mass_kg: 1000.0
  count: 2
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
  key: climber.spacing_h
  values: [0.0, 42.675, 85.35, 128.025]
