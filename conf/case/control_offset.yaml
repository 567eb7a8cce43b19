# @package _global_
# Issue 11 (Edwards' claim, thesis ch. 2): the station started 40 km above its equilibrium (thesis 4.7,
# Fig. 4.14), free, with the anchor paid out in proportion to its tension (control.actuator=anchor) and with
# the counterweight's winch (control.actuator=counterweight): each at its optimal gain (null: computed per
# run), a lower and a higher gain, a 2 m/s rate limit and a 10 s sensor delay, and the anchor with a 10 km
# stroke; 72 h.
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
    anchor_rate_2: [control.actuator=anchor, control.max_rate_m_s=2.0]
    anchor_stroke_10: [control.actuator=anchor, control.max_stroke_km=10.0]
    anchor_delay_10: [control.actuator=anchor, control.delay_s=10.0]
    counterweight: [control.actuator=counterweight]
    counterweight_gain_0.5: [control.actuator=counterweight, control.gain=0.5]
    counterweight_gain_5: [control.actuator=counterweight, control.gain=5.0]
    counterweight_rate_2: [control.actuator=counterweight, control.max_rate_m_s=2.0]
    counterweight_delay_10: [control.actuator=counterweight, control.delay_s=10.0]
