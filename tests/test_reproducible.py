"""Same config, same machine -> same bytes, for every method (the sparse eigensolver starts from a fixed
vector; ARPACK's default random start changed periods by ~3e-15 between runs)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np

CODE = ("import sepipe; ds = sepipe.modes(sepipe.compose(['model.method=fem', 'model.n_elements=300']));"
        "print(ds.period.values.tobytes().hex(), ds.mode_shape_lower.values.tobytes().hex())")


def test_fem_modes_are_bit_identical_across_processes():
    # separate interpreters: a fresh random state each, as two pipeline jobs would have
    runs = {subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, check=True).stdout
            for _ in range(2)}
    assert len(runs) == 1
    period = np.frombuffer(bytes.fromhex(runs.pop().split()[0]))
    assert period[0] > period[1] > 0  # longest first: a real result, not an empty one
