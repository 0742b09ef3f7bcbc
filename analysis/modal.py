"""Closed-form responses of linear systems from one eigendecomposition, batched over systems.

With A = V diag(lambda) V^-1 (V^-1 = W, rows the left eigenvectors) a single-input
single-output path b -> c of x' = A x + b u, y = c x + d u has the modal residues
r_i = (c V)_i (W b)_i, and then for the whole grid at once

* frequency response  H(jw) = sum_i r_i / (jw - lambda_i) + d;
* unit-step response  y(t) = sum_i r_i (e^{lambda_i t} - 1)/lambda_i + d
  (t for lambda_i = 0);
* unit-ramp response  y(t) = sum_i r_i [(e^{lambda_i t} - 1)/lambda_i - t]/lambda_i + d t
  (t^2/2 for lambda_i = 0).

Everything broadcasts over leading axes, so numpy's batched ``linalg.eig`` evaluates many
candidate designs per call. A nearly defective A (two modes that nearly coincide, e.g. the
drift remedy's T_f = T_a without feedback) makes V ill-conditioned; :attr:`Modes.condition`
reports it and the callers fall back to a direct solve (frequency response) where it is large.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: condition number of V above which the modal sums lose more than ~1e-6 relative accuracy
ILL_CONDITIONED = 1e9


@dataclass(frozen=True, eq=False)
class Modes:
    """Eigendecomposition of a stack of matrices A (..., n, n).

    Attributes
    ----------
    poles : ndarray (..., n)
        Eigenvalues lambda_i [1/s].
    right : ndarray (..., n, n)
        Right eigenvectors V (columns).
    left : ndarray (..., n, n)
        V^-1 (rows: left eigenvectors).
    """

    poles: np.ndarray
    right: np.ndarray
    left: np.ndarray

    @property
    def condition(self) -> np.ndarray:
        """||V|| ||V^-1|| (max-abs entries, within a factor n of the 2-norm's) per matrix
        (...); inf for a defective A."""
        with np.errstate(over="ignore", invalid="ignore"):
            c = np.max(np.abs(self.right), axis=(-2, -1)) * np.max(np.abs(self.left),
                                                                    axis=(-2, -1))
        return np.where(np.isfinite(c), c, np.inf)

    def residues(self, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        """r_i = (c V)_i (V^-1 b)_i (..., n) of the path b (..., n) -> c (..., n)."""
        cv = np.einsum("...j,...ji->...i", c, self.right)
        wb = np.einsum("...ij,...j->...i", self.left, b)
        return cv * wb

    def participation(self, states: list[int]) -> np.ndarray:
        """Participation of ``states`` in each mode, sum over them of |V_ki W_ik| (..., n)."""
        p = np.abs(self.right * np.swapaxes(self.left, -1, -2))
        return p[..., states, :].sum(axis=-2)


def modes(a: np.ndarray) -> Modes:
    """:class:`Modes` of A (..., n, n) by numpy's batched ``linalg.eig``."""
    poles, right = np.linalg.eig(a)
    return Modes(poles=poles, right=right, left=np.linalg.inv(right))


def resolvent(poles: np.ndarray, s: np.ndarray) -> np.ndarray:
    """1/(s - lambda_i) (..., S, n) at complex points s (S,): the part of every path's
    response :func:`modal_sum` shares (one per system and grid, whatever the paths)."""
    s = np.asarray(s, dtype=complex)
    return 1.0 / (s[:, None] - poles[..., None, :])


def modal_sum(resolvent_values: np.ndarray, residues: np.ndarray,
              d: np.ndarray | float) -> np.ndarray:
    """H = sum_i r_i/(s - lambda_i) + d (..., S) from the :func:`resolvent` (..., S, n) and
    one path's residues (..., n)."""
    return (np.einsum("...si,...i->...s", resolvent_values, residues)
            + np.asarray(d)[..., None])


def transfer_values(poles: np.ndarray, residues: np.ndarray, d: np.ndarray | float,
                    s: np.ndarray) -> np.ndarray:
    """H(s) = sum_i r_i/(s - lambda_i) + d at complex points s (..., S)."""
    return modal_sum(resolvent(poles, s), residues, d)


def frequency_response(poles: np.ndarray, residues: np.ndarray, d: np.ndarray | float,
                       omega_rad_s: np.ndarray) -> np.ndarray:
    """H(jw) = sum_i r_i/(jw - lambda_i) + d on a grid (..., W)."""
    return transfer_values(poles, residues, d, 1j * np.asarray(omega_rad_s, dtype=float))


def _time(poles: np.ndarray, time_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """lambda (..., 1, n) and t (..., T, 1), t one grid (T,) or one per system (..., T)."""
    t = np.asarray(time_s, dtype=float)
    return poles[..., None, :], t[..., :, None]


def step_response(poles: np.ndarray, residues: np.ndarray, d: np.ndarray | float,
                  time_s: np.ndarray) -> np.ndarray:
    """Unit-step response (..., T) on a time grid (T,) or one grid per system (..., T) (real
    part: the residues of a real system come in conjugate pairs)."""
    lam, t = _time(poles, time_s)
    safe = np.where(lam == 0.0, 1.0, lam)
    phi = np.where(lam == 0.0, t + 0j, np.expm1(np.clip((lam * t).real, None, 700.0)
                                                + 1j * (lam * t).imag) / safe)
    y = np.einsum("...ti,...i->...t", phi, residues).real
    return y + np.asarray(d)[..., None]


def ramp_response(poles: np.ndarray, residues: np.ndarray, d: np.ndarray | float,
                  time_s: np.ndarray) -> np.ndarray:
    """Unit-ramp response u = t (..., T), time grids as :func:`step_response` (real part)."""
    lam, t = _time(poles, time_s)
    safe = np.where(lam == 0.0, 1.0, lam)
    first = np.expm1(np.clip((lam * t).real, None, 700.0) + 1j * (lam * t).imag) / safe
    phi = np.where(lam == 0.0, 0.5 * t ** 2 + 0j, (first - t) / safe)
    y = np.einsum("...ti,...i->...t", phi, residues).real
    return y + np.asarray(d)[..., None] * t[..., 0]
