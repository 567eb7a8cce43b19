"""Issue 13, item 3: a reproduction killed mid-job resumes with the README's `make reproduce`.

A copy of the workflow runs one simulation (the tiny config's thesis baseline) and is interrupted while the job
runs: Ctrl-C (SIGINT to the process group) or a hard kill (SIGKILL), which also leaves Snakemake's lock behind.
The Makefile's reproduce steps, `workflow/unlock_stale.py` and `snakemake` with ``RESUME``, then finish it.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import copy_workflow, snakemake_command

REPO = Path(__file__).resolve().parents[1]
TARGET = "data/runs/thesis/baseline/runs.csv"


def _resume_flags() -> list[str]:
    m = re.search(r"^RESUME\s*:=\s*(.+)$", (REPO / "Makefile").read_text(), re.M)
    assert m, "Makefile: no RESUME flags for the reproduce target"
    assert "$(RESUME)" in (REPO / "Makefile").read_text().split("reproduce: setup", 1)[1].split("\n\n")[0]
    return m.group(1).split()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_killed_reproduction_resumes(tmp_path, sig):
    work = copy_workflow(tmp_path / "wf")
    cmd, kw = snakemake_command(work, "-j1", TARGET)
    proc = subprocess.Popen(cmd, start_new_session=True, **kw)
    marker = work / ".snakemake" / "incomplete"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (marker.is_dir() and any(marker.iterdir())):
        assert proc.poll() is None, proc.stdout.read()[-3000:]
        time.sleep(0.05)
    assert marker.is_dir() and any(marker.iterdir()), "the job never started"
    # Ctrl-C reaches the terminal's whole process group; a hard kill takes the session
    os.killpg(proc.pid, sig)
    proc.wait(timeout=60)
    proc.stdout.close()
    unlock = subprocess.run([sys.executable, str(REPO / "workflow" / "unlock_stale.py"),
                             str(Path(sys.executable).parent / "snakemake")], cwd=work, timeout=120,
                            capture_output=True, text=True)  # the Makefile's first step
    assert unlock.returncode == 0, unlock.stdout + unlock.stderr

    cmd, kw = snakemake_command(work, "-j1", *_resume_flags(), TARGET)
    resumed = subprocess.run(cmd, timeout=300, **kw)
    assert resumed.returncode == 0, resumed.stdout[-3000:]
    assert (work / TARGET).is_file()
