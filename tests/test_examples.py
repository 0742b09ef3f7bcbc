"""The example configs in examples/ (issue 14 §3): every one loads and validates, sets only
keys that differ from the baseline, and the rope examples are physically consistent: the
submerged weight is the mass less the displaced water, the static force is (6.4) at rest with
that weight, and the steel rope designs at the deep end of the lowering."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from analysis.controller_resolution import resolve_controller
from analysis.servo import linearize_servo
from analysis.tension_feedback import tension_design_at, tension_gain_schedule
from analysis.tension_search import CONSTRAINTS, MIN_CABLE_MODE_DAMPING
from hcctrl.config import load_config
from hcctrl.dimensioning import G, static_cable_force

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
CONFIGS = sorted(EXAMPLES.glob("*.toml"))

# Density of the material whose volume the rope displaces, as each file's comment states it
# [kg/m3]: steel (all the mass counted as steel) and HMPE fibre (water in the braid is neutral).
ROPE_MATERIAL_DENSITY = {"steel_wire_rope.toml": 7850.0, "hmpe_fibre_rope.toml": 975.0}
DEEP_M = 3000.0  # the lift's deepest length (lowering.end_length_m)
# A rope file states every property of its rope, even one equal to the baseline's default
# (the baseline's rod has no weight, so its weight_uncertainty is no rope's datum).
ROPE_KEYS = {"ea_N", "mass_per_length_kg_m", "submerged_mass_per_length_kg_m",
             "weight_uncertainty"}


def test_the_rope_examples_are_there():
    assert set(ROPE_MATERIAL_DENSITY) <= {p.name for p in CONFIGS}


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_example_loads_and_sets_only_keys_that_differ_from_the_baseline(path):
    """Loading validates every key, type, range and combination (ConfigError otherwise); a key
    equal to the baseline's would hide which values the example is about (a rope's own
    properties excepted, :data:`ROPE_KEYS`)."""
    config = load_config(path)
    baseline = load_config().to_dict()
    with path.open("rb") as f:
        data = tomllib.load(f)
    assert data, f"{path.name} sets nothing"
    for section, keys in data.items():
        for key, value in keys.items():
            assert getattr(getattr(config, section), key) == pytest.approx(value)
            if not (section == "cable" and key in ROPE_KEYS):
                assert baseline[section].get(key) != value, f"{path.name}: {section}.{key}"


@pytest.mark.parametrize("name", sorted(ROPE_MATERIAL_DENSITY))
def test_rope_submerged_weight_is_its_mass_less_the_displaced_water(name):
    """m_s = m (1 - rho_w / rho_material), rho_w the water of (6.4); the files round to 0.01
    kg/m (steel) and 0.001 kg/m (HMPE)."""
    cable, load = (lambda c: (c.cable, c.load))(load_config(EXAMPLES / name))
    displaced = cable.mass_per_length_kg_m / ROPE_MATERIAL_DENSITY[name] * load.water_density_kg_m3
    assert cable.submerged_mass_per_length_kg_m == pytest.approx(
        cable.mass_per_length_kg_m - displaced, abs=0.005)


@pytest.mark.parametrize("name", sorted(ROPE_MATERIAL_DENSITY))
def test_static_force_is_6_4_at_rest_with_the_ropes_submerged_weight(name):
    """(6.4) with z_lo'' = z_lo' = 0: F_c0(L) = (M_lo + m_s L - rho V_disp) g. It grows with
    depth by the rope's submerged weight (steel) or falls by its buoyancy (HMPE), not by its
    mass in air."""
    config = load_config(EXAMPLES / name)
    load, m_s = config.load, config.cable.submerged_mass_per_length_kg_m
    load_alone = (load.mass_kg - load.water_density_kg_m3 * load.volume_m3) * G
    deep = static_cable_force(config, DEEP_M)
    assert deep == pytest.approx(load_alone + m_s * DEEP_M * G, rel=1e-12)
    assert deep - static_cable_force(config, 1000.0) == pytest.approx(m_s * 2000.0 * G,
                                                                       rel=1e-9)
    assert math.copysign(1.0, deep - load_alone) == math.copysign(1.0, m_s)


@pytest.fixture(scope="module")
def steel():
    config = load_config(EXAMPLES / "steel_wire_rope.toml")
    return config, linearize_servo(config), resolve_controller(config).kp


def test_steel_rope_designs_at_3000_m_of_the_lowering(steel):
    """Issue 14 §3: with the steel rope a tension design exists at the deep end of the
    lowering (engaged at lowering.start_length_m, the rope-weight error a ramp during payout)
    and predicts >= 98 % irregular attenuation, inside every constraint of the search."""
    config, lin, kp = steel
    schedule = tension_gain_schedule(config, lin, kp,
                                     lengths_m=(config.lowering.start_length_m, DEEP_M))
    point = schedule.point(DEEP_M)
    assert point.status == "ok", point.binding_constraint
    assert point.attenuation_recommended.attenuation >= 0.98
    assert point.mode_damping_recommended >= MIN_CABLE_MODE_DAMPING
    assert point.drift_peak_m <= point.drift_allowance_m
    assert point.load_drift_peak_m <= point.load_drift_limit_m
    cable = config.cable
    assert point.drift.ramp_N_s == pytest.approx(
        cable.weight_uncertainty * cable.submerged_mass_per_length_kg_m * G
        * config.lowering.speed_m_s, rel=1e-12)


def test_steel_rope_engaged_at_3000_m_is_never_a_silent_null(steel):
    """Engaging the tension feedback at 3000 m (the 60 s mean of the P-only force has the
    lightly damped cable mode near the wave peak in it): the design is the best admissible
    one, or names the constraint that empties the set and gives the best design without it."""
    config, lin, kp = steel
    point = tension_design_at(config.replace(**{"cable.length_m": DEEP_M}), lin, kp,
                              length_m=DEEP_M)
    if point.status == "ok":
        assert point.attenuation_recommended.attenuation > point.attenuation_p_only.attenuation
    else:
        assert point.binding_constraint in CONSTRAINTS
        assert point.without_binding is not None
        assert point.without_binding.attenuation > point.attenuation_p_only.attenuation
