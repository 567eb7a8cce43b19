# @package _global_
# Issue 11, item 4: a 1 t climber from the ground to the station at 500 km/h (as transit_speed's fastest
# member, here in the control study's preset), started from the equilibrium with the climber parked on the
# ground, 24 h after the arrival; free, with the anchor and with the counterweight's winch, each at its optimal
# gain. The actuators answer the oscillation about the climber's quasi-static state (docs/derivation.md, 10,
# AC14), not its weight.
name: control_transit
title: "Anchor and counterweight control of a climber transit"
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
  basis: legendre_log  # as control_offset.yaml
  n_modes: 12
sim:
  initial: equilibrium
  output_step_min: 10.0
  after_arrival_h: 24.0
sweep:
  members:
    free: [control.actuator=none]
    anchor: [control.actuator=anchor]
    counterweight: [control.actuator=counterweight]
