"""Mechanical components: cable (6.2-6.3), load (6.4-6.5), sheave friction and end stops (6.6).

Forces are positive up (z up). The sheave equation is written in the vessel frame,
m_t (x_p'' + z_tip'') = sum of forces, (6.6) with the cylinder base moving with the vessel.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True)
def cable_force(stiffness_N_m: float, elongation_m: float) -> float:
    """Tension-only cable F_c = K_c max(dL, 0), (6.2) [N]; slack gives 0."""
    return stiffness_N_m * max(elongation_m, 0.0)


@njit(cache=True)
def morison_drag(half_rho_cd_a: float, velocity_m_s: float) -> float:
    """Quadratic drag D = 1/2 rho C_d A_p |v| v, (6.5) [N] (opposes the motion when subtracted)."""
    return half_rho_cd_a * abs(velocity_m_s) * velocity_m_s


@njit(cache=True)
def end_stop_force(x_m: float, v_m_s: float, half_stroke_m: float, k_N_m: float,
                   c_N_s_m: float) -> tuple[float, float]:
    """Stiff damped contact at the stroke limits +-half_stroke (push only).

    Returns
    -------
    force : float
        Contact force on the sheave [N] (0 inside the stroke).
    spring_power : float
        d/dt of the contact's strain energy 1/2 k delta^2 [W].
    """
    over = x_m - half_stroke_m
    if over > 0.0:
        return min(0.0, -k_N_m * over - c_N_s_m * v_m_s), k_N_m * over * v_m_s
    under = -half_stroke_m - x_m
    if under > 0.0:
        return max(0.0, k_N_m * under - c_N_s_m * v_m_s), -k_N_m * under * v_m_s
    return 0.0, 0.0


@njit(cache=True)
def end_stop_energy(x_m: float, half_stroke_m: float, k_N_m: float) -> float:
    """Strain energy stored in an end-stop contact [J]."""
    over = max(x_m - half_stroke_m, 0.0) + max(-half_stroke_m - x_m, 0.0)
    return 0.5 * k_N_m * over * over


@njit(cache=True)
def karnopp_friction(v_m_s: float, other_forces_N: float, coulomb_N: float, band_m_s: float,
                     stick_damping_N_s_m: float) -> float:
    """Coulomb friction on the sheave with Karnopp stick-slip (section 6.3) [N].

    Outside the band |v| < ``band_m_s`` the friction is -F_cou sign(v). Inside, it cancels the
    other forces up to F_cou (the thesis's F_K, so the sheave sticks) and additionally removes
    the residual band velocity with the damping ``stick_damping`` (so it comes to rest instead
    of creeping at a speed below the band).

    Parameters
    ----------
    v_m_s : float
        Piston velocity relative to the cylinder [m/s].
    other_forces_N : float
        Sum of all other forces on the sheave in the vessel frame, F_ext of section 6.3 [N].
    """
    if abs(v_m_s) >= band_m_s:
        return -coulomb_N * math.copysign(1.0, v_m_s)
    hold = other_forces_N + stick_damping_N_s_m * v_m_s
    return -min(max(hold, -coulomb_N), coulomb_N)
