"""Independent eigen-solver: radial ribbon of a space elevator with a fixed
anchor and an actively controlled counterweight winch (compensated dashpot
in the tether between the ribbon top and the counterweight).
Uses only numpy / scipy.

Equations (SI, rotating frame, radial displacement U(s,t), s unstretched coord.)
-------------------------------------------------------------------------------
  r0(s)   = R + (1+eps0) s,                       s in [0, L0], L0 = L01 + L02
  A(s)    = A_m exp F(s),
  F(s)    = R^2/(h R_G (1+eps0)) [3/2 - R_G/r0 - r0^2/(2 R_G^2)]
  rho(s)  = gamma A(s),   kappa(r) = Omega^2 + 2 mu / r^3
  rho U_tt = (E A U_s)_s + rho kappa(r0) U
  anchor   (s=0)  : U(0,t) = 0                                  (fixed)
  station  (s=L01): U continuous, [E A U_s]^+_- = m_s (U_tt - kappa_s U)
  top      (s=L0) : massless ribbon end, tether tension perturbation
                    dT = E A(L0) U_s(L0,t)
  counterweight   : U_c = U(L0,t) + c(t)   (c = paid-out tether length)
                    m_c (U_c,tt - kappa_c U_c) = -dT
  winch law       : dT = kappa_tot c + (Z_L/g) c_t,
                    Z_L = A(L0) sqrt(E gamma),  kappa_tot = k_c + Z_L/(g t_c)
                    (equivalently  Z_L c_t = g (dT - k_c c) - Z_L c / t_c)
  i.e. the winch is a Kelvin-Voigt element (spring kappa_tot, dashpot Z_L/g)
  in series between the ribbon top and the counterweight mass.
  k_c = static dT/c: static ribbon (U_tt = 0) with U(0) = 0, station jump
        [E A U']^+_- = -m_s kappa_s U, and -m_c kappa_c (U(L0) + c) = -dT,
        dT = E A(L0) U'(L0).  With U = alpha U_a (U_a(0) = 0, E A U_a'(0) = 1):
        k_c = m_c kappa_c P_a / (P_a - m_c kappa_c U_a(L0)),  P_a = E A U_a'(L0).
Normal modes U(s) e^{lambda t}, c = C e^{lambda t}:
  g dT = (g k_c + Z_L/t_c + lambda Z_L) C  ->  g = 0 gives C = 0 (rigid tether,
  classical tip-mass problem -E A U_s(L0) = m_c (lambda^2 - kappa_c) U(L0)).

Non-dimensionalisation used internally
--------------------------------------
x = s/L0, T = L0 sqrt(gamma/E) (end-to-end wave travel time), lh = lambda T,
a = A/A_m, p = a du/dx (force / (E A_m U0/L0)), kh = T^2 kappa,
M = m/(gamma A_m L0), stiffness unit E A_m/L0.  The dimensionless winch
impedance is exactly a1 = a(1) = A(L0)/A_m, and Z_L/(g t_c) -> a1 tau/g with
tau = T/t_c.  Then
  u' = p/a,  p' = a (lh^2 - kh) u,  u(0) = 0,
  jump    p(x1+) - p(x1-) = M_s (lh^2 - kh_s) u(x1),
  top     p(1) + M_c (lh^2 - kh_c) (u(1) + C) = 0,
  winch   g p(1) = (g kch + a1 tau + a1 lh) C,      kch = k_c L0/(E A_m).
Eliminating C with D = g kch + a1 (tau + lh) gives the pole-free
characteristic function  f(lh) = D p1 + M_c (lh^2 - kh_c)(D u1 + g p1).
(For g = 0, f = a1 (tau + lh) x [classical tip-mass residual]: the open-loop
spectrum plus the pure centering root lh = -tau.)

Methods (two independent discretisations)
-----------------------------------------
1. Shooting (primary, returned values): the complex system (u, p) is
   integrated with scipy DOP853 from x = 0 with (u, p) = (0, 1), the station
   jump is applied at x1 = L01/L0, and f(lh) is driven to zero by a complex
   secant iteration.  k_c: one real shot at lh = 0 and the closed formula above.
2. Chebyshev collocation (two spectral elements, [0,x1] and [x1,1], N+1 nodes
   each) of u'' + F_x u' + kh u = lh^2 u, plus the extra unknown C, with the
   anchor, continuity, jump, top and winch rows: quadratic eigenproblem
   (K0 + lh K1 + lh^2 K2) v = 0 (K1 only in the winch row), solved by companion
   linearisation (scipy.linalg.eig).  Used (N = 24) to follow the first-mode
   branch from g = 0 (lh = i w1): linear predictor in g, nearest root, step
   halved when the nearest root is ambiguous (2nd nearest < 3x nearest) or moves
   > 3 %; steps max(5e-4, 0.02 g).  The tracked root seeds (a) the shooting
   secant and (b) an independent secant on the collocated problem itself
   (f = 1/(c^T Q(lh)^{-1} b)) at N = 16 ... 64.  k_c by collocation: solve the
   lh = 0 system with C = 1 prescribed.
Optimal gain: tracked scan on 121 log-spaced gains in [1e-4, 100] (one single
maximum of -Re lambda_1), then bounded Brent in log10 g (xatol 1e-7) on the
shooting eigenvalue; repeated independently on the Chebyshev (N = 48)
eigenvalue.

Results (t_c = 86400 s; values obtained on this machine, see the json)
----------------------------------------------------------------------
  T = 3482.1137 s, A_L = 4.967118e-6 m^2, Z_L = 179.0143 kg/s,
  k_c = 2.0178332862e-3 N/m  (m_c kappa_c = 1.9617e-3 N/m; the ribbon's
        compliance raises it by 2.9 %), positive.
  open-loop periods 5.758439774, 2.122251066, 1.024164074 h.
     g     Re lambda_1 (1/s)    Im lambda_1 (1/s)   period (h)   zeta
   0.003   -1.124787e-07        3.030865e-04        5.758519     3.711e-4
   0.01    -3.750028e-07        3.030775e-04        5.758690     1.237e-3
   0.03    -1.125619e-06        3.030583e-04        5.759055     3.714e-3
   0.1     -3.758284e-06        3.030650e-04        5.758927     1.240e-2
   0.3     -1.130409e-05        3.037320e-04        5.746281     3.719e-2
   1       -3.648015e-05        3.145372e-04        5.548880     0.11521
   3       -4.120391e-05        3.686379e-04        4.734535     0.11108
   10      -1.346855e-05        3.843073e-04        4.541494     0.03502
  optimum (max -Re lambda_1 on (0,100]): g = 1.85002, lambda_1 =
        -5.104783e-05 + 3.436134e-04 i (1/s), period 5.0793 h, zeta = 0.14695
        (max zeta = 0.14804 at g = 1.7056).  The branch stays oscillatory on
        the whole range (min Im lambda_1 = 3.03e-4 1/s): never overdamped.
  Physics: zeta ~ 0.124 g for small g (the anchor controller gives ~4.6 g);
  the optimum g ~ Z_L/(m_c w1) = 1.79 is the classical series mass-dashpot
  optimum (dashpot impedance = counterweight inertial impedance).  For
  g -> inf the counterweight decouples (dashpot vanishes, spring -> k_c), the
  branch tends to the free-top value (4.527 h), and the counterweight bobs on
  the compensating spring in a slow pair (period ~240 h at g = 100, -> 0 as g
  -> inf because k_c is the static stiffness).  The achievable damping is
  bounded by the 5.76 h -> 4.53 h frequency split, hence zeta <= ~0.15,
  the lower end of what the anchor controller gives.
  A real root lh ~ -1.9/g (the counterweight sliding on the dashpot) enters
  the low spectrum for g >~ 1; it never merges with the first-mode branch.

Convergence evidence (see __main__ output / json "convergence")
---------------------------------------------------------------
* Shooting rtol 1e-9, 1e-11, 1e-13 (atol = 1e-3 rtol): lambda_1 changes by
  ~4e-11 and ~7e-13 relative to rtol 1e-13; k_c by 1e-12 and 2e-14.
* Chebyshev N = 16, 24, 32, 40, 48, 64 per element: relative deviation from
  shooting ~4e-5, 2e-7, 1e-9, 4e-12, <1.2e-12, <1.8e-12 for every case
  (spectral convergence to round-off); k_c: 1e-6, 6e-9, 3e-11, <1e-12.
* Method agreement (shooting vs Chebyshev N = 48, same gain): lambda_1
  <= 1.2e-12 relative for all cases and at the optimum, open-loop periods
  <= 3e-13, k_c 5e-13.  The two independent Brent optima agree to 2e-7 in g
  and 1e-13 in max(-Re lambda_1) (the maximum is flat, so g is determined
  only to ~sqrt of the tolerance).
* Branch tracking with 10x finer gain steps gives identical roots (<= 1e-12).
Runtime: first_mode() cold (empty continuation cache) ~1.5 s at g = 1.85 and
~4 s at g = 100; cached continuation makes later calls ~0.1-0.5 s.  The
__main__ block (full convergence study, scan, optimum) takes ~50 s.
"""
import json
import math
import os
import time

import numpy as np
import scipy.linalg as sla
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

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
T = L0 * math.sqrt(gam / E)          # end-to-end wave travel time (s)
PREF = R**2 / (hh * RG * (1.0 + eps0))
Ms = ms / (gam * Am * L0)
Mc = mc / (gam * Am * L0)
KSCALE = E * Am / L0                 # stiffness scale (N/m)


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


A1 = float(a_of(1.0))                # a(1) = A(L0)/A_m = dimensionless Z_L
A_L = Am * A1
Z_L = A_L * math.sqrt(E * gam)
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


def _shoot(lh, rtol):
    """Integrate from x=0 with u(0)=0, p(0)=1 (fixed anchor); apply the
    station jump; return (u(1), p(1))."""
    lh2 = lh * lh
    dt = complex if isinstance(lh, complex) else float
    atol = rtol * 1e-3
    y0 = np.array([0.0, 1.0], dtype=dt)
    s1 = solve_ivp(_rhs, (0.0, X1), y0, method="DOP853", rtol=rtol, atol=atol,
                   args=(lh2,))
    u, p = s1.y[0, -1], s1.y[1, -1]
    p = p + Ms * (lh2 - KHS) * u
    s2 = solve_ivp(_rhs, (X1, 1.0), np.array([u, p], dtype=dt), method="DOP853",
                   rtol=rtol, atol=atol, args=(lh2,))
    return s2.y[0, -1], s2.y[1, -1]


_KC_CACHE = {}


def kch_shoot(rtol=1e-13):
    """Dimensionless static stiffness kh_c = k_c / (E A_m / L0) by shooting.
    Static ribbon (lh = 0) from u(0)=0, p(0)=1 scaled by alpha;
    tip: p(1) = dT, counterweight  -M_c kh_c (u(1) + c) = -dT  ->  dT / c."""
    if rtol in _KC_CACHE:
        return _KC_CACHE[rtol]
    ua, pa = _shoot(0.0, rtol)
    m = Mc * KHC
    val = m * pa / (pa - m * ua)
    _KC_CACHE[rtol] = val
    return val


def k_c(rtol=1e-13):
    """Static tether stiffness k_c = dT/dc (N/m)."""
    return float(kch_shoot(rtol) * KSCALE)


def char_residual(lh, gain, tau, kch, rtol):
    """Characteristic function (polynomial in the control, no poles):
    D = g kh_c + a1 (tau + lh)  [g x control-law impedance],
    f = D p1 + M_c (lh^2 - kh_c_grav) (D u1 + g p1)."""
    u1, p1 = _shoot(complex(lh), rtol)
    D = gain * kch + A1 * (tau + lh)
    return D * p1 + Mc * (lh * lh - KHC) * (D * u1 + gain * p1)


def refine_shoot(lh0, gain, tau, rtol=1e-13, tol=1e-14, maxit=40):
    """Complex secant iteration on char_residual (dimensionless lh)."""
    kch = kch_shoot(rtol)
    x0 = complex(lh0)
    x1 = x0 * (1.0 + 1e-7) + 1e-9
    f0 = char_residual(x0, gain, tau, kch, rtol)
    f1 = char_residual(x1, gain, tau, kch, rtol)
    for _ in range(maxit):
        if f1 == f0:
            break
        x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
        x0, f0 = x1, f1
        x1 = x2
        f1 = char_residual(x1, gain, tau, kch, rtol)
        if abs(x1 - x0) < tol * abs(x1):
            break
    return x1


# ------------------------------------------------------------------ Chebyshev
def _cheb(N):
    """Chebyshev differentiation matrix on ascending points in [-1,1]."""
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
    """Gain-independent parts.  Unknowns: u at the 2(N+1) nodes of the two
    elements, then C (paid-out tether amplitude), n = 2N+3."""
    if N in _CHEB_CACHE:
        return _CHEB_CACHE[N]
    t, D = _cheb(N)
    segs = []
    for (lo, hi) in ((0.0, X1), (X1, 1.0)):
        x = lo + (hi - lo) * (t + 1.0) / 2.0
        Dx = D * 2.0 / (hi - lo)
        segs.append((x, Dx, Dx @ Dx))
    nu = 2 * (N + 1)
    n = nu + 1
    iC = nu
    K0 = np.zeros((n, n))
    K2 = np.zeros((n, n))
    for k, (x, Dx, D2) in enumerate(segs):
        off = k * (N + 1)
        for i in range(1, N):
            row = off + i
            K0[row, off:off + N + 1] = D2[i] + dFdx(x[i]) * Dx[i]
            K0[row, off + i] += kh_of(x[i])
            K2[row, off + i] = -1.0
    _, Dl, _ = segs[0]
    _, Dr, _ = segs[1]
    a1s = a_of(X1)
    # anchor u(0) = 0  (row 0)
    K0[0, 0] = 1.0
    # continuity (row N)
    K0[N, N] = 1.0
    K0[N, N + 1] = -1.0
    # station jump a(u'_R - u'_L) - M_s (lh^2 - kh_s) u = 0  (row N+1)
    rj = N + 1
    K0[rj, N + 1:nu] += a1s * Dr[0]
    K0[rj, :N + 1] -= a1s * Dl[N]
    K0[rj, N] += Ms * KHS
    K2[rj, N] = -Ms
    # tip / counterweight: a1 u'(1) + M_c (lh^2 - kh_c)(u(1) + C) = 0  (row nu-1)
    rt = nu - 1
    K0[rt, N + 1:nu] += A1 * Dr[N]
    K0[rt, nu - 1] += -Mc * KHC
    K0[rt, iC] += -Mc * KHC
    K2[rt, nu - 1] = Mc
    K2[rt, iC] = Mc
    ops = dict(N=N, n=n, nu=nu, iC=iC, K0=K0, K2=K2, DrN=Dr[N].copy())
    _CHEB_CACHE[N] = ops
    return ops


def kch_cheb(N=40):
    """Static stiffness by collocation: lh = 0, C = 1 prescribed."""
    o = _cheb_ops(N)
    N_, nu, iC = o["N"], o["nu"], o["iC"]
    K = o["K0"].copy()
    rhs = np.zeros(o["n"])
    K[iC, :] = 0.0
    K[iC, iC] = 1.0
    rhs[iC] = 1.0
    u = np.linalg.solve(K, rhs)
    return float(A1 * (o["DrN"] @ u[N_ + 1:nu]))


def _control_mats(gain, tau, kch, N):
    """K0, K1, K2 with the control row  g a1 u'(1) - (g kh + a1 tau) C - lh a1 C = 0."""
    o = _cheb_ops(N)
    n, nu, iC = o["n"], o["nu"], o["iC"]
    K0 = o["K0"].copy()
    K1 = np.zeros((n, n))
    K0[iC, N + 1:nu] = gain * A1 * o["DrN"]
    K0[iC, iC] = -(gain * kch + A1 * tau)
    K1[iC, iC] = -A1
    return K0, K1, o["K2"]


def cheb_eigs(gain, tau, kch, N=40):
    """All finite eigenvalues lh of the collocated quadratic problem
    (companion linearisation, generalized eigenproblem)."""
    K0, K1, K2 = _control_mats(gain, tau, kch, N)
    n = K0.shape[0]
    I = np.eye(n)
    Zr = np.zeros((n, n))
    Aa = np.block([[Zr, I], [-K0, -K1]])
    Bb = np.block([[I, Zr], [Zr, K2]])
    w = sla.eig(Aa, Bb, right=False, check_finite=False)
    w = w[np.isfinite(w)]
    w = w[np.abs(w) < 1e3]
    return w


def refine_cheb(lh0, gain, tau, N=48, maxit=40):
    """Secant refinement of a root of the collocated Q(lh) using
    f(lh) = 1/(c^T Q(lh)^{-1} b) (removes eig round-off)."""
    K0, K1, K2 = _control_mats(gain, tau, kch_cheb(N), N)
    n = K0.shape[0]
    rng = np.random.default_rng(12345)
    b = rng.standard_normal(n)
    c = rng.standard_normal(n)

    def f(z):
        return 1.0 / (c @ np.linalg.solve(K0 + z * K1 + z * z * K2, b))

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


# ------------------------------------------------------------------ tracking
TRACK_N = 24
_PATH = {}      # (tau, N) -> list of (g, lh) along the first-mode branch


def _next_step(g, dg_abs, rel):
    return max(dg_abs, rel * g)


def track_branch(gain, tau, N=TRACK_N, dg_abs=5e-4, rel=0.02):
    """Follow the first-mode root from g = 0 (lh = i w1) to `gain` with the
    Chebyshev eigenvalues: linear predictor in g, nearest root, step halved
    when the nearest root is ambiguous or jumps.  The path is cached and
    re-used (continuation restarts from the last tracked point <= gain)."""
    key = (tau, N, dg_abs, rel)
    kch = kch_cheb(N)
    if key not in _PATH:
        _PATH[key] = [(0.0, 1j * open_loop_cheb(N, 1)[0])]
    path = _PATH[key]
    gs = [p[0] for p in path]
    j = int(np.searchsorted(gs, gain, side="right")) - 1
    if abs(gs[j] - gain) <= 1e-15 * max(1.0, gain):
        return path[j][1]
    g, lh = path[j]
    prev = path[j - 1] if j > 0 else None
    newpts = []
    dg = _next_step(g, dg_abs, rel)
    while g < gain * (1 - 1e-14):
        step = min(dg, gain - g)
        gn = g + step
        if prev is None:
            pred = lh
        else:
            pred = lh + (lh - prev[1]) * (gn - g) / (g - prev[0])
        w = cheb_eigs(gn, tau, kch, N)
        d = np.abs(w - pred)
        idx = np.argsort(d)
        d1, d2 = d[idx[0]], d[idx[1]]
        move = abs(w[idx[0]] - lh)
        if (d2 < 3.0 * d1 or move > 0.03 * abs(lh)) and step > 1e-9 * max(1, g):
            dg = step / 2.0
            continue
        prev = (g, lh)
        lh, g = w[idx[0]], gn
        newpts.append((g, lh))
        dg = min(_next_step(g, dg_abs, rel), dg * 1.5)
    # merge new points into the cached path (keep it sorted by g)
    if j == len(path) - 1:
        path.extend(newpts)
    return lh


_MODE_CACHE = {}


def first_mode_lh(gain, centering_s=86400.0, rtol=1e-13, N=TRACK_N):
    key = (float(gain), float(centering_s) if centering_s is not None else math.inf,
           rtol, N)
    if key in _MODE_CACHE:
        return _MODE_CACHE[key]
    tau = _tau(centering_s)
    lh_c = track_branch(float(gain), tau, N)
    lh = refine_shoot(lh_c, float(gain), tau, rtol)
    _MODE_CACHE[key] = lh
    return lh


def first_mode(gain, centering_s=86400.0, rtol=1e-13):
    """First-mode-branch eigenvalue lambda_1 (1/s) for winch gain g and
    centering time t_c (continuation of the g = 0, 5.76 h mode)."""
    return complex(first_mode_lh(gain, centering_s, rtol)) / T


def open_loop_periods(nmodes=3, rtol=1e-13, N=40):
    out = []
    for w in open_loop_cheb(N, nmodes):
        lh = refine_shoot(1j * w, 0.0, 0.0, rtol)
        out.append(2 * math.pi * T / lh.imag / 3600.0)
    return out


def _summ(lam):
    return dict(lambda_re=lam.real, lambda_im=lam.imag,
                period_h=(2 * math.pi / lam.imag / 3600.0 if lam.imag != 0 else None),
                zeta=-lam.real / abs(lam))


def optimal_gain(centering_s=86400.0, gmax=100.0):
    """Gain in (0, gmax] maximising -Re(lambda_1): tracked log-grid scan, then
    bounded Brent search in log10(g) on the shooting eigenvalue."""
    grid = np.logspace(-4, math.log10(gmax), 121)
    vals = [first_mode(g, centering_s).real for g in grid]
    k = int(np.argmin(vals))
    lo = grid[max(k - 1, 0)]
    hi = grid[min(k + 1, len(grid) - 1)]
    if k == len(grid) - 1:
        return gmax, first_mode(gmax, centering_s), grid, vals
    res = minimize_scalar(lambda lg: first_mode(10**lg, centering_s).real,
                          bounds=(math.log10(lo), math.log10(hi)), method="bounded",
                          options=dict(xatol=1e-7))
    g = 10**res.x
    return g, first_mode(g, centering_s), grid, vals


CASE_GAINS = (0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0)


def _rel(a, b):
    return abs(complex(a) - complex(b)) / abs(complex(b))


if __name__ == "__main__":
    t0 = time.time()
    TC = 86400.0
    tau = _tau(TC)
    print(f"T = {T:.6f} s, A_L = {A_L:.9e} m^2, Z_L = {Z_L:.9g} kg/s, "
          f"M_c = {Mc:.6f}, M_s = {Ms:.6f}")
    kc = k_c()
    mck = mc * KHC / T**2
    print(f"k_c (shoot rtol 1e-13) = {kc:.12e} N/m   (m_c kappa_c = {mck:.12e} N/m)")
    conv = {"k_c_shoot": {}, "k_c_cheb": {}, "open_loop_cheb48_rel": [], "cases": []}
    for rt in (1e-9, 1e-11, 1e-13):
        conv["k_c_shoot"][f"{rt:g}"] = k_c(rt)
    for N in (16, 24, 32, 40, 48, 64):
        conv["k_c_cheb"][str(N)] = kch_cheb(N) * KSCALE
    print("k_c convergence, shooting:", conv["k_c_shoot"])
    print("k_c convergence, Chebyshev:", conv["k_c_cheb"])
    agree = {"k_c": abs(conv["k_c_cheb"]["48"] - kc) / kc}

    # ---- open loop (g = 0, rigid winch): classical tip-mass ribbon
    per = open_loop_periods(3)
    wch = open_loop_cheb(40, 3)
    for w, pr in zip(wch, per):
        lc = refine_cheb(1j * w, 0.0, 0.0, 48)
        ps = 2 * math.pi * T / lc.imag / 3600.0
        conv["open_loop_cheb48_rel"].append(abs(ps - pr) / pr)
    agree["open_loop"] = max(conv["open_loop_cheb48_rel"])
    print("open-loop periods (h): " + ", ".join(f"{p:.9f}" for p in per),
          " cheb48 rel. dev:", conv["open_loop_cheb48_rel"])

    # ---- first-mode branch at the requested gains
    rows = []
    agree_cases = []
    print(f"\n{'g':>7} {'Re lambda (1/s)':>22} {'Im lambda (1/s)':>22}"
          f" {'period (h)':>14} {'zeta':>14} {'|shoot-cheb48|':>14}")
    for g in CASE_GAINS:
        ts = time.time()
        lam = first_mode(g, TC)
        dtc = time.time() - ts
        lh_track = track_branch(g, tau)
        c = dict(gain=g, shoot={}, cheb={}, first_mode_call_s=dtc)
        for rt in (1e-9, 1e-11, 1e-13):
            lh = refine_shoot(lh_track, g, tau, rt)
            c["shoot"][f"{rt:g}"] = [lh.real / T, lh.imag / T]
        for N in (16, 24, 32, 40, 48, 64):
            lc = refine_cheb(lh_track, g, tau, N) / T
            c["cheb"][str(N)] = [lc.real, lc.imag]
        conv["cases"].append(c)
        a = _rel(complex(*c["cheb"]["48"]), lam)
        agree_cases.append(a)
        d = dict(gain=g, centering_s=TC)
        d.update(_summ(lam))
        rows.append(d)
        print(f"{g:7.3f} {lam.real:22.14e} {lam.imag:22.14e}"
              f" {d['period_h']:14.10f} {d['zeta']:14.10f} {a:14.2e}  ({dtc:.2f} s)")
    agree["cases_max"] = max(agree_cases)

    print("\nConvergence (relative |lambda - ref|/|ref|, ref = shoot rtol 1e-13):")
    for c, r in zip(conv["cases"], rows):
        ref = complex(r["lambda_re"], r["lambda_im"])
        s1 = " ".join(f"shoot{k}:{_rel(complex(*v), ref):.1e}" for k, v in c["shoot"].items())
        s2 = " ".join(f"cheb{k}:{_rel(complex(*v), ref):.1e}" for k, v in c["cheb"].items())
        print(f"  g={c['gain']:<6} {s1} | {s2}")

    # ---- branch-tracking robustness: 10x finer continuation steps
    fine = {}
    for g in CASE_GAINS:
        lf = track_branch(g, tau, TRACK_N, dg_abs=5e-5, rel=0.002)
        fine[str(g)] = _rel(lf, track_branch(g, tau))
    conv["tracking_fine_vs_default_rel"] = fine
    print("\nfine-step tracking vs default (rel):", fine)

    # ---- optimal gain in (0, 100]
    g_opt, lam_opt, grid, vals = optimal_gain(TC, 100.0)
    lam_grid = [first_mode(g, TC) for g in grid]
    min_im = min(z.imag for z in lam_grid)
    path = _PATH[(tau, TRACK_N, 5e-4, 0.02)]
    min_im_path = min(z[1].imag for z in path) / T
    print(f"\noptimal gain (shooting+Brent) g = {g_opt:.8f}: lambda = {lam_opt!r}, "
          f"zeta = {-lam_opt.real / abs(lam_opt):.8f}, period = "
          f"{2 * math.pi / lam_opt.imag / 3600:.6f} h")
    print(f"min Im(lambda_1) on the tracked path = {min_im_path:.6e} 1/s "
          f"(branch stays oscillatory, never overdamped)")
    # independent Chebyshev-only optimum (N = 48)
    res = minimize_scalar(
        lambda lg: refine_cheb(track_branch(10**lg, tau), 10**lg, tau, 48).real,
        bounds=(math.log10(g_opt) - 0.05, math.log10(g_opt) + 0.05), method="bounded",
        options=dict(xatol=1e-7))
    g_opt_c = 10**res.x
    lam_opt_c = refine_cheb(track_branch(g_opt_c, tau), g_opt_c, tau, 48) / T
    lam_at_gopt_c = refine_cheb(track_branch(g_opt, tau), g_opt, tau, 48) / T
    agree["optimum_lambda_same_gain"] = _rel(lam_at_gopt_c, lam_opt)
    agree_opt = dict(gain=abs(g_opt_c - g_opt) / g_opt,
                     max_decay_rate=abs(lam_opt_c.real - lam_opt.real) / abs(lam_opt.real),
                     lambda_at_own_optima=_rel(lam_opt_c, lam_opt))
    print(f"Chebyshev-only optimum: g = {g_opt_c:.8f}, lambda = {lam_opt_c!r}")
    print("method agreement (same gain):", agree)
    print("optimum location agreement (flat maximum, Brent xatol 1e-7 in log10 g):", agree_opt)
    # gain of maximal damping ratio (for information)
    rz = minimize_scalar(lambda lg: -_summ(first_mode(10**lg, TC))["zeta"],
                         bounds=(-1.0, 1.5), method="bounded", options=dict(xatol=1e-7))
    g_z = 10**rz.x
    lam_z = first_mode(g_z, TC)
    print(f"max zeta: g = {g_z:.6f}, lambda = {lam_z!r}, zeta = {-lam_z.real / abs(lam_z):.8f}")

    # ---- runtime of a cold first_mode() call (fresh caches)
    _PATH.clear()
    _MODE_CACHE.clear()
    ts = time.time()
    first_mode(100.0, TC)
    cold100 = time.time() - ts
    _PATH.clear()
    _MODE_CACHE.clear()
    ts = time.time()
    first_mode(g_opt, TC)
    cold_opt = time.time() - ts
    print(f"cold first_mode(100) = {cold100:.2f} s, cold first_mode(g_opt) = {cold_opt:.2f} s")

    out = dict(
        description="Counterweight-winch (compensated dashpot in the tether) control of "
                    "the radial ribbon modes, fixed anchor: open-loop periods, static "
                    "tether stiffness k_c, first-mode branch eigenvalues lambda_1 vs gain "
                    "for t_c = 86400 s, optimal gain (independent shooting + Chebyshev "
                    "solver, numpy/scipy only)",
        open_loop_periods_h=per,
        k_c=kc, Z_L=Z_L, A_L=A_L,
        m_c_kappa_c=mck,
        cases=rows,
        optimal=dict(gain=g_opt, centering_s=TC, lambda_re=lam_opt.real,
                     lambda_im=lam_opt.imag,
                     period_h=2 * math.pi / lam_opt.imag / 3600.0,
                     zeta=-lam_opt.real / abs(lam_opt)),
        max_zeta=dict(gain=g_z, centering_s=TC, lambda_re=lam_z.real,
                      lambda_im=lam_z.imag, zeta=-lam_z.real / abs(lam_z)),
        branch_overdamped=False if min_im > 0 and min_im_path > 0 else True,
        method_agreement=max(agree.values()),
        method_agreement_detail=agree,
        optimum_location_agreement=agree_opt,
        convergence=conv,
        scan=dict(gain=list(map(float, grid)),
                  lambda_re=[z.real for z in lam_grid],
                  lambda_im=[z.imag for z in lam_grid]),
        runtime=dict(first_mode_cold_g100_s=cold100, first_mode_cold_gopt_s=cold_opt,
                     main_total_s=time.time() - t0),
    )
    pth = os.path.join(os.path.dirname(os.path.abspath(__file__)), "counterweight_eigen.json")
    with open(pth, "w") as f:
        json.dump(out, f, indent=2)
    print(f"\nwrote {pth}  ({time.time() - t0:.1f} s)")
