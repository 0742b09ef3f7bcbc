"""The report's text: the summary, the sections and the configuration appendix, written from
the typed results (:class:`~hcctrl.app.report.results.ReportResults`)."""

from __future__ import annotations

from typing import Callable

from hcctrl.app.report.document import (
    BulletList,
    Document,
    Paragraph,
    Section,
    Table,
    Verdict,
)
from hcctrl.app.report.drift import drift_section
from hcctrl.app.report.formatting import dimensioning_quantity, fmt, pct
from hcctrl.app.report.lowering import lowering_section
from hcctrl.app.report.plan import CONFIGURED_RUNS, RunRecord
from hcctrl.app.report.results import ReportResults
from hcctrl.app.report.robustness import robustness_section
from hcctrl.app.report.sensing import sensing_section
from hcctrl.app.report.sweep_section import operability_section
from hcctrl.app.report.verdicts import ATTENUATION_TOLERANCE, STROKE_TOLERANCE
from hcctrl.app.report.weather_section import weather_section
from hcctrl.config import Config, schema

SHORT_RUN_NAMES = {"regular": "regular waves", "irregular_p": "irregular, P only",
                   "irregular_tension": "irregular, tension feedback"}


# --------------------------------------------------------------------------------------------
# Summary
# --------------------------------------------------------------------------------------------


def system_line(r: ReportResults) -> str:
    """The configured system and its sea in one sentence."""
    c = r.config
    cylinders = {(True, True): "active and passive cylinders", (True, False):
                 "active cylinder only", (False, True): "passive cylinder only",
                 (False, False): "no cylinder"}[(c.active.enabled, c.passive.enabled)]
    gains = r.design.gains
    control = f"P control K_p = {fmt(gains.kp, 3)} m/m" + (
        " (6 dB gain, 6.37)" if c.controller.kp == "6dB" else "")
    if gains.tension_integral_gain > 0:
        control += f", cable-tension feedback K_I = {fmt(gains.tension_integral_gain, 3)} m/(N s)"
    s = r.sea
    return (f"{c.load.mass_kg / 1e3:g} t load on {c.cable.length_m:g} m of cable, "
            f"{c.supply.pressure_bar:g} bar supply, {cylinders}, {control}; "
            f"{s.spectrum} sea H_1/3 = {s.hs_m:.3g} m, T1 = {s.t1_s:.3g} s "
            f"(and regular waves T = {c.sea.period_s:g} s); runs of {c.sim.duration_s:g} s.")


def _per_run(r: ReportResults, value: Callable[[RunRecord], str]) -> str:
    """``value`` of each intact run, named."""
    return "; ".join(f"{SHORT_RUN_NAMES[k]} {value(r.records[k])}" for k in CONFIGURED_RUNS)


def headline_table(r: ReportResults) -> Table:
    """The headline numbers: margins, attenuation predicted and verified, usage, limits."""
    d, lp = r.design, r.design.loop
    metrics = [r.records[k].run.metrics for k in CONFIGURED_RUNS]
    reg, irr_p, irr_t = (r.records[k].run.metrics for k in CONFIGURED_RUNS)
    f_min = min(m.cable_force_min_N for m in metrics)
    f_max = max(m.cable_force_max_N for m in metrics)
    slack = max(m.slack_fraction for m in metrics)
    binding = r.verdict.binding_limits
    return Table(["headline", "value"], [
        ["P-loop margins", f"gain {lp.gain_margin_dB:.2f} dB, phase {lp.phase_margin_deg:.1f}° "
                           f"at K_p = {fmt(lp.K_p, 3)} m/m (stability limit "
                           f"{fmt(d.K_p_limit, 3)} m/m, 6.36)"],
        ["attenuation, irregular sea (std form)",
         f"predicted {pct(r.predictions['irregular_tension'].irregular.attenuation)}, verified "
         f"{pct(irr_t.attenuation)} with tension feedback; P only "
         f"{pct(r.predictions['irregular_p'].irregular.attenuation)}, verified "
         f"{pct(irr_p.attenuation)}"],
        ["attenuation, regular waves (amplitude form)",
         f"predicted {pct(r.predictions['regular'].regular.attenuation)}, verified "
         f"{pct(reg.attenuation_amplitude)}"],
        [f"stroke use (ptp of {r.config.active.stroke_m:g} m)",
         _per_run(r, lambda x: pct(x.run.metrics.stroke_used_fraction, 0))],
        ["valve use (largest spool opening)",
         _per_run(r, lambda x: pct(x.run.metrics.spool_max_fraction, 0))],
        ["cable force (all three runs)",
         f"{f_min / 1e3:.0f}–{f_max / 1e3:.0f} kN around the static "
         f"{reg.cable_force_static_N / 1e3:.0f} kN ({f_max / reg.cable_force_static_N:.2f} × "
         "static at most); " + (f"slack up to {pct(slack, 1)} of the time" if slack > 0
                                else "never slack")],
        [f"limits that bind (≥ {100 * r.config.criteria.binding_utilisation:g} % used)",
         "; ".join(binding) if binding else "none"],
    ], "Headline numbers (the three runs of the intact system)")


def summary_section(r: ReportResults) -> Section:
    """The one-screen summary: system, verdict, headline numbers, findings, then the checks."""
    v = r.verdict
    return Section("Summary", [
        Paragraph("System: " + system_line(r)),
        Verdict(v.headline, v.passed),
        headline_table(r),
        Paragraph("Findings:"),
        BulletList(v.findings),
        Table(["check", "values", "verdict"],
              [[c.name, c.detail, "pass" if c.passed else "fail"] for c in v.checks],
              "The checks behind the verdict", verdict_column=2),
    ], anchor="summary")


# --------------------------------------------------------------------------------------------
# Sections
# --------------------------------------------------------------------------------------------


def _system_section(r: ReportResults) -> Section:
    c, s = r.config, r.sea
    rows = [["spectrum", s.spectrum, ""], ["H_1/3 = 4√m0", fmt(s.hs_m), "m"],
            ["T1 = 2π m0/m1", fmt(s.t1_s), "s"], ["T_z", fmt(s.tz_s), "s"],
            ["T_p", fmt(s.tp_s), "s"], ["modal frequency ω0", fmt(s.omega_modal_rad_s), "rad/s"],
            ["m0", fmt(s.m0), "m²"], ["m1", fmt(s.m1), "m²/s"], ["m2", fmt(s.m2), "m²/s²"],
            ["crane-tip heave std", fmt(s.tip_heave_std_m), "m"],
            ["crane-tip significant heave", fmt(s.tip_heave_significant_m), "m"]]
    return Section("The system, sea state and vessel", [
        Paragraph(f"Configuration: {c.source}. Cable length {c.cable.length_m:g} m, load "
                  f"{c.load.mass_kg / 1e3:g} t, supply {c.supply.pressure_bar:g} bar, active "
                  f"cylinder {'on' if c.active.enabled else 'off'}, passive cylinder "
                  f"{'on' if c.passive.enabled else 'off'}. Every value of the resolved "
                  "configuration is listed in appendix A."),
        Paragraph("Spectral parameters are recovered by integrating the spectrum (2.3)–(2.5), "
                  "not echoed from the input. The crane-tip heave combines heave, roll and pitch "
                  "at the tip position, z = ξ3 + y·φ − x·θ."),
        Table(["quantity", "value", "unit"], rows,
              "Sea state (integrated) and crane-tip heave"),
        *r.sea_figures])


def _dimensioning_section(r: ReportResults) -> Section:
    d = r.design.dimensioning
    checks = []
    for c in r.design.checks:
        q = dimensioning_quantity(c.name)
        checks.append([q.label, fmt(c.required * q.scale), fmt(c.available * q.scale), q.unit,
                       "pass" if c.ok else "fail"])
    return Section("Static dimensioning", [
        Table(["quantity", "value", "unit"], [
            ["piston area A_p (6.17)", fmt(d.piston_area_m2), "m²"],
            ["Q_max (6.21)", fmt(d.q_max_m3_s * 6.0e4), "L/min"],
            ["A_v,max (6.23)", fmt(d.valve_area_max_m2 * 1e6), "mm²"],
            ["flow-area coefficient b (6.24)", fmt(d.flow_area_coefficient_m * 1e3), "mm"]],
            "Sizes from the requirements"),
        Table(["check", "required", "available", "unit", "verdict"], checks,
              "Hardware against the requirements of the sea state", verdict_column=4)])


def _servo_section(r: ReportResults) -> Section:
    s, lin = r.design.servo, r.linearization
    return Section("Servo model", [
        Paragraph(f"Linearised at {s.operating_point.description}."),
        Table(["quantity", "value", "unit"], [
            ["K_q", fmt(s.K_q_m2_s), "m²/s"], ["K_c", fmt(s.K_c_m3_s_Pa), "m³/(s Pa)"],
            ["K_ce (6.34)", fmt(s.K_ce_m3_s_Pa), "m³/(s Pa)"],
            ["ω_h (6.35)", fmt(s.omega_h_rad_s), "rad/s"], ["ζ_h (6.35)", fmt(s.zeta_h), "–"],
            ["ω_t (6.35)", fmt(s.omega_t_rad_s), "rad/s"],
            ["ω_h of the nonlinear plant linearised at rest",
             fmt(lin.omega_h_linearized_rad_s), "rad/s"],
            ["largest magnitude difference to (6.33), "
             f"{lin.omega_rad_s[0]:g}–{lin.omega_rad_s[-1]:g} rad/s",
             fmt(lin.magnitude_deviation_max_dB, 3), "dB"]],
            "Linearised servo-valve/cylinder (6.29)–(6.35)"),
        r.linearization_figure])


def _loop_section(r: ReportResults) -> Section:
    d, lp, f = r.design, r.design.loop, r.design_figures
    return Section("Loop design", [
        Table(["quantity", "value", "unit"], [
            ["K_p (configured)", fmt(d.gains.kp), "m/m"],
            ["K_p at 6 dB (6.37)", fmt(d.K_p_6dB), "m/m"],
            ["K_p limit (6.36)", fmt(d.K_p_limit), "m/m"],
            ["K_p limit from closed-loop poles", fmt(d.K_p_limit_from_poles), "m/m"],
            ["gain margin", fmt(lp.gain_margin_dB), "dB"],
            ["phase margin", fmt(lp.phase_margin_deg), "deg"],
            ["phase crossover", fmt(lp.phase_crossover_rad_s), "rad/s"],
            ["gain crossover", fmt(lp.gain_crossover_rad_s), "rad/s"],
            ["closed-loop bandwidth", fmt(lp.bandwidth_rad_s), "rad/s"],
            ["closed-loop poles", ", ".join(f"{p.real:.4g}{p.imag:+.4g}j"
                                            for p in lp.closed_loop_poles), "rad/s"]],
            "Proportional position control"),
        f["bode"], f["nyquist"], f["rlocus"]])


def _cable_section(r: ReportResults) -> Section:
    d, res, t = r.design, r.design.resonance, r.design.tension
    sched_rows = [[f"{p.length_m:g}", fmt(p.integral_gain_lower_limit),
                   fmt(p.integral_gain_upper_limit), fmt(p.integral_gain_recommended),
                   fmt(p.proportional_gain_recommended), pct(p.attenuation_p_only.attenuation),
                   pct(p.attenuation_recommended.attenuation),
                   fmt(p.mode_damping_p_only, 3), fmt(p.mode_damping_recommended, 3)]
                  for p in r.schedule.points]
    return Section("Cable and resonance", [
        Paragraph(f"Resonance lengths (cable mass ignored, as in the thesis): "
                  f"{fmt(res.resonance_length_regular_m, 5)} m for the regular period, "
                  f"{fmt(res.resonance_length_modal_m, 5)} m for the modal frequency "
                  f"{fmt(res.modal_omega_rad_s)} rad/s; with cable mass "
                  f"{fmt(res.resonance_length_regular_with_cable_mass_m, 5)} m and "
                  f"{fmt(res.resonance_length_modal_with_cable_mass_m, 5)} m. Cable lengths "
                  f"with ω_c inside the half-power wave band: "
                  f"{fmt(res.resonance_band_m[0], 5)}–{fmt(res.resonance_band_m[1], 5)} m."),
        Paragraph("Cable-tension feedback lowers the piston reference when the tension rises: "
                  "x_d = −z_tip/2 − K_I ∫(F_c − F_c0) dt − K_P (F_c − F_c0). With P control "
                  f"alone the cable–load mode has damping ratio "
                  f"{fmt(t.mode_damping_p_only, 3)} at {r.config.cable.length_m:g} m; the "
                  f"recommended K_I = {fmt(t.integral_gain_recommended)} m/(N s) "
                  f"(stable between {fmt(t.integral_gain_lower_limit)} and "
                  f"{fmt(t.integral_gain_upper_limit)}), K_P = "
                  f"{fmt(t.proportional_gain_recommended)} m/N, predicted attenuation "
                  f"{pct(t.attenuation_recommended.attenuation)} against "
                  f"{pct(d.irregular.attenuation)} as configured. "
                  "Sensitivity: the integral term moves the piston at K_I·ΔF, so an error of "
                  f"1 kN in the static force F_c0 drifts the piston at "
                  f"{fmt(1e3 * t.integral_gain_recommended, 3)} m/s at the "
                  "recommended gain; F_c0 must be measured or tracked accurately (e.g. a "
                  "washed-out integrator), which the simulations, knowing F_c0 exactly, do "
                  "not exercise."),
        r.design_figures["resonance"],
        Table(["L [m]", "K_I lower limit", "K_I upper limit", "K_I recommended",
               "K_P recommended [m/N]", "predicted att., P only", "predicted att., recommended",
               "ζ mode, P only", "ζ mode, recommended"], sched_rows,
              "Tension-gain schedule (K_I in m/(N s))"),
        r.design_figures["tension_schedule"]])


def _run_table(records: list[RunRecord]) -> Table:
    rows = []
    for r in records:
        m = r.run.metrics
        rows.append([
            r.spec.title, pct(m.attenuation), pct(m.attenuation_amplitude),
            f"{fmt(m.cable_force_min_N / 1e3)} … {fmt(m.cable_force_max_N / 1e3)}",
            pct(m.slack_fraction, 1), fmt(m.snap_load_max_N / 1e3),
            f"{m.stroke_used_m:.3f}" + (" (end stop)" if m.end_stop_hit else ""),
            pct(m.spool_max_fraction, 0),
            f"{m.supply_pressure_min_bar:.1f} … {m.supply_pressure_max_bar:.1f}",
            f"{m.energy_balance_error:.1e}", "stable" if m.stable else "unstable",
        ])
    return Table(["run", "atten. (std)", "atten. (ampl.)", "F_c [kN]", "slack",
                  "snap [kN]", "stroke ptp [m]", "spool max", "p_s [bar]", "energy error",
                  "judgement"], rows,
                 "Nonlinear verification results (each run over its analysis window)",
                 verdict_column=10)


def _verification_section(r: ReportResults) -> Section:
    c = r.config
    blocks: list = [Paragraph(
        f"Each run simulates {c.sim.duration_s:g} s with a {c.sim.ramp_s:g} s ramp-in; "
        f"statistics use the window after {c.sim.transient_s:g} s. Attenuation (std form) "
        "is 1 − σ(z_lo − trend)/σ(z_tip); the amplitude form is 1 − ptp(z_lo)/ptp(z_tip). "
        "Each run is reproduced by `hcctrl simulate` with the listed --set overrides."),
        _run_table([r.records[s.key] for s in r.specs])]
    for s in r.specs:
        rec = r.records[s.key]
        kinds: dict[str, int] = {}
        for e in rec.run.metrics.events:
            kinds[e.kind] = kinds.get(e.kind, 0) + 1
        blocks.append(Paragraph(
            f"{s.title} (analysis window {rec.config.sim.transient_s:g}–"
            f"{rec.config.sim.duration_s:g} s) — hcctrl simulate "
            + " ".join(f"--set {a}" for a in s.set_args()) + ". Events: "
            + (", ".join(f"{k} ×{n}" for k, n in kinds.items()) if kinds else "none") + "."))
        blocks.extend(rec.figures)
    return Section("Nonlinear verification", blocks)


def _comparison_section(r: ReportResults) -> Section:
    return Section("Prediction vs verification", [
        Paragraph("What the linear design predicted against what the nonlinear runs measured. "
                  f"Attenuations agree within {100 * ATTENUATION_TOLERANCE:g} percentage points, "
                  f"strokes within {100 * STROKE_TOLERANCE:g} %. Differences are findings about "
                  "the nonlinear effects (drag, friction, valve saturation, slack cable) the "
                  "linear model leaves out."),
        Table(["quantity", "linear prediction", "nonlinear run", "verdict"],
              [[c.quantity, c.cell(c.predicted), c.cell(c.measured), c.verdict]
               for c in r.comparisons],
              "Prediction vs verification", verdict_column=3)])


def _thesis_section(r: ReportResults) -> Section:
    return Section("Thesis statements", [
        Paragraph("The embedded baseline is the thesis parameter set (Sverdrup-Thygeson "
                  "2007); its statements beside the values hcctrl computes."),
        Table(["statement", "thesis", "hcctrl", "verdict"],
              [[t.statement, t.thesis, t.hcctrl, t.verdict] for t in r.thesis or ()],
              "Thesis statements reproduced", verdict_column=3)])


def _config_appendix(config: Config) -> Section:
    data = config.to_dict()
    rows = []
    for spec in schema():
        value = data[spec.section].get(spec.name)
        if value is None:
            continue
        rows.append([spec.dotted, str(value).lower() if isinstance(value, bool) else str(value),
                     spec.unit or "–", spec.doc])
    return Section("Resolved configuration", [
        Table(["key", "value", "unit", "meaning"], rows,
              f"Resolved configuration ({config.source})")])


def document(r: ReportResults) -> Document:
    """The whole report: summary, sections, configuration appendix."""
    sections = [_system_section(r), _dimensioning_section(r),
                _servo_section(r), _loop_section(r), _cable_section(r),
                _verification_section(r), _comparison_section(r)]
    if r.thesis is not None:
        sections.append(_thesis_section(r))
    sections += [lowering_section(r.lowering), drift_section(r.drift),
                 robustness_section(r.robustness), sensing_section(r.sensing)]
    if r.sweep is not None:
        sections.append(operability_section(r.sweep))
    if r.weather is not None:
        sections.append(weather_section(r.weather))
    return Document(title="hcctrl design report",
                    subtitle=f"Heave compensator, {r.config.load.mass_kg / 1e3:g} t on "
                             f"{r.config.cable.length_m:g} m — config {r.config.source}",
                    summary=summary_section(r), sections=sections,
                    appendices=[_config_appendix(r.config)])
