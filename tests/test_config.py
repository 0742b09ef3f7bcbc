"""Config loading and validation: every rule names the field, the value and what is allowed."""

from __future__ import annotations

import math

import pytest

from hcctrl.config import KP_6DB, Config, load_config, schema
from hcctrl.errors import ConfigError


def _error(overrides=(), path=None) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        load_config(path, overrides)
    return info.value


def test_baseline_loads_and_matches_design_md():
    c = load_config()
    assert c.source == "<embedded baseline>"
    assert c.load.mass_kg == 1.0e5 and c.cable.ea_N == pytest.approx(1.4135e8)
    assert c.supply.pressure_Pa == pytest.approx(350e5)
    assert c.controller.kp == KP_6DB
    assert c.sea.kind == "irregular" and c.sea.spectrum == "mpm"
    assert c.vessel.motion == "rao" and c.cable.length_m == 500.0


def test_every_schema_key_is_documented_with_a_meaning():
    for spec in schema():
        assert spec.doc, spec.dotted
        assert spec.type in ("float", "int", "bool", "str", "float|str")


def test_user_file_overrides_a_subset(tmp_path):
    f = tmp_path / "lift.toml"
    f.write_text("[cable]\nlength_m = 100\n[load]\nmass_kg = 5e4\n")
    c = load_config(f)
    assert c.cable.length_m == 100.0 and c.load.mass_kg == 5.0e4
    assert c.sea.hs_m == 2.5  # untouched baseline value
    assert c.source == str(f)


def test_set_overrides_parse_toml_values_and_bare_strings():
    c = load_config(overrides=["sea.kind=regular", "controller.kp=0.05", "active.enabled=false",
                               "sea.seed=7"])
    assert c.sea.kind == "regular" and c.controller.kp == 0.05
    assert c.active.enabled is False and c.sea.seed == 7


def test_round_trip_through_dict_is_identity():
    c = load_config(overrides=["sea.spectrum=jonswap", "sea.tp_s=8.0"])
    assert c.replace() == c
    assert isinstance(c.replace(**{"cable.length_m": 42.0}), Config)


@pytest.mark.parametrize("item, field, fragment", [
    ("load.mass_kg=-1", "load.mass_kg", "> 0"),
    ("load.mass_kg=0", "load.mass_kg", "> 0"),
    ("cable.length_m=0", "cable.length_m", ">= 1"),
    ("sea.hs_m=0", "sea.hs_m", "> 0"),
    ("sea.t1_s=-6", "sea.t1_s", ">= 1"),
    ("sea.period_s=0", "sea.period_s", ">= 1"),
    ("supply.pressure_bar=0", "supply.pressure_bar", "> 0"),
    ("passive.rod_side_pressure_bar=-1", "passive.rod_side_pressure_bar", "> 0"),
    ("active.efficiency=1.2", "active.efficiency", "<= 1"),
    ("active.efficiency=0", "active.efficiency", "> 0"),
    ("sea.hs_m=nan", "sea.hs_m", "finite"),
    ("cable.ea_N=inf", "cable.ea_N", "finite"),
    ("sea.components=2.5", "sea.components", "integer"),
    ("load.mass_kg=\"heavy\"", "load.mass_kg", "number"),
    ("active.enabled=1", "active.enabled", "true or false"),
    ("controller.kp=fast", "controller.kp", '"6dB"'),
    ("controller.kp=-0.1", "controller.kp", "> 0"),
    ("sea.kind=regulr", "sea.kind", "did you mean 'regular'"),
])
def test_invalid_values_name_field_value_and_range(item, field, fragment):
    err = _error([item])
    assert err.field == field
    assert fragment in str(err)
    value = item.split("=", 1)[1].strip('"')
    assert value in str(err) or (isinstance(err.value, float) and not math.isfinite(err.value))


def test_unknown_key_suggests_the_closest_name():
    err = _error(["load.mass=1"])
    assert err.field == "load.mass" and "did you mean 'mass_kg'" in str(err)


def test_unknown_section_suggests_the_closest_name(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("[cabel]\nlength_m = 10\n")
    err = _error(path=f)
    assert err.field == "cabel" and "did you mean 'cable'" in str(err)


def test_malformed_set_is_an_error():
    assert _error(["cable.length_m"]).field == "--set"
    assert _error(["length_m=3"]).field == "--set"


def test_missing_and_invalid_config_file(tmp_path):
    assert _error(path=tmp_path / "nope.toml").field == "--config"
    bad = tmp_path / "bad.toml"
    bad.write_text("[cable\nlength_m = 1\n")
    err = _error(path=bad)
    assert err.field == "--config" and "valid TOML" in str(err)


@pytest.mark.parametrize("spectrum", ["pm", "jonswap", "torsethaugen"])
def test_peak_period_spectra_require_tp(spectrum):
    err = _error([f"sea.spectrum={spectrum}"])
    assert err.field == "sea.tp_s" and spectrum in str(err)


def test_file_motion_requires_a_readable_file(tmp_path):
    assert _error(["vessel.motion=file"]).field == "vessel.file"
    err = _error(["vessel.motion=file", f"vessel.file={tmp_path / 'none.csv'}"])
    assert err.field == "vessel.file" and "readable" in str(err)


def test_rao_file_must_exist(tmp_path):
    err = _error([f"vessel.rao={tmp_path / 'ship.4'}"])
    assert err.field == "vessel.rao"


def test_relative_paths_resolve_against_the_config_folder(tmp_path):
    (tmp_path / "log.csv").write_text("time_s,heave_m\n0,0\n1,0.1\n")
    f = tmp_path / "c.toml"
    f.write_text('[vessel]\nmotion = "file"\nfile = "log.csv"\n')
    assert load_config(f).vessel.file == str(tmp_path / "log.csv")


@pytest.mark.parametrize("items, field", [
    (["active.enabled=false", "passive.enabled=false"], "active.enabled"),
    (["balance_valve.enabled=true", "active.enabled=false"], "balance_valve.enabled"),
    (["supply.loss_time_s=900"], "supply.loss_time_s"),
    (["sim.transient_s=700"], "sim.transient_s"),
    (["sim.ramp_s=100"], "sim.ramp_s"),
    (["sea.omega_min_rad_s=6"], "sea.omega_max_rad_s"),
    (["sim.dt_s=0.04", "sim.output_rate_hz=50"], "sim.dt_s"),
])
def test_inconsistent_combinations(items, field):
    assert _error(items).field == field


def test_replace_equals_loading_the_same_overrides_and_checks_what_it_sets():
    """``Config.replace`` checks only the keys it sets and the rules across keys; the config
    it returns equals the one ``load_config`` builds (validating every key) from the same
    overrides, and it refuses what loading refuses."""
    base = load_config()
    overrides = {"cable.length_m": 1500, "load.mass_kg": 9.0e4, "sea.kind": "regular",
                 "controller.static_force_estimate": "load-mass"}
    replaced = base.replace(**overrides)
    loaded = load_config(overrides=[f"{k}={v!r}".replace("'", '"') for k, v in overrides.items()])
    assert replaced == loaded
    assert isinstance(replaced.cable.length_m, float)  # coerced as loading does
    with pytest.raises(ConfigError, match=r"cable\.lenght_m.*unknown key.*length_m"):
        base.replace(**{"cable.lenght_m": 100.0})
    with pytest.raises(ConfigError, match=r"cabel.*unknown section"):
        base.replace(**{"cabel.length_m": 100.0})
    with pytest.raises(ConfigError, match=r"cable\.length_m = -1"):
        base.replace(**{"cable.length_m": -1.0})
    with pytest.raises(ConfigError, match=r"load\.mass_kg = nan"):
        base.replace(**{"load.mass_kg": math.nan})
    with pytest.raises(ConfigError, match=r"active\.enabled"):  # a rule across keys
        base.replace(**{"active.enabled": False, "passive.enabled": False})
