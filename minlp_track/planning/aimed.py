"""The aimed planner: multi-start Nelder–Mead with starts aimed at the targets and a per-UAV
polish (the census's answer to where the paper's heuristic fails)."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..problem.window import Window
from ..world.dynamics import dubins_step
from .base import ControlEncoding, PlanResult, result_from_evaluation
from .nelder_mead import NelderMeadPlanner, SearchObjective, first_simplices, random_simplices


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

    What the census shows (``minlp-track census``, docs/results.md, "The census"): where the heuristic is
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
