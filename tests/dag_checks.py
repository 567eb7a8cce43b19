"""The tiny DAG (tests/pipeline_tiny.yaml) in a copy of the workflow, and the checks of what it regenerates.

Shared by the DAG tests: tests/test_pipeline.py runs it locally (``snakemake -j2``), tests/slurm/test_slurm_dag.py
through ``profiles/slurm`` on a throw-away SLURM; both check the same tables and figures with the functions here.
The tolerances of the comparison with the committed reference tables are explained in tests/test_pipeline.py.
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
# what a copy of the workflow holds besides the Snakefile and the tiny config; src/ only as files that rules list
# as inputs (the jobs import the installed, editable sepipe)
WORKFLOW_FOLDERS = ("conf", "workflow", "rules", "profiles", "src")


def copy_workflow(dst) -> Path:
    """A fresh copy of the workflow (Snakefile, tiny config, conf, workflow, rules, profiles, src) in ``dst``."""
    dst = Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    shutil.copy2(REPO / "Snakefile", dst / "Snakefile")
    shutil.copy2(TINY, dst / "pipeline_tiny.yaml")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    for folder in WORKFLOW_FOLDERS:
        shutil.copytree(REPO / folder, dst / folder, ignore=ignore)
    return dst


def snakemake_command(work, *args, env=None):
    """(argv, subprocess keywords) of ``python -m snakemake ARGS --configfile pipeline_tiny.yaml`` in ``work``;
    ``SEPIPE_CONF_DIR`` points the jobs at the copy's conf/, ``env`` adds variables; stdout+stderr merged."""
    env = dict(os.environ, SEPIPE_CONF_DIR=str(Path(work) / "conf"), **(env or {}))
    cmd = [sys.executable, "-m", "snakemake", *args, "--configfile", "pipeline_tiny.yaml"]
    return cmd, dict(cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def snakemake(work: Path, *args: str, env=None, timeout=TIMEOUT_S) -> subprocess.CompletedProcess:
    """Run ``python -m snakemake ARGS --configfile pipeline_tiny.yaml`` in ``work`` (see snakemake_command)."""
    cmd, kw = snakemake_command(work, *args, env=env)
    return subprocess.run(cmd, timeout=timeout, **kw)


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


def check_tables_and_figures(work: Path) -> None:
    """The tiny DAG's tables have the tiny sweeps' rows and the thesis' numbers, every figure is drawn, the
    catalog has every run and the studies' report every section."""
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
    # planar (2 + 2 + 1 + 2 + 1 + 1), tides (1)
    assert len(catalog) == 2 * (1 + 3 + 4 + 3 + 1 + 3 + 3 + 2) + 7 + 7 + 9 + 1
    for name in ("transit_timeline", "transit_amplitude", "transit_stress", "control_damping",
                 "control_controlled", "planar_libration", "planar_residual", "planar_periods", "tides_periods",
                 "tides_response"):
        assert (work / "figures" / "studies" / f"{name}.png").stat().st_size > 1000, name
    studies = (work / "report" / "STUDIES.md").read_text()
    assert "## Moving climbers" in studies and "Edwards" in studies
    tides_at = studies.index("## The Moon's and the Sun's tides")
    planar = studies[studies.index("## The ribbon in the equatorial plane"):tides_at]
    assert "Not computed" not in planar  # every planar case, table and figure of the tiny DAG is there
    assert "Not computed" not in studies[tides_at:]  # the tides tables, figures and the 30 h month run


def check_table_matches_reference(produced: Path, reference: Path) -> None:
    """A regenerated table against the committed one: same columns and rows, numbers to RTOL/ATOL."""
    label = f"{produced.parent.name}/{produced.name}"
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
                    assert (x[noise] < NOISE_KM).all(), f"{label} column {col}: {x[noise]} not at rest"
                x, y = x[~noise], y[~noise]
            np.testing.assert_allclose(x, y, rtol=RTOL, atol=ATOL, err_msg=f"{label} column {col}")
        else:
            assert ours[col].astype(str).tolist() == ref[col].astype(str).tolist(), col
