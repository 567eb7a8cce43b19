"""The transit study's cases (conf/case/transit_*.yaml) and the keys they use: named places, the run length
after the arrival, named sweep members, and sweep values that follow the computed station period."""
import numpy as np
import pytest

import sepipe
from sepipe.pipeline.parameters import to_params
from sepipe.pipeline.runner import sweep_members

CASES = ["transit_speed", "transit_mass", "transit_upper", "transit_departure", "transit_pair"]


@pytest.fixture(scope="module")
def first_period_h():
    """T1 of the thesis preset with the transit cases' model, computed (h)."""
    cfg = sepipe.compose(["constants=thesis", "case=transit_departure"])
    return float(sepipe.modes(cfg).period.values[0])


@pytest.mark.parametrize("case", CASES)
def test_case_composes_and_ends_its_trips_inside_the_run(case):
    cfg = sepipe.compose(["constants=thesis", f"case={case}"])
    for _, extra in sweep_members(cfg):
        member = sepipe.compose(["constants=thesis", f"case={case}", *extra])
        c = member.climber
        trip_h = abs(c.end_km - c.start_km) / c.speed_km_h + c.ramp_min / 60
        last_h = c.depart_h + (c.count - 1) * c.spacing_h + trip_h
        step_h = member.sim.output_step_min / 60
        assert member.sim.duration_h == pytest.approx(last_h + member.sim.after_arrival_h, abs=step_h)


def test_places_are_the_ribbon_ends_and_the_station():
    p = to_params(sepipe.compose(["constants=thesis"]))
    up = sepipe.compose(["constants=thesis", "case=transit_upper", "climber.start_at=station",
                         "climber.end_at=counterweight"])
    assert (up.climber.start_km, up.climber.end_km) == pytest.approx((p.L01 / 1e3, p.L0 / 1e3))
    down = sepipe.compose(["constants=thesis", "case=transit_speed", "climber.start_at=station",
                           "climber.end_at=ground"])
    assert (down.climber.start_km, down.climber.end_km) == pytest.approx((p.L01 / 1e3, 0.0))


def test_upper_case_has_named_members_up_and_down():
    cfg = sepipe.compose(["constants=thesis", "case=transit_upper"])
    labels = [label for label, _ in sweep_members(cfg)]
    assert labels == ["ascend", "descend"]


def test_departures_span_one_station_period(first_period_h):
    values = np.array(sepipe.compose(["constants=thesis", "case=transit_departure"]).sweep["values"])
    assert values[0] == 0.0
    np.testing.assert_allclose(np.diff(values), first_period_h / values.size, rtol=1e-3)  # k T1 / 8


def test_pair_spacings_run_from_zero_to_one_period_through_half(first_period_h):
    values = np.array(sepipe.compose(["constants=thesis", "case=transit_pair"]).sweep["values"])
    assert values[0] == 0.0 and values[-1] == pytest.approx(first_period_h, rel=1e-3)
    assert np.min(np.abs(values - first_period_h / 2)) < 1e-3 * first_period_h


@pytest.mark.parametrize("change, key", [
    (["climber.start_at=station"], "climber.start_at"),  # a static climber has no trip
    (["sim.after_arrival_h=5"], "sim.after_arrival_h"),
    (["case=transit_speed", "sim.after_arrival_h=-1"], "sim.after_arrival_h"),
    (["case=transit_speed", "climber.ramp_min=0"], "climber.ramp_min"),
])
def test_bad_derived_settings_name_the_key(change, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.compose(["constants=thesis", *change])


def test_command_line_runs_until_after_the_arrival(tmp_path):
    """sepipe-run applies sim.after_arrival_h like compose (the Hydra app validates its own config)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    import xarray as xr

    out = tmp_path / "t.nc"
    args = ["constants=thesis", "case=transit_speed", "model.n_modes=2", "climber.start_at=null",
            "climber.start_km=33000", "sim.after_arrival_h=2", f"output={out}"]
    exe = shutil.which("sepipe-run", path=str(Path(sys.executable).parent)) or "sepipe-run"
    res = subprocess.run([exe, *args], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    ds = xr.load_dataset(out)
    arrival_h = 1617.0 / 200.0 + 10.0 / 60.0  # 34617 - 33000 km at 200 km/h, plus the ramps
    assert float(ds.time[-1]) == pytest.approx(arrival_h + 2.0, abs=10.0 / 60.0)
