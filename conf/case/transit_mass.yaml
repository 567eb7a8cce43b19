# @package _global_
# Issue 10 / thesis 5.2: climbers of increasing mass from the ground to the station at 200 km/h, up to the
# mass whose extra tension trips the stress flag (ribbon stress above (1 + sim.stress_margin) E eps0).
defaults:
  - transit_speed
  - _self_

name: transit_mass
title: "Climber transit ground to station at 200 km/h: climber mass"
sweep:
  key: climber.mass_kg
  values: [100.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0, 20000.0, 30000.0, 50000.0]
