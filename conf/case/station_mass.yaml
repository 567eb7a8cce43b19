# @package _global_
# Thesis 4.2-4.3, Tables 4.1-4.2, Figs. 4.1-4.4: station mass sweep from rest.
name: station_mass
title: "Station-mass sweep, from rest"
station:
  mass_t: 50.0
sweep:
  key: station.mass_t
  values: [50.0, 100.0, 200.0, 300.0, 400.0, 500.0]
