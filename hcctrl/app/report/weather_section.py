"""The report's weather-window section (``hcctrl report --sweep DIR --hindcast FILE``): the
waiting on weather of the lift at the hindcast's site, per month, against the sweep's
operation limit (``hcctrl window --hindcast`` in the report).

The report's task :func:`weather_study` draws the figure; :func:`weather_section` writes the
section from the :class:`WeatherStudy`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from matplotlib.figure import Figure as MplFigure

from hcctrl.app.report.document import BulletList, Figure, Paragraph, Section, Table
from hcctrl.app.window import HindcastAnalysis
from hcctrl.app.window.plots import MONTHS, window_figure


def _pct(value: float | None) -> str:
    return f"{100 * value:.0f} %" if value is not None else "–"


def _hours(value: float | None) -> str:
    return f"{value:.0f}" if value is not None else "–"


@dataclass(frozen=True, eq=False)
class WeatherStudy:
    """The weather-window section's content.

    Attributes
    ----------
    analysis : HindcastAnalysis
        The hindcast judged against the sweep's operation limit.
    figure : Figure
        The monthly statistics.
    """

    analysis: HindcastAnalysis
    figure: Figure

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``weather_window``: ``hcctrl window --hindcast --json``."""
        return self.analysis.to_json_dict()


def weather_study(analysis: HindcastAnalysis,
                  save: Callable[[str, Callable[[], MplFigure], str], Figure]) -> WeatherStudy:
    """The analysis with its figure saved into the report."""
    return WeatherStudy(analysis, save(
        "weather_window", lambda: window_figure(analysis),
        "Per month: probability that a window of T_R starting at a random time is workable, "
        "share of the time workable, mean and P90 waiting time"))


def weather_section(study: WeatherStudy) -> Section:
    """The section "Weather window"."""
    analysis = study.analysis
    setup, st, s = analysis.setup, analysis.statistics, analysis.series
    t = setup.times
    limit = ", ".join(f"{hs:.2f} m at {tp:g} s" for tp, hs in zip(setup.limit.tp_s,
                                                                  setup.limit.hs_m))
    years = s.duration_s / (365.25 * 24 * 3600.0)
    best = max((m for m in st.months if m.window_probability is not None),
               key=lambda m: m.window_probability, default=None)
    worst = min((m for m in st.months if m.window_probability is not None),
                key=lambda m: m.window_probability, default=None)
    blocks: list = [
        Paragraph(f"Hindcast {s.path} ({s.kind}, {s.time_s.size} records over {years:.1f} "
                  f"years, step {s.step_s / 3600:.3g} h, {s.missing} missing) judged against "
                  f"the operation's {setup.limit_name} ({limit}). T_POP = {t.t_pop_h:.3g} h, "
                  f"T_C = {t.t_c_h:.3g} h, reference period T_R = {t.t_r_h:.3g} h "
                  f"({'weather restricted' if t.weather_restricted else 'not weather restricted'}"
                  "). A window of T_R starting at a step is workable when every step in it has "
                  "H_s at or below the limit at its T_p; a gap in the records is not workable."
                  + (f" Best month {MONTHS[best.month - 1]}: a window starts "
                     f"{_pct(best.window_probability)} of the time; worst "
                     f"{MONTHS[worst.month - 1]}: {_pct(worst.window_probability)}, "
                     f"P90 wait {_hours(worst.p90_wait_h)} h." if best is not None else "")),
        Table(["month", "P(window)", "mean wait [h]", "P90 wait [h]", "time workable"],
              [[MONTHS[m.month - 1] if m.month else "year", _pct(m.window_probability),
                _hours(m.mean_wait_h), _hours(m.p90_wait_h), _pct(m.share_workable)]
               for m in (*st.months, st.whole)],
              "Waiting on weather per calendar month of the start (all years of the hindcast)"),
        study.figure,
        BulletList(list(setup.notes)),
    ]
    return Section("Weather window", blocks)
