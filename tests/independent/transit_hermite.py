"""
Independent check: longitudinal motion of a tapered space-elevator ribbon with a
climber moving along it with a PRESCRIBED material coordinate s_c(t).

Derivation
----------
Material coordinate s (unstretched), reference radius r(s) = R + a s, a = 1+eps0,
radial displacement u(s,t).  Strain = d(r+u)/ds - 1 = eps0 + u_s.
Discretisation: cubic Hermite finite elements, u(s,t) = N(s).q(t), dofs per node
(u, l*u_s) with l = 1e6 m a scaling length.  u_s is C0-continuous at every node
EXCEPT at the station node, which carries two slope dofs (left/right) so that the
tension may jump there (point mass).  u(0)=0 is removed.  The climber stays in
[s0, s1] below the station, so the climber only ever sees C1 interpolation:
u_s(s_c) is continuous in time; u_ss jumps at node crossings (finite jump only,
no impulse).  [The physical kink of u under the climber is approximated in the
weak sense; converges with h.]

Climber radius r_c = r(s_c) + N(s_c).q,
  rdot_c = N.qdot + (a + N'.q) sdot,
  rddot_c = N.qddot + 2 N'.qdot sdot + N''.q sdot^2 + (a + N'.q) sddot.
T_c = 1/2 m_c rdot_c^2,  V_c = m_c phi(r_c),  phi(r) = -mu/r - Omega^2 r^2/2,
g(r) := phi'(r) = mu/r^2 - Omega^2 r (effective outward-negative gravity).
Lagrange with s_c(t) prescribed (q only):
  d/dt dT_c/dqdot - dT_c/dq = m_c N [rddot_c] (the N' sdot rdot_c terms cancel).
Hence
  [M0 + m_c N N^T] qddot = -dV_rib/dq - m_c N [2 N'.qdot sdot + N''.q sdot^2
                                             + (a+N'.q) sddot + g(r_c)],
  M0 = int lambda N N^T ds + m_s e_s e_s^T + m_cw e_L e_L^T  (consistent mass),
  dV_rib/dq = int lambda g(r+u) N ds + int EA (eps0+u_s) N' ds
              + m_s g(r_s+u_s) e_s + m_cw g(r_L+u_L) e_L.
Constraint (drive) force conjugate to s_c:
  Lam = d/dt dL/dsdot - dL/ds = m_c (a + u_s(s_c)) (rddot_c + g(r_c)),
and the Jacobi energy E = T + V (climber included) satisfies dE/dt = Lam sdot;
the drive work W = int Lam sdot dt is integrated as an extra ODE state.
Static equilibrium at u = 0 without climber: lambda g(r) = sigma A F' = (sigma A)'
so int [lambda g N + sigma A N'] = [sigma A N]_0^L0 which is cancelled by
m_cw g(R+L) = -sigma A(L0) (by the definition of m_cw); checked numerically.
Energies are evaluated as differences from the u=0 state (constant removed) to
avoid cancellation.
"""
import json, sys, time
import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh, cho_factor, cho_solve

R = 6378e3; mu = 398600.44e9; Om = 2*np.pi/86400; RG = (mu/Om**2)**(1/3)
E = 1000e9; eps0 = 0.035; sig = E*eps0; h = 2750e3; g0 = mu/R**2
gam = sig/(g0*h); Am = 10e-6; a = 1+eps0
L01 = (RG-R)/a; L = 100000e3; L0 = L/a; L02 = L0-L01
ms = 200e3; mc = 10000.0
s0 = 20000e3; s1 = 30000e3; vcl = 200/3.6; tacc = 600.0
ELL = 1e6  # slope-dof scaling length

def rr(s): return R + a*s
def F(s):
    r = rr(s)
    return R**2/(h*RG*a)*(1.5 - RG/r - r**2/(2*RG**2))
def Aof(s): return Am*np.exp(F(s))
def gfun(r): return mu/r**2 - Om**2*r
def dgfun(r): return -2*mu/r**3 - Om**2
def phi(r): return -mu/r - Om**2*r**2/2
mcw = gam*Am*h*np.exp(F(L0))/((R/RG)**2*((R+L)/RG - (RG/(R+L))**2))

# ---------------- prescribed climber motion ----------------
acc = vcl/tacc
dacc = 0.5*acc*tacc**2
tcr = (s1-s0-2*dacc)/vcl           # cruise duration
t1, t2, t3 = tacc, tacc+tcr, 2*tacc+tcr
def climber(t):
    if t <= 0: return s0, 0.0, 0.0
    if t <= t1: return s0+0.5*acc*t**2, acc*t, acc
    if t <= t2: return s0+dacc+vcl*(t-t1), vcl, 0.0
    if t <= t3:
        tau = t-t2; return s0+dacc+vcl*tcr+vcl*tau-0.5*acc*tau**2, vcl-acc*tau, -acc
    return s1, 0.0, 0.0

def herm(xi, le):
    """Hermite shape fns (u, scaled slope dofs) and derivatives w.r.t. s."""
    c = le/ELL
    N = np.array([1-3*xi**2+2*xi**3, c*(xi-2*xi**2+xi**3), 3*xi**2-2*xi**3, c*(-xi**2+xi**3)])
    dN = np.array([(-6*xi+6*xi**2)/le, c*(1-4*xi+3*xi**2)/le, (6*xi-6*xi**2)/le, c*(-2*xi+3*xi**2)/le])
    ddN = np.array([(-6+12*xi)/le**2, c*(-4+6*xi)/le**2, (6-12*xi)/le**2, c*(-2+6*xi)/le**2])
    return N, dN, ddN

class Model:
    def __init__(self, n, ng=12):
        self.n = n
        nodes = np.concatenate([np.linspace(0, L01, n+1), np.linspace(L01, L0, n+1)[1:]])
        self.nodes = nodes; Nn = len(nodes); ist = n
        cnt = 0; ui = []; sl = []; sr = []
        for k in range(Nn):
            if k == 0: ui.append(-1)
            else: ui.append(cnt); cnt += 1
            sl.append(cnt); sr.append(cnt); cnt += 1
            if k == ist: sr[-1] = cnt; cnt += 1
        self.ndof = nd = cnt
        self.ui = ui; self.i_st = ui[ist]; self.i_end = ui[-1]
        self.edofs = [[ui[k], sr[k], ui[k+1], sl[k+1]] for k in range(Nn-1)]
        xg, wg = np.polynomial.legendre.leggauss(ng); xg = 0.5*(xg+1); wg = 0.5*wg
        nel = Nn-1; nG = nel*ng
        B0 = np.zeros((nG, nd)); B1 = np.zeros((nG, nd)); W = np.zeros(nG); S = np.zeros(nG)
        for e in range(nel):
            sa, sb = nodes[e], nodes[e+1]; le = sb-sa
            N, dN, _ = herm(xg, le)
            rows = slice(e*ng, (e+1)*ng)
            S[rows] = sa+le*xg; W[rows] = wg*le
            for j, d in enumerate(self.edofs[e]):
                if d >= 0:
                    B0[rows, d] += N[j]; B1[rows, d] += dN[j]
        self.B0, self.B1, self.W, self.S = B0, B1, W, S
        self.rG = rr(S); self.lam = gam*Aof(S); self.EA = E*Aof(S)
        wl = W*self.lam; we = W*self.EA
        self.wl, self.we = wl, we
        self.M0 = B0.T @ (wl[:, None]*B0)
        self.M0[self.i_st, self.i_st] += ms; self.M0[self.i_end, self.i_end] += mcw
        self.KE = B1.T @ (we[:, None]*B1)
        self.f0 = B1.T @ (we*eps0)
        self.rs, self.rL = rr(L01), rr(L0)
        self.cho = cho_factor(self.M0)

    def shape_at(self, s):
        e = int(np.clip(np.searchsorted(self.nodes, s, side='right')-1, 0, len(self.nodes)-2))
        sa = self.nodes[e]; le = self.nodes[e+1]-sa
        N, dN, ddN = herm((s-sa)/le, le)
        d = np.array(self.edofs[e]); m = d >= 0
        return d[m], N[m], dN[m], ddN[m]

    def fint(self, q):
        """dV_ribbon/dq (ribbon + station + counterweight)"""
        u = self.B0 @ q
        f = self.KE @ q + self.f0 + self.B0.T @ (self.wl*gfun(self.rG+u))
        f[self.i_st] += ms*gfun(self.rs+q[self.i_st])
        f[self.i_end] += mcw*gfun(self.rL+q[self.i_end])
        return f

    def kint(self, q):
        u = self.B0 @ q
        K = self.KE + self.B0.T @ ((self.wl*dgfun(self.rG+u))[:, None]*self.B0)
        K[self.i_st, self.i_st] += ms*dgfun(self.rs+q[self.i_st])
        K[self.i_end, self.i_end] += mcw*dgfun(self.rL+q[self.i_end])
        return K

    def static(self, sc, with_climber=True):
        q = np.zeros(self.ndof)
        d, N, _, _ = self.shape_at(sc)
        for it in range(50):
            Rv = self.fint(q); K = self.kint(q)
            if with_climber:
                rc = rr(sc)+N @ q[d]
                Rv[d] += mc*gfun(rc)*N
                K[np.ix_(d, d)] += mc*dgfun(rc)*np.outer(N, N)
            dq = -np.linalg.solve(K, Rv); q += dq
            if np.max(np.abs(dq)) < 1e-12*max(1.0, np.max(np.abs(q))): break
        return q, K

    def rhs(self, t, y):
        nd = self.ndof; q = y[:nd]; v = y[nd:2*nd]
        sc, sd, sdd = climber(t)
        d, N, dN, ddN = self.shape_at(sc)
        us = dN @ q[d]
        rc = rr(sc) + N @ q[d]
        extra = 2*(dN @ v[d])*sd + (ddN @ q[d])*sd**2 + (a+us)*sdd
        b = -self.fint(q)
        b[d] -= mc*N*(extra + gfun(rc))
        # Sherman-Morrison: (M0 + mc n n^T)^-1 b
        x = cho_solve(self.cho, b)
        nf = np.zeros(nd); nf[d] = N
        z = cho_solve(self.cho, nf)
        acc_ = x - z*(mc*(nf @ x))/(1+mc*(nf @ z))
        rdd = N @ acc_[d] + extra
        Lam = mc*(a+us)*(rdd + gfun(rc))
        return np.concatenate([v, acc_, [Lam*sd]])

    def energy(self, t, y):
        nd = self.ndof; q = y[:nd]; v = y[nd:2*nd]
        sc, sd, _ = climber(t)
        d, N, dN, _ = self.shape_at(sc)
        rdc = N @ v[d] + (a + dN @ q[d])*sd
        rc = rr(sc) + N @ q[d]
        T = 0.5*v @ (self.M0 @ v) + 0.5*mc*rdc**2
        u = self.B0 @ q; us = self.B1 @ q; r = self.rG
        dVg = np.sum(self.wl*(mu*u/(r*(r+u)) - Om**2*(2*r*u+u**2)/2))
        dVe = np.sum(self.we*(eps0*us + 0.5*us**2))
        dVp = ms*(phi(self.rs+q[self.i_st])-phi(self.rs)) + mcw*(phi(self.rL+q[self.i_end])-phi(self.rL))
        return T + dVg + dVe + dVp + mc*phi(rc)

def run(n, tend=12*3600.0):
    m = Model(n); nd = m.ndof; out = {}
    # check u=0 equilibrium (no climber)
    f_0 = m.fint(np.zeros(nd))
    out['eq_residual_rel'] = float(np.max(np.abs(f_0))/np.max(np.abs(m.f0)))
    qs0, K0 = m.static(s0); qs1, _ = m.static(s1)
    out['static_station_u_s0'] = float(qs0[m.i_st]); out['static_station_u_s1'] = float(qs1[m.i_st])
    d, N, _, _ = m.shape_at(s0)
    Mc = m.M0.copy(); Mc[np.ix_(d, d)] += mc*np.outer(N, N)
    w2 = eigh(K0, Mc, eigvals_only=True)
    out['periods_h'] = [float(2*np.pi/np.sqrt(x)/3600) for x in w2[:3]]
    y0 = np.concatenate([qs0, np.zeros(nd), [0.0]])
    teval = np.arange(0, tend+1, 600.0)
    breaks = [0.0] + [tb for tb in (t1, t2, t3) if tb < tend] + [tend]
    atol = np.concatenate([np.full(nd, 1e-7), np.full(nd, 1e-10), [1e-3]])
    Ys = []; Ts = []; y = y0; t0 = time.time(); nfev = 0
    for ta, tb in zip(breaks[:-1], breaks[1:]):
        te = teval[(teval >= ta) & (teval < tb)]
        sol = solve_ivp(m.rhs, (ta, tb), y, method='DOP853', rtol=1e-10, atol=atol, dense_output=True)
        assert sol.success, sol.message
        nfev += sol.nfev
        if tb >= tend: te = np.append(te, tend)
        Ts.append(te); Ys.append(sol.sol(te)); y = sol.y[:, -1]   # y at tb (integration end)
    T = np.concatenate(Ts); Y = np.concatenate(Ys, axis=1)
    out['cpu_s'] = time.time()-t0; out['nfev'] = int(nfev)
    st = Y[m.i_st]; cw = Y[m.i_end]
    cu = np.array([m.shape_at(climber(t)[0])[1] @ Y[m.shape_at(climber(t)[0])[0], k] for k, t in enumerate(T)])
    En = np.array([m.energy(t, Y[:, k]) for k, t in enumerate(T)])
    Wk = Y[-1]
    out['energy_mismatch_rel'] = float(np.max(np.abs((En-En[0]) - Wk))/np.max(np.abs(Wk)))
    out['max_abs_work_J'] = float(np.max(np.abs(Wk)))
    for th in (3, 6, 9, 12):
        out[f'station_u_{th}h'] = float(st[np.argmin(np.abs(T-th*3600))])
    out['station_u_min'] = float(st.min()); out['station_u_max'] = float(st.max())
    out['ndof'] = nd
    return out, T, st, cu, cw

if __name__ == '__main__':
    n1 = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    res = {}; series = {}
    for n in (n1, 2*n1):
        o, T, st, cu, cw = run(n); res[n] = o; series[n] = (T, st, cu, cw)
        print(n, json.dumps(o), flush=True)
    fine = 2*n1
    T, st, cu, cw = series[fine]
    np.savetxt('/tmp/indep2/reference.csv', np.column_stack([T/3600, st, cu, cw]), delimiter=',',
               header='t_h,station_u_m,climber_u_m,counterweight_u_m', comments='', fmt='%.10g')
    Tc, stc, cuc, cwc = series[n1]
    summ = dict(m_cw=mcw, L01=L01, L02=L02, R_G=RG, gamma=gam,
                climber_schedule=dict(t_acc_end=t1, t_cruise_end=t2, t_arrive=t3, note='arrives after 12 h'),
                mesh=dict(coarse=f'{n1}+{n1} cubic Hermite elements', fine=f'{fine}+{fine}',
                          ndof_coarse=res[n1]['ndof'], ndof_fine=res[fine]['ndof']),
                results_fine=res[fine], results_coarse=res[n1],
                mesh_doubling_change={k: (np.array(res[fine][k])-np.array(res[n1][k])).tolist()
                                      for k in res[fine] if k not in ('cpu_s', 'nfev', 'ndof')},
                timeseries_max_change=dict(station=float(np.max(np.abs(st-stc))),
                                           climber=float(np.max(np.abs(cu-cuc))),
                                           counterweight=float(np.max(np.abs(cw-cwc)))))
    json.dump(summ, open('/tmp/indep2/summary.json', 'w'), indent=1)
    print(json.dumps(summ, indent=1))
