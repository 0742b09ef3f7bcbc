"""The nonlinear plant linearised at rest against the (6.33) servo transfer function (fig. 6.7).

An application-layer check: it compares the two independent halves of hcctrl, the numerical
linearisation of :mod:`sim` and the analytic servo model of :mod:`analysis`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import control as ct
import numpy as np

import analysis
from hcctrl.config import Config

if TYPE_CHECKING:
    from matplotlib.figure import Figure

OMEGA_GRID_RAD_S = np.logspace(-1.0, 3.0, 401)  # the 0.1-1000 rad/s comparison band
LINEARIZATION_FIGURE_SIZE_IN = (8.0, 6.0)


@dataclass(frozen=True, eq=False)
class LinearizationCheck:
    """The numerically linearised plant against the (6.33) servo transfer function (fig. 6.7).

    Attributes
    ----------
    plant : control.StateSpace
        x_v -> x_p of the nonlinear plant linearised at static equilibrium.
    reference : control.TransferFunction
        x_v -> x_p of (6.33) from the analysis.
    omega_rad_s : ndarray
        Comparison grid [rad/s].
    omega_h_linearized_rad_s, omega_h_analysis_rad_s : float
        omega_h from the plant's eigenvalues and from (6.35) [rad/s].
    zeta_h_linearized, zeta_h_analysis : float
    magnitude_deviation_max_dB : float
        max |20 log10 |G_plant| - 20 log10 |G_(6.33)|| over the grid [dB].
    """

    plant: ct.StateSpace
    reference: ct.TransferFunction
    omega_rad_s: np.ndarray
    omega_h_linearized_rad_s: float
    omega_h_analysis_rad_s: float
    zeta_h_linearized: float
    zeta_h_analysis: float
    magnitude_deviation_max_dB: float

    @property
    def omega_h_relative_error(self) -> float:
        """(omega_h linearised - omega_h (6.35)) / omega_h (6.35)."""
        return self.omega_h_linearized_rad_s / self.omega_h_analysis_rad_s - 1.0

    def to_json_dict(self) -> dict[str, Any]:
        return {"omega_h_linearized_rad_s": self.omega_h_linearized_rad_s,
                "omega_h_analysis_rad_s": self.omega_h_analysis_rad_s,
                "omega_h_relative_error": self.omega_h_relative_error,
                "zeta_h_linearized": self.zeta_h_linearized,
                "zeta_h_analysis": self.zeta_h_analysis,
                "magnitude_deviation_max_dB": self.magnitude_deviation_max_dB,
                "omega_min_rad_s": float(self.omega_rad_s[0]),
                "omega_max_rad_s": float(self.omega_rad_s[-1])}


def linearization_check(config: Config, omega_rad_s: np.ndarray = OMEGA_GRID_RAD_S
                        ) -> LinearizationCheck:
    """Compare :func:`sim.linearize.linearize_plant` with the (6.33) x_v -> x_p function.

    Parameters
    ----------
    config : Config
    omega_rad_s : ndarray
        Frequency grid [rad/s], default 0.1-1000 rad/s.
    """
    from sim.linearize import linearize_plant

    linear = linearize_plant(config)
    servo = analysis.linearize_servo(config)
    plant = linear.spool_to_piston()
    reference = analysis.servo_spool_to_piston_tf(servo)
    mag_plant = ct.frequency_response(plant, omega_rad_s).magnitude
    mag_ref = ct.frequency_response(reference, omega_rad_s).magnitude
    deviation = float(np.max(np.abs(20.0 * np.log10(mag_plant / mag_ref))))
    return LinearizationCheck(plant=plant, reference=reference, omega_rad_s=omega_rad_s,
                              omega_h_linearized_rad_s=linear.omega_h_rad_s,
                              omega_h_analysis_rad_s=servo.omega_h_rad_s,
                              zeta_h_linearized=linear.zeta_h, zeta_h_analysis=servo.zeta_h,
                              magnitude_deviation_max_dB=deviation)


def linearization_plot(check: LinearizationCheck, axes: Any = None) -> np.ndarray:
    """``control.bode_plot`` of the linearised plant over the (6.33) transfer function on the
    check's grid (fig. 6.7); no margins (x_v -> x_p is the open servo, not a loop).

    Parameters
    ----------
    check : LinearizationCheck
    axes : array of 2 Axes, optional
        Magnitude and phase axes; a new figure when None.

    Returns
    -------
    ndarray
        The 2 x 1 array of Axes drawn on (magnitude, phase).
    """
    from hcctrl.plotting import panels_or_new

    axes = panels_or_new(axes, (2, 1), LINEARIZATION_FIGURE_SIZE_IN, sharex=True)
    axes[0, 0].set_title("Servo x_v -> x_p: linearised plant vs (6.33) (fig. 6.7)")
    drawn = ct.bode_plot([check.plant, check.reference], check.omega_rad_s, ax=axes, dB=True,
                         label=["nonlinear plant, linearised at rest",
                                "(6.33) transfer function"], title=False)
    # the two curves lie on each other where the check passes: the reference dashed on top
    for ax, (_, reference) in zip(axes[:, 0], drawn.lines[:, 0]):
        reference.set_linestyle("--")
        ax.legend(loc="lower left", fontsize="small")
    return axes


def linearization_figure(check: LinearizationCheck) -> Figure:
    """:func:`linearization_plot` on a figure of its own, to save."""
    from hcctrl.plotting import new_figure

    fig = new_figure(*LINEARIZATION_FIGURE_SIZE_IN)
    linearization_plot(check, fig.subplots(2, 1, sharex=True, squeeze=False))
    return fig
