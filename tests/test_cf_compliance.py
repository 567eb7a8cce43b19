"""CF-1.8 compliance of a run file and of the run catalog, checked by a tool: the IOOS compliance-checker
(`compliance-checker`, installed by the `test` extra of pyproject.toml), every CF-1.8 check at every priority.

The checker works offline: it ships CF's standard-name table (compliance_checker/data/) and downloads another
version only for a file whose global attribute `standard_name_vocabulary` names one, which ours do not. The
tests run with sockets blocked, so a check that tried the network would fail here, not in CI.

Known and accepted (ALLOWED below, each with its reason); anything else the checker reports fails the test.
"""
import functools
import socket

import compliance_checker.cf.util as cf_util
import pytest
from compliance_checker.runner import CheckSuite  # the `test` extra installs it: no skip when it is missing

from sepipe.analysis.catalog import catalog_case

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")  # the ioos_sos plugin, loaded with all
CHECKER = "cf:1.8"
SHORT = ["sim.duration_h=1", "sim.output_step_min=10", "model.n_modes=2"]

# (check section, start of the message) the run files are allowed to fail, with the reason:
ALLOWED = {
    # The checker wants a dimension *named* `time` to be CF's calendar time (standard_name `time`, units
    # "hours since <date>"). A run's `time` is the time since the start of the simulation in hours (units "h"),
    # which CF 4.4 does not make a time coordinate and for which the standard-name table has no name;
    # "hours since <date>" would make xarray decode it to dates. Kept, on purpose.
    ("§5.1 Independent Latitude, Longitude, Vertical, and Time Axes",
     "Coordinate variable 'time' should have standard_name='time'"),
}
# checks that raise inside the checker instead of reporting, with the reason:
ALLOWED_EXCEPTIONS = {
    # `coord(coord)` holds the generalized coordinates' names as strings; the check subtracts neighbouring
    # values and raises on strings. CF-1.8 wants coordinate variables numeric: the labels belong in an
    # auxiliary coordinate (CF 6.1), a change of the run file's layout not made yet (see the report of issue 13).
    "check_coordinate_variables_strict_monotonicity",
}


# compliance-checker's helpers that every check calls anew, each scanning all variables: on the catalog's 90
# variables the checks take about 15 s, 7 s with these cached per open file (results identical, checked on run
# files and catalogs with and without findings; a cached list is handed out as a copy)
CACHED_HELPERS = ("get_auxiliary_coordinate_variables", "get_time_variables", "get_axis_variables",
                  "get_climatology_variable")


def _cached(helper):
    cache = functools.lru_cache(maxsize=None)(helper)
    return functools.wraps(helper)(lambda nc: (lambda v: list(v) if isinstance(v, list) else v)(cache(nc)))


@pytest.fixture(scope="module")
def offline():
    """No network while the checker runs (CI reaches the package registries only); its slow helpers cached."""
    def refuse(self, *args, **kwargs):
        raise OSError("network blocked by tests/test_cf_compliance.py")

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(socket.socket, "connect", refuse)
        for name in CACHED_HELPERS:
            mp.setattr(cf_util, name, _cached(getattr(cf_util, name)))
        yield


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """One short run written by the pipeline's writer and the catalog of it (`sepipe-collect`'s writer)."""
    outdir = tmp_path_factory.mktemp("cf")
    [run] = catalog_case(["constants=thesis", "case=station_mass", *SHORT], outdir, only=["mass_t-50"])
    return {"run": run, "catalog": outdir / "catalog.nc"}


def cf_report(path):
    """The checker's failed results as {(section, message)} and the checks that raised, {name: error}."""
    suite = CheckSuite()
    suite.load_all_available_checkers()
    ds = suite.load_dataset(str(path))
    groups, errors = suite.run_all(ds, [CHECKER], skip_checks=[])[CHECKER]
    failed = set()
    for result in groups:
        value = result.value
        passed = value if isinstance(value, bool) else value[0] == value[1]
        if not passed:
            failed |= {(result.name, msg) for msg in result.msgs} or {(result.name, "(no message)")}
    return failed, {name: str(err[0]) for name, err in errors.items()}


def _unexpected(failed):
    return sorted((sec, msg) for sec, msg in failed
                  if not any(sec == a_sec and msg.startswith(a_msg) for a_sec, a_msg in ALLOWED))


def test_checker_uses_its_packaged_standard_name_table(files, offline):
    from compliance_checker.cf.cf_1_8 import CF1_8Check

    check = CF1_8Check()
    check.setup(CheckSuite().load_dataset(str(files["run"])))
    assert len(check._std_names) > 4000  # the packaged table (over 4000 names), read without the network


def test_run_file_passes_cf_1_8(files, offline):
    failed, errors = cf_report(files["run"])
    assert _unexpected(failed) == []
    assert set(errors) <= ALLOWED_EXCEPTIONS, errors


def test_catalog_passes_cf_1_8(files, offline):
    failed, errors = cf_report(files["catalog"])
    assert sorted(failed) == [] and errors == {}


@pytest.fixture(scope="module")
def transit_run(tmp_path_factory):
    """A short longitudinal climb (climber, stress_time and s coordinates, the stress field)."""
    from sepipe.pipeline.runner import run_case

    outdir = tmp_path_factory.mktemp("cf_transit")
    [run] = run_case(["constants=thesis", "case=transit_mass", "model.n_modes=2", "climber.end_at=null",
                      "climber.start_at=null", "climber.start_km=31617", "climber.end_km=32117",
                      "sim.after_arrival_h=0.5"], outdir, only=["mass_kg-1000"])
    return run


def test_transit_run_file_passes_cf_1_8(transit_run, offline):
    failed, errors = cf_report(transit_run)
    assert _unexpected(failed) == []
    assert set(errors) <= ALLOWED_EXCEPTIONS, errors


@pytest.fixture(scope="module")
def planar_run(tmp_path_factory):
    """A short planar climb (model.dynamics=planar: libration, angular momentum, the labelled modes)."""
    from sepipe.pipeline.runner import run_case

    outdir = tmp_path_factory.mktemp("cf_planar")
    [run] = run_case(["constants=consistent", "case=planar_transit_mass", "model.n_modes=2", "climber.end_at=null",
                      "climber.end_km=500", "sim.after_arrival_h=0.5"], outdir, only=["mass_kg-1000"])
    return run


def test_planar_run_file_passes_cf_1_8(planar_run, offline):
    failed, errors = cf_report(planar_run)
    assert _unexpected(failed) == []
    assert set(errors) <= ALLOWED_EXCEPTIONS, errors
