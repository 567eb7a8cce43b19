# @package _global_
# Issue 12, item 6: the libration of a 2 t climb (ground to station, 500 km/h) against the counterweight's
# mass, as a multiple of the design value of eq. 2.13 (the station then leaves GEO; the equilibrium is solved).
name: planar_counterweight
title: "Planar model: climber-induced libration against the counterweight mass"
station:
  mass_t: 200.0
climber:
  motion: transit
  mass_kg: 2000.0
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
  key: counterweight.scale
  values: [0.95, 1.0, 1.1, 1.25]
