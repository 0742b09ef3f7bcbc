"""Quadrature weights: the analysis's spectral integrals as weighted sums over their nodes.

A variance int |H(w)|^2 S(w) dw on a set of frequency nodes is ``|H|^2 @ (weights * S)``, so
that many responses (a design search's candidates, an uncertainty set's points) share one set
of weights.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import simpson


def simpson_weights(x: np.ndarray) -> np.ndarray:
    """Weights w of scipy's Simpson rule on the nodes x: simpson(y, x=x) = w @ y (it is linear
    in y); written out for an odd number of equally spaced nodes (composite Simpson), else
    taken from scipy column by column.

    Parameters
    ----------
    x : ndarray
        Increasing nodes (frequencies [rad/s] in the analysis).

    Returns
    -------
    ndarray
        One weight per node, in the units of x.
    """
    x = np.asarray(x, float)
    h = np.diff(x)
    if len(x) % 2 == 1 and len(x) > 2 and np.allclose(h, h[0], rtol=1e-9, atol=0.0):
        w = np.full(len(x), 2.0)
        w[1::2] = 4.0
        w[0] = w[-1] = 1.0
        return w * h[0] / 3.0
    return np.array([simpson(e, x=x) for e in np.eye(len(x))])
