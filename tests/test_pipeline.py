"""The Snakemake DAG end to end on the tiny config (tests/pipeline_tiny.yaml), in a copy of the workflow.

The workflow (Snakefile, conf/, workflow/, rules/, profiles/, src/) is copied to a temporary folder and run with
``python -m snakemake -j2 --configfile pipeline_tiny.yaml`` there; ``SEPIPE_CONF_DIR`` points the jobs at the
copied conf/. Both presets, every case but climber_position, N = 2, 2 h runs at 5 min, reduced sweeps: the
DAG takes about 30 s on 2 idle cores (jobs are dominated by Python start-up), the whole module about 40 s.
A 2 h run is shorter than the 5.5 h first period, so the tiny tables' T_s sit at the 2 h window bound: they
check the pipeline's reproducibility, not the physics (the full tables in data/tables/ do that).

Regenerated tables are compared with the committed ones in ``data/reference/tiny/{preset}/``. After an
intended change of the physics or of a table, regenerate them with
``SEPIPE_UPDATE_REFERENCE=1 .venv/bin/pytest tests/test_pipeline.py`` and commit the diff with the change.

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
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from sepipe.analysis.tables import NOISE_KM

REPO = Path(__file__).resolve().parents[1]
TINY = REPO / "tests" / "pipeline_tiny.yaml"
_TINY_CFG = yaml.safe_load(TINY.read_text())
# simulate_case jobs of the tiny DAG: every preset x every case, and each study's cases under its preset
N_SIMULATIONS = (len(_TINY_CFG["presets"]) * len(_TINY_CFG["cases"])
                 + sum(len(study["cases"]) for study in _TINY_CFG["studies"].values()))
REFERENCE = REPO / "data" / "reference" / "tiny"
PRESETS = ("thesis", "consistent")
REFERENCE_TABLES = ("table_4_1", "table_4_2", "table_4_3", "table_4_4", "design", "convergence",
                    "convergence_summary")
RTOL, ATOL = 1e-6, 1e-6
TIMEOUT_S = 600


def snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    """``python -m snakemake ARGS --configfile pipeline_tiny.yaml`` in ``workdir``; stdout+stderr merged."""
    env = dict(os.environ, SEPIPE_CONF_DIR=str(workdir / "conf"))
    return subprocess.run([sys.executable, "-m", "snakemake", *args, "--configfile", "pipeline_tiny.yaml"],
                          cwd=workdir, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=TIMEOUT_S)


def job_counts(output: str) -> dict[str, int]:
    """Rule -> job count from Snakemake's "Job stats" table ({} when there is nothing to do)."""
    counts = {}
    if "Job stats:" not in output:
        return counts
    for line in output.split("Job stats:", 1)[1].splitlines()[3:]:
        m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not m:
            break
        counts[m.group(1)] = int(m.group(2))
    counts.pop("total", None)
    return counts


@pytest.fixture(scope="module")
def dag(tmp_path_factory):
    """The tiny DAG run twice in a fresh copy of the workflow: (workdir, first run, second run)."""
    work = tmp_path_factory.mktemp("dag")
    shutil.copy2(REPO / "Snakefile", work / "Snakefile")
    shutil.copy2(TINY, work / "pipeline_tiny.yaml")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    # src/ only as files that rules may list as inputs; the jobs import the installed (editable) sepipe
    for folder in ("conf", "workflow", "rules", "profiles", "src"):
        if (REPO / folder).is_dir():
            shutil.copytree(REPO / folder, work / folder, ignore=ignore)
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
    work = dag[0]
    for preset in PRESETS:
        tables = work / "data" / "tables" / preset
        t41 = pd.read_csv(tables / "table_4_1.csv")
        assert t41["m_s_t"].tolist() == [50.0, 200.0, 500.0]  # the tiny station_mass sweep
        assert t41["T_s_thesis_h"].tolist() == [4.53, 4.80, 5.33]  # Table 4.1
        assert pd.read_csv(tables / "table_4_2.csv")["A_s_thesis_km"].tolist() == [2.2, 2.65, 3.85]
        assert pd.read_csv(tables / "table_4_3.csv")["m_e_kg"].tolist() == [100.0, 500.0, 1000.0]
        t44 = pd.read_csv(tables / "table_4_4.csv")
        assert t44["m_c_thesis_t"].tolist() == [330.0] * 3 + [300.0, 313.5, 346.5, 360.0]  # Table 4.4
        conv = pd.read_csv(tables / "convergence.csv")
        # both bases' runs, the FEM runs, the linear modes of three bases at the runs' N and of the FEM at as
        # many elements (>= 2) and on the reference meshes, and the extrapolation of the two finest
        assert conv.groupby("source", sort=False)["resolution"].apply(list).to_dict() == {
            "assumed_modes_simulated": [1, 2, 3], "legendre_simulated": [1, 2, 3], "fem_simulated": [25, 50],
            "sine_linear_modes": [1, 2, 3], "legendre_linear_modes": [1, 2, 3], "legendre_log_linear_modes": [1, 2, 3],
            "fem_linear_modes": [2, 3, 100, 200], "fem_extrapolated": [200]}
        summary = pd.read_csv(tables / "convergence_summary.csv")
        assert set(summary["source"]) == {"assumed_modes_simulated", "legendre_simulated", "sine_linear_modes",
                                          "legendre_linear_modes", "legendre_log_linear_modes"}
        assert (tables / "table_4_1.md").read_text().startswith("**Table 4.1")
        for k in range(1, 15):
            for ext in ("png", "pdf"):
                assert (work / "figures" / preset / f"fig_4_{k:02d}.{ext}").stat().st_size > 1000
        assert (work / "figures" / preset / "convergence.png").exists()
    for name in ("area_tension", "counterweight_mass"):
        assert (work / "figures" / "design" / f"{name}.pdf").exists()
    catalog = pd.read_csv(work / "data" / "catalog.csv")
    # presets x runs of the tiny sweeps, then the studies' runs: transit (1 + 1 + 1 + 2 + 2), control (3 + 2 + 2),
    # planar (2 + 2 + 1 + 2 + 1 + 1)
    assert len(catalog) == 2 * (1 + 3 + 4 + 3 + 1 + 3 + 3 + 2) + 7 + 7 + 9
    for name in ("transit_timeline", "transit_amplitude", "transit_stress", "control_damping",
                 "control_controlled", "planar_libration", "planar_residual", "planar_periods"):
        assert (work / "figures" / "studies" / f"{name}.png").stat().st_size > 1000, name
    studies = (work / "report" / "STUDIES.md").read_text()
    assert "## Moving climbers" in studies and "Edwards" in studies
    planar = studies[studies.index("## The ribbon in the equatorial plane"):]
    assert "Not computed" not in planar  # every planar case, table and figure of the tiny DAG is there


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("name", REFERENCE_TABLES)
def test_tables_match_committed_reference(dag, preset, name):
    produced = dag[0] / "data" / "tables" / preset / f"{name}.csv"
    reference = REFERENCE / preset / f"{name}.csv"
    if os.environ.get("SEPIPE_UPDATE_REFERENCE") == "1":
        reference.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(produced, reference)
        pytest.skip(f"reference {reference} rewritten")
    ours, ref = pd.read_csv(produced), pd.read_csv(reference)
    assert list(ours.columns) == list(ref.columns)
    assert len(ours) == len(ref)
    # an amplitude at rest (the consistent preset's exact equilibrium) is integration noise, 5e-6 to 2e-5 km
    # here, whose digits change with the compiled kernel's round-off: it must stay noise (below NOISE_KM), and
    # what is derived from it (its deviation from the thesis) is not compared
    at_rest = {c: ref[c].to_numpy(float) < NOISE_KM for c in ref.columns if c.startswith("A_") and c.endswith("_km")}
    for col in ref.columns:
        if pd.api.types.is_numeric_dtype(ref[col]):
            x, y = ours[col].to_numpy(float), ref[col].to_numpy(float)
            amplitude = next((c for c in at_rest if col.startswith(c[: -len("_km")])), None)
            if amplitude is not None:
                noise = at_rest[amplitude]
                if col == amplitude:
                    assert (x[noise] < NOISE_KM).all(), f"{preset}/{name}.csv column {col}: {x[noise]} not at rest"
                x, y = x[~noise], y[~noise]
            np.testing.assert_allclose(x, y, rtol=RTOL, atol=ATOL, err_msg=f"{preset}/{name}.csv column {col}")
        else:
            assert ours[col].astype(str).tolist() == ref[col].astype(str).tolist(), col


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
