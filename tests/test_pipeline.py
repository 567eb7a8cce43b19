"""The Snakemake DAG end to end on the tiny config (tests/pipeline_tiny.yaml), in a copy of the workflow.

The workflow (Snakefile, conf/, workflow/, rules/, profiles/, src/) is copied to a temporary folder and run with
``python -m snakemake -j2 --configfile pipeline_tiny.yaml`` there; ``SEPIPE_CONF_DIR`` points the jobs at the
copied conf/. Both presets, every case but climber_position, N = 2, 2 h runs at 5 min, reduced sweeps: the
DAG takes about 30 s on 2 idle cores (jobs are dominated by Python start-up), the whole module about 40 s.
A 2 h run is shorter than the 5.5 h first period, so the tiny tables' T_s sit at the 2 h window bound: they
check the pipeline's reproducibility, not the physics (the full tables in data/tables/ do that).

Regenerated tables are compared with the committed ones in ``data/reference/tiny/{preset}/``. The copy, the
run and the checks are in tests/dag_checks.py, shared with the same DAG run through the SLURM profile on a real
SLURM (tests/slurm/test_slurm_dag.py, ``make test-slurm``). After an intended change of the physics or of a
table, regenerate them with ``SEPIPE_UPDATE_REFERENCE=1 .venv/bin/pytest tests/test_pipeline.py`` and commit the
diff with the change.

Tolerance: rtol = 1e-6, atol = 1e-6 (in each column's unit: km, h, t, kN, %). The runs integrate with
rtol = 1e-9 and atol = 1e-4 m (1e-7 km); equilibria and linear modes are solved to round-off; periods are
least-squares fits and amplitudes extremes of the same samples. A rebuild on the same software stack
reproduces the files bit for bit; another BLAS or numpy changes summation order at ~1e-13, which the
adaptive step control amplifies at most to the integrator tolerance (~1e-9). 1e-6 leaves a margin of 1000
and still fails on any change of an input by more than about one part in a million. atol covers the
consistent preset's runs at rest: round-off "amplitudes" of ~1e-7 km that are not reproducible (their
periods are NaN in the tables for that reason).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from dag_checks import (N_SIMULATIONS, PRESETS, REFERENCE, REFERENCE_TABLES, REPO, check_table_matches_reference,
                        check_tables_and_figures, copy_workflow, job_counts, snakemake)


@pytest.fixture(scope="module")
def dag(tmp_path_factory):
    """The tiny DAG run twice in a fresh copy of the workflow: (workdir, first run, second run)."""
    work = copy_workflow(tmp_path_factory.mktemp("dag"))
    first = snakemake(work, "-j2")
    assert first.returncode == 0, first.stdout[-6000:]
    second = snakemake(work, "-j2")
    return work, first, second


def test_dag_runs_and_second_run_has_nothing_to_do(dag):
    _, first, second = dag
    counts = job_counts(first.stdout)
    for rule in ("simulate_case", "extract_metrics", "collect_catalog", "make_tables", "compute_convergence",
                 "plot_convergence", "plot_figures", "plot_design_figures"):
        assert counts.get(rule, 0) >= 1, f"{rule} did not run: {counts}"
    assert counts["simulate_case"] == N_SIMULATIONS  # every preset x every case of the tiny config
    assert second.returncode == 0, second.stdout[-3000:]
    reasons = [line.strip() for line in second.stdout.splitlines()
               if re.match(r"\s*(local)?rule \w+:|\s*reason:", line)]
    assert "Nothing to be done" in second.stdout, "second run is not empty:\n" + "\n".join(reasons)


def test_tables_and_figures_exist_with_expected_rows(dag):
    check_tables_and_figures(dag[0])


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("name", REFERENCE_TABLES)
def test_tables_match_committed_reference(dag, preset, name):
    produced = dag[0] / "data" / "tables" / preset / f"{name}.csv"
    reference = REFERENCE / preset / f"{name}.csv"
    if os.environ.get("SEPIPE_UPDATE_REFERENCE") == "1":
        reference.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(produced, reference)
        pytest.skip(f"reference {reference} rewritten")
    check_table_matches_reference(produced, reference)


def dry_run_after_editing(work: Path, relpath: str) -> subprocess.CompletedProcess:
    """``snakemake -n`` with a comment appended to ``relpath``; the file and its mtime are restored after.

    Snakemake >= 9.18 compares checksums of small inputs, so a bare ``touch`` (same content) reruns nothing.
    """
    path = work / relpath
    text, before = path.read_bytes(), path.stat()
    try:
        path.write_bytes(text + b"# edited by tests/test_pipeline.py\n")
        return snakemake(work, "-n")
    finally:
        path.write_bytes(text)
        os.utime(path, ns=(before.st_atime_ns, before.st_mtime_ns))


def test_editing_a_case_reruns_only_its_dependents(dag):
    """An edit of conf/case/climber_mass.yaml reruns that case under each preset and what reads it: tables,
    figures, catalog (and the report), not the other cases, the convergence study or the design figures.
    """
    work = dag[0]
    dry = dry_run_after_editing(work, "conf/case/climber_mass.yaml")
    assert dry.returncode == 0, dry.stdout[-3000:]
    counts = job_counts(dry.stdout)
    assert counts.get("simulate_case") == len(PRESETS), counts  # climber_mass under each preset only
    assert counts.get("extract_metrics") == 1, counts  # the thesis cases' metrics (one job for all of them)
    assert counts.get("make_tables") == len(PRESETS) and counts.get("plot_figures") == len(PRESETS)
    assert counts.get("collect_catalog") == 1
    for rule in ("compute_convergence", "plot_convergence", "plot_design_figures", "extract_convergence_metrics",
                 "extract_study_metrics", "plot_transit", "plot_control"):
        assert rule not in counts, counts
    assert "case=climber_mass" in dry.stdout and "case=station_mass" not in dry.stdout
    assert "Nothing to be done" in snakemake(work, "-n").stdout  # restored: up to date again


def test_editing_the_metrics_reextracts_without_resimulating(dag):
    """sepipe/analysis/metrics.py is an input of the metric extractions only: an edit re-extracts every case's
    periods and amplitudes (three jobs: thesis cases, convergence cases, studies' cases) and rebuilds what reads
    them, but reruns no simulation."""
    dry = dry_run_after_editing(dag[0], "src/sepipe/analysis/metrics.py")
    assert dry.returncode == 0, dry.stdout[-3000:]
    counts = job_counts(dry.stdout)
    for rule in ("extract_metrics", "extract_convergence_metrics", "extract_study_metrics"):
        assert counts.get(rule) == 1, counts
    assert "simulate_case" not in counts, counts
    metrics = {line.split("data/metrics/", 1)[1].strip(",") for line in dry.stdout.split()
               if line.startswith("data/metrics/") and line.strip(",").endswith(".csv")}
    assert len(metrics) == N_SIMULATIONS, sorted(metrics)  # every case's table, each from one of the three


def test_slurm_profile_dry_run(dag):
    """The SLURM profile parses and plans every job without sbatch on this machine."""
    dry = snakemake(dag[0], "-n", "--forceall", "--profile", "profiles/slurm")
    assert dry.returncode == 0, dry.stdout[-3000:]
    assert "Using profile profiles/slurm" in dry.stdout
    assert job_counts(dry.stdout).get("simulate_case") == N_SIMULATIONS


def test_lint_of_the_snakefile_is_clean_but_for_conda(dag):
    """``snakemake --lint``: the Snakefile's only lints are the per-rule conda/container advice (the project
    runs in its own venv). Lints of included files (rules/*.smk) belong to their authors and are skipped."""
    out = snakemake(dag[0], "--lint").stdout
    problems, current = [], None
    for line in out.splitlines():
        if line.startswith("Lints for"):
            current = line if re.search(r"[/ ]Snakefile\)?:$", line) else None
        elif current and line.strip().startswith("* ") and "conda environment or container" not in line:
            problems.append(f"{current} {line.strip()}")
    assert "Lints for rule simulate_case" in out
    assert not problems, "\n".join(problems)


def test_every_thesis_figure_names_an_existing_sweep_member():
    """plotting.FIGURES -> file names via runner.member_label match the members of the full case sweeps,
    e.g. Fig. 4.6 (m_c = 300 t) is counterweight_mass/scale-0.909091.nc."""
    import yaml

    from sepipe.pipeline.runner import member_label
    from sepipe.rendering.figures import FIGURES

    assert sorted(FIGURES) == [f"4_{k:02d}" for k in range(1, 15)]
    for fig_id, spec in FIGURES.items():
        if spec.case is None:
            continue
        sweep = yaml.safe_load((REPO / "conf" / "case" / f"{spec.case}.yaml").read_text()).get("sweep") or {}
        if spec.value is None:
            assert not sweep, fig_id
            continue
        labels = [member_label(sweep["key"], v) for v in sweep["values"]]
        assert member_label(sweep["key"], spec.value) in labels, (fig_id, labels)
    assert member_label("counterweight.scale", FIGURES["4_06"].value) == "scale-0.909091"


# Issue 25, item 2: `make reproduce` brings back whatever was deleted by hand or left by an interrupted
# `--forcerun`, complete and consistent. Both tests change the module's DAG copy and end with it rebuilt.
def make_reproduce(work: Path, env=None) -> subprocess.CompletedProcess:
    """The Makefile's reproduce steps in ``work``: unlock_stale, then workflow/reproduce.py running snakemake
    with the Makefile's RESUME flags (and the tiny config)."""
    import sys

    from dag_checks import snakemake_command
    from test_reproduce_resume import _resume_flags

    unlock = subprocess.run([sys.executable, str(REPO / "workflow" / "unlock_stale.py"),
                             str(Path(sys.executable).parent / "snakemake")], cwd=work, capture_output=True,
                            text=True, timeout=120)
    assert unlock.returncode == 0, unlock.stdout + unlock.stderr
    cmd, kw = snakemake_command(work, "-j2", *_resume_flags(), env=env)
    cmd = [sys.executable, str(REPO / "workflow" / "reproduce.py"), *cmd]
    return subprocess.run(cmd, timeout=1200, **kw)


def snapshot(work: Path) -> dict:
    """What a reproduction must give back: the catalog's rows (by path), every table, the run lists."""
    import pandas as pd

    catalog = pd.read_csv(work / "data" / "catalog.csv").sort_values("path").reset_index(drop=True)
    tables = {str(p.relative_to(work)): pd.read_csv(p) for p in sorted((work / "data" / "tables").rglob("*.csv"))}
    runs = {str(p.relative_to(work)): sorted(pd.read_csv(p)["label"]) for p in (work / "data" / "runs").rglob("runs.csv")}
    return {"catalog": catalog.drop(columns=["rhs_evaluations"], errors="ignore"), "tables": tables, "runs": runs}


def check_complete_and_consistent(work: Path, before: dict) -> None:
    import pandas as pd

    after = snapshot(work)
    assert after["runs"] == before["runs"]
    assert after["tables"].keys() == before["tables"].keys()
    for name, table in before["tables"].items():
        pd.testing.assert_frame_equal(after["tables"][name], table, check_exact=False, rtol=1e-9, atol=1e-12)
    pd.testing.assert_frame_equal(after["catalog"], before["catalog"], check_exact=False, rtol=1e-9, atol=1e-12)
    for runs_csv in (work / "data" / "runs").rglob("runs.csv"):  # every listed run file is there, whole
        for row in pd.read_csv(runs_csv).itertuples():
            assert (work / row.path).stat().st_size == row.bytes, row.path
    for path in pd.read_csv(work / "data" / "catalog.csv")["path"]:
        assert (work / path).is_file(), path
    assert not list((work / "data").rglob(".*.tmp"))
    incomplete = work / ".snakemake" / "incomplete"
    assert not (incomplete.is_dir() and any(incomplete.iterdir()))
    assert "Nothing to be done" in snakemake(work, "-n").stdout
    check_tables_and_figures(work)


@pytest.mark.slow
def test_make_reproduce_rebuilds_what_was_deleted_by_hand(dag):
    work = dag[0]
    before = snapshot(work)
    shutil.rmtree(work / "data" / "runs" / "thesis" / "baseline")
    (work / "data" / "metrics" / "consistent" / "station_mass.csv").unlink()
    (work / "figures" / "thesis" / "fig_4_05.png").unlink()
    (work / "data" / "runs" / "consistent" / "counterweight_mass" / "scale-0.95.nc").unlink()  # one run of a sweep
    res = make_reproduce(work)
    assert res.returncode == 0, res.stdout[-3000:]
    assert res.stdout.splitlines()[-1].startswith("reproduce: done, ")
    for path in ("data/runs/thesis/baseline/run.nc", "data/metrics/consistent/station_mass.csv",
                 "figures/thesis/fig_4_05.png", "data/runs/consistent/counterweight_mass/scale-0.95.nc"):
        assert (work / path).is_file(), path
    check_complete_and_consistent(work, before)
    report = snakemake(work, "--report", "report.html")
    assert report.returncode == 0 and (work / "report.html").stat().st_size > 10000, report.stdout[-3000:]


@pytest.mark.slow
def test_make_reproduce_completes_an_interrupted_forcerun(dag, tmp_path):
    import signal

    from dag_checks import snakemake_command

    from sepipe.pipeline import testhooks

    work = dag[0]
    before = snapshot(work)
    started = tmp_path / "write-started"  # the job holds in its first run file's write (pipeline.testhooks)
    cmd, kw = snakemake_command(work, "data/runs/thesis/station_mass/runs.csv", "-j1", "--forcerun", "simulate_case",
                                env={testhooks.WRITE_STARTED: str(started)})
    proc = subprocess.Popen(cmd, start_new_session=True, **kw)
    try:
        deadline = time.monotonic() + 300
        while not started.exists() and time.monotonic() < deadline:
            assert proc.poll() is None, proc.stdout.read()[-3000:]
            time.sleep(0.05)
        assert started.exists(), "the forced job never wrote"
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C in the terminal: Snakemake and its job
        started.unlink()  # let the write go on: it ends in the interrupt, as a real one would
        proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        proc.stdout.close()
    assert not (work / "data" / "runs" / "thesis" / "station_mass" / "runs.csv").exists()  # removed by Snakemake
    # what the issue saw: Snakemake alone leaves the missing intermediate missing, its readers being up to date
    assert "Nothing to be done" in snakemake(work, "-n", "--rerun-incomplete").stdout
    res = make_reproduce(work)
    assert res.returncode == 0, res.stdout[-3000:]
    assert "outputs missing" in res.stdout.splitlines()[0]
    check_complete_and_consistent(work, before)
