"""Static equilibrium and static dimensioning of the compensator (thesis 6.2, 6.8, 6.17-6.24).

Both the linear analysis and the nonlinear plant take their hardware from here, so the sizes
they use cannot drift apart.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hcctrl.config import Config

ArrayOrFloat = float | np.ndarray  # cable quantities accept one length or an array

G = 9.81  # gravitational acceleration [m/s^2]


def static_cable_force(config: Config, length_m: float | None = None) -> float:
    """Cable force at rest [N]: submerged weight of load and cable, (6.4) with zero motion.

    The rope term is its submerged weight per length (``cable.submerged_weight_kg_m``).

    Parameters
    ----------
    config : Config
    length_m : float, optional
        Cable length [m]; defaults to ``config.cable.length_m``.
    """
    length = config.cable.length_m if length_m is None else length_m
    load = config.load
    rope = config.cable.submerged_weight_kg_m * length
    return (load.mass_kg + rope - load.water_density_kg_m3 * load.volume_m3) * G


def cable_stiffness(config: Config, length_m: ArrayOrFloat | None = None) -> ArrayOrFloat:
    """Cable spring K_c = EA / L, (6.2) [N/m].

    Parameters
    ----------
    config : Config
    length_m : float, optional
        Unstretched cable length L [m] (scalar or array); defaults to ``config.cable.length_m``.
    """
    length = config.cable.length_m if length_m is None else np.asarray(length_m, float)
    return config.cable.ea_N / length


def cable_load_mass(config: Config, length_m: ArrayOrFloat | None = None, *,
                    include_cable_mass: bool = True) -> ArrayOrFloat:
    """Mass of the cable-load mode M = M_lo + A_lo + M_c(L), (6.3)-(6.4) [kg].

    Load mass, hydrodynamic added mass and (unless ``include_cable_mass`` is False, as the
    thesis's resonance estimate of section 6.8.1) the cable mass mu L lumped with the load.

    Parameters
    ----------
    config : Config
    length_m : float, optional
        Cable length L [m]; defaults to ``config.cable.length_m``.
    include_cable_mass : bool
        Add mu L.
    """
    length = config.cable.length_m if length_m is None else np.asarray(length_m, float)
    cable = config.cable.mass_per_length_kg_m * length if include_cable_mass else 0.0
    return config.load.mass_kg + config.load.added_mass_kg + cable


def cable_load_frequency(config: Config, length_m: ArrayOrFloat | None = None, *,
                         include_cable_mass: bool = True) -> ArrayOrFloat:
    """Natural frequency of the load on the cable spring, omega_c = sqrt(K_c / M) [rad/s].

    K_c from (6.2) (:func:`cable_stiffness`), M from :func:`cable_load_mass`.

    Parameters
    ----------
    config : Config
    length_m : float, optional
        Cable length L [m]; defaults to ``config.cable.length_m``.
    include_cable_mass : bool
        Lump the cable mass mu L with the load (False: the thesis's section 6.8.1 estimate).
    """
    omega = np.sqrt(cable_stiffness(config, length_m)
                    / cable_load_mass(config, length_m, include_cable_mass=include_cable_mass))
    return float(omega) if np.ndim(omega) == 0 else omega


@dataclass(frozen=True)
class Dimensioning:
    """Active cylinder, valve and damping sizes derived from the requirements.

    Attributes
    ----------
    piston_area_m2 : A_p = F_max / (p_L eta_mh), (6.17) [m^2]; the cylinder is symmetric.
    design_load_pressure_Pa : p_L used in (6.17) and (6.23) [Pa].
    q_max_m3_s : Q_max = A_p v_p,max, (6.21) [m^3/s].
    valve_area_max_m2 : A_v,max = Q_max / (C_d sqrt(p_L / 2 rho)), (6.23) [m^2].
    flow_area_coefficient_m : b = A_v,max / x_v,max, (6.24) [m].
    chamber_volume_m3 : V_10 = V_20, oil volume per chamber at mid-stroke [m^3].
    total_volume_m3 : V_t = V_10 + V_20 [m^3].
    damping_active_N_s_m : B_ahc from (6.8) with the oil bulk modulus [N s/m].
    damping_passive_N_s_m : B_phc from (6.8) with beta of air, 0 without the passive cylinder.
    """

    piston_area_m2: float
    design_load_pressure_Pa: float
    q_max_m3_s: float
    valve_area_max_m2: float
    flow_area_coefficient_m: float
    chamber_volume_m3: float
    total_volume_m3: float
    damping_active_N_s_m: float
    damping_passive_N_s_m: float

    @property
    def damping_total_N_s_m(self) -> float:
        """B = B_phc + B_ahc, (6.7) [N s/m]."""
        return self.damping_active_N_s_m + self.damping_passive_N_s_m


def viscous_damping(area_m2: float, zeta: float, bulk_modulus_Pa: float, mass_kg: float,
                    volume_m3: float) -> float:
    """Viscous friction coefficient B_hc = 4 A_p zeta_h sqrt(beta m_t / V_t), (6.8) [N s/m]."""
    return 4.0 * area_m2 * zeta * math.sqrt(bulk_modulus_Pa * mass_kg / volume_m3)


def dimension(config: Config) -> Dimensioning:
    """Size the active cylinder and the servo valve from the config's requirements.

    Parameters
    ----------
    config : Config

    Returns
    -------
    Dimensioning
    """
    act, valve, sup, pas = config.active, config.valve, config.supply, config.passive
    p_l = act.load_pressure_ratio * sup.pressure_Pa
    area = act.max_force_N / (p_l * act.efficiency)  # (6.17)
    q_max = area * act.piston_speed_max_m_s  # (6.21)
    valve_area = q_max / (valve.discharge_coefficient
                          * math.sqrt(p_l / (2.0 * sup.oil_density_kg_m3)))  # (6.23)
    b = valve_area / valve.spool_max_m  # (6.24)
    v_chamber = act.dead_volume_m3 + area * act.stroke_m / 2.0
    v_t = 2.0 * v_chamber
    b_active = viscous_damping(area, act.damping_ratio, sup.oil_bulk_modulus_Pa,
                               act.moving_mass_kg, v_t)
    b_passive = 0.0
    if pas.enabled:
        # (6.8) with beta of air, the mean of the two passive areas and both gas volumes.
        b_passive = viscous_damping(0.5 * (pas.area_piston_side_m2 + pas.area_rod_side_m2),
                                    act.damping_ratio, pas.air_bulk_modulus_Pa,
                                    act.moving_mass_kg,
                                    pas.gas_volume_m3 + pas.rod_side_volume_m3)
    return Dimensioning(piston_area_m2=area, design_load_pressure_Pa=p_l, q_max_m3_s=q_max,
                        valve_area_max_m2=valve_area, flow_area_coefficient_m=b,
                        chamber_volume_m3=v_chamber, total_volume_m3=v_t,
                        damping_active_N_s_m=b_active, damping_passive_N_s_m=b_passive)


def passive_precharge_pressure(config: Config) -> float:
    """Gas-side absolute pressure p_P1 at mid-stroke that balances the static load [Pa].

    The passive cylinder carries 2 F_c + m_t g against the rod-side air (section 6.4), so the
    piston oscillates about mid-stroke and the active cylinder carries no static load.
    """
    pas = config.passive
    load = 2.0 * static_cable_force(config) + config.active.moving_mass_kg * G
    return (load + pas.rod_side_pressure_Pa * pas.area_rod_side_m2) / pas.area_piston_side_m2
