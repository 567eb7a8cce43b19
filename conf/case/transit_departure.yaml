# @package _global_
# Issue 10 / thesis 5.2 ("its speed in relation to the oscillation of the space station"): the thesis' start
# from rest (q = 0), so the station oscillates from t = 0, and the 1 t climber departs from the ground at eight
# times over one period of that oscillation. T1 = 5.754 h: first linear mode of the thesis preset with this
# case's model (`sepipe.modes(sepipe.compose(["constants=thesis", "case=transit_departure"]))`); the values
# are k T1 / 8, k = 0..7, and tests/test_transit_cases.py checks them against the computed T1.
defaults:
  - transit_speed
  - _self_

name: transit_departure
title: "Climber transit ground to station, departure over one station period"
sim:
  initial: rest
sweep:
  key: climber.depart_h
  values: [0.0, 0.71925, 1.4385, 2.15775, 2.877, 3.59625, 4.3155, 5.03475]
