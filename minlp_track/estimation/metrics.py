r"""Multi-target tracking metrics between a UAV's picture and the truth: OSPA and GOSPA.

Both compare a set of estimated positions :math:`X = \{x_1..x_m\}` with the true positions
:math:`Y = \{y_1..y_n\}` through the best assignment, with distances cut off at :math:`c`
(:math:`d^{(c)} = \min(d, c)`) and order :math:`p`:

OSPA (Schuhmacher, Vo & Vo, 2008)
    :math:`\bar d_p^{(c)}(X, Y) = \big(\tfrac{1}{\max(m,n)}(\min_\pi \sum_{i} d^{(c)}(x_i, y_{\pi(i)})^p
    + c^p\,|m-n|)\big)^{1/p}`: a per-target average, :math:`c` for a missing or false target.
GOSPA, :math:`\alpha = 2` (Rahmathullah, García-Fernández & Svensson, 2017)
    :math:`d_p^{(c,2)}(X, Y) = \big(\min_\pi \sum_{i} d^{(c)}(x_i, y_{\pi(i)})^p
    + \tfrac{c^p}{2}\,|m-n|\big)^{1/p}`: not normalised, so it grows with the number of targets;
    an assigned pair farther apart than :math:`c` costs as much as a missed plus a false target.

Both minimise over assignments with :func:`scipy.optimize.linear_sum_assignment` on the cut-off
costs. ``tests/integration/test_stonesoup.py`` checks both against Stone Soup's ``OSPAMetric`` and
``GOSPAMetric`` (an independent implementation) on sampled runs.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

#: The experiment's cut-off (m) and order.
CUTOFF_M, ORDER = 100.0, 2.0


def _assigned_cost(est: np.ndarray, truth: np.ndarray, c: float, p: float) -> float:
    """``min_π Σ min(d, c)^p`` over the assignments of the smaller set into the larger."""
    from scipy.optimize import linear_sum_assignment

    d = np.minimum(np.linalg.norm(est[:, None] - truth[None], axis=-1), c) ** p
    rows, cols = linear_sum_assignment(d)
    return float(d[rows, cols].sum())


def _check(est: ArrayLike, truth: ArrayLike, c: float, p: float) -> tuple[np.ndarray, np.ndarray]:
    e = np.asarray(est, dtype=float).reshape(-1, 2) if np.size(est) else np.zeros((0, 2))
    t = np.asarray(truth, dtype=float).reshape(-1, 2) if np.size(truth) else np.zeros((0, 2))
    if not (c > 0 and np.isfinite(c)):
        raise ValueError(f"c: {c!r}, must be a positive finite distance (m)")
    if not (p >= 1 and np.isfinite(p)):
        raise ValueError(f"p: {p!r}, must be a finite order >= 1")
    if not (np.isfinite(e).all() and np.isfinite(t).all()):
        raise ValueError("positions must be finite (leave absent tracks out)")
    return e, t


def ospa(est: ArrayLike, truth: ArrayLike, c: float = CUTOFF_M, p: float = ORDER) -> float:
    """OSPA distance (m) between estimated and true positions, each ``(n, 2)`` (module docstring);
    0 when both are empty."""
    e, t = _check(est, truth, c, p)
    m, n = len(e), len(t)
    if m == 0 and n == 0:
        return 0.0
    if m == 0 or n == 0:
        return float(c)
    total = _assigned_cost(e, t, c, p) + c**p * abs(m - n)
    return float((total / max(m, n)) ** (1.0 / p))


def gospa(est: ArrayLike, truth: ArrayLike, c: float = CUTOFF_M, p: float = ORDER) -> float:
    """GOSPA distance (α = 2, m) between estimated and true positions, each ``(n, 2)`` (module
    docstring); 0 when both are empty."""
    e, t = _check(est, truth, c, p)
    m, n = len(e), len(t)
    assigned = _assigned_cost(e, t, c, p) if m and n else 0.0
    return float((assigned + 0.5 * c**p * abs(m - n)) ** (1.0 / p))
