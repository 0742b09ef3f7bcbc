"""Linear model of the compensated lift: crane tip -> servo -> sheave -> cable -> load.

Geometry (fig. 6.1): the cable top moves z_tip + 2 x_p and the sheave carries 2 F_c.
Perturbations about the static equilibrium:

* cable (6.2): F_c = K_c (z_tip + 2 x_p - z_lo), K_c = EA/L;
* load (6.4) with linearised drag (6.5): (M_lo + A_lo + M_c) z_lo'' + d z_lo' = F_c;
* servo (6.30)-(6.32) with load force F_L = 2 F_c;
* control: x_v = K_p (x_d - x_p) + u_v, x_d = -z_tip/2 - K_I I - K_P e (6.1, 6.7) with the
  force error e = F_c + dF_c0 - F^ against the tracked static force F^' = (F_c + dF_c0 - F^)/T_f
  and the leaky integral I' = e - I/T_a (the drift remedy of :mod:`hcctrl.controller`;
  T_f = T_a = inf is the plain integral of the thesis), with the spool dynamics x_v/x_v,cmd
  (:func:`analysis.servo.spool_tf`) when configured. The input u_v, added to the spool command,
  carries what the motion sensor, the feedforward and the delay compensation change
  (:mod:`analysis.sensing`); dF_c0 is an optional input: the error of the static force the
  controller starts from (true minus believed F_c0).

The tension feedback *lowers* the reference when the tension rises (pays out), which makes the
integral term act as a dashpot in series with the cable spring and damps the cable-load mode;
with the opposite sign every K_I > 0 destabilises it (tests/test_analysis_tension.py).
Neglected: the sheave inertia force m_t z_tip'' in the vessel frame (a few kN) and the gas
spring of the passive cylinder (~1e5 N/m against a servo stiffness ~1e10 N/m at low frequency).
"""

from __future__ import annotations

import math

import control as ct
import numpy as np

from analysis.servo import ServoLinearization, servo_matrices, servo_state_space, spool_tf
from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import cable_load_mass, cable_stiffness

LOAD_STATES = ("z_lo", "v_lo")


def tension_matrices(k_i: float, k_pt: float, r_f: float, r_a: float
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """State-space matrices of the tension feedback F_c, dF_c0 -> x_t with both remedy states.

    States (F_ref, int_F_c): F_ref' = r_f (e_0 - F_ref), int' = e_0 - F_ref - r_a int with
    e_0 = F_c + dF_c0 the force above the believed static force; x_t = K_P (F_ref - e_0) -
    K_I int. r_f = 1/T_f, r_a = 1/T_a [1/s] (0: no tracking, no leak).
    """
    a = np.array([[-r_f, 0.0], [-1.0, -r_a]])
    b = np.array([[r_f, r_f], [1.0, 1.0]])
    c = np.array([[k_pt, -k_i]])
    d = np.array([[-k_pt, -k_pt]])
    return a, b, c, d


def tension_block(gains: ControllerGains) -> ct.StateSpace:
    """The tension feedback F_c, dF_c0 -> x_t (reference shift) [m] with the drift remedy.

    :func:`tension_matrices` with only the states present: ``F_ref`` (tracked static force,
    when T_f < inf) and ``int_F_c`` (the leaky integral, when K_I > 0); an absent state would
    be an unobservable pole at s = 0 or at -1/T_f (dropping it is exact: it stays at 0).
    """
    r_f = gains.force_reference_rate
    a, b, c, d = tension_matrices(gains.tension_integral_gain, gains.tension_proportional_gain,
                                  r_f, gains.integral_leak_rate)
    keep = [i for i, present in enumerate((r_f > 0.0, gains.tension_integral_gain != 0.0))
            if present]
    names = ["F_ref", "int_F_c"]
    if not keep:
        return ct.ss([], [], [], d, inputs=["F_c", "dF_c0"], outputs="x_t", name="tension")
    return ct.ss(a[np.ix_(keep, keep)], b[keep], c[:, keep], d, inputs=["F_c", "dF_c0"],
                 outputs="x_t", states=[names[i] for i in keep], name="tension")


def _load_block(mass_kg: float, drag_N_s_m: float) -> ct.StateSpace:
    """The load (6.4) with linearised drag (6.5): F_c -> z_lo."""
    return ct.ss([[0.0, 1.0], [0.0, -drag_N_s_m / mass_kg]], [[0.0], [1.0 / mass_kg]],
                 [[1.0, 0.0]], [[0.0]], inputs="F_c", outputs="z_lo", states=list(LOAD_STATES),
                 name="load")


def _plant_blocks(config: Config, lin: ServoLinearization, k_p: float,
                  length_m: float | None, drag_N_s_m: float) -> list[ct.StateSpace]:
    """Servo, load, cable, sheave, P controller (input x_t: the tension shift) and spool."""
    k_c = cable_stiffness(config, length_m)
    mass = cable_load_mass(config, length_m)
    cable = ct.ss([], [], [], [[k_c, 2.0 * k_c, -k_c]], inputs=["z_tip", "x_p", "z_lo"],
                  outputs="F_c", name="cable")
    sheave = ct.ss([], [], [], [[2.0]], inputs="F_c", outputs="F_L", name="sheave")
    spool = spool_tf(config)
    control = ct.ss([], [], [], [[-0.5 * k_p, k_p, -k_p, 1.0]],
                    inputs=["z_tip", "x_t", "x_p", "u_v"],
                    outputs="x_v" if spool is None else "x_v_cmd", name="controller")
    blocks = [servo_state_space(lin), _load_block(mass, drag_N_s_m), cable, sheave, control]
    if spool is not None:
        blocks.append(ct.ss(spool))
    return blocks


def lift_system(config: Config, lin: ServoLinearization, gains: ControllerGains, *,
                length_m: float | None = None, drag_N_s_m: float = 0.0,
                force_error_input: bool = False) -> ct.StateSpace:
    """The closed-loop lift as one python-control system.

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    gains : ControllerGains
        K_p, and the tension gains K_I [m/(N s)] and K_P [m/N].
    length_m : float, optional
        Cable length [m]; defaults to ``config.cable.length_m``.
    drag_N_s_m : float
        Linearised load drag d [N s/m] (see :mod:`analysis.transmissibility`).
    force_error_input : bool
        Add the second input ``dF_c0`` [N]: true minus believed static force.

    Returns
    -------
    control.StateSpace
        Inputs ``z_tip`` [m] (the ideal-sensor reference and the cable top), with
        ``force_error_input`` ``dF_c0`` [N], and ``u_v`` [m] (added to the spool command);
        outputs ``z_lo`` [m], ``x_p`` [m], ``F_c`` [N]
        (perturbations).
    """
    blocks = _plant_blocks(config, lin, gains.kp, length_m, drag_N_s_m) + [tension_block(gains)]
    inputs = ["z_tip", "dF_c0", "u_v"] if force_error_input else ["z_tip", "u_v"]
    return ct.interconnect(blocks, inplist=inputs, outlist=["z_lo", "x_p", "F_c"],
                           ignore_inputs=None if force_error_input else ["dF_c0"], name="lift")


def open_loop_plant(config: Config, lin: ServoLinearization, k_p: float, length_m: float
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """The lift open at the tension shift x_t, assembled directly: (A, B, C, D, state labels).

    The blocks of :func:`lift_system` without the tension feedback, written out (the same
    interconnection that :func:`control.interconnect` forms there, ~100 times faster, which
    the tension search and the robustness check need at every length and uncertainty point;
    tests/test_tension_search.py checks the two agree): servo (6.30)-(6.32) with the load
    force F_L = 2 F_c, the cable F_c = K_c (z_tip + 2 x_p - z_lo) (6.2), the load (6.4)
    without drag, the P controller x_v,cmd = K_p (x_t - z_tip/2 - x_p) + u_v and the spool
    dynamics (y'' = w_s^2 (x_v,cmd - y) - 2 zeta_s w_s y', x_v = y) when configured.
    Inputs z_tip [m], x_t [m], u_v [m]; outputs z_lo [m], x_p [m], F_c [N].
    """
    a_s, b_s = servo_matrices(lin)
    b_xv, b_fl = b_s[:, 0], b_s[:, 1]
    k_c = float(cable_stiffness(config, length_m))
    mass = float(cable_load_mass(config, length_m))
    spool = config.valve.spool_frequency_hz
    n = 5 if spool is None else 7
    x_p, v_lo, z_lo = 0, 4, 3
    # F_c = c_f x + d_f u, u = (z_tip, x_t, u_v)
    c_f = np.zeros(n)
    c_f[x_p], c_f[z_lo] = 2.0 * k_c, -k_c
    d_f = np.array([k_c, 0.0, 0.0])
    # the spool command x_v,cmd = c_cmd x + d_cmd u
    c_cmd = np.zeros(n)
    c_cmd[x_p] = -k_p
    d_cmd = np.array([-0.5 * k_p, k_p, 1.0])
    a = np.zeros((n, n))
    b = np.zeros((n, 3))
    a[:3, :3] = a_s
    a[:3] += 2.0 * np.outer(b_fl, c_f)  # F_L = 2 F_c
    b[:3] += 2.0 * np.outer(b_fl, d_f)
    if spool is None:
        a[:3] += np.outer(b_xv, c_cmd)
        b[:3] += np.outer(b_xv, d_cmd)
    else:
        w = 2.0 * math.pi * spool
        zeta = config.valve.spool_damping_ratio
        y, y_dot = 5, 6
        a[:3, y] += b_xv  # x_v = y
        a[y, y_dot] = 1.0
        a[y_dot] = w * w * c_cmd
        a[y_dot, y] -= w * w
        a[y_dot, y_dot] -= 2.0 * zeta * w
        b[y_dot] = w * w * d_cmd
    a[z_lo, v_lo] = 1.0
    a[v_lo] += c_f / mass
    b[v_lo] += d_f / mass
    c = np.zeros((3, n))
    c[0, z_lo], c[1, x_p] = 1.0, 1.0
    c[2] = c_f
    d = np.zeros((3, 3))
    d[2] = d_f
    labels = ["servo_x_p", "servo_v_p", "servo_p_L_MPa", "load_z_lo", "load_v_lo"]
    if spool is not None:
        labels += ["spool_x_v", "spool_x_v_dot"]
    return a, b, c, d, labels


#: coordinates of a point of :class:`LiftFamily`: K_I [m/(N s)], K_P [m/N], 1/T_f, 1/T_a [1/s],
#: the linearised drag d [N s/m]
FAMILY_PARAMETERS = ("K_I", "K_P", "r_f", "r_a", "drag")
FAMILY_INPUTS = ("z_tip", "dF_c0", "u_v")
FAMILY_OUTPUTS = ("z_lo", "x_p", "F_c")


class LiftFamily:
    """The closed-loop lift at one cable length as an exact affine family of matrices.

    theta = (K_I, K_P, r_f = 1/T_f, r_a = 1/T_a, d): with the plant P (servo, load, cable,
    sheave, P controller, spool) open at the tension shift x_t, the loop closes through
    :func:`tension_matrices`, in which every coordinate enters one row or one column:

        A(theta) = A_0 + K_I A_KI + K_P A_KP + r_f A_rf + r_a A_ra + d A_d,
        B(theta) = B_0 + K_P B_KP + r_f B_rf,   C, D constant,

    no products of coordinates (each term is rank one), so one interconnection per length gives
    every design, and an evaluation is one small eigenvalue problem (:mod:`analysis.modal`).
    The state is the plant's followed by (F_ref, int_F_c), both always present (with K_I = 0 or
    r_f = 0 they are unobservable or uncontrollable). Inputs z_tip [m], dF_c0 [N], u_v [m];
    outputs z_lo [m], x_p [m], F_c [N], as :func:`lift_system`.
    """

    def __init__(self, config: Config, lin: ServoLinearization, k_p: float,
                 length_m: float | None = None):
        self.length_m = config.cable.length_m if length_m is None else float(length_m)
        self.k_p = k_p
        self.mass_kg = float(cable_load_mass(config, self.length_m))
        self.cable_stiffness_N_m = float(cable_stiffness(config, self.length_m))
        a_p, b_p, c_p, d_p, labels = open_loop_plant(config, lin, k_p, self.length_m)
        n_p = a_p.shape[0]
        n = n_p + 2
        f_ref, integral = n_p, n_p + 1
        b_z, b_t, b_u = b_p[:, 0], b_p[:, 1], b_p[:, 2]
        c_f, d_fz = c_p[2], d_p[2, 0]  # F_c = c_f x + d_fz z_tip
        basis_a = np.zeros((6, n, n))
        basis_b = np.zeros((6, n, 3))
        # A_0, B_0: the plant, and the remedy states' e_0 = F_c + dF_c0 - F_ref terms
        basis_a[0, :n_p, :n_p] = a_p
        basis_a[0, integral, :n_p] = c_f
        basis_a[0, integral, f_ref] = -1.0
        basis_b[0, :n_p, 0], basis_b[0, :n_p, 2] = b_z, b_u
        basis_b[0, integral] = [d_fz, 1.0, 0.0]
        # K_I: x_t = -K_I int
        basis_a[1, :n_p, integral] = -b_t
        # K_P: x_t = K_P (F_ref - F_c - dF_c0)
        basis_a[2, :n_p, :n_p] = -np.outer(b_t, c_f)
        basis_a[2, :n_p, f_ref] = b_t
        basis_b[2, :n_p, 0], basis_b[2, :n_p, 1] = -b_t * d_fz, -b_t
        # r_f: F_ref' = r_f (F_c + dF_c0 - F_ref)
        basis_a[3, f_ref, :n_p] = c_f
        basis_a[3, f_ref, f_ref] = -1.0
        basis_b[3, f_ref] = [d_fz, 1.0, 0.0]
        # r_a: int' = ... - r_a int
        basis_a[4, integral, integral] = -1.0
        # d: the load's drag term, -d v_lo / M in the load's velocity row
        load = [labels.index(f"load_{name}") for name in LOAD_STATES]
        basis_a[5, load[1], load[1]] = -1.0 / self.mass_kg
        self.basis_a, self.basis_b = basis_a, basis_b
        self.c = np.hstack([c_p, np.zeros((3, 2))])
        self.d = np.column_stack([d_p[:, 0], np.zeros(3), d_p[:, 2]])
        self.state_labels = list(labels) + ["tension_F_ref", "tension_int_F_c"]
        self.load_states = load

    @staticmethod
    def coordinates(k_i, k_pt, r_f, r_a, drag=0.0) -> np.ndarray:
        """theta (..., 5) from its coordinates (scalars or broadcastable arrays)."""
        return np.stack(np.broadcast_arrays(*(np.asarray(x, dtype=float)
                                              for x in (k_i, k_pt, r_f, r_a, drag))), axis=-1)

    @staticmethod
    def gains_coordinates(gains: ControllerGains, drag: float = 0.0) -> np.ndarray:
        """theta (5,) of a controller."""
        return LiftFamily.coordinates(gains.tension_integral_gain,
                                      gains.tension_proportional_gain,
                                      gains.force_reference_rate, gains.integral_leak_rate, drag)

    def _weights(self, theta: np.ndarray) -> np.ndarray:
        theta = np.asarray(theta, dtype=float)
        return np.concatenate([np.ones(theta.shape[:-1] + (1,)), theta], axis=-1)

    def a_matrix(self, theta: np.ndarray) -> np.ndarray:
        """A(theta) (..., n, n)."""
        return np.einsum("...k,kij->...ij", self._weights(theta), self.basis_a)

    def b_matrix(self, theta: np.ndarray) -> np.ndarray:
        """B(theta) (..., n, 3), inputs z_tip, dF_c0, u_v."""
        return np.einsum("...k,kij->...ij", self._weights(theta), self.basis_b)

    def system(self, gains: ControllerGains, drag_N_s_m: float = 0.0) -> ct.StateSpace:
        """One member as a python-control system (the same input/output map as
        :func:`lift_system` with ``force_error_input=True``)."""
        theta = self.gains_coordinates(gains, drag_N_s_m)
        return ct.ss(self.a_matrix(theta), self.b_matrix(theta), self.c, self.d,
                     states=self.state_labels, inputs=list(FAMILY_INPUTS),
                     outputs=list(FAMILY_OUTPUTS), name="lift")


def cable_load_mode(system: ct.StateSpace) -> complex:
    """The closed-loop pole of the cable-load mode [rad/s] (upper half-plane when complex).

    The eigenvalue in which the load states (z_lo, v_lo) participate most (participation
    factors |w_ki v_ki| of right and left eigenvectors).
    """
    a = system.A
    eigvals, right = np.linalg.eig(a)
    left = np.linalg.inv(right)
    participation = np.abs(right * left.T)
    rows = [i for i, name in enumerate(system.state_labels) if name.endswith(LOAD_STATES)]
    weight = participation[rows].sum(axis=0)
    weight[eigvals.imag < 0.0] = -np.inf
    return complex(eigvals[int(np.argmax(weight))])


def damping_ratio(pole: complex) -> float:
    """zeta = -Re(s)/|s| of a pole (1 for a real stable pole, negative when unstable)."""
    return float(-pole.real / abs(pole)) if pole != 0 else 0.0
