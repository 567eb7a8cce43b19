# @package _global_
# Issue 12, item 6 (thesis 5.2: "the effect of the space station's mass ... for the in-plane motion"): the
# libration of a 2 t climb (ground to station, 500 km/h) against the station's mass. The in-plane periods
# against the station and counterweight masses are rule compute_planar_modes' table.
name: planar_station_mass
title: "Planar model: climber-induced libration against the station mass"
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
  key: station.mass_t
  values: [50.0, 200.0, 1000.0, 3000.0]
