#!/usr/bin/env python3
# Written by an independent checker without access to sepipe's code (its output: srp_static_exact.log);
# tests/test_solar_pressure.py compares sepipe's static deflection under sunlight with its converged numbers.
"""
Copy of srp_static.py with the EXACT sunlight geometry per element (non-uniform load).

Independent static solver: radial deflection of the tapered space-elevator ribbon
(anchor + tapered ribbon + GEO station + counterweight) under a sunlight-pressure load.  Written without the project's code; the ribbon model and
constants are those of /work/indep/tide_frequency.py (the static part is adapted).

Linear problem about the unloaded equilibrium (u measured from it; the 4.5e-9
imbalance of the reference state is NOT included):
    (E A u')' + mu_l f'(r) u + q = 0,     f'(r) = Omega^2 + 2 mu / r^3,  r = R + (1+eps0) s
    u(0) = 0
    station s = L01:  [E A u']_{L01-}^{L01+} + m_s f'(r_s) u(L01) = 0      (no SRP on the masses)
    tip     s = L0 :  -E A u'(L0) + m_c f'(r_c) u(L0) = 0
u > 0 outward.

Load (flat plate, Montenbruck & Gill eq. 3.75 with a Lambertian diffuse term):
    F/A = -P cos(th) [ (1-rho_s) s_hat + 2 (rho_s cos(th) + rho_d/3) n_hat ]
    frame (e_r, e_t): s_hat = (cos 45, sin 45), face normal n_hat = e_t (flipped so n.s >= 0)
    cos(th) = sin 45 = 1/sqrt2 ; radial component: -P cos(th) (1-rho_s) cos45 = -P/2  (n_hat has no radial part)
    q = w * (-P/2) per unstretched length (w = 1 m, no stretch correction), uniform.  [srp_static.py]

EXACT-GEOMETRY VARIANT (this file):
    rotating frame x radial through the ribbon, y along-track; Sun at S = AU (cos45, sin45, 0),
    AU = 1.495978707e11 m; element at its REFERENCE position (r, 0, 0), r = R + (1+eps0) s.
    (The deflection u moves the element to (r+u, 0, 0); the load changes by (dq/dr) u, a product
     of the load with the (load-proportional) deflection: second order in the load, NEGLECTED.
     |dq/dr / q| ~ sqrt2/AU ~ 1e-11 /m, u ~ 1e3 m -> relative effect ~ 1e-8; its size is evaluated
     below by one fixed-point pass with q evaluated at r+u, reported, and NOT included.)
    d = S - (r,0,0), s_hat = d/|d|, P = (1361/c)(AU/|d|)^2, n_hat = (0,1,0) flipped so n.s >= 0,
    F/A = -P cos(th)[(1-rho_s) s_hat + 2(rho_s cos th + rho_d/3) n_hat], q(s) = w F_x(s).
    Point masses carry no load (as in srp_static.py).

Method A: continuous Galerkin FEM, Lagrange P=3 (main) and P=1 (+Richardson), station a node.
Method B: shooting, solve_ivp DOP853 (rtol 1e-12) on y=[U, N=E A U'], superposition of a
          particular and a homogeneous solution to satisfy the tip condition.
"""
import math
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp

t_start = time.time()

# ---------------------------------------------------------------- parameters (as tide_frequency.py)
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
CF = R**2 / (H * RG * (1.0 + EPS0))

# ---------------------------------------------------------------- sunlight load
C_LIGHT = 299792458.0
S_FLUX = 1361.0                 # W/m^2 at 1 AU
P_SRP = S_FLUX / C_LIGHT        # N/m^2
WIDTH = 1.0                     # m
RHO_S = 0.0
RHO_D = 0.1
SUN_ANGLE = math.radians(45.0)  # from radial (outward) toward along-track
AU = 1.495978707e11             # m
SUN_POS = AU * np.array([math.cos(SUN_ANGLE), math.sin(SUN_ANGLE), 0.0])
LOAD_MODE = 'exact'             # 'exact' or 'uniform' (regression check against srp_static.py)


def srp_force_per_area():
    """return (F_r, F_t) per unit area in the rotating (radial, along-track) frame."""
    s_hat = np.array([math.cos(SUN_ANGLE), math.sin(SUN_ANGLE)])
    n_hat = np.array([0.0, 1.0])                 # face normal along-track
    c = float(n_hat @ s_hat)
    if c < 0:
        n_hat, c = -n_hat, -c
    F = -P_SRP * c * ((1.0 - RHO_S) * s_hat + 2.0 * (RHO_S * c + RHO_D / 3.0) * n_hat)
    return F, c


F_AREA, COS_TH = srp_force_per_area()
Q = WIDTH * F_AREA[0]           # N/m, radial, positive outward (uniform)
Q_T = WIDTH * F_AREA[1]         # along-track part (not used: radial model)


def srp_exact_force_per_area(r):
    """exact geometry: element at (r,0,0) (array r), Sun at SUN_POS. returns (Fx, Fy, Fz, cos_th, P)."""
    r = np.asarray(r, dtype=float)
    dx = SUN_POS[0] - r
    dy = np.full_like(r, SUN_POS[1])
    dz = np.full_like(r, SUN_POS[2])
    dn = np.sqrt(dx * dx + dy * dy + dz * dz)
    sx, sy, sz = dx / dn, dy / dn, dz / dn
    P = P_SRP * (AU / dn)**2
    # face normal (0,1,0), flipped so that cos(theta) = n.s >= 0
    sign = np.where(sy >= 0.0, 1.0, -1.0)
    nx, ny, nz = 0.0 * r, sign, 0.0 * r
    c = nx * sx + ny * sy + nz * sz
    k = 2.0 * (RHO_S * c + RHO_D / 3.0)
    Fx = -P * c * ((1.0 - RHO_S) * sx + k * nx)
    Fy = -P * c * ((1.0 - RHO_S) * sy + k * ny)
    Fz = -P * c * ((1.0 - RHO_S) * sz + k * nz)
    return Fx, Fy, Fz, c, P


UFIELD = None                   # optional callable s -> u(s) (only for the 2nd-order estimate)


def qload(s):
    """radial load per unstretched length (N/m), positive outward, at reference position of s."""
    s = np.asarray(s, dtype=float)
    if LOAD_MODE == 'uniform':
        return Q + 0.0 * s
    r = R + (1.0 + EPS0) * s
    if UFIELD is not None:
        r = r + UFIELD(s)
    return WIDTH * srp_exact_force_per_area(r)[0]


def rref(s):
    return R + (1.0 + EPS0) * s


def area(s):
    r = rref(s)
    return AM * np.exp(CF * (1.5 - RG / r - r**2 / (2.0 * RG**2)))


def mul(s):
    return GAMMA * area(s)


def fprime(r):
    return OMEGA**2 + 2.0 * MU / r**3


def log(*a):
    print(*a)
    sys.stdout.flush()


# ---------------------------------------------------------------- FEM
def lobatto_nodes(p):
    if p == 1:
        return np.array([-1.0, 1.0])
    if p == 3:
        return np.array([-1.0, -1.0 / math.sqrt(5.0), 1.0 / math.sqrt(5.0), 1.0])
    raise ValueError


def shape_tables(p, xq):
    xn = lobatto_nodes(p)
    C = np.linalg.inv(np.vander(xn, p + 1, increasing=True))
    Vq = np.vander(xq, p + 1, increasing=True)
    dVq = np.zeros_like(Vq)
    for m in range(1, p + 1):
        dVq[:, m] = m * xq**(m - 1)
    return Vq @ C, dVq @ C


def make_mesh(n1, n2, grade=1.6):
    xi = np.linspace(0.0, 1.0, n1 + 1)
    lower = L01 * xi**grade
    upper = L01 + L02 * np.linspace(0.0, 1.0, n2 + 1)
    return np.concatenate([lower, upper[1:]]), n1


def fem_static(p, n1, n2, nq=None):
    if nq is None:
        nq = p + 7
    xe, istat_el = make_mesh(n1, n2)
    ne = xe.size - 1
    xq, wq = np.polynomial.legendre.leggauss(nq)
    Nq, dNq = shape_tables(p, xq)
    ndof = ne * p + 1
    a = xe[:-1][:, None]
    b = xe[1:][:, None]
    J = 0.5 * (b - a)
    sq = 0.5 * (a + b) + J * xq[None, :]
    wJ = wq[None, :] * J
    Ke = (np.einsum('eq,qi,qj->eij', E * area(sq) * wJ / J**2, dNq, dNq)
          - np.einsum('eq,qi,qj->eij', mul(sq) * fprime(rref(sq)) * wJ, Nq, Nq))
    Fe = np.einsum('eq,qi->ei', qload(sq) * wJ, Nq)
    dofs = np.arange(ne)[:, None] * p + np.arange(p + 1)[None, :]
    I = np.repeat(dofs[:, :, None], p + 1, axis=2).ravel()
    Jx = np.repeat(dofs[:, None, :], p + 1, axis=1).ravel()
    K = sp.coo_matrix((Ke.ravel(), (I, Jx)), shape=(ndof, ndof)).tocsr().tolil()
    F = np.zeros(ndof)
    np.add.at(F, dofs.ravel(), Fe.ravel())
    ist = istat_el * p
    itip = ndof - 1
    K[ist, ist] -= MS * fprime(rref(L01))
    K[itip, itip] -= MC * fprime(rref(L0))
    K = K.tocsr()
    U = np.zeros(ndof)
    U[1:] = spla.spsolve(K[1:, 1:].tocsc(), F[1:])
    # anchor reaction from the full (unreduced) first equation: N(0) = -(K U - F)_0 ... (weak form)
    N0 = -(K[0, :] @ U - F[0])
    N0 = float(np.atleast_1d(N0)[0])
    return U[ist], U[itip], ndof - 1, N0, (xe, p, U)


# ---------------------------------------------------------------- shooting
OPTS = dict(method='DOP853', rtol=1e-12, atol=1e-30)


def rhs(s, y, withload):
    U, Nn = y
    dN = -mul(s) * fprime(rref(s)) * U
    if withload:
        dN -= float(qload(s))
    return [Nn / (E * area(s)), dN]


def run(y0, withload, rtol=1e-12):
    o = dict(OPTS, rtol=rtol)
    s1 = solve_ivp(rhs, (0.0, L01), y0, args=(withload,), **o)
    y = s1.y[:, -1].copy()
    Us = y[0]
    y[1] += -MS * fprime(rref(L01)) * y[0]            # N+ = N- - m_s f' u
    s2 = solve_ivp(rhs, (L01, L0), y, args=(withload,), **o)
    yt = s2.y[:, -1]
    resid = yt[1] - MC * fprime(rref(L0)) * yt[0]     # tip: N(L0) - m_c f' u = 0
    return Us, yt[0], resid


def shoot(rtol=1e-12):
    hs, ht, rh = run([0.0, 1.0], False, rtol)         # homogeneous, N(0) = 1 N
    ps, pt, rp = run([0.0, 0.0], True, rtol)          # particular, N(0) = 0
    c = -rp / rh
    return ps + c * hs, pt + c * ht, c                # c = N(0) = E A u'(0)


# ================================================================ run
def quad_load(fun, n=4000, nq=10):
    """integral of fun(s) over [0, L0] (Gauss-Legendre on the graded mesh)."""
    xe, _ = make_mesh(n, n)
    xq, wq = np.polynomial.legendre.leggauss(nq)
    a, b = xe[:-1][:, None], xe[1:][:, None]
    J = 0.5 * (b - a)
    sq = 0.5 * (a + b) + J * xq[None, :]
    return float(np.sum(wq[None, :] * J * fun(sq)))


def solve_all(tag):
    log(f"--- load mode: {tag} ---")
    log("FEM P=3 (cubic Lagrange), lower ribbon graded s = L01 xi^1.6, upper uniform; station is a node")
    meshes = [(6, 6), (12, 12), (24, 24), (48, 48), (96, 96), (192, 192), (384, 384)]
    res3 = {}
    for (n1, n2) in meshes:
        us, ut, nd, N0, _ = fem_static(3, n1, n2)
        res3[(n1, n2)] = (us, ut, N0)
        log(f"  n1={n1:4d} n2={n2:4d} ndof={nd:6d}  u(L01) = {us:.15e} m   u(L0) = {ut:.15e} m   N(0) = {N0:.9e} N")
    log("  relative change between successive meshes:")
    for i in range(1, len(meshes)):
        a, b = res3[meshes[i - 1]], res3[meshes[i]]
        log(f"    {meshes[i - 1]} -> {meshes[i]}: station {abs(b[0] - a[0]) / abs(b[0]):.3e}"
            f"  counterweight {abs(b[1] - a[1]) / abs(b[1]):.3e}")
    log("FEM P=1 (linear) cross-check, same grading; Richardson h^2 extrapolation of the last two")
    res1 = {}
    m1 = [(500, 500), (1000, 1000), (2000, 2000), (4000, 4000)]
    for (n1, n2) in m1:
        us, ut, nd, N0, _ = fem_static(1, n1, n2)
        res1[(n1, n2)] = (us, ut)
        log(f"  n1={n1:5d} n2={n2:5d} ndof={nd:6d}  u(L01) = {us:.15e} m   u(L0) = {ut:.15e} m")
    a, b = np.array(res1[m1[-2]]), np.array(res1[m1[-1]])
    rich = (4 * b - a) / 3
    log(f"  Richardson:                     u(L01) = {rich[0]:.15e} m   u(L0) = {rich[1]:.15e} m")
    log("Shooting (solve_ivp DOP853, atol 1e-30), superposition of particular + homogeneous")
    sh = {}
    for rt in (1e-10, 1e-12, 1e-13):
        us, ut, N0 = shoot(rt)
        sh[rt] = (us, ut, N0)
        log(f"  rtol={rt:.0e}:  u(L01) = {us:.15e} m   u(L0) = {ut:.15e} m   N(0) = {N0:.9e} N")
    # global force balance of the finest FEM solution
    xe, p, U = fem_static(3, *meshes[-1])[4]
    xq, wq = np.polynomial.legendre.leggauss(10)
    Nq, _ = shape_tables(p, xq)
    aa, bb = xe[:-1][:, None], xe[1:][:, None]
    J = 0.5 * (bb - aa)
    sq = 0.5 * (aa + bb) + J * xq[None, :]
    dofs = np.arange(xe.size - 1)[:, None] * p + np.arange(p + 1)[None, :]
    uq = np.einsum('qi,ei->eq', Nq, U[dofs])
    spring = np.sum(wq[None, :] * J * mul(sq) * fprime(rref(sq)) * uq)
    qint = float(np.sum(wq[None, :] * J * qload(sq)))
    usF, utF, _, N0F, _ = fem_static(3, *meshes[-1])
    bal = qint + spring + MS * fprime(rref(L01)) * usF + MC * fprime(rref(L0)) * utF
    # integrating (E A u')' = -(mu_l f' u + q) over [0, L0] with the station jump and the tip condition:
    #   N(0) = int q + int mu_l f' u + m_s f' u_s + m_c f' u_c   (srp_static.py labels its printout
    #   "-(...)" and prints -sum; the magnitudes agree there, the sign in its label is a slip)
    log(f"Force balance (finest P3): int q + int mu_l f' u + m_s f' u_s + m_c f' u_c = {bal:.9e} N ;"
        f" anchor N(0) = E A u'(0) = {N0F:.9e} N ; rel diff {abs(N0F - bal) / abs(N0F):.2e}")
    fin, prev = res3[meshes[-1]], res3[meshes[-2]]
    return dict(meshes=meshes, res3=res3, fin=fin, prev=prev, rich=rich, sh=sh, xe=xe, p=p, U=U)


log("=" * 100)
log("Independent static solver: tapered ribbon under sunlight pressure, EXACT Sun geometry per element")
log("=" * 100)
log(f"P0 = {S_FLUX} / {C_LIGHT:.0f} = {P_SRP:.12e} N/m^2 (at 1 AU) ; w = {WIDTH} m ; rho_s = {RHO_S}, rho_d = {RHO_D}")
log(f"Sun at S = AU (cos45, sin45, 0), AU = {AU:.10e} m ; element at (r,0,0), r = R + (1+eps0) s")
log(f"uniform-load reference (srp_static.py): q_u = -P0/2 = {Q:.12e} N/m")
for s_ in (0.0, L01, L0):
    r_ = rref(s_)
    Fx, Fy, Fz, c_, P_ = srp_exact_force_per_area(np.array([r_]))
    log(f"  s = {s_:.6e} m (r = {r_:.6e} m): P = {P_[0]:.12e} N/m^2, cos(th) = {c_[0]:.12f}, "
        f"F/A = ({Fx[0]:.12e}, {Fy[0]:.12e}, {Fz[0]:.1e}) ; q/q_u = {WIDTH * Fx[0] / Q:.12f}")
# independent closed form of q/q_u with x = r/AU: (1 - sqrt2 x)/(1 - sqrt2 x + x^2)^2
for s_ in (0.0, L01, L0):
    x = rref(s_) / AU
    log(f"  closed form q/q_u at s = {s_:.6e}: {(1 - math.sqrt(2) * x) / (1 - math.sqrt(2) * x + x * x)**2:.12f}"
        f"  (~ 1 + sqrt2 x = {1 + math.sqrt(2) * x:.12f})")
qtot = quad_load(qload)
log(f"total ribbon load int q ds = {qtot:.9f} N  (uniform: q_u L0 = {Q * L0:.9f} N ; ratio {qtot / (Q * L0):.12f})")
log(f"T0(0) = E A(0) eps0 = {E * area(0.0) * EPS0:.3f} N ; T0(L01) = {E * area(L01) * EPS0:.3f} N")
log("")

LOAD_MODE = 'uniform'
U_UNI = solve_all('uniform (regression against srp_static.py: -1122.090328356, -1676.925498863)')
log("")
LOAD_MODE = 'exact'
U_EX = solve_all('EXACT geometry')
log("")

# second-order estimate (NOT included): q evaluated at r + u(s), u from the finest exact P3 solution
xe_, p_, Uf_ = U_EX['xe'], U_EX['p'], U_EX['U']
def ufield(s):
    s = np.asarray(s, dtype=float)
    out = np.empty_like(s)
    flat = s.ravel()
    e = np.clip(np.searchsorted(xe_, flat, side='right') - 1, 0, xe_.size - 2)
    a, b = xe_[e], xe_[e + 1]
    xi = 2.0 * (flat - a) / (b - a) - 1.0
    Nn, _ = shape_tables(p_, xi)
    dofs = e[:, None] * p_ + np.arange(p_ + 1)[None, :]
    out.ravel()[:] = np.sum(Nn * Uf_[dofs], axis=1)
    return out
UFIELD = ufield
us2, ut2 = fem_static(3, *U_EX['meshes'][-1])[:2]
UFIELD = None
log(f"Second-order check (NOT included): load evaluated at the deflected position r + u(s):")
log(f"  station {us2:.12e} m (rel. change {abs(us2 - U_EX['fin'][0]) / abs(U_EX['fin'][0]):.2e}) ;"
    f" counterweight {ut2:.12e} m (rel. change {abs(ut2 - U_EX['fin'][1]) / abs(U_EX['fin'][1]):.2e})")

REF_S, REF_C = -1122.090328356, -1676.925498863
fin, prev, rich, sh = U_EX['fin'], U_EX['prev'], U_EX['rich'], U_EX['sh']
fu = U_UNI['fin']
log("")
log("=" * 100)
log("FINAL (u positive outward, metres, measured from the unloaded equilibrium; exact Sun geometry)")
log("=" * 100)
log(f"  uniform regression: station {fu[0]:.12e} (vs {REF_S}: {abs(fu[0] - REF_S) / abs(REF_S):.1e}),"
    f" counterweight {fu[1]:.12e} (vs {REF_C}: {abs(fu[1] - REF_C) / abs(REF_C):.1e})")
m = U_EX['meshes']
log(f"  station       u(L01) = {fin[0]:.12e} m   (P3 {m[-1]}; rel. change vs {m[-2]}: "
    f"{abs(fin[0] - prev[0]) / abs(fin[0]):.2e})")
log(f"  counterweight u(L0)  = {fin[1]:.12e} m   (P3 {m[-1]}; rel. change vs {m[-2]}: "
    f"{abs(fin[1] - prev[1]) / abs(fin[1]):.2e})")
s13 = sh[1e-13]
log(f"  vs shooting (rtol 1e-13): station {s13[0]:.12e} ({abs(fin[0] - s13[0]) / abs(fin[0]):.2e}), "
    f"counterweight {s13[1]:.12e} ({abs(fin[1] - s13[1]) / abs(fin[1]):.2e})")
log(f"  vs P1 Richardson:         station {abs(fin[0] - rich[0]) / abs(fin[0]):.2e}, "
    f"counterweight {abs(fin[1] - rich[1]) / abs(fin[1]):.2e}")
log(f"  ratio exact/uniform (this run's uniform): station {fin[0] / fu[0]:.12f}, counterweight {fin[1] / fu[1]:.12f}")
log(f"  ratio exact/uniform (given -1122.090328356, -1676.925498863): station {fin[0] / REF_S:.12f},"
    f" counterweight {fin[1] / REF_C:.12f}")
log(f"\nrun time {time.time() - t_start:.1f} s")
