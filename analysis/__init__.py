"""Linear design of the heave compensator on python-control (thesis 6.1, 6.5-6.8).

Everything a control engineer decides before a time-domain simulation: servo linearisation,
proportional-loop limits and margins, load transmissibility, cable-tension feedback,
cable-load resonance and the static dimensioning checks.
"""

from analysis.controller_resolution import resolve_controller
from analysis.design import DesignReport, design
from analysis.lift import cable_load_mode, lift_system
from analysis.loop import (
                           ProportionalLoop,
                           proportional_gain_6db,
                           proportional_gain_for_margin,
                           proportional_gain_limit,
                           proportional_loop,
                           stability_limit_from_poles,
)
from analysis.servo import (
                           OperatingPoint,
                           ServoLinearization,
                           ServoTransferFunctions,
                           default_operating_point,
                           flow_coefficients,
                           linearize_servo,
                           servo_spool_to_piston_tf,
                           servo_state_space,
                           servo_transfer_functions,
                           valve_load_flow,
)

__all__ = [
    "DesignReport", "design", "cable_load_mode", "lift_system", "resolve_controller",
    "OperatingPoint", "ProportionalLoop",
    "ServoLinearization", "ServoTransferFunctions",
    "default_operating_point", "flow_coefficients", "linearize_servo", "proportional_gain_6db",
    "proportional_gain_for_margin", "proportional_gain_limit", "proportional_loop",
    "servo_spool_to_piston_tf", "servo_state_space", "servo_transfer_functions",
    "stability_limit_from_poles", "valve_load_flow",
]
