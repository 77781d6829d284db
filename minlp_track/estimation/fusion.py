r"""Communication and track fusion: neighbours :math:`N_i(t)`, message exchange, (10)–(11), and
covariance intersection.

Neighbours
----------
:math:`\hat\imath \in N_i(t) \iff \|P_i(t) - P_{\hat\imath}(t)\|_2 \le C_i`, and :math:`i \in N_i(t)`.
With UAV-dependent radii the relation need not be symmetric: :math:`i` hears :math:`\hat\imath` when
:math:`\hat\imath` is within *i's* radius.

Fusion rule (10)–(11), and what happens without line of sight
-------------------------------------------------------------
For target :math:`j`, UAV :math:`i` sums information over the neighbours that measured :math:`j` this
step (:math:`\psi_{\hat\imath j} = 1`, i.e. had line of sight):

.. math:: \Sigma^i_j = \Big(\sum_{\hat\imath \in N_i} \psi_{\hat\imath j}\Sigma_{\hat\imath j}^{-1}\Big)^{-1},
          \qquad X^i_j = \Sigma^i_j \sum_{\hat\imath \in N_i} \psi_{\hat\imath j}\Sigma_{\hat\imath j}^{-1}
          X_{\hat\imath j}.

When no neighbour has line of sight, the fused track is the freshest track held in the
neighbourhood (greatest ``last_info_step``; ties go to i's own track, then to the smaller
determinant), extrapolated: nothing new is summed, so nothing is double counted. The fused track
replaces i's own (track-to-track fusion with feedback). Because the summed tracks share the prior
they were fused from, the plain information sum of (10) is over-confident over time; the
alternative ``"covariance_intersection"`` (Julier & Uhlmann, 1997) is consistent for any unknown
cross-correlation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize
from numpy.typing import ArrayLike, NDArray

from .tracking import Track, covariance_determinant, is_alive, symmetrize


def neighbours(xyz: ArrayLike, comm_radius_m: ArrayLike) -> NDArray[np.bool_]:
    r"""``N[i, k]``: UAV ``k`` is within UAV ``i``'s communication radius (``N[i, i]`` is true).

    Distances are the paper's :math:`\|P_k - P_i\|` between the positions ``xyz (N, 3)`` with
    their altitudes (UAVs at different altitudes are farther apart than their ground tracks)."""
    p = np.asarray(xyz, dtype=float)
    radius = np.broadcast_to(np.asarray(comm_radius_m, dtype=float), p.shape[:1])
    dist = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)
    out = dist <= radius[:, None]
    np.fill_diagonal(out, True)
    return out


def information_fusion(
    means: ArrayLike, covs: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(10)–(11): information-weighted fusion of ``k`` estimates ``(k, n)``, ``(k, n, n)``."""
    m = np.asarray(means, dtype=float)
    p = np.asarray(covs, dtype=float)
    info = np.linalg.inv(p)
    y = info.sum(axis=0)
    cov = symmetrize(np.linalg.inv(y))
    return cov @ np.einsum("kij,kj->i", info, m), cov


def covariance_intersection(
    means: ArrayLike, covs: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    r"""Covariance intersection with determinant-optimal weights.

    :math:`\Sigma^{-1} = \sum_k \omega_k \Sigma_k^{-1}`, :math:`\omega` on the simplex, chosen to
    minimise :math:`|\Sigma|`. Maximising :math:`\log|\sum_k\omega_k\Sigma_k^{-1}|` is a concave
    problem (log-det is concave, the argument affine in :math:`\omega`), solved by SLSQP with the
    exact gradient :math:`\mathrm{tr}(Y(\omega)^{-1}\Sigma_k^{-1})`.

    Returns ``(mean, cov, weights)``.
    """
    m = np.asarray(means, dtype=float)
    p = np.asarray(covs, dtype=float)
    info = np.linalg.inv(p)
    k = len(m)
    if k == 1:
        return m[0].copy(), p[0].copy(), np.ones(1)

    def neg_logdet(w: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        y = np.einsum("k,kij->ij", w, info)
        sign, logdet = np.linalg.slogdet(y)
        if sign <= 0:
            return 1e300, np.zeros(k)
        yinv = np.linalg.inv(y)
        return -logdet, -np.einsum("ij,kji->k", yinv, info)

    res = scipy.optimize.minimize(
        neg_logdet, np.full(k, 1.0 / k), jac=True, method="SLSQP", bounds=[(0.0, 1.0)] * k,
        constraints=[{"type": "eq", "fun": lambda w: np.sum(w) - 1.0,
                      "jac": lambda w: np.ones_like(w)}],
        options={"ftol": 1e-12, "maxiter": 200},
    )
    w = np.clip(res.x, 0.0, None)
    w /= w.sum()
    y = np.einsum("k,kij->ij", w, info)
    cov = symmetrize(np.linalg.inv(y))
    return cov @ np.einsum("k,kij,kj->i", w, info, m), cov, w


@dataclass(frozen=True, eq=False)
class Message:
    """What a UAV broadcasts each step: its state, its tracks, which targets it measured this step
    (its :math:`\\psi_{\\hat\\imath j} = 1`), and its latest planned trajectory (``(H+1, 2)`` or None).
    """

    sender: int
    step: int
    xy_m: tuple[float, float]
    tracks: dict[int, Track]
    measured: frozenset[int] = field(default_factory=frozenset)
    plan_xy_m: NDArray[np.float64] | None = None


def exchange(messages: Sequence[Message], nbrs: NDArray[np.bool_]) -> list[list[Message]]:
    """Messages each UAV receives: ``out[i]`` holds those of every ``k`` with ``nbrs[i, k]``,
    i's own first."""
    out = []
    for i in range(len(messages)):
        own = [messages[i]]
        others = [messages[int(k)] for k in np.flatnonzero(nbrs[i]) if k != i]
        out.append(own + others)
    return out


def fuse_picture(
    received: Sequence[Message], step: int, rule: str = "information", drop_after_steps: int = 3,
    determinant: str = "position",
) -> dict[int, Track]:
    """UAV i's fused operational picture from the messages it received (its own first).

    See the module docstring for the rule. Tracks older than ``drop_after_steps`` are dropped.
    """
    if rule not in ("information", "covariance_intersection"):
        raise ValueError(f"rule = {rule!r}: must be 'information' or 'covariance_intersection'")
    known = sorted({j for msg in received for j in msg.tracks})
    fused: dict[int, Track] = {}
    for j in known:
        fresh = [msg.tracks[j] for msg in received if j in msg.measured and j in msg.tracks]
        if fresh:
            means = np.array([t.mean for t in fresh])
            covs = np.array([t.cov for t in fresh])
            if rule == "information":
                mean, cov = information_fusion(means, covs)
            else:
                mean, cov, _ = covariance_intersection(means, covs)
            track = Track(j, mean, cov, max(t.last_info_step for t in fresh))
        else:
            own = received[0].sender
            held = [(msg.sender != own, msg.tracks[j]) for msg in received if j in msg.tracks]
            # freshest first; among equals i's own, then the smaller |Σ|
            track = min(
                held,
                key=lambda it: (-it[1].last_info_step, it[0],
                                float(covariance_determinant(it[1].cov, determinant))),
            )[1]
        if is_alive(track, step, drop_after_steps):
            fused[j] = track
    return fused
