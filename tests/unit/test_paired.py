"""The paired bootstrap of ``compare`` against independent references: an exact enumeration of
every resample, the coverage on normal data, identical planners, the sign convention and the
per-run metrics' definitions."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from minlp_track.studies.paired import bootstrap_mean_interval, paired_difference, run_summaries


def _exact_bootstrap_means(d: np.ndarray) -> np.ndarray:
    """The mean of every one of the n^n equally likely resamples (the exact bootstrap distribution)."""
    n = len(d)
    return np.array([d[list(idx)].mean() for idx in itertools.product(range(n), repeat=n)])


@pytest.mark.parametrize("d", [[0.3, -1.2, 2.5, 0.0], [1.0, 1.0, 4.0, -3.0], [-2.0, -0.5, -0.1, 7.0]])
def test_interval_ends_are_the_exact_bootstrap_quantiles(d):
    d = np.asarray(d)
    exact = _exact_bootstrap_means(d)
    assert len(exact) == 4**4
    low, high = bootstrap_mean_interval(d, np.random.default_rng(1), resamples=10_000)
    # where each end falls in the exact distribution: its CDF there brackets 2.5 % (97.5 %); the
    # Monte-Carlo quantile's CDF position has a standard deviation of sqrt(0.025 * 0.975 / 1e4) = 0.0016
    tol = 0.01
    for end, q in ((low, 0.025), (high, 0.975)):
        below, at_or_below = np.mean(exact < end - 1e-12), np.mean(exact <= end + 1e-12)
        assert below <= q + tol and at_or_below >= q - tol, (end, q, below, at_or_below)
    assert low <= d.mean() <= high


def test_interval_is_not_the_plain_range_of_the_data():
    # a wrong quantile (the min and max of the resampled means, or of the data) fails the test above;
    # here the 95 % interval is strictly inside the range of the exact resampled means
    d = np.array([0.3, -1.2, 2.5, 0.0])
    exact = _exact_bootstrap_means(d)
    low, high = bootstrap_mean_interval(d, np.random.default_rng(2))
    assert exact.min() < low and high < exact.max()


def test_coverage_on_normal_data_is_near_95_percent():
    # 400 data sets of 30 normal values with mean 1.5: the interval should cover 1.5 in about 95 %
    # of them (the percentile bootstrap covers a little less for small n: about 94 % at n = 30)
    rng = np.random.default_rng(20261222)
    trials, n, mu = 400, 30, 1.5
    covered = 0
    for _ in range(trials):
        d = rng.normal(mu, 2.0, n)
        low, high = bootstrap_mean_interval(d, rng, resamples=2_000)
        covered += low <= mu <= high
    sd = math.sqrt(trials * 0.95 * 0.05)  # binomial standard deviation of the count: 4.4
    undercoverage = 0.015 * trials  # the percentile bootstrap's known shortfall at n = 30
    assert 0.95 * trials - undercoverage - 4 * sd <= covered <= 0.95 * trials + 4 * sd, covered


def test_identical_planners_give_zero_width_and_all_ties():
    x = np.array([3e9, 1e10, 7.0, 42.0])
    res = paired_difference("final_metric_m4", x, x.copy(), np.random.default_rng(0))
    assert (res.low, res.high, res.mean_difference) == (0.0, 0.0, 0.0)
    assert (res.better, res.worse, res.ties, res.pairs) == (0, 0, 4, 4) and not res.excludes_zero


def test_negative_means_better_than_the_first_planner():
    first = np.array([10.0, 12.0, 9.0, 11.0, 10.5, 13.0])
    better = first - np.array([2.0, 1.0, 3.0, 2.5, 1.5, 2.0])  # lower everywhere: better
    res = paired_difference("lost_fraction", first, better, np.random.default_rng(0))
    assert res.mean_difference < 0 and res.high < 0 and res.excludes_zero
    assert (res.better, res.worse) == (6, 0)
    assert res.mean_first == pytest.approx(first.mean()) and res.mean_other == pytest.approx(better.mean())
    flipped = paired_difference("lost_fraction", better, first, np.random.default_rng(0))
    assert flipped.low > 0 and (flipped.better, flipped.worse) == (0, 6)


def test_pairs_with_a_missing_value_are_left_out():
    first = np.array([1.0, np.nan, 3.0, 4.0])
    other = np.array([2.0, 5.0, np.nan, 2.0])
    res = paired_difference("final_metric_m4", first, other, np.random.default_rng(0))
    assert res.pairs == 2 and res.mean_difference == pytest.approx(((2 - 1) + (2 - 4)) / 2)
    assert (res.better, res.worse) == (1, 1)


def test_the_same_generator_seed_gives_the_same_interval_and_chunks_do_not_matter(monkeypatch):
    import minlp_track.studies.paired as paired

    d = np.random.default_rng(3).normal(size=17)
    a = bootstrap_mean_interval(d, np.random.default_rng(9), 5_000)
    assert a == bootstrap_mean_interval(d, np.random.default_rng(9), 5_000)
    monkeypatch.setattr(paired, "CHUNK_VALUES", 17 * 7)  # many chunks: the same draws in order
    assert a == bootstrap_mean_interval(d, np.random.default_rng(9), 5_000)


def test_bad_input_is_refused():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="finite"):
        bootstrap_mean_interval(np.array([1.0, np.nan]), rng)
    with pytest.raises(ValueError, match="resamples"):
        bootstrap_mean_interval(np.array([1.0]), rng, resamples=0)
    assert all(math.isnan(v) for v in bootstrap_mean_interval(np.array([]), rng))


def test_run_summaries_follow_their_definitions():
    large, nan = 1e9, np.nan
    # one run, 3 targets, steps 0..2: T1 held, T2 dropped at the end, T3 never detected
    min_det = np.array([[nan, 100.0, 10.0],
                        [nan, 1000.0, large],
                        [nan, nan, nan]])
    wall = np.array([[0.1, 0.3], [0.2, nan]])  # (K = 2, U = 2); NaN: no plan there
    s = run_summaries(min_det, wall, large)
    assert s["final_metric_m4"] == pytest.approx((10.0 + large) / 2)  # over the detected targets
    assert s["lost_fraction"] == pytest.approx(2 / 3)  # dropped and never detected
    assert s["mean_log10_metric"] == pytest.approx(np.mean([2.0, 1.0, 3.0, 9.0]))
    assert s["plan_time_s"] == pytest.approx(0.2)
    nothing = run_summaries(np.full((2, 3), nan), np.full((2, 1), nan), large)
    assert math.isnan(nothing["final_metric_m4"]) and nothing["lost_fraction"] == 1.0
    assert math.isnan(nothing["mean_log10_metric"]) and math.isnan(nothing["plan_time_s"])


def test_an_interval_ending_at_zero_up_to_rounding_does_not_exclude_zero():
    # lost-track fractions move in steps of 1/6: resampled means that sum to zero come out as
    # +-1e-17 (here +2.8e-18 and -8.3e-18 before the snap: two measured 20-run differences), and
    # whether the interval excludes zero must not be decided by the sign of a rounding error
    for sixths in ([-3, -1, 1, 1, 0, -2, -1, -1, -1, -3, 0, 1, 0, -3, 0, 0, 2, -3, 1, -1],
                   [-1, -1, 0, 0, -1, 1, -1, 0, 0, -3, 0, 0, -2, -3, 0, 0, 1, 2, -2, -1]):
        other = np.array(sixths) / 6
        raw = bootstrap_mean_interval(other, np.random.default_rng(0))
        assert raw[1] != 0.0 and abs(raw[1]) < 1e-16  # the rounding error the snap removes
        res = paired_difference("lost_fraction", np.zeros(20), other, np.random.default_rng(0))
        assert res.high == 0.0 and res.low < 0 and not res.excludes_zero
