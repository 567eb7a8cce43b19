# @package _global_
# Issue 11 (Edwards' claim, thesis ch. 2): the station started 40 km above its equilibrium (thesis 4.7,
# Fig. 4.14), free and with the anchor paid out in proportion to its tension (control.actuator=anchor), at the
# optimal gain (null: computed per run) and at a lower and a higher gain; 72 h.
name: control_offset
title: "Anchor control of the +40 km start"
station:
  mass_t: 200.0
model:
  # legendre_log: the anchor tension is a slope at the ground, where this basis converges fastest; the
  # closed-loop first mode agrees with an independent continuum solver to 1e-9 at N = 8 (tests/test_anchor.py)
  basis: legendre_log
  n_modes: 12
sim:
  initial_station_offset_km: 40.0
  initial_shape: static_load
  duration_h: 72.0
  output_step_min: 10.0
sweep:
  members:
    free: [control.actuator=none]
    anchor: [control.actuator=anchor]
    anchor_gain_0.05: [control.actuator=anchor, control.gain=0.05]
    anchor_gain_1: [control.actuator=anchor, control.gain=1.0]
