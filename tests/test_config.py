"""Every case composes and validates; the schema rejects bad keys and types; derived values are filled."""
import math
from pathlib import Path

import pytest

import sepipe
from sepipe.pipeline.compose import conf_dir
from sepipe.pipeline.parameters import to_params
from sepipe.pipeline.runner import member_label, sweep_members

CASES = sorted(p.stem for p in (conf_dir() / "case").glob("*.yaml"))
PRESETS = sorted(p.stem for p in (conf_dir() / "constants").glob("*.yaml"))


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("case", CASES)
def test_every_case_and_sweep_member_composes_and_validates(preset, case):
    cfg = sepipe.compose([f"constants={preset}", f"case={case}"])
    assert cfg.name == case
    members = sweep_members(cfg)
    assert members
    for label, extra in members:
        member = sepipe.compose([f"constants={preset}", f"case={case}", *extra])
        p = to_params(member)
        assert p.m_c > 0 and p.L02 > 0, label


def test_presets_fill_derived_values():
    c = to_params(sepipe.compose(["constants=consistent"]))
    t = to_params(sepipe.compose(["constants=thesis"]))
    # consistent: R_G = (mu / Omega^2)^(1/3) with Omega = 2 pi / 24 h -> 42241.1 km (computed, not printed):
    # closed form from the preset's inputs mu = 398600.44 km^3/s^2, day = 24 h, written out here
    assert c.R_G / 1e3 == pytest.approx(42241.1, abs=0.1)
    assert c.R_G == pytest.approx((398600.44e9 / (2 * math.pi / 86400.0) ** 2) ** (1 / 3), rel=1e-14)
    assert c.g == pytest.approx(398600.44e9 / 6378e3**2, rel=1e-14)  # g = mu / R^2 = 9.7986 m/s^2
    assert (c.R + c.L01 * (1 + c.eps0)) == pytest.approx(c.R_G, rel=1e-14)  # eq. 2.15
    assert c.L == pytest.approx(1e8, rel=1e-14)  # eq. 2.16
    # thesis: the printed values (section 2.2.2, 4.1)
    assert (t.R_G, t.L01, t.L02, t.m_c, t.g) == (42164e3, 34617e3, 62001e3, 330e3, 9.81)


def test_overrides_and_scale():
    p = to_params(sepipe.compose(["constants=thesis", "counterweight.scale=0.95", "station.mass_t=50"]))
    assert p.m_c == pytest.approx(0.95 * 330e3) and p.m_s == 50e3  # 313.5 t: the printed 330 t x 0.95


@pytest.mark.parametrize("override", ["station.mass_tt=1", "model.n_modes=abc", "sim.initial=sideways",
                                      "model.method=spectral"])
def test_schema_rejects_unknown_keys_and_bad_types(override):
    with pytest.raises(Exception) as exc:
        sepipe.compose([override])
    assert override.split("=")[0].split(".")[-1] in str(exc.value) or "sideways" in str(exc.value) \
        or "spectral" in str(exc.value)


def test_inconsistent_lengths_are_rejected():
    with pytest.raises(ValueError, match="ribbon.length_km"):
        sepipe.compose(["constants=thesis", "ribbon.length_km=144000"])


def test_member_labels_are_stable_file_names():
    assert member_label("station.mass_t", 50.0) == "mass_t-50"
    assert member_label("counterweight.scale", 0.9090909090909091) == "scale-0.909091"
    assert member_label("model.n_modes", 7) == "n_modes-7"


def test_conf_dir_is_the_repository_conf():
    assert (conf_dir() / "config.yaml").is_file()
    assert conf_dir() == Path(__file__).resolve().parents[1] / "conf"


def test_a_geo_radius_below_the_surface_names_the_constant():
    with pytest.raises(ValueError, match=r"^constants.geo_radius_km"):
        sepipe.compose(["constants.geo_radius_km=5000"])


@pytest.mark.parametrize("case", ["station_mass", "control_offset", "transit_pair"])
def test_sweep_members_compose_as_hydra_composes_them(case):
    """compose() applies key=value overrides to a cached composition of the group choices: the same config
    (resolved and unresolved YAML, struct flag) as Hydra's composition of all the overrides."""
    from omegaconf import OmegaConf

    from sepipe.pipeline import compose as C
    from sepipe.pipeline.validation import validate

    base = ["constants=thesis", f"case={case}"]
    for _, extra in sweep_members(C.compose(base)):
        fast = C.compose(base + extra + ["station.mass_t=75"])
        full = C._hydra("config", tuple(base + extra + ["station.mass_t=75"]))
        validate(full)
        assert OmegaConf.to_yaml(fast) == OmegaConf.to_yaml(full)
        assert C.to_yaml(fast) == C.to_yaml(full) and OmegaConf.is_struct(fast) == OmegaConf.is_struct(full)


def test_compose_sees_an_edited_conf_file(tmp_path, monkeypatch):
    """The cached composition of the group choices is keyed by the conf/ files' state: an edit is seen."""
    import shutil

    shutil.copytree(conf_dir(), tmp_path / "conf")
    monkeypatch.setenv("SEPIPE_CONF_DIR", str(tmp_path / "conf"))
    before = sepipe.compose(["case=station_mass", "model.n_modes=6"])
    case = tmp_path / "conf" / "case" / "station_mass.yaml"
    case.write_text(case.read_text().replace("title:", "title: edited", 1))
    after = sepipe.compose(["case=station_mass", "model.n_modes=6"])
    assert after.title.startswith("edited") and not before.title.startswith("edited")
