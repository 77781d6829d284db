r"""The numeric evaluator of a planning window: objective (1) and every constraint's violation.

This is the single source of truth for a window. The heuristic optimises it; every exact
formulation must reproduce its objective at fixed controls; every plan any method returns is
re-checked by it before it is reported.

For a batch of plans ``controls (B, U, H, 2)`` (see :mod:`minlp_track.window`):

1. Kinematics (2)–(4): exact-arc rollout from each UAV's start, positions at ``t_c + k dt``.
2. Line of sight (15)–(25) from each UAV to each target's predicted position at every step,
   and — if ``window.comm_limited`` — the neighbour within the planning UAV's radius then
   (:math:`N_i(t)` of (10)); within radar range if set. Together: :math:`\psi_{ujk} \in \{0,1\}`.
3. Covariance (12)–(14), in its exact discrete equivalent (the integration rule): over each step
   the Kalman–Bucy equation without measurements is integrated exactly,
   :math:`\Sigma^- = \Phi\Sigma\Phi^\top + Q_d`; the measurements of the step, taken at its end,
   enter through the fusion (10) of their information,

   .. math:: \Sigma^+_{jk} = \Big((\Sigma^-_{jk})^{-1} + H^\top S_{jk} H\Big)^{-1},\qquad
             S_{jk} = \sum_u \psi_{ujk} R_{ujk}^{-1},

   with :math:`R_{ujk}` the radar's converted covariance at the predicted geometry
   (:func:`minlp_track.sensing.expected_ground_covariance`). Computed in the Woodbury form
   :math:`\Sigma^+ = \Sigma^- - \Sigma^- H^\top (I + S H\Sigma^- H^\top)^{-1} S H \Sigma^-`, valid
   for singular :math:`S` (no line of sight). This is also what the simulator's filters do.
4. Objective (1), right-endpoint rule: :math:`F = \sum_{k=1}^{H}\sum_j \Delta t\,
   \gamma(\hat X_{jk})\,|\Sigma^+_{jk}|`.

Constraint violations (each ``(B,)``, 0 when satisfied, in the constraint's own unit):

- ``"(5) heading change"`` rad, ``"(6) speed"`` m/s: beyond the per-step bounds;
- ``"fixed controls"``: distance from pinned (already committed) controls;
- ``"(7) separation"`` m: how much closer than ε₁ two window UAVs come at a sample;
- ``"(8)-(9) buildings"`` m: deepest penetration of a sample position into a building;
- ``"arcs between samples"``: number of polyline chords (``arc_substeps`` per step) that cross a
  building grown by ``arc_margin_m`` — stricter than the paper, which checks samples only;
- ``"area of operations"`` m: how far a sample lies outside ``window.area_m`` (not in the paper);
- ``"terminal loiter circle"``: if ``window.terminal_loiter``, how far from clear the better loiter
  circle from each UAV's final state is (not in the paper; it gives recursive feasibility).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .dynamics import arc_displacement, loiter_violation, rollout_arrays
from .geometry import blocked, building_faces
from .sensing import expected_ground_covariance
from .tracking import covariance_determinant, symmetrize
from .window import Window

CONSTRAINTS = (
    "(5) heading change",
    "(6) speed",
    "fixed controls",
    "(7) separation",
    "(8)-(9) buildings",
    "arcs between samples",
    "area of operations",
    "terminal loiter circle",
)
FEASIBILITY_TOL = 1e-6


@dataclass(frozen=True, eq=False)
class Evaluation:
    """The evaluator's verdict on a batch of ``B`` plans.

    Attributes
    ----------
    objective:
        ``(B,)`` objective (1).
    violations:
        Constraint name → ``(B,)`` violation (see the module docstring).
    xy, heading:
        ``(B, U, H+1, 2)`` and ``(B, U, H+1)`` trajectories.
    psi:
        ``(B, U, H, J)`` whether UAV u's measurement of target j at step k counts.
    det:
        ``(B, H, J)`` :math:`|\\Sigma^+_{jk}|` as chosen by ``window.determinant``.
    cov:
        ``(B, H, J, 4, 4)`` fused posterior covariances.
    """

    objective: NDArray[np.float64]
    violations: dict[str, NDArray[np.float64]]
    xy: NDArray[np.float64]
    heading: NDArray[np.float64]
    psi: NDArray[np.bool_]
    det: NDArray[np.float64]
    cov: NDArray[np.float64]

    @property
    def total_violation(self) -> NDArray[np.float64]:
        return np.sum([v for v in self.violations.values()], axis=0)

    @property
    def feasible(self) -> NDArray[np.bool_]:
        """Every violation within :data:`FEASIBILITY_TOL`, and a finite objective (a plan whose
        numbers overflowed is no plan)."""
        ok = np.all([v <= FEASIBILITY_TOL for v in self.violations.values()], axis=0)
        return ok & np.isfinite(self.objective)


def _as_batch(window: Window, controls: ArrayLike) -> tuple[NDArray[np.float64], bool]:
    c = np.asarray(controls, dtype=float)
    single = c.ndim == 3
    if single:
        c = c[None]
    want = (window.n_uavs, window.horizon_steps, 2)
    if c.ndim != 4 or c.shape[1:] != want:
        raise ValueError(f"controls shape {np.shape(controls)}: expected {want} or (B, *{want})")
    return c, single


def propagate(window: Window, info: NDArray[np.float64]) -> NDArray[np.float64]:
    r"""Posterior covariances ``(B, H, J, 4, 4)`` given fused measurement information
    ``info (B, H, J, 2, 2)`` (:math:`S_{jk}`; zeros where nothing is measured).

    Per step: :math:`\Sigma^- = \Phi\Sigma\Phi^\top + Q_d`, then
    :math:`\Sigma^+ = \Sigma^- - \Sigma^- H^\top G H \Sigma^-` with
    :math:`G = (I + S A)^{-1} S` and :math:`A` the position block of :math:`\Sigma^-` (the
    Woodbury form, valid for singular S). For the constant-velocity transition this is written out
    on the 2×2 blocks, entry by entry — four times faster than batched 4×4 products on these tiny
    matrices (the planner and the branch and bound call it for every candidate); other
    transitions take the general path. Both are tested equal.
    """
    phi, _ = window.transition
    dt = float(phi[0, 2])
    eye = np.eye(2)
    if (np.array_equal(phi[:2, :2], eye) and np.array_equal(phi[:2, 2:], dt * eye)
            and not phi[2:, :2].any() and np.array_equal(phi[2:, 2:], eye)):
        return _propagate_cv(window, info, dt)
    return _propagate_generic(window, info)


def _propagate_cv(window: Window, info: NDArray[np.float64], dt: float) -> NDArray[np.float64]:
    r""":func:`propagate` for :math:`\Phi = [[I, \Delta t I], [0, I]]` on the blocks
    :math:`\Sigma = [[A, B], [B^\top, C]]` (A, C symmetric), entry by entry."""
    qd = window.transition[1]
    n_b = info.shape[0]
    p = np.broadcast_to(window.track_cov, (n_b, *window.track_cov.shape))
    a00, a01, a11 = p[..., 0, 0], p[..., 0, 1], p[..., 1, 1]
    b00, b01, b10, b11 = p[..., 0, 2], p[..., 0, 3], p[..., 1, 2], p[..., 1, 3]
    c00, c01, c11 = p[..., 2, 2], p[..., 2, 3], p[..., 3, 3]
    out = np.empty((n_b, window.horizon_steps, window.n_targets, 4, 4))
    dt2 = dt * dt
    for k in range(window.horizon_steps):
        # predict: A + dt (B + B^T) + dt^2 C, B + dt C, C, each + Q_d
        a00, a01, a11 = (a00 + 2 * dt * b00 + dt2 * c00 + qd[0, 0],
                         a01 + dt * (b01 + b10) + dt2 * c01 + qd[0, 1],
                         a11 + 2 * dt * b11 + dt2 * c11 + qd[1, 1])
        b00, b01, b10, b11 = (b00 + dt * c00 + qd[0, 2], b01 + dt * c01 + qd[0, 3],
                              b10 + dt * c01 + qd[1, 2], b11 + dt * c11 + qd[1, 3])
        c00, c01, c11 = c00 + qd[2, 2], c01 + qd[2, 3], c11 + qd[3, 3]
        s = info[:, k]
        s00, s01, s11 = s[..., 0, 0], s[..., 0, 1], s[..., 1, 1]
        # G = (I + S A)^-1 S, symmetric
        m00, m01 = 1.0 + s00 * a00 + s01 * a01, s00 * a01 + s01 * a11
        m10, m11 = s01 * a00 + s11 * a01, 1.0 + s01 * a01 + s11 * a11
        det = m00 * m11 - m01 * m10
        g00 = (m11 * s00 - m01 * s01) / det
        g01 = (m11 * s01 - m01 * s11) / det
        g11 = (m00 * s11 - m10 * s01) / det
        ag00, ag01 = a00 * g00 + a01 * g01, a00 * g01 + a01 * g11  # A G
        ag10, ag11 = a01 * g00 + a11 * g01, a01 * g01 + a11 * g11
        gb00, gb01 = g00 * b00 + g01 * b10, g00 * b01 + g01 * b11  # G B
        gb10, gb11 = g01 * b00 + g11 * b10, g01 * b01 + g11 * b11
        # A - A G A, B - A G B, C - B^T G B
        a00, a01, a11, b00, b01, b10, b11, c00, c01, c11 = (
            a00 - (ag00 * a00 + ag01 * a01), a01 - (ag00 * a01 + ag01 * a11),
            a11 - (ag10 * a01 + ag11 * a11),
            b00 - (ag00 * b00 + ag01 * b10), b01 - (ag00 * b01 + ag01 * b11),
            b10 - (ag10 * b00 + ag11 * b10), b11 - (ag10 * b01 + ag11 * b11),
            c00 - (b00 * gb00 + b10 * gb10), c01 - (b00 * gb01 + b10 * gb11),
            c11 - (b01 * gb01 + b11 * gb11))
        o = out[:, k]
        o[..., 0, 0], o[..., 0, 1], o[..., 1, 0], o[..., 1, 1] = a00, a01, a01, a11
        o[..., 0, 2], o[..., 0, 3], o[..., 1, 2], o[..., 1, 3] = b00, b01, b10, b11
        o[..., 2, 0], o[..., 3, 0], o[..., 2, 1], o[..., 3, 1] = b00, b01, b10, b11
        o[..., 2, 2], o[..., 2, 3], o[..., 3, 2], o[..., 3, 3] = c00, c01, c01, c11
    return out


def _propagate_generic(window: Window, info: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`propagate` for any transition, with batched 4×4 matrix products."""
    phi, qd = window.transition
    n_b = info.shape[0]
    p = np.broadcast_to(window.track_cov, (n_b, *window.track_cov.shape)).copy()
    out = np.empty((n_b, window.horizon_steps, window.n_targets, 4, 4))
    for k in range(window.horizon_steps):
        p = phi @ p @ phi.T + qd
        s = info[:, k]
        m = s @ p[..., :2, :2]  # I + S A, inverted in closed form (2 x 2)
        m[..., 0, 0] += 1.0
        m[..., 1, 1] += 1.0
        det = m[..., 0, 0] * m[..., 1, 1] - m[..., 0, 1] * m[..., 1, 0]
        m_inv = np.empty_like(m)
        m_inv[..., 0, 0], m_inv[..., 1, 1] = m[..., 1, 1], m[..., 0, 0]
        m_inv[..., 0, 1], m_inv[..., 1, 0] = -m[..., 0, 1], -m[..., 1, 0]
        m_inv /= det[..., None, None]
        gain = p[..., :, :2] @ (m_inv @ s)
        p = symmetrize(p - gain @ p[..., :2, :])
        out[:, k] = p
    return out


def objective_from_cov(window: Window, cov: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Objective (1) ``(B,)`` and determinants ``(B, H, J)`` from posterior covariances."""
    det = covariance_determinant(cov, window.determinant)
    return window.dt_s * np.einsum("bkj,jk->b", det, window.gamma), det


def no_information_objective(window: Window) -> float:
    """Objective (1) if nothing were measured: an upper bound on every plan's objective, because
    information only shrinks covariances (Loewner order) and γ does not depend on the plan."""
    zero = np.zeros((1, window.horizon_steps, window.n_targets, 2, 2))
    return float(objective_from_cov(window, propagate(window, zero))[0][0])


def check_window_numbers(window: Window) -> float:
    """The no-information objective, or a ValueError if the window's numbers overflow (then no
    objective, bound or certificate computed from it would mean anything)."""
    with np.errstate(all="ignore"):  # an overflow is what this looks for
        value = no_information_objective(window)
    if not np.isfinite(value):
        raise ValueError(f"the window's objective overflows (no-information objective = {value}): check its "
                         "importance sigma, track covariances, process noise and step length")
    return value


def _with_altitude(window: Window, xy: NDArray[np.float64]) -> NDArray[np.float64]:
    """Append each UAV's altitude to ground positions ``(B, U, ..., 2)`` → ``(B, U, ..., 3)``."""
    alt = np.array([u.altitude_m for u in window.uavs]).reshape(1, -1, *([1] * (xy.ndim - 3)))
    return np.concatenate([xy, np.broadcast_to(alt[..., None], (*xy.shape[:-1], 1))], axis=-1)


def sight_and_fused_information(
    window: Window, xy: NDArray[np.float64]
) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    r"""Which measurements count (ψ) and the fused information they give, for trajectories
    ``xy (B, U, H+1, 2)``.

    Returns
    -------
    psi:
        ``(B, U, H, J)`` :math:`\psi_{ujk}`: UAV u's measurement of target j at step k counts
        (line of sight, in contact with the planning UAV, within radar range if set).
    info:
        ``(B, H, J, 2, 2)`` the fused measurement information (10)
        :math:`S_{jk} = \sum_u \psi_{ujk} R_{ujk}^{-1}` (1/m²). (Not
        :func:`minlp_track.tracking.measurement_information`, the :math:`H^\top\bar R^{-1}H` of one
        covariance.)
    """
    n_b, n_u = xy.shape[:2]
    n_h, n_j = window.horizon_steps, window.n_targets
    uav_xyz = _with_altitude(window, xy[:, :, 1:])  # (B, U, H, 3)
    tgt = np.swapaxes(window.predicted_xyz[:, 1:], 0, 1)  # (H, J, 3)
    a = uav_xyz[:, :, :, None, :]
    faces = building_faces(window.buildings, window.los_margin_m)
    psi = ~blocked(a, tgt[None, None], faces, window.los_mode)  # (B, U, H, J)
    if window.comm_limited and n_u > 1:  # the paper's ||P_a - P_i||, P = (x, y, Z)
        dz = np.array([u.altitude_m - window.uavs[0].altitude_m for u in window.uavs])[None, :, None]
        gap2 = np.sum((xy[:, :, 1:] - xy[:, :1, 1:]) ** 2, axis=-1) + dz**2  # (B, U, H)
        psi &= (gap2 <= window.uavs[0].comm_radius_m ** 2)[..., None]
    info = np.zeros((n_b, n_h, n_j, 2, 2))
    for u, uav in enumerate(window.uavs):
        if uav.radar.range_max_m is not None:
            rng = np.linalg.norm(tgt[None] - uav_xyz[:, u, :, None, :], axis=-1)
            psi[:, u] &= rng <= uav.radar.range_max_m
        r = expected_ground_covariance(a[:, u], tgt[None], uav.radar)  # (B, H, J, 2, 2)
        det = r[..., 0, 0] * r[..., 1, 1] - r[..., 0, 1] ** 2
        r_inv = np.stack([np.stack([r[..., 1, 1], -r[..., 0, 1]], -1),
                          np.stack([-r[..., 1, 0], r[..., 0, 0]], -1)], -2) / det[..., None, None]
        info += psi[:, u, :, :, None, None] * r_inv
    return psi, info


def _violations(window: Window, c: NDArray[np.float64], xy: NDArray[np.float64],
                heading: NDArray[np.float64]) -> dict[str, NDArray[np.float64]]:
    n_b, n_u = c.shape[:2]
    out: dict[str, NDArray[np.float64]] = {}
    speed_lo = np.array([u.speed_min_mps for u in window.uavs])[None, :, None]
    speed_hi = np.array([u.speed_max_mps for u in window.uavs])[None, :, None]
    turn = np.array([u.heading_change_max_rad for u in window.uavs])[None, :, None]
    out["(5) heading change"] = np.max(np.maximum(0.0, np.abs(c[..., 1]) - turn), axis=(1, 2))
    out["(6) speed"] = np.max(np.maximum(0.0, np.maximum(speed_lo - c[..., 0], c[..., 0] - speed_hi)),
                              axis=(1, 2))
    fixed = np.zeros(n_b)
    for a, u in enumerate(window.uavs):
        if u.fixed_controls:
            pinned = np.asarray(u.fixed_controls)
            fixed = np.maximum(fixed, np.abs(c[:, a, : len(pinned)] - pinned).max(axis=(1, 2)))
    out["fixed controls"] = fixed
    sep = np.zeros(n_b)
    if n_u > 1:
        iu, ju = np.triu_indices(n_u, 1)
        dist = np.linalg.norm(xy[:, iu, 1:] - xy[:, ju, 1:], axis=-1)  # (B, pairs, H)
        sep = np.max(np.maximum(0.0, window.separation_min_m - dist), axis=(1, 2))
    out["(7) separation"] = sep
    p = _with_altitude(window, xy[:, :, 1:])
    faces = building_faces(window.buildings)
    depth = np.zeros(n_b)
    if faces.n_faces:
        s = p @ faces.normal.T + faces.offset  # (B, U, H, F): > 0 outside that face
        starts = np.flatnonzero(np.r_[True, np.diff(faces.building) != 0])
        outer = np.maximum.reduceat(s, starts, axis=-1)  # (B, U, H, buildings)
        depth = np.max(np.maximum(0.0, -outer), axis=(1, 2, 3))
    out["(8)-(9) buildings"] = depth
    arcs = np.zeros(n_b)
    if window.arc_substeps > 0 and window.buildings:
        n = window.arc_substeps
        frac = np.arange(n + 1) / n  # polyline through the arc of each step
        pts = xy[:, :, :-1, None, :] + arc_displacement(
            heading[:, :, :-1, None], c[..., 0, None], c[..., 1, None], window.dt_s, frac)
        pts3 = _with_altitude(window, pts)  # (B, U, H, n+1, 3)
        grown = building_faces(window.buildings, window.arc_margin_m)
        hit = blocked(pts3[..., :-1, :], pts3[..., 1:, :], grown, "segment")
        arcs = hit.sum(axis=(1, 2, 3)).astype(float)
    out["arcs between samples"] = arcs
    area = np.zeros(n_b)
    if window.area_m is not None:
        lo, hi = np.asarray(window.area_m[0]), np.asarray(window.area_m[1])
        outside = np.maximum(np.maximum(lo - xy[:, :, 1:], xy[:, :, 1:] - hi), 0.0)
        area = outside.max(axis=(1, 2, 3))
    out["area of operations"] = area
    loiter = np.zeros(n_b)
    if window.terminal_loiter:
        per_uav = loiter_violation(
            window.buildings, window.area_m, xy[:, :, -1], heading[:, :, -1],
            np.array([u.altitude_m for u in window.uavs]),
            np.array([u.speed_min_mps for u in window.uavs]),
            np.array([u.heading_change_max_rad for u in window.uavs]), window.dt_s,
            window.arc_margin_m)
        loiter = per_uav.max(axis=1)
    out["terminal loiter circle"] = loiter
    return out


def _rollout(window: Window, c: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    x0 = np.array([u.xy_m for u in window.uavs])[None]
    th0 = np.array([u.heading_rad for u in window.uavs])[None]
    return rollout_arrays(x0, th0, c[..., 0], c[..., 1], window.dt_s)


def evaluate(window: Window, controls: ArrayLike) -> Evaluation:
    """Evaluate plans ``(U, H, 2)`` or a batch ``(B, U, H, 2)`` (the result always has a batch axis).

    See the module docstring for the equations and the integration rule.

    Examples
    --------
    Fly straight at the current speed, and the same with a hard left turn, in one batch:

    >>> import numpy as np
    >>> from minlp_track import default_scenario
    >>> from minlp_track.simulation import LoopOptions, synthetic_window
    >>> from minlp_track.objective import evaluate, no_information_objective
    >>> w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=3))
    >>> u = w.uavs[0]
    >>> straight = np.array([[[u.speed_mps, 0.0]] * 3])
    >>> left = np.array([[[u.speed_mps, u.heading_change_max_rad]] * 3])
    >>> ev = evaluate(w, np.stack([straight, left]))
    >>> ev.objective.shape, ev.xy.shape, ev.feasible.shape
    ((2,), (2, 1, 4, 2), (2,))
    >>> bool(np.all(ev.objective <= no_information_objective(w)))
    True
    """
    c, _ = _as_batch(window, controls)
    xy, heading = _rollout(window, c)
    psi, info = sight_and_fused_information(window, xy)
    cov = propagate(window, info)
    obj, det = objective_from_cov(window, cov)
    return Evaluation(obj, _violations(window, c, xy, heading), xy, heading, psi, det, cov)


def objective_values(window: Window, controls: ArrayLike) -> NDArray[np.float64]:
    """Objective (1) ``(B,)`` alone — :func:`evaluate` without the constraint checks, for callers
    that screen many plans and check only the promising ones."""
    c, _ = _as_batch(window, controls)
    xy, _ = _rollout(window, c)
    return objective_from_cov(window, propagate(window, sight_and_fused_information(window, xy)[1]))[0]
