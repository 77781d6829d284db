r"""The decomposition ("hull") bound: one small certified problem per UAV instead of one joint one.

Objective (1) is convex in the fused information and the fused information is a sum over UAVs.
So a tangent plane of the objective, with sight and contact relaxed to what each UAV's own
position allows, splits the joint problem over :math:`2UH` controls into U problems over
:math:`2H` controls each; iterating the plane's point by Frank–Wolfe tightens the bound towards
the convex-hull bound of the relaxed problem.

Notation
--------
A plan is :math:`u = (u_0, \dots, u_{U-1})`, :math:`u_a` UAV a's speeds and heading changes, in
its control box :math:`B_a` ((5)–(6), committed steps pinned); UAV 0 is the owner, the UAV whose
window it is. :math:`p_{ak}(u_a)` is UAV a's position at step k (the exact arc, (2)–(4)),
:math:`t_{jk}` target j's predicted position then. The fused information (10) at step k is
:math:`S_{jk}(u) = \sum_a \psi_{akj}(u)\,R^{-1}_{akj}(p_{ak}(u_a))` with ψ ∈ {0, 1} of
(15)–(25) and the neighbourhood :math:`N_i(t)`, and :math:`F(S)` objective (1) under the discrete
rule (:mod:`minlp_track.problem.objective`), defined on every sequence :math:`S = (S_{jk})` of positive
semidefinite 2×2 blocks.

The bound
---------
1. *Tangent plane.* F is convex on the cone of sequences of positive semidefinite blocks
   (:mod:`minlp_track.kernels.tangent`, point 1: each posterior information is operator concave
   and increasing in S, each determinant a convex decreasing function of it) and decreasing in
   the Loewner order of each block. So for any reference :math:`S^\circ` in the cone and
   :math:`W = -\partial F/\partial S(S^\circ)` (the adjoint recursion,
   :func:`minlp_track.kernels.tangent.adjoint_weights`), every plan satisfies
   :math:`F(S(u)) \ge F(S^\circ) - \langle W, S(u) - S^\circ\rangle`. Monotonicity makes each
   :math:`W_{jk} \succeq 0`: for every :math:`D \succeq 0`, :math:`F(S^\circ + tD)` does not
   increase in t, so :math:`\langle W_{jk}, D\rangle \ge 0`, which for all D is
   :math:`W_{jk} \succeq 0`.
2. *Sight and contact relaxed to "possible".* :math:`\psi_{akj}(u) = c_{ak}(u)\,\sigma_{akj}(p_{ak})`:
   the contact factor (the neighbour within the owner's comms radius at step k; 1 for the owner
   and without the comms limit) times UAV a's own factor — line of sight to :math:`t_{jk}` and
   radar range — a function of UAV a's position alone. Every term of
   :math:`\langle W, S(u)\rangle` is :math:`\psi\,\operatorname{tr}(W_{jk}R^{-1}_{akj})` with
   :math:`\operatorname{tr}(W_{jk}R^{-1}_{akj}) \ge 0` (the trace of a product of two positive
   semidefinite matrices), so replacing ψ by any :math:`\bar\psi \ge \psi` can only increase the
   sum: **this is where** :math:`W \succeq 0` **is needed** (with an indefinite W, seeing *more*
   could lower the sum, and relaxing sight would not be a relaxation). Take
   :math:`\bar\psi_{akj} = \bar c_{ak}(p_{ak})\,\sigma_{akj}(p_{ak})`, :math:`\bar c_{ak}(p) = 1`
   when p lies within the comms reach (:math:`\sqrt{C^2 - \Delta z^2}` in the ground plane) of the
   disc :math:`D_{0k}` that holds the owner's position at step k for every plan of its control
   box (point 1 of :mod:`minlp_track.exact.branch_bound`); :math:`c_{ak} \le \bar c_{ak}` because
   :math:`p_{0k}(u_0) \in D_{0k}`. The neighbour's contact — the one term of ψ that involves
   another UAV's controls — is thus a property of its own position. Then
   :math:`\langle W, S(u)\rangle \le \sum_a \Phi_a(u_a)`, :math:`\Phi_a(u_a) = \sum_{kj}
   \bar\psi_{akj}\langle W_{jk}, R^{-1}_{akj}(p_{ak}(u_a))\rangle`.
3. *Separation dropped.* A plan feasible for the window satisfies each UAV's own constraints —
   its box, (8)–(9) buildings and the arc check, the area, the terminal loiter rule — which
   involve that UAV's controls alone; separation (7) is the one constraint that couples UAVs
   (contact no longer does, after point 2). So the window's feasible plans lie in the product
   :math:`P_0 \times \dots \times P_{U-1}` of the sets :math:`P_a \subset B_a` of plans feasible
   for UAV a alone, and :math:`\max_{u\ \text{feasible}} \sum_a \Phi_a(u_a) \le \sum_a M_a` for
   any :math:`M_a \ge \max_{P_a}\Phi_a` (a maximum over a superset; this needs no sign of W).

Altogether every feasible plan has

.. math:: F(u) \ge L(S^\circ) = F(S^\circ) + \langle W, S^\circ\rangle - \sum_a M_a .

If some :math:`P_a` is empty (every box of UAV a proved infeasible), the window has no feasible
plan and :math:`L = +\infty`.

The per-UAV maxima, certified
-----------------------------
4. :math:`M_a` comes from a best-first branch and bound over :math:`B_a` maximising
   :math:`\Phi_a` (compiled: :func:`minlp_track.kernels.hull.uav_box_upper`). Over a box, with
   :math:`V_{ak}` the targets its step-k disc may see (possible contact with :math:`D_{0k}`:
   the least distance of the two discs; within range; not proved hidden by the shadow test of
   :mod:`minlp_track.exact.shadows`), :math:`\bar\psi_{akj} \le [j \in V_{ak}]`, so
   :math:`\Phi_a(u_a) \le \sum_k G_{ak}(p_{ak}(u_a))`, :math:`G_{ak}(p) = \sum_{j \in V_{ak}}
   \langle W_{jk}, R^{-1}(t_{jk} - p)\rangle`, which is bounded over the box by the smaller of the
   Taylor / centred form of :mod:`minlp_track.kernels.tangent` (points 2–4: the centre's value, a
   first-order part bounded in the controls with the chords' second derivatives, and the
   Hessian's eigenvalue bound over each disc) and the dominating matrices of point 3 of
   :mod:`minlp_track.exact.branch_bound` (:math:`R^{-1} \preceq \bar M` over the disc and
   :math:`W \succeq 0`, so :math:`G_{ak} \le \sum_j\langle W_{jk}, \bar M_{akj}\rangle`). A box
   that the UAV's own screens (point 5 there: buildings, area, loiter; separation is not one)
   prove to hold no plan of :math:`P_a` is dropped. The lower side: :math:`\Phi_a` at plans of
   the boxes (their centres, the previous iterate's maximiser, the start plan's controls) that the
   evaluator accepts for UAV a alone (the window with that UAV only). Boxes whose upper bound is
   not above the best such value are pruned, and
   :math:`M_a = \max(\text{best value}, \text{largest upper bound of an open box})` — the search
   stops when that is within the tolerance of the best value, or at its node limit: a per-UAV
   maximum cut short contributes its upper bound, still certified.

The reference, by Frank–Wolfe
-----------------------------
5. Any reference in the cone gives a valid bound, so the reference is chosen to make it
   tight: the best :math:`L` over references is the minimum of F over the convex hull of the
   relaxed information sets, :math:`\sum_a \operatorname{conv}\{\hat S_a(u_a) : u_a \in P_a\}`
   (:math:`\hat S_a` UAV a's relaxed information, :math:`\sum_k \bar\psi_{akj}R^{-1}_{akj}`),
   a Frank–Wolfe dual bound. The reference is kept as a point of :math:`\sum_a
   \operatorname{conv}(A_a)`, :math:`A_a` the relaxed information of UAV a's start plan (the
   heuristic's) and of each iterate's per-UAV maximiser; after each iterate's maxima it is moved
   to (nearly) the minimum of F there, by block pairwise Frank–Wolfe on the per-UAV weights (per
   UAV, weight moves from the active atom of least :math:`\langle W, \cdot\rangle` to the atom of
   largest, with an exact line search on F; a fully corrective variant, which does not
   zig-zag as plain Frank–Wolfe does). Every such point lies in the cone (a sum of convex
   combinations of positive semidefinite blocks), so point 1 holds at every iterate whatever the
   inner search achieves: its accuracy affects only how tight the next bound is. The bound
   reported is the best :math:`L(S^t)` over the iterates.
6. The combined plan :math:`(\hat u_0^t, \dots, \hat u_{U-1}^t)` of each iterate is a candidate
   plan for the window, re-checked by the evaluator on the whole window (separation and contact
   were relaxed: it may be infeasible; its objective is the evaluator's). The best feasible one
   is returned.

What is not covered: the bound is computed in floating point without directed rounding (as the
branch and bound's tangent bound: W is the analytic adjoint, a numerically indefinite W of
relative size 1e-12 is not projected); it is of the discrete integration rule only (a window with
the Kalman–Bucy rule is refused); and, as the branch and bound's, it bounds the plans inside the
control box (the evaluator's 1e-6 tolerance on (5)–(6) is not added to the box).
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass, replace
from itertools import count
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..kernels import box as kbox
from ..kernels import hull as khull
from ..problem.objective import CONSTRAINTS, FEASIBILITY_TOL, WindowArrays, evaluate
from ..problem.window import Window
from .box_context import BoxContext

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
LOITER_CONSTRAINT = CONSTRAINTS[7]  # "terminal loiter circle"
_FEASIBLE, _LOITER, _OTHER = 0, 1, 2  # why a box's centre plan can (not) be flown (_Best.offer)


@dataclass(frozen=True, eq=False)
class UavMaximum:
    """One UAV's certified maximum of its weighted information :math:`\\Phi_a` (point 4 of the
    module docstring) at one reference.

    Attributes
    ----------
    uav:
        The UAV's name.
    upper:
        :math:`M_a`, certified: no plan feasible for the UAV alone exceeds it (-inf: none exists).
    lower:
        :math:`\\Phi_a` at ``controls`` (-inf: no plan accepted for the UAV alone was found).
    nodes:
        Boxes branched.
    complete:
        Whether the search closed (``upper - lower`` within the tolerance) before its node limit.
    controls:
        ``(H, 2)`` the best plan found for the UAV alone (None: none).
    """

    uav: str
    upper: float
    lower: float
    nodes: int
    complete: bool
    controls: NDArray[np.float64] | None


@dataclass(frozen=True, eq=False)
class HullIterate:
    """One iterate of the reference: :math:`F(S^t)`, :math:`\\langle W, S^t\\rangle`, the bound
    :math:`L(S^t)` and the per-UAV maxima."""

    reference_objective: float
    linear_term: float
    bound: float
    maxima: tuple[UavMaximum, ...]


@dataclass(frozen=True, eq=False)
class HullBoundResult:
    """The decomposition bound of a window (:func:`hull_bound`).

    Attributes
    ----------
    bound:
        The certified lower bound on the objective of every feasible plan: the best
        :math:`L(S^t)` over the iterates (+inf: the window has no feasible plan).
    iterates:
        The Frank–Wolfe iterates, in order.
    best_iterate:
        The index of the iterate whose bound is reported.
    nodes:
        Boxes branched over all UAVs and iterates.
    plan:
        ``(U, H, 2)`` the best combined plan of per-UAV maximisers that the evaluator accepts on
        the whole window, else the best iterate's combined plan (None: a UAV had no plan).
    plan_feasible, plan_objective:
        The evaluator's verdict on ``plan`` (its objective on the whole window; nan without a
        plan).
    wall_s:
        Wall time.
    """

    bound: float
    iterates: tuple[HullIterate, ...]
    best_iterate: int
    nodes: int
    plan: NDArray[np.float64] | None
    plan_feasible: bool
    plan_objective: float
    wall_s: float

    @property
    def maxima(self) -> tuple[UavMaximum, ...]:
        """The per-UAV maxima at the best iterate."""
        return self.iterates[self.best_iterate].maxima if self.iterates else ()


class UavProblem:
    """UAV a's maximisation of :math:`\\Phi_a` over its control box (point 4 of the module
    docstring): the compiled box bound's arrays sliced to the UAV, the evaluator's line-of-sight
    arrays for its plans, and the window with that UAV alone for their feasibility."""

    def __init__(self, window: Window, ctx: BoxContext, a: int, owner_discs: tuple[Any, ...],
                 own_discs: tuple[Any, ...], batch: int, grid_levels: int,
                 grid_refinements: int = 32) -> None:
        self.a, self.batch = a, batch
        self.name = window.uavs[a].name
        lo, hi = (np.asarray(v, dtype=float) for v in window.control_bounds())
        self.lo0, self.hi0 = lo[a].copy(), hi[a].copy()
        self.n_h = window.horizon_steps
        self.dt = float(window.dt_s)
        c0, r0 = owner_discs
        sh = ctx.shadows
        row = [np.ascontiguousarray(x[a:a + 1]) for x in (ctx.inside_mask, ctx.inside_pad, ctx.loiter_mask,
                                                          ctx.loiter_limits)]
        screens = (*row, window.area_m is not None, ctx.area, FEASIBILITY_TOL, bool(window.terminal_loiter))
        contact = (bool(window.comm_limited) and a > 0, c0, r0, float(ctx.dz_uav2[a]), float(ctx.comm_r2))
        # the layout of minlp_track.kernels.hull's ``uav`` tuple
        self.uav = (a, self.dt, float(ctx.xy0[a, 0]), float(ctx.xy0[a, 1]), ctx.heading0[a:a + 1].copy(),
                    ctx.altitude[a:a + 1].copy(), ctx.targets, np.ascontiguousarray(ctx.radar[a:a + 1]),
                    float(ctx.range_max[a]), contact, (sh.start, sh.wedge, sh.front), sh.triangles, screens,
                    ctx.footprints)
        ev = WindowArrays.of(window).ev
        self.sight = (ev.normal, ev.offset, ev.plucker, ev.start, ev.box, ev.segment)
        self.point_targets = ev.targets
        self.alone = replace(window, uavs=(window.uavs[a],))
        self.split_weights = np.ascontiguousarray(ctx.weights[a].ravel())
        # per unit of width, how much a control widens the final state: the final disc's radius
        # (point 1 of branch_bound) and the loiter circle's centre (its radius / 2 per radian)
        u = window.uavs[a]
        step, rho = u.speed_max_mps * self.dt, u.speed_min_mps * self.dt / u.heading_change_max_rad
        final = np.zeros((self.n_h, 2))
        for i in range(self.n_h):
            final[i, 0] = 0.5 * self.dt
            final[i, 1] = step * (0.25 + 0.5 * (self.n_h - 1 - i)) + 0.5 * rho
        self.final_weights = final.ravel()
        # the quadtrees of the steps' terms (khull.grid_max): squares holding the UAV's root discs
        c, r = own_discs
        pad = 1e-9 * (1.0 + np.abs(c).max(axis=1)) + 1e-6 * r
        self.grid_origin = np.ascontiguousarray(c - (r + pad)[:, None])
        self.grid_side = np.ascontiguousarray(2.0 * (r + pad))
        self.grid_levels = grid_levels
        self.grid_refinements = grid_refinements
        self.grid: tuple[Any, ...] = ()
        self.grid_w: NDArray[np.float64] | None = None

    def _grid(self, w: NDArray[np.float64]) -> tuple[Any, ...]:
        """The quadtrees of the steps' terms at weights ``w`` (their squares' bounds are of one W:
        new ones for new weights)."""
        if self.grid_w is None or not np.array_equal(self.grid_w, w):
            cache, cells, bounds = khull.grid_tables(self.n_h, self.grid_levels, self.grid_refinements)
            self.grid = (self.grid_origin, self.grid_side, self.grid_levels, cache, cells, bounds,
                         self.grid_refinements)
            self.grid_w = w.copy()
        return self.grid

    def upper(self, lo: NDArray[np.float64], hi: NDArray[np.float64], w: NDArray[np.float64]) -> tuple[
            NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
        """Upper bounds, infeasibility and split scores ``(N, 2H)`` of boxes ``(N, H, 2)``."""
        n = len(lo)
        shape = (n, 1, self.n_h, 2)
        b_lo, b_hi = (np.ascontiguousarray(x.reshape(shape)) for x in (lo, hi))
        ub, infeasible, scores = khull.uav_box_upper(b_lo, b_hi, self.uav, w, self._grid(w))
        return ub, infeasible, scores.reshape(n, 2 * self.n_h)

    def values(self, plans: NDArray[np.float64], w: NDArray[np.float64]) -> tuple[
            NDArray[np.float64], NDArray[np.float64]]:
        """:math:`\\Phi_a` ``(B,)`` and the relaxed information ``(B, H, J, 2, 2)`` of plans ``(B, H, 2)``."""
        x = np.ascontiguousarray(plans, dtype=float)
        return khull.uav_values(x, self.uav, self.point_targets, self.sight, w)

    def step_values(self, k: int, points: NDArray[np.float64], w: NDArray[np.float64]) -> NDArray[np.float64]:
        """The step-k term of :math:`\\Phi_a` at positions ``(N, 2)``."""
        return khull.step_values(k, np.ascontiguousarray(points, dtype=float), self.uav, self.point_targets,
                                 self.sight, w)

    def step_bounds(self, k: int, discs: NDArray[np.float64], w: NDArray[np.float64]) -> NDArray[np.float64]:
        """The quadtree's bound of the step-k term over discs ``(N, 3)`` (centre, radius)."""
        return khull.step_bounds(k, np.ascontiguousarray(discs, dtype=float), self._grid(w), self.uav, w)

    def square_parts(self, k: int, squares: NDArray[np.float64],
                     w: NDArray[np.float64]) -> NDArray[np.float64]:
        """The Taylor and dominating-matrix bounds ``(N, 2)`` of the step-k term over squares
        ``(N, 3)`` (centre, half-side), the quadtree's bound of one square."""
        return khull.square_parts(k, np.ascontiguousarray(squares, dtype=float), self.uav, w)

    def maximise(self, w: NDArray[np.float64], node_limit: int, atol: float,
                 seeds: list[NDArray[np.float64]]) -> tuple[UavMaximum, NDArray[np.float64]]:
        """The certified maximum at weights ``w`` and the relaxed information ``(H, J, 2, 2)`` of
        its best plan (zeros without one)."""
        best = _Best(self, w)
        best.offer(np.array([np.clip(s, self.lo0, self.hi0) for s in seeds] + [0.5 * (self.lo0 + self.hi0)]))
        ub, infeasible, scores = self.upper(self.lo0[None], self.hi0[None], w)
        tick = count()
        heap: list[tuple[float, int, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]] = []
        if not infeasible[0] and ub[0] > best.value:
            heap.append((-float(ub[0]), next(tick), self.lo0, self.hi0,
                         self._priority(_FEASIBLE, self.lo0, self.hi0, scores[0])))
        nodes = 0
        while heap and nodes < node_limit and -heap[0][0] > best.value + atol:
            taken: list[tuple[float, int, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]] = []
            while heap and len(taken) < min(self.batch, node_limit - nodes):
                item = heapq.heappop(heap)
                if -item[0] > best.value:
                    taken.append(item)
            nodes += len(taken)
            if not taken:
                break
            c_lo, c_hi, parent = self._children(taken)
            ub, infeasible, scores = self.upper(c_lo, c_hi, w)
            ub = np.minimum(ub, parent)  # a child lies in its parent
            keep = np.flatnonzero(~infeasible)
            rules = best.offer(0.5 * (c_lo[keep] + c_hi[keep]))
            for i, rule in zip(keep, rules, strict=True):
                if ub[i] > best.value:
                    heapq.heappush(heap, (-float(ub[i]), next(tick), c_lo[i], c_hi[i],
                                          self._priority(rule, c_lo[i], c_hi[i], scores[i])))
        top = -heap[0][0] if heap else -math.inf
        upper = max(best.value, top)
        complete = not heap or top <= best.value + atol
        info = best.info if best.plan is not None else np.zeros_like(best.zero_info)
        return UavMaximum(self.name, upper, best.value, nodes, complete, best.plan), info

    def _priority(self, rule: int, lo: NDArray[np.float64], hi: NDArray[np.float64],
                  score: NDArray[np.float64]) -> NDArray[np.float64]:
        """Which control of a box to split (the largest entry): where the UAV can fly the box's
        centre, the control with the largest share of the bound's spread; where it cannot because
        of the loiter rule, the one that most widens the final state (position and heading); else
        the one that most widens the discs (then the screens see the buildings). Controls of zero
        width never."""
        width = (hi - lo).ravel()
        if rule == _FEASIBLE and np.any(score[width > 0] > 0):
            return np.where(width > 0, score, -1.0)
        weights = self.final_weights if rule == _LOITER else self.split_weights
        return np.where(width > 0, width * weights, -1.0)

    def _children(self, taken: list[tuple[float, int, NDArray[np.float64], NDArray[np.float64],
                                           NDArray[np.float64]]]) -> tuple[
            NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """The two halves of each taken box, split at its control of largest priority
        (:meth:`_priority`); and the parents' bounds."""
        n = len(taken)
        c_lo = np.empty((2 * n, self.n_h, 2))
        c_hi = np.empty((2 * n, self.n_h, 2))
        parent = np.empty(2 * n)
        for i, (neg, _, lo, hi, priority) in enumerate(taken):
            d = int(np.argmax(priority))
            mid = 0.5 * (lo.ravel()[d] + hi.ravel()[d])
            c_lo[2 * i], c_hi[2 * i], c_lo[2 * i + 1], c_hi[2 * i + 1] = lo, hi, lo, hi
            c_hi[2 * i].reshape(-1)[d] = mid
            c_lo[2 * i + 1].reshape(-1)[d] = mid
            parent[2 * i: 2 * i + 2] = -neg
        return c_lo, c_hi, parent


def uav_problems(window: Window, batch: int = 32, grid_levels: int = 8, ctx: BoxContext | None = None,
                 grid_refinements: int = 32) -> list[UavProblem]:
    """Each UAV's maximisation of :math:`\\Phi_a` (point 4 of the module docstring), for tests and
    diagnostics as for :func:`hull_bound`; ``ctx`` the window's box context if already built."""
    if window.continuous:
        raise ValueError("uav_problems: window.integration = 'kalman-bucy': the hull bound is of the "
                         "discrete integration rule only")
    ctx = BoxContext.of(window) if ctx is None else ctx
    lo0, hi0 = (np.asarray(v, dtype=float) for v in window.control_bounds())
    centres, radii = kbox.disc_table(lo0[None], hi0[None], ctx.xy0, ctx.heading0, float(window.dt_s))
    owner = (np.ascontiguousarray(centres[0, 0]), np.ascontiguousarray(radii[0, 0]))
    return [UavProblem(window, ctx, a, owner, (centres[0, a], radii[0, a]), batch, grid_levels,
                       grid_refinements) for a in range(window.n_uavs)]


class _Best:
    """The lower side of one UAV's maximum: the best :math:`\\Phi_a` over the plans offered that the
    evaluator accepts for the UAV alone (checked only for plans that would improve it)."""

    def __init__(self, problem: UavProblem, w: NDArray[np.float64]) -> None:
        self.problem, self.w = problem, w
        self.value = -math.inf
        self.plan: NDArray[np.float64] | None = None
        n_j = problem.point_targets.shape[1]
        self.zero_info = np.zeros((problem.n_h, n_j, 2, 2))
        self.info = self.zero_info

    def offer(self, plans: NDArray[np.float64]) -> NDArray[np.int64]:
        """Take the best of ``plans (B, H, 2)`` that the UAV can fly alone if it improves the
        value; per plan whether it can (:data:`_FEASIBLE`), or why not (:data:`_LOITER`: the
        loiter rule alone; :data:`_OTHER`)."""
        if not len(plans):
            return np.zeros(0, dtype=np.int64)
        v, info = self.problem.values(plans, self.w)
        ev = evaluate(self.problem.alone, plans[:, None])
        ok = ev.feasible
        cand = np.flatnonzero(ok & (v > self.value))
        if len(cand):
            i = int(cand[np.argmax(v[cand])])
            self.value, self.plan, self.info = float(v[i]), plans[i].copy(), info[i].copy()
        others = np.zeros(len(plans), dtype=bool)
        for name, violation in ev.violations.items():
            if name != LOITER_CONSTRAINT:
                others |= violation > FEASIBILITY_TOL
        return np.where(ok, _FEASIBLE, np.where(others, _OTHER, _LOITER))


def _line_search(s: NDArray[np.float64], d: NDArray[np.float64], kal: tuple[NDArray[np.float64], ...],
                 dt: float, full: bool, evaluations: int = 40) -> float:
    """The γ in [0, 1] of least :math:`F(s + \\gamma d)` among a golden-section search's points
    (F convex along the segment) and the two ends."""
    p0, phi, qd, gamma = kal

    def f(g: float) -> float:
        info = np.ascontiguousarray(s + g * d)
        return float(khull.information_objective(info, p0, phi, qd, gamma, dt, full))

    a, b = 0.0, 1.0
    c, e = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    fc, fe = f(c), f(e)
    seen = [(f(0.0), 0.0), (f(1.0), 1.0), (fc, c), (fe, e)]
    for _ in range(evaluations):
        if fc <= fe:
            b, e, fe = e, c, fc
            c = b - _GOLDEN * (b - a)
            fc = f(c)
            seen.append((fc, c))
        else:
            a, c, fc = c, e, fe
            e = a + _GOLDEN * (b - a)
            fe = f(e)
            seen.append((fe, e))
    return min(seen)[1]


def _check(window: Window, node_limit_per_uav: int, iterations: int, uav_tol: float, batch: int,
           grid_levels: int) -> None:
    if window.continuous:
        raise ValueError("hull_bound: window.integration = 'kalman-bucy': the bound is of the discrete "
                         "integration rule only")
    for name, value, least in (("node_limit_per_uav", node_limit_per_uav, 0), ("iterations", iterations, 1),
                               ("batch", batch, 1), ("grid_levels", grid_levels, 0)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
            raise ValueError(f"hull_bound: {name} = {value!r}: must be an integer >= {least}")
    if not (isinstance(uav_tol, (int, float)) and math.isfinite(uav_tol) and uav_tol >= 0):
        raise ValueError(f"hull_bound: uav_tol = {uav_tol!r}: must be a finite number >= 0")


def hull_bound(window: Window, *, start: NDArray[np.float64] | None = None, node_limit_per_uav: int = 2000,
               iterations: int = 8, uav_tol: float = 1e-4, batch: int = 32,
               grid_levels: int = 8) -> HullBoundResult:
    """The decomposition bound of ``window`` (module docstring), certified.

    Parameters
    ----------
    window:
        The planning window (discrete integration rule).
    start:
        A plan ``(U, H, 2)`` whose fused information is the first reference (the heuristic's
        plan); None: the control box's centre plan.
    node_limit_per_uav:
        Boxes branched per UAV and iterate; a maximum cut short contributes its upper bound.
    iterations:
        Frank–Wolfe iterates (stops earlier when the line search stays put).
    uav_tol:
        A UAV's search stops when its upper bound is within ``uav_tol`` × :math:`F(S^t)` of its
        best value (the bound then loses at most that per UAV).
    batch:
        Boxes branched together (their children bounded in one compiled call).
    grid_levels:
        Depth of each step's quadtree (:func:`minlp_track.kernels.hull.grid_max`): its finest
        squares are the step's root disc's diameter / 2^grid_levels.

    Returns
    -------
    HullBoundResult
        The bound, the iterates with their per-UAV maxima, the nodes, the combined plan.

    Examples
    --------
    >>> from minlp_track import default_scenario
    >>> from minlp_track.examples import synthetic_window
    >>> from minlp_track.loop.simulation import LoopOptions
    >>> from minlp_track.problem.objective import evaluate
    >>> w = synthetic_window(default_scenario(), 2, 5, LoopOptions(horizon_steps=1))
    >>> res = hull_bound(w, node_limit_per_uav=200, iterations=3)
    >>> res.plan is None or not res.plan_feasible or res.bound <= res.plan_objective
    True
    """
    _check(window, node_limit_per_uav, iterations, uav_tol, batch, grid_levels)
    t0 = time.perf_counter()
    ctx = BoxContext.of(window)
    lo0, hi0 = (np.asarray(v, dtype=float) for v in window.control_bounds())
    problems = uav_problems(window, batch, grid_levels, ctx)
    plan0 = 0.5 * (lo0 + hi0) if start is None else np.clip(np.asarray(start, dtype=float), lo0, hi0)
    kal = ctx.kalman
    dt, full = float(window.dt_s), window.determinant == "full"
    zero = np.zeros((window.horizon_steps, window.n_targets, 2, 2))
    hull = _Atoms([[p.values(plan0[p.a][None], zero)[1][0]] for p in problems], kal, dt, full)
    seeds: list[list[NDArray[np.float64]]] = [[plan0[a]] for a in range(window.n_uavs)]
    iterates: list[HullIterate] = []
    best_plan: tuple[bool, float, NDArray[np.float64] | None] = (False, math.inf, None)
    nodes = 0
    for _ in range(iterations):
        s = hull.point()
        f_ref, w = khull.reference_terms(s, kal[0], kal[1], kal[2], kal[3], dt, full)
        linear = float(np.sum(w * s))
        atol = uav_tol * abs(float(f_ref))
        solved = [p.maximise(w, node_limit_per_uav, atol, seeds[p.a]) for p in problems]
        maxima = tuple(m for m, _ in solved)
        nodes += sum(m.nodes for m in maxima)
        bound = math.inf if any(m.upper == -math.inf for m in maxima) else \
            float(f_ref) + linear - sum(m.upper for m in maxima)
        best_plan = _better_plan(window, best_plan, maxima)
        iterates.append(HullIterate(float(f_ref), linear, bound, maxima))
        if bound == math.inf or not hull.add([info for _, info in solved]):
            break
        hull.correct()
        seeds = [[m.controls] if m.controls is not None else [plan0[a]] for a, m in enumerate(maxima)]
    best = int(np.argmax([it.bound for it in iterates]))
    feasible, objective, plan = best_plan
    return HullBoundResult(iterates[best].bound, tuple(iterates), best, nodes, plan, feasible,
                           objective if plan is not None else math.nan, time.perf_counter() - t0)


class _Atoms:
    r"""The reference as a point of :math:`\sum_a \operatorname{conv}(A_a)`, :math:`A_a` the relaxed
    information of UAV a's plans found so far (point 5 of the module docstring: its start plan's,
    then each iterate's maximiser's), with per-UAV weights on the simplex."""

    def __init__(self, atoms: list[list[NDArray[np.float64]]], kal: tuple[NDArray[np.float64], ...],
                 dt: float, full: bool) -> None:
        self.atoms = atoms
        self.weights = [np.ones(1) for _ in atoms]
        self.kal, self.dt, self.full = kal, dt, full

    def point(self) -> NDArray[np.float64]:
        r""":math:`S = \sum_a \sum_i \lambda_{ai} A_{ai}`."""
        return np.ascontiguousarray(sum(np.tensordot(lam, np.stack(at), 1)
                                        for lam, at in zip(self.weights, self.atoms, strict=True)))

    def add(self, infos: list[NDArray[np.float64]]) -> bool:
        """Add each UAV's new atom (weight 0); whether any is new."""
        new = False
        for a, info in enumerate(infos):
            if not any(np.array_equal(info, x) for x in self.atoms[a]):
                self.atoms[a].append(info)
                self.weights[a] = np.append(self.weights[a], 0.0)
                new = True
        return new

    def correct(self, rounds: int = 60) -> None:
        """Block pairwise Frank–Wolfe on the weights (F convex): per UAV, move weight from its
        active atom of least :math:`\\langle W, A\rangle` to its atom of largest, by an exact line
        search along that direction, ``rounds`` times over the UAVs (or until no move gains)."""
        kal, dt, full = self.kal, self.dt, self.full
        for _ in range(rounds):
            moved = False
            for a, atoms in enumerate(self.atoms):
                if len(atoms) < 2:
                    continue
                s = self.point()
                f, w = khull.reference_terms(s, kal[0], kal[1], kal[2], kal[3], dt, full)
                score = np.array([np.sum(w * x) for x in atoms])
                lam = self.weights[a]
                to, fro = int(np.argmax(score)), int(np.flatnonzero(lam > 0)[np.argmin(score[lam > 0])])
                if score[to] - score[fro] <= 1e-12 * abs(f) or to == fro:
                    continue
                gamma = lam[fro] * _line_search(s, lam[fro] * (atoms[to] - atoms[fro]), kal, dt, full)
                if gamma > 0:
                    lam[to] += gamma
                    lam[fro] = max(lam[fro] - gamma, 0.0)
                    moved = True
            if not moved:
                return


def _better_plan(window: Window, kept: tuple[bool, float, NDArray[np.float64] | None],
                 maxima: tuple[UavMaximum, ...]) -> tuple[bool, float, NDArray[np.float64] | None]:
    """The combined plan of the per-UAV maximisers if the evaluator rates it better than ``kept``
    (a feasible plan beats any infeasible one, then the lower objective wins)."""
    if any(m.controls is None for m in maxima):
        return kept
    plan = np.stack([m.controls for m in maxima if m.controls is not None])
    ev = evaluate(window, plan)
    cand = (bool(ev.feasible[0]), float(ev.objective[0]), plan)
    if kept[2] is None or (cand[0], -cand[1]) > (kept[0], -kept[1]):
        return cand
    return kept
