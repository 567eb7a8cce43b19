"""The kernels' arguments come from one description (sepipe.physics.runtime.kernel_args.SPECS): the generated
readers are current, and a solver that packs the wrong arguments is stopped before the kernel reads them."""
from __future__ import annotations

import numpy as np
import pytest

from sepipe.physics.runtime import kernel_args, unpack


def test_the_generated_readers_are_current():
    """Edit SPECS, then run `python -m sepipe.physics.runtime.kernel_args` to regenerate runtime/unpack.py."""
    assert kernel_args.TARGET.read_text() == kernel_args.generate()
    assert set(kernel_args.SPECS) <= set(dir(unpack))


def _values(spec):
    shapes = {"vec": (3,), "mat": (2, 3), "arr4": (1, 2, 2, 3), "ints": (2,), "scalar": (), "int": ()}
    return [np.full(shapes[k], float(i + 1)) if shapes[k] else float(i + 1) for i, (_, k) in enumerate(spec)]


@pytest.mark.parametrize("kernel", list(kernel_args.SPECS))
def test_every_argument_reads_back_in_place(kernel):
    spec = kernel_args.SPECS[kernel]
    values = _values(spec)
    read = getattr(unpack, kernel)(kernel_args.pack(kernel, 4, *values))
    assert len(read) == len(spec)
    for (name, kind), v, r in zip(spec, values, read):
        np.testing.assert_array_equal(np.asarray(r, dtype=float), np.asarray(v), err_msg=name)
        if kind == "int":
            assert isinstance(r, int), name


def test_wrong_arguments_are_refused():
    spec = kernel_args.SPECS["longitudinal"]
    values = _values(spec)
    with pytest.raises(ValueError, match=f"{len(spec)} arguments"):
        kernel_args.pack("longitudinal", 4, *values[:-1])
    values[1] = np.zeros(3)  # J must be a matrix
    with pytest.raises(ValueError, match="argument J must be mat"):
        kernel_args.pack("longitudinal", 4, *values)
