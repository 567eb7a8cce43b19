# sepipe: full reproduction of the thesis' Tables 4.1-4.4 and Figures 4.1-4.14 (`snakemake -j2`).
# Rules are verb_noun; each rule's script has the rule's name (workflow/scripts/<rule>.py) and calls
# library functions. Config files are rule inputs, so editing a case reruns only what depends on it.
import sys
from pathlib import Path

configfile: "workflow/pipeline.yaml"

PRESETS = config["presets"]
CASES = config["cases"]
OVERRIDES = list(config.get("overrides", []))
PY = sys.executable

wildcard_constraints:
    preset="|".join(PRESETS),
    case="|".join(CASES),

localrules: all, collect_catalog


def case_inputs(wc):
    return ["conf/config.yaml", f"conf/constants/{wc.preset}.yaml", f"conf/case/{wc.case}.yaml"]


rule all:
    input:
        "data/catalog.csv",


rule simulate_case:
    input:
        case_inputs,
    output:
        "data/runs/{preset}/{case}/catalog.csv",
    log:
        "logs/simulate_case/{preset}/{case}.log",
    params:
        overrides=OVERRIDES,
    script:
        "workflow/scripts/simulate_case.py"


rule collect_catalog:
    input:
        expand("data/runs/{preset}/{case}/catalog.csv", preset=PRESETS, case=CASES),
    output:
        "data/catalog.csv",
    log:
        "logs/collect_catalog.log",
    script:
        "workflow/scripts/collect_catalog.py"
