"""The search for the best admissible tension-feedback design at one cable length.

Decision variables x = (log K_I, log K_P, log T_f, log T_a) (K_P = 0 is a class of its own);
objective the predicted irregular attenuation of the run (std form, with the configured motion
sensor and its noise): 1 - sqrt((sigma_wave^2 + sigma_drift^2) / sigma_tip^2), sigma_drift the
std over the run's analysis window of the load's drift after the engagement (the response to a
static-force step of the estimate's size, :meth:`TensionSearch._window_std`; the run's std
form counts that slow motion as well as the wave band); constraints:

1. ``stability margins``: the loop is stable, and stays stable when K_I is scaled by any
   factor in [1/2, 2] (K_P held) and, when K_P > 0, when K_P is (K_I held): 6 dB of gain
   margin on each tension gain both ways, the idea of (6.37) for K_p. The stable set need not
   be convex (on short cables the K_I axis has a lower and an upper stability limit), so the
   whole segment is sampled, at the factors 2^(k/2), k = -2..2 (:func:`margin_factors`).
2. ``cable-mode damping``: the cable-load mode (the pole in which the load states participate
   most) has a damping ratio >= :data:`MIN_CABLE_MODE_DAMPING`.
3. ``engagement loop``: with the measured estimate, the loop that runs while the engagement
   averages the static force (:mod:`sim.components.controller`: the design's gains, the
   tracked static force following F_c at the running mean's rate 1/max(t, T_0), T_0 =
   min(T_f, T)) is stable with the cable-load mode damped >= the same floor, frozen at the
   rates 1/t it passes through, t in [T_0, T] (:data:`ENGAGEMENT_SAMPLES` rates, a factor
   <= (T/T_0)^(1/3) apart); T = ``controller.engagement_average_s``. A P-only averaging would
   leave short cables' cable-load mode growing.
4. ``piston drift``: the piston's excursion after the static-force estimate's error stays
   within the drift allowance (half stroke less the 3-hour extreme piston travel and a band).
5. ``load drift``: the load's excursion stays within ``controller.load_drift_limit_m``.

Objective and constraints are evaluated at zero drag: the conservative side for the
constraints, and the drag changes the attenuation of an admissible design (cable-mode damping
>= 0.3) by < 1e-4; the chosen design is re-evaluated with the drag fixed point of
:mod:`analysis.transmissibility`.

Drift (4, 5): a step error dF at engagement and a ramp r [N/s] of the rope-weight error during
payout, sup_t (dF |s(t)| + r |q(t)|) with s, q the unit step and ramp responses dF_c0 -> x_p,
z_lo in closed form (:mod:`analysis.modal`). dF is the load-mass estimate's error, or with the
measured estimate :attr:`DriftLoad.coverage` standard deviations of each design's equivalent
step dF_eq (:mod:`analysis.tension_engagement`: the estimate's error and the offset the
averaging leaves, from the design's own cable-force spectrum). dF and r enter only as these
non-negative multipliers, in the constraints and in the objective, so the admissible set can
only grow, and the objective of every design only rise, when the given dF or r shrinks.

Method, and why it finds the optimum (no monotonicity of anything in anything is assumed):

* **One eigenproblem per candidate.** A(theta) is affine in K_I, K_P, 1/T_f, 1/T_a
  (:class:`analysis.lift.LiftFamily`), so a candidate costs one small (7-9 state)
  eigendecomposition, batched over thousands of candidates per numpy call; from it, in closed
  form: stability, the cable-mode damping (participation factors), the frequency responses on
  a quadrature of the tip spectrum (modal residues) and the drift responses.
* **Exhaustive grid.** Every point of a log grid over the box (:class:`SearchGrid`: K_I in
  steps of 2 over 13 octaves below twice its upper stability limit, K_P = 0 and steps of 4,
  T_f and T_a in steps of 4 over 2-512 s) is evaluated with every constraint; the margins on
  the grid use the grid's own neighbours (factors 2^(+-1)) and, for the candidate retained, the
  full sampling (the objective, which cannot make a point admissible, only where the grid
  margins and the damping hold). The best admissible grid point of each K_P class is then the
  best of the grid, whatever the shape of the admissible set.
* **Local refinement.** From the best admissible grid point of each class, a pattern
  search in the log coordinates: the coordinate moves and the exchange moves of every pair
  (one up, one down: they follow a drift constraint K_I T ~ const along its boundary), each
  trial point evaluated with every constraint, the step halved from half a grid spacing down
  to 1/16 of it; only admissible improvements are accepted, so the result is at least as good
  as the grid's best. Objective and constraints are smooth in the log coordinates (rational
  functions of the gains away from the stability boundary) and every admissible component is
  at least a factor 4 wide in K_I (and in K_P) by the margin constraint itself, wider than two
  grid steps, so a component holding the optimum holds grid points, and the refinement climbs
  from them to its optimum. tests/test_tension_search.py checks the result against an
  independent, finer grid.
* **When nothing is admissible**, the constraints are taken one by one in the order above and
  the first that empties the set is reported as binding, with the best (refined) design of the
  constraints before it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import simpson

from analysis import modal
from analysis.lift import FAMILY_INPUTS, FAMILY_OUTPUTS, LiftFamily
from analysis.quadrature import simpson_weights
from analysis.tension_engagement import equivalent_step_kernel

MIN_CABLE_MODE_DAMPING = 0.3  # resonant amplification 1/(2 zeta) below ~1.7
GAIN_MARGIN_FACTOR = 2.0  # 6 dB on each tension gain, as (6.37) for K_p
MARGIN_SAMPLES = 2  # the segment [g/2, 2 g] is checked at 2^(k/MARGIN_SAMPLES), |k| <= this
CONSTRAINTS = ("stability margins", "cable-mode damping", "engagement loop", "piston drift",
               "load drift")
ENGAGEMENT_SAMPLES = 4  # frozen rates of the averaging's running mean checked, ends included

_Z_TIP, _DF, _U_V = (FAMILY_INPUTS.index(x) for x in ("z_tip", "dF_c0", "u_v"))
_Z_LO, _X_P, _F_C = (FAMILY_OUTPUTS.index(y) for y in ("z_lo", "x_p", "F_c"))
_QUADRATURE_POINTS = 41  # Simpson nodes of the tip spectrum in the search (odd)
_DRIFT_SAMPLES = 40  # log-spaced times of the drift responses ...
_DRIFT_DECAYS = 12.0  # ... up to this many time constants of the slowest mode
_DRIFT_START_S = 0.05  # ... from this time (the fast transients have not moved the piston)
_CHUNK = 4096  # candidates per batched eigendecomposition
_ALIVE_LOG = math.log(1e-6)  # a mode decayed below this at the window's start is left out
_STARTS = 1  # refinements per K_P class (from its best admissible grid point)
_REFINE_HALVINGS = 4  # the pattern step goes from half a grid spacing to 1/16 of one


def _lattice_key(x: np.ndarray) -> tuple[int, ...]:
    """A point of the log coordinates as a hashable key (to 1e-9, far below any step)."""
    return tuple(int(v) for v in np.round(np.asarray(x) * 1e9))


def margin_factors() -> np.ndarray:
    """The gain factors 2^(k/MARGIN_SAMPLES), |k| <= MARGIN_SAMPLES, of the margin check."""
    return GAIN_MARGIN_FACTOR ** (np.arange(-MARGIN_SAMPLES, MARGIN_SAMPLES + 1)
                                  / MARGIN_SAMPLES)


def log_grid(low: float, high: float, step: float) -> np.ndarray:
    """high / step^k down to low (both included when high/low is a power of step), increasing."""
    n = int(math.floor(math.log(high / low) / math.log(step) + 1e-9))
    return high / step ** np.arange(n, -1, -1)


@dataclass(frozen=True)
class SearchGrid:
    """The exhaustive grid of the search.

    Attributes
    ----------
    k_i_step, k_p_step, time_step : float
        Ratio between neighbouring grid values of K_I, K_P and T_f, T_a.
    k_i_octaves : float
        The K_I grid spans 2^-k_i_octaves .. 1 times twice the upper stability limit of K_I
        without K_P and remedy.
    k_p_octaves : float
        The K_P grid spans 2^-k_p_octaves .. 1 times 2/K_c (a proportional shift that triples
        the compliance of the cable seen by the force loop), plus K_P = 0.
    time_range_s : (float, float)
        T_f and T_a range [s].
    """

    k_i_step: float = 2.0
    k_p_step: float = 4.0
    time_step: float = 4.0
    k_i_octaves: float = 13.0
    k_p_octaves: float = 12.0
    time_range_s: tuple[float, float] = (2.0, 512.0)


GRID = SearchGrid()


@dataclass(frozen=True)
class DriftLoad:
    """What the drift constraints must tolerate.

    Attributes
    ----------
    step_N : float
        Static-force error at engagement dF [N] the design is given (the load-mass
        estimate's; 0 for the measured one, whose error is each design's own).
    ramp_N_s : float
        Rate of the rope-weight error during payout r [N/s].
    piston_allowance_m : float
        Largest admissible piston excursion [m].
    load_limit_m : float
        Largest admissible load excursion [m].
    averaging_s : float
        T of the measured estimate's averaging (0: none). Each design then adds
        ``coverage`` standard deviations of its equivalent step dF_eq
        (:mod:`analysis.tension_engagement`, from its own cable-force spectrum) to ``step_N``
        in the drift constraints, and one standard deviation in the objective.
    coverage : float
        Standard deviations of dF_eq the drift constraints tolerate.
    window_s : (float, float) or None
        The run's analysis window after engagement [s]: the objective adds the variance of
        the drift response over it; None: the objective is the wave band alone.
    """

    step_N: float
    ramp_N_s: float
    piston_allowance_m: float
    load_limit_m: float
    averaging_s: float = 0.0
    coverage: float = 3.0
    window_s: tuple[float, float] | None = None


@dataclass(frozen=True)
class Candidate:
    """One design and everything the search knows of it.

    Attributes
    ----------
    k_i, k_pt, t_f, t_a : float
        K_I [m/(N s)], K_P [m/N], T_f, T_a [s].
    attenuation : float
        The objective (std form; -inf where the loop is unstable).
    stable_margins, damping_ok, engagement_ok, piston_ok, load_ok : bool
        The constraints (:data:`CONSTRAINTS`).
    mode_damping : float
        Damping ratio of the cable-load mode.
    engagement_damping : float
        The least damping ratio of the cable-load mode during the engagement's averaging
        (-inf: unstable there, or not computed; inf: no averaging).
    piston_peak_m, load_peak_m : float
        The drift excursions for the :class:`DriftLoad` (inf where the loop is unstable or
        the cable mode not damped: there the drift is not computed).
    estimate_std_N : float
        Standard deviation of the measured estimate's equivalent step dF_eq [N] (0 without
        an averaging).
    drift_std_m : float
        Standard deviation of the load's drift over the analysis window [m] (in the
        objective; 0 without a window).
    """

    k_i: float
    k_pt: float
    t_f: float
    t_a: float
    attenuation: float
    stable_margins: bool
    damping_ok: bool
    engagement_ok: bool
    piston_ok: bool
    load_ok: bool
    mode_damping: float
    engagement_damping: float
    piston_peak_m: float
    load_peak_m: float
    estimate_std_N: float
    drift_std_m: float

    @property
    def flags(self) -> tuple[bool, bool, bool, bool, bool]:
        return (self.stable_margins, self.damping_ok, self.engagement_ok, self.piston_ok,
                self.load_ok)

    @property
    def admissible(self) -> bool:
        return all(self.flags)


@dataclass(frozen=True)
class SearchResult:
    """The best admissible design, or why there is none.

    Attributes
    ----------
    best : Candidate or None
        The best admissible design (None: nothing admissible).
    best_integral_only : Candidate or None
        The best admissible design with K_P = 0.
    binding_constraint : str or None
        With nothing admissible: the first of :data:`CONSTRAINTS` that empties the set.
    best_without_binding : Candidate or None
        The best design of the constraints before the binding one.
    grid_points : int
        Grid points evaluated.
    """

    best: Candidate | None
    best_integral_only: Candidate | None
    binding_constraint: str | None
    best_without_binding: Candidate | None
    grid_points: int


@dataclass(frozen=True, eq=False)
class _Batch:
    """Objective and constraint values of N candidates (arrays of length N)."""

    q: np.ndarray
    stable: np.ndarray
    attenuation: np.ndarray
    mode_damping: np.ndarray
    engagement_damping: np.ndarray
    piston_peak: np.ndarray
    load_peak: np.ndarray
    estimate_std: np.ndarray
    drift_std: np.ndarray
    drift_done: np.ndarray  # the drift peaks are known (computed, or inf: not damped/stable)


_BATCH_FIELDS = ("q", "stable", "attenuation", "mode_damping", "engagement_damping",
                 "piston_peak", "load_peak", "estimate_std", "drift_std", "drift_done")


_NAMES = ("k_i", "k_pt", "t_f", "t_a")


class TensionSearch:
    """Objective and constraints of the tension design at one length (module docstring).

    Parameters
    ----------
    family : LiftFamily
    drag : float
        The P-only linearised drag d_0 [N s/m] (kept for the caller's re-evaluation; the search
        itself is at zero drag, module docstring).
    omega, density : ndarray
        Crane-tip spectrum on an equally spaced grid [rad/s], [m^2 s/rad].
    correction : ndarray or None
        Sensing correction u_v/z_tip on that grid
        (:func:`analysis.transmissibility.sensing_correction`), None for the ideal sensor.
    noise : (ndarray, ndarray) or None
        (noise grid, |R(jw)|^2 S_n(w) on it): the noise variance is int |z_lo/u_v|^2 of that;
        None without noise.
    k_i_upper : float
        Upper stability limit of K_I without K_P and remedy (the grid's scale) [m/(N s)].
    drift : DriftLoad
    grid : SearchGrid
    fixed : dict, optional
        Coordinates held fixed (``"k_i"``, ``"k_pt"``, ``"t_f"``, ``"t_a"``).
    """

    def __init__(self, family: LiftFamily, drag: float, omega: np.ndarray, density: np.ndarray,
                 correction: np.ndarray | None, noise: tuple[np.ndarray, np.ndarray] | None,
                 k_i_upper: float, drift: DriftLoad, grid: SearchGrid = GRID,
                 fixed: dict[str, float] | None = None):
        self.family, self.drag, self.drift, self.grid = family, drag, drift, grid
        self.averaging_s = float(drift.averaging_s)
        self._kernels: dict[float, np.ndarray] = {}
        self.fixed = dict(fixed or {})
        omega, density = np.asarray(omega, float), np.asarray(density, float)
        # the spectrum's grid thinned to a Simpson quadrature: |T|^2 of an admissible design is
        # smooth (cable mode damped >= 0.3), so 41 nodes give the variance to ~1e-4 relative
        stride = max(1, (len(omega) - 1) // (_QUADRATURE_POINTS - 1))
        nodes = np.unique(np.append(np.arange(0, len(omega), stride), len(omega) - 1))
        self.omega = omega[nodes]
        self.weights = simpson_weights(self.omega) * density[nodes]
        self.m0 = float(simpson(density, x=omega))
        self.correction = None if correction is None else np.asarray(correction)[nodes]
        self.noise = None
        if noise is not None:
            w_n, s_n = (np.asarray(x, float) for x in noise)
            self.noise = (w_n, simpson_weights(w_n) * s_n)
        top = 2.0 * k_i_upper
        kp_top = 2.0 / family.cable_stiffness_N_m
        self.axes = {
            "k_i": log_grid(top * 2.0 ** -grid.k_i_octaves, top, grid.k_i_step),
            "k_pt": np.concatenate([[0.0], log_grid(kp_top * 2.0 ** -grid.k_p_octaves, kp_top,
                                                    grid.k_p_step)]),
            "t_f": log_grid(*grid.time_range_s, grid.time_step),
            "t_a": log_grid(*grid.time_range_s, grid.time_step),
        }
        for name, value in self.fixed.items():
            self.axes[name] = np.array([float(value)])
        self.bounds = {name: (float(v.min()), float(v.max())) for name, v in self.axes.items()}

    # --- coordinates ---------------------------------------------------------------------

    @staticmethod
    def q_of(k_i, k_pt, t_f, t_a) -> np.ndarray:
        """Family coordinates q = (K_I, K_P, 1/T_f, 1/T_a) (..., 4)."""
        k_i, k_pt, t_f, t_a = np.broadcast_arrays(*(np.asarray(x, float)
                                                    for x in (k_i, k_pt, t_f, t_a)))
        return np.stack([k_i, k_pt, 1.0 / t_f, 1.0 / t_a], axis=-1)

    # --- one batched evaluation ----------------------------------------------------------

    def _batch(self, q: np.ndarray, drift_above: float = -np.inf) -> _Batch:
        """Every quantity of the candidates q (N, 4) from one batched eigendecomposition; the
        drift only where it can matter: cable mode damped and attenuation > ``drift_above``
        (elsewhere inf)."""
        q = np.atleast_2d(np.asarray(q, float))
        out = [self._chunk(q[i:i + _CHUNK], drift_above) for i in range(0, len(q), _CHUNK)]
        if len(out) == 1:
            return out[0]
        return _Batch(*(np.concatenate([getattr(b, f) for b in out]) for f in
                        _BATCH_FIELDS))

    def _chunk(self, q: np.ndarray, drift_above: float) -> _Batch:
        return self._evaluated(q, *self._modes(self._theta(q)), drift_above)

    @staticmethod
    def _theta(q: np.ndarray) -> np.ndarray:
        """Family coordinates at zero drag (N, 5) of the candidates q (N, 4)."""
        return np.concatenate([q, np.zeros((len(q), 1))], axis=1)

    def _evaluated(self, q: np.ndarray, stable: np.ndarray, zeta: np.ndarray, m: modal.Modes,
                   drift_above: float, wanted: np.ndarray | None = None) -> _Batch:
        """:meth:`_batch` of the candidates q (N, 4) from their modes (:meth:`_modes`); the
        objective only of the stable ones ``wanted`` (default all; the others' attenuation,
        estimate and drift nan: :meth:`_ranked` computes them if it needs them)."""
        b = self.family.b_matrix(self._theta(q))
        n = len(q)
        att = np.full(n, -np.inf)
        engaged = np.full(n, np.nan)  # constraint 3 is checked last (_ranked, evaluate)
        piston = np.full(n, np.inf)
        load = np.full(n, np.inf)
        estimate = np.full(n, np.inf)
        drift = np.full(n, np.inf)
        done = np.ones(n, dtype=bool)
        k = np.flatnonzero(stable)
        if wanted is not None:
            keep = wanted[k]
            m = modal.Modes(poles=m.poles[keep], right=m.right[keep], left=m.left[keep])
            att[k[~keep]] = estimate[k[~keep]] = drift[k[~keep]] = np.nan
            done[k[~keep]] = False
            k = k[keep]
        if k.size:
            d = self.drift
            wave, force = self._wave_responses(m, b[k])
            estimate[k] = self._estimate_std(force, q[k, 2])
            drift[k] = self._window_std(m, b[k], d.step_N + estimate[k])
            att[k] = 1.0 - np.sqrt((np.maximum(wave, 0.0) + drift[k] ** 2) / self.m0)
            damped = zeta[k] >= MIN_CABLE_MODE_DAMPING
            need = damped & (att[k] > drift_above)
            done[k[damped & ~need]] = False
            if need.any():
                sub = modal.Modes(poles=m.poles[need], right=m.right[need], left=m.left[need])
                step = d.step_N + d.coverage * estimate[k[need]]
                piston[k[need]], load[k[need]] = self._drift_peaks(sub, b[k[need]], step)
        return _Batch(q=q, stable=stable, attenuation=att, mode_damping=zeta,
                      engagement_damping=engaged, piston_peak=piston, load_peak=load,
                      estimate_std=estimate, drift_std=drift, drift_done=done)

    def _modes(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, modal.Modes]:
        """Stability, cable-load mode damping (-inf where unstable) and the modes of the
        stable members of the family at theta (N, 5)."""
        poles, right = np.linalg.eig(self.family.a_matrix(theta))
        stable = np.all(poles.real < 0.0, axis=-1)
        zeta = np.full(len(theta), -np.inf)
        k = np.flatnonzero(stable)
        poles, right = poles[k], right[k]
        try:
            left = np.linalg.inv(right)
        except np.linalg.LinAlgError:  # a defective member: solve one by one
            left = np.array([np.linalg.pinv(v) for v in right])
        m = modal.Modes(poles=poles, right=right, left=left)
        if k.size:
            weight = np.where(poles.imag < 0.0, -np.inf, m.participation(self.family.load_states))
            mode = np.take_along_axis(poles, np.argmax(weight, axis=-1)[:, None], -1)[:, 0]
            zeta[k] = -mode.real / np.maximum(np.abs(mode), 1e-300)
        return stable, zeta, m

    def engagement_rates(self, q: np.ndarray) -> np.ndarray:
        """The running mean's rates 1/t, t from T down to T_0 = min(T_f, T) (constraint 3), at
        which the averaging loop of each design q (N, 4) is checked (N, ENGAGEMENT_SAMPLES)."""
        t_0 = np.minimum(1.0 / q[:, 2], self.averaging_s)
        k = np.arange(ENGAGEMENT_SAMPLES) / (ENGAGEMENT_SAMPLES - 1)
        return (1.0 / self.averaging_s) * (self.averaging_s / t_0[:, None]) ** k

    def _engagement_damping(self, q: np.ndarray, own_damping: np.ndarray) -> np.ndarray:
        """Least cable-load mode damping of the averaging loop (constraint 3) of the designs q
        (N, 4) whose own cable-mode damping is ``own_damping``: -inf where unstable, inf
        without an averaging. With T_f <= T the last rate is the design's own 1/T_f (known);
        with T_f > T every rate is 1/T (one member)."""
        if self.averaging_s <= 0.0:
            return np.full(len(q), np.inf)
        rates = self.engagement_rates(q)
        own = 1.0 / q[:, 2] <= self.averaging_s
        rows = [np.repeat(np.flatnonzero(own), ENGAGEMENT_SAMPLES - 1), np.flatnonzero(~own)]
        cols = [np.tile(np.arange(ENGAGEMENT_SAMPLES - 1), int(own.sum())),
                np.zeros(int((~own).sum()), dtype=int)]
        row, col = np.concatenate(rows), np.concatenate(cols)
        frozen = q[row].copy()
        frozen[:, 2] = rates[row, col]
        _, zeta, _ = self._modes(np.concatenate([frozen, np.zeros((len(row), 1))], axis=1))
        least = np.where(own, own_damping, np.inf)
        np.minimum.at(least, row, zeta)
        return least

    def _sensed(self, m: modal.Modes, b: np.ndarray, outputs: tuple[int, ...]
                ) -> list[np.ndarray]:
        """Responses of ``outputs`` to the crane-tip heave on the quadrature, the motion
        sensor's correction included (N, W each): modal sums on one resolvent 1/(jw - l_i),
        shared by every path."""
        fam = self.family
        resolvent = modal.resolvent(m.poles, 1j * self.omega)

        def path(output: int, source: int) -> np.ndarray:
            return modal.modal_sum(resolvent, m.residues(b[..., source], fam.c[output]),
                                   fam.d[output, source])

        out = []
        for output in outputs:
            h = path(output, _Z_TIP)
            if self.correction is not None:
                h = h + path(output, _U_V) * self.correction
            out.append(h)
        return out

    def _wave_responses(self, m: modal.Modes, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The load's wave-band variance [m^2] (noise included) and the cable force's
        response to the tip heave on the quadrature (N, W) [N/m] (None without an
        averaging: not needed)."""
        fam = self.family
        measured = self.averaging_s > 0.0
        responses = self._sensed(m, b, (_Z_LO, _F_C) if measured else (_Z_LO,))
        variance = np.abs(responses[0]) ** 2 @ self.weights
        if self.noise is not None:
            spool = modal.frequency_response(m.poles, m.residues(b[..., _U_V], fam.c[_Z_LO]),
                                             fam.d[_Z_LO, _U_V], self.noise[0])
            variance = variance + np.abs(spool) ** 2 @ self.noise[1]
        return variance, responses[1] if measured else None

    def _kernel(self, t_f: float) -> np.ndarray:
        """|G|^2 of the equivalent step on the quadrature for T_f (cached per value)."""
        if t_f not in self._kernels:
            self._kernels[t_f] = equivalent_step_kernel(self.omega, self.averaging_s, t_f)
        return self._kernels[t_f]

    def _estimate_std(self, force: np.ndarray | None, r_f: np.ndarray) -> np.ndarray:
        """Standard deviation [N] of each design's equivalent step dF_eq: int S_F |G|^2 with
        S_F = |F_c/z_tip|^2 S_tip of the design's own loop (the one that runs during the
        averaging; module :mod:`analysis.tension_engagement`); 0 without an averaging."""
        if force is None:
            return np.zeros(len(r_f))
        values, inverse = np.unique(1.0 / r_f, return_inverse=True)
        kernels = np.array([self._kernel(float(v)) for v in values])[inverse]
        return np.sqrt(np.sum(np.abs(force) ** 2 * kernels * self.weights, axis=-1))

    def _window_std(self, m: modal.Modes, b: np.ndarray, offset_N: np.ndarray) -> np.ndarray:
        """Standard deviation [m] of the load's drift over the analysis window [t_a, t_b]:
        ``offset_N`` (N,) times the std over the window of the unit-step response
        dF_c0 -> z_lo (its mean removed, as the run's std form does); 0 without a window.

        In closed form: the step response is s(t) = c + sum_i a_i e^{l_i t}, a_i = r_i / l_i,
        c = -sum_i a_i (real), so its window mean and mean square are sums of
        E(mu) = int_{t_a}^{t_b} e^{mu t} dt / (t_b - t_a) over mu = l_i and l_i + conj(l_j)
        (Re mu < 0: every pole stable)."""
        window = self.drift.window_s
        if window is None:
            return np.zeros(len(offset_N))
        t_a, t_b = window
        span = t_b - t_a

        def mean_exp(mu: np.ndarray) -> np.ndarray:
            return np.exp(mu * t_a) * np.expm1(mu * span) / (mu * span)

        a = m.residues(b[..., _DF], self.family.c[_Z_LO]) / m.poles
        c = -np.sum(a, axis=-1).real
        # only the modes still alive in the window matter (e^{Re l t_a} > 1e-6: a mode
        # decayed below it adds < 1e-6 of its residue): the slowest `alive` of each design,
        # the others' terms set to 0
        live = m.poles.real * t_a > _ALIVE_LOG
        alive = max(int(np.max(np.sum(live, axis=-1), initial=0)), 1)
        slow = np.argsort(-m.poles.real, axis=-1)[:, :alive]
        lam = np.take_along_axis(m.poles, slow, axis=-1)
        a = np.where(lam.real * t_a > _ALIVE_LOG, np.take_along_axis(a, slow, axis=-1), 0.0)
        mean = c + np.sum(a * mean_exp(lam), axis=-1).real
        pair = mean_exp(lam[:, :, None] + np.conj(lam[:, None, :]))
        square = (c ** 2 + 2.0 * c * (mean - c)
                  + np.einsum("ni,nj,nij->n", a, np.conj(a), pair).real)
        return np.abs(offset_N) * np.sqrt(np.maximum(square - mean ** 2, 0.0))

    def _drift_peaks(self, m: modal.Modes, b: np.ndarray,
                     step_N: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """sup_t (dF |s(t)| + r |q(t)|) of x_p and z_lo, dF = ``step_N`` (N,), on log-spaced
        times up to
        :data:`_DRIFT_DECAYS` time constants of the slowest mode (the modal sums of
        :mod:`analysis.modal`, the exponentials shared by both outputs and both inputs)."""
        d = self.drift
        decay = np.min(-m.poles.real, axis=-1)
        stop = np.maximum(_DRIFT_DECAYS / decay, 10.0 * _DRIFT_START_S)
        t = _DRIFT_START_S * (stop[:, None] / _DRIFT_START_S) ** np.linspace(0.0, 1.0,
                                                                             _DRIFT_SAMPLES)
        lam = m.poles[:, None, :]
        first = np.expm1(lam * t[:, :, None]) / lam  # (e^{lt} - 1)/l, every pole stable
        second = (first - t[:, :, None]) / lam if d.ramp_N_s > 0.0 else None
        peaks = []
        for output in (_X_P, _Z_LO):
            res = m.residues(b[..., _DF], self.family.c[output])[:, None, :]
            excursion = step_N[:, None] * np.abs(np.sum(first * res, axis=-1).real)
            if second is not None:
                excursion = excursion + d.ramp_N_s * np.abs(np.sum(second * res, axis=-1).real)
            peaks.append(excursion.max(axis=-1))
        return peaks[0], peaks[1]

    def wave_attenuation(self, q: np.ndarray) -> np.ndarray:
        """The wave band's attenuation alone (no engagement drift) at the points q (N, 4)
        (-inf where the loop is unstable)."""
        q = np.atleast_2d(np.asarray(q, float))
        theta = np.concatenate([q, np.zeros((len(q), 1))], axis=1)
        stable, _, m = self._modes(theta)
        out = np.full(len(q), -np.inf)
        if stable.any():
            wave, _ = self._wave_responses(m, self.family.b_matrix(theta)[stable])
            out[stable] = 1.0 - np.sqrt(np.maximum(wave, 0.0) / self.m0)
        return out

    def attenuation(self, q: np.ndarray) -> np.ndarray:
        """The objective at the points q (..., 4) (-inf where the loop is unstable)."""
        q = np.asarray(q, float)
        return self._batch(q.reshape(-1, 4)).attenuation.reshape(q.shape[:-1])

    def _stable(self, q: np.ndarray) -> np.ndarray:
        """Stability of the candidates q (N, 4), eigenvalues only."""
        theta = np.concatenate([q, np.zeros((len(q), 1))], axis=1)
        out = np.empty(len(q), dtype=bool)
        for i in range(0, len(q), _CHUNK):
            out[i:i + _CHUNK] = np.all(
                np.linalg.eigvals(self.family.a_matrix(theta[i:i + _CHUNK])).real < 0.0, axis=-1)
        return out

    def margins(self, q: np.ndarray) -> np.ndarray:
        """Constraint 1 at the points q (N, 4), each stable itself: stable at every margin
        factor of both gains (of K_P only when it is > 0)."""
        q = np.atleast_2d(np.asarray(q, float))
        f = margin_factors()
        f = f[f != 1.0]
        trials, owner = [], []
        for index in (0, 1):
            rows = np.flatnonzero(q[:, index] > 0.0)
            scaled = np.repeat(q[rows, None, :], len(f), axis=1)
            scaled[:, :, index] *= f
            trials.append(scaled.reshape(-1, 4))
            owner.append(np.repeat(rows, len(f)))
        stable = self._stable(np.concatenate(trials))
        ok = np.ones(len(q), dtype=bool)
        np.logical_and.at(ok, np.concatenate(owner), stable)
        return ok

    def _candidates(self, batch: _Batch, margins: np.ndarray) -> list[Candidate]:
        d = self.drift
        return [Candidate(k_i=float(q[0]), k_pt=float(q[1]), t_f=float(1.0 / q[2]),
                          t_a=float(1.0 / q[3]), attenuation=float(att), stable_margins=bool(ok),
                          damping_ok=bool(z >= MIN_CABLE_MODE_DAMPING),
                          engagement_ok=bool(ze >= MIN_CABLE_MODE_DAMPING),
                          piston_ok=bool(p <= d.piston_allowance_m),
                          load_ok=bool(lo <= d.load_limit_m), mode_damping=float(z),
                          engagement_damping=float(ze), piston_peak_m=float(p),
                          load_peak_m=float(lo), estimate_std_N=float(se),
                          drift_std_m=float(sd))
                for q, att, ok, z, ze, p, lo, se, sd in zip(
                    batch.q, batch.attenuation, margins, batch.mode_damping,
                    batch.engagement_damping, batch.piston_peak, batch.load_peak,
                    batch.estimate_std, batch.drift_std)]

    def evaluate(self, q: np.ndarray) -> list[Candidate]:
        """Every constraint and the objective at the points q (N, 4)."""
        q = np.atleast_2d(np.asarray(q, float))
        batch = self._batch(q)
        self._check_engagement(batch, np.flatnonzero(batch.stable))
        return self._candidates(batch, self.margins(q))

    def _check_engagement(self, batch: _Batch, index: np.ndarray) -> None:
        """Constraint 3 for the candidates ``index`` of ``batch`` not yet checked, in place."""
        index = index[np.isnan(batch.engagement_damping[index])]
        if index.size:
            batch.engagement_damping[index] = self._engagement_damping(
                batch.q[index], batch.mode_damping[index])

    # --- the search ----------------------------------------------------------------------

    def _prefix_flags(self, batch: _Batch, margins: np.ndarray) -> np.ndarray:
        """(N, 5) bools: the constraints of :data:`CONSTRAINTS` in order."""
        d = self.drift
        return np.column_stack([margins, batch.mode_damping >= MIN_CABLE_MODE_DAMPING,
                                batch.engagement_damping >= MIN_CABLE_MODE_DAMPING,
                                batch.piston_peak <= d.piston_allowance_m,
                                batch.load_peak <= d.load_limit_m])

    def _grid(self, axes: dict[str, np.ndarray]) -> tuple[_Batch, np.ndarray]:
        """Every point of the tensor grid ``axes`` (the drift not yet computed), and whether it
        is stable at the margin factors of K_I and K_P that are grid neighbours (the others
        are checked when a point is chosen). The K_I axis is padded at both ends so that its
        end points have their neighbours. One eigendecomposition per point serves the margins
        and the objective; the objective is computed only where a ranking can use it (grid
        margins met and cable mode damped; :meth:`_ranked` fills in the others if the
        damping is waived)."""
        f = margin_factors()
        f = f[f != 1.0]

        def offsets(values: np.ndarray) -> list[int]:
            """Index offsets of the margin factors on a geometric axis."""
            v = values[values > 0.0]
            if len(v) < 2:
                return []
            step = math.log(v[1] / v[0])
            k = np.log(f) / step
            return [int(round(x)) for x in k if abs(x - round(x)) < 1e-6]

        k_i = axes["k_i"]
        di = offsets(k_i)
        pad = max((abs(o) for o in di), default=0)
        if pad:
            ratio = k_i[1] / k_i[0]
            k_i = np.concatenate([k_i[0] * ratio ** np.arange(-pad, 0), k_i,
                                  k_i[-1] * ratio ** np.arange(1, pad + 1)])
        q_all = self.q_of(*np.meshgrid(k_i, axes["k_pt"], axes["t_f"], axes["t_a"],
                                       indexing="ij"))
        n_i = len(axes["k_i"])
        inner = slice(pad, pad + n_i)
        q_flat = q_all[inner].reshape(-1, 4)
        chunks = [(i, *self._modes(self._theta(q_flat[i:i + _CHUNK])))
                  for i in range(0, len(q_flat), _CHUNK)]
        # the padding serves the margins only: its stability, eigenvalues alone
        stable = np.zeros(q_all.shape[:-1], dtype=bool)
        stable[inner] = np.concatenate([c[1] for c in chunks]).reshape(stable[inner].shape)
        for ends in (slice(0, pad), slice(pad + n_i, None)):
            stable[ends] = self._stable(q_all[ends].reshape(-1, 4)).reshape(stable[ends].shape)
        zeta = np.concatenate([c[2] for c in chunks]).reshape(stable[inner].shape)
        margins = stable[inner].copy()
        for o in di:
            margins &= stable[pad + o:pad + o + n_i]
        k_p = axes["k_pt"]
        positive = np.flatnonzero(k_p > 0.0)
        for o in offsets(k_p):
            j = positive + o
            ok = (j >= positive.min(initial=0)) & (j < len(k_p))
            shifted = np.zeros_like(margins[:, positive])
            shifted[:, ok] = stable[inner][:, j[ok]]
            margins[:, positive] &= shifted
        wanted = (margins & (zeta >= MIN_CABLE_MODE_DAMPING)).reshape(-1)
        parts = [self._evaluated(q_flat[i:i + _CHUNK], st, z, m, np.inf,
                                 wanted[i:i + _CHUNK]) for i, st, z, m in chunks]
        points = _Batch(*(np.concatenate([getattr(b, name) for b in parts])
                          for name in _BATCH_FIELDS))
        return points, margins.reshape(-1)

    def _fine_axes(self, around: Candidate) -> dict[str, np.ndarray]:
        """A fine (K_I, K_P) grid around a point, at its T_f, T_a: K_I in steps of 2^(1/4)
        within +-2 octaves, K_P = 0 and steps of 2^(1/2) over the coarse range (every margin
        factor a neighbour). The margins carve narrow admissible slivers in (K_I, K_P): on
        short cables K_P raises the upper K_I limit only in a window of K_P, and the gain in
        attenuation lies along that ridge, which the coarse grid and a local search from K_P
        ~ 0 (where the attenuation is flat in K_P) both miss."""
        ax = self.axes
        if len(ax["k_i"]) == 1:
            k_i = ax["k_i"]
        else:
            k_i = around.k_i * 2.0 ** np.arange(-2.0, 2.125, 0.25)
        if len(ax["k_pt"]) == 1:
            k_pt = ax["k_pt"]
        else:
            top = ax["k_pt"].max()
            k_pt = np.concatenate([[0.0], top * 2.0 ** -np.arange(self.grid.k_p_octaves, -0.25,
                                                                   -0.5)])
        return {"k_i": k_i, "k_pt": k_pt, "t_f": np.array([around.t_f]),
                "t_a": np.array([around.t_a])}

    def _ranked(self, batch: _Batch, index: np.ndarray, prefix: int, count: int,
                better_than: float = -np.inf) -> list[Candidate]:
        """Up to ``count`` best of the candidates ``index`` of ``batch`` that meet the first
        ``prefix`` constraints and beat ``better_than``, best first. The costly constraints
        are checked last and only for the candidates that could be chosen, in order of
        attenuation: the drift (where ``batch`` lacks it: computed here, in chunks, and
        stored in ``batch``), the averaging loop and the margins."""
        damped = batch.mode_damping[index] >= MIN_CABLE_MODE_DAMPING
        missing = index[(damped | (prefix < 2)) & np.isnan(batch.attenuation[index])]
        if missing.size:  # the grid left out the objective (:meth:`_grid`)
            again = self._batch(batch.q[missing], drift_above=np.inf)
            for name in ("attenuation", "estimate_std", "drift_std", "drift_done"):
                getattr(batch, name)[missing] = getattr(again, name)
        ok = (damped | (prefix < 2)) & (batch.attenuation[index] > better_than)
        index = index[ok]
        order = index[np.argsort(-batch.attenuation[index], kind="stable")]
        found: list[Candidate] = []
        drift_known = prefix <= 2 or bool(batch.drift_done[order].all())
        chunk = 16 if drift_known else 64
        for start in range(0, len(order), chunk):
            idx = order[start:start + chunk]
            todo = idx[~batch.drift_done[idx]] if prefix > 2 else idx[:0]
            if todo.size:
                again = self._batch(batch.q[todo])
                batch.piston_peak[todo], batch.load_peak[todo] = again.piston_peak, again.load_peak
                batch.drift_done[todo] = True
            flags = self._prefix_flags(batch, np.ones(len(batch.q), dtype=bool))[idx]
            others = [c for c in range(1, prefix) if c != 2]  # constraint 3 is checked below
            idx = idx[np.all(flags[:, others], axis=1)]
            if prefix > 2:  # the averaging loop, batched over the chunk
                self._check_engagement(batch, idx)
                idx = idx[batch.engagement_damping[idx] >= MIN_CABLE_MODE_DAMPING]
            for i in idx:  # the margins, best first, until enough are found
                part = _Batch(*(getattr(batch, f)[i:i + 1] for f in _BATCH_FIELDS))
                (c,) = self._candidates(part, self.margins(part.q))
                if c.stable_margins:
                    found.append(c)
                    if len(found) >= count:
                        return found
        return found

    def refine(self, start: Candidate, prefix: int = len(CONSTRAINTS)) -> Candidate:
        """Pattern search in the log coordinates from a point that meets the first ``prefix``
        constraints, inside the grid's range (module docstring)."""
        free = [k for k, name in enumerate(_NAMES)
                if len(self.axes[name]) > 1 and not (name == "k_pt" and start.k_pt == 0.0)]
        grid = self.grid
        steps = np.log([grid.k_i_step, grid.k_p_step, grid.time_step, grid.time_step]) / 2.0
        lo = np.log([max(self.bounds[n][0], 1e-300) for n in _NAMES])
        hi = np.log([max(self.bounds[n][1], 1e-300) for n in _NAMES])
        lo[0], hi[0] = lo[0] - steps[0], hi[0] + steps[0]
        directions = []
        for i in free:
            e = np.zeros(4)
            e[i] = 1.0
            directions += [e, -e]
        for a in range(len(free)):
            for c in range(a + 1, len(free)):
                e = np.zeros(4)
                e[free[a]], e[free[c]] = 1.0, -1.0
                directions += [e, -e]
        if not directions:
            return start
        directions = np.array(directions)
        best = start
        # every trial point is worse than the best at its time, so than every later best: a
        # point met again (the polls of neighbouring points overlap, and a finer step's lattice
        # holds the coarser one's) is left out, which changes nothing but the work
        visited = {_lattice_key(np.log([start.k_i, max(start.k_pt, 1e-300), start.t_f,
                                        start.t_a]))}
        for _ in range(_REFINE_HALVINGS):
            while True:
                x = np.log([best.k_i, max(best.k_pt, 1e-300), best.t_f, best.t_a])
                y = np.clip(x + directions * steps, lo, hi)
                new = []
                for row in y:
                    key = _lattice_key(row)
                    if key not in visited:
                        visited.add(key)
                        new.append(row)
                if not new:
                    break
                y = np.array(new)
                v = np.exp(y)
                q = self.q_of(v[:, 0], v[:, 1] if best.k_pt > 0.0 else 0.0, v[:, 2], v[:, 3])
                better = self._ranked(self._batch(q, drift_above=best.attenuation),
                                      np.arange(len(q)), prefix, 1, best.attenuation)
                if not better:
                    break
                best = better[0]
            steps = steps / 2.0
        return best

    def _refined(self, starts: list[Candidate], prefix: int) -> Candidate | None:
        if not starts:
            return None
        return max((self.refine(s, prefix) for s in starts), key=lambda c: c.attenuation)

    def search(self) -> SearchResult:
        """The best admissible design (module docstring)."""
        stages = [self._grid(self.axes)]

        def pooled() -> tuple[_Batch, np.ndarray]:
            """Every grid point so far, one batch: the drift and the averaging loop computed
            for its candidates are kept for the next ranking."""
            if len(stages) > 1:
                stages[:] = [(_Batch(*(np.concatenate([getattr(g, name) for g, _ in stages])
                                       for name in _BATCH_FIELDS)),
                              np.concatenate([m for _, m in stages]))]
            return stages[0]

        def starts(k: int) -> list[list[Candidate]]:
            """The best grid points of each K_P class meeting the first k constraints."""
            grid, margins = pooled()
            ok = margins & grid.stable
            return [self._ranked(grid, np.flatnonzero(in_class & ok), k, _STARTS)
                    for in_class in (grid.q[:, 1] == 0.0, grid.q[:, 1] > 0.0)]

        def fine_stage(k: int) -> None:
            """Add the fine (K_I, K_P) grid around the best point meeting k constraints."""
            found = [c for group in starts(k) for c in group]
            if found:
                stages.append(self._grid(self._fine_axes(max(found,
                                                             key=lambda c: c.attenuation))))

        full = len(CONSTRAINTS)
        fine_stage(full)
        refined = [self._refined(group, full) for group in starts(full)]
        found = [c for c in refined if c is not None]
        grid, margins = pooled()
        if found:
            return SearchResult(best=max(found, key=lambda c: c.attenuation),
                                best_integral_only=refined[0], binding_constraint=None,
                                best_without_binding=None, grid_points=len(grid.q))
        # nothing admissible: every grid point meeting the margins and the damping now has its
        # drift; the first constraint that empties the set (on the grid) is binding. Grid
        # points meeting them all fail the margins on their full sampling (the grid checks
        # its neighbours only): then the margins are binding
        damped = margins & grid.stable & (grid.mode_damping >= MIN_CABLE_MODE_DAMPING)
        self._check_engagement(grid, np.flatnonzero(damped))
        prefix = np.cumprod(self._prefix_flags(grid, margins & grid.stable), axis=1).astype(bool)
        k = next((k for k in range(len(CONSTRAINTS)) if not prefix[:, k].any()), 0)
        without = None
        if k > 0:
            fine_stage(k)
            without = max((c for c in (self._refined(g, k) for g in starts(k)) if c is not None),
                          key=lambda c: c.attenuation, default=None)
        return SearchResult(best=None, best_integral_only=None, binding_constraint=CONSTRAINTS[k],
                            best_without_binding=without, grid_points=len(pooled()[0].q))
