"""Hypotheses of how the thesis produced its numbers, measured against the published Tables 4.1-4.4.

A :class:`Hypothesis` is a set of switches of the printed equations (:mod:`sepipe.forensics.switches`) plus
changed constants, counterweight offset, N, solver, signal or time unit. :func:`measure` runs one over the
published cases (24 h from rest, and linearized), :func:`scores` compares it with the tables,
:func:`subset_search` scores every admissible subset of the typo switches with the linearized equations, and
:func:`forensic_table` is the long-format table of the reproduction report.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Iterable

import numpy as np
import pandas as pd

from ..analysis import metrics, published
from ..analysis.tables import deviation_pct
from ..physics.params import HOUR, SIDEREAL_DAY_H, TONNE, Params, geo_radius
from ..pipeline.compose import compose
from ..pipeline.parameters import to_params
from .dynamics import linearize, simulate_printed, station_equilibrium_km
from .switches import PRINTED, TYPOS, VARIANTS, _check_switches

OMEGA_SIDEREAL = 2.0 * math.pi / (SIDEREAL_DAY_H * HOUR)


@dataclass(frozen=True)
class Hypothesis:
    """One way the thesis could have produced its numbers.

    ``typos``: switches of :data:`TYPOS` / :data:`VARIANTS`; ``changes``: SI :class:`Params` fields replaced in
    every case (``("R_G", None)`` means (mu/Omega^2)^(1/3)); ``dm_c``: kg added to every counterweight
    mass; ``n_modes``; ``method``/``rtol``/``atol_m``: solver; ``signal``: ``station`` (u_1H) or ``u1``
    (absolute u_1(L01) of Figs. 4.3-4.4); ``time_scale``: factor on the time axis (a wrong time unit).
    """

    label: str
    group: str
    typos: frozenset = frozenset()
    changes: tuple = ()
    dm_c: float = 0.0
    n_modes: int = 5
    method: str = "DOP853"
    rtol: float = 1e-9
    atol_m: float = 1e-4
    signal: str = "station"
    time_scale: float = 1.0

    def params(self, base: Params, m_s: float, m_c: float) -> Params:
        """Case parameters (SI): ``base`` with m_s, m_c + dm_c (kg) and this hypothesis' changes."""
        ch = dict(self.changes)
        if "R_G" in ch and ch["R_G"] is None:
            ch["R_G"] = geo_radius(ch.get("mu", base.mu), ch.get("Omega", base.Omega))
        return base.with_(m_s=m_s, m_c=m_c + self.dm_c, **ch)


def thesis_params() -> Params:
    """The thesis preset (``constants=thesis``): m_s = 200 t, m_c = 330 t, no climber (SI)."""
    return to_params(compose(["constants=thesis"]))


LIT = "upper_index_literal"
PRINTED_NO_XI1 = PRINTED - {"b1_xi1"}
CLIMBER_100 = (("m_e", 100.0), ("d_e", 20000e3))
ODE45 = dict(method="RK45", rtol=1e-3, atol_m=1e-6 * 6378e3)  # ode45 RelTol 1e-3, AbsTol 1e-6 on q = a/R


def default_hypotheses() -> list[Hypothesis]:
    """Every hypothesis of docs/printed_equations.md, in table order."""
    f = frozenset
    H = [Hypothesis("corrected (= sepipe.physics.discretization.model)", "reference")]
    H += [Hypothesis(k, "typo alone", f({k})) for k in TYPOS]
    H += [
        Hypothesis("all printed typos", "combination", PRINTED),
        Hypothesis("printed typos except b1_xi1", "combination", PRINTED_NO_XI1),
        Hypothesis("all printed typos + literal j", "combination", PRINTED | {LIT}),
        Hypothesis("printed except b1_xi1 + literal j", "combination", PRINTED_NO_XI1 | {LIT}),
        Hypothesis("literal j + k21_F2", "combination", f({LIT, "k21_F2"})),
        Hypothesis("literal j + m21_sign", "combination", f({LIT, "m21_sign"})),
        Hypothesis("literal j + u2s_L01", "combination", f({LIT, "u2s_L01"})),
        Hypothesis("u2s_L01 + upper_sign_literal", "combination", f({"u2s_L01", "upper_sign_literal"})),
    ]
    H += [Hypothesis(k, "variant", f({k})) for k in VARIANTS]
    H += [
        Hypothesis("Omega sidereal", "variant", changes=(("Omega", OMEGA_SIDEREAL),)),
        Hypothesis("R_G = (mu/Omega^2)^(1/3)", "variant", changes=(("R_G", None),)),
        Hypothesis("climber 100 kg at 20000 km", "variant", changes=CLIMBER_100),
        Hypothesis("N = 3", "variant", n_modes=3),
        Hypothesis("N = 10", "variant", n_modes=10),
        Hypothesis("ode45 defaults", "variant", **ODE45),
        Hypothesis("period of u_1 (absolute)", "variant", signal="u1"),
        Hypothesis("literal j, Omega sidereal", "literal j +", f({LIT}), changes=(("Omega", OMEGA_SIDEREAL),)),
        Hypothesis("literal j, climber 100 kg", "literal j +", f({LIT}), changes=CLIMBER_100),
        Hypothesis("literal j, N = 3", "literal j +", f({LIT}), n_modes=3),
        Hypothesis("literal j, N = 10", "literal j +", f({LIT}), n_modes=10),
        Hypothesis("literal j, ode45 defaults", "literal j +", f({LIT}), **ODE45),
    ]
    return H


DIVERGED_KM = 1.0e4  # a station excursion beyond this is a blow-up, not an oscillation


def _run_case(h: Hypothesis, p: Params) -> dict:
    """Metrics of one 24 h run from rest: dominant and crossing period (h), amplitudes (km), status."""
    nan = float("nan")
    bad = dict(T=nan, Tc=nan, A=nan, Ac=nan, Aup=nan)
    try:
        run = simulate_printed(p, h.n_modes, h.typos, 24.0, method=h.method, rtol=h.rtol, atol_m=h.atol_m)
    except (RuntimeError, np.linalg.LinAlgError, FloatingPointError):
        return dict(bad, status="diverged")
    x = run["u1_km"] if h.signal == "u1" else run["station_km"]
    if not np.all(np.isfinite(x)) or np.max(np.abs(run["station_km"])) > DIVERGED_KM:
        return dict(bad, status="diverged")
    t = run["t_h"] * h.time_scale
    return dict(T=metrics.dominant_period(t, x), Tc=metrics.period_from_crossings(t, x),
                A=0.5 * float(np.ptp(x)), Ac=0.5 * float(np.ptp(run["counterweight_km"])),
                Aup=0.5 * float(np.ptp(run["upper_km"])), status="ok")


def measure(h: Hypothesis, base: Params | None = None) -> dict:
    """Run one hypothesis over Tables 4.1/4.2 (m_s = 50..500 t, m_c = 330 t) and the Table 4.4 rows.

    Returns lists ``T`` (dominant period, h), ``Tc`` (crossing period, h), ``A`` (A_s, km), ``Ac`` (A_c, km)
    at the 6 station masses, ``Aup50`` (upper-ribbon amplitude at 50 t, km), ``cw_T``, ``cw_A`` (4
    counterweight rows), ``T1`` (first linear period, h), ``status`` and the :func:`scores`.
    """
    base = thesis_params() if base is None else base
    m_c0 = published.NOMINAL_COUNTERWEIGHT_T * TONNE
    cases = [h.params(base, ms * TONNE, m_c0) for ms in published.STATION_MASS_T]
    rows = [_run_case(h, p) for p in cases]
    cw = [_run_case(h, h.params(base, 200.0 * TONNE, mc * TONNE)) for mc in published.COUNTERWEIGHT_ROWS]
    lin = [linearize(p, h.n_modes, h.typos) for p in cases]
    n_div = sum(r["status"] != "ok" for r in rows + cw)
    lin_status = sorted({L.status for L in lin} - {"ok"})
    status = ", ".join(([f"diverges in {n_div}/10 runs"] if n_div else []) + lin_status) or "ok"
    out = dict(hypothesis=h, status=status, T=[r["T"] for r in rows], Tc=[r["Tc"] for r in rows],
               A=[r["A"] for r in rows], Ac=[r["Ac"] for r in rows], Aup50=rows[0]["Aup"],
               cw_T=[r["T"] for r in cw], cw_A=[r["A"] for r in cw],
               T1=[L.first_period * h.time_scale for L in lin])
    out.update(scores(out))
    return out


def _rms(x) -> float:
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x**2))) if np.all(np.isfinite(x)) else float("nan")


def _published():
    return (np.array(list(published.TABLE_4_1_PERIOD_H.values())),
            np.array(list(published.TABLE_4_2_AMPLITUDE_KM.values())),
            np.array([v[0] for v in published.COUNTERWEIGHT_ROWS.values()]),
            np.array([v[1] for v in published.COUNTERWEIGHT_ROWS.values()]))


def scores(m: dict) -> dict:
    """Deviations from the published numbers.

    ``dT``, ``dTc``, ``dT1``: RMS % of T_s vs Table 4.1 (dominant, crossing, linear period); ``dA``: RMS km of
    A_s vs Table 4.2; ``dT_cw``, ``dA_cw``: RMS % of T_s, A_s vs the Table 4.4 counterweight rows.
    """
    Tp, Ap, cwT, cwA = _published()
    return dict(dT=_rms(deviation_pct(m["T"], Tp)), dTc=_rms(deviation_pct(m["Tc"], Tp)),
                dT1=_rms(deviation_pct(m["T1"], Tp)), dA=_rms(np.array(m["A"]) - Ap),
                dT_cw=_rms(deviation_pct(m["cw_T"], cwT)), dA_cw=_rms(deviation_pct(m["cw_A"], cwA)))


def best_time_scale(m: dict) -> float:
    """Constant factor c minimising the RMS relative deviation of c T_1 from Table 4.1 (a time-unit error)."""
    Tp = _published()[0]
    x = np.array(m["T1"]) / Tp
    return float(np.sum(x) / np.sum(x**2))


def offset_fit(m: dict, base: Params, h: Hypothesis) -> float:
    """Counterweight increment (kg) that removes the mean Table 4.2 amplitude residual of hypothesis ``h``.

    The from-rest amplitude is close to the static station offset, which is linear in m_c; the slope is
    the static one at m_s = 200 t.
    """
    mean_excess = float(np.mean(np.array(m["A"]) - _published()[1]))  # km
    p0 = h.params(base, 200 * TONNE, published.NOMINAL_COUNTERWEIGHT_T * TONNE)
    d0 = station_equilibrium_km(p0, h.n_modes, h.typos)
    d1 = station_equilibrium_km(p0.with_(m_c=p0.m_c + TONNE), h.n_modes, h.typos)
    return mean_excess / (d1 - d0) * TONNE


def subset_search(base: Params | None = None, switches: Iterable[str] | None = None,
                  top: int = 10) -> tuple[list[dict], dict | None, int]:
    """Every admissible subset of the typo switches, scored with the linearized equations (no integration).

    For each subset: first linear period at m_s = 50..500 t, and the linear from-rest response (station and
    upper ribbon) at those masses and at the Table 4.4 counterweight rows (:func:`linearize`). Score = RMS %
    of T_1 vs Table 4.1 + RMS % of A_s vs Table 4.2 + RMS % of A_s vs the Table 4.4 counterweight rows.
    ``De_over_R`` is left out by default: without a climber it changes nothing.

    Returns
    -------
    (best, best_without_literal, n_subsets)
        ``best``: the ``top`` best as dicts (switches, score, dT1, dA, dA_cw, Aup50); ``best_without_literal``:
        the best subset with none of the ``upper_*_literal`` switches; ``n_subsets``: subsets evaluated.
    """
    base = thesis_params() if base is None else base
    names = sorted(set(TYPOS) - {"De_over_R"} if switches is None else switches)
    Tp, Ap, _, cwA = _published()
    res, n = [], 0
    for k in range(len(names) + 1):
        for combo in itertools.combinations(names, k):
            s = frozenset(combo)
            try:
                _check_switches(s)
            except ValueError:
                continue
            n += 1
            lin = [linearize(base.with_(m_s=ms * TONNE), 5, s) for ms in published.STATION_MASS_T]
            cwl = [linearize(base.with_(m_s=200 * TONNE, m_c=mc * TONNE), 5, s) for mc in published.COUNTERWEIGHT_ROWS]
            if any(L.status != "ok" for L in lin + cwl):
                continue
            T1 = np.array([L.first_period for L in lin])
            A = np.array([0.5 * np.ptp(L.station_km) for L in lin])
            Acw = np.array([0.5 * np.ptp(L.station_km) for L in cwl])
            dT1, dA, dAcw = _rms(deviation_pct(T1, Tp)), _rms(deviation_pct(A, Ap)), _rms(deviation_pct(Acw, cwA))
            res.append(dict(switches=s, score=dT1 + dA + dAcw, dT1=dT1, dA=dA, dA_cw=dAcw,
                            Aup50=0.5 * float(np.ptp(lin[0].upper_km))))
    res.sort(key=lambda r: r["score"])
    no_lit = [r for r in res if not any(x.endswith("_literal") for x in r["switches"])]
    return res[:top], (no_lit[0] if no_lit else None), n


def forensic_table(base: Params | None = None) -> pd.DataFrame:
    """The report's table: the corrected equations vs the literal upper index, against the published rows.

    Long format, one row per (hypothesis, quantity, case): ``published`` and ``value`` in h or km. The
    literal-index row with the fitted counterweight offset (:func:`offset_fit`) is the third hypothesis.
    """
    base = thesis_params() if base is None else base
    f = frozenset
    hyps = [Hypothesis("corrected equations (= sepipe.physics.discretization.model)", "reference"),
            Hypothesis("literal upper index j = N+1..2N", "printed", f({LIT}))]
    res = [measure(h, base) for h in hyps]
    dm = offset_fit(res[1], base, hyps[1])
    res.append(measure(Hypothesis(f"literal upper index, m_c {dm / TONNE:+.2f} t (fitted)", "fit", f({LIT}),
                                  dm_c=dm), base))
    Tp, Ap, cwT, cwA = _published()
    rows = []
    for r in res:
        label = r["hypothesis"].label
        for k, ms in enumerate(published.STATION_MASS_T):
            case = f"m_s = {ms:g} t"
            rows += [(label, "T_s dominant (h)", case, Tp[k], r["T"][k]),
                     (label, "T_1 linear (h)", case, Tp[k], r["T1"][k]),
                     (label, "A_s (km)", case, Ap[k], r["A"][k])]
        for k, mc in enumerate(published.COUNTERWEIGHT_ROWS):
            case = f"m_c = {mc:g} t, m_s = 200 t"
            rows += [(label, "T_s dominant (h)", case, cwT[k], r["cw_T"][k]),
                     (label, "A_s (km)", case, cwA[k], r["cw_A"][k])]
        rows.append((label, "upper-ribbon amplitude (km)", "m_s = 50 t", published.UPPER_AMPLITUDE_50T_KM,
                     r["Aup50"]))
    return pd.DataFrame(rows, columns=["hypothesis", "quantity", "case", "published", "value"])
