# @package _global_
# Issue 10: two 1 t climbers on the same trip (ground to station, 200 km/h), the second leaving
# climber.spacing_h after the first. A spacing of half the first period T1 = 5.754 h (thesis preset, see
# transit_departure.yaml) should cancel the oscillation each climber's start and stop excite.
defaults:
  - transit_speed
  - _self_

name: transit_pair
title: "Two climbers ground to station: spacing"
climber:
  count: 2
sweep:
  key: climber.spacing_h
  values: [0.0, 1.4385, 2.877, 4.3155, 5.754]
