"""Kalman filters: discrete model, Kalman–Bucy (12)–(14), consistency, positive definiteness."""

from __future__ import annotations

import numpy as np
import scipy.integrate
import scipy.linalg
from hypothesis import given
from hypothesis import strategies as st
from scipy import stats

from minlp_track.estimation.tracking import (
    F_CONT,
    H_POS,
    covariance_determinant,
    cv_continuous_noise,
    cv_discrete,
    init_track,
    is_alive,
    kalman_bucy_covariance,
    kalman_bucy_rhs,
    kf_predict,
    kf_update,
    measurement_information,
    nees,
    predict_track,
    update_track,
)
from minlp_track.world.entities import Radar
from minlp_track.world.sensing import ground_observation, measure

P0 = np.diag([400.0, 300.0, 49.0, 49.0])
R_BAR = np.array([[60.0, 10.0], [10.0, 40.0]])  # measurement noise spectral density, m^2 s


def test_discrete_model_matches_van_loan():
    dt, q = 1.7, 0.8
    n = 4
    g = np.zeros((2 * n, 2 * n))
    g[:n, :n] = -F_CONT
    g[:n, n:] = cv_continuous_noise(q)
    g[n:, n:] = F_CONT.T
    m = scipy.linalg.expm(g * dt)
    phi_ref = m[n:, n:].T
    phi, qd = cv_discrete(dt, q)
    np.testing.assert_allclose(phi, phi_ref, atol=1e-12)
    np.testing.assert_allclose(qd, phi_ref @ m[:n, n:], atol=1e-12)


def test_kalman_bucy_without_information_is_the_discrete_prediction():
    phi, qd = cv_discrete(2.0, 1.3)
    p = kalman_bucy_covariance(P0, 2.0, cv_continuous_noise(1.3), np.zeros((4, 4)))
    np.testing.assert_allclose(p, phi @ P0 @ phi.T + qd, rtol=1e-10)


def test_kalman_bucy_hamiltonian_matches_numerical_integration():
    q_bar = cv_continuous_noise(1.0)
    s = measurement_information(R_BAR)
    exact = kalman_bucy_covariance(P0, 3.0, q_bar, s, substeps=3)
    sol = scipy.integrate.solve_ivp(
        lambda t, y: kalman_bucy_rhs(y.reshape(4, 4), q_bar, s).ravel(),
        (0.0, 3.0), P0.ravel(), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(exact, sol.y[:, -1].reshape(4, 4), rtol=1e-6, atol=1e-8)


def test_discrete_filter_converges_to_kalman_bucy_as_the_step_shrinks():
    q, T = 1.0, 2.0
    exact = kalman_bucy_covariance(P0, T, cv_continuous_noise(q), measurement_information(R_BAR))
    errors = []
    for n in (10, 100, 1000):
        delta = T / n
        phi, qd = cv_discrete(delta, q)
        p = P0.copy()
        m = np.zeros(4)
        for _ in range(n):
            m, p = kf_predict(m, p, phi, qd)
            m, p = kf_update(m, p, np.zeros(2), R_BAR / delta)
        errors.append(np.linalg.norm(p - exact) / np.linalg.norm(exact))
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] / errors[2] > 5  # first order in the step
    assert errors[2] < 5e-3


def test_filter_is_consistent_nees_in_chi2_band():
    """Seeded Monte Carlo: CV truth, radar at 100 m altitude, debiased conversion, KF."""
    rng = np.random.default_rng(12)
    runs, steps, dt, q, v_std = 60, 40, 1.0, 1.0, 7.0
    radar = Radar(range_std_m=10.0, azimuth_std_deg=1.5, elevation_std_deg=1.5)
    uav = np.array([100.0, 50.0, 100.0])
    phi, qd = cv_discrete(dt, q)
    chol = np.linalg.cholesky(qd)
    values = np.zeros((runs, steps))
    for r in range(runs):
        x = np.array([400.0, 300.0, *rng.normal(0.0, v_std, 2)])
        track = None
        for k in range(steps):
            if k > 0:
                x = phi @ x + chol @ rng.normal(size=4)
            z = measure(uav, np.array([x[0], x[1], 0.0]), radar, rng)
            z_xy, r_xy = ground_observation(uav, z, radar)
            if track is None:
                track = init_track(0, z_xy, r_xy, k, v_std)
            else:
                track = update_track(predict_track(track, phi, qd), z_xy, r_xy, k)
            values[r, k] = nees(x - track.mean, track.cov)
    lo, hi = stats.chi2.ppf([0.025, 0.975], 4 * runs) / runs
    per_step = values.mean(axis=0)
    assert np.mean((per_step > lo) & (per_step < hi)) >= 0.85
    lo_all, hi_all = stats.chi2.ppf([0.005, 0.995], 4 * runs * steps) / (runs * steps)
    assert lo_all < values.mean() < hi_all


pd_matrix = st.builds(
    lambda a, s: a @ a.T + s * np.eye(2),
    st.lists(st.floats(-50, 50), min_size=4, max_size=4).map(lambda v: np.array(v).reshape(2, 2)),
    st.floats(1e-6, 100.0),
)


@given(st.lists(st.tuples(st.floats(0.01, 5.0), st.booleans(), pd_matrix), min_size=1, max_size=30))
def test_covariance_stays_symmetric_positive_definite(ops):
    p = P0.copy()
    m = np.zeros(4)
    for dt, measure_now, r in ops:
        phi, qd = cv_discrete(dt, 0.5)
        m, p = kf_predict(m, p, phi, qd)
        if measure_now:
            m, p = kf_update(m, p, np.array([1.0, -1.0]), r)
        assert np.allclose(p, p.T)
        assert np.linalg.eigvalsh(p).min() > 0


def test_update_reduces_position_uncertainty_and_matches_information_form():
    _, p = kf_update(np.zeros(4), P0, np.array([5.0, 5.0]), R_BAR)
    y = np.linalg.inv(P0) + H_POS.T @ np.linalg.solve(R_BAR, H_POS)
    np.testing.assert_allclose(p, np.linalg.inv(y), rtol=1e-10)
    assert covariance_determinant(p) < covariance_determinant(P0)
    assert covariance_determinant(p, "full") < covariance_determinant(P0, "full")


def test_track_is_extrapolated_three_steps_then_dropped():
    t = init_track(3, [0.0, 0.0], np.eye(2), step=10, velocity_std_mps=5.0)
    assert [is_alive(t, s, 3) for s in (10, 11, 12, 13, 14)] == [True, True, True, True, False]
