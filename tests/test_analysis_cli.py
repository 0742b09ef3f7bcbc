"""`hcctrl design --json` and the plot commands."""

import json

import pytest

from hcctrl.app.cli import main

REQUIRED = ["piston_area_m2", "q_max_m3_s", "valve_area_max_m2", "flow_area_coefficient_m",
            "K_q_m2_s", "K_c_m3_s_Pa", "K_ce_m3_s_Pa", "omega_h_rad_s", "zeta_h",
            "omega_t_rad_s", "K_p", "K_p_6dB", "K_p_limit", "gain_margin_dB",
            "phase_margin_deg", "phase_crossover_rad_s", "gain_crossover_rad_s",
            "closed_loop_poles", "loop_transfer_function", "resonance_length_regular_m",
            "resonance_length_modal_m", "predicted_attenuation_regular",
            "predicted_attenuation_irregular", "tension_integral_gain_limit",
            "tension_integral_gain_recommended"]


def test_design_json_has_required_keys_and_consistent_loop(capsys):
    assert main(["design", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert not [k for k in REQUIRED if k not in data]
    assert data["gain_margin_dB"] == pytest.approx(6.0, abs=0.1)
    tf = data["loop_transfer_function"]
    # type-1 loop: velocity gain num/den[-2] equals K_p K_q / A_p
    assert tf["den"][-1] == 0.0
    assert tf["num"][-1] / tf["den"][-2] == pytest.approx(
        data["K_p"] * data["K_q_m2_s"] / data["piston_area_m2"], rel=1e-9)


def test_design_rejects_bad_override(capsys):
    assert main(["design", "--set", "cable.length_m=-1"]) == 2
    assert "cable.length_m" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["bode", "nyquist", "rlocus", "resonance"])
def test_plot_commands_write_png(tmp_path, capsys, name):
    out = tmp_path / f"{name}.png"
    assert main([name, "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert str(out) in capsys.readouterr().out


def _text_value(text: str, label: str) -> float:
    """The number of the text row ``label`` (``hcctrl design``'s table)."""
    line = next(line for line in text.splitlines() if line.strip().startswith(label))
    return float(line[len(line) - len(line.lstrip()) + 44:].split()[0])


def test_design_text_shows_the_numbers_of_its_json(capsys):
    """The text table and --json come from the same typed design: the rows equal the JSON
    values to the 5 digits printed, the T_f and T_a shown are the recommended ones."""
    assert main(["design", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert main(["design"]) == 0
    text = capsys.readouterr().out
    for label, key in (("piston area A_p", "piston_area_m2"), ("K_p at 6 dB", "K_p_6dB"),
                       ("gain margin", "gain_margin_dB"),
                       ("K_I recommended", "tension_integral_gain_recommended"),
                       ("T_f recommended", "force_reference_time_s_recommended"),
                       ("T_a recommended", "integral_leak_time_s_recommended"),
                       ("resonance length, modal", "resonance_length_modal_m")):
        assert _text_value(text, label) == pytest.approx(data[key], rel=1e-4), label
    assert "INFEASIBLE" not in text


def test_design_text_names_the_binding_constraint_of_an_infeasible_tension_design(capsys):
    """A 5 % load-mass error under the 0.1 m load-drift bound (issue 14): no admissible
    tension design; the text says which constraint binds and the best design without it."""
    assert main(["design", "--set", 'controller.static_force_estimate="load-mass"']) == 0
    text = capsys.readouterr().out
    assert "INFEASIBLE" in text and "binding: load drift" in text
    assert "best without it: K_I =" in text
    assert _text_value(text, "K_I recommended") == 0.0
