r"""Compiled Kalman recursion of the evaluator: covariances through a window given the fused
measurement information, their determinants and objective (1).

Per target and step (derivation in :mod:`minlp_track.objective`, point 3):
:math:`\Sigma^- = \Phi\Sigma\Phi^\top + Q_d`, then the Woodbury form
:math:`\Sigma^+ = \Sigma^- - \Sigma^- H^\top G H\Sigma^-` with :math:`G = (I + SA)^{-1}S` and
:math:`A` the position block of :math:`\Sigma^-` (valid for singular S), symmetrised. Written
entry by entry on 4×4 arrays: the same code for every transition.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit


@inline
def _predict(p: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
             tmp: NDArray[np.float64]) -> None:
    """``p ← Φ p Φᵀ + Q_d`` in place (``tmp`` a 4×4 scratch)."""
    for r in range(4):
        for c in range(4):
            s = 0.0
            for m in range(4):
                s += phi[r, m] * p[m, c]
            tmp[r, c] = s
    for r in range(4):
        for c in range(4):
            s = 0.0
            for m in range(4):
                s += tmp[r, m] * phi[c, m]
            p[r, c] = s + qd[r, c]


@inline
def _update(p: NDArray[np.float64], s00: float, s01: float, s10: float, s11: float,
            tmp: NDArray[np.float64]) -> None:
    """The Woodbury measurement update of ``p`` in place with information ``S`` (2×2)."""
    a00, a01, a10, a11 = p[0, 0], p[0, 1], p[1, 0], p[1, 1]
    m00 = 1.0 + s00 * a00 + s01 * a10  # M = I + S A
    m01 = s00 * a01 + s01 * a11
    m10 = s10 * a00 + s11 * a10
    m11 = 1.0 + s10 * a01 + s11 * a11
    det = m00 * m11 - m01 * m10
    g00 = (m11 * s00 - m01 * s10) / det  # G = M^-1 S
    g01 = (m11 * s01 - m01 * s11) / det
    g10 = (m00 * s10 - m10 * s00) / det
    g11 = (m00 * s11 - m10 * s01) / det
    for r in range(4):  # gain K = P[:, :2] G, then P - K P[:2, :]
        k0 = p[r, 0] * g00 + p[r, 1] * g10
        k1 = p[r, 0] * g01 + p[r, 1] * g11
        for c in range(4):
            tmp[r, c] = p[r, c] - (k0 * p[0, c] + k1 * p[1, c])
    for r in range(4):
        for c in range(4):
            p[r, c] = 0.5 * (tmp[r, c] + tmp[c, r])


@inline
def det4(p: NDArray[np.float64]) -> float:
    """Determinant of a 4×4 matrix (Laplace expansion by 2×2 minors)."""
    s0 = p[0, 0] * p[1, 1] - p[1, 0] * p[0, 1]
    s1 = p[0, 0] * p[1, 2] - p[1, 0] * p[0, 2]
    s2 = p[0, 0] * p[1, 3] - p[1, 0] * p[0, 3]
    s3 = p[0, 1] * p[1, 2] - p[1, 1] * p[0, 2]
    s4 = p[0, 1] * p[1, 3] - p[1, 1] * p[0, 3]
    s5 = p[0, 2] * p[1, 3] - p[1, 2] * p[0, 3]
    c5 = p[2, 2] * p[3, 3] - p[3, 2] * p[2, 3]
    c4 = p[2, 1] * p[3, 3] - p[3, 1] * p[2, 3]
    c3 = p[2, 1] * p[3, 2] - p[3, 1] * p[2, 2]
    c2 = p[2, 0] * p[3, 3] - p[3, 0] * p[2, 3]
    c1 = p[2, 0] * p[3, 2] - p[3, 0] * p[2, 2]
    c0 = p[2, 0] * p[3, 1] - p[3, 0] * p[2, 1]
    return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0


@inline
def cov_determinant(p: NDArray[np.float64], full: bool) -> float:
    """``|Σ|`` of (1): of the position block, or of the full state when ``full``."""
    if full:
        return det4(p)
    return p[0, 0] * p[1, 1] - p[0, 1] * p[1, 0]


@inline
def propagate_one(p0: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
                  info: NDArray[np.float64], out: NDArray[np.float64], p: NDArray[np.float64],
                  tmp: NDArray[np.float64]) -> None:
    """One plan: ``info (H, J, 2, 2)`` → posterior covariances ``out (H, J, 4, 4)``; ``p0 (J, 4, 4)``
    the tracks' covariances at the window's start, ``p``/``tmp`` 4×4 scratch."""
    n_h, n_j = info.shape[0], info.shape[1]
    for j in range(n_j):
        p[:, :] = p0[j]
        for k in range(n_h):
            _predict(p, phi, qd, tmp)
            s = info[k, j]
            _update(p, s[0, 0], s[0, 1], s[1, 0], s[1, 1], tmp)
            out[k, j] = p


@jit
def propagate_batch(p0: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
                    info: NDArray[np.float64]) -> NDArray[np.float64]:
    """Posterior covariances ``(B, H, J, 4, 4)`` from fused information ``info (B, H, J, 2, 2)``."""
    n_b, n_h, n_j = info.shape[0], info.shape[1], info.shape[2]
    out = np.empty((n_b, n_h, n_j, 4, 4))
    p = np.empty((4, 4))
    tmp = np.empty((4, 4))
    for b in range(n_b):
        propagate_one(p0, phi, qd, info[b], out[b], p, tmp)
    return out


@inline
def objective_one(cov: NDArray[np.float64], gamma: NDArray[np.float64], dt: float, full: bool,
                  det_out: NDArray[np.float64]) -> float:
    """Objective (1) of one plan from ``cov (H, J, 4, 4)`` with weights ``gamma (J, H)``; the
    determinants go to ``det_out (H, J)``."""
    total = 0.0
    for k in range(cov.shape[0]):
        for j in range(cov.shape[1]):
            d = cov_determinant(cov[k, j], full)
            det_out[k, j] = d
            total += d * gamma[j, k]
    return dt * total


@jit
def objective_batch(cov: NDArray[np.float64], gamma: NDArray[np.float64], dt: float,
                    full: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Objective (1) ``(B,)`` and determinants ``(B, H, J)`` from covariances ``(B, H, J, 4, 4)``."""
    n_b = cov.shape[0]
    det = np.empty((n_b, cov.shape[1], cov.shape[2]))
    obj = np.empty(n_b)
    for b in range(n_b):
        obj[b] = objective_one(cov[b], gamma, dt, full, det[b])
    return obj, det
