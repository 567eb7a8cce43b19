"""Written by an independent checker without access to sepipe's code (its output: j2_continuum.log); tests/test_forces.py
compares sepipe with its converged numbers.

Independent check: space-elevator ribbon with J2, static equilibrium + longitudinal modes.
Method A: two-domain Chebyshev collocation (Newton for statics, generalized eigenproblem for modes).
Method B: shooting with solve_ivp (DOP853) on the deviation form (statics) and on the
          linearised ODE with station/counterweight jump conditions (modes), brentq roots.
SI units throughout.
"""
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.linalg import eig
import sys

# ---------------- constants ----------------
R = 6378e3
mu = 398600.44e9
Om = 2 * np.pi / 86400.0
RG = (mu / Om**2) ** (1 / 3)
g = mu / R**2
h = 2750e3
Am = 10e-6
E = 1000e9
eps0 = 0.035
sig = E * eps0
gam = sig / (g * h)
J2 = 1.08262668e-3
Re = 6378.1363e3
L = 100000e3
L0 = L / (1 + eps0)
L01 = (RG - R) / (1 + eps0)
L02 = L0 - L01
ms = 200e3
cF = R**2 / (h * RG * (1 + eps0))


def r0(s):
    return R + (1 + eps0) * s


def F(s):
    r = r0(s)
    return cF * (1.5 - RG / r - r**2 / (2 * RG**2))


def A(s):
    return Am * np.exp(F(s))


def rho(s):
    return gam * A(s)


mc = gam * Am * h * np.exp(F(L0)) / ((R / RG) ** 2 * ((R + L) / RG - (RG / (R + L)) ** 2))


def f(r, j2):
    return Om**2 * r - mu / r**2 - j2 * 1.5 * J2 * mu * Re**2 / r**4


def fp(r, j2):
    return Om**2 + 2 * mu / r**3 + j2 * 6 * J2 * mu * Re**2 / r**5


# ---------------- reference residual check ----------------
def ref_check():
    s = np.linspace(1e3, L0 - 1e3, 20001)
    T0 = sig * A(s)
    # analytic derivative dT0/ds = sig*A*F'
    r = r0(s)
    dF = cF * (1 + eps0) * (RG / r**2 - r / RG**2)
    res = sig * A(s) * dF + rho(s) * f(r, 0)
    scale = np.abs(sig * A(s) * dF).max()
    # also a numerical derivative
    dT_num = np.gradient(T0, s)
    res_num = dT_num + rho(s) * f(r, 0)
    st = ms * f(r0(L01), 0)
    cw = -sig * A(L0) + mc * f(r0(L0), 0)
    return dict(max_rel_distributed=np.abs(res).max() / scale,
                max_rel_distributed_numdiff=np.abs(res_num[1:-1]).max() / scale,
                station_force_N=st, cw_residual_N=cw, T_cw_N=sig * A(L0))


# ---------------- Chebyshev collocation ----------------
def cheb(N):
    x = np.cos(np.pi * np.arange(N + 1) / N)
    c = np.hstack([2, np.ones(N - 1), 2]) * (-1) ** np.arange(N + 1)
    X = np.tile(x, (N + 1, 1)).T
    dX = X - X.T
    D = np.outer(c, 1 / c) / (dX + np.eye(N + 1))
    D = D - np.diag(D.sum(axis=1))
    # ascending order
    return x[::-1], D[::-1, ::-1]


class Cheb:
    def __init__(self, N1, N2):
        x1, D1 = cheb(N1)
        x2, D2 = cheb(N2)
        s1 = L01 * (x1 + 1) / 2
        s2 = L01 + L02 * (x2 + 1) / 2
        D1 = D1 * 2 / L01
        D2 = D2 * 2 / L02
        n = N1 + N2 + 1  # global nodes, shared station node index N1
        self.s = np.hstack([s1, s2[1:]])
        self.N1, self.N2, self.n = N1, N2, n
        # global derivative matrices for each segment (rows for that segment's nodes)
        G1 = np.zeros((N1 + 1, n)); G1[:, :N1 + 1] = D1
        G2 = np.zeros((N2 + 1, n)); G2[:, N1:] = D2
        self.G1, self.G2 = G1, G2
        self.A1, self.A2 = A(s1), A(s2)
        self.s1, self.s2 = s1, s2
        self.D1, self.D2 = D1, D2
        # flux operator P = E A u' per segment
        self.P1 = E * self.A1[:, None] * G1
        self.P2 = E * self.A2[:, None] * G2
        # (E A u')' per segment
        self.K1 = D1 @ self.P1
        self.K2 = D2 @ self.P2

    def static(self, j2, tol=1e-12, itmax=30):
        n, N1 = self.n, self.N1
        s = self.s
        u = np.zeros(n)
        f0 = f(r0(s), 0)
        rh = rho(s)
        for it in range(itmax):
            Rv = np.zeros(n)
            J = np.zeros((n, n))
            r = r0(s) + u
            df = f(r, j2) - f0
            dfp = fp(r, j2)
            # interior seg1 nodes 1..N1-1
            i1 = np.arange(1, N1)
            Rv[i1] = (self.K1 @ u)[i1] + rh[i1] * df[i1]
            J[i1] = self.K1[i1]
            J[i1, i1] += rh[i1] * dfp[i1]
            # interior seg2 nodes: local 1..N2-1 -> global N1+1..n-2
            i2l = np.arange(1, self.N2)
            i2 = N1 + i2l
            Rv[i2] = (self.K2 @ u)[i2l] + rh[i2] * df[i2]
            J[i2] = self.K2[i2l]
            J[i2, i2] += rh[i2] * dfp[i2]
            # anchor
            Rv[0] = u[0]; J[0, 0] = 1
            # station: P2(0) - P1(end) + ms df
            Rv[N1] = self.P2[0] @ u - self.P1[-1] @ u + ms * df[N1]
            J[N1] = self.P2[0] - self.P1[-1]
            J[N1, N1] += ms * dfp[N1]
            # counterweight: -P2(end) + mc df
            Rv[-1] = -self.P2[-1] @ u + mc * df[-1]
            J[-1] = -self.P2[-1]
            J[-1, -1] += mc * dfp[-1]
            du = np.linalg.solve(J, -Rv)
            u = u + du
            if np.abs(du).max() < tol * max(1.0, np.abs(u).max()):
                break
        self.u = u
        dT0 = self.P1[0] @ u  # E A(0) u'(0)
        return dict(u_st=u[N1], u_cw=u[-1], dT0=dT0, iters=it + 1)

    def modes(self, u, j2, k=3):
        n, N1 = self.n, self.N1
        s = self.s
        r = r0(s) + u
        dfp = fp(r, j2)
        rh = rho(s)
        K = np.zeros((n, n)); M = np.zeros(n)
        i1 = np.arange(1, N1)
        K[i1] = -self.K1[i1]; K[i1, i1] -= rh[i1] * dfp[i1]; M[i1] = rh[i1]
        i2l = np.arange(1, self.N2); i2 = N1 + i2l
        K[i2] = -self.K2[i2l]; K[i2, i2] -= rh[i2] * dfp[i2]; M[i2] = rh[i2]
        K[N1] = -(self.P2[0] - self.P1[-1]); K[N1, N1] -= ms * dfp[N1]; M[N1] = ms
        K[-1] = self.P2[-1]; K[-1, -1] -= mc * dfp[-1]; M[-1] = mc
        # drop anchor dof (u=0)
        Kr = K[1:, 1:] / M[1:, None]
        w2 = np.linalg.eigvals(Kr)
        w2 = np.sort(w2.real[np.abs(w2.imag) < 1e-6 * np.abs(w2.real) + 1e-30])
        w2 = w2[w2 > 0]
        return 2 * np.pi / np.sqrt(w2[:k]) / 3600.0


# ---------------- Shooting ----------------
def EA(s):
    return E * A(s)


def shoot_static(tau0, j2, rtol):
    # deviation form: y=[u, tau], tau = T - sig*A
    def rhs(s, y):
        r = r0(s)
        return [y[1] / EA(s), -rho(s) * (f(r + y[0], j2) - f(r, 0))]
    kw = dict(method='DOP853', rtol=rtol, atol=1e-30)
    a = solve_ivp(rhs, (0, L01), [0.0, tau0], **kw)
    u, t = a.y[:, -1]
    t = t - ms * (f(r0(L01) + u, j2) - f(r0(L01), 0))
    b = solve_ivp(rhs, (L01, L0), [u, t], **kw)
    u2, t2 = b.y[:, -1]
    res = -t2 + mc * (f(r0(L0) + u2, j2) - f(r0(L0), 0))
    return res, u, u2


def static_shoot(j2, rtol):
    g_ = lambda t: shoot_static(t, j2, rtol)[0]
    # residual is (nearly) affine in tau0: secant then brentq polish
    a, b = -2000.0, 2000.0
    t = brentq(g_, a, b, xtol=1e-12, rtol=1e-15)
    _, us, uc = shoot_static(t, j2, rtol)
    return dict(u_st=us, u_cw=uc, dT0=t)


def shoot_modes(j2, tau0, rtol, nmodes=3):
    # integrates static (deviation form) and perturbation together
    def rhs(s, y, w2):
        r = r0(s)
        ea = EA(s); rh = rho(s)
        rr = r + y[0]
        return [y[1] / ea, -rh * (f(rr, j2) - f(r, 0)),
                y[3] / ea, -rh * (w2 + fp(rr, j2)) * y[2]]
    kw = dict(method='DOP853', rtol=rtol, atol=1e-30)

    def resid(w2):
        a = solve_ivp(rhs, (0, L01), [0.0, tau0, 0.0, 1.0], args=(w2,), **kw)
        u, t, v, q = a.y[:, -1]
        rr = r0(L01) + u
        t = t - ms * (f(rr, j2) - f(r0(L01), 0))
        q = q - ms * (w2 + fp(rr, j2)) * v
        b = solve_ivp(rhs, (L01, L0), [u, t, v, q], args=(w2,), **kw)
        u, t, v, q = b.y[:, -1]
        rr = r0(L0) + u
        return -q + mc * (w2 + fp(rr, j2)) * v

    return resid


def periods_shoot(j2, tau0, rtol, guesses_h):
    resid = shoot_modes(j2, tau0, rtol)
    out = []
    for Tg in guesses_h:
        w = 2 * np.pi / (Tg * 3600)
        a, b = (w * 0.995) ** 2, (w * 1.005) ** 2
        ra, rb = resid(a), resid(b)
        k = 0
        while ra * rb > 0 and k < 10:
            a *= 0.99; b *= 1.01; ra, rb = resid(a), resid(b); k += 1
        w2 = brentq(resid, a, b, xtol=1e-25, rtol=1e-15)
        out.append(2 * np.pi / np.sqrt(w2) / 3600)
    return np.array(out)


def geo_closed():
    r = RG
    for _ in range(50):
        F_ = Om**2 * r - mu / r**2 - 1.5 * J2 * mu * Re**2 / r**4
        dF_ = Om**2 + 2 * mu / r**3 + 6 * J2 * mu * Re**2 / r**5
        r -= F_ / dF_
    return r - RG


if __name__ == '__main__':
    np.set_printoptions(precision=10)
    print('RG=%.6f m  L01=%.6f m  L0=%.6f m  mc=%.6f kg  gamma=%.6f  A(0)=%.6e' % (RG, L01, L0, mc, gam, A(0)))
    print('reference check:', ref_check())
    print('GEO closed form r_J2 - RG = %.9f m' % geo_closed())
    print('\n=== Chebyshev collocation ===')
    cheb_res = {}
    for N in [int(x) for x in (sys.argv[1:] or [20, 40, 80, 160])]:
        N1, N2 = N, int(round(N * 1.5))
        C = Cheb(N1, N2)
        st = C.static(1)
        u_eq = C.u.copy()
        P0 = C.modes(np.zeros(C.n), 0)
        P1 = C.modes(u_eq, 1)
        cheb_res[N] = (st, P0, P1)
        print('N1=%d N2=%d: u_st=%.9f u_cw=%.9f dT0=%.9f N (it %d)' % (N1, N2, st['u_st'], st['u_cw'], st['dT0'], st['iters']))
        print('   T_noJ2 (h) =', ' '.join('%.12f' % x for x in P0))
        print('   T_J2   (h) =', ' '.join('%.12f' % x for x in P1))
        print('   diff   (s) =', ' '.join('%.8f' % x for x in (P1 - P0) * 3600))
    print('\n=== Shooting (DOP853) ===')
    Nlast = max(cheb_res)
    guesses = cheb_res[Nlast][1]
    for rtol in [1e-8, 1e-10, 1e-12]:
        st = static_shoot(1, rtol)
        P0 = periods_shoot(0, 0.0, rtol, guesses)
        P1 = periods_shoot(1, st['dT0'], rtol, cheb_res[Nlast][2])
        print('rtol=%g: u_st=%.9f u_cw=%.9f dT0=%.9f N' % (rtol, st['u_st'], st['u_cw'], st['dT0']))
        print('   T_noJ2 (h) =', ' '.join('%.12f' % x for x in P0))
        print('   T_J2   (h) =', ' '.join('%.12f' % x for x in P1))
        print('   diff   (s) =', ' '.join('%.8f' % x for x in (P1 - P0) * 3600))
