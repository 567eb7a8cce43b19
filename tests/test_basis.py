"""Shape-function families of the assumed modes (model.basis: sine | legendre | legendre_log).

References (all computed here, independent of the assumed modes): linear FEM (sepipe.physics.discretization.fem,
piecewise-linear hats) Richardson-extrapolated from 2000/4000 elements per segment (linear FEM converges as
h^2: error ratio 1000->2000 vs 2000->4000 measured 4.000; the extrapolation matches sepipe.physics.longitudinal.shooting
to 1.6e-11 and 4000/8000 to 2.3e-11), and a 24 h FEM run (200 elements, within 1.4e-5 of 1600 elements).

Measured first-period errors vs that FEM reference, consistent preset, m_s = 200 t (table and command in
docs/derivation.md, "Hierarchical Legendre basis"):
    N            3        5        8        10       12
    sine      -3.0e-2  -1.7e-2  -1.1e-2  -7.8e-3  -6.1e-3     (algebraic)
    legendre  -1.3e-2  -1.7e-3  -5.8e-5  -5.5e-6  -4.8e-7     (x0.29-0.37 per added function)
    leg._log  -1.6e-4  -1.9e-6  -7.0e-10 +8.7e-12 +1.1e-11    (at the reference's own 1e-11 floor)
"""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from hydra.errors import ConfigCompositionException
from numpy.polynomial import legendre as npleg

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.discretization import bases
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.discretization.model import Model
from sepipe.pipeline.parameters import to_params

CONSISTENT = ["constants=consistent", "station.mass_t=200", "model.n_linear_modes=3"]
FAMILIES = ("sine", "legendre", "legendre_log")


def periods(overrides, N=None, basis=None):
    """First three linear periods (h) from sepipe.modes (about the static equilibrium)."""
    extra = ([f"model.n_modes={N}"] if N else []) + ([f"model.basis={basis}"] if basis else [])
    return sepipe.modes(sepipe.compose(list(overrides) + extra))["period"].values[:3]


def fem_reference(overrides):
    """Richardson extrapolation T4000 + (T4000 - T2000) / 3 of sepipe.modes with linear FEM (h)."""
    T2, T4 = (periods(list(overrides) + ["model.method=fem", f"model.n_elements={ne}"]) for ne in (2000, 4000))
    return T4 + (T4 - T2) / 3.0


@pytest.fixture(scope="module")
def ref():
    return fem_reference(CONSISTENT)


@pytest.fixture(scope="module")
def errors(ref):
    """Relative errors of the first three periods vs FEM, {basis: array (N = 1..12, 3)} (NaN: no such mode)."""
    out = {}
    for basis in ("sine", "legendre", "legendre_log"):
        rows = []
        for N in range(1, 13):
            T = periods(CONSISTENT, N, basis)
            rows.append(np.concatenate([T / ref[:T.size] - 1.0, np.full(3 - T.size, np.nan)]))
        out[basis] = np.array(rows)
    return out


# --- the functions themselves ---------------------------------------------------------------------------

def test_legendre_functions_match_numpy_legendre():
    # Independent source: numpy.polynomial.legendre (P_k by its own recurrence and legval).
    xi = np.linspace(0.0, 1.0, 57)
    x = 2.0 * xi - 1.0
    vals = bases.legendre_values(xi, 9)
    slopes = bases.legendre_slopes(xi, 9)
    np.testing.assert_array_equal(vals[:, 0], xi)  # psi_1 = xi
    np.testing.assert_array_equal(slopes[:, 0], 1.0)
    for k in range(2, 10):
        c = np.zeros(k + 1); c[k] = 1.0; c[k - 2] = -1.0
        expect = npleg.legval(x, c) / np.sqrt(2.0 * (2 * k - 1))
        np.testing.assert_allclose(vals[:, k - 1], expect, rtol=0, atol=1e-14)
        # d/dxi = 2 d/dx (chain rule), d/dx from numpy's legder
        np.testing.assert_allclose(slopes[:, k - 1], 2.0 * npleg.legval(x, npleg.legder(c)) / np.sqrt(2.0 * (2 * k - 1)),
                                   rtol=0, atol=1e-12)
    # the printed_index block (indices N+1..2N) is the same sequence, shifted
    np.testing.assert_array_equal(bases.legendre_values(xi, 4, 6), vals[:, 5:9])


def test_legendre_bubble_slopes_are_orthonormal():
    # Source: int_{-1}^{1} P_m P_n dx = 2 / (2n + 1) delta_mn, so with d psi_k / dxi = sqrt(2(2k-1)) P_{k-1}
    # the Gram matrix of the bubble slopes over xi in [0, 1] is exactly 2 I. A wrong scaling breaks it.
    x, w = np.polynomial.legendre.leggauss(30)
    xi, w = 0.5 * (x + 1.0), 0.5 * w
    S = bases.legendre_slopes(xi, 12)[:, 1:]
    np.testing.assert_allclose((S.T * w) @ S, 2.0 * np.eye(11), rtol=0, atol=1e-13)


@pytest.mark.parametrize("basis", FAMILIES)
def test_slopes_are_derivatives_and_end_values_are_values_at_one(p_consistent, basis):
    # Central differences of the values (step 1e-6, truncation ~1e-10 * phi''') must match the slopes; the end
    # values must be the values at xi = 1, and every function must vanish at the fixed end xi = 0.
    low, up = assumed_modes.segments(p_consistent, basis)
    xi = np.linspace(0.01, 0.99, 23)
    h = 1e-6
    for seg in (low, up):
        for first in (1, 7):
            fd = (seg.values(xi + h, 6, first) - seg.values(xi - h, 6, first)) / (2 * h)
            s = seg.slopes(xi, 6, first)
            assert np.max(np.abs(fd - s)) < 1e-6 * np.max(np.abs(s))
            np.testing.assert_allclose(seg.values([1.0], 6, first)[0], seg.end_values(6, first), rtol=0, atol=1e-14)
            np.testing.assert_allclose(seg.values([0.0], 6, first)[0], 0.0, rtol=0, atol=1e-15)
    if basis != "sine":  # the linear function carries the end value, the bubbles are exactly 0 there
        np.testing.assert_array_equal(low.end_values(6), [1, 0, 0, 0, 0, 0])


def test_unknown_basis_is_rejected(p_consistent):
    with pytest.raises(ValueError, match="basis: must be one of"):
        assumed_modes.build(p_consistent, 3, basis="chebyshev")
    with pytest.raises(ConfigCompositionException):  # Hydra: not a member of the Basis enum
        sepipe.compose(["model.basis=chebyshev"])


@pytest.mark.parametrize("basis", ["legendre", "legendre_log"])
def test_probes_fields_and_climber_row_use_the_basis(compose_params, basis):
    # The climber sits at xi_2 = 0.25 exactly, a node of the 41-point field grid: its J row must be the
    # station row plus the upper field there; the fields must end on the probes. A probe, field or
    # climber row left in the sine basis breaks one of these.
    p0 = compose_params(["constants=consistent"])
    d_e = (p0.L01 + 0.25 * p0.L02) / 1e3
    cfg = sepipe.compose(["constants=consistent", "climber.mass_kg=1000", f"climber.position_km={d_e!r}",
                          f"model.basis={basis}", "model.n_modes=6"])
    m = sepipe.build_model(cfg)
    pr, f = m.probes, m.fields
    np.testing.assert_allclose(pr["climber"], pr["station"] + f["upper"][10], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(f["lower"][-1], pr["station"])
    np.testing.assert_array_equal(f["upper"][-1], pr["upper"])
    np.testing.assert_array_equal(f["lower"][0], 0.0)
    np.testing.assert_array_equal(pr["station"], np.eye(12)[0])  # a_1 is the station displacement
    np.testing.assert_array_equal(pr["upper"], np.eye(12)[6])  # b_1 the counterweight's, relative
    np.testing.assert_array_equal(pr["counterweight"], pr["station"] + pr["upper"])


def test_sine_is_the_default_and_unchanged(p_thesis):
    # model.basis defaults to sine, and sepipe.build_model's default equals the sine build (bit-for-bit).
    cfg = sepipe.compose(["constants=thesis"])
    assert cfg.model.basis == "sine"  # Basis is a str Enum
    a, b = sepipe.build_model(cfg), assumed_modes.build(p_thesis, 5, basis="sine")
    for name in ("M", "K", "J", "D", "w", "r0", "c_el", "g_el"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(b.probes["station"], [1, -1, 1, -1, 1, 0, 0, 0, 0, 0])  # (-1)^(i+1)


@pytest.mark.parametrize("basis,N", [("legendre", 5), ("legendre", 10), ("legendre_log", 5), ("legendre_log", 8)])
def test_default_quadrature_is_converged(p_consistent, basis, N):
    # Default 2N + 16 Gauss points per segment vs 4N + 48: the periods change by < 1e-12 relative
    # (measured N = 1..20: 4.9e-13 legendre; legendre_log 6e-13 up to N = 9, beyond that eigen-solver
    # round-off of ~1e-11, as large as the change from 4N + 48 to 4N + 49 points). 2N + 2 points fail at
    # N = 5 (measured 4e-9 legendre, 6e-8 legendre_log).
    a = linear_modes(assumed_modes.build(p_consistent, N, basis=basis), None, 3).period
    b = linear_modes(assumed_modes.build(p_consistent, N, n_quad=4 * N + 48, basis=basis), None, 3).period
    assert np.max(np.abs(a / b - 1.0)) < 1e-12


# --- convergence of the linear periods vs FEM ------------------------------------------------------------

def test_fem_reference_is_converged(ref):
    # Source: sepipe.physics.longitudinal.shooting (the linearised continuum ODE, nothing shared but Params) and the
    # pinned values of tests/test_crosscheck.py (5.758440 / 2.122251 / 1.024164 h).
    from sepipe.physics.longitudinal.shooting import shooting_periods
    sh = shooting_periods(to_params(sepipe.compose(CONSISTENT)), 3) / 3600.0
    np.testing.assert_allclose(ref, sh, rtol=1e-9)  # measured 1.6e-11
    np.testing.assert_allclose(ref, [5.758440, 2.122251, 1.024164], rtol=1e-6)


def test_legendre_targets(errors):
    e = errors["legendre"]
    assert abs(e[4, 0]) < 2e-3  # N = 5: measured -1.69e-3 (sine: -1.69e-2)
    assert abs(e[7, 0]) < 1e-4  # N = 8: measured -5.8e-5 (the 1e-5 target needs legendre_log, below)
    assert abs(e[9, 0]) < 1e-5  # N = 10: measured -5.5e-6
    assert np.all(np.abs(e[9, 1:]) < 1e-4)  # N = 10, modes 2-3: measured -2.7e-6, -1.3e-6
    assert abs(errors["sine"][9, 0]) > 5e-3  # the sine basis at N = 10: measured -7.8e-3


def test_legendre_log_targets(errors):
    e = errors["legendre_log"]
    assert abs(e[4, 0]) < 1e-5  # N = 5: measured -1.9e-6
    assert np.all(np.abs(e[7, :2]) < 5e-9)  # N = 8: measured -7.0e-10, -2.3e-10
    assert abs(e[7, 2]) < 1e-7  # N = 8, mode 3: measured -1.9e-8
    assert np.all(np.abs(e[9]) < 1e-10)  # N = 10: measured 8.7e-12, 1.4e-11, -5.7e-12 (reference floor ~2e-11)


@pytest.mark.parametrize("basis", ["legendre", "legendre_log"])
def test_hierarchical_convergence_is_monotone_and_geometric(errors, basis):
    # Nested Ritz spaces (hierarchical basis): the periods rise monotonically toward the reference from below
    # (legendre_log only up to N = 8: from N = 9 on it sits at the reference's own ~1e-11 floor).
    # legendre: geometric, every added function cuts each error by > 2.5x from N = 3 on (measured ratios
    # 0.12-0.37, slowly improving to 0.30 at N = 12); error(8) / error(3) measured 4.4e-3, 4.4e-3, 1.3e-3.
    # legendre_log: error(8) / error(3) measured 4.4e-6, 2.6e-7, 1.9e-6. The sine basis is algebraic:
    # error(8) / error(3) = 0.35, 0.32, 0.35.
    e = errors[basis][2:8 if basis == "legendre_log" else 12]
    assert np.all(e < 0)
    assert np.all(np.diff(e, axis=0) > 0)
    ratio = errors[basis][7] / errors[basis][2]  # error(N = 8) / error(N = 3)
    if basis == "legendre":
        assert np.all(e[1:] / e[:-1] < 0.4)
        assert np.all(ratio < 5e-3)
    else:
        assert np.all(ratio < 1e-4)
    assert np.all(errors["sine"][7] / errors["sine"][2] > 0.2)


def test_bases_agree_in_the_limit(ref):
    # Both bases are Ritz bases of the same energy: sine N = 40 lies below legendre N = 12 by the sine's own
    # error vs FEM (measured -1.4645e-3; legendre N = 12 is within 4.8e-7 of FEM).
    sine = periods(CONSISTENT, 40, "sine")[0]
    leg = periods(CONSISTENT, 12, "legendre")[0]
    sine_err = sine / ref[0] - 1.0
    assert sine_err == pytest.approx(-1.4645e-3, rel=1e-3)
    assert sine / leg - 1.0 == pytest.approx(sine_err, rel=1e-3)


# --- options: climber on the upper ribbon, printed_index, the compiled integrator -------------------------

def test_legendre_with_a_climber_on_the_upper_ribbon():
    # Reference: FEM (Richardson 2000/4000) with the same climber; the climber moves the equilibrium and
    # shifts T1 by 2.6e-5 relative, so a climber row in the wrong basis shows up far above the tolerance.
    over = CONSISTENT + ["climber.mass_kg=1000", "climber.position_km=50000"]
    ref_c = fem_reference(over)
    ref_0 = fem_reference(CONSISTENT)
    shift = ref_c / ref_0 - 1.0
    assert 2e-5 < shift[0] < 3.2e-5  # measured 2.59e-5
    for basis, N, tol in (("legendre", 10, 1e-5), ("legendre_log", 10, 1e-8)):
        T_c, T_0 = periods(over, N, basis), periods(CONSISTENT, N, basis)
        assert np.all(np.abs(T_c / ref_c - 1.0) < tol)  # measured 5.5e-6 / 2.3e-11
        # the climber's own effect on the three periods: measured within 2.1e-5 (legendre), 3.5e-6 (log)
        np.testing.assert_allclose(T_c / T_0 - 1.0, shift, rtol=1e-3)
    ds = sepipe.simulate(sepipe.compose(over + ["model.basis=legendre", "sim.duration_h=6"]))
    assert np.all(np.isfinite(ds["station_displacement"].values))
    assert ds.attrs["integrator"].startswith("CyRK")


def _fem_rigid_upper(p, ne):
    """FEM with every upper-ribbon node tied to the station node: the whole upper ribbon and the
    counterweight move with the station (independent of the assumed modes). First three periods (h)."""
    m = fem.build(p, ne)
    n = m.n  # columns: nodes 1..2 ne; the station is node ne (column ne - 1)
    rows = np.arange(n)
    cols = np.where(rows < ne, rows, ne - 1)
    T = sp.csr_matrix((np.ones(n), (rows, cols)), shape=(n, ne))
    tied = Model(params=p, method="fem", coord_names=m.coord_names[:ne], w=m.w, r0=m.r0, J=(m.J @ T).tocsr(),
                 inertial=m.inertial, c_el=m.c_el, D=(m.D @ T).tocsr(), probes={}, fields={}, xi=m.xi)
    return linear_modes(tied, None, 3).period[:3] / 3600.0


def test_legendre_printed_index_ties_the_upper_ribbon_to_the_station(p_consistent, ref):
    # With upper functions N+1..2N the upper block has bubbles only: the counterweight cannot move relative to
    # the station, and as N grows the upper ribbon becomes rigid (the bubbles of degree N+1..2N cannot carry a
    # smooth deformation). Reference: FEM with the upper ribbon tied rigidly to the station, 4.9155403 h
    # (Richardson 2000/4000), 14.6 % below the free ribbon's 5.7584398 h.
    over = CONSISTENT + ["model.upper_basis=printed_index"]
    rigid = _fem_rigid_upper(p_consistent, 4000) + (_fem_rigid_upper(p_consistent, 4000)
                                                    - _fem_rigid_upper(p_consistent, 2000)) / 3.0
    assert rigid[0] / ref[0] - 1.0 == pytest.approx(-0.1464, abs=5e-4)
    T = periods(over, 10, "legendre_log")
    np.testing.assert_allclose(T[:2], rigid[:2], rtol=1e-8)  # measured 5.7e-11, -3.0e-9
    T = periods(over, 10, "legendre")
    np.testing.assert_allclose(T[0], rigid[0], rtol=2e-5)  # measured -7.8e-6 (the lower segment's error)
    ds = sepipe.simulate(sepipe.compose(over + ["model.basis=legendre", "model.n_modes=5", "sim.duration_h=6",
                                               "constants=thesis"]))
    assert np.all(ds["upper_displacement"].values == 0.0)
    np.testing.assert_array_equal(ds["counterweight_displacement"].values, ds["station_displacement"].values)
    assert np.ptp(ds["station_displacement"].values) > 1.0  # km: it does oscillate (measured 7.6 km)


@pytest.mark.parametrize("basis", ["legendre", "legendre_log"])
def test_compiled_backend_takes_the_new_bases(basis):
    # backend=auto picks CyRK for any dense assumed-modes model; it must match scipy's solve_ivp (same DOP853,
    # same tolerances): measured 3.4e-9 m (legendre) / 4.4e-9 m (legendre_log) over 24 h, thesis preset.
    base = ["constants=thesis", f"model.basis={basis}", "sim.duration_h=12"]
    auto = sepipe.simulate(sepipe.compose(base))
    cyrk = sepipe.simulate(sepipe.compose(base + ["sim.backend=cyrk"]))
    ref = sepipe.simulate(sepipe.compose(base + ["sim.backend=scipy"]))
    assert auto.attrs["integrator"].startswith("CyRK")
    assert ref.attrs["integrator"].startswith("scipy")
    np.testing.assert_array_equal(auto["station_displacement"].values, cyrk["station_displacement"].values)
    assert np.max(np.abs(cyrk["station_displacement"].values - ref["station_displacement"].values)) < 1e-9  # km


# --- the 24 h station response of the thesis baseline ----------------------------------------------------

def _amplitude(ds):
    x = ds["station_displacement"].values
    return 0.5 * (x.max() - x.min())  # km


def test_station_response_matches_fem():
    # Thesis baseline, from rest, 24 h. Reference: FEM 200 elements per segment (scipy DOP853, ~17 s),
    # amplitude 4.315909 km; 400 / 800 / 1600 elements give 4.315952 / 4.315969 / 4.315971 km, so 200 is
    # within 1.4e-5 of converged. Measured assumed-modes amplitudes (error vs FEM 1600):
    # legendre N = 5 / 6 / 8: 4.29863 / 4.30783 / 4.32004 km (-0.40 % / -0.19 % / +0.094 %),
    # legendre_log N = 8: 4.32105 (+0.12 %), sine N = 5 / 8: 3.99722 / 4.03533 km (-7.4 % / -6.5 %).
    base = ["constants=thesis", "case=baseline"]
    a_fem = _amplitude(sepipe.simulate(sepipe.compose(base + ["model.method=fem", "model.n_elements=200"])))
    assert a_fem == pytest.approx(4.315971, rel=1e-4)  # FEM 1600 elements (measured)
    for basis, N in (("legendre", 6), ("legendre", 8), ("legendre_log", 8)):
        a = _amplitude(sepipe.simulate(sepipe.compose(base + [f"model.basis={basis}", f"model.n_modes={N}"])))
        assert a == pytest.approx(a_fem, rel=5e-3), (basis, N)
    a_sine = _amplitude(sepipe.simulate(sepipe.compose(base + ["model.n_modes=8"])))
    assert abs(a_sine / a_fem - 1.0) > 0.03  # the sine basis at N = 8 is 6.5 % low
