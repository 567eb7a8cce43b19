"""Same config, same machine -> same bytes, for every method (the sparse eigensolver starts from a fixed
vector; ARPACK's default random start changed periods by ~3e-15 between runs)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np

import sepipe

CODE = ("import sepipe; ds = sepipe.modes(sepipe.compose(['model.method=fem', 'model.n_elements=300']));"
        "print(ds.period.values.tobytes().hex(), ds.mode_shape_lower.values.tobytes().hex())")


def test_fem_modes_are_bit_identical_across_processes():
    # separate interpreters: a fresh random state each, as two pipeline jobs would have
    runs = {subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, check=True).stdout
            for _ in range(2)}
    assert len(runs) == 1
    period = np.frombuffer(bytes.fromhex(runs.pop().split()[0]))
    assert period[0] > period[1] > 0  # longest first: a real result, not an empty one


FEM_RUN = ["model.method=fem", "model.n_elements=100", "sim.initial=equilibrium", "sim.initial_station_offset_km=40",
           "sim.initial_shape=first_mode", "sim.duration_h=2", "sim.output_step_min=20"]


def test_fem_modes_are_bit_identical_in_one_process():
    cfg = ["model.method=fem", "model.n_elements=200"]
    a, b = (sepipe.modes(sepipe.compose(cfg)) for _ in range(2))
    for name in ("period", "mode_shape_lower", "mode_shape_upper"):
        assert np.array_equal(a[name].values, b[name].values), name


def test_fem_run_started_in_the_first_mode_is_bit_identical_across_processes(tmp_path):
    # the first mode's shape is the initial state: a random eigensolver start moved the trajectory by ~1e-6 km
    code = ("import sys, numpy as np, sepipe; ds = sepipe.simulate(sepipe.compose(sys.argv[2:]));"
            "np.save(sys.argv[1], ds.q.values)")
    paths = [tmp_path / f"q{k}.npy" for k in range(2)]
    for path in paths:
        subprocess.run([sys.executable, "-c", code, str(path), *FEM_RUN], check=True, capture_output=True)
    q0, q1 = (np.load(p) for p in paths)
    assert q0.shape[0] == 7 and np.abs(q0).max() > 0  # 2 h every 20 min: a real trajectory
    assert np.array_equal(q0, q1)


def test_the_fixed_start_finds_the_same_modes_as_a_random_one(monkeypatch):
    from sepipe.physics.longitudinal import modal

    cfg = sepipe.compose(["model.method=fem", "model.n_elements=200"])
    fixed = sepipe.modes(cfg).period.values
    eigsh = modal.spla.eigsh

    def random_start(*args, **kwargs):
        kwargs.pop("v0", None)
        return eigsh(*args, **kwargs)

    monkeypatch.setattr(modal.spla, "eigsh", random_start)
    np.testing.assert_allclose(sepipe.modes(cfg).period.values, fixed, rtol=1e-10)
