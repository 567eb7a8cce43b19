# @package _global_
# Issue 11: the counterweight cases of thesis 4.4 (scale 0.909, 0.95, 1.05, 1.091 of the preset's counterweight,
# i.e. 300 .. 360 t in the thesis), started from rest (q = 0 is then not the equilibrium), free, with the
# anchor paid out in proportion to its tension and with the counterweight's winch, each at its optimal gain; 72 h.
name: control_counterweight
title: "Anchor and counterweight control after a counterweight change"
station:
  mass_t: 200.0
model:
  basis: legendre_log  # as control_offset.yaml
  n_modes: 12
sim:
  duration_h: 72.0
  output_step_min: 10.0
sweep:
  members:
    free_cw-0.909: [control.actuator=none, counterweight.scale=0.9090909090909091]
    anchor_cw-0.909: [control.actuator=anchor, counterweight.scale=0.9090909090909091]
    counterweight_cw-0.909: [control.actuator=counterweight, counterweight.scale=0.9090909090909091]
    free_cw-0.95: [control.actuator=none, counterweight.scale=0.95]
    anchor_cw-0.95: [control.actuator=anchor, counterweight.scale=0.95]
    counterweight_cw-0.95: [control.actuator=counterweight, counterweight.scale=0.95]
    free_cw-1.05: [control.actuator=none, counterweight.scale=1.05]
    anchor_cw-1.05: [control.actuator=anchor, counterweight.scale=1.05]
    counterweight_cw-1.05: [control.actuator=counterweight, counterweight.scale=1.05]
    free_cw-1.091: [control.actuator=none, counterweight.scale=1.0909090909090908]
    anchor_cw-1.091: [control.actuator=anchor, counterweight.scale=1.0909090909090908]
    counterweight_cw-1.091: [control.actuator=counterweight, counterweight.scale=1.0909090909090908]
