"""Issue 25, items 3-5: keys added with + / ++, inputs that break the solver, unwritable Hydra folders and the
key an unstable equilibrium names: each is one line naming the key, exit 2, no file."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import sepipe
from sepipe.pipeline import diagnosis
from sepipe.pipeline.compose import ConfigError, compose

BIN = Path(sys.executable).parent
SHORT = ["sim.duration_h=1", "sim.output_step_min=10"]


def run(args, cwd):
    exe = shutil.which("sepipe-run", path=str(BIN)) or "sepipe-run"
    return subprocess.run([exe, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("override, key", [
    ("+foo=1", "foo"), ("++newkey.sub=3", "newkey.sub"), ("+station.colour=red", "station.colour"),
    ("++station.mass_t.x=1", "station.mass_t.x"), ("+foo=1,2", "foo"),
])
def test_plus_cannot_add_a_key_the_schema_lacks(override, key):
    with pytest.raises(ConfigError) as err:
        compose([override])
    assert str(err.value).startswith(f"{key}: no such key") and "\n" not in str(err.value)


def test_plus_still_sets_existing_keys_and_adds_sweep_members():
    assert compose(["++station.mass_t=50"]).station.mass_t == 50.0
    cfg = compose(["+sweep.members.heavy=['station.mass_t=500']"])  # a free-form dict of the schema
    assert list(cfg.sweep.members.heavy) == ["station.mass_t=500"]


def test_the_key_that_makes_the_equilibrium_unstable_is_named_with_its_limit():
    with pytest.raises(ValueError) as err:
        sepipe.simulate(compose(["climber.mass_kg=1e9", *SHORT]))
    text = str(err.value)
    assert text.startswith("climber.mass_kg: ") and "ribbon.length_km" not in text and "at most about" in text
    limit = float(text.split("at most about ")[1].split()[0])
    # the limit is where it is: stable just below, unstable just above (within the search's resolution)
    assert diagnosis.statics_fail(compose([f"climber.mass_kg={0.9 * limit}"])) is None
    assert diagnosis.statics_fail(compose([f"climber.mass_kg={1.1 * limit}"])) is not None


@pytest.mark.parametrize("mass, found", [("1e9", "no stable static equilibrium"), ("1e6", "planar modes")])
def test_an_unstable_planar_equilibrium_names_the_changed_key_not_the_dynamics(mass, found):
    # 1e9 kg breaks the longitudinal statics too (its limit is named); 1e6 kg only the in-plane equilibrium
    with pytest.raises(ValueError) as err:
        sepipe.modes(compose(["model.dynamics=planar", f"climber.mass_kg={mass}"]))
    text = str(err.value)
    assert text.startswith("climber.mass_kg: ") and found in text and "\n" not in text


def test_a_mass_matrix_lost_to_round_off_names_the_integer_key_and_its_limit():
    # legendre shape functions at N = 200: scipy's LinAlgError (B not positive definite) named no key; the
    # limit is bisected over the integers (a float N is refused by the schema)
    with pytest.raises(ValueError) as err:
        sepipe.modes(compose(["model.basis=legendre", "model.n_modes=200"]))
    text = str(err.value)
    assert text.startswith("model.n_modes: ") and "not positive definite" in text and "\n" not in text
    limit = int(text.split("at most ")[1].split()[0])
    assert diagnosis.statics_fail(compose(["model.basis=legendre", f"model.n_modes={limit}"])) is None
    assert diagnosis.statics_fail(compose(["model.basis=legendre", f"model.n_modes={limit + 1}"])) is not None


def test_newton_failure_names_the_constant_and_its_range():
    with pytest.raises(ValueError, match=r"^constants\.char_height_km: .*at least about"):
        sepipe.modes(compose(["constants.char_height_km=1"]))


def test_a_failure_of_the_case_as_shipped_is_not_blamed_on_the_input():
    assert diagnosis.explain(compose(["case=station_mass"]), RuntimeError("solver")) is None


@pytest.mark.parametrize("overrides, key", [
    (["model.method=fem", "model.upper_basis=printed_index"], "model.upper_basis"),
    (["model.method=fem", "model.basis=legendre"], "model.basis"),
    (["model.method=fem", "model.n_modes=10"], "model.n_modes"),
    (["model.n_elements=50"], "model.n_elements"),
    (["climber.speed_km_h=300"], "climber.speed_km_h"),
    (["climber.motion=transit", "climber.mass_kg=1000", "climber.allow_unfinished=true", "climber.position_km=5000"],
     "climber.position_km"),
    (["control.gain=2"], "control.gain"),
    (["control.sensor_stages=1"], "control.sensor_stages"),
    (["sim.initial_shape=first_mode"], "sim.initial_shape"),
])
def test_a_key_the_model_does_not_read_is_refused_when_asked_for_and_recorded_otherwise(overrides, key):
    with pytest.raises(ConfigError, match=rf"^{key}: no effect with "):
        compose(overrides, strict=True)
    cfg = compose(overrides)  # the library (the DAG, the analyses): recorded in the stored config
    assert [note.split("=")[0] for note in cfg.ignored] == [key]


def test_the_keys_the_model_reads_are_not_flagged():
    assert compose(["model.method=fem", "model.n_elements=50"], strict=True).ignored == []
    assert compose(["sim.initial_station_offset_km=40", "sim.initial_shape=first_mode"], strict=True).ignored == []
    assert compose(["case=transit_speed", "constants=thesis", "climber.speed_km_h=300"], strict=True).ignored == []


@pytest.mark.parametrize("preset", ["thesis", "consistent", "earth", "thesis_printed"])
def test_shipped_cases_set_only_keys_their_model_reads(preset):
    # the one exception: thesis_printed's printed upper basis applies to every assumed-modes case, not to FEM
    for case in sorted(p.stem for p in (Path(__file__).parents[1] / "conf" / "case").glob("*.yaml")):
        cfg = compose([f"constants={preset}", f"case={case}"])
        expected = (["model.upper_basis=printed_index: no effect with model.method=fem (assumed modes only)"]
                    if preset == "thesis_printed" and cfg.model.method.value == "fem" else [])
        assert list(cfg.ignored) == expected, case


def test_a_preset_key_without_effect_is_a_warning_and_is_recorded_in_the_run(tmp_path):
    import xarray as xr

    out = tmp_path / "x.nc"
    res = run(["constants=thesis_printed", "model.method=fem", "model.n_elements=20", *SHORT, f"output={out}"],
              tmp_path)
    assert res.returncode == 0, res.stderr
    assert res.stderr.splitlines() == ["sepipe-run: warning: model.upper_basis=printed_index: no effect with "
                                       "model.method=fem (assumed modes only) (recorded in the run's config under "
                                       "'ignored')"]
    stored = xr.load_dataset(out, engine="netcdf4").attrs["config_yaml"]
    assert "ignored:\n- 'model.upper_basis=printed_index: no effect" in stored.replace('"', "'")


def _read_only_folder(tmp_path) -> str:
    if os.geteuid() == 0:  # root writes in a folder of mode 555: /sys refuses even root's mkdir
        return "/sys"
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    return str(ro)


@pytest.mark.parametrize("bad, key", [
    (["+foo=1"], "foo"),
    (["++newkey.sub=3"], "newkey.sub"),
    (["constants.char_height_km=1"], "constants.char_height_km"),
    (["constants.geo_radius_km=10000"], "constants.geo_radius_km"),
    (["climber.mass_kg=1e9"], "climber.mass_kg"),
    (["model.method=fem", "model.upper_basis=printed_index"], "model.upper_basis"),
    (["climber.speed_km_h=300"], "climber.speed_km_h"),
    (["hydra.run.dir=RO/sub"], "hydra.run.dir"),
    (["-m", "hydra.sweep.dir=RO/sub", "station.mass_t=50,60"], "hydra.sweep.dir"),
])
def test_sepipe_run_refuses_in_one_line_with_exit_2_and_no_file(tmp_path, bad, key):
    work = tmp_path / "work"
    work.mkdir()
    ro = _read_only_folder(tmp_path)
    bad = [b.replace("RO", ro) for b in bad]
    out = [] if "-m" in bad else [f"output={work / 'x.nc'}"]
    res = run([*bad, *SHORT, *out], work)
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert res.returncode == 2, res.stderr
    assert len(lines) == 1 and lines[0].startswith(f"sepipe-run: error: {key}: "), res.stderr
    assert not list(work.rglob("*")) and not Path(ro, "sub").exists()


@pytest.mark.parametrize("overrides, key, shown", [
    (["model.dynamics=planar", "control.actuator=anchor"], "control.actuator", "got anchor"),
])
def test_an_enum_is_shown_by_its_value_not_its_python_name(overrides, key, shown):
    with pytest.raises(ValueError) as err:
        compose(overrides)
    assert str(err.value).startswith(f"{key}: ") and shown in str(err.value) and "Actuator." not in str(err.value)


def test_an_integration_failure_names_the_changed_solver_key_too():
    # a sound equilibrium, a failed integration: the keys changed from the case, solver settings included
    err = diagnosis.explain(compose(["sim.rtol=1e-12"]), RuntimeError("integration failed (cyrk DOP853): step"))
    assert str(err).startswith("sim.rtol: no run is possible with sim.rtol = 1e-12 (integration failed")
    assert str(err).endswith("the case has sim.rtol = 1e-09")
