"""
Independent reference: radial (longitudinal) dynamics of a tapered space-elevator
ribbon with an ACTIVELY CONTROLLED ANCHOR while a climber is driven up the ribbon
with a prescribed material coordinate s_c(t).  numpy / scipy only.

(Ideas taken from the earlier independent solvers transit_hermite.py (cubic
Hermite FE + prescribed climber) and anchor_eigen.py (anchor law); nothing is
imported from them or from the project code.)

Model (SI, rotating frame, radial motion only)
----------------------------------------------
Unstretched coordinate s in [0, L0], L0 = L01 + L02, a = 1 + eps0,
reference radius r(s) = R + a s, ABSOLUTE radial displacement U(s,t),
strain eps0 + U_s, tension E A(s) (eps0 + U_s),
A(s) = A_m exp F(s),  F(s) = R^2/(h R_G a) [3/2 - R_G/r - r^2/(2 R_G^2)],
line density lambda = gamma A, effective potential phi(r) = -mu/r - Omega^2 r^2/2,
g(r) = phi'(r) = mu/r^2 - Omega^2 r (inward-positive net gravity), used EXACTLY
(nonlinear in U) on every mass element, on the station m_s (s = L01) and on the
counterweight m_cw (s = L0).  With the given m_cw, U = 0 is the climber-free
static equilibrium of the continuum (checked: discrete residual ~1e-15).

Discretisation: cubic Hermite FE, U(s,t) = N(s).q(t), nodal dofs (U, ELL*U_s),
ELL = 1e6 m; n elements on [0, L01] and n on [L01, L0]; the station node carries
two slope dofs (tension jump); 12-point Gauss quadrature per element.
NEW vs transit_hermite.py: the ground node is NOT constrained: its U dof is the
anchor displacement b(t) = U(0,t) (its slope dof is free too; the foot boundary
condition E A(0)(eps0+U_s(0)) + F = 0 is then natural / weak).  Consistent mass
M0 = int lambda N N^T ds + m_s e_s e_s^T + m_cw e_L e_L^T; the only inertia of
the b dof is the ribbon's own consistent mass (plus the climber while on the
first element); the anchor itself is massless.

Anchor force (outward positive, acts on the b dof):
  F(t) = -T_ref(s_c(t)) - kappa b - C bdot,  C = Z0/g,  Z0 = A(0) sqrt(E gamma),
  kappa = k_b + C/t_c.
k_b: static rise of the net outward force on the climber-free system per metre of
rigid lift b, shape re-equilibrated = minus the Schur complement of the tangent
stiffness K(U=0) onto the b dof:  k_b = -(K_bb - K_bf K_ff^-1 K_fb).
(Cross-checked by a central finite difference of the nonlinear reaction with b
prescribed to +-1 m.)
T_ref(s_c): reaction of the nonlinear static equilibrium with b = 0 and the
climber parked at s_c: T_ref = -dV/db at that state (V = total potential incl.
climber).  Because the Hermite U-shape functions sum to one (rigid mode exactly
representable), this equals, to round-off, the total net outward force
-[int lambda g(r+U) ds + m_s g + m_cw g + m_climber g(r_c)]; it is continuous at
s_c -> 0 (climber on the foot node counts with its full weight).  It is tabulated
on a grid of s_c (spacing 5 km, FE nodes inserted as grid points) together with
its exact derivative dT_ref/ds_c (implicit differentiation of the static
equations) and interpolated by a piecewise cubic Hermite spline.  (T_ref is C1 in
s_c with N''-jumps at FE nodes only, so the interpolation error is ~1e-6 N.)
The strong-form foot tension E A(0)(eps0 + U_s(0)) of the same static solutions
is reported for comparison (differs by discretisation error only).

Climber (mass m = 2000 kg) rides with the ribbon, r_c = r(s_c) + N(s_c).q:
  rdot_c  = N.qdot + (a + N'.q) sdot,
  rddot_c = N.qddot + 2 N'.qdot sdot + N''.q sdot^2 + (a + N'.q) sddot.
Lagrange (s_c prescribed; q generalised) gives
  [M0 + m N N^T] qddot = -dV_rib/dq + F e_b
                         - m N [2 N'.qdot sdot + N''.q sdot^2 + (a+N'.q) sddot + g(r_c)],
  dV_rib/dq = int lambda g(r+U) N ds + int E A (eps0+U_s) N' ds
              + m_s g(r_s+U_s) e_s + m_cw g(r_L+U_L) e_L,
solved with Sherman-Morrison for the climber's rank-one term, using M0^-1
(formed once from a Cholesky factor of M0).
Drive (constraint) force  Lam = m (a + U_s(s_c)) (rddot_c + g(r_c)).
Energy balance: the Jacobi energy E = T + V (climber's kinetic and potential
energy included, V relative to U = 0) satisfies dE/dt = Lam sdot + F bdot;
W_drive = int Lam sdot dt and W_anchor = int F bdot dt are integrated as extra
ODE states and the mismatch max|E(t)-E(0) - W_drive - W_anchor| is reported
relative to max|W_drive| (and to max|W_drive|+max|W_anchor|).

Climber schedule: trapezoidal speed, 0 -> 3000 km, cruise 500 km/h, constant
acceleration over the first 600 s and deceleration over the last 600 s
(arrival at 6 h + 600 s; the deceleration starts exactly at t = 6 h, the end of
the simulated window).  Initial state: static equilibrium with the climber parked
on the foot, b = 0, at rest (an exact equilibrium of the discrete dynamics, since
F(0) = -T_ref(0)).  Duration 6 h, samples every 10 min.

Time integration: scipy DOP853, rtol 1e-10, atol 1e-7 m (q), 1e-10 m/s (qdot),
1e-3 J (work states); restarted at every kink of the drive: end of the
acceleration phase and each time the climber crosses an FE node (where N''
jumps).  station_m = U(L01,t) - U_free(L01) with U_free the numerically computed
climber-free static equilibrium (b = 0), i.e. it includes b.

Results (fine mesh 40+40; json "values_at_hours")
-------------------------------------------------
k_b = 0.0672712932 N/m (n=40; n=80: 0.0672712943, anchor_eigen shooting:
0.0672712943), nonlinear finite-difference check agrees to 1e-9 relative;
Z0 = 63.4359 kg/s, C = 356.516 kg/s, kappa = 0.0713976 N/m.
T_ref(0) = 42075.590 N (= 61605.543 N climber-free foot tension minus the
climber's weight 19529.953 N), T_ref(3000 km) = 52223.71 N.
   t      b (m)     station (m)    F (N)
  1 h   1905.25     -1438.88     -44756.0
  2 h   3326.38     -3357.27     -46866.7
  3 h   3505.87     -6432.10     -48431.2
  6 h    145.90    -11972.56     -52057.4
(For scale: the static station displacement with the climber parked at
3000 km, b = 0, is -11798 m: the ribbon is very compliant, EA(0) = 1.76e6 N.)

Convergence / accuracy (this machine)
-------------------------------------
Meshes n = 10, 20, 40, 80 elements per segment (run(n)); max over the 37
samples of |difference to n = 40|:
   n     b (m)   station (m)   F (N)
  10     35.6      25.7         28.4
  20      3.07      3.01        18.8   (-> "mesh_agreement", "results_coarse")
  80      2.08      1.01        11.0
The 20-vs-40 difference is smooth in time (discretisation of the ribbon
response); the 40-vs-80 difference is noise-like from sample to sample (high-
frequency waves excited by the acceleration kinks at t = 0 and 600 s and the
node crossings, which converge only slowly; e.g. b at t = 600 s differs by
~2 m in both pairs).  Stated accuracy of the fine-mesh ("results") values:
|db| <~ 3 m (<1e-3 of max|b| = 3883 m), |d station| <~ 3 m (2.5e-4 of
11973 m), |dF| <~ 20 N.
Time integration: rtol 1e-12 vs 1e-10 (n = 10) changes b by 2e-6 m and the
station by 4e-8 m.
Energy: max|E(t)-E(0) - W_drive - W_anchor| = 8e-3 J against max|W_drive| =
4.0e10 J (relative 2.0e-13; 1.7e-13 on the coarse mesh); max|W_anchor| =
1.75e8 J.
T_ref: reaction vs direct sum of net outward forces agree to 1e-9 N;
interpolation error (checked at interval midpoints) < 3e-7 N (n = 40).  The
strong-form foot tension EA(0)(eps0+U_s(0)) of the FE static solution differs
from the reaction while the climber is on the first element (the point load is
represented only weakly; e.g. 3059 N at s_c = 500 km, n = 40) and agrees far
from the foot (0.07 N at 3000 km, n = 40); T_ref uses the reaction, which is the
exact discrete net outward force and the consistent static anchor load.
Runtime (2 shared cores, BLAS single-threaded): n = 20: 45 s, n = 40: 52 s
wall (≈100 s for `python controlled_transit_hermite.py`); n = 10: 12 s;
n = 80: 27 min (heavily loaded machine).  The json was produced with the
equivalent of `python controlled_transit_hermite.py 20 --extra 10,80`
(the n = 10 and n = 80 runs were done with the same run() function separately
and merged with build_report()).
"""
import bisect
import json
import os
import sys
import time

for _v in ('OMP_NUM_THREADS', 'OPENBLAS_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ.setdefault(_v, '1')      # keep BLAS single-threaded (shared machine)

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicHermiteSpline
from scipy.linalg import cho_factor, cho_solve
from scipy.optimize import brentq

# ------------------------------------------------------------------ parameters
P = dict(R=6378000.0, mu=398600440000000.0, Omega=7.27220521664304e-05,
         R_G=42241095.61067332, h=2750000.0, A_m=1e-5, E=1.0e12, eps0=0.035,
         L01=34650333.92335587, L02=61968023.56456684, m_s=200000.0,
         m_c=329661.7475824398, gamma=1298.872753148719,
         g_anchor=0.17793283232106274, t_c=86400.0,
         m_climber=2000.0, s_start=0.0, s_end=3000e3, v_cruise=500/3.6,
         t_acc=600.0, t_end=6*3600.0, dt_sample=600.0)
R, mu, Om, RG, hh = P['R'], P['mu'], P['Omega'], P['R_G'], P['h']
Am, E, eps0, gam = P['A_m'], P['E'], P['eps0'], P['gamma']
L01, L02, ms, mcw = P['L01'], P['L02'], P['m_s'], P['m_c']
L0 = L01 + L02
a = 1.0 + eps0
mcl = P['m_climber']
ELL = 1e6


def rr(s):
    return R + a*s


def Ffun(s):
    r = rr(s)
    return R**2/(hh*RG*a)*(1.5 - RG/r - r**2/(2*RG**2))


def Aof(s):
    return Am*np.exp(Ffun(s))


def gfun(r):
    return mu/r**2 - Om**2*r


def dgfun(r):
    return -2*mu/r**3 - Om**2


def phi(r):
    return -mu/r - Om**2*r**2/2


A0 = float(Aof(0.0))
Z0 = A0*np.sqrt(E*gam)
C = Z0/P['g_anchor']

# ------------------------------------------------------------------ climber
vcl, tacc = P['v_cruise'], P['t_acc']
acc = vcl/tacc
dacc = 0.5*acc*tacc**2
tcr = (P['s_end'] - P['s_start'] - 2*dacc)/vcl
t1, t2, t3 = tacc, tacc + tcr, 2*tacc + tcr


def climber(t):
    s0 = P['s_start']
    if t <= 0:
        return s0, 0.0, 0.0
    if t <= t1:
        return s0 + 0.5*acc*t**2, acc*t, acc
    if t <= t2:
        return s0 + dacc + vcl*(t - t1), vcl, 0.0
    if t <= t3:
        tau = t - t2
        return s0 + dacc + vcl*tcr + vcl*tau - 0.5*acc*tau**2, vcl - acc*tau, -acc
    return P['s_end'], 0.0, 0.0


def herm(xi, le):
    c = le/ELL
    N = np.array([1-3*xi**2+2*xi**3, c*(xi-2*xi**2+xi**3), 3*xi**2-2*xi**3, c*(-xi**2+xi**3)])
    dN = np.array([(-6*xi+6*xi**2)/le, c*(1-4*xi+3*xi**2)/le, (6*xi-6*xi**2)/le,
                   c*(-2*xi+3*xi**2)/le])
    ddN = np.array([(-6+12*xi)/le**2, c*(-4+6*xi)/le**2, (6-12*xi)/le**2, c*(-2+6*xi)/le**2])
    return N, dN, ddN


class Model:
    def __init__(self, n, ng=12):
        self.n = n
        nodes = np.concatenate([np.linspace(0, L01, n+1), np.linspace(L01, L0, n+1)[1:]])
        self.nodes = nodes
        Nn = len(nodes)
        ist = n
        cnt = 0
        ui, sl, sr = [], [], []
        for k in range(Nn):
            ui.append(cnt); cnt += 1            # ground node U dof kept (= b)
            sl.append(cnt); sr.append(cnt); cnt += 1
            if k == ist:
                sr[-1] = cnt; cnt += 1
        self.ndof = nd = cnt
        self.i_b = ui[0]; self.i_st = ui[ist]; self.i_end = ui[-1]
        self.i_slope0 = sr[0]
        self.edofs = [[ui[k], sr[k], ui[k+1], sl[k+1]] for k in range(Nn-1)]
        xg, wg = np.polynomial.legendre.leggauss(ng)
        xg = 0.5*(xg+1); wg = 0.5*wg
        nel = Nn-1; nG = nel*ng
        B0 = np.zeros((nG, nd)); B1 = np.zeros((nG, nd)); W = np.zeros(nG); S = np.zeros(nG)
        Nloc = np.zeros((nel, ng, 4))
        for e in range(nel):
            sa, sb = nodes[e], nodes[e+1]; le = sb-sa
            N, dN, _ = herm(xg, le)
            rows = slice(e*ng, (e+1)*ng)
            S[rows] = sa+le*xg; W[rows] = wg*le
            Nloc[e] = N.T
            for j, d in enumerate(self.edofs[e]):
                B0[rows, d] += N[j]; B1[rows, d] += dN[j]
        self.Nloc = Nloc; self.ng = ng; self.nel = nel
        self.ed = np.array(self.edofs)
        self.nodelist = list(nodes)
        self.B0, self.B1, self.W, self.S = B0, B1, W, S
        self.B0T = np.ascontiguousarray(B0.T)
        self.rG = rr(S); self.lam = gam*Aof(S); self.EA = E*Aof(S)
        self.wl = W*self.lam; self.we = W*self.EA
        self.M0 = B0.T @ (self.wl[:, None]*B0)
        self.M0[self.i_st, self.i_st] += ms
        self.M0[self.i_end, self.i_end] += mcw
        self.KE = B1.T @ (self.we[:, None]*B1)
        self.f0 = B1.T @ (self.we*eps0)
        self.rs, self.rL = rr(L01), rr(L0)
        self.cho = cho_factor(self.M0)
        self.Minv = cho_solve(self.cho, np.eye(nd))
        self.Minv = 0.5*(self.Minv+self.Minv.T)
        self.urig = np.zeros(nd); self.urig[ui] = 1.0   # rigid-shift vector
        self.kappa = None; self.Tref = None

    # ---------------------------------------------------------------- basics
    def shape_at(self, s):
        e = min(max(bisect.bisect_right(self.nodelist, s)-1, 0), self.nel-1)
        sa = self.nodelist[e]; le = self.nodelist[e+1]-sa
        N, dN, ddN = herm((s-sa)/le, le)
        return np.array(self.edofs[e]), N, dN, ddN

    def fint(self, q):
        u = self.B0 @ q
        f = self.KE @ q + self.f0 + self.B0T @ (self.wl*gfun(self.rG+u))
        f[self.i_st] += ms*gfun(self.rs+q[self.i_st])
        f[self.i_end] += mcw*gfun(self.rL+q[self.i_end])
        return f

    def kint(self, q):
        u = self.B0 @ q
        w = (self.wl*dgfun(self.rG+u)).reshape(self.nel, self.ng)
        Ke = np.einsum('egi,eg,egj->eij', self.Nloc, w, self.Nloc)
        K = self.KE.copy()
        np.add.at(K, (self.ed[:, :, None], self.ed[:, None, :]), Ke)
        K[self.i_st, self.i_st] += ms*dgfun(self.rs+q[self.i_st])
        K[self.i_end, self.i_end] += mcw*dgfun(self.rL+q[self.i_end])
        return K

    def net_outward(self, q, sc=None):
        u = self.B0 @ q
        f = -(np.sum(self.wl*gfun(self.rG+u)) + ms*gfun(self.rs+q[self.i_st])
              + mcw*gfun(self.rL+q[self.i_end]))
        if sc is not None:
            d, N, _, _ = self.shape_at(sc)
            f -= mcl*gfun(rr(sc)+N @ q[d])
        return f

    # ---------------------------------------------------------------- statics
    def static(self, sc=None, b=0.0, q0=None):
        """Nonlinear static equilibrium with U(0) = b prescribed, climber at sc
        (None: no climber).  Returns q, full residual R (=dV/dq), tangent K."""
        nd = self.ndof; ib = self.i_b
        fr = np.array([i for i in range(nd) if i != ib])
        q = np.zeros(nd) if q0 is None else q0.copy()
        q[ib] = b
        small = 0
        for it in range(40):
            Rv = self.fint(q); K = self.kint(q)
            if sc is not None:
                d, N, _, _ = self.shape_at(sc)
                rc = rr(sc)+N @ q[d]
                Rv[d] += mcl*gfun(rc)*N
                K[np.ix_(d, d)] += mcl*dgfun(rc)*np.outer(N, N)
            dq = -np.linalg.solve(K[np.ix_(fr, fr)], Rv[fr])
            q[fr] += dq
            # quadratic convergence: once the step is < 1e-5 m, one more step
            # brings the error to round-off level
            if np.max(np.abs(dq)) < 1e-5:
                small += 1
                if small >= 2:
                    break
        else:
            raise RuntimeError('static Newton did not converge')
        Rv = self.fint(q); K = self.kint(q)
        if sc is not None:
            d, N, _, _ = self.shape_at(sc)
            rc = rr(sc)+N @ q[d]
            Rv[d] += mcl*gfun(rc)*N
            K[np.ix_(d, d)] += mcl*dgfun(rc)*np.outer(N, N)
        return q, Rv, K, fr

    def compute_kb(self):
        K = self.kint(np.zeros(self.ndof)); ib = self.i_b
        fr = np.array([i for i in range(self.ndof) if i != ib])
        schur = K[ib, ib] - K[ib, fr] @ np.linalg.solve(K[np.ix_(fr, fr)], K[fr, ib])
        kb = -schur
        # nonlinear finite-difference cross-check (climber-free, b = +-1 m)
        qp, Rp, _, _ = self.static(None, 1.0)
        qm, Rm, _, _ = self.static(None, -1.0)
        kb_fd = -(Rp[ib]-Rm[ib])/2.0
        return float(kb), float(kb_fd)

    def tref_point(self, sc, q0=None):
        """T_ref and dT_ref/ds_c at climber position sc (b = 0)."""
        q, Rv, K, fr = self.static(sc, 0.0, q0)
        ib = self.i_b
        d, N, dN, _ = self.shape_at(sc)
        rc = rr(sc)+N @ q[d]
        # partial of residual w.r.t. sc (climber term only)
        dR = np.zeros(self.ndof)
        dR[d] = mcl*(dgfun(rc)*(a+dN @ q[d])*N + gfun(rc)*dN)
        dq = -np.linalg.solve(K[np.ix_(fr, fr)], dR[fr])
        dR0 = dR[ib] + K[ib, fr] @ dq
        return q, -Rv[ib], -dR0

    def build_tref(self, ds=5e3):
        smax = P['s_end']
        grid = np.arange(0.0, smax+0.5*ds, ds)
        grid = np.union1d(grid, self.nodes[self.nodes <= smax])
        T = np.zeros(len(grid)); dT = np.zeros(len(grid)); foot = np.zeros(len(grid))
        net = np.zeros(len(grid))
        q = None
        for k, s in enumerate(grid):
            q, T[k], dT[k] = self.tref_point(s, q)
            d0, N0, dN0, _ = self.shape_at(0.0)
            foot[k] = E*A0*(eps0 + dN0 @ q[d0])
            net[k] = self.net_outward(q, s)
        self.Tref = CubicHermiteSpline(grid, T, dT)
        self._tx = list(grid); self._tc = self.Tref.c.T.copy()
        self.tref_tab = dict(grid=grid, T=T, dT=dT, foot=foot, net=net)
        # interpolation check at mid points
        mids = 0.5*(grid[1:]+grid[:-1])[::17]
        err = max(abs(self.tref_point(s)[1]-self.Tref(s)) for s in mids)
        return dict(grid_spacing_m=ds, n_points=len(grid),
                    interp_check_max_abs_err_N=float(err),
                    max_abs_reaction_minus_net_outward_N=float(np.max(np.abs(T-net))),
                    reaction_minus_foot_tension_EA0_N={f'{x/1e3:g}km': float(np.interp(x, grid, T-foot))
                                                       for x in (0.0, 5e3, 500e3, 1500e3, 2000e3, 3000e3)},
                    max_abs_reaction_minus_foot_tension_beyond_first_element_N=float(
                        np.max(np.abs(T-foot)[grid >= self.nodes[1]])) if self.nodes[1] <= smax else None,
                    climber_weight_at_foot_N=float(mcl*gfun(R)),
                    T_ref_at_0_N=float(T[0]), T_ref_at_3000km_N=float(T[-1]))

    def tref(self, s):
        i = min(max(bisect.bisect_right(self._tx, s)-1, 0), len(self._tx)-2)
        c = self._tc[i]; x = s-self._tx[i]
        return ((c[0]*x + c[1])*x + c[2])*x + c[3]

    # ---------------------------------------------------------------- dynamics
    def rhs(self, t, y):
        nd = self.ndof; q = y[:nd]; v = y[nd:2*nd]
        sc, sd, sdd = climber(t)
        d, N, dN, ddN = self.shape_at(sc)
        us = dN @ q[d]
        rc = rr(sc) + N @ q[d]
        extra = 2*(dN @ v[d])*sd + (ddN @ q[d])*sd**2 + (a+us)*sdd
        bq = -self.fint(q)
        bq[d] -= mcl*N*(extra + gfun(rc))
        Fa = -self.tref(sc) - self.kappa*q[self.i_b] - C*v[self.i_b]
        bq[self.i_b] += Fa
        x = self.Minv @ bq
        z = self.Minv[:, d] @ N
        accq = x - z*(mcl*(N @ x[d]))/(1+mcl*(N @ z[d]))
        rdd = N @ accq[d] + extra
        Lam = mcl*(a+us)*(rdd + gfun(rc))
        return np.concatenate([v, accq, [Lam*sd, Fa*v[self.i_b]]])

    def anchor_force(self, t, y):
        nd = self.ndof
        sc = climber(t)[0]
        return -self.tref(sc) - self.kappa*y[self.i_b] - C*y[nd+self.i_b]

    def energy(self, t, y):
        nd = self.ndof; q = y[:nd]; v = y[nd:2*nd]
        sc, sd, _ = climber(t)
        d, N, dN, _ = self.shape_at(sc)
        rdc = N @ v[d] + (a + dN @ q[d])*sd
        rc = rr(sc) + N @ q[d]
        T = 0.5*v @ (self.M0 @ v) + 0.5*mcl*rdc**2
        u = self.B0 @ q; us = self.B1 @ q; r = self.rG
        dVg = np.sum(self.wl*(mu*u/(r*(r+u)) - Om**2*(2*r*u+u**2)/2))
        dVe = np.sum(self.we*(eps0*us + 0.5*us**2))
        dVp = (ms*(phi(self.rs+q[self.i_st])-phi(self.rs))
               + mcw*(phi(self.rL+q[self.i_end])-phi(self.rL)))
        return T + dVg + dVe + dVp + mcl*phi(rc)


def _crossing_times(nodes, tend):
    out = []
    for sn in nodes:
        if sn <= P['s_start'] or sn >= climber(tend)[0]:
            continue
        out.append(brentq(lambda t: climber(t)[0]-sn, 0.0, tend, xtol=1e-12, rtol=1e-15))
    return out


def run(n_elements, rtol=1e-10):
    """Run the controlled-anchor transit with n_elements per segment
    ([0,L01] and [L01,L0]).  Returns a dict of results (json-serialisable)."""
    tw = time.time()
    m = Model(n_elements); nd = m.ndof
    out = dict(n_elements_per_segment=n_elements, ndof=nd)
    out['eq_residual_rel'] = float(np.max(np.abs(m.fint(np.zeros(nd))[1:]))/np.max(np.abs(m.f0)))
    kb, kb_fd = m.compute_kb()
    m.kappa = kb + C/P['t_c']
    out.update(k_b=kb, k_b_fd_nonlinear=kb_fd, Z0=float(Z0), C=float(C), kappa=float(m.kappa),
               A0=A0)
    qfree, Rfree, _, _ = m.static(None, 0.0)
    ust_free = float(qfree[m.i_st])
    out['U_free_station_m'] = ust_free
    out['T0_free_N'] = float(-Rfree[m.i_b])
    out['T_ref'] = m.build_tref()
    # initial state: climber parked on the foot, b = 0, at rest
    q0, R0, _, _ = m.static(0.0, 0.0)
    y0 = np.concatenate([q0, np.zeros(nd), [0.0, 0.0]])
    tend = P['t_end']
    teval = np.arange(0.0, tend+1.0, P['dt_sample'])
    breaks = sorted(set([0.0, tend] + [tb for tb in (t1, t2, t3) if tb < tend]
                        + _crossing_times(m.nodes, tend)))
    atol = np.concatenate([np.full(nd, 1e-7), np.full(nd, 1e-10), [1e-3, 1e-3]])
    Ts, Ys = [], []
    y = y0; nfev = 0; t0 = time.time()
    for ta, tb in zip(breaks[:-1], breaks[1:]):
        te = teval[(teval >= ta) & (teval < tb)]
        sol = solve_ivp(m.rhs, (ta, tb), y, method='DOP853', rtol=rtol, atol=atol,
                        dense_output=True)
        assert sol.success, sol.message
        nfev += sol.nfev
        if tb >= tend:
            te = np.append(te, tend)
        Ts.append(te); Ys.append(sol.sol(te)); y = sol.y[:, -1]
    Tt = np.concatenate(Ts); Y = np.concatenate(Ys, axis=1)
    out['integration_cpu_s'] = time.time()-t0; out['nfev'] = int(nfev)
    out['breaks_s'] = [float(b) for b in breaks]
    b = Y[m.i_b]; st = Y[m.i_st] - ust_free
    Fa = np.array([m.anchor_force(t, Y[:, k]) for k, t in enumerate(Tt)])
    En = np.array([m.energy(t, Y[:, k]) for k, t in enumerate(Tt)])
    Wd = Y[2*nd]; Wa = Y[2*nd+1]
    mis = (En-En[0]) - Wd - Wa
    out['energy'] = dict(
        max_abs_mismatch_J=float(np.max(np.abs(mis))),
        max_abs_drive_work_J=float(np.max(np.abs(Wd))),
        max_abs_anchor_work_J=float(np.max(np.abs(Wa))),
        max_rel_mismatch_vs_drive_work=float(np.max(np.abs(mis))/np.max(np.abs(Wd))),
        max_rel_mismatch_vs_total_work=float(np.max(np.abs(mis))/(np.max(np.abs(Wd))+np.max(np.abs(Wa)))))
    out['samples'] = dict(
        t_s=[float(x) for x in Tt], b_m=[float(x) for x in b], station_m=[float(x) for x in st],
        F_N=[float(x) for x in Fa], s_c_m=[float(climber(t)[0]) for t in Tt],
        dE_J=[float(x) for x in En-En[0]], W_drive_J=[float(x) for x in Wd],
        W_anchor_J=[float(x) for x in Wa])
    out['wall_s'] = time.time()-tw
    return out


def _at_hours(o, hours=(1, 2, 3, 6)):
    s = o['samples']
    out = {}
    for th in hours:
        k = s['t_s'].index(th*3600.0)
        out[f'{th}h'] = dict(b_m=s['b_m'][k], station_m=s['station_m'][k], F_N=s['F_N'][k])
    return out


def _maxdiff(o1, o2):
    s1, s2 = o1['samples'], o2['samples']
    return {f'max_abs_diff_{k}': float(np.max(np.abs(np.array(s1[k])-np.array(s2[k]))))
            for k in ('b_m', 'station_m', 'F_N')}


def build_report(res, ncoarse, nfine, extra=()):
    """Assemble the json document from run() results res[n]."""
    sf = res[nfine]['samples']
    agree = _maxdiff(res[nfine], res[ncoarse])
    agree.update(max_abs_b_m=float(np.max(np.abs(sf['b_m']))),
                 max_abs_station_m=float(np.max(np.abs(sf['station_m']))),
                 k_b_diff=res[nfine]['k_b']-res[ncoarse]['k_b'],
                 note=f'fine ({nfine}+{nfine}) minus coarse ({ncoarse}+{ncoarse}) over the 37 '
                      'samples; quoted as the accuracy of the fine-mesh values')
    conv = {}
    for n in sorted(set(extra) | {ncoarse, nfine}):
        o = res[n]
        conv[str(n)] = dict(k_b=o['k_b'], values=_at_hours(o), wall_s=o['wall_s'],
                            nfev=o['nfev'],
                            energy_rel_mismatch=o['energy']['max_rel_mismatch_vs_drive_work'])
        if n != nfine:
            conv[str(n)]['vs_fine'] = _maxdiff(o, res[nfine])
    return dict(
        description='Independent cubic-Hermite FE reference: climber transit 0->3000 km '
                    '(500 km/h, 600 s ramps) on a tapered ribbon with an actively controlled '
                    'anchor F = -T_ref(s_c) - kappa b - C bdot; exact nonlinear gravity. '
                    'station_m = U(L01,t) (absolute, includes b) minus the climber-free static U(L01).',
        params=P, mesh=dict(fine=f'{nfine}+{nfine} cubic Hermite elements',
                            coarse=f'{ncoarse}+{ncoarse} cubic Hermite elements',
                            gauss_points_per_element=12, slope_scaling_m=ELL),
        k_b=res[nfine]['k_b'], Z0=float(Z0), C=float(C), kappa=res[nfine]['kappa'],
        k_b_anchor_eigen_expected=0.0672713,
        T_ref_method='reaction -dV/db of the nonlinear static equilibrium (b=0, climber parked at '
                     's_c) = net outward force on ribbon+station+counterweight+climber (same FE '
                     'discretisation); tabulated every 5 km (FE nodes added) with its exact '
                     'derivative, piecewise cubic Hermite interpolation',
        climber_schedule=dict(t_acc_end=t1, t_decel_start=t2, t_arrive=t3,
                              s_at_6h_m=climber(6*3600.0)[0]),
        values_at_hours=_at_hours(res[nfine]),
        mesh_agreement=agree, convergence_study=conv,
        results=res[nfine], results_coarse=res[ncoarse])


if __name__ == '__main__':
    # usage: python controlled_transit_hermite.py [ncoarse=20] [--extra n1,n2,...]
    args = sys.argv[1:]
    extra = []
    if '--extra' in args:
        j = args.index('--extra')
        extra = [int(x) for x in args[j+1].split(',')]
        args = args[:j] + args[j+2:]
    ncoarse = int(args[0]) if args else 20
    nfine = 2*ncoarse
    res = {}
    for n in [ncoarse, nfine] + [x for x in extra if x not in (ncoarse, nfine)]:
        res[n] = run(n)
        o = res[n]
        print(n, 'k_b', o['k_b'], 'kb_fd', o['k_b_fd_nonlinear'], 'wall', o['wall_s'],
              'E', o['energy'], flush=True)
        for k, v in _at_hours(o).items():
            print(f"  {k}: b={v['b_m']:.6f} station={v['station_m']:.4f} F={v['F_N']:.3f}")
    doc = build_report(res, ncoarse, nfine, extra)
    print('agreement', doc['mesh_agreement'])
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'controlled_transit_hermite.json')
    with open(path, 'w') as f:
        json.dump(doc, f, indent=1)
    print('wrote', path)
