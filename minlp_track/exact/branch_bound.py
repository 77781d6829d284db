r"""Spatial branch and bound on the controls: a certified bound that tightens as boxes shrink.

The MINLP (1)–(30) has few *decisions* — a speed and a heading change per UAV and step — and
everything else (positions, line of sight, covariances) is a function of them. So instead of
branching on SCIP's lifted variables, branch on the control box
:math:`[\underline u, \overline u] \subset \mathbb R^{U\times H\times 2}` directly and bound the
objective over each box. The bound of a box is the objective of the Kalman recursion run with an
information matrix :math:`\bar S_{jk}` that dominates (Loewner order) the fused information of
every plan in the box; by the monotonicity of point 3 of
:mod:`minlp_track.exact.information_bound` its covariances are below every plan's and its
objective is a valid lower bound on the box.

Bounding a box
--------------
1. *Where the UAVs can be.* Over step i the exact arc moves a UAV by the chord
   :math:`L_i e(\varphi_i)` with :math:`L_i = S_i\,\Delta t\,\mathrm{sinc}(\delta_i/2)` and
   :math:`\varphi_i = \theta_0 + \sum_{m<i}\delta_m + \delta_i/2`. Over the box :math:`L_i \in
   [\underline L_i, \overline L_i]` (sinc is even and decreasing on :math:`[0, \pi]`) and
   :math:`\varphi_i` in an interval of width :math:`w_i`, so the chord lies in the disc of centre
   :math:`\bar L_i e(\bar\varphi_i)` and radius :math:`(\overline L_i - \underline L_i)/2 + \bar L_i\,
   2\sin(w_i/4)`. Positions are sums of chords, hence in the sum of the discs.
2. *How well it can measure.* In the radial/tangential frame of the ground offset the converted
   covariance is diagonal (:func:`minlp_track.world.sensing.ground_covariance_entries`),
   :math:`R = a(\rho^2)\,e_re_r^\top + b(\rho^2)\,e_te_t^\top` with :math:`b(x) =
   \tfrac12 s(x)(1 - \lambda_\theta^4 c(x))`, :math:`s` increasing and :math:`c = x/(x+\varepsilon)
   \le 1` increasing (:math:`\varepsilon` the floor of the squared ground range, kept exactly), and
   :math:`a(x) = \kappa(x + \varepsilon) + q(x) - \tfrac12\lambda_\theta^4 s(x)(1 - c(x))` where
   :math:`\kappa = 1/L^2 - 2 + \tfrac14(1+\lambda_\theta^4)(1+\lambda_\phi^4)` is tiny and
   :math:`q(x) = \mathrm{const} - C/(x + \varepsilon + \Delta z^2)`, :math:`C \ge 0`, increasing (the
   radial variance is a near-cancellation of two :math:`O(\rho^2)` terms, so it is bounded in this
   form). Over a ground-range interval :math:`[\underline x, \overline x]`:
   :math:`a \ge \underline a = \min(\kappa(\underline x+\varepsilon), \kappa(\overline x+\varepsilon))
   + q(\underline x) - \tfrac12\lambda_\theta^4 s(\overline x)\,\varepsilon/(\underline x+\varepsilon)`
   and :math:`b \ge \underline b = \tfrac12 s(\underline x)(1 - \lambda_\theta^4 c(\overline x))`,
   each also :math:`\ge \ell(\underline x)` (the eigenvalue bound of
   :mod:`minlp_track.exact.information_bound`).
   With :math:`\alpha = 1/\underline a`, :math:`\beta = 1/\underline b`,
   :math:`R^{-1} \preceq \alpha e_re_r^\top + \beta e_te_t^\top`.
3. *From where.* If the disc of radius r around c keeps a distance d > r from the target, the
   bearing differs from the centre's by at most :math:`\epsilon` with :math:`\sin\epsilon = r/d`.
   Write :math:`A(\phi) = \sigma I + \Delta\,u(\phi)u(\phi)^\top` (:math:`\sigma = \min(\alpha,
   \beta)`, :math:`\Delta = |\alpha-\beta|`, u the direction of the larger information, within
   :math:`\epsilon` of its direction :math:`u_c` at the centre). For every :math:`\mu > 0`,
   :math:`uu^\top \preceq (1+\mu)u_cu_c^\top + m_2\,u_c^\perp u_c^{\perp\top}` with
   :math:`m_2 = \sin^2\epsilon\,(1+\mu)/(\mu + \sin^2\epsilon)` (the 2×2 condition
   :math:`\cos^2\delta/(1+\mu) + \sin^2\delta/m_2 \le 1` is tightest at :math:`|\delta| = \epsilon`),
   so :math:`R^{-1} \preceq \sigma I + \Delta((1+\mu)u_cu_c^\top + m_2 u_c^\perp u_c^{\perp\top})`;
   :math:`\mu \to 0` is the isotropic :math:`\max(\alpha,\beta) I` (also used when d ≤ r). The
   :math:`\mu` of a fixed grid with the least determinant is taken. (Adding :math:`\Delta\sin\epsilon
   \, I` instead, as a first version did, over-states the small information by
   :math:`\Delta\sin\epsilon`: near overhead, where the tangential information is ten times the
   radial, that was +70 % for a 0.85 m disc at 16 m.)
4. *Whether it can see.* ψ = 0 where the disc is proved hidden (the shadow test of
   :mod:`minlp_track.exact.shadows`), out of radar range, or — for a neighbour — out of the
   planning UAV's comms reach (the least 3-D distance the two discs allow); ψ ≤ 1 elsewhere.
5. *Whether the box holds a feasible plan.* A box is discarded when some step's disc lies deeper
   than the evaluator's tolerance inside a building taller than the UAV, strictly inside a building
   grown by the arc margin that the UAV starts outside of (then a chord of the arc check crosses
   its boundary; a UAV that starts inside may stay inside without crossing a face, so for it only
   the building itself is screened), wholly outside the area
   of operations, when two UAVs' discs are closer than ε₁ everywhere, or when both terminal
   loiter circles reach into one grown building for every final state of the box: no plan in it
   is feasible. (Without the arc and loiter rules, plans that hug a wall — feasible for the
   paper's sample-only constraints, not for the window's — held a 5 % gap open.)

As a box shrinks to a point the discs shrink to the positions, the intervals to the values and the
bound to the objective wherever line of sight is decided, so best-first branching closes the gap.
This bound's error is first order in the box's width (a disc's radius), so on its own the number
of boxes grows like :math:`(1/\epsilon)^n` with the n controls.

The tangent bound
-----------------
A second bound, whose error is second order where line of sight is decided in the box (the
larger of the two counts; compiled in :mod:`minlp_track.kernels.tangent`, where each step is
written out):

6. *Objective (1) is convex in the fused information.* The posterior information obeys
   :math:`Y^+_k = h(Y^+_{k-1}) + E S_k E^\top` with :math:`h(Y) = (\Phi Y^{-1}\Phi^\top + Q)^{-1}
   = Q^{-1} - Q^{-1}\Phi(Y + \Phi^\top Q^{-1}\Phi)^{-1}\Phi^\top Q^{-1}` operator concave and
   increasing (the matrix inverse is operator convex), so each :math:`Y^+_k` is operator concave
   in :math:`S`; :math:`|\Sigma^+_k| = \exp(-\log\det Y^+_k)`, and the position block's
   :math:`\exp(-\log\det(Y^+_k/Y^+_{k,vv}))` (a Schur complement, concave too), are convex
   decreasing functions of concave ones, hence convex. So with :math:`S^\circ` the information of
   the box's centre plan as if it saw every (UAV, step, target) that point 4 does not rule out,
   and :math:`W_{jk} = -\partial F/\partial S_{jk}(S^\circ) \succeq 0` (an adjoint recursion of
   the Kalman equations), every plan u of the box has :math:`F(u) \ge F(S^\circ) -
   \sum_{jk}\langle W_{jk}, S_{jk}(u) - S^\circ_{jk}\rangle`.
7. *The weighted information is smooth in the positions.* :math:`\sum_{jk}\langle W_{jk},
   S_{jk}(u)\rangle \le \sum_{ak} G_{ak}(p_{ak}(u))`, :math:`G_{ak}(p) = \sum_j \langle W_{jk},
   R^{-1}(t_{jk} - p)\rangle` over the targets kept (ψ ≤ 1). Per (UAV, step), either the Taylor
   form :math:`G(p) \le G(p_c) + \nabla G(p_c)\cdot(p - p_c) + \tfrac12\Lambda^+|p - p_c|^2`
   (:math:`\Lambda^+` bounds the Hessian's largest eigenvalue over the disc, by interval
   arithmetic on its entries), or the dominating matrices of point 3, :math:`G(p) \le \sum_j
   \langle W_{jk}, \bar M_{ajk}\rangle` — whichever is smaller (for a step whose disc is large,
   the second).
8. *Centred form in the controls.* The Taylor steps' linear parts add up to :math:`D(u) =
   \sum_i V_i\cdot\ell_i(u)` over the exact chords :math:`\ell_i`; :math:`D(u) - D(c) \le
   \sum_q |\partial_q D(c)|h_q + \tfrac12\sum_{qq'}M_{qq'}h_qh_{q'}` with h the half-widths and M
   bounds on the chords' second derivatives (sinc and its derivatives bounded globally).

So :math:`F(u) \ge F(S^\circ)` minus the spread of points 7–8. The first-order terms are exact at
the centre, so where sight is decided the bound's error shrinks with the square of the width
(measured on the default window, H = 3: 3.9e-6 relative at 0.3 % of the control ranges, against
5.0e-4 for the first bound). Each control's share of the spread (its first-order term, its part
of the second-order terms and of the Taylor remainders) is kept with the box, and the search
splits the control with the largest share — the smear rule of interval branch and bound; a box
without a tangent bound falls back to the pseudo-costs below.

The incumbent is the best feasible plan among the warm start, the branched boxes' centres and
short Nelder–Mead descents inside the best boxes (:class:`_LocalSearch`), each re-checked by the
window's evaluator. The certified bound at any moment is the least bound over the open boxes (or the
incumbent, if smaller); boxes whose bound is not below the incumbent are pruned.

The computation is compiled (:mod:`minlp_track.kernels.box`): one pass per box over points 1–5
and the evaluator's Kalman recursion, in the same floating-point operations as the numpy code it
replaced; what a box shares with the box bounded before it (the steps before the first control in
which they differ, and each target's recursion up to the first step whose information differs)
is taken over, not recomputed, which gives the same numbers. The search hands siblings to it next
to each other, so a split at step i spares the second sibling's first i steps.

What is *not* covered: the bound is valid for the evaluator's objective (the integration rule of
:mod:`minlp_track.problem.objective`); a bound on the literal collocated model equals it only as far as the
two agree (the consistency tests, 1e-7). Information is capped at 1e12 (m⁻²), as in
:func:`minlp_track.exact.information_bound.lower_covariances`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..core.signals import interrupt_in_chain
from ..core.status import SolutionStatus, TerminationCondition
from ..kernels import box as kbox
from ..planning.base import ControlEncoding
from ..planning.nelder_mead import SearchObjective
from ..problem.objective import check_window_numbers, evaluate, objective_values
from ..problem.window import Window
from ..world.entities import Radar
from .box_context import BoxContext, box_radar_constants
from .hull_bound import hull_bound
from .results import MethodResult, recheck, relative_gap


def tangent_terms(ctx: BoxContext, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
    """The tangent bound's parts for boxes ``(N, U, H, 2)`` ("The tangent bound" in the module
    docstring): the reference objective ``(N,)``, the spread ``(N,)`` (the bound is their
    difference), the weights ``W (N, H, J, 2, 2)`` and which (UAV, step, target) may see
    ``(N, U, H, J)`` (compiled: :func:`minlp_track.kernels.box.tangent_terms`). Of the discrete
    rule only."""
    w, sh = ctx.window, ctx.shadows
    if w.continuous:
        raise ValueError("tangent_terms: the tangent bound is of the discrete integration rule; this window "
                         "has the Kalman-Bucy rule")
    return kbox.tangent_terms(_arg(lo), _arg(hi), float(w.dt_s), ctx.xy0, ctx.heading0, ctx.altitude,
                              ctx.targets, ctx.radar, ctx.range_max, bool(w.comm_limited), ctx.comm_r2,
                              ctx.dz_uav2, (sh.start, sh.wedge, sh.front), sh.triangles, ctx.kalman,
                              w.determinant == "full")


def _arg(x: ArrayLike) -> NDArray[np.float64]:
    """``x`` as a contiguous, writeable float array: the one kind the kernels are compiled for
    (a read-only array would be a second compilation)."""
    a = np.ascontiguousarray(x, dtype=float)
    return a if a.flags.writeable else a.copy()


def position_discs(ctx: BoxContext, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Centres ``(N, U, H, 2)`` and radii ``(N, U, H)`` of discs holding the positions at steps
    1..H of every plan in the boxes ``lo, hi (N, U, H, 2)`` (point 1 of the module docstring;
    compiled: :func:`minlp_track.kernels.box.uav_discs`)."""
    return kbox.disc_table(_arg(lo), _arg(hi), ctx.xy0, ctx.heading0, float(ctx.window.dt_s))


def _variance_lower_bounds(radar: Radar, x_lo: ArrayLike, x_hi: ArrayLike, dz: ArrayLike) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Lower bounds on the radial and tangential converted variances ``a, b`` over squared ground
    ranges in ``[x_lo, x_hi]`` (point 2 of the module docstring; broadcasts; compiled:
    :func:`minlp_track.kernels.box.variance_lower_bounds`)."""
    lo_b, hi_b, dz_b = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (x_lo, x_hi, dz)))
    flat = [_arg(x.reshape(-1)) for x in (lo_b, hi_b, dz_b)]
    a, b = kbox.variance_table(flat[0], flat[1], flat[2], box_radar_constants(radar)[None])
    return a.reshape(lo_b.shape), b.reshape(lo_b.shape)


def dominating_information(radar: Radar, centre: ArrayLike, radius: ArrayLike, target_xy: ArrayLike,
                           dz: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """An information matrix ``(..., 2, 2)`` above (Loewner order) :math:`R^{-1}` of a measurement
    from every point of the disc (``centre (..., 2)``, ``radius (...)``) of a target at
    ``target_xy (..., 2)`` and height difference ``dz`` (target minus UAV); and the least squared
    ground range over the disc ``(...)``. Points 2–3 of the module docstring; broadcasts;
    compiled: :func:`minlp_track.kernels.box.information_above`."""
    c, t = np.asarray(centre, dtype=float), np.asarray(target_xy, dtype=float)
    shape = np.broadcast_shapes(c.shape[:-1], t.shape[:-1], np.shape(radius), np.shape(dz))
    flat_c = _arg(np.broadcast_to(c, (*shape, 2)).reshape(-1, 2))
    flat_t = _arg(np.broadcast_to(t, (*shape, 2)).reshape(-1, 2))
    flat_r, flat_dz = (_arg(np.broadcast_to(np.asarray(x, dtype=float), shape).reshape(-1))
                       for x in (radius, dz))
    m, x_lo = kbox.information_table(flat_c, flat_r, flat_t, flat_dz, box_radar_constants(radar)[None])
    return m.reshape(*shape, 2, 2), x_lo.reshape(shape)


def box_lower_bounds(ctx: BoxContext, lo: NDArray[np.float64], hi: NDArray[np.float64],
                     cutoff: float = math.inf, scores_out: NDArray[np.float64] | None = None) -> tuple[
                         NDArray[np.float64], NDArray[np.bool_]]:
    """Lower bounds ``(N,)`` on the objective over the boxes ``lo, hi (N, U, H, 2)``, and which
    boxes provably hold no feasible plan ``(N,)`` (their bound is then meaningless). Points 1–5 of
    the module docstring and, where ``ctx.tangent``, the tangent bound for the boxes whose first
    bound is below ``cutoff`` (the larger counts); compiled
    (:func:`minlp_track.kernels.box.box_bounds`: one pass per box). ``scores_out (N, 2 U H)``, if
    given, receives the tangent bound's per-control shares of each box's spread (zeros where it
    was not computed), by which the search chooses the control to split."""
    lb, infeasible, scores = ctx.bounds(_arg(lo), _arg(hi), float(cutoff))
    if scores_out is not None:
        scores_out[...] = scores
    return lb, infeasible


class PseudoCosts:
    """Which control to split: the one with the largest expected bound gain, the usual
    pseudo-cost rule of branch and bound. A split's *score* is the width it removes weighted by
    how much it shrinks the position discs (:attr:`BoxContext.weights`); each dimension keeps the
    mean bound gain per unit of score its past splits gave. Until a dimension has been split its
    rate is the mean of the others', and every rate is floored at a tenth of the mean, so no
    control is starved (in a 3-UAV window whose neighbours are out of reach until UAV 1's plan is
    pinned down, this is what makes the search split UAV 1's controls first)."""

    def __init__(self, ctx: BoxContext) -> None:
        self.weights = np.ascontiguousarray(ctx.weights.ravel())
        self.gain = np.zeros(self.weights.size)
        self.count = np.zeros(self.weights.size)

    def rates(self) -> NDArray[np.float64]:
        seen = self.count > 0
        if not seen.any():
            return np.ones_like(self.gain)
        rate = np.where(seen, self.gain / np.maximum(self.count, 1), 0.0)
        mean = float(rate[seen].mean())
        if mean <= 0:
            return np.ones_like(self.gain)
        return np.maximum(np.where(seen, rate, mean), 0.1 * mean)

    def choose(self, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> NDArray[np.int64]:
        """The flat index of the control to split, for each box ``(N, D)``: the first largest
        ``(hi - lo) * weights * rates()`` (compiled: :func:`minlp_track.kernels.box.choose_dims`)."""
        return kbox.choose_dims(_arg(lo), _arg(hi), self.weights, self.rates())

    def update(self, dim: NDArray[np.int64], lo: NDArray[np.float64], hi: NDArray[np.float64],
               gain: NDArray[np.float64]) -> None:
        """Record the bound gains ``(N,)`` of splitting boxes ``(N, D)`` at ``dim``: per split
        ``max(gain, 0) / score`` to its dimension's sum, if the score is positive
        (:func:`minlp_track.kernels.box.record_gain`, which the search calls inside its kernel)."""
        kbox.record_gains(np.array(dim, dtype=np.int64), _arg(lo), _arg(hi), _arg(gain), self.weights,
                          self.gain, self.count)


@dataclass(frozen=True, eq=False)
class BranchBoundTrace:
    """The run's history: ``(wall_s, incumbent, bound, open boxes)`` rows, one per report (wall
    time on the search's clock)."""

    rows: tuple[tuple[float, float, float, int], ...]


class _Incumbent:
    """The best feasible plan found so far (each candidate re-checked by the window's evaluator)."""

    def __init__(self, window: Window, warm_start: NDArray[np.float64] | None) -> None:
        self.window = window
        self.x: NDArray[np.float64] | None = None
        self.f = math.inf
        if warm_start is not None:
            ev = evaluate(window, warm_start)
            if ev.feasible[0]:
                self.x, self.f = np.asarray(warm_start, dtype=float).copy(), float(ev.objective[0])

    def consider(self, points: NDArray[np.float64]) -> None:
        """Take the best feasible plan among ``points`` if it is better; the constraints are
        checked only for plans whose objective would improve it."""
        f = objective_values(self.window, points)
        better = np.flatnonzero(f < self.f)
        if not len(better):
            return
        ev = evaluate(self.window, points[better])
        f_ok = np.where(ev.feasible, ev.objective, math.inf)
        i = int(np.argmin(f_ok))
        if f_ok[i] < self.f:
            self.x, self.f = points[better[i]].copy(), float(f_ok[i])


class _LocalSearch:
    """Short Nelder–Mead descents of the planner's penalised objective
    (:class:`minlp_track.planning.nelder_mead.SearchObjective`) inside promising boxes, from the box centre:
    where feasible plans are a thin sliver of a box (a UAV near the area's edge, heading out),
    box centres almost never land in it, a descent that trades violation for objective does.
    Each result goes to the incumbent, re-checked by the evaluator.

    The effort is counted in evaluations, not seconds (so a node-limited run is the same on every
    machine): a descent of ``30 (n + 1)`` evaluations (n the box's free controls, at most 600)
    runs on the best box of a batch when the descents so far have spent less than
    ``share`` evaluations per box bounded (twice that until a feasible plan is known)."""

    def __init__(self, window: Window, share: float = 0.5) -> None:
        self.window, self.share = window, share
        self.cap: float | None = None  # the penalty's cap, the window's: taken from the first descent
        self.evaluations = 0
        self.descents = 0

    def maybe(self, lo: NDArray[np.float64], hi: NDArray[np.float64], boxes_bounded: int,
              incumbent: _Incumbent) -> None:
        """Descend in the box ``lo, hi (U, H, 2)`` if the budget allows."""
        share = self.share if math.isfinite(incumbent.f) else 2 * self.share
        if self.evaluations > share * boxes_bounded:
            return
        enc = ControlEncoding(self.window, (lo, hi))
        if enc.n == 0:
            return
        search = SearchObjective(self.window, enc, self.cap)
        self.cap = search.cap
        n = enc.n
        simplex = np.zeros((1, n + 1, n))
        simplex[0, 1:] = 0.5 * np.eye(n)  # z = 0 is the box centre; 0.5 rad moves a control 24 % of its width
        values = search(simplex.reshape(-1, n)).reshape(1, n + 1)
        search.descend(simplex, values, min(30 * (n + 1), 600), 1e-6, 1e-9)
        self.evaluations += search.evaluations
        self.descents += 1
        incumbent.consider(enc.decode(search.best_z)[None])


class _OpenBoxes:
    """The open boxes, best first: their corners in a store grown by doubling, and a binary heap
    of ``(bound, row)`` in two arrays (:func:`minlp_track.kernels.box.heap_push`: Python's
    ``heapq`` algorithm, so the same order). ``pending`` is the least bound of boxes taken off
    the heap whose children are not yet stored (so the certified bound never skips them).

    When the open list is full, :meth:`shed` forgets part of it; ``floor`` is the least bound of
    the boxes forgotten while the incumbent did not prune them, so the certified bound is the
    least of the heap's top, ``pending`` and ``floor`` (:meth:`least`): the search goes on
    raising it until it reaches the floor (:meth:`floor_reached`)."""

    def __init__(self, lo: NDArray[np.float64], hi: NDArray[np.float64], capacity: int = 1024) -> None:
        self.lo = np.empty((capacity, lo.size))
        self.hi = np.empty((capacity, lo.size))
        self.score = np.empty((capacity, lo.size))  # the tangent bound's split scores
        self.keys = np.empty(capacity)
        self.rows = np.empty(capacity, dtype=np.int64)
        self.n = 0  # rows stored
        self.size = 0  # boxes on the heap
        self.pending = math.inf
        self.floor = math.inf  # the least bound of the boxes shed (:meth:`shed`)
        self.shed_count = 0  # how many boxes were shed in all

    def __len__(self) -> int:
        return self.size

    def least(self) -> float:
        return min(float(self.keys[0]) if self.size else math.inf, self.pending, self.floor)

    def floor_reached(self) -> bool:
        """Whether the certified bound can no longer rise: boxes were shed and every open box's
        bound is at least the least bound among them."""
        return self.floor < math.inf and (not self.size or float(self.keys[0]) >= self.floor)

    def shed(self, keep: int, cutoff: float, target: float = math.inf) -> None:
        """Forget the open boxes whose bound is at least ``target`` (the bound at which the search
        stops at its gap tolerance: they would never be branched), then all but the ``keep`` of
        least bound, and those not below ``cutoff`` (the incumbent prunes them). The least bound
        of the boxes forgotten below ``cutoff`` becomes the ``floor`` the certified bound cannot
        pass (never below ``target`` where only the first rule forgot boxes). The kept ones are
        stored afresh (the rows of branched boxes, never reused, are reclaimed); sorted by (bound,
        row), they are a heap of the same order as before."""
        keys, rows = self.keys[:self.size], self.rows[:self.size]
        live = keys < cutoff
        keys, rows = keys[live], rows[live]
        useless = keys >= target
        if useless.any():
            self.floor = min(self.floor, float(keys[useless].min()))
            self.shed_count += int(useless.sum())
            keys, rows = keys[~useless], rows[~useless]
        order = np.lexsort((rows, keys))
        if len(order) > keep:
            self.floor = min(self.floor, float(keys[order[keep]]))
            self.shed_count += len(order) - keep
            order = order[:keep]
        kept = rows[order]
        capacity = max(2 * len(kept), 1024)
        for name in ("lo", "hi", "score"):
            old = getattr(self, name)
            new = np.empty((capacity, old.shape[1]))
            new[:len(kept)] = old[kept]
            setattr(self, name, new)
        new_keys = np.empty(capacity)
        new_keys[:len(kept)] = keys[order]
        self.keys = new_keys
        self.rows = np.empty(capacity, dtype=np.int64)
        self.rows[:len(kept)] = np.arange(len(kept))
        self.n = self.size = len(kept)

    def reserve(self, more: int) -> None:
        """Room for ``more`` rows (and heap entries)."""
        if self.n + more > len(self.lo):
            grow = max(len(self.lo), more)  # (rows of their own: a slice [:grow] of fewer rows was
            # fewer rows than the heap's arrays got, and the compiled push wrote past the store)
            room = np.empty((grow, self.lo.shape[1]))
            self.lo = np.concatenate([self.lo, room])
            self.hi = np.concatenate([self.hi, room])
            self.score = np.concatenate([self.score, room])
            self.keys = np.concatenate([self.keys, np.empty(grow)])
            self.rows = np.concatenate([self.rows, np.empty(grow, dtype=np.int64)])

    def push(self, lo: NDArray[np.float64], hi: NDArray[np.float64], bounds: NDArray[np.float64],
             scores: NDArray[np.float64]) -> None:
        """Store boxes ``(N, D)`` with their bounds ``(N,)`` and split scores ``(N, D)``."""
        self.reserve(len(lo))
        self.size = kbox.push_boxes(self.keys, self.rows, self.size, self.lo, self.hi, self.n,
                                    _arg(lo), _arg(hi), _arg(bounds), self.score, _arg(scores))
        self.n += len(lo)

    def take(self, batch: int, cutoff: float) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """Up to ``batch`` best boxes whose bound is below ``cutoff`` (the others are pruned):
        their rows and bounds."""
        self.size, take, take_lb = kbox.take_boxes(self.keys, self.rows, self.size, batch, cutoff)
        return take, take_lb


#: The share of a full open list that shedding keeps. The certified bound cannot pass the least
#: bound of a shed box, so the more is kept the higher that floor: on the main job's window with
#: 300,000 boxes open at most, the search reached its floor after 481,727 boxes keeping half,
#: 686,655 keeping 80 % and 803,775 keeping 95 %, where its bound (0.0978773) was that of the
#: search without a limit at the same node (0.0978774); each shedding sorts the open list once.
SHED_KEEP = 0.9


def _shed_if_full(boxes: _OpenBoxes, max_open: int, incumbent: float, root: float, bound: float,
                  gap_tol: float) -> float:
    """Shed a full open list (:meth:`_OpenBoxes.shed`: the boxes the search would never branch
    before its gap tolerance stops it, then all but the :data:`SHED_KEEP` share of least bound);
    the certified bound after it (``bound`` if nothing was shed)."""
    if len(boxes) < max_open:
        return bound
    target = incumbent - gap_tol * abs(incumbent) if math.isfinite(incumbent) else math.inf
    boxes.shed(max(min(int(max_open * SHED_KEEP), max_open - 1), 1), incumbent, target)
    return _certified(boxes, root, incumbent)


def _certified(boxes: _OpenBoxes, root: float, incumbent: float) -> float:
    """The search's certified bound: the open boxes' least (the shed ones' floor included) or the
    hull bound ``root``, whichever is larger, never above the incumbent."""
    return min(max(boxes.least(), root), incumbent)


def _stop_reason(boxes: _OpenBoxes, incumbent: float, bound: float, wall: float, nodes: int,
                 limits: tuple[float, float, int | None]) -> TerminationCondition | None:
    """Why the search stops now (None: go on); ``limits`` = (time, gap, nodes). A full open list
    is shed (:meth:`_OpenBoxes.shed`), not a stop; the memory limit is reached when the bound
    cannot rise above the shed boxes' floor any more."""
    time_limit_s, gap_tol, max_nodes = limits
    gap = relative_gap(incumbent, bound) if math.isfinite(incumbent) else None
    if not len(boxes) and boxes.floor >= incumbent:  # nothing open, nothing shed that could beat it
        return TerminationCondition.OPTIMAL if math.isfinite(incumbent) else TerminationCondition.INFEASIBLE
    if gap is not None and gap <= gap_tol:
        return TerminationCondition.GAP_LIMIT
    if boxes.floor_reached():
        return TerminationCondition.MEMORY_LIMIT
    if wall >= time_limit_s:
        return TerminationCondition.TIME_LIMIT
    if max_nodes is not None and nodes >= max_nodes:
        return TerminationCondition.NODE_LIMIT
    return None


def _branch(ctx: BoxContext, boxes: _OpenBoxes, costs: PseudoCosts, incumbent: _Incumbent,
            take: NDArray[np.int64], take_lb: NDArray[np.float64]) -> None:
    """Split each taken box in two along its pseudo-cost control, bound the children and store
    those that may hold a plan better than the incumbent (compiled bookkeeping:
    :func:`minlp_track.kernels.box.split_boxes`, :func:`~minlp_track.kernels.box.settle_children`)."""
    shape = ctx.weights.shape
    dim, centre, c_lo, c_hi = kbox.split_boxes(boxes.lo, boxes.hi, take, costs.weights, costs.rates(),
                                               boxes.score)
    incumbent.consider(centre.reshape(-1, *shape))  # each branched box's centre, once
    c_score = np.zeros_like(c_lo)
    lb, infeasible = box_lower_bounds(ctx, c_lo.reshape(-1, *shape), c_hi.reshape(-1, *shape), incumbent.f,
                                      c_score)
    boxes.reserve(len(c_lo))
    boxes.n, boxes.size = kbox.settle_children(
        np.array(lb, dtype=float), np.asarray(infeasible, dtype=np.bool_), c_lo, c_hi, take, take_lb, dim,
        incumbent.f, costs.weights, costs.gain, costs.count, boxes.lo, boxes.hi, boxes.n, boxes.keys,
        boxes.rows, boxes.size, c_score, boxes.score)


def branch_and_bound(
    window: Window, time_limit_s: float = 60.0, gap_tol: float = 1e-2,
    warm_start: NDArray[np.float64] | None = None, max_nodes: int | None = None,
    batch: int = 64, progress: Callable[[float, float, float, int], None] | None = None,
    max_open: int = 4_000_000, local_search: bool = True, tangent: bool = True, hull: bool = False,
    hull_nodes: int = 2000, hull_iterations: int = 6,
) -> tuple[MethodResult, BranchBoundTrace]:
    """Best-first branch and bound over the control box (see the module docstring).

    Parameters
    ----------
    window:
        The planning window.
    time_limit_s, gap_tol, max_nodes, max_open:
        Limits: stops when the gap (incumbent − bound)/``|incumbent|`` is at most ``gap_tol`` (gap
        limit; a proof of optimality when every box is pruned: optimal), after ``time_limit_s``
        of search (time limit; the search's clock starts after the set-up and the root box's
        bound, so that the one-time compilation of the box bound's kernels on a fresh machine —
        tens of seconds, announced on stderr — does not eat into it; the result's ``wall_s``
        includes everything), after ``max_nodes`` branched boxes (node limit: a bound that does not
        depend on the machine's speed), or on Ctrl-C (interrupted); whatever it had is returned.
        ``max_open`` bounds the open list: when it holds that many boxes, those whose bound meets
        the gap tolerance are forgotten, then all but the :data:`SHED_KEEP` share of least bound,
        the least bound among them a floor under which the certified bound stays
        (:meth:`_OpenBoxes.shed`); the search goes on and stops at the memory limit only
        when its bound has reached that floor. The store keeps 3 D + 2 numbers, 24 D + 16 bytes,
        for every box stored since the last shedding (D the number of controls; a branched box's
        row is reused only at a shedding), about two stored boxes per open one; with the store's
        doubling and the copy it makes as it grows, measured 540 bytes an open box at rest and 690
        at the peak for D = 10, one UAV at H = 5: about 2.8 GB at the default.
    warm_start:
        A plan ``(U, H, 2)`` to start from (kept as incumbent if the evaluator accepts it).
    batch:
        Boxes branched per step (their children are bounded together).
    progress:
        ``progress(wall_s, incumbent, bound, open)``, called about once a second.
    local_search:
        Whether to improve the incumbent by short descents inside the best boxes
        (:class:`_LocalSearch`); without them the incumbent is the best feasible box centre or
        the warm start, as before they existed (the reference runs of ``benchmarks.bb_reference``).
    tangent:
        Whether each box's bound is also the tangent bound (second order in the box's width;
        "The tangent bound" in the module docstring), the larger of the two counting; without it,
        only the dominating-information bound, as before it existed.
    hull, hull_nodes, hull_iterations:
        Whether to compute, before the search, the decomposition bound of
        :func:`minlp_track.exact.hull_bound.hull_bound` (``hull_nodes`` boxes per UAV and iterate,
        ``hull_iterations`` iterates, started from the warm start): the certified bound is then the
        larger of the open boxes' least bound and it (both bound the same optimum), and its
        combined per-UAV plan is offered as incumbent (kept only if the evaluator accepts it and
        it is better). Its time counts as search time. Without it (the default) the search is the
        one it was before the hull bound existed. Of the discrete integration rule only (ignored
        under the Kalman–Bucy rule).

    Returns
    -------
    (MethodResult, BranchBoundTrace)
        The row (its bound is always certified) and the run's history.

    Examples
    --------
    >>> from minlp_track import default_scenario
    >>> from minlp_track.examples import synthetic_window
    >>> from minlp_track.loop.simulation import LoopOptions
    >>> from minlp_track.exact.branch_bound import branch_and_bound
    >>> w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=1))
    >>> res, trace = branch_and_bound(w, gap_tol=1e-3, max_nodes=500)
    >>> res.bound_certified and res.bound <= res.objective
    True
    >>> str(res.termination) in ("optimal", "gap limit", "node limit")
    True
    """
    t_start = time.perf_counter()
    try:
        check_window_numbers(window)
        ctx, incumbent, boxes = _set_up(window, warm_start, max_nodes, tangent)
    except (KeyboardInterrupt, SystemError) as exc:  # Ctrl-C while compiling or bounding the root box
        if not interrupt_in_chain(exc):
            raise
        return _interrupted_in_set_up(time.perf_counter() - t_start), BranchBoundTrace(())
    lo0 = np.asarray(window.control_bounds()[0], dtype=float)
    nodes = 0
    costs = PseudoCosts(ctx)
    local = _LocalSearch(window)
    trace: list[tuple[float, float, float, int]] = []
    limits = (time_limit_s, gap_tol, max_nodes)
    termination = TerminationCondition.TIME_LIMIT
    last_report = -math.inf
    t0 = time.perf_counter()  # the search's clock: after the set-up and the root's bound (module docstring)
    root = -math.inf  # the hull bound, if asked for
    try:
        if hull and not window.continuous:
            root = _hull_root(window, warm_start, incumbent, boxes, hull_nodes, hull_iterations)
        while True:
            wall = time.perf_counter() - t0
            bound = _certified(boxes, root, incumbent.f)
            if wall - last_report >= 1.0 or not len(boxes):
                last_report = wall
                trace.append((wall, incumbent.f, bound, len(boxes)))
                if progress is not None:
                    progress(wall, incumbent.f, bound, len(boxes))
            bound = _shed_if_full(boxes, max_open, incumbent.f, root, bound, gap_tol)
            stop = _stop_reason(boxes, incumbent.f, bound, wall, nodes, limits)
            if stop is not None:
                termination = stop
                break
            room = batch if max_nodes is None else min(batch, max_nodes - nodes)  # the limit exactly
            take, take_lb = boxes.take(room, incumbent.f)
            if not len(take):
                continue
            nodes += len(take)
            boxes.pending = float(take_lb.min())  # off the heap but not yet replaced by their children
            if local_search:
                local.maybe(boxes.lo[take[0]].reshape(lo0.shape), boxes.hi[take[0]].reshape(lo0.shape),
                            2 * nodes, incumbent)
            _branch(ctx, boxes, costs, incumbent, take, take_lb)
            boxes.pending = math.inf
    except (KeyboardInterrupt, SystemError) as exc:  # SystemError: Ctrl-C inside a kernel's call-back
        if not interrupt_in_chain(exc):  # under Python's own handler (minlp_track.core.signals)
            raise
        termination = TerminationCondition.INTERRUPTED
    wall = time.perf_counter() - t0
    bound = _certified(boxes, root, incumbent.f)
    trace.append((wall, incumbent.f, bound, len(boxes)))
    result = _result(window, termination, incumbent, bound, time.perf_counter() - t_start, nodes, boxes,
                     gap_tol)
    return result, BranchBoundTrace(tuple(trace))


BRANCH_AND_BOUND_NAME = "branch and bound on the controls"


def _set_up(window: Window, warm_start: NDArray[np.float64] | None, max_nodes: int | None,
            tangent: bool) -> tuple[BoxContext, _Incumbent, _OpenBoxes]:
    """The box bound's context, the incumbent (the warm start, the root box's centre) and the open
    boxes holding the root box with its bound (unless it is proved to hold no feasible plan)."""
    ctx = BoxContext.of(window, tangent)
    lo0, hi0 = (np.asarray(v, dtype=float) for v in window.control_bounds())
    incumbent = _Incumbent(window, warm_start)
    # a node-limited run stores at most 1 + 2 max_nodes boxes: room for them at once, up to 65,536
    boxes = _OpenBoxes(lo0, hi0, 1024 if max_nodes is None else min(max(1 + 2 * max_nodes, 1), 1 << 16))
    incumbent.consider(((lo0 + hi0) / 2)[None])
    score0 = np.zeros((1, lo0.size))
    lb0, inf0 = box_lower_bounds(ctx, lo0[None], hi0[None], math.inf, score0)
    keep = slice(0, 0 if inf0[0] else 1)
    boxes.push(lo0.ravel()[None][keep], hi0.ravel()[None][keep], lb0[keep], score0[keep])
    return ctx, incumbent, boxes


def _hull_root(window: Window, warm_start: NDArray[np.float64] | None, incumbent: _Incumbent,
               boxes: _OpenBoxes, nodes: int, iterations: int) -> float:
    """The decomposition bound of the window (:func:`minlp_track.exact.hull_bound.hull_bound`,
    from the warm start): its combined per-UAV plan offered to the incumbent; where it proves that
    no plan is feasible (a UAV with no plan it can fly alone) and none is known, the open boxes
    are dropped (the search then reports the window infeasible). Returns the bound."""
    res = hull_bound(window, start=warm_start, node_limit_per_uav=nodes, iterations=iterations)
    if res.plan is not None and res.plan_feasible:
        incumbent.consider(res.plan[None])
    if res.bound > incumbent.f + 1e-9 * abs(incumbent.f):  # a certificate refuted: a bug, never a result
        raise RuntimeError(f"hull bound {res.bound:.9g} above the objective {incumbent.f:.9g} of a plan the "
                           "evaluator accepts")
    if res.bound == math.inf:
        boxes.size = 0
    return res.bound


def _interrupted_in_set_up(wall: float) -> MethodResult:
    """The row of a run stopped before its search began: no plan, no bound."""
    return MethodResult(name=BRANCH_AND_BOUND_NAME, termination=TerminationCondition.INTERRUPTED,
                        solution=SolutionStatus.NONE, objective=None, bound=None, bound_certified=False,
                        wall_s=wall, nodes=0, solver="minlp-track",
                        message="interrupted during the set-up (compiling or bounding the root box): "
                                "no bound yet")


def _result(window: Window, termination: TerminationCondition, incumbent: _Incumbent, bound: float,
            wall: float, nodes: int, boxes: _OpenBoxes, gap_tol: float) -> MethodResult:
    """The run's row: its certified bound (``+inf`` where every box is proved to hold no feasible
    plan) and its incumbent re-checked by the evaluator."""

    def row(solution: SolutionStatus, objective: float | None, bound: float, message: str,
            controls: NDArray[np.float64] | None = None) -> MethodResult:
        return MethodResult(name=BRANCH_AND_BOUND_NAME, termination=termination, solution=solution,
                            objective=objective, bound=bound, bound_certified=True, wall_s=wall, nodes=nodes,
                            solver="minlp-track", message=message, controls=controls)

    if incumbent.x is None:
        if termination is TerminationCondition.INFEASIBLE:
            return row(SolutionStatus.NONE, None, math.inf, "every box is proved to hold no feasible plan")
        return row(SolutionStatus.NONE, None, bound, "no feasible plan found yet")
    check = recheck(window, incumbent.x)
    # infeasible cannot happen (only feasible points are kept), but it would say so if it did
    solution = check.solution(termination is TerminationCondition.OPTIMAL)
    gap = relative_gap(check.objective, bound)
    message = (f"{nodes} boxes branched, {len(boxes)} open; certified gap "
               f"{100 * (gap or 0.0):.3g} % (tolerance {100 * gap_tol:g} %)")
    if boxes.shed_count:
        message += (f"; {boxes.shed_count} boxes shed when the open list was full (their least bound "
                    f"{boxes.floor:.6g} caps the certified bound)")
    if not check.feasible:
        message += f"; violates {check.broken}"
    return row(solution, check.objective, bound, message, incumbent.x)
