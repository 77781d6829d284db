r"""Compiled Kalman recursion of the evaluator: covariances through a window given the fused
measurement information, their determinants and objective (1).

Per target and step (derivation in :mod:`minlp_track.problem.objective`, point 3):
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


# ----------------------------------------------------------------------------------------------
# The continuous rule: Kalman–Bucy (12)–(14) over sub-intervals, solved exactly
# ----------------------------------------------------------------------------------------------

#: The Hamiltonian times the interval is halved until its infinity norm is at most this; its
#: exponential is then the Taylor polynomial of degree ``TAYLOR_DEGREE`` (remainder below
#: ``THETA**13 / 13!`` ≈ 1e-22 relative), and the flow map doubled back (:func:`riccati_flow`).
THETA = 0.125
TAYLOR_DEGREE = 12


@inline
def _matmul8(a: NDArray[np.float64], b: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    for r in range(8):
        for c in range(8):
            s = 0.0
            for m in range(8):
                s += a[r, m] * b[m, c]
            out[r, c] = s


@inline
def _expm8(a: NDArray[np.float64], norm: float, e: NDArray[np.float64], term: NDArray[np.float64]) -> int:
    """``e ← exp(a / 2^s)`` of an 8×8 ``a`` whose infinity norm is ``norm``, s the least with
    ``2^-s norm <= THETA`` (returned): the Taylor polynomial of degree :data:`TAYLOR_DEGREE`
    (Horner). ``a`` is scaled in place."""
    s = 0
    while norm > THETA:
        norm *= 0.5
        s += 1
    scale = 0.5**s
    for r in range(8):
        for c in range(8):
            a[r, c] *= scale
    for r in range(8):  # e = I + a / N
        for c in range(8):
            e[r, c] = a[r, c] / TAYLOR_DEGREE + (1.0 if r == c else 0.0)
    for m in range(TAYLOR_DEGREE - 1, 0, -1):  # e = I + a e / m
        _matmul8(a, e, term)
        for r in range(8):
            for c in range(8):
                e[r, c] = term[r, c] / m + (1.0 if r == c else 0.0)
    return s


@inline
def _eliminate4(lu: NDArray[np.float64]) -> None:
    """Forward elimination with partial pivoting of the 4×8 ``lu = [A | B]`` in place."""
    for col in range(4):
        piv = col
        for r in range(col + 1, 4):
            if abs(lu[r, col]) > abs(lu[piv, col]):
                piv = r
        if piv != col:
            for c in range(8):
                lu[col, c], lu[piv, c] = lu[piv, c], lu[col, c]
        for r in range(col + 1, 4):
            f = lu[r, col] / lu[col, col]
            for c in range(col, 8):
                lu[r, c] -= f * lu[col, c]


@inline
def _solve4_right(y: NDArray[np.float64], x: NDArray[np.float64], out: NDArray[np.float64],
                  lu: NDArray[np.float64]) -> None:
    """``out ← x y⁻¹`` for 4×4 ``x, y`` (Gaussian elimination on ``yᵀ outᵀ = xᵀ`` with partial
    pivoting; ``lu`` a 4×8 scratch)."""
    for r in range(4):
        for c in range(4):
            lu[r, c] = y[c, r]
            lu[r, 4 + c] = x[c, r]
    _eliminate4(lu)
    for rhs in range(4):
        for r in range(3, -1, -1):
            s = lu[r, 4 + rhs]
            for c in range(r + 1, 4):
                s -= lu[r, c] * out[rhs, c]
            out[rhs, r] = s / lu[r, r]


@inline
def _hamiltonian(a: NDArray[np.float64], s00: float, s01: float, s11: float, q: float, h: float) -> float:
    """``a ← h M``, the Hamiltonian of :func:`riccati_flow` over ``h``; returns its infinity norm."""
    a[:, :] = 0.0
    a[0, 2] = h  # F
    a[1, 3] = h
    a[2, 6] = q * h  # Q̄
    a[3, 7] = q * h
    a[4, 0] = s00 * h  # Hᵀ S̄ H
    a[4, 1] = s01 * h
    a[5, 0] = s01 * h
    a[5, 1] = s11 * h
    a[6, 4] = -h  # -Fᵀ
    a[7, 5] = -h
    norm = 0.0
    for r in range(8):
        row = 0.0
        for c in range(8):
            row += abs(a[r, c])
        norm = max(norm, row)
    return norm


@inline
def _mm4(a: NDArray[np.float64], b: NDArray[np.float64], out: NDArray[np.float64], ta: bool,
         tb: bool) -> None:
    """``out ← op(a) op(b)`` for 4×4 arrays, op the transpose where ``ta``/``tb`` (no aliasing)."""
    for r in range(4):
        for c in range(4):
            s = 0.0
            for m in range(4):
                s += (a[m, r] if ta else a[r, m]) * (b[c, m] if tb else b[m, c])
            out[r, c] = s


@inline
def _inverse_of_shifted(x: NDArray[np.float64], eye: NDArray[np.float64], out: NDArray[np.float64],
                        lu: NDArray[np.float64]) -> None:
    """``out ← (I + x)⁻¹`` (``x`` is overwritten by ``I + x``; ``eye`` the identity)."""
    for r in range(4):
        x[r, r] += 1.0
    _solve4_right(x, eye, out, lu)


@inline
def _double(a: NDArray[np.float64], g: NDArray[np.float64], q: NDArray[np.float64],
            w: NDArray[np.float64], t1: NDArray[np.float64], t2: NDArray[np.float64],
            t3: NDArray[np.float64], eye: NDArray[np.float64], lu: NDArray[np.float64]) -> None:
    r"""One doubling of the flow map :math:`\Sigma \mapsto Q + A\Sigma(I + G\Sigma)^{-1}A^\top`
    (the map over twice the time): with :math:`W = (I + QG)^{-1}`, :math:`A \leftarrow AWA`,
    :math:`G \leftarrow G + A^\top G W A`, :math:`Q \leftarrow Q + AWQA^\top`."""
    _mm4(q, g, t1, False, False)
    _inverse_of_shifted(t1, eye, w, lu)
    _mm4(w, a, t2, False, False)  # W A
    _mm4(g, t2, t1, False, False)  # G W A
    _mm4(a, t1, t3, True, False)  # Aᵀ G W A
    for r in range(4):
        for c in range(r, 4):  # symmetric: both halves from the old values
            v = 0.5 * ((g[r, c] + t3[r, c]) + (g[c, r] + t3[c, r]))
            g[r, c] = v
            g[c, r] = v
    _mm4(w, q, t1, False, False)  # W Q
    _mm4(a, t1, t3, False, False)  # A W Q
    _mm4(t3, a, t1, False, True)  # A W Q Aᵀ
    for r in range(4):
        for c in range(r, 4):
            v = 0.5 * ((q[r, c] + t1[r, c]) + (q[c, r] + t1[c, r]))
            q[r, c] = v
            q[c, r] = v
    _mm4(a, t2, t1, False, False)  # A W A
    a[:, :] = t1


@inline
def riccati_flow(p: NDArray[np.float64], s00: float, s01: float, s11: float, q: float, h: float,
                 phi_h: NDArray[np.float64], qd_h: NDArray[np.float64],
                 work: NDArray[np.float64]) -> None:
    r"""``p ←`` the solution after ``h`` seconds of the Riccati equation (13)–(14) of the
    constant-velocity model, :math:`\dot\Sigma = F\Sigma + \Sigma F^\top + \bar Q - \Sigma H^\top
    \bar S H \Sigma`, from ``p``, with a constant information rate :math:`\bar S` (2×2, 1/(m² s),
    entries ``s00, s01, s11``) and :math:`\bar Q = q\,\mathrm{diag}(0, 0, 1, 1)`.

    Exact (the Hamiltonian of :mod:`minlp_track.estimation.tracking`): with
    :math:`E = \exp(\tau M)`, :math:`M = [[F, \bar Q], [H^\top\bar S H, -F^\top]]`, the flow over
    τ is :math:`\Sigma \mapsto (E_{11}\Sigma + E_{12})(E_{21}\Sigma + E_{22})^{-1} = Q + A\Sigma(I +
    G\Sigma)^{-1}A^\top` with :math:`A = E_{22}^{-\top}`, :math:`G = E_{22}^{-1}E_{21}`,
    :math:`Q = E_{12}E_{22}^{-1}` (symmetric, positive semi-definite). E is taken over
    :math:`\tau = h/2^s` with :math:`\|\tau M\|_\infty \le` :data:`THETA` (Taylor), and the map
    doubled s times (:func:`_double`: only inverses of :math:`I + QG`, eigenvalues ≥ 1) — stable
    for any information rate, where the exponential over h itself would overflow (its growing
    mode is :math:`e^{h (q\bar s)^{1/4}}`). Without information (:math:`\bar S = 0`) this is the
    prediction :math:`\Phi_h\Sigma\Phi_h^\top + Q_{d,h}` over ``h`` (``phi_h, qd_h``), used then.
    ``work (6, 8, 8)`` is scratch."""
    if s00 == 0.0 and s01 == 0.0 and s11 == 0.0:
        _predict(p, phi_h, qd_h, work[0, :4, :4])
        return
    a, e, term = work[0], work[1], work[2]
    halvings = _expm8(a, _hamiltonian(a, s00, s01, s11, q, h), e, term)  # exp(h M / 2^s)
    fa, fg, fq, w = work[3, :4, :4], work[3, :4, 4:], work[3, 4:, :4], work[3, 4:, 4:]
    t1, t2, t3, eye = work[4, :4, :4], work[4, :4, 4:], work[4, 4:, :4], work[4, 4:, 4:]
    lu = work[5, :4, :]
    for r in range(4):
        for c in range(4):
            eye[r, c] = 1.0 if r == c else 0.0
            t3[r, c] = e[4 + r, 4 + c]
    _solve4_right(t3, eye, w, lu)  # E22⁻¹
    _mm4(w, e[4:, :4], fg, False, False)  # G = E22⁻¹ E21
    _mm4(e[:4, 4:], w, fq, False, False)  # Q = E12 E22⁻¹
    for r in range(4):
        for c in range(4):
            fa[r, c] = w[c, r]  # A = E22⁻ᵀ
    for _ in range(halvings):
        _double(fa, fg, fq, w, t1, t2, t3, eye, lu)
    _mm4(fg, p, t1, False, False)  # Σ ← Q + A Σ (I + G Σ)⁻¹ Aᵀ
    for r in range(4):
        t1[r, r] += 1.0
    _solve4_right(t1, p, t2, lu)  # Σ (I + G Σ)⁻¹
    _mm4(fa, t2, t3, False, False)
    _mm4(t3, fa, t1, False, True)
    for r in range(4):
        for c in range(4):
            p[r, c] = fq[r, c] + 0.5 * (t1[r, c] + t1[c, r])


@inline
def propagate_continuous(p0: NDArray[np.float64], q: float, dt: float, n_sub: int,
                         phi_h: NDArray[np.float64], qd_h: NDArray[np.float64],
                         info: NDArray[np.float64], out: NDArray[np.float64],
                         p: NDArray[np.float64], work: NDArray[np.float64]) -> None:
    """One plan under the continuous rule: ``info (H n, J, 2, 2)`` the information of the
    measurements at the end of each of the ``n = n_sub`` sub-intervals of every step (the
    evaluator's :math:`S`, 1/m², of one measurement per step), held over its sub-interval as the
    rate :math:`\\bar S = S / \\Delta t` (a radar measuring once per step with covariance R is the
    spectral density :math:`\\bar R = R\\Delta t`); ``out (H, J, 4, 4)`` the covariances at the
    steps' ends. ``p (4, 4)``, ``work (6, 8, 8)`` scratch."""
    n_h, n_j = out.shape[0], out.shape[1]
    h = dt / n_sub
    for j in range(n_j):
        p[:, :] = p0[j]
        for k in range(n_h):
            for i in range(n_sub):
                s = info[k * n_sub + i, j]
                riccati_flow(p, s[0, 0] / dt, s[0, 1] / dt, s[1, 1] / dt, q, h, phi_h, qd_h, work)
            out[k, j] = p


@jit
def propagate_continuous_batch(p0: NDArray[np.float64], q: float, dt: float, n_sub: int,
                               phi_h: NDArray[np.float64], qd_h: NDArray[np.float64],
                               info: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`propagate_continuous` for ``info (B, H n, J, 2, 2)`` → ``(B, H, J, 4, 4)``."""
    n_b, n_j = info.shape[0], info.shape[2]
    n_h = info.shape[1] // n_sub
    out = np.empty((n_b, n_h, n_j, 4, 4))
    p = np.empty((4, 4))
    work = np.empty((6, 8, 8))
    for b in range(n_b):
        propagate_continuous(p0, q, dt, n_sub, phi_h, qd_h, info[b], out[b], p, work)
    return out
