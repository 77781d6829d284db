"""The compiled box bound's shortcuts change no number: a batch is bounded as each box alone
(what a box shares with the one before it is taken over, not recomputed), and the shadow test's
quick refusal of directions outside a wedge agrees with the full wedge test."""

from __future__ import annotations

import numpy as np
import pytest

from minlp_track.exact.branch_bound import BoxContext, box_lower_bounds
from minlp_track.exact.shadows import ShadowSet, window_shadows
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.world.geometry import paired_footprint_distances

WINDOWS = [(1, 5, 5), (2, 8, 3), (3, 15, 2)]


def _siblings(lo: np.ndarray, hi: np.ndarray, rng: np.random.Generator,
              n: int) -> tuple[np.ndarray, np.ndarray]:
    """Random boxes, each followed by its sibling (split at a random control), a copy of itself,
    and a box that differs from it only at the last step: the sharing the search meets."""
    width = (hi - lo) * rng.uniform(0.001, 0.3, (n, 1, 1, 1)) * rng.uniform(0.2, 1.0, (n, *lo.shape))
    b_lo = lo + (hi - lo - width) * rng.uniform(0, 1, (n, *lo.shape))
    b_hi = b_lo + width
    out_lo, out_hi = [], []
    for i in range(n):
        dim = np.unravel_index(rng.integers(lo.size), lo.shape)
        mid = 0.5 * (b_lo[i][dim] + b_hi[i][dim])
        low_hi, high_lo = b_hi[i].copy(), b_lo[i].copy()
        low_hi[dim], high_lo[dim] = mid, mid
        late_hi = b_hi[i].copy()
        late_hi[:, -1, 0] = 0.5 * (b_lo[i][:, -1, 0] + b_hi[i][:, -1, 0])
        out_lo += [b_lo[i], high_lo, high_lo, b_lo[i]]
        out_hi += [low_hi, b_hi[i], b_hi[i], late_hi]
    return np.array(out_lo), np.array(out_hi)


@pytest.mark.parametrize(("n_uavs", "step", "horizon"), WINDOWS)
def test_a_batch_is_bounded_as_each_box_alone(scenario, n_uavs, step, horizon):
    w = synthetic_window(scenario, n_uavs, step, LoopOptions(horizon_steps=horizon))
    ctx = BoxContext.of(w)
    lo, hi = w.control_bounds()
    b_lo, b_hi = _siblings(lo, hi, np.random.default_rng(step), 60)
    lb, infeasible = box_lower_bounds(ctx, b_lo, b_hi)
    alone = [box_lower_bounds(ctx, b_lo[i:i + 1], b_hi[i:i + 1]) for i in range(len(b_lo))]
    assert lb.tolist() == [float(a[0][0]) for a in alone]
    assert infeasible.tolist() == [bool(a[1][0]) for a in alone]
    assert len(set(lb.tolist())) > len(lb) // 2  # the boxes do differ


def _hidden_reference(shadows: ShadowSet, per_disc, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """The wedge and front-triangle test of :mod:`minlp_track.exact.shadows`, written out with
    numpy for every shadow (no quick refusal)."""
    out = np.zeros((len(centres), shadows.n_discs, shadows.n_targets), dtype=bool)
    for g, per_j in enumerate(per_disc):
        for j, ss in enumerate(per_j):
            for s in ss:
                d = centres[:, g] - s.target_xy
                dist = np.linalg.norm(d, axis=-1)
                a_c = np.arctan2(s.axis[0] * d[:, 1] - s.axis[1] * d[:, 0], d @ s.axis)
                half = np.arcsin(np.clip(radii[:, g] / np.where(dist > 0, dist, 1.0), 0.0, 1.0))
                ok = (dist > radii[:, g]) & (a_c - half > s.lo) & (a_c + half < s.hi)
                first = np.zeros(len(d), dtype=int)
                for tri in s.front:
                    ok &= paired_footprint_distances(centres[:, g], [tri], first) > radii[:, g]
                out[:, g, j] |= ok
    return out


@pytest.mark.parametrize("step", [3, 9, 15, 21])
def test_shadow_test_with_its_quick_refusal_equals_the_wedge_test(scenario, step):
    w = synthetic_window(scenario, 1, step, LoopOptions(horizon_steps=4))
    per_disc = window_shadows(w)[0]
    shadows = ShadowSet.of(per_disc)
    rng = np.random.default_rng(step)
    # discs around the targets' predicted positions, out to beyond the buildings
    tgt = np.swapaxes(w.predicted_xyz[:, 1:, :2], 0, 1)  # (H, J, 2)
    pick = rng.integers(w.n_targets, size=(3000, w.horizon_steps))
    ang = rng.uniform(0, 2 * np.pi, pick.shape)
    rad = rng.uniform(0, 400, pick.shape)
    centres = tgt[np.arange(w.horizon_steps), pick] + np.stack([rad * np.cos(ang), rad * np.sin(ang)], -1)
    radii = rng.uniform(0, 30, pick.shape) * (rng.random(pick.shape) < 0.9)
    got = shadows.hidden(centres, radii, w.n_targets)
    want = _hidden_reference(shadows, per_disc, centres, radii)
    assert want.sum() > 100  # many discs are proved hidden
    assert np.array_equal(got, want)


def test_open_boxes_pop_in_the_order_of_pythons_heap():
    """The compiled heap is Python's heapq algorithm on (bound, row): equal bounds (common: a
    child inherits its parent's) come off in row order, pruned boxes are dropped on the way."""
    import heapq

    from minlp_track.exact.branch_bound import _OpenBoxes

    rng = np.random.default_rng(5)
    boxes, ref = _OpenBoxes(np.zeros(4), np.ones(4)), []
    popped, want, n_rows = [], [], 0
    for step in range(300):
        bounds = rng.integers(0, 40, rng.integers(0, 9)).astype(float)  # many ties
        lo = rng.random((len(bounds), 4))
        boxes.push(lo, lo + 1.0, bounds, np.zeros_like(lo))
        for b in bounds:
            heapq.heappush(ref, (float(b), n_rows))
            n_rows += 1
        cutoff = 35.0 if step % 3 else np.inf
        take, take_lb = boxes.take(int(rng.integers(1, 6)), cutoff)
        popped += list(zip(take_lb.tolist(), take.tolist(), strict=True))
        while ref and len(want) < len(popped):
            b, r = heapq.heappop(ref)
            if b < cutoff:
                want.append((b, r))
    assert len(popped) > 300 and popped == want
