"""Competing explanations of the published periods: which stiff-upper-ribbon mechanism do the tables single out?

The literal printed index (upper basis sin((j - 1/2) pi xi_2), j = N+1..2N, :data:`.hypotheses.LIT`) makes the
upper ribbon nearly rigid and reproduces Tables 4.1 and 4.4. Other ways of stiffening the upper ribbon might
do so too; this module measures them on the same published cases with the energy-derived model
(:mod:`sepipe.physics.discretization.assumed_modes`), so that the report can say which published numbers tell them apart:

* ``printed index``: upper functions j = N+1..2N (moves with N; at N = 5 it is k = 6 below);
* ``upper basis from k``: upper functions j = k..k+N-1 for a fixed k = 2..11;
* ``upper EA x f (design tension)``: lowest basis, the upper ribbon's E A multiplied by f at the same
  reference tension (its pre-strain eps0 / f): K's upper block x f, g_el unchanged (:func:`stiffen_upper`);
* ``upper EA x f (eps0 kept)``: the same with eps0 kept, so the reference tension is f times the design's;
* ``rigid upper``: the upper ribbon and counterweight ride on the station at strain eps0 (:func:`rigid_upper`,
  the k -> infinity and EA -> infinity limit at design tension);
* ``Legendre, printed index``: ``model.basis=legendre`` with upper_first = N + 1 (bubbles only: the
  counterweight is tied to the station);
* ``reference``: the lowest basis j = 1..N (the derivation).

Every case is the thesis preset, 24 h from rest (q = 0), N = 5, DOP853 rtol 1e-9, atol 1e-4 m (the
defaults of ``sim``; :func:`sepipe.physics.longitudinal.integrate.integrate`'s compiled path), 2-min output:
T_s = :func:`sepipe.analysis.metrics.dominant_period` of the station displacement u_1H (h), A_s = half its
peak-to-peak (km), A_up = half the peak-to-peak of the upper ribbon's end relative to the station,
u_2(L02) - eps0 L02 (km), as in :func:`.hypotheses.measure`; T_1 = first linear period about the static
equilibrium (h), also at N = 3, 6, 7, 10.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..analysis import metrics, published
from ..analysis.tables import deviation_pct
from ..physics.discretization import assumed_modes
from ..physics.longitudinal.integrate import integrate
from ..physics.longitudinal.modal import linear_modes
from ..physics.discretization.model import Model
from ..physics.params import HOUR, KM, TONNE, Params
from ..physics.longitudinal.statics import solve_equilibrium
from .hypotheses import thesis_params

N_PUBLISHED = published.CONVERGED_N  # the N of the published tables (section 4.1)
N_VALUES = (3, 5, 6, 7, 10)  # N of the convergence check (linear T_1 only)
UPPER_STARTS = tuple(range(2, 12))
EA_FACTORS = (10.0, 30.0, 100.0, 300.0, 1000.0)
LITERAL_FAMILY = "printed index"
COLUMNS = ["explanation", "family", "parameter", "n_modes", "quantity", "case", "published", "value"]


@dataclass(frozen=True)
class Explanation:
    """One stiff-upper-ribbon mechanism: an assumed-modes basis choice plus an optional change of the upper EA.

    ``upper_first``: index of the upper ribbon's first function (None: N + 1, the printed index);
    ``basis``: ``sine`` or ``legendre``; ``ea_factor``: factor f on the upper ribbon's E A;
    ``design_tension``: keep the reference tension (pre-strain eps0 / f) instead of eps0; ``rigid``: drop
    the upper coordinates (:func:`rigid_upper`).
    """

    label: str
    family: str
    parameter: str
    upper_first: int | None = 1
    basis: str = "sine"
    ea_factor: float = 1.0
    design_tension: bool = True
    rigid: bool = False

    def signature(self, n_modes: int) -> tuple:
        """What :meth:`model` builds from at N = ``n_modes``: equal signatures give the same model (the printed
        index at N = 5 is the upper basis from k = 6)."""
        k = n_modes + 1 if self.upper_first is None else self.upper_first
        return k, self.basis, self.ea_factor, self.design_tension, self.rigid

    def model(self, p: Params, n_modes: int) -> Model:
        """The :class:`Model` of this explanation with N = ``n_modes`` functions per segment (SI)."""
        k = n_modes + 1 if self.upper_first is None else self.upper_first
        m = assumed_modes.build(p, n_modes, upper_first=k, basis=self.basis)
        if self.ea_factor != 1.0:
            m = stiffen_upper(m, self.ea_factor, self.design_tension)
        return rigid_upper(m) if self.rigid else m


def _upper_samples(model: Model) -> np.ndarray:
    """Boolean mask of the upper-ribbon elastic samples (assumed modes: lower samples first, then upper)."""
    n, e = model.n // 2, model.c_el.size
    upper = np.arange(e) >= e // 2
    D = np.asarray(model.D)
    if model.method != "assumed_modes" or np.any(D[upper, :n]) or np.any(D[~upper, n:]):
        raise ValueError("stiffen_upper/rigid_upper need an assumed-modes model (lower samples, then upper)")
    return upper


def stiffen_upper(model: Model, factor: float, design_tension: bool = True) -> Model:
    """A copy of ``model`` with the upper ribbon's elastic weights E A ds multiplied by ``factor``.

    ``design_tension=True`` keeps the reference tension E A eps0: the upper pre-strain becomes eps0 / factor,
    i.e. K's upper block is scaled and the pre-tension force g_el is that of ``model``. ``False`` keeps eps0,
    so :meth:`Model.__post_init__` scales g_el with K and the reference tension is ``factor`` times larger.
    """
    c = model.c_el.copy()
    c[_upper_samples(model)] *= factor
    out = Model(params=model.params, method=model.method, coord_names=model.coord_names, w=model.w, wa=model.wa,
                r0=model.r0, J=model.J, inertial=model.inertial, c_el=c, D=model.D, probes=model.probes,
                fields=model.fields, xi=model.xi)
    if design_tension:
        out.g_el = model.g_el.copy()
    return out


def rigid_upper(model: Model) -> Model:
    """``model`` with its upper-ribbon coordinates removed (N coordinates of the lower ribbon remain).

    The upper ribbon and the counterweight then move with the station at the reference strain eps0 (their
    rows of J keep the station's end values): the limit k -> infinity of the upper basis and EA -> infinity
    at design tension. The ``upper`` probe is identically zero.
    """
    _upper_samples(model)
    n = model.n // 2
    return Model(params=model.params, method=model.method + "_rigid_upper", coord_names=model.coord_names[:n],
                 w=model.w, wa=model.wa, r0=model.r0, J=np.ascontiguousarray(model.J[:, :n]), inertial=model.inertial,
                 c_el=model.c_el, D=np.ascontiguousarray(model.D[:, :n]),
                 probes={k: v[:n] for k, v in model.probes.items()},
                 fields={k: v[:, :n] for k, v in model.fields.items()}, xi=model.xi)


def default_explanations() -> list[Explanation]:
    """The reference, the printed index and every stiff-upper explanation, in the report's order."""
    E = [Explanation("lowest basis j = 1..N (the derivation)", "reference", "k = 1"),
         Explanation("printed index j = N+1..2N", LITERAL_FAMILY, "k = N + 1", upper_first=None)]
    E += [Explanation(f"upper basis from j = {k}", "upper basis from k", f"k = {k}", upper_first=k)
          for k in UPPER_STARTS]
    E += [Explanation(f"upper EA x {f:g}, design tension", "upper EA x f (design tension)", f"f = {f:g}",
                      ea_factor=f) for f in EA_FACTORS]
    E += [Explanation(f"upper EA x {f:g}, eps0 kept", "upper EA x f (eps0 kept)", f"f = {f:g}", ea_factor=f,
                      design_tension=False) for f in EA_FACTORS]
    E += [Explanation("rigid upper ribbon", "rigid upper", "k -> infinity", rigid=True),
          Explanation("Legendre basis, printed index", "Legendre, printed index", "k = N + 1", upper_first=None,
                      basis="legendre")]
    return E


def first_period_h(model: Model) -> float:
    """First linear period about the static equilibrium (h); NaN if there is none or it is unstable."""
    try:
        return float(linear_modes(model, solve_equilibrium(model).q, 1).period[0] / HOUR)
    except (RuntimeError, np.linalg.LinAlgError):
        return float("nan")


def run_case(model: Model, duration_h: float = 24.0, output_step_min: float = 2.0) -> dict:
    """From-rest run of ``model``: ``T`` dominant period (h), ``A`` A_s (km), ``Aup`` (km), ``T1`` (h).

    NaN where the equilibrium, the linear modes or the integration fail.
    """
    nan = float("nan")
    T1 = first_period_h(model)
    n_out = int(round(duration_h * 60.0 / output_step_min)) + 1
    z = np.zeros(model.n)
    try:
        traj = integrate(model, z, z, duration_h * HOUR, n_out)
    except RuntimeError:
        return dict(T=nan, A=nan, Aup=nan, T1=T1)
    t = traj.t / HOUR
    x = model.probes["station"] @ traj.q / KM
    up = model.probes["upper"] @ traj.q / KM
    return dict(T=metrics.dominant_period(t, x), A=0.5 * float(np.ptp(x)), Aup=0.5 * float(np.ptp(up)), T1=T1)


def explanation_table(explanations: list[Explanation] | None = None, base: Params | None = None,
                      n_modes: int = N_PUBLISHED, n_values=N_VALUES, duration_h: float = 24.0,
                      output_step_min: float = 2.0) -> pd.DataFrame:
    """Every explanation on the published cases, tidy: one row per (explanation, N, quantity, case).

    Parameters
    ----------
    explanations : list of Explanation, optional
        Default :func:`default_explanations`.
    base : Params, optional
        SI parameters of every case before m_s, m_c are set (default the thesis preset).
    n_modes : int
        N of the runs (the published tables: 5).
    n_values : iterable of int
        N at which ``T_1`` is also computed (the change with N); ``n_modes`` itself is always computed.
    duration_h, output_step_min : float
        Run length (h) and output sampling (min) of the from-rest runs.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS`; ``published`` and ``value`` in h or km. At N = ``n_modes``:
        ``T_s dominant (h)``, ``T_1 linear (h)``, ``A_s (km)`` at m_s = 50..500 t (m_c = 330 t; Tables 4.1,
        4.2), ``T_s dominant (h)`` and ``A_s (km)`` at the Table 4.4 rows (m_s = 200 t), ``upper-ribbon
        amplitude (km)`` at 50 t. At the other N: ``T_1 linear (h)`` at m_s = 50..500 t against Table 4.1
        (the thesis: converged by N = 5, so its table stands for every N >= 5). The default set takes about
        90 s on one core.
    """
    base = thesis_params() if base is None else base
    explanations = default_explanations() if explanations is None else explanations
    m_c0 = published.NOMINAL_COUNTERWEIGHT_T * TONNE
    other_n = [n for n in n_values if n != n_modes]
    rows, runs, periods = [], {}, {}

    def run(e, p):  # one run per distinct model (explanations can coincide at one N) and parameter set
        key = (e.signature(n_modes), p)
        if key not in runs:
            runs[key] = run_case(e.model(p, n_modes), duration_h, output_step_min)
        return runs[key]

    def period(e, p, n):
        key = (e.signature(n), p, n)
        if key not in periods:
            periods[key] = first_period_h(e.model(p, n))
        return periods[key]

    for e in explanations:
        def add(n, quantity, case, pub, value, e=e):
            rows.append((e.label, e.family, e.parameter, n, quantity, case, pub, value))

        for ms, Tp in published.TABLE_4_1_PERIOD_H.items():
            case, p = f"m_s = {ms:g} t", base.with_(m_s=ms * TONNE, m_c=m_c0)
            r = run(e, p)
            add(n_modes, "T_s dominant (h)", case, Tp, r["T"])
            add(n_modes, "T_1 linear (h)", case, Tp, r["T1"])
            add(n_modes, "A_s (km)", case, published.TABLE_4_2_AMPLITUDE_KM[ms], r["A"])
            if ms == published.STATION_MASS_T[0]:
                add(n_modes, "upper-ribbon amplitude (km)", case, published.UPPER_AMPLITUDE_50T_KM, r["Aup"])
            for n in other_n:
                add(n, "T_1 linear (h)", case, Tp, period(e, p, n))
        for mc, (Tp, Ap, _) in published.COUNTERWEIGHT_ROWS.items():
            p = base.with_(m_s=200.0 * TONNE, m_c=mc * TONNE)
            case = f"m_c = {mc:g} t, m_s = 200 t"
            r = run(e, p)
            add(n_modes, "T_s dominant (h)", case, Tp, r["T"])
            add(n_modes, "A_s (km)", case, Ap, r["A"])
    return pd.DataFrame(rows, columns=COLUMNS)


def _rms(x) -> float:
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x**2))) if x.size and np.all(np.isfinite(x)) else float("nan")


SCORE_COLUMNS = {  # column -> meaning, in order; all at the N of the runs (5)
    "T_s 4.1 RMS %": "RMS % deviation of T_s (dominant) from Table 4.1",
    "T_1 4.1 RMS %": "RMS % deviation of T_1 (linear) from Table 4.1",
    "T_s 4.4 RMS %": "RMS % deviation of T_s from the Table 4.4 counterweight rows",
    "A_s 4.2 RMS km": "RMS deviation of A_s from Table 4.2 (km)",
    "A_s 4.4 RMS %": "RMS % deviation of A_s from the Table 4.4 counterweight rows",
    "A_up 50 t km": "upper-ribbon amplitude at m_s = 50 t (km; published 0.075)",
}


def explanation_scores(table: pd.DataFrame) -> pd.DataFrame:
    """Per-explanation scores of :func:`explanation_table`, one row each, in the table's order.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`explanation_table` (or its CSV, ``data/report/printed_explanations.csv``).

    Returns
    -------
    pandas.DataFrame
        explanation, family, parameter, the :data:`SCORE_COLUMNS` at the runs' N (n0 = 5), then for every
        other N of the table ``T_1 4.1 RMS % N = n`` (T_1 against Table 4.1 at that N, %) and
        ``T_1 change N = n0 -> n %`` (relative change of T_1 at m_s = 50 t from N = n0, %).
    """
    out = []
    cw = table["case"].str.startswith("m_c")
    n0 = int(table.loc[table["quantity"] == "T_s dominant (h)", "n_modes"].iloc[0])  # the runs' N
    for (label, family, parameter), g in table.groupby(["explanation", "family", "parameter"], sort=False):
        at_n0 = g[g["n_modes"] == n0]

        def dev(quantity, rows, pct=True, at_n0=at_n0):
            d = at_n0[(at_n0["quantity"] == quantity) & rows.loc[at_n0.index]]
            return _rms(deviation_pct(d["value"], d["published"]) if pct else d["value"] - d["published"])

        up = at_n0.loc[at_n0["quantity"] == "upper-ribbon amplitude (km)", "value"]
        rec = {"explanation": label, "family": family, "parameter": parameter,
               "T_s 4.1 RMS %": dev("T_s dominant (h)", ~cw), "T_1 4.1 RMS %": dev("T_1 linear (h)", ~cw),
               "T_s 4.4 RMS %": dev("T_s dominant (h)", cw), "A_s 4.2 RMS km": dev("A_s (km)", ~cw, pct=False),
               "A_s 4.4 RMS %": dev("A_s (km)", cw), "A_up 50 t km": float(up.iloc[0]) if len(up) else np.nan}
        t1 = g[g["quantity"] == "T_1 linear (h)"]
        first = t1[t1["case"] == t1["case"].iloc[0]].set_index("n_modes")["value"]
        others = sorted(set(g["n_modes"]) - {n0})
        for n in others:
            d = t1[t1["n_modes"] == n]
            rec[f"T_1 4.1 RMS % N = {n}"] = _rms(deviation_pct(d["value"], d["published"]))
        for n in others:
            rec[f"T_1 change N = {n0} -> {n} %"] = 100.0 * (first[n] / first[n0] - 1.0)
        out.append(rec)
    return pd.DataFrame(out)
