"""Shared fixtures: composed configs and SI parameters for both constants presets, small models."""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.discretization import fem
from sepipe.pipeline.parameters import to_params

# a copy of the workflow and the Snakemake command in it (tests import them from here and from dag_checks)
from dag_checks import copy_workflow, snakemake_command  # noqa: F401

PRESETS = ("consistent", "thesis")


@pytest.fixture(scope="session")
def compose_params():
    """Function: Hydra overrides -> validated config -> SI Params."""
    def _make(overrides=()):
        return to_params(sepipe.compose(list(overrides)))
    return _make


@pytest.fixture(scope="session")
def cfg_consistent():
    return sepipe.compose(["constants=consistent"])


@pytest.fixture(scope="session")
def cfg_thesis():
    return sepipe.compose(["constants=thesis"])


@pytest.fixture(scope="session")
def p_consistent(cfg_consistent):
    """Self-consistent preset, m_s = 200 t, no climber: q = 0 is an exact equilibrium."""
    return to_params(cfg_consistent)


@pytest.fixture(scope="session")
def p_thesis(cfg_thesis):
    """Numbers as printed in the thesis, m_s = 200 t, m_c = 330 t, no climber."""
    return to_params(cfg_thesis)


@pytest.fixture(scope="session", params=PRESETS)
def preset_params(request, compose_params):
    """Params of each preset in turn (parametrised fixture)."""
    return compose_params([f"constants={request.param}"])


def build(p, method: str, size: int):
    """Assumed modes with N = size, or FEM with size elements per segment."""
    return assumed_modes.build(p, size) if method == "assumed_modes" else fem.build(p, size)


@pytest.fixture(scope="session")
def build_model():
    return build


def dense(a):
    """Dense copy of a numpy or scipy.sparse matrix."""
    return a.toarray() if hasattr(a, "toarray") else np.asarray(a)


@pytest.fixture(scope="session")
def to_dense():
    return dense


# Test tiers. `make test` (CI) runs everything; `make test-fast` (the development loop, at most 90 s on 2 cores with
# warm caches) runs `-m "not slow"`. Whole modules that start the DAG, `sepipe-run` processes or the reduced grid
# are slow here, so that no test file needs its own marker line; long single tests carry @pytest.mark.slow.
SLOW_MODULES = frozenset({
    "test_pipeline", "test_reproduce_resume", "test_snakemake_report", "test_run_files", "test_reproducible",
    "test_report", "test_cli", "test_cli_interrupts", "test_cli_output_paths", "test_progress", "test_transit_cases",
    "test_transit_pipeline", "test_planar_pipeline", "test_cf_compliance", "test_runner", "test_crosscheck",
})
# single tests of the fast modules that take more than about 4 s on a quiet core (measured with --durations)
SLOW_TESTS = frozenset({
    "test_a_transit_sees_j2_on_the_compiled_and_the_python_path", "test_station_response_matches_fem",
    "test_legendre_bases_and_fem_agree", "test_independent_solver_runs_live",
    "test_compiled_equals_python_for_two_climbers_crossing_the_station", "test_log_decrement_matches_the_eigen_damping",
    "test_energy_changes_by_the_anchor_work", "test_compiled_and_python_paths_agree",
})


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.module.__name__.rsplit(".", 1)[-1] in SLOW_MODULES or item.originalname in SLOW_TESTS:
            item.add_marker(pytest.mark.slow)
