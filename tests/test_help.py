"""Issue 25, item 8: ``sepipe-run --help`` shows the groups, the main keys with units, defaults and ranges, and
three examples, not Hydra's banner; the ranges it prints are the ones validation enforces."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sepipe.pipeline.compose import compose
from sepipe.pipeline.helptext import EXAMPLES, KEYS

BIN = Path(sys.executable).parent


def test_help_lists_groups_keys_with_units_and_ranges_and_three_examples():
    exe = shutil.which("sepipe-run", path=str(BIN)) or "sepipe-run"
    res = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert "powered by Hydra" not in out and "== Config ==" not in out
    assert "constants: consistent, earth, thesis, thesis_printed" in out and "case: baseline," in out
    assert "station.mass_t (t)" in out and "default 200; [0, 100000]" in out
    assert "sim.output_step_min (min)" in out and "sim.max_output_mb (MB)" in out
    assert len(EXAMPLES) == 3 and all(cmd in out for _, cmd in EXAMPLES)
    assert len(out.splitlines()) < 60  # a screen, not the config dump


def _cases(k):
    """(value, accepted) at each bound of ``k``: at a closed bound accepted and just beyond refused; at an open
    one refused and just inside accepted."""
    integer = k.key.startswith("model.n_")
    near = 1 if integer else max(abs(k.lo), 1.0) * 1e-3
    out = [(k.lo, True), (k.lo - near, False)] if not k.lo_open else [(k.lo, False), (k.lo + near, True)]
    if k.hi is not None:
        out += [(k.hi, True), (k.hi + (1 if integer else max(abs(k.hi), 1.0) * 1e-3), False)]
    return out


@pytest.mark.parametrize("k", [k for k in KEYS if k.lo is not None], ids=lambda k: k.key)
def test_the_printed_ranges_are_the_validated_ones(k):
    for value, accepted in _cases(k):
        extra = []
        if k.key == "sim.duration_h":  # one output step over the whole run
            extra = [f"sim.output_step_min={max(value, 1e-3) * 60}"]
        if k.key == "sim.max_output_mb" and accepted:
            value = max(value, 1.0)  # the default run's 0.6 MB fits
        if accepted:
            compose([f"{k.key}={value}", *extra])
        else:
            with pytest.raises(ValueError, match=rf"^{k.key}: "):
                compose([f"{k.key}={value}", *extra])
