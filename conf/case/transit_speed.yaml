# @package _global_
# Issue 10 / thesis 5.2: a 1 t climber from the ground to the station at four cruise speeds, started from the
# equilibrium with the climber parked on the ground; the run goes on 24 h (about 4 first-mode periods) after
# the arrival, so the residual oscillation about the final equilibrium is measured.
name: transit_speed
title: "Climber transit ground to station: cruise speed"
station:
  mass_t: 200.0
climber:
  motion: transit
  mass_kg: 1000.0
  start_at: ground
  end_at: station
  speed_km_h: 200.0
  ramp_min: 10.0
model:
  # 12 Legendre functions per segment. The residual at N = 12 against N = 24 (measured with sepipe.simulate,
  # thesis preset, issue 27): 0.98855 km against 0.99180 km at 200 km/h (0.33 % short; N = 16: 0.014 %), and
  # 2.39298 km against 2.39214 km at 500 km/h (0.035 % long); from N = 8 to 12 they change by 3.8 % and 2.7 %
  # (the two-climber cancellation at T1/2: 5 % from 8 to 12); see also tests/test_transit_methods.py
  basis: legendre
  n_modes: 12
sim:
  initial: equilibrium
  output_step_min: 10.0
  after_arrival_h: 24.0
sweep:
  key: climber.speed_km_h
  values: [50.0, 100.0, 200.0, 500.0]
