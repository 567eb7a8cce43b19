"""Independent eigen-solver: radial ribbon of a space elevator with an actively
controlled (moving) anchor.  Uses only numpy / scipy.

Equations (SI, rotating frame, radial displacement U(s,t), s unstretched coord.)
-------------------------------------------------------------------------------
  r0(s)   = R + (1+eps0) s,                       s in [0, L0], L0 = L01 + L02
  A(s)    = A_m exp F(s),
  F(s)    = R^2/(h R_G (1+eps0)) [3/2 - R_G/r0 - r0^2/(2 R_G^2)]
  rho(s)  = gamma A(s),   kappa(r) = Omega^2 + 2 mu / r^3
  rho U_tt = (E A U_s)_s + rho kappa(r0) U
  station  (s=L01): U continuous, [E A U_s]^+_- = m_s (U_tt - kappa_s U)
  tip      (s=L0) : -E A U_s = m_c (U_tt - kappa_c U)
  anchor   (s=0)  : U(0,t) = b(t),
                    b' = g (E A(0) U_s(0,t) - k_b b)/Z0 - b/t_c,
                    Z0 = A(0) sqrt(E gamma)
  k_b = E A(0) U_b'(0) with U_b the static solution ((E A U_b')' + rho kappa U_b
        = 0, [E A U_b']^+_- = -m_s kappa_s U_b, -E A U_b'(L0) = -m_c kappa_c U_b,
        U_b(0) = 1).
Normal modes U(s) e^{lambda t}, b = B e^{lambda t}: the anchor condition becomes
  lambda B = g (E A(0) U'(0) - k_b B)/Z0 - B/t_c      (g = 0  ->  B = 0).

Non-dimensionalisation used internally
--------------------------------------
x = s/L0, T = L0 sqrt(gamma/E) (end-to-end wave travel time), lh = lambda T,
a = A/A_m, p = a du/dx (= P L0/(E A_m), P = E A U_s), kh = T^2 kappa,
M = m/(gamma A_m L0).  Then
  u' = p/a,  p' = a (lh^2 - kh) u,
  jump  p(x1+) - p(x1-) = M_s (lh^2 - kh_s) u(x1),
  tip   p(1) + M_c (lh^2 - kh_c) u(1) = 0,
  anchor lh u(0) = g (p(0)/a(0) - khb u(0)) - (T/t_c) u(0),  khb = k_b L0/(E A(0))
(the factor T E A(0) /(L0 Z0) is exactly 1).

Methods (two independent discretisations)
-----------------------------------------
1. Shooting (primary, used for the returned values): the complex first-order
   system (u, p) is integrated with scipy DOP853 (8th order) from x = 0 with the
   lambda-dependent anchor start vector  u(0) = g,  p(0) = a(0)(lh + T/t_c + g khb)
   (which satisfies the anchor law identically), the station jump is applied
   at x1 = L01/L0, and the tip residual p(1) + M_c (lh^2 - kh_c) u(1) is driven
   to zero by a complex secant iteration in lambda.  k_b: two real shots with
   lambda = 0 (start vectors (1,0), (0,1)), linear combination enforcing the tip
   condition.
2. Chebyshev collocation (two spectral elements, [0,x1] and [x1,1]) of
   u'' + F_x u' + kh u = lh^2 u with the interface/tip/anchor rows, giving a
   quadratic eigenproblem (K0 + lh K1 + lh^2 K2) v = 0 solved by companion
   linearisation (scipy.linalg.eig).  This is used to track the first-mode
   branch from g = 0 in small gain steps (nearest root to a linear predictor,
   step halved when the choice is ambiguous) and to seed the secant iteration;
   it also provides an independent cross-check of the shooting result.

Convergence evidence (see __main__ output; values obtained on this machine)
--------------------------------------------------------------------------
* Shooting with rtol = 1e-9, 1e-11, 1e-13 (atol = 1e-3 rtol): lambda changes
  by < 1e-10 relative between rtol 1e-11 and 1e-13.
* Chebyshev with N = 16, 24, 32, 40, 48, 64 per element converges spectrally
  (rel. deviation from shooting ~3e-5, 2e-7, 1e-9, 4e-12, <1e-12, <1e-12 in
  lambda for every case, after refining the companion-eig root on the
  collocated problem itself); k_b (Chebyshev vs shooting): 8e-5, 4e-7, 1e-9, 5e-12, 2e-12, 2e-12
  relative; shooting k_b rtol 1e-11 vs 1e-13: 2e-13 relative.
* Branch tracking checked with max gain step 5e-4 vs 5e-5: identical roots;
  the branch stays well separated from the real anchor mode (lh ~ -T/t_c).
* Reproduces the open-loop first period 5.7584 h (~5.76 h as expected).
A first_mode() call takes ~0.2-5 s; the __main__ block (with the full
convergence study) takes ~85 s.
Hence the reported lambda is accurate to far better than 1e-6 relative.
"""
import json
import math
import os

import numpy as np
import scipy.linalg as sla
from scipy.integrate import solve_ivp

# ------------------------------------------------------------------ parameters
P = dict(
    R=6378000.0, mu=398600440000000.0, Omega=7.27220521664304e-05,
    R_G=42241095.61067332, h=2750000.0, A_m=9.999999999999999e-06, E=1.0e12,
    eps0=0.035, L01=34650333.92335587, L02=61968023.56456684, m_s=200000.0,
    m_c=329661.7475824398, gamma=1298.872753148719,
)
R, mu, Om, RG, hh = P["R"], P["mu"], P["Omega"], P["R_G"], P["h"]
Am, E, eps0, gam = P["A_m"], P["E"], P["eps0"], P["gamma"]
L01, L02, ms, mc = P["L01"], P["L02"], P["m_s"], P["m_c"]
L0 = L01 + L02
X1 = L01 / L0
T = L0 * math.sqrt(gam / E)          # time scale (s)
PREF = R**2 / (hh * RG * (1.0 + eps0))
Ms = ms / (gam * Am * L0)
Mc = mc / (gam * Am * L0)


def r0(x):
    return R + (1.0 + eps0) * L0 * x


def Fx(x):
    r = r0(x)
    return PREF * (1.5 - RG / r - r**2 / (2.0 * RG**2))


def dFdx(x):
    r = r0(x)
    return PREF * (RG / r**2 - r / RG**2) * (1.0 + eps0) * L0


def a_of(x):
    return np.exp(Fx(x))


def kh_of(x):
    return T**2 * (Om**2 + 2.0 * mu / r0(x)**3)


A0 = Am * a_of(0.0)
Z0 = A0 * math.sqrt(E * gam)
KHS = kh_of(X1)
KHC = kh_of(1.0)


def _tau(centering_s):
    if centering_s is None or not np.isfinite(centering_s):
        return 0.0
    return T / centering_s


# ------------------------------------------------------------------ shooting
def _rhs(x, y, lh2):
    a = math.exp(Fx(x))
    return [y[1] / a, a * (lh2 - kh_of(x)) * y[0]]


def _shoot(y0, lh, rtol):
    """Integrate from x=0 with start vector y0, return (u(1), p(1))."""
    lh2 = lh * lh
    dt = complex if np.iscomplexobj(np.asarray(y0)) or isinstance(lh, complex) else float
    y0 = np.asarray(y0, dtype=dt)
    atol = rtol * 1e-3
    s1 = solve_ivp(_rhs, (0.0, X1), y0, method="DOP853", rtol=rtol, atol=atol,
                   args=(lh2,))
    u, p = s1.y[0, -1], s1.y[1, -1]
    p = p + Ms * (lh2 - KHS) * u
    s2 = solve_ivp(_rhs, (X1, 1.0), np.array([u, p], dtype=dt), method="DOP853",
                   rtol=rtol, atol=atol, args=(lh2,))
    return s2.y[0, -1], s2.y[1, -1]


def _tip_residual(lh, u1, p1):
    return p1 + Mc * (lh * lh - KHC) * u1


_KB_CACHE = {}


def khb_shoot(rtol=1e-13):
    """Dimensionless khb = u_b'(0) = k_b L0/(E A(0)) by shooting."""
    if rtol in _KB_CACHE:
        return _KB_CACHE[rtol]
    ua, pa = _shoot([1.0, 0.0], 0.0, rtol)
    ub, pb = _shoot([0.0, 1.0], 0.0, rtol)
    ra = _tip_residual(0.0, ua, pa)
    rb = _tip_residual(0.0, ub, pb)
    p0 = -ra / rb                  # p(0) = a0 u'(0)
    val = p0 / a_of(0.0)
    _KB_CACHE[rtol] = val
    return val


def k_b(rtol=1e-13):
    """Static compensation stiffness k_b = E A(0) U_b'(0)  (N/m)."""
    return float(khb_shoot(rtol) * E * A0 / L0)


def char_residual(lh, gain, tau, khb, rtol):
    a0 = a_of(0.0)
    y0 = np.array([gain, a0 * (lh + tau + gain * khb)], dtype=complex)
    u1, p1 = _shoot(y0, complex(lh), rtol)
    return _tip_residual(lh, u1, p1)


def refine_shoot(lh0, gain, tau, rtol=1e-13, tol=1e-14, maxit=40):
    """Complex secant iteration on the tip residual (dimensionless lh)."""
    khb = khb_shoot(rtol)
    x0 = complex(lh0)
    x1 = x0 * (1.0 + 1e-7) + 1e-9
    f0 = char_residual(x0, gain, tau, khb, rtol)
    f1 = char_residual(x1, gain, tau, khb, rtol)
    for _ in range(maxit):
        if f1 == f0:
            break
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        x0, f0 = x1, f1
        x1 = x2
        f1 = char_residual(x1, gain, tau, khb, rtol)
        if abs(x1 - x0) < tol * abs(x1):
            break
    return x1


# ------------------------------------------------------------------ Chebyshev
def _cheb(N):
    """Trefethen's Chebyshev differentiation matrix on ascending points in [-1,1]."""
    t = -np.cos(np.pi * np.arange(N + 1) / N)
    c = np.ones(N + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(N + 1)
    X = np.tile(t, (N + 1, 1)).T
    dX = X - X.T
    D = np.outer(c, 1.0 / c) / (dX + np.eye(N + 1))
    D -= np.diag(D.sum(axis=1))
    return t, D


_CHEB_CACHE = {}


def _cheb_ops(N):
    if N in _CHEB_CACHE:
        return _CHEB_CACHE[N]
    t, D = _cheb(N)
    segs = []
    for (lo, hi) in ((0.0, X1), (X1, 1.0)):
        x = lo + (hi - lo) * (t + 1.0) / 2.0
        Dx = D * 2.0 / (hi - lo)
        segs.append((x, Dx, Dx @ Dx))
    n = 2 * (N + 1)
    K0 = np.zeros((n, n))
    K2 = np.zeros((n, n))
    # interior rows: u'' + F' u' + kh u = lh^2 u
    for k, (x, Dx, D2) in enumerate(segs):
        off = k * (N + 1)
        for i in range(1, N):
            row = off + i
            K0[row, off:off + N + 1] = D2[i] + dFdx(x[i]) * Dx[i]
            K0[row, off + i] += kh_of(x[i])
            K2[row, off + i] = -1.0
    xl, Dl, _ = segs[0]
    xr, Dr, _ = segs[1]
    a1 = a_of(X1)
    # continuity  (row N)
    rc = N
    K0[rc, N] = 1.0
    K0[rc, N + 1] = -1.0
    # jump a (u'_R - u'_L) - M_s (lh^2 - kh_s) u = 0   (row N+1)
    rj = N + 1
    K0[rj, N + 1:] += a1 * Dr[0]
    K0[rj, :N + 1] -= a1 * Dl[N]
    K0[rj, N] += Ms * KHS
    K2[rj, N] = -Ms
    # tip  -a u'(1) - M_c (lh^2 - kh_c) u(1) = 0  -> a u' + M_c (lh^2-kh_c) u = 0
    rt = n - 1
    K0[rt, N + 1:] += a_of(1.0) * Dr[N]
    K0[rt, n - 1] += -Mc * KHC
    K2[rt, n - 1] = Mc
    ops = dict(N=N, n=n, K0=K0, K2=K2, Dl0=Dl[0].copy())
    _CHEB_CACHE[N] = ops
    return ops


def khb_cheb(N=40):
    o = _cheb_ops(N)
    K = o["K0"].copy()
    rhs = np.zeros(o["n"])
    K[0, :] = 0.0
    K[0, 0] = 1.0
    rhs[0] = 1.0
    u = np.linalg.solve(K, rhs)
    return float(o["Dl0"] @ u[:N + 1])


def cheb_eigs(gain, tau, khb, N=40):
    """All finite eigenvalues lh of the collocated quadratic problem."""
    o = _cheb_ops(N)
    n = o["n"]
    K0 = o["K0"].copy()
    K1 = np.zeros((n, n))
    K2 = o["K2"]
    # anchor row 0:  g (u'(0) - khb u0) - tau u0 - lh u0 = 0
    K0[0, :] = 0.0
    K0[0, :N + 1] = gain * o["Dl0"]
    K0[0, 0] += -gain * khb - tau
    K1[0, 0] = -1.0
    I = np.eye(n)
    Zr = np.zeros((n, n))
    Aa = np.block([[Zr, I], [-K0, -K1]])
    Bb = np.block([[I, Zr], [Zr, K2]])
    w = sla.eig(Aa, Bb, right=False)
    w = w[np.isfinite(w)]
    w = w[np.abs(w) < 1e3]
    return w


def refine_cheb(lh0, gain, tau, N=48, maxit=40):
    """Secant refinement of a root of the collocated quadratic problem Q(lh),
    using f(lh) = 1 / (c^T Q(lh)^{-1} b) (zero exactly at eigenvalues).  This
    avoids the round-off (~1e-9) of the dense companion eigen-solve."""
    o = _cheb_ops(N)
    n = o["n"]
    K0 = o["K0"].copy()
    K1 = np.zeros((n, n))
    K0[0, :] = 0.0
    K0[0, :N + 1] = gain * o["Dl0"]
    K0[0, 0] += -gain * khb_cheb(N) - tau
    K1[0, 0] = -1.0
    rng = np.random.default_rng(12345)
    b = rng.standard_normal(n)
    c = rng.standard_normal(n)

    def f(z):
        return 1.0 / (c @ np.linalg.solve(K0 + z * K1 + z * z * o["K2"], b))

    x0 = complex(lh0)
    x1 = x0 * (1.0 + 1e-8)
    f0, f1 = f(x0), f(x1)
    for _ in range(maxit):
        if f1 == f0:
            break
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        x0, f0 = x1, f1
        x1 = x2
        f1 = f(x1)
        if abs(x1 - x0) < 1e-15 * abs(x1):
            break
    return x1


def open_loop_cheb(N=40, nmodes=3):
    w = cheb_eigs(0.0, 0.0, 0.0, N)
    w = w[(w.imag > 1e-8)]
    w = np.sort(w.imag)
    return w[:nmodes]


def track_branch(gain, tau, khb, N=40, dg_max=5e-4):
    """Follow the first-mode root from g=0 (lh = i w1) to `gain`."""
    lh = 1j * open_loop_cheb(N, 1)[0]
    if gain == 0.0:
        return lh
    g, prev, prev_g = 0.0, None, None
    dg = min(dg_max, abs(gain))
    sgn = 1.0 if gain > 0 else -1.0
    while abs(g) < abs(gain) * (1 - 1e-14):
        step = min(dg, abs(gain) - abs(g))
        gn = g + sgn * step
        if prev is None:
            pred = lh
        else:
            pred = lh + (lh - prev) * (gn - g) / (g - prev_g)
        w = cheb_eigs(gn, tau, khb, N)
        d = np.abs(w - pred)
        idx = np.argsort(d)
        d1, d2 = d[idx[0]], d[idx[1]]
        move = abs(w[idx[0]] - lh)
        if (d2 < 3.0 * d1 or move > 0.05 * abs(lh)) and step > 1e-7:
            dg = step / 2.0
            continue
        prev, prev_g = lh, g
        lh, g = w[idx[0]], gn
        dg = min(dg_max, dg * 1.5)
    return lh


_MODE_CACHE = {}


def first_mode(gain, centering_s=86400.0, rtol=1e-13, N=40):
    """First-mode-branch eigenvalue lambda (1/s) for gain g and centering time."""
    key = (float(gain), float(centering_s) if centering_s is not None else math.inf,
           rtol, N)
    if key in _MODE_CACHE:
        return _MODE_CACHE[key]
    tau = _tau(centering_s)
    khb_c = khb_cheb(N)
    lh_c = track_branch(float(gain), tau, khb_c, N)
    lh = refine_shoot(lh_c, float(gain), tau, rtol)
    lam = complex(lh) / T
    _MODE_CACHE[key] = lam
    return lam


def omega1(rtol=1e-13):
    return first_mode(0.0, math.inf, rtol).imag


def open_loop_periods(nmodes=3, rtol=1e-13, N=40):
    out = []
    for w in open_loop_cheb(N, nmodes):
        lh = refine_shoot(1j * w, 0.0, 0.0, rtol)
        out.append(2 * math.pi * T / lh.imag / 3600.0)
    return out


def _summ(lam):
    return dict(lambda_re=lam.real, lambda_im=lam.imag,
                period_h=2 * math.pi / lam.imag / 3600.0,
                zeta=-lam.real / abs(lam))


CASES = [(g, 86400.0) for g in (0.0, 0.003, 0.01, 0.03, 0.05)] + [(0.01, math.inf)]


if __name__ == "__main__":
    import time
    t0 = time.time()
    kb = k_b()
    print(f"T = {T:.6f} s, Z0 = {Z0:.9g} kg/s, A(0) = {A0:.9e} m^2")
    print(f"k_b (shoot rtol 1e-13) = {kb:.12e} N/m")
    conv = {"k_b_shoot": {}, "k_b_cheb": {}, "cases": []}
    for rt in (1e-9, 1e-11, 1e-13):
        conv["k_b_shoot"][f"{rt:g}"] = k_b(rt)
    for N in (16, 24, 32, 40, 48, 64):
        conv["k_b_cheb"][str(N)] = khb_cheb(N) * E * A0 / L0
    print("k_b convergence, shooting:", conv["k_b_shoot"])
    print("k_b convergence, Chebyshev:", conv["k_b_cheb"])

    w1 = omega1()
    per = open_loop_periods(3)
    print(f"omega1 = {w1:.12e} rad/s ; open-loop periods (h): "
          + ", ".join(f"{p:.9f}" for p in per))

    rows = []
    print(f"\n{'g':>6} {'t_c (s)':>9} {'Re lambda (1/s)':>22} {'Im lambda (1/s)':>22}"
          f" {'period (h)':>14} {'zeta':>16}")
    for g, tc in CASES:
        lam = first_mode(g, tc)
        d = dict(gain=g, centering_s=(tc if np.isfinite(tc) else None))
        d.update(_summ(lam))
        rows.append(d)
        print(f"{g:6.3f} {tc:9.0f} {lam.real:22.14e} {lam.imag:22.14e}"
              f" {d['period_h']:14.10f} {d['zeta']:16.10e}")
        # convergence study for this case
        tau = _tau(tc)
        c = dict(gain=g, centering_s=d["centering_s"], shoot={}, cheb={})
        for rt in (1e-9, 1e-11, 1e-13):
            lh = refine_shoot(lam * T, g, tau, rt)
            c["shoot"][f"{rt:g}"] = [lh.real / T, lh.imag / T]
        for N in (16, 24, 32, 40, 48, 64):
            w = cheb_eigs(g, tau, khb_cheb(N), N)
            lc = w[np.argmin(np.abs(w - lam * T))]
            lc = refine_cheb(lc, g, tau, N) / T
            c["cheb"][str(N)] = [lc.real, lc.imag]
        conv["cases"].append(c)

    print("\nConvergence (relative |lambda - lambda_ref|/|lambda_ref|, ref = shoot rtol 1e-13):")
    for c, r in zip(conv["cases"], rows):
        ref = complex(r["lambda_re"], r["lambda_im"])
        s = " ".join(f"shoot{k}:{abs(complex(*v) - ref) / abs(ref):.1e}"
                     for k, v in c["shoot"].items())
        q = " ".join(f"cheb{k}:{abs(complex(*v) - ref) / abs(ref):.1e}"
                     for k, v in c["cheb"].items())
        print(f"  g={c['gain']:<6} tc={c['centering_s']}: {s} | {q}")

    out = dict(
        description="First-mode branch eigenvalues of radial ribbon with actively "
                    "controlled anchor (independent shooting + Chebyshev solver)",
        omega1=w1, period1_h=2 * math.pi / w1 / 3600.0,
        open_loop_periods_h=per, k_b=kb, Z0=Z0, A0=A0,
        cases=rows, convergence=conv, runtime_s=time.time() - t0,
    )
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "anchor_eigen.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=2)
    print(f"\nwrote {path}  ({time.time() - t0:.1f} s)")
