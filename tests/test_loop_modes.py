"""Issue 27: the closed-loop modes of the delayed tension loop on any discretization (sepipe.physics.control.loop_modes),
the continuum prediction (sepipe.physics.control.reflection), the margins against a wrong k_b or tension gain
(sepipe.analysis.control_margins) and sepipe.modes with control.actuator."""
import dataclasses

import numpy as np
import pytest

import sepipe
from sepipe.analysis import control_margins, delay_study
from sepipe.physics.control import actuator, loop_growth, loop_modes, reflection
from sepipe.physics.params import HOUR
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.control_run import feedback
from sepipe.pipeline.parameters import to_params

CASE = ["constants=consistent", "case=control_offset"]
G_ANCHOR, G_CW = 0.17793283232106274, 1.849999894847029  # the ideal-sensor optima (data/studies/control_best_gain.csv)


def _built(extra):
    cfg = sepipe.compose([*CASE, *extra])
    model = sepipe.build_model(cfg)
    return cfg, model, solve_equilibrium(model).q


def _impedance(model, site):
    return actuator.impedance(model.params, 0.0 if site == "anchor" else model.params.L0)


@pytest.fixture(scope="module")
def dense():
    return _built(["model.n_modes=8"])


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
@pytest.mark.parametrize("delay", [0.0, 30.0])
def test_the_sparse_loop_is_the_actuator_systems_state_matrix(dense, site, delay):
    """Same eigenvalues as ActuatorSystem.state_matrix (AC7, AC12), which inverts M_b: to 1e-8 relative."""
    cfg, model, q = dense
    fb = dataclasses.replace(feedback(cfg, 0.3), delay_s=delay)
    ref = np.linalg.eigvals(actuator.ActuatorSystem(model, fb, q, site=site).state_matrix())
    ref = ref[ref.imag >= 0]
    lam = loop_modes.eigenvalues(loop_modes.loop(model, q, site, _impedance(model, site), 0.3, delay_s=delay,
                                                 centering_s=fb.centering_s))
    assert lam.size == ref.size
    assert max(np.min(np.abs(lam - r)) / abs(r) for r in ref) < 1e-8


def test_the_reflection_band_and_a_rate_independent_of_the_delay():
    """|r| > 1 exactly where Re(g H) < 0: 4 tan(pi/8) < omega tau < 4 tan(3 pi/8) for four lags (AC18); the
    anchor's predicted rate (AC21) is the same for tau = 0.1 .. 1000 s (to 1e-9: no counterweight mobility)."""
    om = np.linspace(0.01, 20.0, 20001)
    grows = np.abs(reflection.actuator_reflection(om, 0.3, 1.0)) > 1.0
    assert om[grows].min() == pytest.approx(4 * np.tan(np.pi / 8), abs=2e-3)
    assert om[grows].max() == pytest.approx(4 * np.tan(3 * np.pi / 8), abs=2e-3)
    p = to_params(sepipe.compose(CASE))
    rates = [reflection.predict(p, "anchor", G_ANCHOR, tau).growth_rate for tau in (0.1, 1.0, 10.0, 1000.0)]
    assert np.ptp(rates) < 1e-9 * rates[0]
    assert rates[0] * HOUR == pytest.approx(0.1776, abs=1e-4)  # ln 1.1312 / 2497.6 s, measured


def test_the_scan_finds_the_dense_spectrums_fastest_mode():
    """At a state small enough for every eigenvalue (FEM, 250 elements, tau = 30 s), the shift-invert scan
    near the predicted band finds the same fastest mode (to 1e-9 relative)."""
    cfg, model, q = _built(["model.method=fem", "model.n_elements=250"])
    lp = loop_modes.loop(model, q, "anchor", _impedance(model, "anchor"), G_ANCHOR, delay_s=30.0,
                         centering_s=cfg.control.centering_h * HOUR, servo_ideal=True)
    full = loop_growth.largest_growth(lp, model.params, "anchor", G_ANCHOR, 30.0)
    assert full.complete
    pr = reflection.predict(model.params, "anchor", G_ANCHOR, 30.0)
    found = []
    for om in pr.omega * np.array(loop_growth.SPREAD):  # what largest_growth does for a large state
        lam = loop_modes.eigenvalues_near(lp, complex(pr.growth_rate, om), 8)
        found.append(lam[np.argmax(lam.real)].real)
    assert max(found) == pytest.approx(full.rate, rel=1e-9)


@pytest.mark.slow
def test_fem_growth_converges_to_the_continuum_prediction():
    """tau = 10 s, anchor at g*: FEM with the ideal servo on 500, 1000, 2000 elements, against ln|r|max / T_rt
    = 0.1776 1/h (AC21). The error shrinks with each halving of the mesh and the finest is within 2 %
    (measured: 0.1883, 0.1813, 0.1790). About 40 s."""
    p = None
    errors = []
    for ne in (500, 1000, 2000):
        built = _built(["model.method=fem", f"model.n_elements={ne}"])
        p = built[1].params
        g = delay_study.growth_of(built, "anchor", G_ANCHOR, 10.0, servo_ideal=True)["max_growth_per_h"]
        errors.append(g / (reflection.predict(p, "anchor", G_ANCHOR, 10.0).growth_rate * HOUR) - 1.0)
    assert errors[0] > errors[1] > errors[2] > 0.0 and errors[2] < 0.02


def test_the_compensation_margin_is_the_centering_over_the_static_rise(dense):
    """The slow root grows once kappa = (1 + e) k_b + C / t_c falls below k_b: at e = -C / (t_c k_b) (AC23),
    6.1 % for the anchor and 55.5 % for the counterweight; an over-reading tension sensor by the same share."""
    cfg, model, q = dense
    tc = cfg.control.centering_h * HOUR
    for site, g in (("anchor", G_ANCHOR), ("counterweight", G_CW)):
        lp = loop_modes.loop(model, q, site, _impedance(model, site), g, centering_s=tc)
        expected = lp.c / (tc * lp.static_rise)
        assert control_margins.margin(model, q, site, g, tc, "kb_error", -1.0) == pytest.approx(expected, abs=2e-4)
        assert control_margins.margin(model, q, site, g, tc, "sensor_gain_error", 1.0) == pytest.approx(
            expected, abs=2e-4)
        assert np.isnan(control_margins.margin(model, q, site, g, tc, "kb_error", 1.0))
    assert control_margins.margin(model, q, "anchor", G_ANCHOR, tc, "kb_error", -1.0) == pytest.approx(0.0613,
                                                                                                      abs=5e-4)


def test_modes_api_with_an_actuator_agrees_between_assumed_modes_and_fem():
    """sepipe.modes with control.actuator: period, damping_ratio, growth_rate, longest natural period first; the
    ideal-sensor first oscillating mode of the counterweight agrees between legendre_log N = 12 and FEM 400
    elements to 1e-3 (FEM's error ~ h^2)."""
    out = {}
    for extra in (["model.n_modes=12"], ["model.method=fem", "model.n_elements=400"]):
        ds = sepipe.modes(sepipe.compose([*CASE, "control.actuator=counterweight", f"control.gain={G_CW}",
                                          *extra]))
        for name in ("period", "damping_ratio", "growth_rate"):
            assert name in ds and ds[name].dims == ("mode",)
        assert np.all(np.diff(ds["natural_period"].values) <= 0)
        assert float(ds.attrs["max_growth_rate"]) < 1e-8  # ideal sensor: the dashpot is passive
        osc = ds.where(np.isfinite(ds["period"]), drop=True)
        out[extra[0]] = (float(osc["period"][0]), float(osc["damping_ratio"][0]))
    (pa, za), (pf, zf) = out.values()
    assert pf == pytest.approx(pa, rel=1e-3) and zf == pytest.approx(za, rel=1e-3)
    assert pa == pytest.approx(5.08, abs=0.01) and za == pytest.approx(0.147, abs=1e-3)  # derivation.md, 10


@pytest.mark.parametrize("change, key", [
    (["control.actuator=anchor", "control.sensor_stages=0"], "control.sensor_stages"),
    (["control.actuator=anchor", "control.sensor_stages=65"], "control.sensor_stages"),
])
def test_bad_sensor_stages_names_the_key(change, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.compose(["constants=consistent", *change])


@pytest.mark.slow
@pytest.mark.parametrize("site, gain", [("anchor", G_ANCHOR), ("counterweight", G_CW)])
def test_a_one_lag_sensor_keeps_every_mode_decaying(site, gain):
    """AC24: with one lag Re(g H) > 0 at every frequency, so with the ideal servo no mode grows (round-off only,
    below 1e-6 1/h), while four lags of the same mean delay make a mode grow at about sigma_max (FEM, 120
    elements, tau = 100 s: the band is resolved at n_elements x tau = 12000 s; complete spectrum). 10-40 s."""
    cfg, model, q = _built(["model.method=fem", "model.n_elements=120"])
    tc = cfg.control.centering_h * HOUR
    rates = {}
    for k in (1, 4):
        lp = loop_modes.loop(model, q, site, _impedance(model, site), gain, delay_s=100.0, stages=k,
                             centering_s=tc, servo_ideal=True)
        rates[k] = loop_modes.eigenvalues(lp).real.max() * HOUR
    assert rates[1] < 1e-6
    assert rates[4] > 0.5 * reflection.predict(model.params, site, gain, 100.0).growth_rate * HOUR
