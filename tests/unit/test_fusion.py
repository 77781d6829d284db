"""Fusion (10)–(11), covariance intersection, neighbours and the fused picture."""

from __future__ import annotations

import numpy as np
import pytest

from minlp_track.estimation.fusion import (
    Message,
    covariance_intersection,
    exchange,
    fuse_picture,
    information_fusion,
    neighbours,
)
from minlp_track.estimation.tracking import Track, covariance_determinant, kf_update


def _spd(rng: np.random.Generator, n: int = 4) -> np.ndarray:
    a = rng.normal(size=(n, n))
    return a @ a.T + n * np.eye(n)


def test_information_fusion_of_independent_estimates_equals_sequential_updates():
    rng = np.random.default_rng(4)
    m0, p0 = rng.normal(size=4), _spd(rng)
    zs = [rng.normal(size=4) for _ in range(3)]
    rs = [_spd(rng) for _ in range(3)]
    m, p = m0, p0
    for z, r in zip(zs, rs, strict=True):
        m, p = kf_update(m, p, z, r, h=np.eye(4))
    mf, pf = information_fusion([m0, *zs], [p0, *rs])
    np.testing.assert_allclose(pf, p, rtol=1e-10)
    np.testing.assert_allclose(mf, m, rtol=1e-10, atol=1e-12)


def test_covariance_intersection_is_optimal_and_never_worse_than_its_inputs():
    rng = np.random.default_rng(5)
    means, covs = rng.normal(size=(2, 4)), np.array([_spd(rng), _spd(rng)])
    _, cov, w = covariance_intersection(means, covs)
    assert w.sum() == pytest.approx(1.0) and np.all(w >= 0)
    grid = np.linspace(0, 1, 2001)
    dets = [np.linalg.det(np.linalg.inv(a * np.linalg.inv(covs[0]) + (1 - a) * np.linalg.inv(covs[1])))
            for a in grid]
    assert np.linalg.det(cov) <= min(dets) * (1 + 1e-6)
    assert np.linalg.det(cov) <= min(np.linalg.det(c) for c in covs) * (1 + 1e-9)
    _, c1, _ = covariance_intersection(means[:1].repeat(2, 0), covs[:1].repeat(2, 0))
    np.testing.assert_allclose(c1, covs[0], rtol=1e-8)


def test_covariance_intersection_stays_consistent_under_correlation_where_the_sum_does_not():
    """Two estimates sharing most of their error: CI's covariance bounds the actual error; (10) does not."""
    rng = np.random.default_rng(6)
    n = 40_000
    common = rng.normal(size=(n, 2)) * 3.0
    e1 = common + rng.normal(size=(n, 2)) * 0.5
    e2 = common + rng.normal(size=(n, 2)) * 0.5
    p = np.cov(e1.T)  # each estimate's own (correct) covariance
    _, cov_ci, w = covariance_intersection(np.zeros((2, 2)), np.array([p, p]))
    _, cov_sum = information_fusion(np.zeros((2, 2)), np.array([p, p]))
    err = w[0] * e1 + w[1] * e2  # equal covariances: the weights are applied to the errors
    actual = np.cov(err.T)
    assert np.linalg.eigvalsh(cov_ci - actual).min() > -1e-2 * np.trace(actual)
    assert np.linalg.eigvalsh(cov_sum - np.cov((0.5 * (e1 + e2)).T)).min() < 0


def test_neighbours_within_each_uavs_own_radius():
    xy = np.array([[0.0, 0.0], [100.0, 0.0], [250.0, 0.0]])
    n = neighbours(xy, np.array([120.0, 160.0, 50.0]))
    assert n.tolist() == [[True, True, False], [True, True, True], [False, False, True]]
    assert not np.array_equal(n, n.T)  # radii differ: 1 hears 2, 2 does not hear 1


def _track(j: int, var: float, step: int, mean: float = 0.0) -> Track:
    return Track(j, np.full(4, mean), var * np.eye(4), step)


def test_fused_picture_follows_the_stated_rule():
    step = 10
    own = Message(0, step, (0, 0), {0: _track(0, 4.0, step, 1.0), 1: _track(1, 9.0, 8)},
                  measured=frozenset({0}))
    nb = Message(1, step, (50, 0), {0: _track(0, 4.0, step, 3.0), 1: _track(1, 1.0, 9),
                                     2: _track(2, 1.0, 5)}, measured=frozenset({0}))
    picture = fuse_picture([own, nb], step, "information", drop_after_steps=3)
    # target 0: both measured it: information sum (10)-(11)
    np.testing.assert_allclose(picture[0].cov, 2.0 * np.eye(4))
    np.testing.assert_allclose(picture[0].mean, np.full(4, 2.0))
    assert picture[0].last_info_step == step
    # target 1: nobody measured it now: the freshest track held (the neighbour's, step 9)
    assert picture[1].last_info_step == 9
    assert covariance_determinant(picture[1].cov) == pytest.approx(1.0)
    # target 2: last information 5 steps ago: dropped
    assert 2 not in picture
    ci = fuse_picture([own, nb], step, "covariance_intersection")
    assert covariance_determinant(ci[0].cov) >= covariance_determinant(picture[0].cov)


def test_exchange_delivers_own_message_first_and_only_from_neighbours():
    msgs = [Message(k, 0, (100.0 * k, 0.0), {}) for k in range(3)]
    received = exchange(msgs, neighbours(np.array([m.xy_m for m in msgs]), 150.0))
    assert [[m.sender for m in r] for r in received] == [[0, 1], [1, 0, 2], [2, 1]]


def test_unknown_fusion_rule_is_rejected():
    with pytest.raises(ValueError, match="rule = 'average'"):
        fuse_picture([Message(0, 0, (0, 0), {})], 0, "average")
