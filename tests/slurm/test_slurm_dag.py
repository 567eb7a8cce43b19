"""Issue 14: the tiny DAG through ``profiles/slurm`` on a real, throw-away single-node SLURM (``make test-slurm``).

Not part of ``make test`` (pyproject.toml's norecursedirs leaves tests/slurm out); ``.ci/run`` runs it after
``make test``. The cluster (tests/slurm/single_node.py: munged, slurmctld and slurmd of Debian's slurm-wlm and
munge, this host with its CPUs and memory, one partition, no job accounting) lives in a temporary folder and is
stopped, with every job's process, when the module's tests end, even when they fail.

The DAG runs as a cluster user runs it: ``snakemake --profile profiles/slurm`` with the partition given as
``SBATCH_PARTITION`` (the profile reads it). The test cluster has no default partition, so a job that does not
name it is refused, and no accounting, so the profile's status queries must do without ``sacct``. The checks: the
same regenerated tables and figures as the local DAG test (tests/dag_checks.py, shared with
tests/test_pipeline.py); every job but the local rules was submitted with sbatch and ended in SLURM with status 0
(slurmctld's log); a second run has nothing to do. If SLURM cannot start, the tests fail with the reason and the
daemons' log tails; they never skip.
"""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from dag_checks import (N_SIMULATIONS, PRESETS, REFERENCE, REFERENCE_TABLES, REPO, check_table_matches_reference,
                        check_tables_and_figures, copy_workflow, job_counts, snakemake, snakemake_command)
from single_node import SingleNodeSlurm, SlurmStartError, die_with_parent

PROFILE = "profiles/slurm"
# The tiny DAG through the profile: 4.7-6.1 min on this project's 2-core machine (2026-12-14, four runs, the longer
# ones beside other engineers' jobs), 48 SLURM jobs of 7-15 s (the executor starts Snakemake twice in each) on 2
# CPUs; a profile that hangs (sacct on this cluster) fails here
DAG_TIMEOUT_S = 1200
LOCAL_RULES = set(re.search(r"^localrules:(.*)$", (REPO / "rules" / "common.smk").read_text(), re.M)
                  .group(1).replace(",", " ").split())


@pytest.fixture(scope="module")
def cluster():
    """The running cluster; stopped afterwards, with a teardown error if anything of it is still running."""
    # a short folder under /tmp, searchable by all: munged checks its socket's folder and the socket path's length
    folder = Path(tempfile.mkdtemp(prefix="sepipe-slurm-", dir="/tmp"))
    folder.chmod(0o755)
    slurm = SingleNodeSlurm(folder)
    try:
        failure = None
        try:
            slurm.start()
        except SlurmStartError as err:
            failure = str(err)
        if failure:
            pytest.fail(failure, pytrace=False)
        yield slurm
    finally:
        left = slurm.stop()
        shutil.rmtree(folder, ignore_errors=True)
        assert not left, f"still running after the test cluster was stopped: {left}"


def run_snakemake(work: Path, env: dict, *args: str, timeout_s: float) -> tuple[int, str, float]:
    """(status, output, wall seconds) of Snakemake in ``work``; on timeout SIGTERM (Snakemake then cancels its
    SLURM jobs), then SIGKILL, to its process group, and status None. It dies with this process too."""
    cmd, kw = snakemake_command(work, *args, env=env)
    start = time.monotonic()
    proc = subprocess.Popen(cmd, start_new_session=True, preexec_fn=die_with_parent, **kw)
    try:
        out, _ = proc.communicate(timeout=timeout_s)
        return proc.returncode, out, time.monotonic() - start
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            out, _ = proc.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, _ = proc.communicate()
        return None, out, time.monotonic() - start


@pytest.fixture(scope="module")
def slurm_dag(cluster, tmp_path_factory):
    """The tiny DAG through the SLURM profile in a fresh copy of the workflow: (workdir, output, env)."""
    work = copy_workflow(tmp_path_factory.mktemp("slurm_dag"))
    env = dict(cluster.env, SBATCH_PARTITION=cluster.partition)  # what the cluster's user sets: the partition
    status, out, wall = run_snakemake(work, env, "--profile", PROFILE, timeout_s=DAG_TIMEOUT_S)
    if status != 0:
        what = f"did not finish in {DAG_TIMEOUT_S} s" if status is None else f"failed with status {status}"
        pytest.fail(f"snakemake --profile {PROFILE} {what} after {wall:.0f} s on the test cluster.\n"
                    f"Snakemake's output (end):\n{out[-6000:]}\nThe cluster's logs:\n{cluster.log_tails()}",
                    pytrace=False)
    return work, out, env


def test_every_job_but_the_local_rules_went_through_slurm(cluster, slurm_dag):
    _, out, _ = slurm_dag
    counts = job_counts(out)
    remote = re.findall(r"^\s*rule (\w+):$", out, re.M)  # Snakemake's "rule X:" (submitted) / "localrule X:"
    local = re.findall(r"^\s*localrule (\w+):$", out, re.M)
    assert len(remote) + len(local) == sum(counts.values()), counts
    assert set(local) <= LOCAL_RULES and not set(remote) & LOCAL_RULES, (local, remote)
    assert remote.count("simulate_case") == N_SIMULATIONS
    jobids = re.findall(r"has been submitted with SLURM jobid (\d+)", out)
    assert len(jobids) == len(set(jobids)) == len(remote), (len(jobids), len(remote))
    # without accounting, sacct knows no job: slurmctld's own log says how each one ended
    log = cluster.logs["slurmctld"].read_text()
    ended = dict(re.findall(r"_job_complete: JobId=(\d+) WEXITSTATUS (\d+)", log))
    assert {j: ended.get(j) for j in jobids} == {j: "0" for j in jobids}
    assert f"Partition={cluster.partition}" in log
    # the profile's status command is squeue, and stays so (the executor falls back to sacct when squeue forgets
    # finished jobs too soon, MinJobAge, and sacct without accounting knows no job)
    assert "Falling back to 'sacct'" not in out


def test_second_run_has_nothing_to_do(slurm_dag):
    work, _, env = slurm_dag
    dry = snakemake(work, "-n", "--profile", PROFILE, env=env)
    assert dry.returncode == 0, dry.stdout[-3000:]
    assert "Nothing to be done" in dry.stdout, dry.stdout[-3000:]


def test_tables_and_figures_exist_with_expected_rows(slurm_dag):
    check_tables_and_figures(slurm_dag[0])


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("name", REFERENCE_TABLES)
def test_tables_match_committed_reference(slurm_dag, preset, name):
    check_table_matches_reference(slurm_dag[0] / "data" / "tables" / preset / f"{name}.csv",
                                  REFERENCE / preset / f"{name}.csv")
