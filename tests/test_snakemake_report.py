"""`snakemake --report report.html`: the reproduction's figures and tables are report items with captions, grouped
by preset and case (rules/*.smk wrap them in report(...), rules/common.smk has the helpers, captions are in
workflow/report/).

The full DAG (workflow/pipeline.yaml) in a copy of the workflow, without running it: every output file the DAG
lists (`snakemake --summary`) is made as a small placeholder, then Snakemake builds the HTML report, whose
`categories` and `results` (JSON in the page) are read back. About 10 s; no simulation.
"""
import base64
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
CFG = yaml.safe_load((REPO / "workflow" / "pipeline.yaml").read_text())
PRESETS = CFG["presets"]
# presets only a study runs under (the tides study's earth preset): their runs' metrics are report items too
STUDY_PRESETS = {st["preset"] for st in CFG["studies"].values()} - set(PRESETS)
FIGURES = [f"4_{k:02d}" for k in range(1, 15)]
TABLES = ["table_4_1", "table_4_2", "table_4_3", "table_4_4", "design", "convergence"]
# the case whose run each thesis figure draws (sepipe.rendering.figure_catalog); Fig. 4.13 is drawn from no run:
# it is under "design" with the design table (issue 25, item 9: not a second "design (no run)")
FIGURE_CASE = {"4_01": "station_mass", "4_03": "station_mass", "4_05": "baseline", "4_06": "counterweight_mass",
               "4_10": "climber_mass", "4_13": "design", "4_14": "station_offset"}
PNG_1PX = base64.b64decode("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=")


def snakemake(work: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, SEPIPE_CONF_DIR=str(work / "conf"))
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=work, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=120)


def page_json(html: str, name: str):
    """The JSON value the report page assigns to ``var <name> = ...``."""
    start = html.index(f"var {name} = {{") + len(f"var {name} = ")  # an object, not the JS libraries' var
    return json.JSONDecoder().raw_decode(html, start)[0]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """(categories, results, output files of the DAG) of `snakemake --report` on placeholder outputs."""
    work = tmp_path_factory.mktemp("report")
    shutil.copy2(REPO / "Snakefile", work / "Snakefile")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    for folder in ("conf", "workflow", "rules", "src"):  # src/: the code inputs the rules glob
        shutil.copytree(REPO / folder, work / folder, ignore=ignore)
    summary = snakemake(work, "--summary")
    assert summary.returncode == 0, summary.stderr[-3000:]
    outputs = [line.split("\t")[0] for line in summary.stdout.splitlines()[1:] if "\t" in line]
    assert outputs, summary.stdout[-2000:]
    for name in outputs:
        path = work / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(PNG_1PX if path.suffix == ".png" else b"a,b\n1,2\n")
    built = snakemake(work, "--report", "report.html")
    assert built.returncode == 0, built.stderr[-3000:]
    html = (work / "report.html").read_text()
    return page_json(html, "categories"), page_json(html, "results"), outputs


def test_categories_are_the_presets_and_the_report_studies_design(report):
    categories, _, _ = report
    assert set(categories) == {*PRESETS, *STUDY_PRESETS, "design", "reproduction report", "studies"}
    for preset in PRESETS:
        assert {"station_mass", "counterweight_mass", "climber_mass", "station_offset", "baseline", "convergence",
                "design"} <= set(categories[preset]), (preset, sorted(categories[preset]))
        assert not [c for c in categories[preset] if c.startswith("design") and c != "design"], preset


def test_every_thesis_figure_is_an_item_under_its_preset_and_case(report):
    categories, results, _ = report
    for preset in PRESETS:
        for fig in FIGURES:
            path = f"figures/{preset}/fig_{fig}.png"
            assert path in results, path
            assert results[path]["labels"]["figure"] == f"Fig. {fig[0]}.{int(fig[2:])}"
            if fig in FIGURE_CASE:
                assert path in categories[preset][FIGURE_CASE[fig]], (path, FIGURE_CASE[fig])
        # the caption names the preset (the template's wildcard is filled in)
        assert f">{preset}<" in results[f"figures/{preset}/fig_4_01.png"]["caption"]


def test_every_figure_and_table_of_the_dag_is_an_item_with_a_caption(report):
    _, results, outputs = report
    wanted = [p for p in outputs if p.endswith(".png")]  # every figure the DAG makes
    wanted += [f"data/tables/{p}/{t}.csv" for p in PRESETS for t in TABLES]
    wanted += [p for p in outputs if p.startswith("data/metrics/") and p.endswith(".csv")]
    wanted += ["report/REPRODUCTION.md", "report/STUDIES.md", "data/report/thesis_tables.csv"]
    assert sorted(set(wanted) - set(results)) == []
    assert [p for p, r in results.items() if not r.get("caption")] == []
