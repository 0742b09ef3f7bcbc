"""Dynamic amplification of the hook load: DAF = F_max / F_static, and the code's reference.

A run's DAF is its largest cable force over the static one, F_c,max / F_c0: what the rigging of
the lift must be designed for as a multiple of the static hook load. Lifting codes give the DAF
to assume when no analysis shows otherwise. :func:`offshore_in_air_daf` is GL Noble Denton's
0027/ND *Guidelines for marine lifting & lowering operations*, Rev 11 (14 Dec 2015; Rev 11.2
of 8 Jul 2016, now replaced by DNV-ST-N001), Table 5-1 "Dynamic amplification factors (DAF) in
air", column "Offshore" (a lift by a crane vessel from another vessel to a fixed platform):

================= ===============================
gross weight W     DAF offshore
================= ===============================
3 t < W <= 100 t   1 + 0.25 sqrt(100 / SHL)
100 < W <= 300 t   1.25
300 < W <= 1000 t  1.20
1000 < W <= 2500 t 1.15
W > 2500 t         1.10
================= ===============================

SHL is the static hook load [t]; items under 3 t are taken as 3 t (note 1 of the table). The
factor is for a lift *in air*; a subsea lowering through the water column is a different load
case (DNV-RP-H103), so the factor is a reference line for the compensated load, not a limit.
"""

from __future__ import annotations

import math

KG_PER_TONNE = 1000.0
MIN_WEIGHT_T = 3.0  # 0027/ND Table 5-1 note 1: lighter items are taken as 3 t
# (upper bound of gross weight [t], offshore DAF) above 100 t; up to 100 t the formula applies
OFFSHORE_DAF_STEPS = ((300.0, 1.25), (1000.0, 1.20), (2500.0, 1.15), (math.inf, 1.10))
REFERENCE = "GL Noble Denton 0027/ND Rev 11, Table 5-1 (offshore, in air)"


def dynamic_amplification_factor(force_max_N: float | None,
                                 force_static_N: float | None) -> float | None:
    """DAF = F_max / F_static [-]; None when either is unknown or F_static is not positive.

    Parameters
    ----------
    force_max_N : float or None
        Largest cable force over the judged window [N].
    force_static_N : float or None
        Static cable force F_c0 [N].
    """
    if force_max_N is None or force_static_N is None:
        return None
    if not (math.isfinite(force_max_N) and math.isfinite(force_static_N)) or force_static_N <= 0:
        return None
    return force_max_N / force_static_N


def offshore_in_air_daf(gross_weight_kg: float, static_hook_load_kg: float | None = None) -> float:
    """The offshore in-air DAF of 0027/ND Table 5-1 (module docstring) for a gross weight.

    Parameters
    ----------
    gross_weight_kg : float
        Gross weight W of the lifted item [kg].
    static_hook_load_kg : float, optional
        Static hook load SHL [kg] (W plus rigging); default W.

    Returns
    -------
    float
    """
    weight_t = max(gross_weight_kg / KG_PER_TONNE, MIN_WEIGHT_T)
    if weight_t <= 100.0:
        shl_t = max((static_hook_load_kg if static_hook_load_kg is not None
                     else gross_weight_kg) / KG_PER_TONNE, MIN_WEIGHT_T)
        return 1.0 + 0.25 * math.sqrt(100.0 / shl_t)
    return next(daf for upper, daf in OFFSHORE_DAF_STEPS if weight_t <= upper)
