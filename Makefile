# Two commands on a fresh machine: `make reproduce` and `make test`. Both create .venv when missing and
# install the project (with the pipeline and test extras) from this repository's own files.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.sepipe-installed
JOBS   ?= 2
# one BLAS thread per process unless the caller sets it: the fast tests run two workers on the 2 cores, and
# OpenBLAS' own threads on top of them oversubscribe the cores (Snakemake sets them per job to the job's threads)
export OPENBLAS_NUM_THREADS ?= 1
export OMP_NUM_THREADS ?= 1

.PHONY: setup test test-fast test-all test-slurm reproduce bench lint clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[pipeline,test]"
	touch $(STAMP)

setup: $(STAMP)

# the full suite (what CI runs); test-fast: the development loop without the tests marked slow (tests/conftest.py:
# the DAG, CLI, reduced-grid and long integration tests), at most 90 s on 2 cores with warm caches
test: setup
	$(PY) -m pytest -q

test-fast: setup
	$(PY) -m pytest -q -m "not slow" -n 2

test-all: test

# The tiny DAG through profiles/slurm on a real, throw-away single-node SLURM that the test starts and stops
# (tests/slurm/, never part of `make test`). Needs root and Debian's slurm-wlm and munge, installed here with
# apt-get only when their programs are missing; the test fails (never skips) when SLURM cannot start.
SLURM_PROGRAMS := munged slurmctld slurmd sbatch squeue sinfo scontrol scancel srun
SLURM_PACKAGES := slurm-wlm munge
test-slurm: setup
	@PATH="$$PATH:/usr/sbin:/sbin"; missing=""; \
	for p in $(SLURM_PROGRAMS); do command -v $$p >/dev/null || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "test-slurm: not installed:$$missing; apt-get install $(SLURM_PACKAGES)"; \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(SLURM_PACKAGES) >/dev/null; } || \
	  { echo "test-slurm: apt-get could not install $(SLURM_PACKAGES) (it needs root and Debian's archive);" \
	      "install them, then run make test-slurm again" >&2; exit 1; }; \
	fi
	$(PY) -m pytest -q --durations=3 tests/slurm

# An interrupted reproduction resumes: Ctrl-C leaves jobs Snakemake marks incomplete, which --rerun-incomplete
# redoes (instead of stopping with IncompleteFilesException); a hard kill also leaves the folder's lock, which
# workflow/unlock_stale.py removes when no Snakemake runs here (tests/test_reproduce_resume.py).
# The console shows a short progress view (workflow/reproduce.py); Snakemake's full output is in logs/reproduce.log.
RESUME := --rerun-incomplete
reproduce: setup
	$(PY) workflow/unlock_stale.py $(VENV)/bin/snakemake
	$(PY) workflow/reproduce.py $(VENV)/bin/snakemake -j$(JOBS) $(RESUME)

bench: setup
	$(PY) bench/run_bench.py

# `snakemake --lint`, its full text kept in logs/lint.txt. Fails on every lint but one: "Specify a conda
# environment or container for each rule" is waived (counted, not an error), because every rule runs in this
# project's .venv, installed from pyproject.toml, and the machines it runs on (developers', CI's, a SLURM
# cluster's with a shared file system) have no conda and no container runtime. Snakemake 9 has no switch to turn
# one lint off (and its --lint json output is not wired to the command line), hence the filter on the text.
LINT_WAIVED := Specify a conda environment or container for each rule.
lint: setup
	@mkdir -p logs
	@$(VENV)/bin/snakemake --lint > logs/lint.txt 2>&1; status=$$?; \
	if [ $$status -ne 0 ] && ! grep -q '^    \* ' logs/lint.txt; then cat logs/lint.txt; exit $$status; fi; \
	waived=$$(grep -c '^    \* $(LINT_WAIVED)' logs/lint.txt); \
	others=$$(grep '^    \* ' logs/lint.txt | grep -vc '^    \* $(LINT_WAIVED)'); \
	echo "snakemake --lint: $$others lint(s) to act on, $$waived waived ('$(LINT_WAIVED)'); text in logs/lint.txt"; \
	if [ $$others -ne 0 ]; then cat logs/lint.txt; exit 1; fi

clean:
	rm -rf data/runs data/metrics data/catalog.csv data/catalog.nc data/tables data/report data/studies figures logs .snakemake
