#!/usr/bin/env python
r"""
Independent reference solver: small oscillations of a tapered elastic ribbon
(space elevator) about its straight radial equilibrium, in the frame rotating
with the Earth.  Only numpy / scipy are used; nothing from the project code.

Derivation
==========
Material coordinate S in [0, L0] (S = 0 at the ground anchor), position in the
rotating frame r(S,t) = (x, y, z) (x radial, y east/along-track, z north),
Omega = Omega e_z.  With rho(S) = gamma A(S) (mass per unstretched length),
lambda = |r_S| and N = E A (lambda - 1) the Lagrangian is

  L = int_0^L0 [ 1/2 rho |r_t + Omega x r|^2 + mu rho/|r| - 1/2 E A (lambda-1)^2 ] dS
      + sum_{k in {s,c}} [ 1/2 m_k |r_t + Omega x r|^2 + mu m_k/|r| ]_{S=S_k}

(S_s = L01 station, S_c = L0 counterweight).  Euler-Lagrange gives

  rho (r_tt + 2 Omega x r_t + Omega x (Omega x r)) = d/dS( N r_S/lambda ) - mu rho r/|r|^3

with, at the station, r continuous and
  m_s (r_tt + 2 Omega x r_t + Omega x(Omega x r)) = [N r_S/lambda]_{L01-}^{L01+} - mu m_s r/|r|^3,
at the counterweight
  m_c (r_tt + 2 Omega x r_t + Omega x(Omega x r)) = -(N r_S/lambda)(L0) - mu m_c r/|r|^3,
and r(0,t) = (R,0,0) at the anchor.

Equilibrium.  r = r0(S) e_x, r0 = R + (1+eps0) S, lambda0 = 1+eps0,
N0 = E A eps0.  Statics:  N0' + rho (Omega^2 r0 - mu/r0^2) = 0  (satisfied by the
taper law, since F' = R^2/h (1/r0^2 - r0/R_G^3) and gamma = sigma R^2/(mu h)),
station: N0 continuous (A smooth) and m_s(Omega^2 R_G - mu/R_G^2) = 0 because
r0(L01) = R_G, counterweight: N0(L0) = m_c (Omega^2 r_C - mu/r_C^2)
(defines m_c).  These residuals are evaluated numerically below.

Linearisation.  r = r0 e_x + (xi, eta, zeta).  To first order
lambda = lambda0 + xi_S and
  N r_S/lambda = ( N0 + E A xi_S ,  P eta_S ,  P zeta_S ),   P = N0/lambda0 = E A eps0/(1+eps0)
(equivalently the second-order elastic energy is 1/2 E A xi_S^2 + 1/2 P (eta_S^2 + zeta_S^2)).
Gravity gradient at r0 e_x with k(S) = mu/r0^3:  -mu r/|r|^3 -> -mu/r0^2 e_x + k (2 xi, -eta, -zeta);
centrifugal Omega^2 (x, y, 0); Coriolis -2 Omega x r_t = 2 Omega (eta_t, -xi_t, 0).  Hence

  rho (xi_tt  - 2 Omega eta_t) = (E A xi_S)_S + rho (Omega^2 + 2k) xi
  rho (eta_tt + 2 Omega xi_t ) = (P eta_S)_S  + rho (Omega^2 -  k) eta
  rho  zeta_tt                 = (P zeta_S)_S - rho k zeta

Anchor: xi = eta = zeta = 0 at S = 0.
Station (S = L01, displacements continuous, [f] = f(L01+) - f(L01-)):
  m_s (xi_tt - 2 Omega eta_t)  = [E A xi_S]  + m_s (Omega^2 + 2 k_s) xi
  m_s (eta_tt + 2 Omega xi_t)  = [P eta_S]   + m_s (Omega^2 -  k_s) eta      (Omega^2 = k_s at GEO)
  m_s  zeta_tt                 = [P zeta_S]  - m_s k_s zeta
Counterweight (S = L0):
  m_c (xi_tt - 2 Omega eta_t)  = -E A xi_S  + m_c (Omega^2 + 2 k_C) xi
  m_c (eta_tt + 2 Omega xi_t)  = -P eta_S   + m_c (Omega^2 -  k_C) eta
  m_c  zeta_tt                 = -P zeta_S  - m_c k_C zeta

Modal ansatz.  Out of plane: zeta = Z(S) cos(w t):
  (P Z')' = -rho (w^2 - k) Z,  Z(0) = 0,  [P Z']_{L01} = -m_s (w^2 - k_s) Z,  P Z'(L0) = m_c (w^2 - k_C) Z.
In plane: xi = X(S) cos(w t), eta = Y(S) sin(w t).  Then xi_tt = -w^2 X cos,
eta_t = w Y cos, eta_tt = -w^2 Y sin, xi_t = -w X sin, so every term of the x
equation is proportional to cos(w t) and every term of the y equation to
sin(w t): the ansatz closes with REAL X, Y:
  (E A X')' = -rho [ (w^2 + Omega^2 + 2k) X + 2 Omega w Y ]
  (P   Y')' = -rho [ (w^2 + Omega^2 -  k) Y + 2 Omega w X ]
  X(0) = Y(0) = 0
  [E A X']_{L01} = -m_s [ (w^2+Omega^2+2k_s) X + 2 Omega w Y ]
  [P   Y']_{L01} = -m_s [ (w^2+Omega^2- k_s) Y + 2 Omega w X ]
  E A X'(L0)     =  m_c [ (w^2+Omega^2+2k_C) X + 2 Omega w Y ]
  P   Y'(L0)     =  m_c [ (w^2+Omega^2- k_C) Y + 2 Omega w X ]
(w -> -w with Y -> -Y is the same physical mode, so w > 0 suffices.)
Reference problems: longitudinal only (drop Y and the Coriolis term):
  (E A X')' = -rho (w^2+Omega^2+2k) X, same mass conditions;
lateral in-plane without Coriolis:
  (P Y')' = -rho (w^2+Omega^2-k) Y, same mass conditions.

Nondimensionalisation used in the code: s = S/L0, w_hat = w/Omega,
a = A/A_m = exp(F), k_hat = k/Omega^2 = (R_G/r0)^3, e1 = eps0/(1+eps0),
beta = gamma Omega^2 L0^2 / E, m_hat = m/(gamma A_m L0); fluxes
fX = a X_s, fY = e1 a Y_s, e.g.  fX_s = -beta a [(w^2+1+2k) X + 2 w Y].
Period [h] = 24 h * (2 pi/Omega)/(86400 s) / w_hat = 24/w_hat.

Method 1 (primary): shooting.  Two independent solutions from the anchor
(fX(0)=1 or fY(0)=1), integrated with solve_ivp (DOP853, rtol 1e-11) to the
station, flux jumps applied, integrated to the counterweight; the 2x2 matrix of
counterweight residuals has determinant D(w); roots found by a fine
(vectorised) scan + brentq.  Kinetic-energy fraction in y of a mode:
  f_y = (int rho Y^2 + m_s Y_s^2 + m_c Y_c^2) / (same with X^2 + Y^2).
Method 2 (cross-check): rectangular (Driscoll-Hale) Chebyshev collocation of
the FIRST-ORDER system (U, flux) on each of the two segments [0,L01], [L01,L0]
(N+1 second-kind nodes per segment, ODE residuals resampled onto N first-kind
nodes, plus 4 rows per field: anchor, continuity and flux jump at the station,
counterweight mass condition).  The in-plane problem (K + w G + w^2 M) q = 0 is
solved through the companion pencil [[0,I],[K,G]] z = w [[I,0],[0,-M]] z, the
scalar ones as generalised eigenproblems K q = -w^2 M q (scipy.linalg.eig).
"""
import json
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eig
from scipy.optimize import brentq

T_START = time.time()

# ----------------------------------------------------------------- constants
R = 6378e3
MU = 398600.44e9
OMEGA = 2.0 * np.pi / (24.0 * 3600.0)
R_G = (MU / OMEGA ** 2) ** (1.0 / 3.0)
G0 = MU / R ** 2
H = 2750e3
A_M = 10e-6
E_MOD = 1000e9
EPS0 = 0.035
SIGMA = E_MOD * EPS0
GAMMA = SIGMA / (G0 * H)
L_TOTAL = 100000e3
L0 = L_TOTAL / (1.0 + EPS0)
L01 = (R_G - R) / (1.0 + EPS0)
L02 = L0 - L01
M_S = 200e3


def r0_of_S(S):
    return R + (1.0 + EPS0) * S


def F_of_S(S):
    r0 = r0_of_S(S)
    return R ** 2 / (H * R_G * (1.0 + EPS0)) * (1.5 - R_G / r0 - r0 ** 2 / (2.0 * R_G ** 2))


def A_of_S(S):
    return A_M * np.exp(F_of_S(S))


R_C = r0_of_S(L0)
M_C = SIGMA * A_of_S(L0) / (OMEGA ** 2 * R_C - MU / R_C ** 2)

# ----------------------------------------------------------- dimensionless
E1 = EPS0 / (1.0 + EPS0)
BETA = GAMMA * OMEGA ** 2 * L0 ** 2 / E_MOD
MS_H = M_S / (GAMMA * A_M * L0)
MC_H = M_C / (GAMMA * A_M * L0)
S1 = L01 / L0
KS = (R_G / r0_of_S(L01)) ** 3
KC = (R_G / R_C) ** 3
FP_FAC = R ** 2 / H * L0   # dF/ds = FP_FAC * (1/r0^2 - r0/R_G^3)


def a_s(s):
    return np.exp(F_of_S(s * L0))


def k_s(s):
    return (R_G / r0_of_S(s * L0)) ** 3


def dF_ds(s):
    r0 = r0_of_S(s * L0)
    return FP_FAC * (1.0 / r0 ** 2 - r0 / R_G ** 3)


def hours(w):
    return 2.0 * np.pi / (np.asarray(w) * OMEGA) / 3600.0


# ------------------------------------------------------- static residuals
def static_residuals():
    S = np.linspace(0.0, L0, 2001)[1:-1]
    # numerical derivative of N0 = E A eps0 (5-point stencil)
    hS = 1e-4 * L0
    N0 = lambda x: E_MOD * A_of_S(x) * EPS0
    dN0 = (-N0(S + 2 * hS) + 8 * N0(S + hS) - 8 * N0(S - hS) + N0(S - 2 * hS)) / (12 * hS)
    r0 = r0_of_S(S)
    rho = GAMMA * A_of_S(S)
    body = rho * (OMEGA ** 2 * r0 - MU / r0 ** 2)
    res = dN0 + body
    scale = np.max(np.abs(body))
    st = M_S * (OMEGA ** 2 * r0_of_S(L01) - MU / r0_of_S(L01) ** 2)
    cw = -N0(L0) + M_C * (OMEGA ** 2 * R_C - MU / R_C ** 2)
    # For the straight configuration r = r0(S) e_x the geometrically exact
    # tension vector is exactly N0 e_x (|r_S| = 1+eps0), so the nonlinear static
    # residual coincides with the one evaluated here.
    return {
        "ribbon_max_abs_N0prime_plus_body_N_per_m": float(np.max(np.abs(res))),
        "ribbon_max_rel_residual": float(np.max(np.abs(res)) / scale),
        "station_net_force_N": float(st),
        "station_net_force_rel_to_N0": float(abs(st) / N0(L01)),
        "station_r0_minus_RG_m": float(r0_of_S(L01) - R_G),
        "counterweight_net_force_N": float(cw),
        "counterweight_rel_to_N0": float(abs(cw) / N0(L0)),
        "note": "ribbon residual = dN0/dS (5-point FD, step 1e-4 L0) + rho (Omega^2 r0 - mu/r0^2); "
                "relative to max |body force|",
        "strain_everywhere": EPS0,
    }


# ---------------------------------------------------------------- shooting
RTOL = 1e-11
ATOL = 1e-14


def _ivp(fun, s0, s1, y0):
    sol = solve_ivp(fun, (s0, s1), y0, method="DOP853", rtol=RTOL, atol=ATOL)
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol.y[:, -1]


# --- in-plane coupled, vectorised over an array of w (state shape (8, nw))
def inplane_rhs_factory(w, coriolis=True):
    w = np.atleast_1d(w).astype(float)
    nw = w.size
    c = 2.0 * w if coriolis else 0.0 * w
    w2 = w ** 2

    def rhs(s, y):
        a = a_s(s)
        k = k_s(s)
        Y = y.reshape(2, 4, nw)  # shot, (X, fX, Yv, fY), w
        X, fX, Yv, fY = Y[:, 0], Y[:, 1], Y[:, 2], Y[:, 3]
        d = np.empty_like(Y)
        d[:, 0] = fX / a
        d[:, 1] = -BETA * a * ((w2 + 1.0 + 2.0 * k) * X + c * Yv)
        d[:, 2] = fY / (E1 * a)
        d[:, 3] = -BETA * a * ((w2 + 1.0 - k) * Yv + c * X)
        return d.ravel()

    return rhs, w, c, w2


def inplane_residual_matrix(w):
    rhs, w, c, w2 = inplane_rhs_factory(w)
    nw = w.size
    y0 = np.zeros((2, 4, nw))
    y0[0, 1] = 1.0
    y0[1, 3] = 1.0
    y = _ivp(rhs, 0.0, S1, y0.ravel()).reshape(2, 4, nw)
    X, Yv = y[:, 0], y[:, 2]
    y[:, 1] -= BETA * MS_H * ((w2 + 1.0 + 2.0 * KS) * X + c * Yv)
    y[:, 3] -= BETA * MS_H * ((w2 + 1.0 - KS) * Yv + c * X)
    y = _ivp(rhs, S1, 1.0, y.ravel()).reshape(2, 4, nw)
    X, fX, Yv, fY = y[:, 0], y[:, 1], y[:, 2], y[:, 3]
    rX = fX - BETA * MC_H * ((w2 + 1.0 + 2.0 * KC) * X + c * Yv)
    rY = fY - BETA * MC_H * ((w2 + 1.0 - KC) * Yv + c * X)
    Mres = np.stack([rX, rY], axis=0)  # (residual, shot, w)
    return Mres


def inplane_det(w):
    M = inplane_residual_matrix(w)
    return M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]


# --- scalar problems: 'z' (out of plane), 'x' (longitudinal), 'y' (lateral, no Coriolis)
def scalar_coeffs(kind):
    # returns (tension factor tf, q(w2, k)) with (tf a U')' = -beta a q U
    if kind == "z":
        return E1, (lambda w2, k: w2 - k)
    if kind == "x":
        return 1.0, (lambda w2, k: w2 + 1.0 + 2.0 * k)
    if kind == "y":
        return E1, (lambda w2, k: w2 + 1.0 - k)
    raise ValueError(kind)


def scalar_residual(w, kind):
    tf, q = scalar_coeffs(kind)
    w = np.atleast_1d(w).astype(float)
    w2 = w ** 2
    nw = w.size

    def rhs(s, y):
        a = a_s(s)
        k = k_s(s)
        Y = y.reshape(2, nw)
        d = np.empty_like(Y)
        d[0] = Y[1] / (tf * a)
        d[1] = -BETA * a * q(w2, k) * Y[0]
        return d.ravel()

    y0 = np.zeros((2, nw))
    y0[1] = 1.0
    y = _ivp(rhs, 0.0, S1, y0.ravel()).reshape(2, nw)
    y[1] -= BETA * MS_H * q(w2, KS) * y[0]
    y = _ivp(rhs, S1, 1.0, y.ravel()).reshape(2, nw)
    return y[1] - BETA * MC_H * q(w2, KC) * y[0]


def find_roots(fun, wgrid, nwant, batch=400):
    """Scan fun on wgrid (vectorised), bracket sign changes, refine by brentq."""
    vals = np.concatenate([fun(wgrid[i:i + batch]) for i in range(0, wgrid.size, batch)])
    idx = np.where(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)[0]
    roots = []
    for i in idx[:nwant]:
        f = lambda ww: float(fun(np.array([ww]))[0])
        roots.append(brentq(f, wgrid[i], wgrid[i + 1], xtol=1e-14, rtol=1e-15, maxiter=200))
    return np.array(roots), vals


def inplane_mode_fraction(w):
    """Null vector of the 2x2 residual matrix, re-integrate with KE quadratures."""
    M = inplane_residual_matrix(np.array([w]))[:, :, 0]
    U, sv, Vt = np.linalg.svd(M)
    cvec = Vt[-1]

    def rhs(s, y):
        d = np.empty(6)
        d[:4] = _single_rhs(s, y[:4], w)
        a = a_s(s)
        d[4] = a * y[0] ** 2
        d[5] = a * y[2] ** 2
        return d

    y0 = np.array([0.0, cvec[0], 0.0, cvec[1], 0.0, 0.0])
    y = _ivp(rhs, 0.0, S1, y0)
    Xs, Ys = y[0], y[2]
    y[1] -= BETA * MS_H * ((w * w + 1.0 + 2.0 * KS) * Xs + 2 * w * Ys)
    y[3] -= BETA * MS_H * ((w * w + 1.0 - KS) * Ys + 2 * w * Xs)
    y = _ivp(rhs, S1, 1.0, y)
    Xc, Yc = y[0], y[2]
    kx = y[4] + MS_H * Xs ** 2 + MC_H * Xc ** 2
    ky = y[5] + MS_H * Ys ** 2 + MC_H * Yc ** 2
    return ky / (kx + ky), sv[-1] / sv[0]


def _single_rhs(s, y, w):
    a = a_s(s)
    k = k_s(s)
    X, fX, Yv, fY = y
    return np.array([fX / a,
                     -BETA * a * ((w * w + 1.0 + 2.0 * k) * X + 2 * w * Yv),
                     fY / (E1 * a),
                     -BETA * a * ((w * w + 1.0 - k) * Yv + 2 * w * X)])


# ------------------------------------------------- Chebyshev collocation
def cheb(N):
    x = np.cos(np.pi * np.arange(N + 1) / N)
    c = np.hstack([2.0, np.ones(N - 1), 2.0]) * (-1.0) ** np.arange(N + 1)
    Xm = np.tile(x, (N + 1, 1)).T
    dX = Xm - Xm.T
    D = np.outer(c, 1.0 / c) / (dX + np.eye(N + 1))
    D = D - np.diag(D.sum(axis=1))
    return D, x


def clenshaw_curtis(N):
    theta = np.pi * np.arange(N + 1) / N
    w = np.zeros(N + 1)
    v = np.ones(N - 1)
    if N % 2 == 0:
        w[0] = w[N] = 1.0 / (N ** 2 - 1)
        for kk in range(1, N // 2):
            v -= 2.0 * np.cos(2 * kk * theta[1:-1]) / (4 * kk ** 2 - 1)
        v -= np.cos(N * theta[1:-1]) / (N ** 2 - 1)
    else:
        w[0] = w[N] = 1.0 / N ** 2
        for kk in range(1, (N - 1) // 2 + 1):
            v -= 2.0 * np.cos(2 * kk * theta[1:-1]) / (4 * kk ** 2 - 1)
    w[1:-1] = 2.0 * v / N
    return w


def segment(N, sa, sb):
    D, x = cheb(N)
    # reverse so that index 0 is sa and index N is sb
    x = x[::-1]
    D = D[::-1, ::-1]
    s = sa + (x + 1.0) * 0.5 * (sb - sa)
    D1 = D * 2.0 / (sb - sa)
    wq = clenshaw_curtis(N)[::-1] * 0.5 * (sb - sa)
    return s, D1, D1 @ D1, wq


def bary_matrix(xs, ys):
    """Barycentric interpolation matrix from Chebyshev 2nd-kind nodes xs (any order) to ys."""
    N = xs.size - 1
    j = np.arange(N + 1)
    # weights for the nodes cos(pi j/N) ordered as given
    xc = np.cos(np.pi * j / N)
    wc = (-1.0) ** j
    wc[0] *= 0.5
    wc[-1] *= 0.5
    order = [int(np.argmin(np.abs(xc - x))) for x in xs]
    w = wc[order]
    C = w[None, :] / (ys[:, None] - xs[None, :])
    return C / C.sum(axis=1, keepdims=True)


def segment_rect(N, sa, sb):
    """Second-kind nodes (ascending) with D1, quadrature, and the rectangular
    resampling P onto N first-kind nodes (Driscoll-Hale rectangular collocation)."""
    s, D1, D2, wq = segment(N, sa, sb)
    x2 = 2.0 * (s - sa) / (sb - sa) - 1.0
    y1 = np.sort(np.cos(np.pi * (2.0 * np.arange(N) + 1.0) / (2.0 * N)))
    P = bary_matrix(x2, y1)
    t = sa + (y1 + 1.0) * 0.5 * (sb - sa)
    return dict(s=s, D1=D1, wq=wq, P=P, t=t)


def build_first_order(N, fields, coupled):
    """First-order (displacement, flux) rectangular collocation on the two segments.
    fields: list of (tf, c0) so that  U' = flux/(tf a),  flux' + beta a [(c0(k)+w^2) U + 2 w V] = 0
    (V = other field if coupled).  Returns K, G, M with Q(w) = K + w G + w^2 M."""
    segs = [segment_rect(N, 0.0, S1), segment_rect(N, S1, 1.0)]
    nf = len(fields)
    n1 = N + 1
    nunk = nf * 2 * 2 * n1
    K = np.zeros((nunk, nunk)); G = np.zeros_like(K); M = np.zeros_like(K)

    def base(f, g, v):
        return ((f * 2 + g) * 2 + v) * n1

    row = 0
    for f, (tf, c0) in enumerate(fields):
        fo = 1 - f if coupled else None
        for g, sg in enumerate(segs):
            P, D1, t = sg["P"], sg["D1"], sg["t"]
            at = a_s(t); kt = k_s(t)
            PD = P @ D1
            bu, bq = base(f, g, 0), base(f, g, 1)
            # displacement equation
            K[row:row + N, bu:bu + n1] += PD
            K[row:row + N, bq:bq + n1] -= (1.0 / (tf * at))[:, None] * P
            row += N
            # flux equation
            K[row:row + N, bq:bq + n1] += PD
            K[row:row + N, bu:bu + n1] += (BETA * at * c0(kt))[:, None] * P
            M[row:row + N, bu:bu + n1] += (BETA * at)[:, None] * P
            if coupled:
                bo = base(fo, g, 0)
                G[row:row + N, bo:bo + n1] += (2.0 * BETA * at)[:, None] * P
            row += N
        # anchor
        K[row, base(f, 0, 0)] = 1.0; row += 1
        # continuity at station
        K[row, base(f, 1, 0)] = 1.0; K[row, base(f, 0, 0) + N] = -1.0; row += 1
        # flux jump at station
        iu = base(f, 0, 0) + N
        K[row, base(f, 1, 1)] += 1.0; K[row, base(f, 0, 1) + N] -= 1.0
        K[row, iu] += BETA * MS_H * c0(KS); M[row, iu] += BETA * MS_H
        if coupled:
            G[row, base(fo, 0, 0) + N] += 2.0 * BETA * MS_H
        row += 1
        # counterweight
        iu = base(f, 1, 0) + N
        K[row, base(f, 1, 1) + N] -= 1.0
        K[row, iu] += BETA * MC_H * c0(KC); M[row, iu] += BETA * MC_H
        if coupled:
            G[row, base(fo, 1, 0) + N] += 2.0 * BETA * MC_H
        row += 1
    assert row == nunk
    return K, G, M, segs, base


SCALAR_FIELDS = {"z": (E1, lambda k: -k),
                 "x": (1.0, lambda k: 1.0 + 2.0 * k),
                 "y": (E1, lambda k: 1.0 - k)}


def colloc_scalar(N, kind):
    """Generalised eigenproblem K q = -w^2 M q for the scalar problems."""
    K, G, M, segs, base = build_first_order(N, [SCALAR_FIELDS[kind]], False)
    lam = eig(K, -M, right=False)
    ok = np.isfinite(lam) & (np.abs(lam.imag) < 1e-6 * np.abs(lam)) & (lam.real > 0)
    return np.sort(np.sqrt(lam.real[ok]))


def colloc_inplane(N):
    """Gyroscopic quadratic problem (K + w G + w^2 M) q = 0 via companion pencil."""
    K, G, M, segs, base = build_first_order(N, [SCALAR_FIELDS["x"], SCALAR_FIELDS["y"]], True)
    n = K.shape[0]
    I = np.eye(n); Z = np.zeros((n, n))
    A = np.block([[Z, I], [K, G]])
    B = np.block([[I, Z], [Z, -M]])
    lam, V = eig(A, B)
    fin = np.isfinite(lam) & (np.abs(lam) < 1e6)
    colloc_inplane.n_growing = int(np.sum(fin & (np.abs(lam.imag) > 1e-6 * np.abs(lam))))
    ok = np.isfinite(lam) & (np.abs(lam.imag) < 1e-6 * np.abs(lam)) & (lam.real > 1e-6)
    w = lam.real[ok]
    V = V[:n, ok]
    order = np.argsort(w)
    w = w[order]; V = V[:, order]
    N1 = N + 1
    fr = []
    for m in range(w.size):
        q = V[:, m]
        q = (q * np.exp(-1j * np.angle(q[np.argmax(np.abs(q))]))).real
        ke = []
        for f in (0, 1):
            e = 0.0
            for g in (0, 1):
                sg = segs[g]
                u = q[base(f, g, 0):base(f, g, 0) + N1]
                e += np.sum(sg["wq"] * a_s(sg["s"]) * u ** 2)
            e += MS_H * q[base(f, 0, 0) + N] ** 2 + MC_H * q[base(f, 1, 0) + N] ** 2
            ke.append(e)
        fr.append(ke[1] / (ke[0] + ke[1]))
    return w, np.array(fr)


# ===================================================================== main
def main():
    global RTOL, ATOL
    out = {}
    out["case"] = {
        "preset": "consistent",
        "R_m": R, "mu_m3_s2": MU, "Omega_rad_s": OMEGA, "R_G_m": R_G, "g_m_s2": G0,
        "h_m": H, "A_m_m2": A_M, "E_Pa": E_MOD, "eps0": EPS0, "sigma_Pa": SIGMA,
        "gamma_kg_m3": GAMMA, "L_stretched_m": L_TOTAL, "L0_m": L0, "L01_m": L01,
        "L02_m": L02, "m_s_kg": M_S, "r_C_m": R_C,
        "A_at_L0_m2": float(A_of_S(L0)), "A_at_L01_m2": float(A_of_S(L01)),
        "anchor": "fixed at (R,0,0) in rotating frame",
        "shooting": {"integrator": "solve_ivp DOP853", "rtol": RTOL, "atol": ATOL,
                     "state_scaling": "s=S/L0, w/Omega, fluxes/(E A_m)"},
    }
    out["m_c_kg"] = float(M_C)
    out["static_residuals"] = static_residuals()

    # ---- shooting
    # fine scans in w/Omega (period 24 h / w_hat), then brentq on each sign change
    wz, _ = find_roots(lambda w: scalar_residual(w, "z"), np.linspace(0.005, 20.0, 4000), 8)
    wx, _ = find_roots(lambda w: scalar_residual(w, "x"), np.linspace(0.005, 50.0, 4000), 5)
    wy, _ = find_roots(lambda w: scalar_residual(w, "y"), np.linspace(0.005, 10.0, 4000), 5)
    wi, _ = find_roots(inplane_det, np.linspace(0.005, 20.0, 4000), 10)
    assert wz.size == 8 and wx.size == 5 and wy.size == 5 and wi.size == 10
    fr = []
    for w in wi:
        f, cond = inplane_mode_fraction(w)
        fr.append(f)
    fr = np.array(fr)

    # integration-tolerance check: re-converge every root with rtol 1e-13
    RTOL, ATOL = 1e-13, 1e-16
    tol_dev = 0.0
    for fun, ws in ((lambda w: scalar_residual(w, "z"), wz), (lambda w: scalar_residual(w, "x"), wx),
                    (lambda w: scalar_residual(w, "y"), wy), (inplane_det, wi)):
        for w0 in ws:
            f = lambda ww: float(fun(np.array([ww]))[0])
            dw = 1e-6 * w0
            w1 = brentq(f, w0 - dw, w0 + dw, xtol=1e-14, rtol=1e-15)
            tol_dev = max(tol_dev, abs(w1 / w0 - 1.0))
    RTOL, ATOL = 1e-11, 1e-14
    out["shooting_tolerance_check_max_rel_change_rtol_1e-13"] = tol_dev

    out["out_of_plane_periods_h"] = [float(p) for p in hours(wz)]
    out["in_plane_periods_h"] = [float(p) for p in hours(wi)]
    out["in_plane_along_track_fraction"] = [float(f) for f in fr]
    out["in_plane_mode_type"] = ["lateral" if f > 0.5 else "longitudinal" for f in fr]
    out["in_plane_along_track_fraction_definition"] = (
        "(int rho Y^2 dS + m_s Y(L01)^2 + m_c Y(L0)^2) / same with X^2+Y^2, for x=X cos wt, y=Y sin wt")
    out["longitudinal_only_periods_h"] = [float(p) for p in hours(wx)]
    out["lateral_no_coriolis_periods_h"] = [float(p) for p in hours(wy)]
    out["omega_over_Omega"] = {"out_of_plane": wz.tolist(), "in_plane": wi.tolist(),
                               "longitudinal_only": wx.tolist(), "lateral_no_coriolis": wy.tolist()}

    # ---- cross-check: Chebyshev collocation
    Nc = 40
    cz = colloc_scalar(Nc, "z")[:8]
    cx = colloc_scalar(Nc, "x")[:5]
    cy = colloc_scalar(Nc, "y")[:5]
    ci, cfr = colloc_inplane(Nc)
    ci, cfr = ci[:10], cfr[:10]
    rel = lambda a, b: float(np.max(np.abs(a / b - 1.0)))
    out["cross_check"] = {
        "method": "rectangular Chebyshev collocation of the first-order (displacement, flux) system, "
                  "N=%d per segment (two segments split at the station), QZ eigenvalues; in-plane via "
                  "companion linearisation of the gyroscopic quadratic eigenproblem" % Nc,
        "max_rel_diff_out": rel(hours(cz), hours(wz)),
        "max_rel_diff_in": rel(hours(ci), hours(wi)),
        "max_rel_diff_longitudinal": rel(hours(cx), hours(wx)),
        "max_rel_diff_lateral_no_coriolis": rel(hours(cy), hours(wy)),
        "max_abs_diff_along_track_fraction": float(np.max(np.abs(cfr - fr))),
        "collocation_in_plane_n_complex_eigenvalues": colloc_inplane.n_growing,
        "collocation_in_plane_periods_h": [float(p) for p in hours(ci)],
        "collocation_out_of_plane_periods_h": [float(p) for p in hours(cz)],
    }
    out["runtime_s"] = time.time() - T_START
    return out


if __name__ == "__main__":
    import os
    res = main()
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "planar_string_shooting.json")
    with open(path, "w") as fh:
        json.dump(res, fh, indent=2)
    print(json.dumps(res, indent=2))
