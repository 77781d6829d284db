r"""The compiled evaluator of a planning window: objective (1) and every constraint's violation for
a batch of plans, each plan in one pass without temporaries. The equations, the integration rule
and the violations' units are those of :mod:`minlp_track.problem.objective` (which wraps these kernels
and is the package's one evaluator); :class:`EvalData` and :class:`ConstraintData` are the window
flattened into the arrays they read.

Each kernel has a discrete entry (``evaluate_plans``, ``objective_values``,
``evaluate_with_violations``) and a continuous one (the same names with ``_continuous``): numba
compiles every function a kernel's source reaches, whichever branch runs, so one kernel for both
rules made every process compile the continuous rule's Riccati flow. The entries share one body
each, compiled per rule: the continuous rule's scratch (:class:`SampleScratch`) is ``None`` in the
discrete entries, and numba drops a branch on ``samples is None`` when ``samples`` is an argument
typed None, so the discrete compilation never reaches :func:`sample_positions` or
:func:`~minlp_track.kernels.kalman.propagate_continuous`. The caller picks the entry by the
window's rule (:class:`minlp_track.problem.objective.WindowArrays`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit
from .dynamics import arc_offset, loiter_one, rollout_row
from .geometry import pair_blocked
from .kalman import objective_one, propagate_continuous, propagate_one
from .sensing import covariance_entries

N_CONSTRAINTS = 8  # the order of minlp_track.problem.objective.CONSTRAINTS


@inline
def sight_information(xy: NDArray[np.float64], alt: NDArray[np.float64], targets: NDArray[np.float64],
                      normal: NDArray[np.float64], offset: NDArray[np.float64],
                      plucker: NDArray[np.float64], start: NDArray[np.int64], box: NDArray[np.float64],
                      segment: bool, comm_r2: float, range_max: NDArray[np.float64],
                      radar: NDArray[np.float64], psi: NDArray[np.bool_], info: NDArray[np.float64]) -> None:
    """ψ ``(U, H, J)`` and fused information ``info (H, J, 2, 2)`` of one plan's trajectories
    ``xy (U, H+1, 2)``: line of sight, contact with UAV 0 (3-D distance within ``comm_r2``, inf
    when not limited) and radar range; then :math:`S_{jk} = \\sum_u \\psi_{ujk} R_{ujk}^{-1}`."""
    n_u, n_h, n_j = psi.shape
    info[:] = 0.0
    for u in range(n_u):
        z = alt[u]
        dz_c = z - alt[0]
        for k in range(n_h):
            x, y = xy[u, k + 1, 0], xy[u, k + 1, 1]
            gx, gy = x - xy[0, k + 1, 0], y - xy[0, k + 1, 1]
            talk = gx * gx + gy * gy + dz_c * dz_c <= comm_r2
            for j in range(n_j):
                tx, ty, tz = targets[k, j, 0], targets[k, j, 1], targets[k, j, 2]
                dx, dy, dz = tx - x, ty - y, tz - z
                ok = talk and math.sqrt(dx * dx + dy * dy + dz * dz) <= range_max[u]
                if ok:
                    ok = not pair_blocked(x, y, z, tx, ty, tz, normal, offset, plucker, start, box,
                                          segment)
                psi[u, k, j] = ok
                if ok:
                    add_information(info, k, j, dx, dy, dz, radar, u)


@inline
def add_information(info: NDArray[np.float64], k: int, j: int, dx: float, dy: float, dz: float,
                    radar: NDArray[np.float64], u: int) -> None:
    """``info[k, j] += R⁻¹``: the information of UAV u's measurement of a target at offset ``(dx,
    dy, dz)`` (target minus UAV), R the converted covariance of
    :func:`minlp_track.world.sensing.covariance_entries` with the constants ``radar[u, :4]``
    (:func:`minlp_track.world.sensing.radar_constants`)."""
    rxx, rxy, ryy = covariance_entries(dx, dy, dz, radar[u, 0], radar[u, 1], radar[u, 2], radar[u, 3])
    det = rxx * ryy - rxy * rxy
    info[k, j, 0, 0] += ryy / det
    info[k, j, 0, 1] -= rxy / det
    info[k, j, 1, 0] -= rxy / det
    info[k, j, 1, 1] += rxx / det


class EvalData(NamedTuple):
    """What the objective of a window's plans depends on (built by
    :class:`minlp_track.problem.objective.WindowArrays`)."""

    dt: float
    segment: bool  # the line-of-sight test of segments (else of infinite lines)
    xy0: NDArray[np.float64]  # (U, 2) starts
    th0: NDArray[np.float64]  # (U,) headings
    alt: NDArray[np.float64]  # (U,) altitudes
    targets: NDArray[np.float64]  # (H, J, 3) predicted positions at steps 1..H
    normal: NDArray[np.float64]  # faces of the buildings grown by the line-of-sight margin
    offset: NDArray[np.float64]
    plucker: NDArray[np.float64]
    start: NDArray[np.int64]  # their buildings' faces and bounding boxes
    box: NDArray[np.float64]
    comm_r2: float  # squared comms radius of UAV 0 (inf: not limited)
    range_max: NDArray[np.float64]  # (U,), inf without a range limit
    radar: NDArray[np.float64]  # (U, 4): sensing.radar_constants
    p0: NDArray[np.float64]  # (J, 4, 4) track covariances at the start
    phi: NDArray[np.float64]
    qd: NDArray[np.float64]
    gamma: NDArray[np.float64]  # (J, H) importance weights
    full: bool  # |Sigma| of the full state (else of the position block)
    continuous: bool  # the Kalman-Bucy rule (else the discrete one)
    n_sub: int  # its sub-intervals per step
    sample_targets: NDArray[np.float64]  # (H n, J, 3) predicted positions at its measurement times
    q: float  # process noise spectral density
    phi_h: NDArray[np.float64]  # the transition and process noise over one sub-interval
    qd_h: NDArray[np.float64]


class ConstraintData(NamedTuple):
    """What the violations of a window's plans depend on."""

    dt: float
    alt: NDArray[np.float64]  # (U,)
    limits: NDArray[np.float64]  # (U, 3): speed min, speed max, heading change max per step
    n_fixed: NDArray[np.int64]  # (U,): steps pinned
    fixed: NDArray[np.float64]  # (U, H, 2): their controls
    separation_m: float
    normal: NDArray[np.float64]  # faces of the buildings themselves
    offset: NDArray[np.float64]
    start: NDArray[np.int64]  # (n_buildings + 1,): faces of building h are start[h]:start[h+1]
    arc_n: int  # chords per step of the arc check (0: off)
    arc_normal: NDArray[np.float64]  # faces of the buildings grown by the arc margin
    arc_offset: NDArray[np.float64]
    arc_plucker: NDArray[np.float64]
    arc_box: NDArray[np.float64]
    area: NDArray[np.float64]  # (2, 2)
    has_area: bool
    loiter: bool
    tall: NDArray[np.bool_]  # (U, n_buildings): what the loiter circle must clear
    v: NDArray[np.float64]  # packed footprints grown by the arc margin
    e: NDArray[np.float64]
    len2: NDArray[np.float64]
    nrm: NDArray[np.float64]
    off: NDArray[np.float64]


@inline
def objective_plan(controls: NDArray[np.float64], d: EvalData, xy: NDArray[np.float64],
                   th: NDArray[np.float64], psi: NDArray[np.bool_], det: NDArray[np.float64],
                   cov: NDArray[np.float64], info: NDArray[np.float64], p: NDArray[np.float64],
                   tmp: NDArray[np.float64], s: SampleScratch | None) -> float:
    """Objective (1) of one plan ``controls (U, H, 2)``, filling its trajectory, ψ, determinants
    and covariances (``info``, ``p``, ``tmp``, ``s``: scratch). ψ is the sight at the steps' ends
    under either rule; the continuous rule (``s`` not None) also reads the sub-intervals'
    (``s.spsi``). With ``s`` None (the discrete rule) numba compiles the discrete branch alone
    (module docstring)."""
    for u in range(controls.shape[0]):
        rollout_row(d.xy0[u, 0], d.xy0[u, 1], d.th0[u], controls[u, :, 0], controls[u, :, 1], d.dt,
                    xy[u], th[u])
    sight_information(xy, d.alt, d.targets, d.normal, d.offset, d.plucker, d.start, d.box, d.segment,
                      d.comm_r2, d.range_max, d.radar, psi, info)
    if s is None:
        propagate_one(d.p0, d.phi, d.qd, info, cov, p, tmp)
    else:
        sample_positions(controls, xy, th, d.dt, d.n_sub, s.sxy)
        sight_information(s.sxy, d.alt, d.sample_targets, d.normal, d.offset, d.plucker, d.start, d.box,
                          d.segment, d.comm_r2, d.range_max, d.radar, s.spsi, s.sinfo)
        propagate_continuous(d.p0, d.q, d.dt, d.n_sub, d.phi_h, d.qd_h, s.sinfo, cov, p, s.work)
    return objective_one(cov, d.gamma, d.dt, d.full, det)


@inline
def sample_positions(controls: NDArray[np.float64], xy: NDArray[np.float64], th: NDArray[np.float64],
                     dt: float, n_sub: int, out: NDArray[np.float64]) -> None:
    """Positions ``out (U, H n + 1, 2)`` of the continuous rule's measurement times: index
    ``k n + i + 1`` is the end of sub-interval i of step k, on step k's exact arc (the last one of
    each step is the step's end, ``xy[:, k + 1]`` itself); index 0 the start."""
    n_u, n_h = controls.shape[0], controls.shape[1]
    for u in range(n_u):
        out[u, 0, 0], out[u, 0, 1] = xy[u, 0, 0], xy[u, 0, 1]
        for k in range(n_h):
            for i in range(n_sub - 1):
                ox, oy = arc_offset(th[u, k], controls[u, k, 0], controls[u, k, 1], dt, (i + 1) / n_sub)
                out[u, k * n_sub + i + 1, 0] = xy[u, k, 0] + ox
                out[u, k * n_sub + i + 1, 1] = xy[u, k, 1] + oy
            out[u, (k + 1) * n_sub, 0], out[u, (k + 1) * n_sub, 1] = xy[u, k + 1, 0], xy[u, k + 1, 1]


class SampleScratch(NamedTuple):
    """The continuous rule's scratch: positions, sight and information at its measurement times,
    and the Riccati flow's."""

    sxy: NDArray[np.float64]
    spsi: NDArray[np.bool_]
    sinfo: NDArray[np.float64]
    work: NDArray[np.float64]


@inline
def sample_scratch(n_u: int, n_h: int, n_j: int, d: EvalData) -> SampleScratch:
    """The continuous rule's scratch for ``d.n_sub`` sub-intervals per step."""
    n_s = n_h * d.n_sub
    return SampleScratch(np.empty((n_u, n_s + 1, 2)), np.empty((n_u, n_s, n_j), dtype=np.bool_),
                         np.empty((n_s, n_j, 2, 2)), np.empty((6, 8, 8)))


class Scratch(NamedTuple):
    """One batch's outputs and a plan's scratch (:func:`scratch`)."""

    xy: NDArray[np.float64]
    th: NDArray[np.float64]
    psi: NDArray[np.bool_]
    det: NDArray[np.float64]
    cov: NDArray[np.float64]
    info: NDArray[np.float64]
    p: NDArray[np.float64]
    tmp: NDArray[np.float64]
    samples: SampleScratch | None  # None under the discrete rule


@inline
def scratch(n_b: int, n_u: int, n_h: int, n_j: int, keep: bool, samples: SampleScratch | None) -> Scratch:
    """Outputs for ``n_b`` plans (covariances for one only unless ``keep``) and scratch, with the
    continuous rule's ``samples`` (None: the discrete rule)."""
    return Scratch(np.empty((n_b, n_u, n_h + 1, 2)), np.empty((n_b, n_u, n_h + 1)),
                    np.empty((n_b, n_u, n_h, n_j), dtype=np.bool_), np.empty((n_b, n_h, n_j)),
                    np.empty((n_b if keep else 1, n_h, n_j, 4, 4)), np.empty((n_h, n_j, 2, 2)),
                    np.empty((4, 4)), np.empty((4, 4)), samples)


@inline
def _evaluate_plans(controls: NDArray[np.float64], d: EvalData, keep: bool,
                    samples: SampleScratch | None) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64]]:
    """The body of :func:`evaluate_plans` and :func:`evaluate_plans_continuous`."""
    n_b, n_u, n_h = controls.shape[0], controls.shape[1], controls.shape[2]
    s = scratch(n_b, n_u, n_h, d.targets.shape[1], keep, samples)
    obj = np.empty(n_b)
    for b in range(n_b):
        obj[b] = objective_plan(controls[b], d, s.xy[b], s.th[b], s.psi[b], s.det[b],
                                s.cov[b if keep else 0], s.info, s.p, s.tmp, s.samples)
    return obj, s.xy, s.th, s.psi, s.det, s.cov


@jit
def evaluate_plans(controls: NDArray[np.float64], d: EvalData, keep: bool) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64]]:
    """Objective (1) of plans ``controls (B, U, H, 2)`` under the discrete rule, with the
    trajectories ``(B, U, H+1, 2)``, headings ``(B, U, H+1)``, ψ ``(B, U, H, J)``, determinants
    ``(B, H, J)`` and covariances ``(B, H, J, 4, 4)`` — the last only with ``keep`` (else one
    plan's, overwritten)."""
    return _evaluate_plans(controls, d, keep, None)


@jit
def evaluate_plans_continuous(controls: NDArray[np.float64], d: EvalData, keep: bool) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64]]:
    """:func:`evaluate_plans` under the continuous rule."""
    return _evaluate_plans(controls, d, keep,
                           sample_scratch(controls.shape[1], controls.shape[2], d.targets.shape[1], d))


@inline
def _objective_values(controls: NDArray[np.float64], d: EvalData,
                      samples: SampleScratch | None) -> NDArray[np.float64]:
    """The body of :func:`objective_values` and :func:`objective_values_continuous`."""
    n_b, n_u, n_h = controls.shape[0], controls.shape[1], controls.shape[2]
    s = scratch(1, n_u, n_h, d.targets.shape[1], False, samples)
    obj = np.empty(n_b)
    for b in range(n_b):
        obj[b] = objective_plan(controls[b], d, s.xy[0], s.th[0], s.psi[0], s.det[0], s.cov[0], s.info,
                                s.p, s.tmp, s.samples)
    return obj


@jit
def objective_values(controls: NDArray[np.float64], d: EvalData) -> NDArray[np.float64]:
    """Objective (1) ``(B,)`` of plans ``controls (B, U, H, 2)`` alone, under the discrete rule."""
    return _objective_values(controls, d, None)


@jit
def objective_values_continuous(controls: NDArray[np.float64], d: EvalData) -> NDArray[np.float64]:
    """:func:`objective_values` under the continuous rule."""
    return _objective_values(controls, d,
                             sample_scratch(controls.shape[1], controls.shape[2], d.targets.shape[1], d))


@inline
def _evaluate_with_violations(controls: NDArray[np.float64], d: EvalData, c: ConstraintData,
                              samples: SampleScratch | None) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The body of :func:`evaluate_with_violations` and its continuous entry."""
    n_b, n_u, n_h = controls.shape[0], controls.shape[1], controls.shape[2]
    s = scratch(n_b, n_u, n_h, d.targets.shape[1], True, samples)
    obj = np.empty(n_b)
    viol = np.empty((n_b, N_CONSTRAINTS))
    for b in range(n_b):
        obj[b] = objective_plan(controls[b], d, s.xy[b], s.th[b], s.psi[b], s.det[b], s.cov[b],
                                s.info, s.p, s.tmp, s.samples)
        violations_plan(controls[b], s.xy[b], s.th[b], c, viol[b])
    return obj, s.xy, s.th, s.psi, s.det, s.cov, viol


@jit
def evaluate_with_violations(controls: NDArray[np.float64], d: EvalData, c: ConstraintData) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """:func:`evaluate_plans` (covariances kept) and the ``(B, 8)`` violations, in one call, under
    the discrete rule."""
    return _evaluate_with_violations(controls, d, c, None)


@jit
def evaluate_with_violations_continuous(controls: NDArray[np.float64], d: EvalData,
                                        c: ConstraintData) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """:func:`evaluate_with_violations` under the continuous rule."""
    return _evaluate_with_violations(controls, d, c,
                                     sample_scratch(controls.shape[1], controls.shape[2], d.targets.shape[1],
                                                    d))


@inline
def _depth(x: float, y: float, z: float, normal: NDArray[np.float64], offset: NDArray[np.float64],
           start: NDArray[np.int64]) -> float:
    """Deepest penetration of a point into a building (faces of building h: ``start[h]:start[h+1]``)."""
    worst = 0.0
    for h in range(start.shape[0] - 1):
        outer = -math.inf
        for f in range(start[h], start[h + 1]):
            outer = max(outer, x * normal[f, 0] + y * normal[f, 1] + z * normal[f, 2] + offset[f])
        worst = max(worst, -outer)
    return worst


@inline
def _arc_crossings(x: float, y: float, z: float, th: float, s: float, d: float, dt: float, n: int,
                   normal: NDArray[np.float64], offset: NDArray[np.float64],
                   plucker: NDArray[np.float64], start: NDArray[np.int64],
                   box: NDArray[np.float64]) -> int:
    """How many of the ``n`` chords of the polyline through one step's arc cross a (grown) face."""
    count = 0
    px, py = x, y
    for i in range(1, n + 1):
        ox, oy = arc_offset(th, s, d, dt, i / n)
        qx, qy = x + ox, y + oy
        if pair_blocked(px, py, z, qx, qy, z, normal, offset, plucker, start, box, True):
            count += 1
        px, py = qx, qy
    return count


@inline
def violations_plan(controls: NDArray[np.float64], xy: NDArray[np.float64], th: NDArray[np.float64],
                    c: ConstraintData, out: NDArray[np.float64]) -> None:
    """The 8 violations ``out`` of one plan ``controls (U, H, 2)`` with its trajectory ``xy, th``,
    in the order of :data:`minlp_track.problem.objective.CONSTRAINTS` (units in its module docstring)."""
    n_u, n_h = controls.shape[0], controls.shape[1]
    turn_v = speed_v = fixed_v = sep_v = depth_v = arcs_v = area_v = loiter_v = 0.0
    for u in range(n_u):
        for k in range(n_h):
            s, d = controls[u, k, 0], controls[u, k, 1]
            turn_v = max(turn_v, abs(d) - c.limits[u, 2])
            speed_v = max(speed_v, c.limits[u, 0] - s, s - c.limits[u, 1])
            if k < c.n_fixed[u]:
                fixed_v = max(fixed_v, abs(s - c.fixed[u, k, 0]), abs(d - c.fixed[u, k, 1]))
            x, y = xy[u, k + 1, 0], xy[u, k + 1, 1]
            for w in range(u + 1, n_u):
                gx, gy = x - xy[w, k + 1, 0], y - xy[w, k + 1, 1]
                sep_v = max(sep_v, c.separation_m - math.sqrt(gx * gx + gy * gy))
            depth_v = max(depth_v, _depth(x, y, c.alt[u], c.normal, c.offset, c.start))
            if c.arc_n > 0:
                arcs_v += _arc_crossings(xy[u, k, 0], xy[u, k, 1], c.alt[u], th[u, k], s, d, c.dt,
                                         c.arc_n, c.arc_normal, c.arc_offset, c.arc_plucker, c.start,
                                         c.arc_box)
            if c.has_area:
                area_v = max(area_v, c.area[0, 0] - x, x - c.area[1, 0], c.area[0, 1] - y,
                             y - c.area[1, 1])
        if c.loiter:
            left, right = loiter_one(xy[u, n_h, 0], xy[u, n_h, 1], th[u, n_h], c.limits[u, 0],
                                     c.limits[u, 2], c.dt, c.tall[u], c.v, c.e, c.len2, c.nrm, c.off,
                                     c.area, c.has_area)
            loiter_v = max(loiter_v, min(left, right))
    out[0], out[1], out[2], out[3] = turn_v, speed_v, fixed_v, sep_v
    out[4], out[5], out[6], out[7] = depth_v, arcs_v, area_v, loiter_v


@jit
def sight_information_batch(xy: NDArray[np.float64], d: EvalData) -> tuple[
        NDArray[np.bool_], NDArray[np.float64]]:
    """:func:`sight_information` for trajectories ``xy (B, U, H+1, 2)``: ψ ``(B, U, H, J)`` and
    information ``(B, H, J, 2, 2)``."""
    n_b, n_u, n_h = xy.shape[0], xy.shape[1], xy.shape[2] - 1
    n_j = d.targets.shape[1]
    psi = np.empty((n_b, n_u, n_h, n_j), dtype=np.bool_)
    info = np.empty((n_b, n_h, n_j, 2, 2))
    for b in range(n_b):
        sight_information(xy[b], d.alt, d.targets, d.normal, d.offset, d.plucker, d.start, d.box,
                          d.segment, d.comm_r2, d.range_max, d.radar, psi[b], info[b])
    return psi, info
