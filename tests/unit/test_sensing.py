"""Radar conversion: unbiased, consistent, and equal to Longbin et al.'s 2-D formulas."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from minlp_track.world.entities import Radar
from minlp_track.world.sensing import (
    Polar,
    convert_unbiased,
    detectable,
    expected_ground_covariance,
    ground_observation,
    measure,
    to_polar,
)

RADAR = Radar(range_std_m=10.0, azimuth_std_deg=5.0, elevation_std_deg=3.0)


def test_reduces_to_longbin_1998_in_two_dimensions():
    radar = Radar(range_std_m=7.0, azimuth_std_deg=4.0, elevation_std_deg=0.0)
    r, th = 420.0, 0.7
    zc, cov = convert_unbiased(Polar(np.array(r), np.array(th), np.array(0.0)), radar)
    st, sr = radar.azimuth_std_rad, radar.range_std_m
    lam = np.exp(-(st**2) / 2)
    lam_p = lam**4  # Longbin et al.'s lambda' = e^{-2 sigma^2}
    # Longbin et al., IEEE TAES 34(3), 1998, eq. (9)-(11) (measurement-conditioned covariance)
    r11 = (lam**-2 - 2) * r**2 * np.cos(th) ** 2 + 0.5 * (r**2 + sr**2) * (1 + lam_p * np.cos(2 * th))
    r22 = (lam**-2 - 2) * r**2 * np.sin(th) ** 2 + 0.5 * (r**2 + sr**2) * (1 - lam_p * np.cos(2 * th))
    r12 = (lam**-2 - 2) * r**2 * np.cos(th) * np.sin(th) + 0.5 * (r**2 + sr**2) * lam_p * np.sin(2 * th)
    np.testing.assert_allclose(zc[:2], r / lam * np.array([np.cos(th), np.sin(th)]))
    np.testing.assert_allclose(cov[:2, :2], [[r11, r12], [r12, r22]], rtol=1e-10)


def test_conversion_is_unbiased_where_the_naive_one_is_not():
    rng = np.random.default_rng(1)
    uav = np.array([0.0, 0.0, 100.0])
    target = np.array([300.0, 200.0, 0.0])
    truth = target - uav
    z = measure(np.broadcast_to(uav, (200_000, 3)), target, RADAR, rng)
    zc, _ = convert_unbiased(z, RADAR)
    naive = np.stack([z.range_m * np.cos(z.elevation_rad) * np.cos(z.azimuth_rad),
                      z.range_m * np.cos(z.elevation_rad) * np.sin(z.azimuth_rad),
                      z.range_m * np.sin(z.elevation_rad)], axis=-1)
    se = zc.std(axis=0) / np.sqrt(len(zc))
    assert np.all(np.abs(zc.mean(axis=0) - truth) < 4 * se)
    assert np.linalg.norm(naive.mean(axis=0) - truth) > 10 * se.max()  # the bias it removes


def test_converted_covariance_is_consistent():
    rng = np.random.default_rng(2)
    uav = np.array([50.0, -20.0, 100.0])
    target = np.array([-250.0, 310.0, 0.0])
    n = 20_000
    z = measure(np.broadcast_to(uav, (n, 3)), target, RADAR, rng)
    zc, cov = convert_unbiased(z, RADAR)
    err = zc - (target - uav)
    nees = np.einsum("ni,ni->n", err, np.linalg.solve(cov, err[..., None])[..., 0])
    lo, hi = stats.chi2.ppf([0.025, 0.975], 3 * n) / n
    assert lo < nees.mean() < hi


def test_covariance_is_the_measurement_conditioned_second_moment():
    """By definition R = E[(z_c - p)(z_c - p)^T] with the true polar values Gaussian about the
    measured ones (Longbin et al.'s conditioning): check the closed form against sampling it."""
    rng = np.random.default_rng(8)
    z = Polar(np.array(420.0), np.array(0.9), np.array(-0.25))
    zc, cov = convert_unbiased(z, RADAR)
    n = 1_000_000
    r = 420.0 + rng.normal(0, RADAR.range_std_m, n)
    th = 0.9 + rng.normal(0, RADAR.azimuth_std_rad, n)
    ph = -0.25 + rng.normal(0, RADAR.elevation_std_rad, n)
    p = np.stack([r * np.cos(ph) * np.cos(th), r * np.cos(ph) * np.sin(th), r * np.sin(ph)], -1)
    e = zc - p
    np.testing.assert_allclose(e.T @ e / n, cov, rtol=0.01, atol=1.0)


def test_ground_observation_is_in_world_coordinates_and_expected_covariance_matches():
    uav = np.array([100.0, 100.0, 100.0])
    target = np.array([400.0, 140.0, 0.0])
    exact = to_polar(target - uav)
    xy, r = ground_observation(uav, exact, RADAR)
    lam = np.exp(-RADAR.azimuth_std_rad**2 / 2) * np.exp(-RADAR.elevation_std_rad**2 / 2)
    np.testing.assert_allclose(xy, uav[:2] + (target - uav)[:2] / lam)
    np.testing.assert_allclose(expected_ground_covariance(uav, target, RADAR), r)
    assert np.all(np.linalg.eigvalsh(r) > 0)


def test_detection_needs_line_of_sight_and_range(scenario):
    uav = np.array([30.0, 30.0, 100.0])
    seen = np.array([230.0, 20.0, 0.0])  # along the south street
    hidden = np.array([230.0, 700.0, 0.0])  # behind B1/B5
    radar = scenario.uavs[0].radar
    assert detectable(scenario, uav, seen, radar)
    assert not detectable(scenario, uav, hidden, radar)
    short = Radar(radar.range_std_m, radar.azimuth_std_deg, radar.elevation_std_deg, range_max_m=100.0)
    assert not detectable(scenario, uav, seen, short)


@pytest.mark.parametrize("elev_std", [0.0, 2.0])
def test_converted_covariance_is_positive_definite(elev_std):
    rng = np.random.default_rng(3)
    radar = Radar(5.0, 2.0, elev_std)
    d = np.column_stack([rng.uniform(-800, 800, 500), rng.uniform(-800, 800, 500), np.full(500, -100.0)])
    cov = expected_ground_covariance(np.zeros(3), d, radar)
    assert np.all(np.linalg.eigvalsh(cov) > 0)


def test_ground_only_conversion_equals_the_leading_blocks():
    rng = np.random.default_rng(9)
    d = np.column_stack([rng.uniform(-500, 500, 50), rng.uniform(-500, 500, 50), np.full(50, -100.0)])
    z = measure(np.zeros(3), d, RADAR, rng)
    zc3, r3 = convert_unbiased(z, RADAR)
    zc2, r2 = convert_unbiased(z, RADAR, dims=2)
    np.testing.assert_allclose(zc2, zc3[:, :2], rtol=1e-13)
    np.testing.assert_allclose(r2, r3[:, :2, :2], rtol=1e-12)


def test_rational_ground_covariance_equals_the_polar_conversion():
    rng = np.random.default_rng(10)
    radar = Radar(8.0, 2.5, 1.7)
    d = np.column_stack([rng.uniform(-600, 600, 200), rng.uniform(-600, 600, 200), np.full(200, -100.0)])
    _, ref = convert_unbiased(to_polar(d), radar, dims=2)
    # equal up to the 1e-9 m² floor on the squared ground range (and rounding)
    np.testing.assert_allclose(expected_ground_covariance(np.zeros(3), d, radar), ref, rtol=1e-9)
