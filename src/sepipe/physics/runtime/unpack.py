"""Readers of the packed kernel arguments, generated from sepipe.physics.runtime.kernel_args.SPECS by
``python -m sepipe.physics.runtime.kernel_args``: do not edit by hand.
"""
import numba

from . import cyrk_c


@numba.njit(cache=True)
def longitudinal(a):
    """The arguments of the longitudinal kernel (r0, J, w, wa, A, b, C, fp) from the packed array."""
    o = cyrk_c.FIRST
    r0, o = cyrk_c.vec(a, o)
    J, o = cyrk_c.mat(a, o)
    w, o = cyrk_c.vec(a, o)
    wa, o = cyrk_c.vec(a, o)
    A, o = cyrk_c.mat(a, o)
    b, o = cyrk_c.vec(a, o)
    C, o = cyrk_c.mat(a, o)
    fp, o = cyrk_c.vec(a, o)
    return (r0, J, w, wa, A, b, C, fp)


@numba.njit(cache=True)
def actuator(a):
    """The arguments of the actuator kernel (r0, J, w, wa, shift, K, g_el, Minv, alpha, fp, law, lags) from the packed array."""
    o = cyrk_c.FIRST
    r0, o = cyrk_c.vec(a, o)
    J, o = cyrk_c.mat(a, o)
    w, o = cyrk_c.vec(a, o)
    wa, o = cyrk_c.vec(a, o)
    shift, o = cyrk_c.vec(a, o)
    K, o = cyrk_c.mat(a, o)
    g_el, o = cyrk_c.vec(a, o)
    Minv, o = cyrk_c.mat(a, o)
    alpha, o = cyrk_c.vec(a, o)
    fp, o = cyrk_c.vec(a, o)
    law, o = cyrk_c.vec(a, o)
    lags, o = cyrk_c.scalar(a, o)
    return (r0, J, w, wa, shift, K, g_el, Minv, alpha, fp, law, int(lags))


@numba.njit(cache=True)
def transit(a):
    """The arguments of the transit kernel (r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo) from the packed array."""
    o = cyrk_c.FIRST
    r0, o = cyrk_c.vec(a, o)
    J, o = cyrk_c.mat(a, o)
    w, o = cyrk_c.vec(a, o)
    wa, o = cyrk_c.vec(a, o)
    A, o = cyrk_c.mat(a, o)
    b, o = cyrk_c.vec(a, o)
    C, o = cyrk_c.mat(a, o)
    Minv, o = cyrk_c.mat(a, o)
    m, o = cyrk_c.vec(a, o)
    seg, o = cyrk_c.ints(a, o)
    prof, o = cyrk_c.mat(a, o)
    kind, o = cyrk_c.ints(a, o)
    beta, o = cyrk_c.vec(a, o)
    wav, o = cyrk_c.mat(a, o)
    coef, o = cyrk_c.arr4(a, o)
    end, o = cyrk_c.vec(a, o)
    geo, o = cyrk_c.vec(a, o)
    return (r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo)


@numba.njit(cache=True)
def controlled_transit(a):
    """The arguments of the controlled_transit kernel (r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, on_b, law, ref_s, ref_dT) from the packed array."""
    o = cyrk_c.FIRST
    r0, o = cyrk_c.vec(a, o)
    J, o = cyrk_c.mat(a, o)
    w, o = cyrk_c.vec(a, o)
    wa, o = cyrk_c.vec(a, o)
    A, o = cyrk_c.mat(a, o)
    b, o = cyrk_c.vec(a, o)
    C, o = cyrk_c.mat(a, o)
    Minv, o = cyrk_c.mat(a, o)
    m, o = cyrk_c.vec(a, o)
    seg, o = cyrk_c.ints(a, o)
    prof, o = cyrk_c.mat(a, o)
    kind, o = cyrk_c.ints(a, o)
    beta, o = cyrk_c.vec(a, o)
    wav, o = cyrk_c.mat(a, o)
    coef, o = cyrk_c.arr4(a, o)
    end, o = cyrk_c.vec(a, o)
    geo, o = cyrk_c.vec(a, o)
    on_b, o = cyrk_c.scalar(a, o)
    law, o = cyrk_c.vec(a, o)
    ref_s, o = cyrk_c.mat(a, o)
    ref_dT, o = cyrk_c.mat(a, o)
    return (r0, J, w, wa, A, b, C, Minv, m, seg, prof, kind, beta, wav, coef, end, geo, on_b, law, ref_s, ref_dT)


@numba.njit(cache=True)
def planar(a):
    """The arguments of the planar kernel (r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo) from the packed array."""
    o = cyrk_c.FIRST
    r0, o = cyrk_c.vec(a, o)
    J, o = cyrk_c.mat(a, o)
    w, o = cyrk_c.vec(a, o)
    wa, o = cyrk_c.vec(a, o)
    D, o = cyrk_c.mat(a, o)
    cel, o = cyrk_c.vec(a, o)
    Minv, o = cyrk_c.mat(a, o)
    m, o = cyrk_c.vec(a, o)
    seg, o = cyrk_c.ints(a, o)
    prof, o = cyrk_c.mat(a, o)
    kind, o = cyrk_c.ints(a, o)
    beta, o = cyrk_c.vec(a, o)
    wav, o = cyrk_c.mat(a, o)
    coef, o = cyrk_c.arr4(a, o)
    end, o = cyrk_c.vec(a, o)
    geo, o = cyrk_c.vec(a, o)
    return (r0, J, w, wa, D, cel, Minv, m, seg, prof, kind, beta, wav, coef, end, geo)
