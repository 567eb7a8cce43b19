# @package _global_
# Issue 10 / thesis 5.2 ("the climber located on the upper ribbon"): a 1 t climber at 200 km/h from the
# station to the counterweight, and back down from the counterweight to the station.
defaults:
  - transit_speed
  - _self_

name: transit_upper
title: "Climber transit on the upper ribbon, up and down"
sweep:
  key: null
  values: []
  members:
    ascend: [climber.start_at=station, climber.end_at=counterweight]
    descend: [climber.start_at=counterweight, climber.end_at=station]
