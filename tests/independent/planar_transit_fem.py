#!/usr/bin/env python
r"""
Independent reference solver: planar (equatorial) transit of a climber along a
tapered, geometrically exact elastic ribbon (space elevator), in the frame
rotating with the Earth.  numpy / scipy / numba only; nothing from the project
code.  Equilibrium formulas (taper, m_c) as in planar_string_shooting.py.

Model
=====
Material (unstretched) coordinate S in [0, L0], position in the rotating frame
r(S,t) = (x, y) (x radial, y east), Omega = Omega e_z, J = [[0,-1],[1,0]] so
that Omega e_z x r = Omega J r.  rho(S) = gamma A(S), lambda = |r_S|.

  L_rib = int_0^L0 [ 1/2 rho |r_t + Omega J r|^2 + mu rho/|r| - 1/2 E A (lambda-1)^2 ] dS
          + sum_{k=s,c} [ 1/2 m_k |r_t + Omega J r|^2 + mu m_k/|r| ]_{S=S_k}
  (S_s = L01 station, S_c = L0 counterweight), r(0,t) = (R, 0).

Climber (mass m) at the prescribed material coordinate s_c(t):
  r_c(t) = r(s_c(t), t),  u = d r_c/dt = r_t(s_c,t) + s_c' r_S(s_c,t)  (rotating frame),
  L_c = 1/2 m |u + Omega J r_c|^2 + mu m/|r_c|.
The climber is an ideal (rheonomic) constraint: for a virtual displacement of
the ribbon at frozen t the climber moves with the material point s_c, so the
ribbon-climber contact forces (weight support, drive) do no virtual work and
Lagrange's equations hold for L = L_rib + L_c with s_c(t) an explicit function
of time.

Discretisation: cubic Hermite finite elements in S for x and y (nodal values
and slopes; the slope is doubled at the station node S = L01, so r is C0 there
and the tension kink due to the station mass is representable; C1 elsewhere).
Uniform elements on [0, L01] and on [L01, L0], n1/n2 ~ L01/L02.  r = Phi(S) q.
Slope dofs are scaled by h_ref = L0/N_e so that all dofs are in metres.
Gauss-Legendre quadrature, 6 points per element.

Ribbon terms (M0 = int rho phi phi^T dS + m_s, m_c on the value dofs of the
station / last node; same matrix for x and y):
  M0 q_x'' - 2 Omega M0 q_y' = G_x(q),   M0 q_y'' + 2 Omega M0 q_x' = G_y(q),
  G = -dV/dq,  V = int [1/2 E A (lambda-1)^2 - mu rho/|r| - 1/2 Omega^2 rho |r|^2] dS
                  + sum_k [- mu m_k/|r_k| - 1/2 Omega^2 m_k |r_k|^2].
Climber terms.  With Phi = Phi(s_c), Phi_S, Phi_SS at s_c (s' = s_c', s'' = s_c''):
  dL_c/dq' = m Phi^T w,  w = u + Omega J r_c,  u = Phi q' + s' Phi_S q
  dL_c/dq  = m (s' Phi_S + Omega J Phi)^T w - mu m Phi^T r_c/|r_c|^3
  d/dt dL_c/dq' = m s' Phi_S^T w + m Phi^T (u' + Omega J u)
  u' = Phi q'' + 2 s' Phi_S q' + s'' Phi_S q + s'^2 Phi_SS q   (climber's rotating-frame acceleration)
The s' Phi_S^T w terms cancel, and (Omega J Phi)^T = -Omega Phi^T J, giving the
generalised force exerted by the climber on the ribbon
  Q_c = - m Phi^T [ u' + 2 Omega J u - Omega^2 r_c + mu r_c/|r_c|^3 ],
i.e. minus its (inertial + Coriolis + centrifugal + gravitational) load,
distributed by the shape functions.  Moving the Phi q'' part to the left:
  (M0 + m Phi^T Phi) q'' = [ribbon RHS] - m Phi^T e,
  e = 2 s' Phi_S q' + s'' r_S,c + s'^2 r_SS,c + 2 Omega J u - Omega^2 r_c + mu r_c/|r_c|^3.
m Phi^T Phi = m diag(phi phi^T, phi phi^T) (rank one per component) is handled
by Sherman-Morrison with a precomputed dense M0^{-1} on the free dofs.

Energy (Jacobi integral).  h = q'.dL/dq' - L:
  h_rib = 1/2 q'^T M0 q' + V(q)          (the gyroscopic part is linear in q' and drops)
  h_c   = m (Phi q').w - 1/2 m |w|^2 - mu m/|r_c|
  dh/dt = -dL/dt|explicit = P_drive,
  P_drive = - m w.( s' Phi_S q' + s'' r_S,c + s'^2 r_SS,c + s' Omega J r_S,c )
            + mu m s' r_c.r_S,c/|r_c|^3.
W(t) = int_0^t P_drive dt is integrated as an extra state; the balance
h(t) - h(0) - W(t) is reported relative to max |W|.

Climber angular momentum about the Earth's axis (inertial frame):
  H_c = m (r_c x (u + Omega J r_c))_z = m [ Omega (x_c^2 + y_c^2) + x_c u_y - y_c u_x ].

Discrete equilibrium.  q0 = straight configuration r0(S) e_x (exact in the
continuum; reproduced exactly by cubic Hermite, r0 linear).  The Gauss
quadrature residual G(q0) is tiny (reported); it is subtracted as a constant
generalised force (potential + G(q0).(q-q0) added to V) so that q0 is an exact
discrete equilibrium.

Convergence.  Meshes of 60, 120, 240 elements.  The max-over-time difference
of y_s shrinks 5.8 m -> 2.5 m per halving (observed order ~1.2; pointwise in
time roughly 2), limited by the climber's point load, whose slope kink cannot
be represented by C1 cubics and is smeared over the element that contains the
climber.  Reported values are from 240 elements (Richardson values with the
observed order are given as well).  For the same reason the climber's own
velocity u (hence the small x u_y - y u_x part of its angular momentum, ~2e-4
of H_c) carries an O(1)-in-h wiggle ~ s' [r_S] as it crosses elements: H_c is
mesh-independent only to ~1e-4 relative in the first hours, ~1e-5 later.  A
C0 cubic variant (independent slopes at every node, build_mesh(c0=True)) gave
the same values but violates the energy balance at ~1e-5, because Phi_S jumps
at nodes make u jump when the climber crosses a node; it is not used.

Check of the ribbon part: the linearised 60-element model (no climber) gives
in-plane periods 170.700, 11.2962, 5.50369, 5.18447, 3.50673 h ..., equal to
the shooting/collocation values of planar_string_shooting.py to 2.1e-6
relative (120 elements: < 2e-7); recomputed at the end of main().

Time integration: scipy solve_ivp DOP853 (rtol 1e-10, atol 1e-7 m, m/s),
restarted at the kinks of s_c(t) (t = t_r, T - t_r, T), state = displacements
from q0, velocities, and W.  Outputs hourly; |y_s| peak from a 60 s sampling
refined by a parabola.
"""
import json
import os
import time

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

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
GAMMA = E_MOD * EPS0 / (G0 * H)
L_TOTAL = 100000e3
L0 = L_TOTAL / (1.0 + EPS0)
L01 = (R_G - R) / (1.0 + EPS0)
M_S = 200e3
M_CL = 2000.0
V_CL = 500.0 / 3.6
T_R = 600.0
S1_CL = 10000e3
T_END_CL = S1_CL / V_CL + T_R
A_CL = V_CL / T_R
T_SIM = 30.0 * 3600.0


def r0_of_S(S):
    return R + (1.0 + EPS0) * S


def F_of_S(S):
    r0 = r0_of_S(S)
    return R ** 2 / (H * R_G * (1.0 + EPS0)) * (1.5 - R_G / r0 - r0 ** 2 / (2.0 * R_G ** 2))


def A_of_S(S):
    return A_M * np.exp(F_of_S(S))


R_C = r0_of_S(L0)
M_C = E_MOD * EPS0 * A_of_S(L0) / (OMEGA ** 2 * R_C - MU / R_C ** 2)


def climber_motion(t):
    """s_c, s_c', s_c'' (material coordinate)."""
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    if t < T_R:
        return 0.5 * A_CL * t * t, A_CL * t, A_CL
    if t < T_END_CL - T_R:
        return V_CL * (t - 0.5 * T_R), V_CL, 0.0
    if t < T_END_CL:
        d = T_END_CL - t
        return S1_CL - 0.5 * A_CL * d * d, A_CL * d, -A_CL
    return S1_CL, 0.0, 0.0


# ------------------------------------------------------------------ mesh
def build_mesh(ne, c0=False):
    """c0=True: separate left/right slope dofs at every interior node (C0 cubic
    elements); c0=False: shared slopes (C1) except at the station node."""
    n1 = int(round(ne * L01 / L0))
    n2 = ne - n1
    nodes = np.concatenate([np.linspace(0.0, L01, n1 + 1), np.linspace(L01, L0, n2 + 1)[1:]])
    js = n1
    val = np.empty(ne + 1, np.int64)
    slL = np.empty(ne + 1, np.int64)
    slR = np.empty(ne + 1, np.int64)
    k = 0
    for j in range(ne + 1):
        val[j] = k; k += 1
        split = c0 or j == js
        if j == 0:
            slL[j] = slR[j] = k; k += 1
        elif j == ne:
            slL[j] = slR[j] = k; k += 1
        elif split:
            slL[j] = k; slR[j] = k + 1; k += 2
        else:
            slL[j] = slR[j] = k; k += 1
    ndof = k
    conn = np.empty((ne, 4), np.int64)
    for e in range(ne):
        conn[e] = [val[e], slR[e], val[e + 1], slL[e + 1]]
    href = L0 / ne
    return dict(ne=ne, n1=n1, nodes=nodes, js=js, ndof=ndof, val=val, slL=slL, slR=slR,
                conn=conn, href=href)


NG = 6
XG, WG = np.polynomial.legendre.leggauss(NG)
XG = 0.5 * (XG + 1.0)
WG = 0.5 * WG


@njit
def hermite(xi, h, href):
    """values, d/dS, d2/dS2 of the 4 local basis functions (slope dofs scaled by href)."""
    c = h / href
    N = np.empty(4); D = np.empty(4); D2 = np.empty(4)
    N[0] = 1 - 3 * xi ** 2 + 2 * xi ** 3
    N[1] = c * (xi - 2 * xi ** 2 + xi ** 3)
    N[2] = 3 * xi ** 2 - 2 * xi ** 3
    N[3] = c * (-xi ** 2 + xi ** 3)
    D[0] = (-6 * xi + 6 * xi ** 2) / h
    D[1] = c * (1 - 4 * xi + 3 * xi ** 2) / h
    D[2] = (6 * xi - 6 * xi ** 2) / h
    D[3] = c * (-2 * xi + 3 * xi ** 2) / h
    D2[0] = (-6 + 12 * xi) / h ** 2
    D2[1] = c * (-4 + 6 * xi) / h ** 2
    D2[2] = (6 - 12 * xi) / h ** 2
    D2[3] = c * (-2 + 6 * xi) / h ** 2
    return N, D, D2


def precompute(mesh):
    ne = mesh["ne"]; nodes = mesh["nodes"]; href = mesh["href"]
    PH = np.empty((ne, NG, 4)); DPH = np.empty((ne, NG, 4))
    WJ = np.empty((ne, NG)); EA = np.empty((ne, NG)); RHO = np.empty((ne, NG))
    for e in range(ne):
        h = nodes[e + 1] - nodes[e]
        for g in range(NG):
            Nn, D, _ = hermite(XG[g], h, href)
            PH[e, g] = Nn; DPH[e, g] = D
            S = nodes[e] + XG[g] * h
            WJ[e, g] = WG[g] * h
            EA[e, g] = E_MOD * A_of_S(S)
            RHO[e, g] = GAMMA * A_of_S(S)
    ndof = mesh["ndof"]
    M0 = np.zeros((ndof, ndof))
    for e in range(ne):
        idx = mesh["conn"][e]
        Me = np.einsum("g,ga,gb->ab", WJ[e] * RHO[e], PH[e], PH[e])
        M0[np.ix_(idx, idx)] += Me
    ist = mesh["val"][mesh["js"]]; ic = mesh["val"][ne]
    M0[ist, ist] += M_S
    M0[ic, ic] += M_C
    free = np.arange(1, ndof)
    Minv = np.zeros((ndof, ndof))
    Minv[np.ix_(free, free)] = np.linalg.inv(M0[np.ix_(free, free)])
    Minv = 0.5 * (Minv + Minv.T)
    # reference configuration q0
    q0x = np.zeros(ndof)
    q0x[mesh["val"]] = r0_of_S(nodes)
    q0x[mesh["slL"]] = (1.0 + EPS0) * href
    q0x[mesh["slR"]] = (1.0 + EPS0) * href
    return dict(PH=PH, DPH=DPH, WJ=WJ, EA=EA, RHO=RHO, M0=M0, Minv=Minv, q0x=q0x,
                ist=ist, ic=ic)


@njit
def gen_force(qx, qy, conn, PH, DPH, WJ, EA, RHO, ist, ic, ms, mc, mu, om):
    """G = -dV/dq and V (elastic + gravity + centrifugal potential)."""
    ne = conn.shape[0]; ng = PH.shape[1]
    Gx = np.zeros(qx.size); Gy = np.zeros(qx.size)
    V = 0.0
    for e in range(ne):
        for g in range(ng):
            x = 0.0; y = 0.0; xs = 0.0; ys = 0.0
            for a in range(4):
                k = conn[e, a]
                x += PH[e, g, a] * qx[k]; y += PH[e, g, a] * qy[k]
                xs += DPH[e, g, a] * qx[k]; ys += DPH[e, g, a] * qy[k]
            lam = np.sqrt(xs * xs + ys * ys)
            Nt = EA[e, g] * (lam - 1.0)
            r2 = x * x + y * y
            r = np.sqrt(r2)
            w = WJ[e, g]
            rho = RHO[e, g]
            V += w * (0.5 * EA[e, g] * (lam - 1.0) ** 2 - mu * rho / r - 0.5 * om * om * rho * r2)
            tx = Nt * xs / lam; ty = Nt * ys / lam
            bx = -mu * rho * x / (r2 * r) + om * om * rho * x
            by = -mu * rho * y / (r2 * r) + om * om * rho * y
            for a in range(4):
                k = conn[e, a]
                Gx[k] += w * (-tx * DPH[e, g, a] + bx * PH[e, g, a])
                Gy[k] += w * (-ty * DPH[e, g, a] + by * PH[e, g, a])
    for (k, m) in ((ist, ms), (ic, mc)):
        x = qx[k]; y = qy[k]
        r2 = x * x + y * y; r = np.sqrt(r2)
        V += -mu * m / r - 0.5 * om * om * m * r2
        Gx[k] += -mu * m * x / (r2 * r) + om * om * m * x
        Gy[k] += -mu * m * y / (r2 * r) + om * om * m * y
    return Gx, Gy, V


@njit
def climber_local(sc, nodes, conn, href):
    ne = conn.shape[0]
    # locate element (nodes are sorted)
    e = np.searchsorted(nodes, sc) - 1
    if e < 0:
        e = 0
    if e > ne - 1:
        e = ne - 1
    h = nodes[e + 1] - nodes[e]
    xi = (sc - nodes[e]) / h
    N, D, D2 = hermite(xi, h, href)
    return conn[e], N, D, D2


@njit
def climber_kin(qx, qy, vx, vy, idx, N, D, D2, sp):
    rc = np.zeros(2); tc = np.zeros(2); kc = np.zeros(2); vr = np.zeros(2); vt = np.zeros(2)
    for a in range(4):
        k = idx[a]
        rc[0] += N[a] * qx[k]; rc[1] += N[a] * qy[k]
        tc[0] += D[a] * qx[k]; tc[1] += D[a] * qy[k]
        kc[0] += D2[a] * qx[k]; kc[1] += D2[a] * qy[k]
        vr[0] += N[a] * vx[k]; vr[1] += N[a] * vy[k]
        vt[0] += D[a] * vx[k]; vt[1] += D[a] * vy[k]
    u = vr + sp * tc
    return rc, tc, kc, vr, vt, u


@njit
def rhs_core(sc, sp, spp, dx, dy, vx, vy, q0x, G0x, G0y, Minv, nodes, conn, href,
             PH, DPH, WJ, EA, RHO, ist, ic, ms, mc, mcl, mu, om):
    qx = q0x + dx; qy = dy
    Gx, Gy, _ = gen_force(qx, qy, conn, PH, DPH, WJ, EA, RHO, ist, ic, ms, mc, mu, om)
    Gx -= G0x; Gy -= G0y
    ax = Minv @ Gx + 2.0 * om * vy
    ay = Minv @ Gy - 2.0 * om * vx
    ax[0] = 0.0; ay[0] = 0.0
    # climber
    idx, N, D, D2 = climber_local(sc, nodes, conn, href)
    rc, tc, kc, vr, vt, u = climber_kin(qx, qy, vx, vy, idx, N, D, D2, sp)
    r2 = rc[0] ** 2 + rc[1] ** 2; r = np.sqrt(r2)
    ex = 2 * sp * vt[0] + spp * tc[0] + sp * sp * kc[0] - 2 * om * u[1] - om * om * rc[0] + mu * rc[0] / (r2 * r)
    ey = 2 * sp * vt[1] + spp * tc[1] + sp * sp * kc[1] + 2 * om * u[0] - om * om * rc[1] + mu * rc[1] / (r2 * r)
    n = qx.size
    z = np.zeros(n)
    for a in range(4):
        z += Minv[:, idx[a]] * N[a]
    phz = 0.0
    for a in range(4):
        phz += N[a] * z[idx[a]]
    a1x = ax - mcl * z * ex
    a1y = ay - mcl * z * ey
    bx = 0.0; by = 0.0
    for a in range(4):
        bx += N[a] * a1x[idx[a]]; by += N[a] * a1y[idx[a]]
    den = 1.0 + mcl * phz
    ax = a1x - mcl * z * (bx / den)
    ay = a1y - mcl * z * (by / den)
    # drive power P = -dL/dt (explicit)
    wx = u[0] - om * rc[1]; wy = u[1] + om * rc[0]
    dtx = sp * vt[0] + spp * tc[0] + sp * sp * kc[0] - sp * om * tc[1]
    dty = sp * vt[1] + spp * tc[1] + sp * sp * kc[1] + sp * om * tc[0]
    P = -mcl * (wx * dtx + wy * dty) + mu * mcl * sp * (rc[0] * tc[0] + rc[1] * tc[1]) / (r2 * r)
    return ax, ay, P


class Model:
    def __init__(self, ne, c0=False):
        self.mesh = build_mesh(ne, c0)
        self.pre = precompute(self.mesh)
        m, p = self.mesh, self.pre
        self.n = m["ndof"]
        zero = np.zeros(self.n)
        Gx, Gy, V0 = gen_force(p["q0x"], zero, m["conn"], p["PH"], p["DPH"], p["WJ"], p["EA"],
                               p["RHO"], p["ist"], p["ic"], M_S, M_C, MU, OMEGA)
        Gx[0] = 0.0; Gy[0] = 0.0
        self.G0x, self.G0y = Gx, Gy
        # size of the discrete equilibrium residual, relative to the tension scale
        self.eq_residual_rel = float(np.max(np.abs(Gx)) / (E_MOD * EPS0 * A_M))
        self.eq_residual_acc = float(np.max(np.abs(p["Minv"] @ Gx)))
        self.nfev = 0

    def unpack(self, yv):
        n = self.n
        return yv[0:n], yv[n:2 * n], yv[2 * n:3 * n], yv[3 * n:4 * n], yv[4 * n]

    def rhs(self, t, yv):
        self.nfev += 1
        m, p = self.mesh, self.pre
        dx, dy, vx, vy, _ = self.unpack(yv)
        sc, sp, spp = climber_motion(t)
        ax, ay, P = rhs_core(sc, sp, spp, dx, dy, vx, vy, p["q0x"], self.G0x, self.G0y, p["Minv"],
                             m["nodes"], m["conn"], m["href"], p["PH"], p["DPH"], p["WJ"], p["EA"],
                             p["RHO"], p["ist"], p["ic"], M_S, M_C, M_CL, MU, OMEGA)
        return np.concatenate([vx, vy, ax, ay, [P]])

    def diagnostics(self, t, yv):
        m, p = self.mesh, self.pre
        dx, dy, vx, vy, W = self.unpack(yv)
        qx = p["q0x"] + dx; qy = dy
        sc, sp, spp = climber_motion(t)
        _, _, V = gen_force(qx, qy, m["conn"], p["PH"], p["DPH"], p["WJ"], p["EA"], p["RHO"],
                            p["ist"], p["ic"], M_S, M_C, MU, OMEGA)
        V += self.G0x @ dx + self.G0y @ dy
        M0 = p["M0"]
        h_rib = 0.5 * (vx @ M0 @ vx + vy @ M0 @ vy) + V
        idx, N, D, D2 = climber_local(sc, m["nodes"], m["conn"], m["href"])
        rc, tc, kc, vr, vt, u = climber_kin(qx, qy, vx, vy, idx, N, D, D2, sp)
        w = u + OMEGA * np.array([-rc[1], rc[0]])
        h_c = M_CL * (vr @ w) - 0.5 * M_CL * (w @ w) - MU * M_CL / np.hypot(rc[0], rc[1])
        Hc = M_CL * (OMEGA * (rc @ rc) + rc[0] * u[1] - rc[1] * u[0])
        ist, ic = p["ist"], p["ic"]
        return dict(h=h_rib + h_c, W=W, Hc=Hc, xs=dx[ist], ys=dy[ist], yc=dy[ic], xc=dx[ic],
                    rc=rc.copy())


def run(ne, rtol=1e-10, atol=1e-7, dt_sample=60.0, c0=False):
    mod = Model(ne, c0)
    n = mod.n
    y0 = np.zeros(4 * n + 1)
    breaks = [0.0, T_R, T_END_CL - T_R, T_END_CL, T_SIM]
    t_all = np.arange(0.0, T_SIM + 0.5 * dt_sample, dt_sample)
    ts, ys = [], []
    yv = y0
    for k in range(len(breaks) - 1):
        ta, tb = breaks[k], breaks[k + 1]
        te = t_all[(t_all >= ta) & (t_all <= tb)]
        if k > 0:
            te = te[te > ta]
        te = np.unique(np.concatenate([te, [tb]]))
        sol = solve_ivp(mod.rhs, (ta, tb), yv, method="DOP853", rtol=rtol, atol=atol, t_eval=te)
        if not sol.success:
            raise RuntimeError(sol.message)
        ts.append(sol.t); ys.append(sol.y)
        yv = sol.y[:, -1]
    t = np.concatenate(ts); Y = np.concatenate(ys, axis=1)
    t, iu = np.unique(t, return_index=True); Y = Y[:, iu]
    diag = [mod.diagnostics(tt, Y[:, i]) for i, tt in enumerate(t)]
    return mod, t, diag


def summarize(mod, t, diag):
    h = np.array([d["h"] for d in diag]); W = np.array([d["W"] for d in diag])
    ys = np.array([d["ys"] for d in diag])
    hourly = np.array([np.argmin(np.abs(t - 3600.0 * k)) for k in range(31)])
    # peak |y_s| with parabolic refinement
    i = int(np.argmax(np.abs(ys)))
    tp, yp = t[i], abs(ys[i])
    if 0 < i < len(t) - 1:
        y_m, y_0, y_p = abs(ys[i - 1]), abs(ys[i]), abs(ys[i + 1])
        den = y_m - 2 * y_0 + y_p
        if den != 0:
            dlt = 0.5 * (y_m - y_p) / den
            tp = t[i] + dlt * (t[i + 1] - t[i])
            yp = y_0 - 0.25 * (y_m - y_p) * dlt
    dh = h - h[0]
    return dict(
        t_h=(t[hourly] / 3600.0).tolist(),
        station_radial_m=[float(diag[j]["xs"]) for j in hourly],
        station_along_track_m=[float(diag[j]["ys"]) for j in hourly],
        counterweight_along_track_m=[float(diag[j]["yc"]) for j in hourly],
        counterweight_radial_m=[float(diag[j]["xc"]) for j in hourly],
        climber_angular_momentum=[float(diag[j]["Hc"]) for j in hourly],
        peak_abs_station_along_track_m=float(yp),
        peak_time_h=float(tp / 3600.0),
        peak_signed_station_along_track_m=float(ys[i]),
        energy_balance_relative=float(np.max(np.abs(dh - W)) / np.max(np.abs(W))),
        drive_work_final_J=float(W[-1]),
        jacobi_change_final_J=float(dh[-1]),
        energy_balance_max_abs_J=float(np.max(np.abs(dh - W))),
        ys_dense=ys, t_dense=t,
        nfev=mod.nfev,
        eq_residual_rel=mod.eq_residual_rel,
        eq_residual_acc_m_s2=mod.eq_residual_acc,
    )


def linear_periods(ne, nmodes=10):
    """In-plane small-oscillation periods of the discrete ribbon (no climber):
    central-difference stiffness of G about q0, gyroscopic first-order eigenproblem."""
    mod = Model(ne)
    m, p = mod.mesh, mod.pre
    n = mod.n
    free = np.arange(1, n)

    def G(d):
        Gx, Gy, _ = gen_force(p["q0x"] + d[:n], d[n:].copy(), m["conn"], p["PH"], p["DPH"], p["WJ"],
                              p["EA"], p["RHO"], p["ist"], p["ic"], M_S, M_C, MU, OMEGA)
        return np.concatenate([Gx - mod.G0x, Gy - mod.G0y])

    idx = np.concatenate([free, n + free])
    nf = idx.size
    K = np.zeros((nf, nf))
    step = 1e-2
    for j, k in enumerate(idx):
        d = np.zeros(2 * n); d[k] = step; gp = G(d); d[k] = -step; gm = G(d)
        K[:, j] = -(gp - gm)[idx] / (2 * step)
    Mf = p["M0"][np.ix_(free, free)]
    Z = np.zeros_like(Mf)
    M = np.block([[Mf, Z], [Z, Mf]])
    C = 2.0 * OMEGA * np.block([[Z, -Mf], [Mf, Z]])
    A = np.block([[np.zeros((nf, nf)), np.eye(nf)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    lam = np.linalg.eigvals(A)
    w = np.sort(lam.imag[lam.imag > 1e-9])
    return (2 * np.pi / w[:nmodes] / 3600.0).tolist(), float(np.max(np.abs(lam.real)))


def main():
    out = {}
    out["case"] = {
        "preset": "consistent",
        "R_m": R, "mu_m3_s2": MU, "Omega_rad_s": OMEGA, "R_G_m": R_G, "g_m_s2": G0,
        "h_m": H, "A_m_m2": A_M, "E_Pa": E_MOD, "eps0": EPS0, "gamma_kg_m3": GAMMA,
        "L_stretched_m": L_TOTAL, "L0_m": L0, "L01_m": L01, "m_s_kg": M_S, "m_c_kg": M_C,
        "r_C_m": R_C, "A_at_0_m2": float(A_of_S(0.0)), "A_at_L01_m2": float(A_of_S(L01)),
        "A_at_L0_m2": float(A_of_S(L0)),
        "anchor": "fixed at (R,0) in rotating frame",
        "climber_mass_kg": M_CL, "climber_speed_m_s": V_CL, "ramp_time_s": T_R,
        "climber_s_start_m": 0.0, "climber_s_end_m": S1_CL,
        "climber_arrival_time_s": T_END_CL, "t_sim_s": T_SIM,
        "initial_state": "straight unloaded equilibrium x=r0(S), y=0, at rest, climber at s=0 at t=0",
        "method": "cubic Hermite FEM in S (x,y), C1 except C0 at the station, geometrically exact string, "
                  "Gauss 6 pts/element, uniform elements on [0,L01] and [L01,L0]; climber via Lagrange with prescribed s_c(t); "
                  "solve_ivp DOP853 rtol 1e-10 atol 1e-7",
    }
    NE_X, NE_C, NE_F = 60, 120, 240
    res = {}
    for ne in (NE_X, NE_C, NE_F):
        t0 = time.time()
        mod, t, diag = run(ne)
        s = summarize(mod, t, diag)
        s["wall_s"] = time.time() - t0
        res[ne] = s
        print("ne=%d  wall %.1fs  nfev %d  peak|ys| %.4f m at %.4f h  energy %.3e  eqres %.2e" % (
            ne, s["wall_s"], s["nfev"], s["peak_abs_station_along_track_m"], s["peak_time_h"],
            s["energy_balance_relative"], s["eq_residual_rel"]), flush=True)
    x, c, f = res[NE_X], res[NE_C], res[NE_F]
    keys = ["t_h", "station_radial_m", "station_along_track_m", "counterweight_along_track_m",
            "climber_angular_momentum"]
    for k in keys:
        out[k] = f[k]
    out["counterweight_radial_m"] = f["counterweight_radial_m"]
    out["peak_abs_station_along_track_m"] = f["peak_abs_station_along_track_m"]
    out["peak_time_h"] = f["peak_time_h"]
    out["peak_signed_station_along_track_m"] = f["peak_signed_station_along_track_m"]
    out["energy_balance_relative"] = f["energy_balance_relative"]
    out["energy"] = {
        "definition": "max_t |(h(t)-h(0)) - W(t)| / max_t |W(t)|, h = rotating-frame Jacobi integral "
                      "of ribbon+station+counterweight+climber, W = int -dL/dt|explicit dt (drive work)",
        "drive_work_final_J": f["drive_work_final_J"],
        "jacobi_change_final_J": f["jacobi_change_final_J"],
        "max_abs_mismatch_J": f["energy_balance_max_abs_J"],
        "coarse_relative": c["energy_balance_relative"],
        "ne60_relative": x["energy_balance_relative"],
    }

    def dense_diff(a, b):
        return float(np.max(np.abs(np.interp(b["t_dense"], a["t_dense"], a["ys_dense"]) - b["ys_dense"])))

    def hourly_diff(a, b, k):
        return float(np.max(np.abs(np.array(a[k]) - np.array(b[k]))))

    d_xc = dense_diff(x, c)
    d_cf = dense_diff(c, f)
    order = float(np.log2(d_xc / d_cf))
    rich = lambda k: [float(vf + (vf - vc) / (2.0 ** order - 1.0)) for vc, vf in zip(c[k], f[k])]
    out["mesh_convergence"] = {
        "coarse": "%d elements (%d dofs per component)" % (NE_C, 2 * NE_C + 3),
        "fine": "%d elements (%d dofs per component)" % (NE_F, 2 * NE_F + 3),
        "max_diff_station_along_track_m": d_cf,
        "max_diff_station_along_track_hourly_m": hourly_diff(c, f, "station_along_track_m"),
        "max_diff_station_radial_hourly_m": hourly_diff(c, f, "station_radial_m"),
        "max_diff_counterweight_along_track_hourly_m": hourly_diff(c, f, "counterweight_along_track_m"),
        "max_rel_diff_climber_angular_momentum": float(np.max(np.abs(
            np.array(c["climber_angular_momentum"]) / np.array(f["climber_angular_momentum"]) - 1.0))),
        "coarse_peak_abs_station_along_track_m": c["peak_abs_station_along_track_m"],
        "coarse_peak_time_h": c["peak_time_h"],
        "coarse_station_along_track_m": c["station_along_track_m"],
        "coarse_station_radial_m": c["station_radial_m"],
        "coarse_counterweight_along_track_m": c["counterweight_along_track_m"],
        "third_mesh": "%d elements" % NE_X,
        "third_mesh_max_diff_station_along_track_vs_coarse_m": d_xc,
        "third_mesh_peak_abs_station_along_track_m": x["peak_abs_station_along_track_m"],
        "observed_order": order,
        "richardson_station_along_track_m": rich("station_along_track_m"),
        "richardson_station_radial_m": rich("station_radial_m"),
        "richardson_counterweight_along_track_m": rich("counterweight_along_track_m"),
        "richardson_peak_abs_station_along_track_m": float(
            f["peak_abs_station_along_track_m"] + (f["peak_abs_station_along_track_m"]
                                                   - c["peak_abs_station_along_track_m"]) / (2.0 ** order - 1.0)),
        "climber_angular_momentum_note": "mesh-independent to ~1.3e-4 relative (first hours) / ~1e-5 "
                                         "(after 10 h): climber velocity carries a node-crossing wiggle from "
                                         "the unresolved slope kink under the point load",
        "time_integration_check": "ne=60 with rtol 1e-12/atol 1e-9 changed y_s by < 1e-5 m (development run)",
        "wall_s": {"ne%d" % NE_X: x["wall_s"], "coarse": c["wall_s"], "fine": f["wall_s"]},
        "nfev": {"ne%d" % NE_X: x["nfev"], "coarse": c["nfev"], "fine": f["nfev"]},
    }
    out["discrete_equilibrium_residual"] = {
        "max_abs_G_q0_over_E_eps0_A_m": f["eq_residual_rel"],
        "max_abs_M0inv_G_q0_m_s2": f["eq_residual_acc_m_s2"],
        "note": "Gauss-quadrature residual of the straight state, subtracted as a constant force",
    }
    per, maxre = linear_periods(60)
    out["linear_check"] = {
        "what": "in-plane small-oscillation periods (h) of the 60-element discrete ribbon without climber, "
                "to compare with planar_string_shooting.json in_plane_periods_h",
        "periods_h": per, "max_abs_real_part_eigenvalues": maxre,
    }
    out["runtime_s"] = time.time() - T_START
    return out


if __name__ == "__main__":
    res = main()
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "planar_transit_fem.json")
    with open(path, "w") as fh:
        json.dump(res, fh, indent=2)
    print(json.dumps({k: v for k, v in res.items() if k != "case"}, indent=1))
