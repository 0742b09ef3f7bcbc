"""``hcctrl design``: the linear design of the configured system (thesis 6.1, 6.5-6.8)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from analysis.design import DesignReport
    from analysis.robust import RobustDesign
    from analysis.tension_feedback import TensionSchedule
    from hcctrl.config import Config

HELP = ("linear design: dimensioning and checks, servo linearisation, P-loop limits and "
        "margins, predicted attenuation, tension feedback, resonance lengths")
EXAMPLE = "hcctrl design --set cable.length_m=1000 --json"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON")
    parser.add_argument("--schedule", action="store_true",
                        help="add the tension-gain schedule over 10-3000 m (a few seconds more)")
    parser.add_argument("--robust", action="store_true",
                        help="add margins, damping and attenuation over the [uncertainty] set "
                             "and a robust K_p (a few seconds more)")


def _row(label: str, value: float, unit: str = "") -> str:
    return f"  {label:<44s} {value:>12.5g} {unit}"


def _text(report: DesignReport) -> str:
    """The design as a text table, from the typed report."""
    from analysis.lift import damping_ratio

    d, s, lp, t, res = (report.dimensioning, report.servo, report.loop, report.tension,
                        report.resonance)
    zeta = damping_ratio(report.cable_mode_pole)
    lines = ["Static dimensioning (6.17-6.24)",
             _row("piston area A_p", d.piston_area_m2, "m2"),
             _row("Q_max", d.q_max_m3_s, "m3/s"),
             _row("A_v,max", d.valve_area_max_m2, "m2"),
             _row("flow area coefficient b", d.flow_area_coefficient_m, "m"),
             "  checks (required <= available):"]
    for c in report.checks:
        lines.append(f"    {c.name:<26s} {c.required:>12.4g} <= {c.available:<12.4g} "
                     f"{'ok' if c.ok else 'FAILS'}")
    lines += [f"Servo linearisation (6.29-6.35) at {s.operating_point.description}",
              _row("K_q", s.K_q_m2_s, "m2/s"), _row("K_c", s.K_c_m3_s_Pa, "m3/(s Pa)"),
              _row("K_ce", s.K_ce_m3_s_Pa, "m3/(s Pa)"),
              _row("omega_h", s.omega_h_rad_s, "rad/s"), _row("zeta_h", s.zeta_h),
              _row("omega_t", s.omega_t_rad_s, "rad/s"),
              "Proportional position control (6.36-6.37)",
              _row("K_p (configured)", report.gains.kp, "m/m"),
              _row("K_p at 6 dB (6.37)", report.K_p_6dB, "m/m"),
              _row("K_p limit (6.36)", report.K_p_limit, "m/m"),
              _row("K_p limit from closed-loop poles", report.K_p_limit_from_poles, "m/m"),
              _row("gain margin", lp.gain_margin_dB, "dB"),
              _row("phase margin", lp.phase_margin_deg, "deg"),
              _row("phase crossover", lp.phase_crossover_rad_s, "rad/s"),
              _row("gain crossover", lp.gain_crossover_rad_s, "rad/s"),
              _row("closed-loop bandwidth (-3 dB)", lp.bandwidth_rad_s, "rad/s"),
              "  closed-loop poles [rad/s]: " + ", ".join(
                  f"{p.real:.4g}{p.imag:+.4g}j" for p in lp.closed_loop_poles),
              f"Load transmissibility at L = {report.config.cable.length_m:g} m",
              _row("predicted attenuation, regular 1-|T(jw)|", report.regular.attenuation),
              _row("predicted attenuation, irregular 1-sigma ratio",
                   report.irregular.attenuation),
              _row("cable-load mode damping ratio", zeta),
              _row("  ... with P control only", t.mode_damping_p_only)]
    if zeta < 0:
        lines.append("  WARNING: the cable-load mode is unstable in the linear model "
                     "(negative damping): it will be excited; add tension feedback.")
    lines += ["Cable-tension feedback (6.7), x_d -= K_I I + K_P (F_c - F^_c0), I' = F_c - F^_c0 - I/T_a,",
              "  F^_c0' = (F_c - F^_c0)/T_f (drift remedy: tracked static force, leaky integral)",
              "  recommended: max. predicted irregular attenuation (std form) with K_I within",
              "  [2 lower, upper/2] (6 dB), cable-load mode zeta >= 0.3, K_P <= its limit/2,",
              "  K_P > 0 only where it adds >= 0.1 % attenuation, and the drift transient of a",
              f"  {100 * report.config.controller.load_mass_uncertainty:g} % load-mass error "
              "within the allowance"]
    if t.status != "ok":
        alt = t.without_binding
        lines.append(f"  INFEASIBLE: no design meets every constraint; binding: "
                     f"{t.binding_constraint}. Recommended: no tension feedback.")
        if alt is not None:
            lines.append(f"  best without it: K_I = {alt.integral_gain:.4g} m/(N s), "
                         f"K_P = {alt.proportional_gain:.4g} m/N, T_f = "
                         f"{alt.force_reference_time_s:.4g} s, T_a = "
                         f"{alt.integral_leak_time_s:.4g} s, predicted attenuation "
                         f"{alt.attenuation:.4g}")
    lines += [_row("T_f recommended (static-force low-pass)", t.force_reference_time_s, "s"),
              _row("T_a recommended (integral leak, anchor)", t.integral_leak_time_s, "s"),
              _row("K_P recommended", t.proportional_gain_recommended, "m/N"),
              _row("K_I lower stability limit (at that K_P)", t.integral_gain_lower_limit,
                   "m/(N s)"),
              _row("K_I upper stability limit (at that K_P)", t.integral_gain_upper_limit,
                   "m/(N s)"),
              _row("K_I recommended", t.integral_gain_recommended, "m/(N s)"),
              _row("predicted attenuation, irregular, recommended",
                   t.attenuation_recommended.attenuation),
              _row("cable-load mode damping ratio, recommended", t.mode_damping_recommended),
              _row("drift transient peak / allowance", t.drift_peak_m, "m"),
              _row("  allowance (half stroke - z_max/2 - 10 %)", t.drift_allowance_m, "m"),
              _row("drift of that K_I without the remedy", t.drift_rate_without_remedy_m_s,
                   "m/s"),
              _row("predicted attenuation without the remedy", t.attenuation_without_remedy),
              "Resonance (6.3), cable mass ignored",
              _row("modal frequency (2.8)", res.modal_omega_rad_s, "rad/s"),
              _row("resonance length, regular waves", res.resonance_length_regular_m, "m"),
              _row("resonance length, modal frequency", res.resonance_length_modal_m, "m"),
              f"  lengths with omega_c in the half-power wave band: "
              f"{res.resonance_band_m[0]:.0f}-{res.resonance_band_m[1]:.0f} m"]
    return "\n".join(lines)


def _schedule_text(schedule: TensionSchedule) -> str:
    lines = ["Tension-gain schedule: length, K_I lower, upper, recommended [m/(N s)], "
             "K_P recommended [m/N], attenuation P-only, recommended (std form), "
             "zeta P-only, zeta recommended"]
    for p in schedule.points:
        lines.append(f"  {p.length_m:>6.0f} m  {p.integral_gain_lower_limit:9.3g} "
                     f"{p.integral_gain_upper_limit:9.3g} {p.integral_gain_recommended:9.3g} "
                     f"{p.proportional_gain_recommended:9.3g} "
                     f"{p.attenuation_p_only.attenuation:8.4f} "
                     f"{p.attenuation_recommended.attenuation:8.4f} "
                     f"{p.mode_damping_p_only:8.4f} {p.mode_damping_recommended:6.3f}"
                     + ("" if p.status == "ok" else f"  infeasible: {p.binding_constraint}"))
    return "\n".join(lines)


def _robust_text(robust: RobustDesign) -> str:
    """The robust design beside the nominal one, from the typed result."""
    def row(label: str, nominal: float, robust_value: float) -> str:
        return f"  {label:<44s} {nominal:>12.5g} {robust_value:>12.5g}"

    nominal, gains, w = robust.nominal_gains, robust.robust_gains, robust.worst
    worst = ", ".join(f"{k}={v:g}" for k, v in w.values.items())
    return "\n".join([
        f"Robust design over the uncertainty set ({len(robust.points)} points: "
        f"{robust.method})",
        f"  worst case: {worst}",
        f"  {'':<44s} {'nominal':>12s} {'robust':>12s}",
        row("K_p [m/m]", nominal.kp, gains.kp),
        row("K_I [m/(N s)]", nominal.tension_integral_gain, gains.tension_integral_gain),
        *[row(f"{label} at the worst case{unit}", getattr(w.nominal, field),
              getattr(w.robust, field))
          for label, field, unit in (("gain margin", "gain_margin_dB", " [dB]"),
                                     ("phase margin", "phase_margin_deg", " [deg]"),
                                     ("hydraulic-mode damping", "hydraulic_damping", ""))],
        *[row(f"{label}, least over the set", robust.worst_of("nominal", field),
              robust.worst_of("robust", field))
          for label, field in (("cable-load mode damping", "cable_mode_damping"),
                               ("predicted attenuation", "attenuation"))]])


def run(args: argparse.Namespace, config: Config) -> int:
    from analysis.design import design
    from analysis.robust import robust_design
    from analysis.tension_feedback import tension_gain_schedule
    from hcctrl.jsonout import dumps

    report = design(config)
    schedule = (tension_gain_schedule(
        config, report.servo, report.gains.kp,
        velocity_feedforward_gain=report.gains.velocity_feedforward_gain)
        if args.schedule else None)
    robust = robust_design(config) if args.robust else None
    if args.json:  # JSON leaves the program here
        data = report.to_json_dict()
        if schedule is not None:
            data["tension_gain_schedule"] = schedule.rows()
        if robust is not None:
            data["robust"] = robust.to_json_dict()
        print(dumps(data))
        return 0
    print(_text(report))
    if schedule is not None:
        print(_schedule_text(schedule))
    if robust is not None:
        print(_robust_text(robust))
    return 0
