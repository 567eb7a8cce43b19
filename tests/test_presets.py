"""The constants presets: what each one is for (README, "Which preset answers which question").

* ``earth``: the consistent preset with the Earth's sidereal day. Its GEO radius must be the standard
  geostationary radius, and q = 0 an exact equilibrium as in ``consistent``.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import sepipe
from sepipe.physics.params import SIDEREAL_DAY_H
from sepipe.physics.longitudinal.shooting import shooting_periods
from sepipe.physics.longitudinal.statics import force_scale
from sepipe.pipeline.parameters import to_params


def test_sidereal_day_is_the_iers_value():
    # IERS Conventions (2010), table 1.1: nominal mean rotation rate 7.292115e-5 rad/s (one turn relative to
    # the stars, 86164.099 s). The sidereal day 86164.0906 s is measured against the precessing equinox,
    # 0.0084 s shorter: 1.2e-7 relative, far below anything the ribbon model resolves.
    omega_iers = 7.292115e-5
    assert 2 * math.pi / (SIDEREAL_DAY_H * 3600.0) == pytest.approx(omega_iers, rel=2e-7)


def test_earth_preset_geo_radius_is_the_geostationary_radius():
    p = to_params(sepipe.compose(["constants=earth"]))
    # the geostationary radius 42164.17 km (Vallado, Fundamentals of Astrodynamics, 4th ed., sec. 2.2,
    # with GM = 398600.4418 km^3/s^2); this preset's GM = 398600.44 shifts it by 1.2e-8 relative
    assert p.R_G / 1e3 == pytest.approx(42164.17, abs=0.01)
    assert p.Omega == pytest.approx(7.292115e-5, rel=2e-7)
    # everything else is derived as in the consistent preset, so the station sits at R_G (eq. 2.15)
    assert p.station_radius == pytest.approx(p.R_G, rel=1e-14)


def test_earth_preset_q0_is_an_exact_equilibrium():
    cfg = sepipe.compose(["constants=earth"])
    m = sepipe.build_model(cfg)
    # round-off level, as for `consistent` (test_dynamics: 3.6e-15 at N = 5)
    assert np.linalg.norm(m.generalized_force(np.zeros(m.n))) / force_scale(m) < 1e-12


def test_earth_preset_first_period_matches_the_independent_shooting_solution():
    cfg = sepipe.compose(["constants=earth", "model.method=fem", "model.n_elements=3000"])
    fem = float(sepipe.modes(cfg)["period"].values[0])
    shoot = shooting_periods(to_params(cfg), n=1)[0] / 3600.0
    # two methods: FEM (error ~ h^2; measured 9.6e-8 relative at 3000 elements against the h -> 0 extrapolation,
    # consistent preset, data/tables/consistent/convergence.csv) and shooting
    assert fem == pytest.approx(shoot, rel=1e-6)
    # and it differs from the 24 h `consistent` preset by more than that: the preset matters
    other = float(sepipe.modes(sepipe.compose(["constants=consistent", "model.method=fem",
                                               "model.n_elements=3000"]))["period"].values[0])
    assert abs(fem / other - 1) > 1e-3
