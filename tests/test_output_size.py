"""Issue 25, item 1: a run's output size is estimated before anything is computed, and a run past
``sim.max_output_mb`` is refused in one line naming ``sim.output_step_min`` and the size."""
from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

import sepipe
from sepipe.pipeline import size
from sepipe.pipeline.compose import compose

BIN = Path(sys.executable).parent


@pytest.mark.parametrize("overrides", [
    ["sim.duration_h=2"],
    ["model.method=fem", "model.n_elements=50", "sim.duration_h=2"],
    ["model.n_modes=8", "model.n_xi=120", "sim.duration_h=2"],
    ["model.dynamics=planar", "model.out_of_plane=true", "sim.duration_h=2"],
    ["case=control_offset", "sim.duration_h=4"],
    ["constants=thesis", "case=transit_pair", "climber.speed_km_h=2000", "sim.after_arrival_h=1"],
])
def test_the_estimate_is_within_15_percent_of_what_the_run_holds(overrides):
    cfg = compose(overrides)
    ds = sepipe.simulate(cfg)
    per_sample = sum(v.nbytes for v in ds.variables.values() if "time" in v.dims) / ds.sizes["time"]
    assert ds.sizes["time"] == size.samples(cfg)
    assert size.per_sample(cfg) * size.BYTES == pytest.approx(per_sample, rel=0.15), overrides


def test_a_run_past_the_limit_is_refused_and_the_key_raises_it():
    with pytest.raises(ValueError) as err:
        compose(["sim.output_step_min=0.001"])  # 1.44 million samples: the 1.1 GB file
    text = str(err.value)
    assert text.startswith("sim.output_step_min: ") and "1,152 MB" in text and "sim.max_output_mb = 1000" in text
    step = float(text.split("use a step of ")[1].split()[0])
    assert step == 0.0012  # 1000 MB / 800 bytes a sample over 24 h: 0.00115 min, which does not divide 1440
    assert compose([f"sim.output_step_min={step}"]).sim.output_step_min == step  # the advice is accepted
    assert compose(["sim.output_step_min=0.001", "sim.max_output_mb=2000"]).sim.max_output_mb == 2000
    with pytest.raises(ValueError, match=r"^sim\.max_output_mb: "):
        compose(["sim.max_output_mb=0"])


@pytest.mark.parametrize("total, least", [(1440.0, 0.001152), (1440.0, 7.3), (90.0, 0.0137), (1.0, 0.3),
                                          (1440.0, 1440.0), (0.822, 0.2)])
def test_the_suggested_step_divides_the_run_and_is_at_least_the_least(total, least):
    step = size.suggested_step(total, least)
    assert float(step) >= least * (1 - 1e-12) and size.divides(float(step), total), step


def test_sepipe_run_refuses_a_tiny_step_at_once_with_one_line_and_no_file(tmp_path):
    exe = shutil.which("sepipe-run", path=str(BIN)) or "sepipe-run"
    start = time.monotonic()
    res = subprocess.run([exe, "sim.output_step_min=1e-6", f"output={tmp_path / 'x.nc'}"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert res.returncode == 2 and len(lines) == 1, res.stderr
    assert "sim.output_step_min" in lines[0] and "MB" in lines[0], lines[0]
    assert time.monotonic() - start < 60  # before the integration (which grew to 23 GB in 159 s)
    assert list(tmp_path.iterdir()) == []
