r"""The numeric evaluator of a planning window: objective (1) and every constraint's violation.

This is the single source of truth for a window. The heuristic optimises it; every exact
formulation must reproduce its objective at fixed controls; every plan any method returns is
re-checked by it before it is reported.

For a batch of plans ``controls (B, U, H, 2)`` (see :mod:`minlp_track.problem.window`):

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
   (:func:`minlp_track.world.sensing.expected_ground_covariance`). Computed in the Woodbury form
   :math:`\Sigma^+ = \Sigma^- - \Sigma^- H^\top (I + S H\Sigma^- H^\top)^{-1} S H \Sigma^-`, valid
   for singular :math:`S` (no line of sight). This is also what the simulator's filters do.
   Or, with ``window.integration == "kalman-bucy"``, the paper's continuous rule: over each of
   the ``n = window.integration_subintervals`` equal sub-intervals of a step, the Riccati
   equation (13)–(14),

   .. math:: \dot\Sigma = F\Sigma + \Sigma F^\top + \bar Q - \Sigma H^\top \bar S H \Sigma,
             \qquad \bar S = S / \Delta t,

   is solved exactly (Hamiltonian exponential,
   :func:`minlp_track.kernels.kalman.riccati_flow`), with :math:`S` the fused information (10)
   of the measurements at the sub-interval's end — UAVs on their exact arcs, targets on their
   predicted lines, sight, contact and range tested there — held as a rate over the
   sub-interval: a radar measuring once per step with covariance :math:`R` is the spectral
   density :math:`\bar R = R\,\Delta t`. Without information this is the discrete rule's
   prediction; as :math:`\Delta t \to 0` the discrete rule converges to it (first order), and as
   ``n`` grows it converges to the equation with the continuously varying geometry (first order:
   the rate is held from the sub-interval's end). ψ reported is the sight at the steps' ends.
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

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..estimation.tracking import cv_discrete
from ..kernels import kalman as kkal
from ..kernels import window as kwin
from ..kernels._jit import entry_point
from ..world.dynamics import grown_buildings
from ..world.geometry import building_faces, packed_footprints
from ..world.sensing import radar_constants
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
    c = np.ascontiguousarray(controls, dtype=float)
    if not c.flags.writeable:  # the kernels are compiled for writeable arrays
        c = c.copy()
    single = c.ndim == 3
    if single:
        c = c[None]
    want = (window.n_uavs, window.horizon_steps, 2)
    if c.ndim != 4 or c.shape[1:] != want:
        raise ValueError(f"controls shape {np.shape(controls)}: expected {want} or (B, *{want})")
    return c, single


@dataclass(frozen=True, eq=False)
class WindowArrays:
    """A window flattened into the contiguous arrays the compiled evaluator reads
    (:mod:`minlp_track.kernels.window`): what the objective depends on (``ev``) and what the
    constraints depend on (``cons``). Built once per window (:meth:`of`, cached while the window
    lives)."""

    ev: kwin.EvalData
    cons: kwin.ConstraintData
    # the window's rule's entries (those named ``*_continuous`` under the continuous rule), types resolved
    objective_kernel: Callable[..., Any]  # evaluate_plans(controls, ev, keep)
    full_kernel: Callable[..., Any]  # evaluate_with_violations(controls, ev, cons)
    values_kernel: Callable[..., Any]  # objective_values(controls, ev)

    @classmethod
    def of(cls, window: Window) -> WindowArrays:
        cached = _ARRAYS.get(window)
        if cached is None:
            ev, cons = _eval_data(window), _constraint_data(window)
            c = np.empty((0, window.n_uavs, window.horizon_steps, 2))  # the type of every batch
            # the kernels of the window's rule: a discrete run never compiles the continuous ones
            kernels = ((kwin.evaluate_plans_continuous, kwin.evaluate_with_violations_continuous,
                        kwin.objective_values_continuous) if window.continuous else
                       (kwin.evaluate_plans, kwin.evaluate_with_violations, kwin.objective_values))
            plans, full, values = kernels
            cached = _ARRAYS[window] = cls(ev, cons, entry_point(plans, c, ev, True),
                                           entry_point(full, c, ev, cons), entry_point(values, c, ev))
        return cached

    def evaluate(self, controls: NDArray[np.float64], keep: bool) -> tuple[
            NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
            NDArray[np.float64], NDArray[np.float64]]:
        """:func:`minlp_track.kernels.window.evaluate_plans` on ``controls (B, U, H, 2)``
        (C-contiguous, writeable float64, as :func:`_as_batch` makes them)."""
        return self.objective_kernel(controls, self.ev, keep)  # type: ignore[no-any-return]


def _eval_data(w: Window) -> kwin.EvalData:
    uavs = w.uavs
    phi, qd = w.transition
    phi_h, qd_h = cv_discrete(w.dt_s / w.integration_subintervals, w.process_noise_psd)
    sight = building_faces(w.buildings, w.los_margin_m)
    c = np.ascontiguousarray
    return kwin.EvalData(
        dt=float(w.dt_s), segment=w.los_mode == "segment",
        xy0=c(np.array([u.xy_m for u in uavs], dtype=float)),
        th0=np.array([u.heading_rad for u in uavs], dtype=float),
        alt=np.array([u.altitude_m for u in uavs], dtype=float),
        targets=c(np.swapaxes(w.predicted_xyz[:, 1:], 0, 1)),
        normal=sight.normal, offset=sight.offset, plucker=sight.plucker, start=sight.start,
        box=sight.box,
        comm_r2=uavs[0].comm_radius_m ** 2 if w.comm_limited and w.n_uavs > 1 else math.inf,
        range_max=np.array([math.inf if u.radar.range_max_m is None else u.radar.range_max_m
                            for u in uavs], dtype=float),
        radar=np.array([radar_constants(u.radar) for u in uavs], dtype=float).reshape(-1, 4),
        p0=c(w.track_cov, dtype=float), phi=c(phi, dtype=float), qd=c(qd, dtype=float),
        gamma=c(w.gamma, dtype=float), full=w.determinant == "full",
        continuous=w.continuous, n_sub=int(w.integration_subintervals),
        sample_targets=c(np.swapaxes(w.sample_xyz, 0, 1)), q=float(w.process_noise_psd),
        phi_h=c(phi_h, dtype=float), qd_h=c(qd_h, dtype=float))


def _constraint_data(w: Window) -> kwin.ConstraintData:
    uavs = w.uavs
    faces = building_faces(w.buildings)
    arc = building_faces(w.buildings, w.arc_margin_m)
    fixed = np.zeros((w.n_uavs, w.horizon_steps, 2))
    for a, u in enumerate(uavs):
        if u.fixed_controls:
            fixed[a, :len(u.fixed_controls)] = np.asarray(u.fixed_controls, dtype=float)
    alt = np.array([u.altitude_m for u in uavs], dtype=float)
    heights = np.array([b.height_m for b in w.buildings], dtype=float)
    v, e, len2, nrm, off = packed_footprints(grown_buildings(w.buildings, float(w.arc_margin_m)))
    return kwin.ConstraintData(
        dt=float(w.dt_s), alt=alt,
        limits=np.array([[u.speed_min_mps, u.speed_max_mps, u.heading_change_max_rad] for u in uavs],
                        dtype=float),
        n_fixed=np.array([len(u.fixed_controls) for u in uavs], dtype=np.int64), fixed=fixed,
        separation_m=float(w.separation_min_m), normal=faces.normal, offset=faces.offset,
        start=faces.start,
        arc_n=int(w.arc_substeps) if w.buildings else 0,
        arc_normal=arc.normal, arc_offset=arc.offset, arc_plucker=arc.plucker, arc_box=arc.box,
        area=np.zeros((2, 2)) if w.area_m is None else np.array(w.area_m, dtype=float),
        has_area=w.area_m is not None, loiter=bool(w.terminal_loiter),
        tall=np.ascontiguousarray(heights[None, :] > alt[:, None] - w.arc_margin_m),
        v=v, e=e, len2=len2, nrm=nrm, off=off)


_ARRAYS: weakref.WeakKeyDictionary[Window, WindowArrays] = weakref.WeakKeyDictionary()


def propagate(window: Window, info: NDArray[np.float64]) -> NDArray[np.float64]:
    r"""Posterior covariances ``(B, H, J, 4, 4)`` given fused measurement information
    ``info (B, n_samples, J, 2, 2)`` (:math:`S` of the measurements at each of the window's
    measurement times, :attr:`~minlp_track.problem.window.Window.n_samples`; zeros where nothing is
    measured), under the window's integration rule (point 3 of the module docstring).

    Discrete: per step :math:`\Sigma^- = \Phi\Sigma\Phi^\top + Q_d`, then
    :math:`\Sigma^+ = \Sigma^- - \Sigma^- H^\top G H \Sigma^-` with
    :math:`G = (I + S A)^{-1} S` and :math:`A` the position block of :math:`\Sigma^-` (the
    Woodbury form, valid for singular S). Continuous: the Riccati flow over each sub-interval with
    the rate :math:`S/\Delta t`. Compiled (:func:`minlp_track.kernels.kalman.propagate_batch`,
    :func:`~minlp_track.kernels.kalman.propagate_continuous_batch`).
    """
    d = WindowArrays.of(window).ev
    want = (window.n_samples, window.n_targets, 2, 2)
    if np.ndim(info) != 5 or np.shape(info)[1:] != want:
        raise ValueError(f"info shape {np.shape(info)}: expected (B, *{want}) (the window's measurement "
                         "times)")
    x = np.ascontiguousarray(info, dtype=float)
    if window.continuous:
        return kkal.propagate_continuous_batch(d.p0, d.q, d.dt, d.n_sub, d.phi_h, d.qd_h, x)
    return kkal.propagate_batch(d.p0, d.phi, d.qd, x)


def objective_from_cov(window: Window, cov: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Objective (1) ``(B,)`` and determinants ``(B, H, J)`` from posterior covariances."""
    d = WindowArrays.of(window).ev
    return kkal.objective_batch(np.ascontiguousarray(cov, dtype=float), d.gamma, d.dt, d.full)


def no_information_objective(window: Window) -> float:
    """Objective (1) if nothing were measured: an upper bound on every plan's objective, because
    information only shrinks covariances (Loewner order) and γ does not depend on the plan."""
    zero = np.zeros((1, window.n_samples, window.n_targets, 2, 2))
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
        :math:`S_{jk} = \sum_u \psi_{ujk} R_{ujk}^{-1}` (1/m²), with :math:`R_{ujk}` the converted
        covariance of :func:`minlp_track.world.sensing.covariance_entries` (compiled into the kernel).
        (Not :func:`minlp_track.estimation.tracking.measurement_information`, the
        :math:`H^\top\bar R^{-1}H` of one covariance.)
    """
    return kwin.sight_information_batch(np.ascontiguousarray(xy, dtype=float), WindowArrays.of(window).ev)


def evaluate(window: Window, controls: ArrayLike) -> Evaluation:
    """Evaluate plans ``(U, H, 2)`` or a batch ``(B, U, H, 2)`` (the result always has a batch axis).

    See the module docstring for the equations and the integration rule; the work is done by the
    compiled kernels of :mod:`minlp_track.kernels.window`, one pass per plan.

    Examples
    --------
    Fly straight at the current speed, and the same with a hard left turn, in one batch:

    >>> import numpy as np
    >>> from minlp_track import default_scenario
    >>> from minlp_track.examples import synthetic_window
    >>> from minlp_track.loop.simulation import LoopOptions
    >>> from minlp_track.problem.objective import evaluate, no_information_objective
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
    arr = WindowArrays.of(window)
    obj, xy, heading, psi, det, cov, v = arr.full_kernel(c, arr.ev, arr.cons)
    return Evaluation(obj, dict(zip(CONSTRAINTS, v.T, strict=True)), xy, heading, psi, det, cov)


def objective_values(window: Window, controls: ArrayLike) -> NDArray[np.float64]:
    """Objective (1) ``(B,)`` alone — :func:`evaluate` without the constraint checks, for callers
    that screen many plans and check only the promising ones."""
    c, _ = _as_batch(window, controls)
    arr = WindowArrays.of(window)
    return arr.values_kernel(c, arr.ev)  # type: ignore[no-any-return]
