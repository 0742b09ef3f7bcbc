"""The static-force error the engagement leaves, as a linear functional of the cable force.

With the measured estimate the tension feedback runs during the averaging
(:mod:`sim.components.controller`): the tracked static force F^ starts at the first sample
F_c(0) and follows F^' = r(t) (F_c - F^), r = 1/max(t, T_0), T_0 = min(T_f, T), while the
integral term integrates I' = K_I (F_c - F^) (its leak T_a is slow against T and left out
here). From T = ``controller.engagement_average_s`` on, F^ follows the remedy's rate 1/T_f.

In the remedy's loop the slow combination J = I - K_I T_f (F^ - F_c0) changes only through the
leak (I' = K_I e and F^' = e / T_f), and a step error dF of F^ is the offset J = -K_I T_f dF,
which the drift criterion bounds (:mod:`analysis.tension_search`). During the averaging
J' = K_I (1 - T_f r(t)) e, so the engagement leaves the remedy's loop with the equivalent step

    dF_eq = (F^(T) - F_c0) - J(T) / (K_I T_f),

the estimate's error proper and the offset the averaging's slower rate let the integral
collect. Both are linear in the force fluctuation w = F_c - F_c0 over [0, T]; for
w = e^{j w t} (e = w - (F^ - F_c0), the first sample included) they are, in closed form with
the exponential integral E1 (:func:`equivalent_step_response`):

* t <= T_0: F^ - F_c0 = e^{-t/T_0} + (e^{jwt} - e^{-t/T_0}) / (1 + j w T_0), and
  J / K_I = (1 - T_f/T_0) T_0 (eps(t) - eps(0)) (the weight is constant there);
* T_0 < t <= T (only when T_0 = T_f < T): d(t eps)/dt = w, and by parts
  J / K_I = (T - T_f) eps(T) - int_{T_f}^T eps dt, int eps dt from
  int_a^b e^{jwt}/t dt = E1(-j w a) - E1(-j w b).

At w = 0 dF_eq = 1 (a constant force error is the static error). The variance of dF_eq is
int S_F(w) |G(w)|^2 dw with S_F the cable-force spectrum of the loop
(:func:`equivalent_step_kernel` averages |G|^2 over the cells of a quadrature: it oscillates in
w with a period 2 pi/(T - T_0), finer than the quadrature of the spectrum).
"""

from __future__ import annotations

import numpy as np
from scipy.special import exp1

_CELL_SAMPLES = 32  # samples of |G|^2 per quadrature cell


def equivalent_step_response(omega_rad_s: np.ndarray, averaging_s: float,
                             force_reference_time_s: float) -> np.ndarray:
    """G(w): dF_eq for the force fluctuation w(t) = e^{j w t} (module docstring), at w > 0.

    Parameters
    ----------
    omega_rad_s : ndarray
        Frequencies w > 0 [rad/s].
    averaging_s : float
        T, ``controller.engagement_average_s`` [s] (> 0).
    force_reference_time_s : float
        T_f of the remedy [s] (> 0; inf: none).
    """
    w = np.asarray(omega_rad_s, float)
    t_e, t_f = float(averaging_s), float(force_reference_time_s)
    t_0 = min(t_f, t_e)
    jw = 1j * w

    def eps_exponential(t: float) -> np.ndarray:  # F^ - F_c0 for t <= T_0, eps(0) = 1
        decay = np.exp(-t / t_0)
        return decay + (np.exp(jw * t) - decay) / (1.0 + jw * t_0)

    eps_0 = eps_exponential(t_0)
    if not np.isfinite(t_f):  # no remedy (T_0 = T): after t_e F^ stays, its error is the step
        return eps_0
    j_0 = (1.0 - t_f / t_0) * t_0 * (eps_0 - 1.0)
    if t_0 >= t_e:  # the averaging is the exponential phase alone
        eps, j = eps_0, j_0
    else:  # T_0 = T_f < T: the cumulative mean, t eps = T_0 eps(T_0) + (e^{jwt} - e^{jwT_0})/jw
        a = t_0 * eps_0 - np.exp(jw * t_0) / jw
        eps = (a + np.exp(jw * t_e) / jw) / t_e
        integral = a * np.log(t_e / t_0) + (exp1(-jw * t_0) - exp1(-jw * t_e)) / jw
        j = j_0 + (t_e - t_f) * eps - integral
    return eps - j / t_f


def equivalent_step_kernel(nodes_rad_s: np.ndarray, averaging_s: float,
                           force_reference_time_s: float) -> np.ndarray:
    """|G(w)|^2 averaged over the cell of each node of an equally spaced quadrature (cells
    of one spacing centred on the nodes, the first and last halved), so that
    sum_k weights_k |H_F(w_k)|^2 kernel_k is the variance of dF_eq for a smooth |H_F|^2."""
    w = np.asarray(nodes_rad_s, float)
    h = w[1] - w[0]
    u = (np.arange(_CELL_SAMPLES) + 0.5) / _CELL_SAMPLES - 0.5
    lo = np.maximum(w[:, None] + h * u[None, :], 0.5 * h / _CELL_SAMPLES)
    g = equivalent_step_response(lo.ravel(), averaging_s, force_reference_time_s)
    return np.mean(np.abs(g.reshape(lo.shape)) ** 2, axis=1)
