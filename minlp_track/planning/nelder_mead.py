r"""Planners: the paper's multi-start Nelder–Mead heuristic (Section III), behind one interface.

Every planner takes a :class:`~minlp_track.problem.window.Window` and an explicit random generator and
returns a :class:`PlanResult` whose numbers come from the window's evaluator
(:func:`minlp_track.problem.objective.evaluate`), never from the planner's own bookkeeping.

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

import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kernels import search as kplan
from ..problem.objective import CONSTRAINTS, WindowArrays, no_information_objective
from ..problem.window import Window
from ..world.dynamics import loiter_violation
from .base import ControlEncoding, PlanResult, result_from_evaluation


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
        >>> from minlp_track.examples import synthetic_window
        >>> from minlp_track.loop.simulation import LoopOptions
        >>> from minlp_track.planning.nelder_mead import NelderMeadPlanner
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
    and keeps the best point seen. Compiled (:func:`minlp_track.kernels.search.penalised_batch`,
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
        # the kernels of the window's rule (a discrete run never compiles the continuous ones)
        if window.continuous:
            self._batch = kplan.penalised_batch_continuous
            self._lockstep = kplan.nelder_mead_lockstep_continuous
        else:
            self._batch, self._lockstep = kplan.penalised_batch, kplan.nelder_mead_lockstep

    def __call__(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        f: NDArray[np.float64] = self._batch(np.ascontiguousarray(z, dtype=float), *self._problem)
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
        (:func:`minlp_track.kernels.search.nelder_mead_lockstep` or its continuous entry)."""
        best_f = np.array([self.best_f])
        best_z = self.best_z.copy()
        self.evaluations = int(self._lockstep(
            simplex, values, int(budget), int(self.evaluations), float(xatol), float(fatol),
            *self._problem, best_z, best_f))
        self.best_f, self.best_z = float(best_f[0]), best_z


