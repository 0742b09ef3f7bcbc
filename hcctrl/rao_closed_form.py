"""Closed-form heave and pitch RAOs of Jensen, Mansour & Olsen (2004).

J. Juncher Jensen, A. E. Mansour, A. S. Olsen, "Estimation of ship motions using closed-form
expressions", Ocean Engineering 31 (2004) 61-85. The ship is a homogeneously loaded box of
length L, effective breadth B_e = C_b B (the block coefficient accounts for the hull form) and
draft T, in deep water. At zero speed (alpha = 1 in their notation), for wave number
k = w^2/g and heading chi (180 deg = head seas), with k_e = |k cos chi| and s = k_e L/2:

    A = 2 sin(k B_e / 2) exp(-k T)                sectional damping amplitude
    f = sqrt((1 - k T)^2 + (A^2 / (k B_e))^2)     excitation (Froude-Krylov + diffraction)
    kappa = exp(-k_e T)                           Smith correction
    F = kappa f sin(s)/s                          heave excitation
    G = kappa f (6/L) (sin(s)/s - cos(s)) / s     pitch excitation [1/m]
    R = 1 / (1 - 2 k T + j A^2/(k B_e))           dynamic amplification

    heave  H3 = F R          [m/m]
    pitch  H5 = j sgn(cos chi) G R    [rad/m]

JMO give the amplitudes |R| = [(1 - 2kT)^2 + (A^2/(k B_e))^2]^(-1/2) (heave and pitch share
the natural frequency w_n = sqrt(g / (2T)) of the box). Their phases are taken here from the
same single-degree-of-freedom oscillator, R above (as Fossen does for these formulas), and the
long-wave phases: heave follows the wave elevation at midships (H3 -> 1 as w -> 0); pitch
follows the wave slope, H5 -> j k cos chi, i.e. a quarter period behind the elevation in head
seas (theta positive bow down, :mod:`hcctrl.rao`). Sign changes of sin(s) (waves shorter than the
ship) are kept.

Limits: zero forward speed (a vessel on DP, as the thesis assumes), deep water, a slender
box-like monohull, linear waves, no coupling between heave and pitch. **Roll is not
modelled (zero)**: roll needs a roll natural period, damping and GM that the closed form does
not supply; for a crane tip off the centreline (y != 0) in oblique or beam seas use an RAO
table. The origin (motion reference point) is midships on the centreline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hcctrl.dimensioning import G
from hcctrl.rao import MotionRAO


@dataclass(frozen=True)
class JensenMansourOlsenRAO:
    """Closed-form heave/pitch RAO of a box-like monohull at zero speed (module docstring).

    Parameters
    ----------
    length_m : float
        Length L [m].
    beam_m : float
        Beam B [m].
    draft_m : float
        Draft T [m].
    block_coefficient : float
        C_b [-]; the box's breadth is C_b B.
    """

    length_m: float
    beam_m: float
    draft_m: float
    block_coefficient: float

    @property
    def natural_frequency_rad_s(self) -> float:
        """Heave and pitch natural frequency w_n = sqrt(g / (2 T)) [rad/s]."""
        return math.sqrt(G / (2.0 * self.draft_m))

    def evaluate(self, omega_rad_s: np.ndarray | float, heading_deg: float) -> MotionRAO:
        """Heave, roll (zero) and pitch responses at omega [rad/s] for heading [deg].

        Parameters
        ----------
        omega_rad_s : ndarray or float
            Angular frequencies > 0 [rad/s].
        heading_deg : float
            Wave propagation direction from the bow [deg], 180 = head seas.

        Returns
        -------
        MotionRAO
        """
        w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        length, draft = self.length_m, self.draft_m
        breadth = self.block_coefficient * self.beam_m
        cos_chi = math.cos(math.radians(heading_deg))
        k = w**2 / G
        k_e = np.abs(k * cos_chi)
        s = 0.5 * k_e * length
        a = 2.0 * np.sin(0.5 * k * breadth) * np.exp(-k * draft)
        damping = a**2 / (k * breadth)
        f = np.sqrt((1.0 - k * draft) ** 2 + damping**2)
        kappa = np.exp(-k_e * draft)
        sinc = np.sinc(s / math.pi)  # sin(s)/s, 1 at s = 0
        small = s < 1e-3
        s_safe = np.where(small, 1.0, s)
        pitch_shape = np.where(small, 2.0 * s / length - s**3 / (5.0 * length),
                               (6.0 / length) * (sinc - np.cos(s)) / s_safe)
        amplification = 1.0 / (1.0 - 2.0 * k * draft + 1j * damping)
        heave = kappa * f * sinc * amplification
        pitch = 1j * math.copysign(1.0, cos_chi) * kappa * f * pitch_shape * amplification
        return MotionRAO(heave=heave, roll=np.zeros_like(heave), pitch=pitch)
