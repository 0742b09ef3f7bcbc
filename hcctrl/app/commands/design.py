"""``hcctrl design``: the linear design of the configured system (thesis 6.1, 6.5-6.8)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from analysis.design import DesignReport
    from hcctrl.config import Config

HELP = ("linear design: dimensioning and checks, servo linearisation, P-loop limits and "
        "margins, predicted attenuation, tension feedback, resonance lengths")
EXAMPLE = "hcctrl design --set cable.length_m=1000 --json"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON")
    parser.add_argument("--schedule", action="store_true",
                        help="add the tension-gain schedule over 10-3000 m (slower, ~6 s)")
    parser.add_argument("--robust", action="store_true",
                        help="add margins, damping and attenuation over the [uncertainty] set "
                             "and a robust K_p (slower, ~20 s)")


def _schedule_rows(report: DesignReport) -> list[dict]:
    from analysis.tension_feedback import tension_gain_schedule

    return tension_gain_schedule(
        report.config, report.servo, report.gains.kp,
        velocity_feedforward_gain=report.gains.velocity_feedforward_gain).rows()


def _text(d: dict, schedule: list[dict] | None) -> str:
    def row(label: str, value: float, unit: str = "") -> str:
        return f"  {label:<44s} {value:>12.5g} {unit}"

    lines = ["Static dimensioning (6.17-6.24)",
             row("piston area A_p", d["piston_area_m2"], "m2"),
             row("Q_max", d["q_max_m3_s"], "m3/s"),
             row("A_v,max", d["valve_area_max_m2"], "m2"),
             row("flow area coefficient b", d["flow_area_coefficient_m"], "m"),
             "  checks (required <= available):"]
    for c in d["dimensioning_checks"]:
        lines.append(f"    {c['name']:<26s} {c['required']:>12.4g} <= {c['available']:<12.4g} "
                     f"{'ok' if c['ok'] else 'FAILS'}")
    op = d["operating_point"]
    lines += [f"Servo linearisation (6.29-6.35) at {op['description']}",
              row("K_q", d["K_q_m2_s"], "m2/s"), row("K_c", d["K_c_m3_s_Pa"], "m3/(s Pa)"),
              row("K_ce", d["K_ce_m3_s_Pa"], "m3/(s Pa)"),
              row("omega_h", d["omega_h_rad_s"], "rad/s"), row("zeta_h", d["zeta_h"]),
              row("omega_t", d["omega_t_rad_s"], "rad/s"),
              "Proportional position control (6.36-6.37)",
              row("K_p (configured)", d["K_p"], "m/m"), row("K_p at 6 dB (6.37)", d["K_p_6dB"], "m/m"),
              row("K_p limit (6.36)", d["K_p_limit"], "m/m"),
              row("K_p limit from closed-loop poles", d["K_p_limit_from_poles"], "m/m"),
              row("gain margin", d["gain_margin_dB"], "dB"),
              row("phase margin", d["phase_margin_deg"], "deg"),
              row("phase crossover", d["phase_crossover_rad_s"], "rad/s"),
              row("gain crossover", d["gain_crossover_rad_s"], "rad/s"),
              row("closed-loop bandwidth (-3 dB)", d["closed_loop_bandwidth_rad_s"], "rad/s"),
              "  closed-loop poles [rad/s]: " + ", ".join(
                  f"{re:.4g}{im:+.4g}j" for re, im in d["closed_loop_poles"]),
              f"Load transmissibility at L = {d['cable_length_m']:g} m",
              row("predicted attenuation, regular 1-|T(jw)|", d["predicted_attenuation_regular"]),
              row("predicted attenuation, irregular 1-sigma ratio",
                  d["predicted_attenuation_irregular"]),
              row("cable-load mode damping ratio", d["cable_mode_damping_ratio"]),
              row("  ... with P control only", d["cable_mode_damping_ratio_p_only"])]
    if d["cable_mode_damping_ratio"] < 0:
        lines.append("  WARNING: the cable-load mode is unstable in the linear model "
                     "(negative damping): it will be excited; add tension feedback.")
    lines += ["Cable-tension feedback (6.7), x_d -= K_I I + K_P (F_c - F^_c0), I' = F_c - F^_c0 - I/T_a,",
              "  F^_c0' = (F_c - F^_c0)/T_f (drift remedy: tracked static force, leaky integral)",
              "  recommended: max. predicted irregular attenuation (std form) with K_I within",
              "  [2 lower, upper/2] (6 dB), cable-load mode zeta >= 0.3, K_P <= its limit/2,",
              "  K_P > 0 only where it adds >= 0.1 % attenuation, and the drift transient of a",
              f"  {100 * d['load_mass_uncertainty']:g} % load-mass error within the allowance",
              row("T_f (static-force low-pass)", d["force_reference_time_s"], "s"),
              row("T_a (integral leak, position anchor)", d["integral_leak_time_s"], "s"),
              row("K_P recommended", d["tension_proportional_gain_recommended"], "m/N"),
              row("K_I lower stability limit (at that K_P)",
                  d["tension_integral_gain_lower_limit"], "m/(N s)"),
              row("K_I upper stability limit (at that K_P)", d["tension_integral_gain_limit"],
                  "m/(N s)"),
              row("K_I recommended", d["tension_integral_gain_recommended"], "m/(N s)"),
              row("predicted attenuation, irregular, recommended",
                  d["predicted_attenuation_irregular_recommended"]),
              row("cable-load mode damping ratio, recommended",
                  d["cable_mode_damping_ratio_recommended"]),
              row("drift transient peak / allowance", d["drift_peak_m"], "m"),
              row("  allowance (half stroke - z_max/2 - 10 %)", d["drift_allowance_m"], "m"),
              row("drift of that K_I without the remedy", d["drift_rate_without_remedy_m_s"],
                  "m/s"),
              row("predicted attenuation without the remedy",
                  d["predicted_attenuation_irregular_without_remedy"]),
              "Resonance (6.3), cable mass ignored",
              row("modal frequency (2.8)", d["modal_frequency_rad_s"], "rad/s"),
              row("resonance length, regular waves", d["resonance_length_regular_m"], "m"),
              row("resonance length, modal frequency", d["resonance_length_modal_m"], "m"),
              f"  lengths with omega_c in the half-power wave band: "
              f"{d['resonance_band_m'][0]:.0f}-{d['resonance_band_m'][1]:.0f} m"]
    if schedule:
        lines.append("Tension-gain schedule: length, K_I lower, upper, recommended [m/(N s)], "
                     "K_P recommended [m/N], attenuation P-only, recommended (std form), "
                     "zeta P-only, zeta recommended")
        for r in schedule:
            lines.append(f"  {r['length_m']:>6.0f} m  {r['tension_integral_gain_lower_limit']:9.3g} "
                         f"{r['tension_integral_gain_limit']:9.3g} "
                         f"{r['tension_integral_gain_recommended']:9.3g} "
                         f"{r['tension_proportional_gain_recommended']:9.3g} "
                         f"{r['predicted_attenuation_irregular_p_only']:8.4f} "
                         f"{r['predicted_attenuation_irregular_recommended']:8.4f} "
                         f"{r['cable_mode_damping_ratio_p_only']:8.4f} "
                         f"{r['cable_mode_damping_ratio_recommended']:6.3f}")
    return "\n".join(lines)


def _robust_text(r: dict) -> str:
    def row(label: str, nominal: float, robust: float) -> str:
        return f"  {label:<44s} {nominal:>12.5g} {robust:>12.5g}"

    worst = ", ".join(f"{k}={v:g}" for k, v in r["worst_case"].items())
    return "\n".join([
        f"Robust design over the uncertainty set ({r['points_checked']} points: {r['method']})",
        f"  worst case: {worst}",
        f"  {'':<44s} {'nominal':>12s} {'robust':>12s}",
        row("K_p [m/m]", r["K_p_nominal"], r["K_p_robust"]),
        row("K_I [m/(N s)]", r["tension_integral_gain_nominal"],
            r["tension_integral_gain_robust"]),
        row("gain margin at the worst case [dB]", r["gain_margin_dB_worst_nominal"],
            r["gain_margin_dB_worst_robust"]),
        row("phase margin at the worst case [deg]", r["phase_margin_deg_worst_nominal"],
            r["phase_margin_deg_worst_robust"]),
        row("hydraulic-mode damping at the worst case", r["hydraulic_damping_worst_nominal"],
            r["hydraulic_damping_worst_robust"]),
        row("cable-load mode damping, least over the set", r["cable_mode_damping_min_nominal"],
            r["cable_mode_damping_min_robust"]),
        row("predicted attenuation, least over the set", r["attenuation_min_nominal"],
            r["attenuation_min_robust"])])


def run(args: argparse.Namespace, config: Config) -> int:
    from analysis.design import design
    from analysis.robust import robust_design
    from hcctrl.jsonout import dumps

    report = design(config)
    data = report.to_json_dict()
    schedule = _schedule_rows(report) if args.schedule else None
    robust = robust_design(config).to_json_dict() if args.robust else None
    if args.json:
        if schedule is not None:
            data["tension_gain_schedule"] = schedule
        if robust is not None:
            data["robust"] = robust
        print(dumps(data))
    else:
        print(_text(data, schedule))
        if robust is not None:
            print(_robust_text(robust))
    return 0
