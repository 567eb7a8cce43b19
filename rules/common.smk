# Shared by every stage: the validated settings, the code each stage depends on, wildcard constraints.
# Rules are verb_noun; each rule's script has the rule's name (workflow/scripts/<rule>.py) and calls library
# functions. Config files and the library modules a rule calls are its inputs, so editing a case reruns only
# what depends on it, and editing the physics reruns the simulations.
import os
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

validate(config, "../workflow/schemas/pipeline.schema.yaml")  # fills the schema's defaults, one clear error

PRESETS = config["presets"]
CASES = config["cases"]
OVERRIDES = list(config["overrides"])
SWEEP_VALUES = dict(config["sweep_values"] or {})  # case -> sweep values to run (tiny config)
ANALYSIS = config["analysis"]
# presets with their own constants, for the design figures (thesis_printed shares the thesis' constants)
DESIGN_PRESETS = [p for p in config.get("design_presets") or PRESETS if p in PRESETS]
TRANSIT = config["studies"]["transit"]
TRANSIT_CASES = list(TRANSIT["cases"])
CONTROL = config["studies"]["control"]
CONTROL_CASES = list(CONTROL["cases"])
PLANAR = config["studies"]["planar"]
PLANAR_CASES = list(PLANAR["cases"])
TIDES = config["studies"]["tides"]
TIDES_CASES = list(TIDES["cases"])
TRANSIT_RUNS = [(TRANSIT["preset"], case) for case in TRANSIT_CASES]
CONTROL_RUNS = [(CONTROL["preset"], case) for case in CONTROL_CASES]
PLANAR_RUNS = [(PLANAR["preset"], case) for case in PLANAR_CASES]
TIDES_RUNS = [(TIDES["preset"], case) for case in TIDES_CASES]
STUDY_RUNS = TRANSIT_RUNS + CONTROL_RUNS + PLANAR_RUNS + TIDES_RUNS  # (preset, case) beyond PRESETS x CASES
_missing = [f"presets: {p} (no conf/constants/{p}.yaml)" for p in PRESETS if not Path(f"conf/constants/{p}.yaml").is_file()]
_missing += [f"cases: {c} (no conf/case/{c}.yaml)" for c in CASES if not Path(f"conf/case/{c}.yaml").is_file()]
_missing += [f"studies: {p}, {c} (no conf/constants/{p}.yaml or conf/case/{c}.yaml)" for p, c in STUDY_RUNS
             if not (Path(f"conf/constants/{p}.yaml").is_file() and Path(f"conf/case/{c}.yaml").is_file())]
if _missing:
    raise WorkflowError(f"workflow/pipeline.yaml: {'; '.join(_missing)}")
PY = sys.executable  # the interpreter for shell: rules, never a bare `python` from PATH
# Snakemake sees a case's runs.csv, not its run files: a case whose run file was deleted, truncated or replaced
# gets an outdated runs.csv here (mtime set to the epoch), so it is simulated again (issue 13, item 2).
from sepipe.pipeline.files import outdated_run_lists

for _runs in outdated_run_lists("data/runs"):
    print(f"sepipe: {_runs.parent} has a missing or changed run file; the case will be simulated again",
          file=sys.stderr)
# Every sepipe.compose() of the jobs reads this workflow's conf/ (envvars: also passed on to cluster jobs).
os.environ["SEPIPE_CONF_DIR"] = str(Path(workflow.basedir) / "conf")
# A job stops when this Snakemake is gone, killed with SIGKILL (sepipe.pipeline.jobguard; on this host only).
from sepipe.pipeline import jobguard as _jobguard

os.environ[_jobguard.ENV] = _jobguard.stamp()


envvars:
    "SEPIPE_CONF_DIR",


CONF = "conf/config.yaml"
CONSTANTS = "conf/constants/{preset}.yaml"
METRICS = "data/metrics/{preset}"


def code(*packages):
    """Every module of the given sepipe subpackages (globbed: a new module cannot be left out)."""
    return sorted(str(p) for pkg in packages for p in Path("src/sepipe", pkg).rglob("*") if p.is_file()
                  and p.suffix in (".py", ".md") and "__pycache__" not in p.parts)


# simulate_case depends on the physics and the pipeline (and the package's top level)
SIM_CODE = code("physics", "pipeline") + ["src/sepipe/__init__.py", "src/sepipe/_version.py"]
ANALYSIS_CODE = code("analysis")
RENDERING_CODE = code("rendering")
FORENSICS_CODE = code("forensics")
# metric extraction is its own rule: editing it re-extracts without re-simulating
METRICS_CODE = ["src/sepipe/analysis/metrics.py", "src/sepipe/analysis/catalog.py",
                "src/sepipe/analysis/transit_metrics.py", "src/sepipe/analysis/control_metrics.py",
                "src/sepipe/analysis/planar_metrics.py"]

FIGURES = [f"4_{k:02d}" for k in range(1, 15)]
TABLES = ["table_4_1", "table_4_2", "table_4_3", "table_4_4", "design"]
FIGURE_CASES = ["baseline", "station_mass", "counterweight_mass", "climber_mass", "station_offset"]
FIGURE_FILES = expand("figures/{preset}/fig_{fig}.{ext}", preset=PRESETS, fig=FIGURES, ext=["png", "pdf"])
TABLE_FILES = expand("data/tables/{preset}/{table}.{ext}", preset=PRESETS, table=TABLES + ["convergence"],
                     ext=["csv", "md"])


def overrides_for(wildcards):
    """The Hydra overrides of one (preset, case): the global ones, then the study's, then the study's for the
    case (``case_overrides``)."""
    studies = [st for st in (TRANSIT, CONTROL, PLANAR, TIDES) if wildcards.case in st["cases"]]
    study = studies[0]["overrides"] if studies else []
    own = studies[0].get("case_overrides", {}).get(wildcards.case, []) if studies else []
    return OVERRIDES + list(study) + list(own)


def metrics_of(runs):
    """The per-case metrics tables of (preset, case) pairs."""
    return [f"data/metrics/{p}/{c}.csv" for p, c in runs]


wildcard_constraints:
    preset="|".join(sorted(set(PRESETS) | {p for p, _ in STUDY_RUNS})),
    case="|".join(sorted(set(CASES) | set(TRANSIT_CASES) | set(CONTROL_CASES) | set(PLANAR_CASES) | set(TIDES_CASES))),


localrules: all, extract_metrics, extract_convergence_metrics, extract_study_metrics, collect_catalog, make_tables


def metrics_outputs(runs):
    """The metrics tables of (preset, case) pairs: the CSV and the NetCDF of each case, in the order of runs.
    The CSVs are items of `snakemake --report` (workflow/report/metrics.rst), by preset and case."""
    csv = [report(path, caption="../workflow/report/metrics.rst", category=p, subcategory=c,
                  labels={"table": "metrics of every run"}) for path, (p, c) in zip(metrics_of(runs), runs)]
    return {"csv": csv, "nc": [f"data/metrics/{p}/{c}.nc" for p, c in runs]}


def case_metrics(case):
    """The metrics table of one case of the rule's preset (rule extract_metrics' output)."""
    return METRICS_CSV.replace("{case}", case)


# Items of `snakemake --report report.html` (rules/report.smk): outputs wrapped in report(...) with a caption of
# workflow/report/ (a caption's path is relative to the rule's own file in rules/), category the preset (or the
# design, the reproduction report, the studies) and subcategory the case.
from sepipe.rendering.figure_catalog import by_id as _thesis_figure

TABLE_CASES = {"table_4_1": "station_mass", "table_4_2": "station_mass", "table_4_3": "climber_mass",
               "table_4_4": "counterweight_mass", "design": "design", "convergence": "convergence"}


def report_figure(path, fig):
    """The PNG of thesis figure ``fig`` ("4_01") as a report item: category its preset, subcategory its case."""
    spec = _thesis_figure(fig)
    return report(path, caption="../workflow/report/thesis_figure.rst", category="{preset}",
                  subcategory=spec.case or "design",  # drawn from the preset alone: beside the design table
                  labels={"figure": f"Fig. 4.{spec.number}", "shows": spec.caption, "thesis": spec.numbers})


def report_table(path, table):
    """A table's CSV as a report item: category its preset, subcategory the case it is computed from."""
    return report(path, caption="../workflow/report/thesis_table.rst", category="{preset}",
                  subcategory=TABLE_CASES[table], labels={"table": table.replace("table_", "Table ").replace("_", ".")})


def report_design(path, label):
    """A chapter-2 design figure as a report item (category "design")."""
    return report(path, caption="../workflow/report/design_figure.rst", category="design", subcategory="chapter 2",
                  labels={"figure": label})


def report_item(path, subcategory, label, caption="../workflow/report/report_item.rst"):
    """An output of the report stage as an item of the category "reproduction report"."""
    return report(path, caption=caption, category="reproduction report", subcategory=subcategory,
                  labels={"item": label})


def report_study(path, study, label):
    """An output of a study as a report item: category "studies", subcategory the study."""
    return report(path, caption="../workflow/report/studies_item.rst", category="studies", subcategory=study,
                  labels={"item": label})
