#!/usr/bin/env python3
"""Written by an independent checker without access to sepipe's code (its output: tide_frequency.log);
tests/test_tide_response.py compares sepipe's time-domain tidal response with its converged numbers.

Independent frequency-domain solver: steady-state forced longitudinal (radial)
response of the tapered space-elevator ribbon (anchor + ribbon + GEO station +
counterweight) to the exact lunar tide on the ribbon axis.

Written from the thesis text (ch. 2-3) and the brief only.

Model (derived from energies, rotating frame, motion constrained to the radial line):
  kinetic   K = 1/2 int mu_l [u_t^2 + Omega^2 (r+u)^2] ds + point masses
  potential P = -int mu_l mu/(r+u) ds + 1/2 int E A (eps0 + u')^2 ds + point masses
  tide      virtual work  int mu_l a(r,t) du ds + m_s a(r_s,t) du_s + m_c a(r_c,t) du_c
Euler-Lagrange, linearised about u=0 (static terms cancel exactly, checked below):
  mu_l u_tt = (E A u')' + mu_l f'(r) u + mu_l a(r,t),   f'(r) = Omega^2 + 2 mu / r^3
  u(0) = 0
  station (s=L01):  m_s u_tt = [E A u']_{L01-}^{L01+} + m_s f'(r_s) u + m_s a(r_s,t)
  tip     (s=L0):   m_c u_tt = -E A u'(L0)           + m_c f'(r_c) u + m_c a(r_c,t)
(the tide is evaluated at the reference radius r(s): the term u * da/dx is a
second-order product of small quantities and is dropped.)

Discretisation A: continuous Galerkin FEM, Lagrange elements of degree P (P=3 main,
P=1 as a low-order cross-check), station is a node, graded mesh (finer near ground).
Discretisation B (cross-check): shooting with solve_ivp (DOP853, rtol 1e-12) on the
first-order system y = [U, N = E A U'], using the Legendre-series tidal harmonics;
natural frequencies from the roots of the tip residual.

Forcing harmonics: FFT of a(x, psi) over psi (NPSI points) at every quadrature point,
cross-checked against the exact Legendre expansion
  a(x,psi) = GM/D^2 sum_{l>=2} l (x/D)^(l-1) P_l(cos psi).

Sign convention: u > 0 outward (away from Earth). t = 0: Moon overhead.
  u(t) = sum_k [C_k cos(k w t) + S_k sin(k w t)] = Re sum_k U_k exp(i k w t),
  U_k = C_k - i S_k  (k>=1),  U_0 = C_0,  w = Omega - n.
"""
import math
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import comb

t_start = time.time()

# ---------------------------------------------------------------- parameters
R = 6378000.0
MU = 3.986004418e14
OMEGA = 7.292115852838157e-05
RG = 42164169.580191664
G = 9.79870637552397
H = 2750000.0
AM = 1.0e-05
E = 1.0e12
EPS0 = 0.035
L01 = 34576009.256223835
L02 = 62042348.23169888
L0 = L01 + L02
MS = 200000.0
MC = 326123.91854647314
GAMMA = E * EPS0 / (G * H)

DMOON = 3.844e8
GMM = 4.9028e12
NMOON = 2.0 * math.pi / (27.321661 * 86400.0)
W = OMEGA - NMOON
KMAX = 4
NPSI = 512            # FFT points in psi
LMAX = 80             # Legendre terms for the cross-check

CF = R**2 / (H * RG * (1.0 + EPS0))


def rref(s):
    return R + (1.0 + EPS0) * s


def Fexp(s):
    r = rref(s)
    return CF * (1.5 - RG / r - r**2 / (2.0 * RG**2))


def area(s):
    return AM * np.exp(Fexp(s))


def mul(s):
    return GAMMA * area(s)


def fbody(r):
    return OMEGA**2 * r - MU / r**2


def fprime(r):
    return OMEGA**2 + 2.0 * MU / r**3


def tide(x, psi):
    """exact radial tidal acceleration at radius x on the axis, Moon at angle psi"""
    c = np.cos(psi)
    d2 = DMOON**2 + x**2 - 2.0 * x * DMOON * c
    return GMM * ((DMOON * c - x) / d2**1.5 - c / DMOON**2)


def tide_harmonics_fft(x, npsi=NPSI, kmax=KMAX):
    """return alpha[k](x), beta[k](x): a(x,t) = sum alpha_k cos(k w t) + beta_k sin(k w t)
    with psi = -w t."""
    x = np.atleast_1d(np.asarray(x, float))
    psi = 2.0 * np.pi * np.arange(npsi) / npsi
    a = tide(x[:, None], psi[None, :])
    ah = np.fft.rfft(a, axis=1) / npsi
    alpha = np.empty((kmax + 1, x.size))
    beta = np.empty((kmax + 1, x.size))
    alpha[0] = ah[:, 0].real
    beta[0] = 0.0
    for k in range(1, kmax + 1):
        alpha[k] = 2.0 * ah[:, k].real      # cos(k psi) = cos(k w t)
        beta[k] = 2.0 * ah[:, k].imag       # sin(k psi) = -sin(k w t); b_psi = -2 Im
    return alpha, beta


# Legendre -> cosine coefficients: P_l(cos th) = 4^-l sum_j C(2j,j)C(2l-2j,l-j) cos((l-2j) th)
_LEG = np.zeros((LMAX + 1, KMAX + 1))
for _l in range(2, LMAX + 1):
    for _j in range(_l + 1):
        _m = abs(_l - 2 * _j)
        if _m <= KMAX:
            _LEG[_l, _m] += comb(2 * _j, _j, exact=True) * comb(2 * _l - 2 * _j, _l - _j, exact=True) / 4.0**_l


def tide_harmonic_legendre(x, k):
    x = np.asarray(x, float)
    q = x / DMOON
    tot = np.zeros_like(q)
    for l in range(2, LMAX + 1):
        if _LEG[l, k] != 0.0:
            tot = tot + l * q**(l - 1) * _LEG[l, k]
    return GMM / DMOON**2 * tot


def log(*a):
    print(*a)
    sys.stdout.flush()


# ================================================================ 1. checks
log("=" * 100)
log("Independent frequency-domain tidal-response solver (tapered ribbon, station, counterweight)")
log("=" * 100)
log(f"gamma = E eps0/(g h) = {GAMMA:.12f} kg/m^3   (brief: 1298.872753148719)")
log(f"w = Omega - n = {W:.15e} rad/s ; semi-diurnal period pi/w = {math.pi / W / 3600:.6f} h ;"
    f" lunar day 2pi/w = {2 * math.pi / W / 3600:.6f} h")
log(f"r(L01) - R_G = {rref(L01) - RG:.3e} m ; Omega^2 R_G^3/mu - 1 = {OMEGA**2 * RG**3 / MU - 1:.3e} ;"
    f" g R^2/mu - 1 = {G * R**2 / MU - 1:.3e}")

# static equilibrium of the reference state u=0: dT0/ds + mu_l f(r) = 0 with T0 = E A eps0
ss = np.linspace(0.0, L0, 20001)
hcs = 1e-3
dT0 = E * EPS0 * (AM * np.exp(Fexp(ss + 1j * hcs))).imag / hcs     # complex-step derivative
body = mul(ss) * fbody(rref(ss))
res = dT0 + body
log(f"static check ribbon: max|dT0/ds + mu_l f| / max|mu_l f| = {np.max(np.abs(res)) / np.max(np.abs(body)):.3e}")
log(f"static check station: m_s f(r_s) = {MS * fbody(rref(L01)):.3e} N (T0 continuous, jump 0);"
    f" relative to T0(L01) = {MS * fbody(rref(L01)) / (E * EPS0 * area(L01)):.3e}")
Ttip = E * EPS0 * area(L0)
Fcw = MC * fbody(rref(L0))
log(f"static check tip: T0(L0) = {Ttip:.9f} N, m_c f(r_c) = {Fcw:.9f} N, rel. diff = {(Fcw - Ttip) / Ttip:.3e}")
log(f"T0(L01) = {E * EPS0 * area(L01):.3f} N ; taper A(L01)/A(0) = {area(L01) / area(0.0):.6f} ;"
    f" ribbon mass = {np.trapezoid(mul(ss), ss) / 1e3:.3f} t")

# tidal harmonics: FFT vs Legendre series
xs = rref(np.linspace(0.0, L0, 401))
al256, be256 = tide_harmonics_fft(xs, npsi=256)
al, be = tide_harmonics_fft(xs)
log(f"tide harmonics on the axis, NPSI={NPSI}; check vs Legendre series (LMAX={LMAX}) and vs NPSI=256:")
for k in range(KMAX + 1):
    leg = tide_harmonic_legendre(xs, k)
    sc = np.max(np.abs(al[k]))
    log(f"  k={k}: max|alpha_k| = {sc:.6e} m/s^2 ; max|FFT-Leg|/max = {np.max(np.abs(al[k] - leg)) / sc:.2e} ;"
        f" max|NPSI 256-512|/max = {np.max(np.abs(al[k] - al256[k])) / sc:.2e} ; max|beta_k| = {np.max(np.abs(be[k])):.1e}")
log(f"  at R_G: alpha_0..4 = " + ", ".join(f"{v:.6e}" for v in tide_harmonics_fft(RG)[0][:, 0]) + " m/s^2")


# ================================================================ 2. FEM
def lobatto_nodes(p):
    if p == 1:
        return np.array([-1.0, 1.0])
    if p == 2:
        return np.array([-1.0, 0.0, 1.0])
    if p == 3:
        return np.array([-1.0, -1.0 / math.sqrt(5.0), 1.0 / math.sqrt(5.0), 1.0])
    if p == 4:
        return np.array([-1.0, -math.sqrt(3.0 / 7.0), 0.0, math.sqrt(3.0 / 7.0), 1.0])
    raise ValueError


def shape_tables(p, xq):
    xn = lobatto_nodes(p)
    V = np.vander(xn, p + 1, increasing=True)
    C = np.linalg.inv(V)                      # columns: coefficients of phi_j
    Vq = np.vander(xq, p + 1, increasing=True)
    dVq = np.zeros_like(Vq)
    for m in range(1, p + 1):
        dVq[:, m] = m * xq**(m - 1)
    return Vq @ C, dVq @ C                    # (nq, p+1)


def make_mesh(n1, n2, grade=1.6):
    """element end points: lower segment graded toward the ground, upper uniform."""
    xi = np.linspace(0.0, 1.0, n1 + 1)
    lower = L01 * xi**grade
    upper = L01 + L02 * np.linspace(0.0, 1.0, n2 + 1)
    return np.concatenate([lower, upper[1:]]), n1


def assemble(p, n1, n2, nq=None):
    if nq is None:
        nq = p + 7
    xe, istat_el = make_mesh(n1, n2)
    ne = xe.size - 1
    xq, wq = np.polynomial.legendre.leggauss(nq)
    Nq, dNq = shape_tables(p, xq)
    ndof = ne * p + 1
    a = xe[:-1][:, None]
    b = xe[1:][:, None]
    J = 0.5 * (b - a)                                  # (ne,1)
    sq = 0.5 * (a + b) + J * xq[None, :]               # (ne,nq)
    rq = rref(sq)
    EAq = E * area(sq)
    mq = mul(sq)
    fpq = fprime(rq)
    wJ = wq[None, :] * J                               # (ne,nq)
    # element matrices
    Ke = np.einsum('eq,qi,qj->eij', EAq * wJ / J**2, dNq, dNq) - np.einsum('eq,qi,qj->eij', mq * fpq * wJ, Nq, Nq)
    Me = np.einsum('eq,qi,qj->eij', mq * wJ, Nq, Nq)
    dofs = (np.arange(ne)[:, None] * p + np.arange(p + 1)[None, :])
    I = np.repeat(dofs[:, :, None], p + 1, axis=2).ravel()
    Jx = np.repeat(dofs[:, None, :], p + 1, axis=1).ravel()
    K = sp.coo_matrix((Ke.ravel(), (I, Jx)), shape=(ndof, ndof)).tolil()
    M = sp.coo_matrix((Me.ravel(), (I, Jx)), shape=(ndof, ndof)).tolil()
    ist = istat_el * p
    itip = ndof - 1
    rs, rc = rref(L01), rref(L0)
    K[ist, ist] -= MS * fprime(rs)
    M[ist, ist] += MS
    K[itip, itip] -= MC * fprime(rc)
    M[itip, itip] += MC
    # loads for each harmonic (cos and sin parts)
    alq, beq = tide_harmonics_fft(rq.ravel())
    alq = alq.reshape(KMAX + 1, ne, nq)
    beq = beq.reshape(KMAX + 1, ne, nq)
    als, bes = tide_harmonics_fft(rs)
    alc, bec = tide_harmonics_fft(rc)
    Fc = np.zeros((KMAX + 1, ndof))
    Fs = np.zeros((KMAX + 1, ndof))
    for k in range(KMAX + 1):
        fe_c = np.einsum('eq,qi->ei', mq * wJ * alq[k], Nq)
        fe_s = np.einsum('eq,qi->ei', mq * wJ * beq[k], Nq)
        np.add.at(Fc[k], dofs.ravel(), fe_c.ravel())
        np.add.at(Fs[k], dofs.ravel(), fe_s.ravel())
        Fc[k, ist] += MS * als[k, 0]
        Fs[k, ist] += MS * bes[k, 0]
        Fc[k, itip] += MC * alc[k, 0]
        Fs[k, itip] += MC * bec[k, 0]
    # Dirichlet u(0)=0: drop dof 0
    K = K.tocsr()[1:, 1:]
    M = M.tocsr()[1:, 1:]
    return dict(K=K, M=M, Fc=Fc[:, 1:], Fs=Fs[:, 1:], ist=ist - 1, itip=itip - 1, ndof=ndof - 1, ne=ne)


def fem_solve(p, n1, n2, neig=3):
    S = assemble(p, n1, n2)
    K, M = S['K'], S['M']
    # sparse shift-invert about 0 (K is positive definite: the reference state is stable).
    # (a dense LAPACK generalized eigh was tried first: it loses ~1e-9 on T1 to rounding.)
    lam = spla.eigsh(K.tocsc(), k=neig, M=M.tocsc(), sigma=0.0, which='LM', return_eigenvectors=False)
    lam = np.sort(lam)
    periods = 2.0 * np.pi / np.sqrt(lam) / 3600.0
    out = np.zeros((2, KMAX + 1, 2))                  # [station/tip, k, C/S]
    for k in range(KMAX + 1):
        Adyn = (K - (k * W)**2 * M).tocsc()
        lu = spla.splu(Adyn)
        Uc = lu.solve(S['Fc'][k])
        Us = lu.solve(S['Fs'][k])
        for j, idx in enumerate((S['ist'], S['itip'])):
            out[j, k, 0] = Uc[idx]
            out[j, k, 1] = Us[idx]
    return periods, out, S['ndof'], lam.min()


def imbalance_shift(p, n1, n2, nq=None):
    """static displacement produced by the residual static imbalance of the given constants
    (Omega^2 R_G^3 / mu = g R^2 / mu = 1 - 4.5e-9): weak residual
    r_i = -int T0 phi_i' + int mu_l f phi_i + m_s f(r_s) phi_i(L01) + m_c f(r_c) phi_i(L0), K dU = r."""
    if nq is None:
        nq = p + 7
    S = assemble(p, n1, n2, nq)
    xe, _ = make_mesh(n1, n2)
    ne = xe.size - 1
    xq, wq = np.polynomial.legendre.leggauss(nq)
    Nq, dNq = shape_tables(p, xq)
    a = xe[:-1][:, None]
    b = xe[1:][:, None]
    J = 0.5 * (b - a)
    sq = 0.5 * (a + b) + J * xq[None, :]
    wJ = wq[None, :] * J
    re = -np.einsum('eq,qi->ei', E * EPS0 * area(sq) * wJ / J, dNq) + np.einsum('eq,qi->ei', mul(sq) * fbody(rref(sq)) * wJ, Nq)
    dofs = (np.arange(ne)[:, None] * p + np.arange(p + 1)[None, :])
    r = np.zeros(ne * p + 1)
    np.add.at(r, dofs.ravel(), re.ravel())
    r = r[1:]
    r[S['ist']] += MS * fbody(rref(L01))
    r[S['itip']] += MC * fbody(rref(L0))
    dU = spla.spsolve(S['K'].tocsc(), r)
    return dU[S['ist']], dU[S['itip']]


# ================================================================ 3. shooting cross-check
def shoot(k_or_omega, forced=True, kharm=None):
    """integrate y=[U, N=EA U'] from s=0; return tip residual pieces.
    omega: angular frequency; forcing harmonic kharm (Legendre series, cos part)."""
    om = k_or_omega

    def rhs_factory(withforce):
        def rhs(s, y):
            r = rref(s)
            m = mul(s)
            U, Nn = y[0], y[1]
            dU = Nn / (E * area(s))
            dN = -m * (om**2 + fprime(r)) * U
            if withforce:
                dN -= m * tide_harmonic_legendre(r, kharm)
            return [dU, dN]
        return rhs

    opts = dict(method='DOP853', rtol=1e-12, atol=1e-30)

    def run(y0, withforce):
        f = rhs_factory(withforce)
        s1 = solve_ivp(f, (0.0, L01), y0, **opts)
        y = s1.y[:, -1].copy()
        Us = y[0]
        # station jump: N+ - N- = -m_s (om^2 + f') U - m_s a
        y[1] += -MS * (om**2 + fprime(rref(L01))) * y[0]
        if withforce:
            y[1] += -MS * tide_harmonic_legendre(rref(L01), kharm)
        s2 = solve_ivp(f, (L01, L0), y, **opts)
        yt = s2.y[:, -1]
        rc = rref(L0)
        resid = yt[1] - MC * (om**2 + fprime(rc)) * yt[0]
        if withforce:
            resid -= MC * tide_harmonic_legendre(rc, kharm)
        return Us, yt[0], resid

    Uh_s, Uh_t, rh = run([0.0, 1.0], False)      # homogeneous, N(0)=1
    if not forced:
        return rh
    Up_s, Up_t, rp = run([0.0, 0.0], True)        # particular
    c = -rp / rh
    return Up_s + c * Uh_s, Up_t + c * Uh_t


# ================================================================ 4. run
log("")
log("FEM, P=3 (cubic Lagrange), graded mesh: lower ribbon s = L01 xi^1.6, upper uniform")
log("u > 0 outward. u(t) = sum_k C_k cos(k w t) + S_k sin(k w t), t=0 Moon overhead.")
results = {}
meshes = [(6, 6), (12, 12), (24, 24), (48, 48), (96, 96)]
for (n1, n2) in meshes:
    per, out, nd, lmin = fem_solve(3, n1, n2)
    assert lmin > 0
    results[('P3', n1, n2)] = (per, out, nd)
    log(f"  P3 n1={n1:4d} n2={n2:4d} ndof={nd:5d}  T1..3 = {per[0]:.9f} {per[1]:.9f} {per[2]:.9f} h ;"
        f"  station C2 = {out[0, 2, 0]:.12e}  tip C2 = {out[1, 2, 0]:.12e}")

log("")
log("FEM, P=1 (linear) cross-check, same grading")
for (n1, n2) in [(400, 400), (800, 800), (1600, 1600)]:
    per, out, nd, lmin = fem_solve(1, n1, n2)
    results[('P1', n1, n2)] = (per, out, nd)
    log(f"  P1 n1={n1:4d} n2={n2:4d} ndof={nd:5d}  T1..3 = {per[0]:.9f} {per[1]:.9f} {per[2]:.9f} h ;"
        f"  station C2 = {out[0, 2, 0]:.12e}  tip C2 = {out[1, 2, 0]:.12e}")
# Richardson (h^2) for P1
p1a = results[('P1', 800, 800)]
p1b = results[('P1', 1600, 1600)]
rich = (4 * p1b[1] - p1a[1]) / 3
rich_T = (4 * p1b[0] - p1a[0]) / 3

log("")
log("Shooting cross-check (solve_ivp DOP853 rtol 1e-12, Legendre-series forcing, cos parts):")
shoot_res = {}
for k in range(KMAX + 1):
    us, ut = shoot(k * W, True, k)
    shoot_res[k] = (us, ut)
    log(f"  k={k}: station C_k = {us:.12e}  tip C_k = {ut:.12e}")


def natural(om_lo, om_hi):
    return brentq(lambda om: shoot(om, False), om_lo, om_hi, xtol=1e-16, rtol=1e-14)


fin = results[('P3',) + meshes[-1]]
shoot_T = []
for Tg in fin[0]:
    og = 2 * np.pi / (Tg * 3600)
    shoot_T.append(2 * np.pi / natural(og * 0.99, og * 1.01) / 3600)
log("  natural periods (roots of tip residual): " + " ".join(f"{t:.9f}" for t in shoot_T) + " h")

# ================================================================ 5. final table
log("")
log("=" * 100)
log("FINAL TABLE  (u positive outward, metres; u(t) = sum_k [C_k cos(k w t) + S_k sin(k w t)],")
log("              w = Omega - n, t = 0 when the Moon is overhead; U_k = C_k - i S_k)")
log("=" * 100)
hdr = "mesh (P3 n1/n2)  ndof   T1(h)          T2(h)          T3(h)"
log(hdr)
for (n1, n2) in meshes:
    per, out, nd = results[('P3', n1, n2)]
    log(f"  {n1:4d}/{n2:<4d}      {nd:5d}  {per[0]:.10f}  {per[1]:.10f}  {per[2]:.10f}")
log("")
for j, name in enumerate(("STATION u(L01)", "COUNTERWEIGHT u(L0)")):
    log(f"{name}:")
    log("  mesh        " + "".join(f"   C_{k} (m)            S_{k} (m)        " for k in range(KMAX + 1)))
    for (n1, n2) in meshes:
        per, out, nd = results[('P3', n1, n2)]
        log(f"  {n1:4d}/{n2:<4d}  " + "".join(f"  {out[j, k, 0]: .12e} {out[j, k, 1]: .2e}    " for k in range(KMAX + 1)))
    log("")
per, out, nd = fin
log(f"finest mesh P3 {meshes[-1][0]}/{meshes[-1][1]} : amplitude |U_k| and phase arg(U_k) (deg), U_k = C_k - i S_k")
for j, name in enumerate(("station", "counterweight")):
    for k in range(KMAX + 1):
        Uk = out[j, k, 0] - 1j * out[j, k, 1]
        per_h = (2 * np.pi / (k * W) / 3600) if k else float('inf')
        log(f"  {name:14s} k={k} (period {per_h:9.4f} h): C={out[j, k, 0]: .10e} S={out[j, k, 1]: .2e}"
            f"  |U|={abs(Uk):.10e} m  phase={np.degrees(np.angle(Uk)):8.3f} deg")
log("")
prev = results[('P3',) + meshes[-2]][1]
log("Convergence between the last two P3 meshes (relative change):")
for j, name in enumerate(("station", "counterweight")):
    for k in range(KMAX + 1):
        rel = abs(out[j, k, 0] - prev[j, k, 0]) / abs(out[j, k, 0])
        log(f"  {name:14s} C_{k}: {rel:.2e}   S_{k}: |S| <= {max(abs(out[j, k, 1]), abs(prev[j, k, 1])):.1e} m"
            f" (S_k = 0 exactly: the forcing is even in psi, undamped response in phase)")
pprev = results[('P3',) + meshes[-2]][0]
log("  periods: " + " ".join(f"{abs(per[i] - pprev[i]) / per[i]:.2e}" for i in range(3)))
log("")
log("Agreement of finest P3 with independent discretisations (relative):")
for j, name in enumerate(("station", "counterweight")):
    for k in range(KMAX + 1):
        dsh = abs(out[j, k, 0] - shoot_res[k][j]) / abs(out[j, k, 0])
        drc = abs(out[j, k, 0] - rich[j, k, 0]) / abs(out[j, k, 0])
        log(f"  {name:14s} C_{k}: vs shooting {dsh:.2e} ; vs P1 Richardson {drc:.2e}")
log("  periods vs shooting: " + " ".join(f"{abs(per[i] - shoot_T[i]) / per[i]:.2e}" for i in range(3))
    + " ; vs P1 Richardson: " + " ".join(f"{abs(per[i] - rich_T[i]) / per[i]:.2e}" for i in range(3)))
log("")
log("Side note (NOT included in C_0): the given constants satisfy Omega^2 R_G^3 = mu and g R^2 = mu only")
log("to 4.5e-9, so u=0 is an equilibrium only to that level. Static displacement this residual imbalance")
for (n1, n2) in meshes[-2:]:
    d1, d2 = imbalance_shift(3, n1, n2)
    log(f"  would produce (P3 {n1}/{n2}): station {d1:.6e} m, counterweight {d2:.6e} m")
log(f"\nrun time {time.time() - t_start:.1f} s")
