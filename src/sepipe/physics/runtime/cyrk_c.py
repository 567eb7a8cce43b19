"""CyRK's C++ DOP853 with a numba ``cfunc`` right-hand side: no Python call per evaluation.

``CyRK.pysolve_ivp`` runs the same C++ solver but calls the right-hand side through Python, and numba's
dispatcher then checks the type of every argument: 2-5 us per call for the kernels here (6-19 arguments),
as much as the kernels' own arithmetic. Here the kernel is a C callback ``f(dy, t, y, args)`` on raw
pointers, compiled once and cached on disk like the kernels (``numba.cfunc(..., cache=True)``), and the
solver is CyRK's C entry point (the one ``CyRK.nbsolve2_ivp`` uses) called through ctypes once per solve.
Same solver, same settings, same arithmetic in the kernel: the solution is bit for bit that of
``pysolve_ivp(..., pass_dy_as_arg=True)``.

The kernel's arguments travel in one float64 array built by :func:`pack`: ``[total length, len(y), clock
address, item, item, ...]``, each array item as its shape then its values (C order), each scalar as itself.
The C callback reads them back in the same order, from offset :data:`FIRST`, with :func:`scalar`, :func:`vec`,
:func:`mat`, :func:`arr4` and :func:`ints` (views, no copies, except ``ints``). :func:`views` also stores the
time of each call at the clock address (:data:`sepipe.physics.runtime.clock.CLOCK`, read by the progress report; 0: none).
"""
from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numba import types
from numba.extending import intrinsic

from . import clock

SIGNATURE = types.void(types.CPointer(types.float64), types.float64, types.CPointer(types.float64),
                       types.CPointer(types.float64))  # f(dy, t, y, args)


class _CFunc:
    """A C callback compiled (or loaded from numba's disk cache) on first use of its ``address``, not at import:
    a job that imports the kernels and never integrates pays nothing (each load is about 0.1 s)."""

    def __init__(self, fn):
        self.fn, self._compiled = fn, None
        self.__doc__ = fn.__doc__

    @property
    def address(self) -> int:
        if self._compiled is None:
            self._compiled = numba.cfunc(SIGNATURE, cache=True)(self.fn)
        return self._compiled.address

    def __call__(self, t: float, y, packed) -> np.ndarray:
        """dy of the C callback at (t, y) with the :func:`pack`-ed arguments, called through ctypes as the solver
        calls it: for tests that compare a compiled path, packing included, with its Python reference."""
        self.address  # compile or load
        y = np.ascontiguousarray(y, dtype=float)
        packed = np.ascontiguousarray(packed, dtype=float)
        dy = np.empty(int(packed[1]))
        ptr = self._compiled.ctypes.argtypes[0]
        self._compiled.ctypes(dy.ctypes.data_as(ptr), float(t), y.ctypes.data_as(ptr), packed.ctypes.data_as(ptr))
        return dy


def cfunc(fn) -> _CFunc:
    """``fn(dy_ptr, t, y_ptr, args_ptr)`` as a C callback of CyRK's solver (cached on disk), compiled on first use."""
    return _CFunc(fn)


FIRST = 3  # offset of the first item: after the header (total length, len(y), clock address)


def pack(n_y: int, *items) -> np.ndarray:
    """The kernel's arguments in one float64 array: header (total length, ``n_y``, the address of
    :data:`sepipe.physics.runtime.clock.CLOCK`, exact in a float64 below 2**53), then each item, an array as its shape and its
    values in C order (integers stored exactly as floats), a Python number as itself."""
    parts = [np.zeros(FIRST)]
    for item in items:
        a = np.asarray(item, dtype=float)
        if a.ndim:
            parts.append(np.asarray(a.shape, dtype=float))
        parts.append(a.ravel())
    out = np.concatenate(parts)
    out[0], out[1], out[2] = out.size, n_y, clock.address()
    return out


@numba.njit(cache=True)
def scalar(a, o):
    """The number at offset ``o`` of the packed arguments, and the next offset."""
    return a[o], o + 1


@numba.njit(cache=True)
def vec(a, o):
    """The vector at offset ``o`` (a view), and the next offset."""
    n = int(a[o])
    return a[o + 1:o + 1 + n], o + 1 + n


@numba.njit(cache=True)
def mat(a, o):
    """The matrix at offset ``o`` (a C-ordered view), and the next offset."""
    r, c = int(a[o]), int(a[o + 1])
    return a[o + 2:o + 2 + r * c].reshape((r, c)), o + 2 + r * c


@numba.njit(cache=True)
def arr4(a, o):
    """The 4-D array at offset ``o`` (a C-ordered view), and the next offset."""
    d0, d1, d2, d3 = int(a[o]), int(a[o + 1]), int(a[o + 2]), int(a[o + 3])
    size = d0 * d1 * d2 * d3
    return a[o + 4:o + 4 + size].reshape((d0, d1, d2, d3)), o + 4 + size


@numba.njit(cache=True)
def ints(a, o):
    """The integer vector at offset ``o`` (an int64 copy), and the next offset."""
    v, o = vec(a, o)
    return v.astype(np.int64), o


@intrinsic
def _double_at(typingctx, address):
    """The float64 pointer at an integer address (LLVM ``inttoptr``)."""
    sig = types.CPointer(types.float64)(types.int64)

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@numba.njit(cache=True)
def views(dy_ptr, t, y_ptr, args_ptr):
    """dy and y (len(y),) and the packed arguments as arrays over the solver's pointers; ``t`` (s) is stored
    at the packed clock address (the progress report's; nothing if 0)."""
    head = numba.carray(args_ptr, (FIRST,))
    where = np.int64(head[2])
    if where != 0:
        numba.carray(_double_at(where), (1,))[0] = t
    n_y = int(head[1])
    return (numba.carray(dy_ptr, (n_y,)), numba.carray(y_ptr, (n_y,)),
            numba.carray(args_ptr, (int(head[0]),)))


@dataclass(frozen=True)
class Result:
    """What the call sites read of a solve: success, the solver's message, y (len(y0), len(t_eval)), steps."""

    success: bool
    message: str
    y: np.ndarray
    steps_taken: int


def solve(kernel, t_span, y0, t_eval, args: np.ndarray, rtol: float, atol) -> Result:
    """DOP853 from ``y0`` over ``t_span`` (s) sampled at ``t_eval`` from the dense output, the right-hand side the
    :func:`cfunc` ``kernel`` with the :func:`pack`-ed ``args``; ``atol`` a scalar or one per entry of y. The
    settings of ``pysolve_ivp`` (no step limits, 2000 MB, solver retained until the result is copied)."""
    from CyRK.cy.pyhelpers import find_ode_method_int
    from CyRK.nb import numba_solver as api

    y0 = np.ascontiguousarray(y0, dtype=float)
    t_eval = np.ascontiguousarray(t_eval, dtype=float)
    args = np.ascontiguousarray(args, dtype=float)
    rtols = np.array([rtol], dtype=float)
    atols = np.ascontiguousarray(np.atleast_1d(atol), dtype=float)
    ptr = api.c_numba_cysolve_ivp(
        kernel.address, float(t_span[0]), float(t_span[1]), y0.ctypes.data, y0.size,
        find_ode_method_int("DOP853"), 0, 0, args.ctypes.data, args.nbytes, 0, 2000, False,
        t_eval.ctypes.data, t_eval.size, None, None, 0, rtols.ctypes.data, rtols.size, atols.ctypes.data,
        atols.size, np.inf, 0.0, True)
    if not ptr:
        raise RuntimeError("CyRK: the solver returned no result")
    try:
        size, n_dy = api.c_get_size(ptr), api.c_get_num_dy(ptr)
        # (len(y), len(t_eval)) in Fortran order, as pysolve_ivp's y (later dot products see the same layout)
        y = (np.ctypeslib.as_array(api.c_get_y_ptr(ptr), (size, n_dy)).copy().T if size and n_dy
             else np.empty((y0.size, 0)))
        buf = np.zeros(256, dtype=np.uint8)
        api.c_get_msg_buf(ptr, buf.ctypes.data, buf.size)
        message = bytes(buf).split(b"\0", 1)[0].decode(errors="replace")
        return Result(bool(api.c_get_success(ptr)), message, y, int(api.c_get_steps(ptr)))
    finally:
        api.c_free(ptr)
