# independent static check: 1-parameter shooting on the strong-form BVP
#   u' = T/EA - eps0,  T' = lambda g(r+u); jumps T(+)-T(-) = m g at point masses; T(L0) = -m_cw g(r_L+u_L)
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
import transit_hermite as S  # the solver beside this file
def f(s, y):
    u, T = y
    A = S.Aof(s)
    return [T/(S.E*A) - S.eps0, S.gam*A*S.gfun(S.rr(s)+u)]
def shoot(uL, sc):
    y = [uL, -S.mcw*S.gfun(S.rr(S.L0)+uL)]
    pts = sorted([(S.L01, S.ms), (sc, S.mc)], reverse=True)
    s = S.L0; ust = None
    for sp, m in pts:
        y = solve_ivp(f, (s, sp), y, method='DOP853', rtol=1e-13, atol=1e-9).y[:, -1]
        if sp == S.L01: ust = y[0]
        y = [y[0], y[1] - m*S.gfun(S.rr(sp)+y[0])]
        s = sp
    y = solve_ivp(f, (s, 0.0), y, method='DOP853', rtol=1e-13, atol=1e-9).y[:, -1]
    return y[0], ust
for sc in (S.s0, S.s1):
    uL = brentq(lambda x: shoot(x, sc)[0], -1e6, 1e6, xtol=1e-9)
    print(sc, 'u_L', uL, 'station u', shoot(uL, sc)[1])
