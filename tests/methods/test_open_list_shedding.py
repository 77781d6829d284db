"""A full open list is shed, not a stop (issue 25: runs given more time get better bounds).

When the branch and bound's open list reaches ``max_open`` boxes it forgets the boxes whose bound
meets the gap tolerance, then all but a share of least bound; the least bound of the forgotten
boxes is a floor the certified bound never passes. These tests check the bookkeeping against a
direct computation, that the certified bound stays below a known optimum, that a shed run goes on
past the point where the search used to stop, that it still stops at its gap tolerance, and that
an open list emptied after shedding is never reported optimal or infeasible.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from minlp_track.core.status import TerminationCondition
from minlp_track.exact.branch_bound import _OpenBoxes, _stop_reason, branch_and_bound
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions

SAFETY_CAP_S = 600.0


def _filled(rng: np.random.Generator, n: int, d: int = 3) -> tuple[_OpenBoxes, np.ndarray, np.ndarray]:
    boxes = _OpenBoxes(np.zeros(d), np.ones(d), capacity=4)
    lo = rng.uniform(0.0, 1.0, (n, d))
    keys = rng.choice(np.arange(n // 2, dtype=float), n)  # ties on purpose
    boxes.push(lo, lo + 1.0, keys, np.tile(np.arange(d, dtype=float), (n, 1)))
    return boxes, lo, keys


@pytest.mark.parametrize("seed", range(5))
def test_shed_keeps_the_best_boxes_and_the_floor_of_the_others(seed):
    rng = np.random.default_rng(seed)
    n, keep = 200, 60
    boxes, lo, keys = _filled(rng, n)
    cutoff = float(np.quantile(keys, 0.9))
    boxes.shed(keep, cutoff)
    live = np.flatnonzero(keys < cutoff)
    order = live[np.lexsort((live, keys[live]))]  # by bound, then by the row they were stored in
    assert boxes.size == boxes.n == keep
    assert boxes.floor == keys[order[keep]] and boxes.shed_count == len(live) - keep
    popped = [boxes.take(1, math.inf) for _ in range(keep)]
    got_rows = np.array([r[0][0] for r in popped])
    np.testing.assert_array_equal([r[1][0] for r in popped], keys[order[:keep]])  # heap order kept
    np.testing.assert_array_equal(boxes.lo[got_rows], lo[order[:keep]])  # each box with its corners
    np.testing.assert_array_equal(boxes.hi[got_rows], lo[order[:keep]] + 1.0)
    assert boxes.least() == boxes.floor  # heap empty: the floor is what is left to certify


def test_shed_forgets_first_the_boxes_the_gap_tolerance_never_branches():
    boxes, _, keys = _filled(np.random.default_rng(4), 200)
    target = float(np.quantile(keys, 0.8))
    boxes.shed(190, math.inf, target)
    beyond = keys >= target
    assert boxes.size == int((~beyond).sum()) < 190
    assert boxes.floor == float(keys[beyond].min()) >= target  # a gap limit can still be reached
    assert boxes.keys[:boxes.size].max() < target


def test_shed_below_the_limit_forgets_only_pruned_boxes():
    boxes, _, keys = _filled(np.random.default_rng(9), 50)
    boxes.shed(1000, float(np.median(keys)))
    assert boxes.floor == math.inf and boxes.shed_count == 0
    assert boxes.size == int((keys < np.median(keys)).sum())


def test_an_open_list_emptied_after_shedding_is_not_a_proof():
    boxes, _, _ = _filled(np.random.default_rng(3), 20)
    boxes.shed(5, math.inf)
    while len(boxes):
        boxes.take(64, math.inf)
    limits = (SAFETY_CAP_S, 0.0, None)
    assert _stop_reason(boxes, math.inf, boxes.least(), 0.0, 0, limits) is TerminationCondition.MEMORY_LIMIT
    assert _stop_reason(boxes, boxes.floor + 1.0, boxes.floor, 0.0, 0, limits) \
        is TerminationCondition.MEMORY_LIMIT
    # an incumbent at or below the floor: the shed boxes cannot beat it, the search is done
    assert _stop_reason(boxes, boxes.floor, boxes.floor, 0.0, 0, limits) is TerminationCondition.OPTIMAL


def test_reserve_makes_room_for_more_boxes_than_it_holds():
    """A push of more boxes than the store's rows grew the heap but not the store (the compiled
    push then wrote past it: a crash)."""
    boxes, lo, keys = _filled(np.random.default_rng(1), 300)
    assert len(boxes.lo) == len(boxes.hi) == len(boxes.score) == len(boxes.keys) >= 300
    rows, got = boxes.take(300, math.inf)
    np.testing.assert_array_equal(np.sort(got), np.sort(keys))
    np.testing.assert_array_equal(boxes.lo[np.sort(rows)], lo)


def test_a_shed_search_goes_on_and_its_bound_stays_certified(scenario, monkeypatch):
    w = synthetic_window(scenario, 1, 5, LoopOptions(horizon_steps=3))
    exact, _ = branch_and_bound(w, SAFETY_CAP_S, 1e-6, max_nodes=40_000)
    bounds_at_shed: list[float] = []
    real = _OpenBoxes.shed

    def shed(self: _OpenBoxes, keep: int, cutoff: float, target: float = math.inf) -> None:
        bounds_at_shed.append(self.least())
        real(self, keep, cutoff, target)

    monkeypatch.setattr(_OpenBoxes, "shed", shed)
    small, small_trace = branch_and_bound(w, SAFETY_CAP_S, 0.0, max_open=300, max_nodes=6000)
    # the search used to stop at the first full open list; now its bound rises past that point
    assert "shed" in small.message and len(bounds_at_shed) >= 2
    assert small.bound > bounds_at_shed[0]
    assert small.bound <= exact.objective * (1 + 1e-12)
    assert small.bound <= small.objective
    assert small.termination in (TerminationCondition.MEMORY_LIMIT, TerminationCondition.NODE_LIMIT)
    assert small_trace.rows[-1][2] == pytest.approx(small.bound)


def test_a_shed_search_still_stops_at_its_gap_tolerance(scenario):
    """Shedding never keeps a search from its gap tolerance: the boxes it forgets first are those
    whose bound already meets it."""
    w = synthetic_window(scenario, 1, 5, LoopOptions(horizon_steps=3))
    free, _ = branch_and_bound(w, SAFETY_CAP_S, 3e-4, max_nodes=40_000)
    tight, _ = branch_and_bound(w, SAFETY_CAP_S, 3e-4, max_open=300, max_nodes=40_000)
    assert free.termination == tight.termination == TerminationCondition.GAP_LIMIT
    assert "shed" in tight.message
    assert tight.bound <= free.objective * (1 + 1e-12)


@pytest.mark.parametrize(("n_uavs", "step", "seed"), [(1, 3, 11), (2, 7, 12), (2, 15, 13), (3, 9, 14)])
def test_a_shed_bound_is_below_every_sampled_feasible_plan(scenario, n_uavs, step, seed):
    """Shedding as a pruning rule, on new windows (one to three UAVs, steps the other tests do not
    use): the certified bound of a search with a tiny open list is below the objective of every
    feasible plan among 3,000 random ones and below the unlimited search's plan."""
    from minlp_track.problem.objective import evaluate

    w = synthetic_window(scenario, n_uavs, step, LoopOptions(horizon_steps=2))
    shed, _ = branch_and_bound(w, SAFETY_CAP_S, 0.0, max_open=40, max_nodes=1500)
    free, _ = branch_and_bound(w, SAFETY_CAP_S, 0.0, max_nodes=1500)
    lo, hi = (np.asarray(v, dtype=float) for v in w.control_bounds())
    rng = np.random.default_rng(seed)
    plans = lo + (hi - lo) * rng.uniform(size=(3000, *lo.shape))
    ev = evaluate(w, plans)
    feasible = np.asarray(ev.feasible)
    assert feasible.any()
    assert shed.bound <= float(np.min(np.asarray(ev.objective)[feasible])) * (1 + 1e-12)
    if free.objective is not None:
        assert shed.bound <= free.objective * (1 + 1e-12)
    assert "shed" in shed.message  # (the rule was exercised)
