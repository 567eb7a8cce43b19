"""Issue 22, item 4: the forced response at the tidal lines against an independent frequency-domain solution.

tests/independent/tide_frequency.py (written without access to sepipe, its output tide_frequency.log) solves the
linear radial ribbon of the ``earth`` preset with cubic finite elements (6 to 96 per segment, converged to
5e-11; shooting and Richardson-extrapolated linear elements agree to 6e-11) under the exact tide of a Moon on a
circular equatorial orbit (D = 384,400 km, overhead at t = 0), and gives the steady-state harmonics
u = sum C_k cos(k w t), w = Omega - n, at the station and the counterweight. Here sepipe integrates its
nonlinear model for 10 days under the same Moon (a table built for it) from the equilibrium at t = 0, and a
least-squares fit with the ribbon's own first periods as nuisance terms gives the same C_k. They agree to
3e-5 of each (measured: at most 2.4e-5, C_1 at the station), about the size of the nonlinear terms u / L.
"""
import math

import numpy as np
import pytest

import sepipe
from sepipe.physics import thirdbody
from sepipe.physics.longitudinal.integrate import integrate
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.build import build_model
from sepipe.pipeline.parameters import to_params

D, N_MOON = 3.844e8, 2 * math.pi / (27.321661 * 86400.0)
# tide_frequency.log, P3 96/96 elements per segment: C_0 .. C_4 (m), S_k = 0; T1 (h) of the unforced ribbon
STATION = (25.91530433743, 13.04530070633, 98.10229340325, 40.45011672284, 42.16867372118)
COUNTERWEIGHT = (48.28923149991, 26.46386161665, 180.4722170537, 77.21079812036, 76.71082316949)
T1_H = 5.742876267
DAYS = 10.0


def _circular_moon(days):
    """The third-body block of a Moon on a circular equatorial orbit, overhead at t = 0 (theta0 = 0)."""
    t = -3600.0 + 3600.0 * np.arange(int(days * 24) + 6)
    tab = np.zeros((t.size, 6))
    tab[:, 0], tab[:, 1], tab[:, 3] = D * np.cos(N_MOON * t), D * np.sin(N_MOON * t), 1.496e11
    return thirdbody.pack(thirdbody.GM_MOON, 0.0, 0.0, t[0], 3600.0, tab)


def _harmonics(n_modes):
    cfg = sepipe.compose(["constants=earth", "model.basis=legendre_log", f"model.n_modes={n_modes}"])
    p0 = to_params(cfg)
    m0, m = build_model(cfg, p0), build_model(cfg, p0.with_(tide=_circular_moon(DAYS)))
    q_ref = solve_equilibrium(m0).q  # the ribbon without the tide: the C_k are displacements from it
    q_eq = solve_equilibrium(m).q
    periods = linear_modes(m, q_eq, 8).period
    tr = integrate(m, q_eq, np.zeros(m.n), DAYS * 86400.0, int(DAYS * 144) + 1, rtol=1e-10, atol_m=1e-6)
    w = p0.Omega - N_MOON
    cols = [np.ones_like(tr.t)]
    for om in [k * w for k in range(1, 7)] + list(2 * np.pi / periods):
        cols += [np.cos(om * tr.t), np.sin(om * tr.t)]
    X = np.column_stack(cols)
    out = {}
    for name, probe in (("station", m.probes["station"]), ("counterweight", m.probes["station"] + m.probes["upper"])):
        c, *_ = np.linalg.lstsq(X, probe @ tr.q - probe @ q_ref, rcond=None)
        out[name] = (np.array([c[0], *c[1:9:2]]), np.abs(c[2:10:2]))
    return out, linear_modes(m0, q_ref, 1).period[0] / 3600.0


@pytest.mark.parametrize("n_modes", [8, 12])
def test_tidal_harmonics_match_the_independent_frequency_domain_solution(n_modes):
    got, t1 = _harmonics(n_modes)
    assert t1 == pytest.approx(T1_H, rel=1e-8)
    for name, want in (("station", STATION), ("counterweight", COUNTERWEIGHT)):
        C, S = got[name]
        np.testing.assert_allclose(C, want, rtol=3e-5, err_msg=name)
        assert S.max() < 1e-3  # m: the response is in phase with the even forcing (0.56 mm measured)


@pytest.mark.slow
def test_frequency_domain_response_matches_a_year_in_the_time_domain():
    """The planar ribbon (N = 5, out of the plane) for a year under DE421's Moon and Sun: the run's harmonic fit
    (``tide_amplitude``) against the frequency-domain response of the same model (physics/planar/forced.py),
    each series' strongest line within 0.6 % (measured 0.43 % at most; K1 out of the plane at the station: 10.80 km
    against 10.85 km), every
    line above 10 % of its series' strongest within 8 % (measured: 6.3 % at most, K2 radially at the counterweight,
    two Rayleigh cells from S2 in a year)."""
    from sepipe.physics.planar import forced

    cfg = sepipe.compose(["constants=earth", "sim.duration_h=8760", "sim.output_step_min=60", "environment.moon=true",
                          "environment.sun=true", "model.dynamics=planar", "model.out_of_plane=true"])
    ds = sepipe.simulate(cfg)
    p = to_params(cfg)
    model = build_model(cfg, p.with_(tide=None))
    q = solve_equilibrium(model).q
    t = np.arange(0.0, 8760 * 3600.0, 3600.0)
    names, omegas, F = forced.split(forced.tidal_force(model, p.field, t), t, p.Omega)
    Q = forced.line_response(model, q, omegas, F)
    probes = {"station": model.probes["station"], "counterweight": model.probes["counterweight"]}
    comp = {"displacement": 0, "along_track": 1, "out_of_plane": 2}
    checked = 0
    for series in ds["series"].values:
        point, what = series.split("_", 1)
        freq = np.array([abs(probes[point] @ Q[names.index(line), comp[what]]) / 1e3 for line in ds["line"].values])
        fit = ds["tide_amplitude"].sel(series=series).values
        big = fit > 0.1 * fit.max()
        np.testing.assert_allclose(fit[big], freq[big], rtol=0.08, err_msg=series)
        top = int(np.argmax(fit))
        assert fit[top] == pytest.approx(freq[top], rel=6e-3), series
        checked += int(big.sum())
    assert checked >= 12
