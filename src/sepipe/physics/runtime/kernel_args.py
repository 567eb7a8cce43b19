"""The arguments of every compiled kernel, described once: their order and kind (:data:`SPECS`).

Both sides of a kernel's packed argument array come from this description: :func:`pack` checks the values a
solver passes against it (count and array rank) before :func:`sepipe.physics.runtime.cyrk_c.pack` writes them,
and the numba readers of :mod:`sepipe.physics.runtime.unpack` are generated from it
(``python -m sepipe.physics.runtime.kernel_args`` rewrites that module; tests/test_kernel_args.py fails when it
is out of date). Kinds: ``vec`` (1-D float), ``mat`` (2-D float, C order), ``arr4`` (4-D float), ``ints``
(1-D integers), ``scalar`` (a float), ``int`` (an integer passed as a float).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from . import cyrk_c

RANK = {"vec": 1, "mat": 2, "arr4": 4, "ints": 1, "scalar": 0, "int": 0}
READER = {"vec": "vec", "mat": "mat", "arr4": "arr4", "ints": "ints", "scalar": "scalar", "int": "scalar"}

# the climbers' tail shared by the transit and planar kernels: M^-1, the climbers (masses, pieces, profiles) and
# the packed rows of :func:`sepipe.physics.discretization.rows.pack_rows` with geo
CLIMBERS = (("Minv", "mat"), ("m", "vec"), ("seg", "ints"), ("prof", "mat"), ("kind", "ints"), ("beta", "vec"),
            ("wav", "mat"), ("coef", "arr4"), ("end", "vec"), ("geo", "vec"))
RIBBON = (("r0", "vec"), ("J", "mat"), ("w", "vec"), ("wa", "vec"), ("A", "mat"), ("b", "vec"), ("C", "mat"))
SPECS = {
    # sepipe.physics.longitudinal.kernels.rhs_inplace
    "longitudinal": RIBBON + (("fp", "vec"),),
    # sepipe.physics.control.kernels.rhs_inplace
    "actuator": (("r0", "vec"), ("J", "mat"), ("w", "vec"), ("wa", "vec"), ("shift", "vec"), ("K", "mat"), ("g_el", "vec"),
                 ("Minv", "mat"), ("alpha", "vec"), ("fp", "vec"), ("law", "vec"), ("lags", "int")),
    # sepipe.physics.transit.kernels.rhs_inplace and controlled_rhs_inplace
    "transit": RIBBON + CLIMBERS,
    "controlled_transit": RIBBON + CLIMBERS + (("on_b", "scalar"), ("law", "vec"), ("ref_s", "mat"),
                                               ("ref_dT", "mat")),
    # sepipe.physics.planar.kernels.rhs_inplace
    "planar": (("r0", "vec"), ("J", "mat"), ("w", "vec"), ("wa", "vec"), ("D", "mat"), ("cel", "vec")) + CLIMBERS,
}


def pack(kernel: str, n_y: int, *values) -> np.ndarray:
    """The packed argument array of ``kernel`` (a key of :data:`SPECS`) for a state of ``n_y`` entries; raises
    ValueError when the values do not match the description (count, rank)."""
    spec = SPECS[kernel]
    if len(values) != len(spec):
        raise ValueError(f"kernel {kernel}: {len(spec)} arguments ({', '.join(n for n, _ in spec)}), got {len(values)}")
    for (name, kind), v in zip(spec, values):
        if np.ndim(v) != RANK[kind]:
            raise ValueError(f"kernel {kernel}: argument {name} must be {kind} (rank {RANK[kind]}), got rank {np.ndim(v)}")
    return cyrk_c.pack(n_y, *values)


def generate() -> str:
    """The source of :mod:`sepipe.physics.runtime.unpack`: one numba reader per kernel of :data:`SPECS`."""
    out = ['"""Readers of the packed kernel arguments, generated from sepipe.physics.runtime.kernel_args.SPECS by',
           "``python -m sepipe.physics.runtime.kernel_args``: do not edit by hand.",
           '"""', "import numba", "", "from . import cyrk_c"]
    for kernel, spec in SPECS.items():
        names = ", ".join(f"int({n})" if k == "int" else n for n, k in spec)
        out += ["", "", "@numba.njit(cache=True)", f"def {kernel}(a):",
                f'    """The arguments of the {kernel} kernel ({", ".join(n for n, _ in spec)}) from the packed array."""',
                "    o = cyrk_c.FIRST"]
        out += [f"    {n}, o = cyrk_c.{READER[k]}(a, o)" for n, k in spec]
        out += [f"    return ({names},)" if len(spec) == 1 else f"    return ({names})"]
    return "\n".join(out) + "\n"


TARGET = Path(__file__).with_name("unpack.py")

if __name__ == "__main__":
    TARGET.write_text(generate())
    sys.stdout.write(f"wrote {TARGET}\n")
