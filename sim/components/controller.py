"""Compensator control law: P position control toward x_d = -z_tip/2 (6.1) with cable-tension
feedback on the reference (section 6.7)."""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def piston_reference(tip_heave_m: float, force_error_N: float, force_error_integral_N_s: float,
                     integral_gain: float, proportional_gain: float) -> float:
    """x_d = -z_tip/2 - K_I int(F_c - F_c0) dt - K_P (F_c - F_c0) [m].

    The tension terms lower the cable top while the cable is tighter than static (z up): the
    compensator then acts as a damper in series with the cable spring and takes energy out of
    the cable-load mode (the opposite sign would pump energy into it).
    """
    return (-0.5 * tip_heave_m - integral_gain * force_error_integral_N_s
            - proportional_gain * force_error_N)


@njit(cache=True)
def spool_command(kp: float, reference_m: float, piston_m: float, spool_max_m: float,
                  offset_m: float) -> float:
    """x_v = K_p (x_d - x_p) + offset, saturated at +-x_v,max [m] (offset: an open-loop spool
    input for linearisation, 0 in runs)."""
    return min(max(kp * (reference_m - piston_m) + offset_m, -spool_max_m), spool_max_m)
