# Two commands on a fresh machine: `make reproduce` and `make test`. Both create .venv when missing and
# install the project (with the pipeline and test extras) from this repository's own files.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.sepipe-installed
JOBS   ?= 2

.PHONY: setup test test-all reproduce bench lint clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[pipeline,test]"
	touch $(STAMP)

setup: $(STAMP)

test: setup
	$(PY) -m pytest -q -m "not slow"

test-all: setup
	$(PY) -m pytest -q

reproduce: setup
	$(VENV)/bin/snakemake -j$(JOBS)

bench: setup
	$(PY) bench/run_bench.py

lint: setup
	$(VENV)/bin/snakemake --lint

clean:
	rm -rf data/runs data/metrics data/catalog.csv data/catalog.nc data/tables data/report data/studies figures logs .snakemake
