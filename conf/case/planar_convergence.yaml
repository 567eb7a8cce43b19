# @package _global_
# Issue 12, item 2: convergence in N of the planar model (model.dynamics=planar, docs/derivation.md 11) on the
# libration a climb leaves: a 2 t climber from the ground to the station at 200 km/h (173 h, about one pendulum
# period), 10 days in all, started from the equilibrium with the climber parked on the ground. The same run is
# the `make bench` planar case (at the N this study finds converged to 0.1 %).
name: planar_convergence
title: "Planar model: convergence in N on the libration of a ground-to-GEO climb"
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
  n_modes: 6
sim:
  initial: equilibrium
  duration_h: 240.0
  output_step_min: 10.0
sweep:
  key: model.n_modes
  values: [2, 3, 4, 5, 6, 7, 8]
