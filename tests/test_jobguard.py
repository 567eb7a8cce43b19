"""Issue 25, item 9: after `kill -9` of Snakemake its job scripts stop (sepipe.pipeline.jobguard), and
`make reproduce`'s unlock (workflow/unlock_stale.py) does not take a job script for a running Snakemake."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from sepipe.pipeline import jobguard

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(not Path("/proc").is_dir(), reason="reads /proc")


def _sleeper(**kw):
    return subprocess.Popen([sys.executable, "-c", "import sys; sys.stdin.read()"], stdin=subprocess.PIPE, **kw)


def test_a_job_ends_within_a_second_or_two_of_its_snakemake_killed_with_sigkill():
    parent = _sleeper()  # stands in for Snakemake
    env = dict(os.environ, **{jobguard.ENV: jobguard.stamp(parent.pid)})
    job = subprocess.Popen([sys.executable, "-c", "import sepipe, sys; print('ready', flush=True); sys.stdin.read()"],
                           stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert job.stdout.readline().strip() == "ready"  # importing sepipe started the watch
        parent.kill()
        parent.wait()
        job.wait(timeout=10 * jobguard.POLL_S)
        assert job.returncode == 1 and "is gone; the job stops" in job.stderr.read()
    finally:
        for p in (parent, job):
            if p.poll() is None:
                p.kill()
                p.wait()


def test_a_job_runs_on_while_its_snakemake_lives_and_elsewhere_nothing_is_watched():
    parent = _sleeper()
    try:
        assert jobguard.start_from_environment({jobguard.ENV: f"elsewhere:{parent.pid}:1"}) is None
        assert jobguard.start_from_environment({jobguard.ENV: jobguard.stamp()}) is None  # itself
        assert jobguard.start_from_environment({jobguard.ENV: f"{jobguard.stamp(parent.pid)}0"}) is None  # reused
        env = dict(os.environ, **{jobguard.ENV: jobguard.stamp(parent.pid)})
        job = subprocess.run([sys.executable, "-c", "import sepipe, time; time.sleep(4 * 0.5); print('done')"],
                             capture_output=True, text=True, env=env, timeout=60)
        assert job.returncode == 0 and job.stdout.strip() == "done", job.stderr
    finally:
        parent.kill()
        parent.wait()


def test_unlock_stops_an_orphaned_job_script_and_removes_the_lock(tmp_path):
    locks = tmp_path / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("x")
    script = tmp_path / ".snakemake" / "scripts" / "tmpab12.simulate_case.py"
    script.parent.mkdir()
    script.write_text("import sys\nsys.stdin.read()\n")
    orphan = subprocess.Popen([sys.executable, str(script)], cwd=tmp_path, stdin=subprocess.PIPE)
    fake = tmp_path / "fake_snakemake"  # records that --unlock was called
    fake.write_text(f"#!/bin/sh\necho \"$@\" > {tmp_path / 'called'}\n")
    fake.chmod(0o755)
    try:
        res = subprocess.run([sys.executable, str(REPO / "workflow" / "unlock_stale.py"), str(fake)], cwd=tmp_path,
                             capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stdout + res.stderr
        assert "stopped 1 job script" in res.stdout and (tmp_path / "called").read_text().strip() == "--unlock"
        assert orphan.wait(timeout=10) == -signal.SIGTERM
    finally:
        if orphan.poll() is None:
            orphan.kill()
            orphan.wait()
