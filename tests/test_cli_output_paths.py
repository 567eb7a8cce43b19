"""sepipe-run's ``output`` and the remaining validation holes of issue 13, item 4: a bad output path, ``--cfg``
with a bad value, ``compose`` given a string, Hydra's errors in one line; no ``outputs/<date>/`` when
``output=`` is given; the README's example outputs ignored by git."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hydra.errors import ConfigCompositionException

import sepipe
from sepipe.pipeline.compose import ConfigError

ROOT = Path(__file__).resolve().parents[1]
EXE = shutil.which("sepipe-run", path=str(Path(sys.executable).parent)) or "sepipe-run"
SHORT = ["sim.duration_h=1", "sim.output_step_min=10", "model.n_modes=2"]


def run(args, cwd):
    return subprocess.run([EXE, *args], check=False, cwd=cwd, capture_output=True, text=True, timeout=300)


def one_error_line(res) -> str:
    lines = [ln for ln in res.stderr.strip().splitlines() if ln]
    assert res.returncode == 2 and len(lines) == 1, res.stderr
    return lines[0]


@pytest.mark.parametrize("output, words", [
    ("", ["empty", "null"]),
    ("x.txt", [".nc", "x.txt"]),
    ("{tmp}", ["folder", ".nc"]),
    ("{tmp}/missing/x.nc", ["does not exist", "missing"]),
    ("{tmp}/afile.nc/x.nc", ["not a folder"]),
    ("/proc/sepipe-x.nc", ["cannot write"]),  # not writable, even for root
])
def test_bad_output_exits_2_with_one_line_and_creates_nothing(tmp_path, output, words):
    work = tmp_path / "work"
    work.mkdir()
    (work / "afile.nc").write_bytes(b"")
    value = output.format(tmp=work)
    res = run([f"output={value}", *SHORT], work)
    line = one_error_line(res)
    assert "output" in line and all(w in line for w in words), line
    assert sorted(p.name for p in work.rglob("*")) == ["afile.nc"]  # no file, no folder, no outputs/<date>/
    assert not (work / "missing").exists()


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root may write anywhere")
def test_output_in_a_read_only_folder_is_refused(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        line = one_error_line(run([f"output={ro / 'x.nc'}", *SHORT], tmp_path))
    finally:
        ro.chmod(0o755)
    assert "output" in line and "cannot write" in line
    assert list(ro.iterdir()) == []


def test_a_missing_folder_is_not_created_even_at_the_root(tmp_path):
    missing = Path("/sepipe_nonexistent_dir_for_a_test")
    assert not missing.exists()
    line = one_error_line(run([f"output={missing / 'x.nc'}", *SHORT], tmp_path))
    assert "output" in line and str(missing) in line
    assert not missing.exists()


def test_output_given_writes_only_that_file(tmp_path):
    res = run(["output=run.nc", *SHORT], tmp_path)
    assert res.returncode == 0, res.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["run.nc"]  # no outputs/<date>/, no .hydra/, no log


def test_without_output_the_run_goes_to_hydras_folder(tmp_path):
    res = run(SHORT, tmp_path)
    assert res.returncode == 0, res.stderr
    runs = list((tmp_path / "outputs").rglob("run.nc"))
    assert len(runs) == 1 and (runs[0].parent / ".hydra" / "config.yaml").is_file()
    assert Path(res.stdout.strip().splitlines()[-1]).resolve() == runs[0].resolve()


def test_cfg_job_validates_the_values(tmp_path):
    line = one_error_line(run(["--cfg", "job", "station.mass_t=-1"], tmp_path))
    assert "station.mass_t" in line
    res = run(["--cfg", "job", "station.mass_t=50"], tmp_path)
    assert res.returncode == 0 and "mass_t: 50.0" in res.stdout, res.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("overrides", ["a=b", b"a=b"])
def test_compose_with_a_string_says_to_pass_a_list(overrides):
    with pytest.raises(TypeError, match="list of overrides"):
        sepipe.compose(overrides)
    with pytest.raises(TypeError, match="key=value"):
        sepipe.compose(["station.mass_t=50", 50])


@pytest.mark.parametrize("override, expected", [
    ("a=b", "a: no such key; the config has name, title, output, constants"),
    ("station.mass_tt=5", "station.mass_tt: no such key; station has mass_t"),
    ("station.mass_t=abc", "station.mass_t: Value 'abc' of type 'str' could not be converted to Float"),
    ("model.basis=chebyshev", "model.basis: Invalid value 'chebyshev', expected one of [sine, legendre"),
    ("constants=nope", "constants: no option 'nope'; one of consistent, earth, thesis, thesis_printed"),
    ("station.mass_t", "Error parsing override 'station.mass_t' (missing EQUAL"),
    ("~station", "station: no such key"),
])
def test_compose_errors_say_why_in_one_line(override, expected):
    with pytest.raises(ConfigError) as exc:
        sepipe.compose([override])
    msg = str(exc.value)
    assert msg.startswith(expected) and "\n" not in msg, msg
    assert isinstance(exc.value, ValueError) and isinstance(exc.value, ConfigCompositionException)
    assert exc.value.__cause__ is not None  # Hydra's or OmegaConf's own error, for a traceback


def test_the_command_line_gives_the_same_line(tmp_path):
    line = one_error_line(run(["station.mass_tt=5", "output=x.nc"], tmp_path))
    assert line == "sepipe-run: error: station.mass_tt: no such key; station has mass_t"
    line = one_error_line(run(["constants=nope"], tmp_path))
    assert line.startswith("sepipe-run: error: constants: no option 'nope'; one of consistent")
    assert list(tmp_path.iterdir()) == []


def readme_outputs() -> set[str]:
    text = (ROOT / "README.md").read_text()
    names = set(re.findall(r"\boutput=([\w./-]+\.nc)\b", text))
    names |= {d.split("/")[0] + "/" for d in re.findall(r"hydra\.(?:sweep|run)\.dir=([\w./-]+)", text)}
    return names


def ignored(name: str, patterns: list[str]) -> bool:
    return any(p in (name, f"/{name}", name.rstrip("/") + "/", f"/{name.rstrip('/')}/") for p in patterns)


def test_the_readmes_example_outputs_are_ignored_by_git():
    patterns = [ln.strip() for ln in (ROOT / ".gitignore").read_text().splitlines()
                if ln.strip() and not ln.startswith("#")]
    names = readme_outputs() | {"outputs/", "multirun/"}
    assert {"run.nc", "transit.nc", "anchor.nc", "counterweight.nc"} <= names  # the regex still finds them
    missing = sorted(n for n in names if not ignored(n, patterns))
    assert not missing, f"add to .gitignore: {missing}"
