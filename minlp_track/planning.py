r"""Planners: the paper's multi-start Nelder–Mead heuristic (Section III), behind one interface.

Every planner takes a :class:`~minlp_track.window.Window` and an explicit random generator and
returns a :class:`PlanResult` whose numbers come from the window's evaluator
(:func:`minlp_track.objective.evaluate`), never from the planner's own bookkeeping.

Multi-start Nelder–Mead
-----------------------
*Solution.* One point of the search space is a complete plan for the window: the controls of UAV
i and of all its neighbours (``n = 2·U·H`` numbers, less the pinned ones).

*Constraint handling.* Feasible by construction for (5)–(6): each control is
:math:`c = \ell + (u-\ell)\,(1 + \sin z)/2` of an unconstrained :math:`z`, so every simplex vertex
respects the speed and heading-change bounds. The remaining constraints — separation (7), buildings
(8)–(9) and the arcs between samples — by a feasibility-first penalty: an infeasible plan scores
:math:`\bar F\,(1 + v)`, with :math:`v` its total violation and :math:`\bar F` the no-information
objective, which every feasible plan's objective is below. So any feasible plan beats any
infeasible one, and among infeasible plans less violation is better — building, arc and loiter
violations weighted 1000 times separation, so a fallback plan gives up separation first.

*Starts.* Start 0 is the warm start: each UAV's last shared plan, shifted by one step (or the
plan a higher-priority neighbour committed to this step), straight flight at the current speed
for a UAV without one; starts 1 and 2 keep those plans and let the other UAVs loiter at minimum
speed, turning hard towards their clearer loiter circle, then the reverse (feasible from any
state with a clear circle); the other starts are uniform random plans.
Around each start a random non-degenerate simplex is built: the start plus ``initial_step``
times the columns of a random orthogonal matrix. Each start runs one
complete Nelder–Mead descent (adaptive coefficients of Gao & Han, 2012, for dimension n), all
starts advancing in lockstep so that every step evaluates one batch; the best plan seen over all
starts is kept. It is never worse than the warm start, which is evaluated first.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from .dynamics import dubins_step, loiter_violation
from .kernels import planner as kplan
from .objective import CONSTRAINTS, WindowArrays, evaluate, no_information_objective
from .status import SolutionStatus
from .window import Window


@dataclass(frozen=True, eq=False)
class PlanResult:
    """One planner's answer for one window, as re-checked by the evaluator.

    ``solution`` is :attr:`~minlp_track.status.SolutionStatus.FEASIBLE` (every constraint within
    the evaluator's tolerance) or :attr:`~minlp_track.status.SolutionStatus.INFEASIBLE` (the
    least-violating plan found is returned, with its violations). A planner always returns a
    plan; :class:`minlp_track.exact.results.MethodResult` is the record of one method's row in a
    gap report, :func:`minlp_track.exact.results.from_plan` converts.
    """

    method: str
    solution: SolutionStatus
    objective: float
    violations: dict[str, float]
    controls: NDArray[np.float64]  # (U, H, 2)
    xy: NDArray[np.float64]  # (U, H+1, 2)
    evaluations: int
    wall_s: float
    message: str = ""
    extra: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "solution", SolutionStatus(self.solution))

    @property
    def feasible(self) -> bool:
        """The evaluator accepts the plan."""
        return self.solution.has_plan


class Planner(Protocol):
    """Anything that plans a window: the heuristic (:class:`NelderMeadPlanner`) and the exact
    methods (:class:`minlp_track.exact.ExactPlanner`, SCIP or the branch and bound)."""

    @property
    def name(self) -> str: ...

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult: ...


def result_from_evaluation(method: str, window: Window, controls: NDArray[np.float64],
                           evaluations: int, wall_s: float, message: str = "") -> PlanResult:
    """Re-check ``controls`` with the evaluator and wrap the verdict (used by every planner)."""
    ev = evaluate(window, controls)
    viol = {k: float(v[0]) for k, v in ev.violations.items()}
    status = SolutionStatus.FEASIBLE if bool(ev.feasible[0]) else SolutionStatus.INFEASIBLE
    return PlanResult(method, status, float(ev.objective[0]), viol, np.array(controls, dtype=float),
                      ev.xy[0], evaluations, wall_s, message)


class ControlEncoding:
    """Map between the search's free variables z (unconstrained) and full control arrays
    ``(U, H, 2)``: :math:`c = \\ell + (u-\\ell)(1 + \\sin z)/2` of the controls that are not pinned.
    ``bounds = (lo, hi)``, each ``(U, H, 2)``, narrows the window's control bounds to a box inside
    them (the branch and bound's local search); controls of zero width are pinned."""

    def __init__(self, window: Window, bounds: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None
                 ) -> None:
        lo, hi = window.control_bounds() if bounds is None else (np.asarray(b, dtype=float) for b in bounds)
        self.lo, self.hi = lo, hi
        self.free = (hi - lo) > 0  # pinned (fixed) controls are not variables
        self.n = int(self.free.sum())
        self.free_index = np.flatnonzero(self.free.ravel()).astype(np.int64)  # flat, C order
        self.span = np.ascontiguousarray((hi - lo)[self.free], dtype=float)

    def decode(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """``z (..., n)`` → controls ``(..., U, H, 2)`` within bounds."""
        out = np.broadcast_to(self.lo, (*z.shape[:-1], *self.lo.shape)).copy()
        span = (self.hi - self.lo)[self.free]
        out[..., self.free] = self.lo[self.free] + span * (1.0 + np.sin(z)) / 2.0
        return out

    def encode(self, controls: NDArray[np.float64]) -> NDArray[np.float64]:
        c = np.asarray(controls, dtype=float)[..., self.free]
        span = (self.hi - self.lo)[self.free]
        return np.arcsin(np.clip(2.0 * (c - self.lo[self.free]) / span - 1.0, -1.0, 1.0))


@dataclass(frozen=True)
class NelderMeadPlanner:
    """The paper's multi-start simplex downhill method (see the module docstring).

    Parameters
    ----------
    starts:
        Number of complete Nelder–Mead descents (the paper's multi-start iterations).
    max_evaluations:
        Evaluation budget over all starts together (the initial simplices included).
    initial_step:
        Size of each random initial simplex in z (radians of the sine map; π/2 spans a bound).
    xatol, fatol:
        A start stops when its simplex is smaller than ``xatol`` in z and its values differ by
        less than ``fatol`` relative to the best.
    warm_start:
        Use the window's shifted shared plans as start 0 when available.
    """

    starts: int = 8
    max_evaluations: int = 1200
    initial_step: float = 0.6
    xatol: float = 1e-3
    fatol: float = 1e-6
    warm_start: bool = True
    name: str = "nelder-mead"

    def __post_init__(self) -> None:
        if self.starts < 1:
            raise ValueError(f"starts = {self.starts!r}: must be >= 1")
        if self.max_evaluations < 1:
            raise ValueError(f"max_evaluations = {self.max_evaluations!r}: must be >= 1")
        if not self.initial_step > 0:
            raise ValueError(f"initial_step = {self.initial_step!r}: must be > 0")

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        """The best plan for ``window`` over all starts, as re-checked by the evaluator.

        Every random draw (random starts, simplices) comes from ``rng``: the same generator state
        gives the same plan.

        Examples
        --------
        >>> import numpy as np
        >>> from minlp_track import default_scenario
        >>> from minlp_track.simulation import LoopOptions, synthetic_window
        >>> from minlp_track.planning import NelderMeadPlanner
        >>> w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=3))
        >>> res = NelderMeadPlanner(starts=4, max_evaluations=400).plan(w, np.random.default_rng(0))
        >>> res.feasible, res.controls.shape, res.evaluations <= 400
        (True, (1, 3, 2), True)
        """
        t0 = time.perf_counter()
        enc = ControlEncoding(window)
        counter = SearchObjective(window, enc)
        if enc.n == 0:  # everything pinned: nothing to choose
            best = enc.decode(np.zeros(0))
            return result_from_evaluation(self.name, window, best, 1, time.perf_counter() - t0)

        x0 = self.start_points(window, enc, rng)
        simplex = random_simplices(x0, self.initial_step, rng)
        first_simplices(counter, simplex, self.max_evaluations, self.xatol, self.fatol)
        best = enc.decode(counter.best_z)
        res = result_from_evaluation(self.name, window, best, counter.evaluations,
                                     time.perf_counter() - t0)
        return PlanResult(res.method, res.solution, res.objective, res.violations, res.controls, res.xy,
                          res.evaluations, res.wall_s,
                          "" if res.feasible else "no feasible plan found: least violation returned",
                          {"starts": float(len(x0)), "no_information_objective": float(counter.cap)})

    def start_points(self, window: Window, enc: ControlEncoding, rng: np.random.Generator
                     ) -> NDArray[np.float64]:
        """The starts of the module docstring, in z: ``(starts, n)`` (warm start first)."""
        lo, hi = window.control_bounds()
        # start 0: every UAV's shared plan where it has one (feasible for it by recursion),
        # straight ahead at its current speed where not
        straight = np.zeros_like(lo)
        straight[..., 0] = np.array([u.speed_mps for u in window.uavs])[:, None]
        straight = np.clip(straight, lo, hi)
        has_prior = np.array([self.warm_start and u.prior_controls is not None for u in window.uavs])
        prior = straight.copy()
        for a, u in enumerate(window.uavs):
            if has_prior[a]:
                prior[a] = np.clip(np.asarray(u.prior_controls, dtype=float), lo[a], hi[a])
        first = prior
        # loiter: minimum speed, hard turn, each UAV towards its clearer circle, then the reverse
        # (pinned steps stay pinned)
        uavs = window.uavs
        per_dir = np.stack([loiter_violation(
            window.buildings, window.area_m, np.array([u.xy_m for u in uavs]),
            np.array([u.heading_rad for u in uavs]), np.array([u.altitude_m for u in uavs]),
            np.array([u.speed_min_mps for u in uavs]), np.array([u.heading_change_max_rad for u in uavs]),
            window.dt_s, window.arc_margin_m, per_direction=True)])[0]
        sign = np.where(per_dir[:, 0] <= per_dir[:, 1], 1.0, -1.0)[:, None]  # (U, 1)
        fixed = [first]
        for s in (sign, -sign):
            loiter = np.clip(np.stack([lo[..., 0], s * hi[..., 1]], axis=-1), lo, hi)
            loiter = np.where(hi - lo > 0, loiter, lo)
            fixed.append(np.where(has_prior[:, None, None], prior, loiter))  # keep known plans
        fixed = fixed[: self.starts]
        rand = rng.uniform(lo, hi, size=(self.starts - len(fixed), *lo.shape))
        return np.concatenate([enc.encode(np.array(fixed)), enc.encode(rand)], axis=0)


def random_simplices(x0: NDArray[np.float64], step: float, rng: np.random.Generator) -> NDArray[np.float64]:
    """``(S, n+1, n)``: around each start ``x0 (S, n)`` a random non-degenerate simplex, the
    start plus ``step`` times the columns of a random orthogonal matrix (drawn from ``rng``)."""
    n = x0.shape[1]
    q, _ = np.linalg.qr(rng.normal(size=(len(x0), n, n)))
    return np.ascontiguousarray(np.concatenate([x0[:, None, :], x0[:, None, :] + step * np.swapaxes(q, 1, 2)],
                                               axis=1))


def first_simplices(counter: SearchObjective, simplex: NDArray[np.float64], budget: int, xatol: float,
                    fatol: float) -> None:
    """Evaluate the simplices ``(S, n+1, n)`` and descend from them until ``counter`` has spent
    ``budget`` evaluations in all; a budget smaller than the simplices evaluates their first
    vertices only (the warm start first), and no descent."""
    n_s, n1, n = simplex.shape
    room = min(n_s * n1, max(budget - counter.evaluations, 0))
    values = np.full((n_s, n1), np.inf)
    values.reshape(-1)[:room] = counter(simplex.reshape(-1, n)[:room])
    if room == n_s * n1:
        counter.descend(simplex, values, budget, xatol, fatol)


SAFETY_WEIGHT = {"(8)-(9) buildings": 1e3, "arcs between samples": 1e3,
                 "terminal loiter circle": 1e3, "area of operations": 1e2}


class SearchObjective:
    """The planner's penalised objective over z, batched (module docstring): a feasible plan
    scores its objective, an infeasible one ``cap (1 + v)``, ``v`` its violations weighted by
    :data:`SAFETY_WEIGHT` and ``cap`` just above the no-information objective. Counts evaluations
    and keeps the best point seen. Compiled (:func:`minlp_track.kernels.planner.penalised_batch`,
    on the evaluator's per-plan kernels); :meth:`descend` runs the lock-step Nelder–Mead on it."""

    def __init__(self, window: Window, enc: ControlEncoding | None = None, cap: float | None = None) -> None:
        enc = enc or ControlEncoding(window)
        cap = no_information_objective(window) * (1 + 1e-9) + 1e-300 if cap is None else cap
        self.window, self.enc, self.cap = window, enc, cap
        self.evaluations = 0
        self.best_f = np.inf
        self.best_z = np.zeros(enc.n)
        arrays = WindowArrays.of(window)
        self._weights = np.array([SAFETY_WEIGHT.get(name, 1.0) for name in CONSTRAINTS])
        self._problem = (np.ascontiguousarray(enc.lo.ravel()), enc.span, enc.free_index,
                         window.n_uavs, window.horizon_steps, arrays.ev, arrays.cons, self._weights,
                         float(cap))

    def __call__(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        f: NDArray[np.float64] = kplan.penalised_batch(np.ascontiguousarray(z, dtype=float),
                                                       *self._problem)
        self.evaluations += len(z)
        if len(f):
            k = int(np.argmin(f))
            if f[k] < self.best_f:
                self.best_f, self.best_z = float(f[k]), np.array(z[k], dtype=float)
        return f

    def descend(self, simplex: NDArray[np.float64], values: NDArray[np.float64], budget: int,
                xatol: float, fatol: float) -> None:
        """Nelder–Mead on every simplex ``(S, n+1, n)`` (values ``(S, n+1)``) in lock step, in
        place, until ``budget`` evaluations in all or convergence
        (:func:`minlp_track.kernels.planner.nelder_mead_lockstep`)."""
        best_f = np.array([self.best_f])
        best_z = self.best_z.copy()
        self.evaluations = int(kplan.nelder_mead_lockstep(
            simplex, values, int(budget), int(self.evaluations), float(xatol), float(fatol),
            *self._problem, best_z, best_f))
        self.best_f, self.best_z = float(best_f[0]), best_z


def pursuit_plans(window: Window, base: NDArray[np.float64], speed_shares: tuple[float, ...]
                  ) -> NDArray[np.float64]:
    """``(U·J·len(speed_shares), U, H, 2)``: for every UAV a, target j and speed share σ, the plan
    ``base`` with UAV a's free steps replaced by pure pursuit of target j's predicted position —
    at each step the heading change that points it at where j will be one step later (clipped to
    the turn limit), at speed :math:`S^{min} + σ (S^{max} - S^{min})`. Pinned steps stay pinned."""
    lo, hi = window.control_bounds()
    goal = window.predicted_mean[..., :2]  # (J, H+1, 2)
    out = []
    for a, u in enumerate(window.uavs):
        for j in range(window.n_targets):
            for share in speed_shares:
                c = base.copy()
                xy, th = np.array(u.xy_m, dtype=float), float(u.heading_rad)
                for k in range(window.horizon_steps):
                    if hi[a, k, 1] > lo[a, k, 1]:
                        d = goal[j, k + 1] - xy
                        turn = (math.atan2(d[1], d[0]) - th + math.pi) % (2 * math.pi) - math.pi
                        c[a, k, 0] = lo[a, k, 0] + share * (hi[a, k, 0] - lo[a, k, 0])
                        c[a, k, 1] = min(max(turn, lo[a, k, 1]), hi[a, k, 1])
                    xy, th_next = dubins_step(xy, th, c[a, k, 0], c[a, k, 1], window.dt_s)
                    th = float(th_next)
                out.append(c)
    return np.array(out).reshape(-1, *base.shape)


def steady_turn_plans(window: Window, base: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(6·U, U, H, 2)``: for every UAV, the plan ``base`` with its free steps replaced by a
    steady hard left turn, straight flight or a hard right turn, at minimum and at maximum speed
    (the heuristic's loiter starts leave a UAV with a shared plan on that plan). Pinned steps stay."""
    lo, hi = window.control_bounds()
    free = hi[..., 1] > lo[..., 1]  # (U, H)
    out = []
    for a in range(window.n_uavs):
        for turn in (-1.0, 0.0, 1.0):
            for speed in (lo[a, :, 0], hi[a, :, 0]):
                c = base.copy()
                c[a, free[a], 0] = speed[free[a]]
                c[a, free[a], 1] = np.clip(turn * hi[a, free[a], 1], lo[a, free[a], 1], hi[a, free[a], 1])
                out.append(c)
    return np.array(out).reshape(-1, *base.shape)


@dataclass(frozen=True)
class AimedPlanner:
    """Multi-start Nelder–Mead with starts aimed at the targets and a per-UAV polish: the census's
    answer to where the paper's heuristic fails.

    What the census shows (``minlp-track census``, README "The census"): where the heuristic is
    proved far from the optimum, the better plan mostly sees a target the heuristic's never sees,
    or sees it once more — one sighting of a target whose covariance has grown cuts its
    determinant several times over — and in windows of several UAVs the joint descent in
    2·U·H dimensions stops short. The objective is flat while a target stays out of sight, so a
    random start rarely finds the way to it. Hence:

    1. *Starts.* The heuristic's warm start and two loiter starts; the best ``aimed_starts`` of
       the candidates :func:`pursuit_plans` (every UAV after every target, at the
       ``speed_shares``) and :func:`steady_turn_plans`, each evaluated once (at most a quarter of
       the joint budget); the heuristic's random starts for the rest of the ``starts``.
    2. *Joint descent.* The heuristic's lock-step Nelder–Mead from those starts, with
       ``1 - polish_share`` of the evaluation budget (the evaluations of step 1 included).
    3. *Polish per UAV.* For each UAV in turn (the owner first), a Nelder–Mead descent in its own
       2·H controls only, the others held at the best plan, from a simplex of ``polish_step``
       around it; the rest of the budget, shared equally.

    The total is at most ``max_evaluations``, every draw comes from ``rng``, and the plan is never
    worse than the warm start (evaluated first). Same interface and re-check as the heuristic.
    """

    starts: int = 8
    max_evaluations: int = 1200
    aimed_starts: int = 3
    polish_share: float = 0.4
    speed_shares: tuple[float, ...] = (1.0, 0.5)
    initial_step: float = 0.6
    polish_step: float = 0.3
    xatol: float = 1e-3
    fatol: float = 1e-6
    name: str = "aimed"

    def __post_init__(self) -> None:
        NelderMeadPlanner(self.starts, self.max_evaluations, self.initial_step)  # the shared checks
        if not 0.0 <= self.polish_share < 1.0:
            raise ValueError(f"polish_share = {self.polish_share!r}: must be in [0, 1)")
        if not self.speed_shares or not all(0.0 <= v <= 1.0 for v in self.speed_shares):
            raise ValueError(f"speed_shares = {self.speed_shares!r}: need shares in [0, 1]")
        if not self.polish_step > 0:
            raise ValueError(f"polish_step = {self.polish_step!r}: must be > 0")

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        """The best plan for ``window`` (see the class docstring), re-checked by the evaluator."""
        t0 = time.perf_counter()
        enc = ControlEncoding(window)
        counter = SearchObjective(window, enc)
        if enc.n == 0:
            return result_from_evaluation(self.name, window, enc.decode(np.zeros(0)), 1,
                                          time.perf_counter() - t0)
        joint = max(round((1.0 - self.polish_share) * self.max_evaluations), 1)
        starts = self._starts(window, enc, counter, rng, joint)
        first_simplices(counter, random_simplices(starts, self.initial_step, rng), joint, self.xatol,
                        self.fatol)
        best = enc.decode(counter.best_z)
        spent = counter.evaluations
        best, spent = self._polish(window, best, counter.best_f, counter.cap, rng,
                                   self.max_evaluations - spent, spent)
        res = result_from_evaluation(self.name, window, best, spent, time.perf_counter() - t0)
        return PlanResult(res.method, res.solution, res.objective, res.violations, res.controls, res.xy,
                          res.evaluations, res.wall_s,
                          "" if res.feasible else "no feasible plan found: least violation returned",
                          {"starts": float(len(starts)), "no_information_objective": float(counter.cap)})

    def _starts(self, window: Window, enc: ControlEncoding, counter: SearchObjective,
                rng: np.random.Generator, budget: int) -> NDArray[np.float64]:
        """Step 1: the starts, in z (the warm and loiter starts first)."""
        base = NelderMeadPlanner(self.starts, self.max_evaluations, self.initial_step)
        x0 = base.start_points(window, enc, rng)
        fixed = min(3, len(x0))
        aimed = min(self.aimed_starts, self.starts - fixed)
        randoms = x0[fixed:self.starts - aimed]
        first = enc.decode(x0[0])
        pool = enc.encode(np.concatenate([pursuit_plans(window, first, self.speed_shares),
                                          steady_turn_plans(window, first)]))
        pool = pool[: max(budget // 4 - fixed, 0)]  # at most a quarter of the joint budget
        if len(pool) > aimed:
            values = counter(np.concatenate([x0[:fixed], pool]))[fixed:]
            pool = pool[np.argsort(values, kind="stable")[:aimed]]
        return np.concatenate([x0[:fixed], pool, randoms])

    def _polish(self, window: Window, best: NDArray[np.float64], best_f: float, cap: float,
                rng: np.random.Generator, budget: int, spent: int) -> tuple[NDArray[np.float64], int]:
        """Step 3: per-UAV descents from ``best`` (value ``best_f``) with ``budget`` evaluations."""
        lo, hi = window.control_bounds()
        per_uav = budget // window.n_uavs
        for a in range(window.n_uavs):
            if per_uav < 2:
                break
            b_lo, b_hi = best.copy(), best.copy()
            b_lo[a], b_hi[a] = lo[a], hi[a]
            enc = ControlEncoding(window, (b_lo, b_hi))
            if enc.n == 0 or per_uav < enc.n + 1:
                continue
            block = SearchObjective(window, enc, cap)
            simplex = random_simplices(enc.encode(best)[None], self.polish_step, rng)
            fvals = block(simplex.reshape(-1, enc.n)).reshape(1, enc.n + 1)
            block.descend(simplex, fvals, per_uav, self.xatol, self.fatol)
            spent += block.evaluations
            if block.best_f < best_f:
                best, best_f = enc.decode(block.best_z), block.best_f
        return best, spent


#: The exact methods that can fly the closed loop (:class:`minlp_track.exact.ExactPlanner`).
EXACT_PLANNERS = ("scip", "bnb")
