"""The report's judgements: prediction vs verification, the thesis statements, and the design
verdict that heads the report.

The verdict passes when every check passes: each static dimensioning check (6.17-6.24), the
P loop stable with at least :data:`GAIN_MARGIN_REQUIRED_DB` of gain margin (6.37), and each run
with the configured controller (:func:`~hcctrl.app.report.plan.judged_runs`: regular waves and
the irregular sea) operable: stable and within every ``[criteria]`` limit (slack, maximum
tension, stroke and end stops, spool, residual load heave). That is the run's own judgement
(:func:`sim.judge.judge_window` through its metrics), the one ``hcctrl sweep`` applies to its
cells, so a cell the sweep calls operable passes here. Dimensioning checks used to
``criteria.binding_utilisation`` of what is available, criteria used to that share of their
limits and the plant's limit events in those runs bind. Disagreements between the linear
prediction and the nonlinear runs, the comparison run with the other controller, the fault
runs and a linearly unstable cable-load mode are findings, not failed checks: they say where
the linear model ends, what another controller or a fault does, not whether the configured
hardware and gains meet the sea state.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Mapping

from analysis.design import DesignReport
from analysis.lift import damping_ratio
from analysis.stroke import predict_stroke_irregular, predict_stroke_regular
from hcctrl.app.report.formatting import dimensioning_quantity, fmt, pct
from hcctrl.app.report.plan import (
    CONFIGURED_RUNS,
    THESIS_TENSION_LENGTHS_M,
    RunRecord,
    judged_runs,
)
from hcctrl.app.report.predictions import RunPrediction
from hcctrl.config import CRITERIA
from hcctrl.sea_report import SeaReport
from sim.events import CABLE_LOAD_MODE
from sim.metrics import Metrics

ATTENUATION_TOLERANCE = 0.03  # |predicted - measured| that still "agrees" [fraction]
STROKE_TOLERANCE = 0.15  # relative stroke difference that still "agrees"
GAIN_MARGIN_REQUIRED_DB = 6.0  # the thesis's design margin (6.37) [dB]
CRITERION_LABELS = {  # sim.judge.CRITERIA but "stable" -> what the criterion limits
    "min_tension": "cable tension: the dynamic force drop",
    "max_tension": "cable tension: the largest force",
    "stroke": "stroke",
    "spool": "valve opening",
    "load_heave": "residual load heave",
}
LIMIT_EVENTS = {  # sim.judge.LIMIT_EVENTS (plant events) -> the limit it shows binding
    "slack": "cable tension: the cable goes slack",
    "end_stop": "stroke: the piston hits an end stop",
    "spool_saturation": "valve opening: the spool saturates",
    "cavitation": "chamber pressure: cavitation",
    "relief_valve": "supply pressure: the relief valve opens",
}


# --------------------------------------------------------------------------------------------
# Prediction vs verification
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Comparison:
    """A linear prediction against the nonlinear run's value.

    ``kind`` says how to print the values: ``"percent"``, ``"number"`` or ``"text"``.
    """

    quantity: str
    predicted: float | str
    measured: float | str
    verdict: str
    kind: str

    @property
    def agrees(self) -> bool:
        return self.verdict.startswith("agrees")

    def cell(self, value: float | str) -> str:
        """``predicted`` or ``measured`` as printed."""
        if self.kind == "percent":
            return pct(value)  # type: ignore[arg-type]
        if self.kind == "number":
            return fmt(value)  # type: ignore[arg-type]
        return str(value)

    def to_json_dict(self) -> dict[str, Any]:
        return {"quantity": self.quantity, "predicted": self.predicted,
                "measured": self.measured, "verdict": self.verdict}


def _verdict(predicted: float, measured: float, tolerance: float, relative: bool) -> str:
    diff = measured - predicted
    size = abs(diff / predicted) if relative and predicted else abs(diff)
    amount = f"{100 * size:.1f} %" if relative else f"{100 * diff:+.1f} points"
    return ("agrees" if size <= tolerance else "differs") + f" ({amount})"


def cable_mode_excited(m: Metrics) -> bool:
    """The run is unstable or its cable-load mode is excited (fig. 6.15)."""
    return (not m.stable) or m.has_event(CABLE_LOAD_MODE)


def comparisons(predictions: Mapping[str, RunPrediction], records: Mapping[str, RunRecord]
                ) -> list[Comparison]:
    """Linear predictions of the configured runs against the nonlinear runs.

    Parameters
    ----------
    predictions : mapping
        Linear prediction of each run in :data:`~hcctrl.app.report.plan.CONFIGURED_RUNS`.
    records : mapping
        The finished runs, by key.
    """
    rows: list[Comparison] = []
    for label, key, regular in (("Attenuation, regular waves", "regular", True),
                                ("Attenuation, irregular, P only", "irregular_p", False),
                                ("Attenuation, irregular, tension feedback",
                                 "irregular_tension", False)):
        d, m = predictions[key], records[key].run.metrics
        pred = d.regular.attenuation if regular else d.irregular.attenuation
        meas = m.attenuation_amplitude if regular else m.attenuation
        form = "amplitude form" if regular else "std form"
        rows.append(Comparison(f"{label} ({form})", pred, meas,
                               _verdict(pred, meas, ATTENUATION_TOLERANCE, relative=False),
                               "percent"))
    for label, key in (("P only", "irregular_p"), ("tension feedback", "irregular_tension")):
        m = records[key].run.metrics
        zeta = damping_ratio(predictions[key].cable_mode_pole)
        linear_stable = zeta > 0.0
        nonlinear_quiet = not cable_mode_excited(m)
        rows.append(Comparison(
            f"Cable–load mode, irregular, {label}",
            f"{'damped' if linear_stable else 'unstable'} (ζ = {zeta:.3g})",
            "quiet" if nonlinear_quiet else
            "excited" if m.stable else "unstable: " + "; ".join(m.instability_reasons),
            "agrees" if linear_stable == nonlinear_quiet else "differs", "text"))
    d = predictions["regular"]
    pred = predict_stroke_regular(d.config, d.servo, d.gains, period_s=d.config.sea.period_s,
                                  tip_amplitude_m=d.config.vessel.heave_amplitude_m,
                                  drag_N_s_m=d.regular.drag_N_s_m)
    meas = records["regular"].run.metrics.stroke_used_m
    rows.append(Comparison("Stroke used (ptp), regular waves [m]", pred, meas,
                           _verdict(pred, meas, STROKE_TOLERANCE, True), "number"))
    d = predictions["irregular_p"]
    window = d.config.sim.duration_s - d.config.sim.transient_s
    pred = predict_stroke_irregular(d.config, d.servo, d.gains, d.tip_omega_rad_s,
                                    d.tip_density, window_s=window,
                                    drag_N_s_m=d.irregular.drag_N_s_m)
    meas = records["irregular_p"].run.metrics.stroke_used_m
    rows.append(Comparison("Stroke used (ptp), irregular, P only [m] (Rayleigh estimate)",
                           pred, meas, _verdict(pred, meas, STROKE_TOLERANCE, True), "number"))
    return rows


# --------------------------------------------------------------------------------------------
# Thesis statements
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ThesisCheck:
    """A statement of the thesis beside the value hcctrl computes."""

    statement: str
    thesis: str
    hcctrl: str
    verdict: str

    def to_json_dict(self) -> dict[str, str]:
        return asdict(self)


def thesis_checks(sea: SeaReport, design: DesignReport, records: Mapping[str, RunRecord]
                  ) -> list[ThesisCheck]:
    """The thesis's statements about its parameter set (the embedded baseline)."""
    def within(value: float, target: float, tol: float) -> str:
        return "agrees" if abs(value - target) <= tol else "differs"

    regular = [records[k].run.metrics for k in
               ("regular", "thesis_regular_2000m", "thesis_regular_3000m")]
    p100 = records["thesis_irregular_p_100m"].run.metrics
    p100_excited = cable_mode_excited(p100)
    tension = [records[k].run.metrics.attenuation for k in
               ("irregular_tension", "thesis_irregular_tension_100m",
                "thesis_irregular_tension_10m")]
    exact = [records[f"thesis_exact_tension_{int(length)}m"].run.metrics.attenuation
             for length in THESIS_TENSION_LENGTHS_M]
    omega_h, gm = design.servo.omega_h_rad_s, design.loop.gain_margin_dB
    lim, lim_poles = design.K_p_limit, design.K_p_limit_from_poles
    res = design.resonance
    return [
        ThesisCheck("ω_h ≈ 170 rad/s (6.35)", "170 rad/s", f"{omega_h:.2f} rad/s",
                    within(omega_h, 170.0, 1.7)),
        ThesisCheck("GM = 6 dB at K_p of (6.37)", "6 dB", f"{gm:.3f} dB", within(gm, 6.0, 0.1)),
        ThesisCheck("instability above K_p of (6.36)", f"{lim:.5g} m/m",
                    f"{lim_poles:.5g} m/m from closed-loop poles",
                    within(lim_poles / lim, 1.0, 0.005)),
        ThesisCheck("4√m0 = H_1/3 (2.5)", "2.5 m", f"{sea.hs_m:.4f} m",
                    within(sea.hs_m, 2.5, 0.0125)),
        ThesisCheck("2π m0/m1 = T̄ (2.4)", "6 s", f"{sea.t1_s:.4f} s", within(sea.t1_s, 6.0, 0.06)),
        ThesisCheck("modal frequency ω0 = (4B/5)^¼ (2.8)", "0.808 rad/s",
                    f"{sea.omega_modal_rad_s:.4f} rad/s",
                    within(sea.omega_modal_rad_s, 0.808, 0.004)),
        ThesisCheck("resonance length, T = 6 s (6.3)", "≈ 1289 m",
                    f"{res.resonance_length_regular_m:.1f} m",
                    within(res.resonance_length_regular_m, 1289.0, 5.0)),
        ThesisCheck("resonance length, modal frequency (6.3)", "≈ 2166 m",
                    f"{res.resonance_length_modal_m:.1f} m",
                    within(res.resonance_length_modal_m, 2166.0, 10.0)),
        ThesisCheck("regular waves, P control: attenuation 86–97 % (500, 2000, 3000 m)",
                    "86–97 %", ", ".join(pct(m.attenuation, 1) for m in regular)
                    + " (std form); amplitude form "
                    + ", ".join(pct(m.attenuation_amplitude, 1) for m in regular),
                    "agrees" if all(0.86 <= m.attenuation <= 0.97 for m in regular)
                    else "differs"),
        ThesisCheck("irregular sea with cable-tension feedback (500, 100, 10 m; proportional "
                    "term where recommended), the thesis's exact static force F_c0: > 98 %",
                    "> 98 %",
                    ", ".join(pct(a) for a in exact) + " (std form, exact F_c0); with the "
                    "drift criterion and remedy of the default design "
                    + ", ".join(pct(a) for a in tension),
                    "agrees" if all(a > 0.98 for a in exact) else "differs"),
        ThesisCheck("P only on a 100 m cable in irregular seas excites the cable–load mode "
                    "(fig. 6.15)", "excited / unstable",
                    ("excited" if p100_excited else "not excited")
                    + f" (attenuation {pct(p100.attenuation)}, "
                    + ("stable" if p100.stable else
                       "unstable: " + "; ".join(p100.instability_reasons)) + ")",
                    "agrees" if p100_excited else "differs"),
    ]


# --------------------------------------------------------------------------------------------
# The design verdict
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Check:
    """One check behind the verdict: what, the values it rests on, pass or fail."""

    name: str
    detail: str
    passed: bool


@dataclass(frozen=True)
class DesignVerdict:
    """Does the design pass its checks, which limits bind, and what the reader must know."""

    checks: tuple[Check, ...]
    binding_limits: tuple[str, ...]
    findings: tuple[str, ...]

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    @property
    def headline(self) -> str:
        """One line: PASS or FAIL and why."""
        failed = [c.name for c in self.checks if not c.passed]
        if not failed:
            return f"PASS: the design passes all {len(self.checks)} checks."
        return (f"FAIL: {len(failed)} of {len(self.checks)} checks fail: "
                + "; ".join(failed) + ".")

    def to_json_dict(self) -> dict[str, Any]:
        return {"passed": self.passed, "headline": self.headline,
                "checks": [asdict(c) for c in self.checks],
                "binding_limits": list(self.binding_limits), "findings": list(self.findings)}


def run_check(r: RunRecord) -> Check:
    """The check of one run: it passes when the run is operable (its metrics' judgement against
    ``[criteria]``, the one ``hcctrl sweep`` gives a cell); the detail names what failed."""
    m = r.run.metrics
    problems = list(m.instability_reasons)
    problems += [f"{CRITERION_LABELS[name]} at {pct(u, 0)} of its limit ({name})"
                 for name, u in m.utilisation.items() if name != "stable" and not u <= 1.0]
    limiting = (m.limiting if m.limiting == "stable"
                else f"{m.limiting} at {pct(m.limiting_utilisation, 0)} of its limit")
    detail = (f"attenuation {pct(m.attenuation)} (std form), stroke {pct(m.stroke_used_fraction, 0)}"
              f" used, spool {pct(m.spool_max_fraction, 0)}; limiting criterion {limiting}")
    if problems:
        detail += "; " + "; ".join(problems)
    return Check(f"nonlinear run: {r.spec.title}", detail, m.operable)


def _binding(design: DesignReport, records: Mapping[str, RunRecord]) -> tuple[str, ...]:
    """Dimensioning checks, criteria of the judged runs used to ``criteria.binding_utilisation``
    and the limit events of those runs."""
    binding = design.config.criteria.binding_utilisation
    out = []
    for c in design.checks:
        use = c.required / c.available if c.available > 0 else math.inf
        if use >= binding:
            q = dimensioning_quantity(c.name)
            out.append(f"{q.label}: {pct(use, 0)} of {q.value(c.available)} needed")
    for key in judged_runs(design.config):
        r = records[key]
        m, title = r.run.metrics, r.spec.title
        out += [f"{CRITERION_LABELS[name]}: {pct(m.utilisation[name], 0)} of its limit "
                f"({name}, {title})" for name in CRITERIA
                if name != "stable" and m.utilisation[name] >= binding]
        out += [f"{LIMIT_EVENTS[kind]} ({title})" for kind in m.limits_hit]
    return tuple(out)


def _fault_finding(records: Mapping[str, RunRecord]) -> str | None:
    faults = [records[k] for k in ("fault", "fault_active_only",
                                   "fault_active_only_balance_valve") if k in records]
    if not faults:
        return None
    parts = []
    for r in faults:
        m = r.run.metrics
        notes = [n for n, hit in (("end stop", m.end_stop_hit),
                                  ("unstable", not m.stable)) if hit]
        parts.append(f"{r.spec.title}: attenuation {pct(m.attenuation, 1)}"
                     + (f" ({', '.join(notes)})" if notes else ""))
    return "Faults: " + "; ".join(parts) + "."


def design_verdict(design: DesignReport, records: Mapping[str, RunRecord],
                   compared: list[Comparison], thesis: list[ThesisCheck] | None,
                   lowering_operable: Mapping[str, bool] | None = None) -> DesignVerdict:
    """Judge the configured design (module docstring) and collect the findings.

    Parameters
    ----------
    design : DesignReport
        Linear design of the configured system.
    records : mapping
        The finished runs of the plan, by key.
    compared : list of Comparison
        Prediction vs verification.
    thesis : list of ThesisCheck, optional
        The thesis statements (baseline only).
    lowering_operable : mapping, optional
        Tension-gains mode of each lowering run (``"scheduled"``, ``"fixed"``) -> every
        window operable.
    """
    checks = []
    for c in design.checks:
        q = dimensioning_quantity(c.name)
        checks.append(Check(f"dimensioning: {q.label}",
                            f"{q.value(c.required)} needed, {q.value(c.available)} available",
                            c.ok))
    lp = design.loop
    checks.append(Check(
        f"P loop stable with gain margin ≥ {GAIN_MARGIN_REQUIRED_DB:g} dB (6.37)",
        f"K_p = {fmt(lp.K_p)} m/m: gain margin {lp.gain_margin_dB:.2f} dB, phase margin "
        f"{lp.phase_margin_deg:.1f}°", bool(lp.stable) and
        lp.gain_margin_dB >= GAIN_MARGIN_REQUIRED_DB - 1e-9))
    judged = judged_runs(design.config)
    checks += [run_check(records[k]) for k in judged]

    findings = []
    zeta = damping_ratio(design.cable_mode_pole)
    if zeta <= 0.0:
        t = design.tension
        findings.append(
            f"Warning: with the configured gains the cable–load mode is unstable in the linear "
            f"model (ζ = {zeta:.2g} at {design.config.cable.length_m:g} m); the recommended "
            f"cable-tension feedback K_I = {fmt(t.integral_gain_recommended, 3)} m/(N s) damps "
            f"it (ζ = {t.mode_damping_recommended:.2g}).")
    for key in (k for k in CONFIGURED_RUNS if k not in judged and k in records):
        r = records[key]
        m = r.run.metrics
        findings.append(f"For comparison, {r.spec.title[0].lower() + r.spec.title[1:]}: "
                        f"attenuation {pct(m.attenuation)}, "
                        + ("stable" if m.stable else
                           "unstable: " + "; ".join(m.instability_reasons)) + ".")
    differ = [c for c in compared if not c.agrees]
    findings.append(f"The nonlinear runs confirm {len(compared) - len(differ)} of "
                    f"{len(compared)} linear predictions"
                    + ("; not confirmed: " + "; ".join(f"{c.quantity}: predicted {c.cell(c.predicted)},"
                                                  f" run {c.cell(c.measured)}" for c in differ)
                       if differ else "") + ".")
    fault = _fault_finding(records)
    if fault:
        findings.append(fault)
    if lowering_operable:
        low = design.config.lowering
        findings.append(f"Lowering {low.start_length_m:g} → {low.end_length_m:g} m: "
                        + ", ".join(f"{'every window' if ok else 'windows not'} operable with "
                                    f"{mode} tension gains"
                                    for mode, ok in lowering_operable.items()) + ".")
    if thesis is not None:
        agree = sum(t.verdict == "agrees" for t in thesis)
        findings.append(f"Thesis statements: {agree} of {len(thesis)} reproduced.")
    return DesignVerdict(tuple(checks), _binding(design, records), tuple(findings))
