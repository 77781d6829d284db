"""The continuous integration rule (Kalman–Bucy (12)–(14) over sub-intervals): the evaluator's
flow against independent references (scipy's matrix exponential, ``solve_ivp`` with the geometry
varying continuously), the convergences the theory promises, the window file, the branch and
bound's certificate under the rule, and the command line."""

from __future__ import annotations

import itertools
import json
from dataclasses import replace

import numpy as np
import pytest
import scipy.integrate
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track import default_scenario
from minlp_track.cli import main
from minlp_track.core.errors import WindowFieldError
from minlp_track.estimation.tracking import (
    H_POS,
    cv_continuous_noise,
    cv_discrete,
    kalman_bucy_covariance,
    kalman_bucy_rhs,
)
from minlp_track.exact.branch_bound import BoxContext, box_lower_bounds, branch_and_bound
from minlp_track.exact.information_bound import information_bound
from minlp_track.examples import synthetic_window
from minlp_track.kernels.kalman import propagate_continuous_batch
from minlp_track.loop.simulation import LoopOptions
from minlp_track.problem.objective import evaluate, no_information_objective, propagate
from minlp_track.problem.window import load_window, window_from_dict
from minlp_track.world.geometry import blocked, building_faces
from minlp_track.world.sensing import expected_ground_covariance


@pytest.fixture(scope="module")
def window():
    """Two UAVs, H = 3: both see targets, and sight changes along the plans below."""
    return synthetic_window(default_scenario(), 2, 5, LoopOptions(horizon_steps=3))


def _continuous(w, n=4):
    return replace(w, integration="kalman-bucy", integration_subintervals=n)


def _plans(w, count, seed=0):
    lo, hi = w.control_bounds()
    return lo + (hi - lo) * np.random.default_rng(seed).random((count, *lo.shape))


def _spd(rng, n=4, scale=1.0):
    a = rng.normal(size=(n, n))
    return scale * (a @ a.T + 0.1 * np.eye(n))


# --- the flow over one sub-interval ---------------------------------------------------------


@pytest.mark.parametrize("scale", [0.0, 1e-3, 0.3, 5.0, 300.0, 1e4])
def test_flow_equals_scipy_hamiltonian_exponential(scale):
    """Constant rate: the compiled flow (Taylor of the scaled Hamiltonian, Möbius steps) equals
    :func:`minlp_track.estimation.tracking.kalman_bucy_covariance` (scipy's Padé ``expm``) over two steps of
    four sub-intervals, from tiny to very large information rates."""
    rng = np.random.default_rng(3)
    p0, q, dt, n = _spd(rng, scale=20.0), 1.3, 1.0, 4
    s = _spd(rng, 2, scale)
    info = np.broadcast_to(s, (1, 2 * n, 1, 2, 2)).copy()
    phi_h, qd_h = cv_discrete(dt / n, q)
    out = propagate_continuous_batch(p0[None], q, dt, n, phi_h, qd_h, info)[0, :, 0]
    rate = np.zeros((4, 4))
    rate[:2, :2] = s / dt  # one measurement per step of covariance R: rate R^-1 / dt
    ref1 = kalman_bucy_covariance(p0, dt, cv_continuous_noise(q), rate, substeps=16)
    ref2 = kalman_bucy_covariance(ref1, dt, cv_continuous_noise(q), rate, substeps=16)
    np.testing.assert_allclose(out[0], ref1, rtol=1e-9, atol=1e-9 * np.abs(ref1).max())
    np.testing.assert_allclose(out[1], ref2, rtol=1e-9, atol=1e-9 * np.abs(ref2).max())


def test_flow_stays_exact_and_stable_at_huge_rates():
    """A UAV right above a target gives an information rate up to the bound's cap (1e12 m⁻²):
    there the Hamiltonian's exponential over a step overflows (a first version took 2^38 steps
    and hung the information bound of a real window). The doubled flow map stays exact against
    a stiff solve_ivp (Radau) at 1e6, and at 1e12 positive definite and below the 1e6 result."""
    rng = np.random.default_rng(5)
    p0, q, dt = _spd(rng, scale=20.0), 1.0, 1.0
    phi_h, qd_h = cv_discrete(dt, q)
    base = np.array([[0.3, 0.1], [0.1, 0.2]])
    out = {}
    for scale in (1e6, 1e12):
        info = (base * scale)[None, None, None]
        out[scale] = propagate_continuous_batch(p0[None], q, dt, 1, phi_h, qd_h, info)[0, 0, 0]
    rate = np.zeros((4, 4))
    rate[:2, :2] = base * 1e6 / dt
    q_bar = cv_continuous_noise(q)
    sol = scipy.integrate.solve_ivp(lambda t, y: kalman_bucy_rhs(y.reshape(4, 4), q_bar, rate).ravel(),
                                    (0.0, dt), p0.ravel(), method="Radau", rtol=1e-11, atol=1e-14)
    ref = sol.y[:, -1].reshape(4, 4)
    np.testing.assert_allclose(out[1e6], ref, rtol=1e-7, atol=1e-9 * np.abs(ref).max())
    assert np.linalg.eigvalsh(out[1e12]).min() > 0
    assert np.linalg.eigvalsh(out[1e6] - out[1e12]).min() >= -1e-12


def test_information_bound_of_a_window_that_can_fly_over_a_target():
    """The window that hung (UAV 1 at step 5, H = 3, continuous rule): the bound comes back, below
    every sampled plan."""
    from minlp_track.loop.simulation import window_at

    options = LoopOptions(horizon_steps=3, integration="kalman-bucy", integration_subintervals=1)
    w = window_at(default_scenario(), 1, 5, 0, options=options)
    bound = information_bound(w).bound
    assert 0.0 < bound <= evaluate(w, _plans(w, 200, seed=9)).objective.min()


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_flow_is_monotone_in_start_and_antitone_in_rate(seed):
    """The comparison theorem the box bound rests on: a smaller start and a larger rate give a
    smaller covariance (Loewner), after any number of sub-intervals."""
    rng = np.random.default_rng(seed)
    p_small = _spd(rng, scale=rng.uniform(0.1, 50))
    p_big = p_small + _spd(rng, scale=rng.uniform(0, 10))
    s_small = _spd(rng, 2, rng.uniform(0, 2))
    s_big = s_small + _spd(rng, 2, rng.uniform(0, 2))
    q, dt, n = rng.uniform(0.1, 3), rng.uniform(0.2, 2), int(rng.integers(1, 6))
    phi_h, qd_h = cv_discrete(dt / n, q)
    big = propagate_continuous_batch(p_big[None], q, dt, n, phi_h, qd_h,
                                     np.broadcast_to(s_small, (1, n, 1, 2, 2)).copy())[0, 0, 0]
    small = propagate_continuous_batch(p_small[None], q, dt, n, phi_h, qd_h,
                                       np.broadcast_to(s_big, (1, n, 1, 2, 2)).copy())[0, 0, 0]
    assert np.linalg.eigvalsh(big - small).min() >= -1e-9 * np.abs(big).max()


def test_discrete_rule_converges_to_the_continuous_one_as_the_step_shrinks(window):
    """The theory (the discrete filter with covariance R̄/δ every δ tends to Kalman–Bucy with
    R̄): at a fixed information rate the two rules' covariances at T = 2 s differ by O(δ)."""
    rate = np.array([[0.4, 0.1], [0.1, 0.25]])  # 1/(m^2 s)
    errors = []
    for m in (4, 8, 16, 32):
        w = replace(window, dt_s=2.0 / m, horizon_steps=m)
        info = np.broadcast_to(rate * w.dt_s, (1, m, w.n_targets, 2, 2)).copy()
        disc = propagate(w, info)[0, -1]
        cont = propagate(_continuous(w, 1), info)[0, -1]
        errors.append(np.abs(disc - cont).max() / np.abs(cont).max())
    ratios = [a / b for a, b in itertools.pairwise(errors)]
    assert all(1.7 < r < 2.3 for r in ratios), (errors, ratios)  # first order: halves with δ


def test_without_information_the_rules_agree(window):
    """No measurement: the flow is the discrete prediction, whatever the sub-intervals."""
    base = no_information_objective(window)
    for n in (1, 3, 8):
        assert no_information_objective(_continuous(window, n)) == pytest.approx(base, rel=1e-12)


def test_one_subinterval_reads_the_discrete_rule_s_sight(window):
    """With n = 1 the measurement times are the steps' ends: the same ψ; the objectives differ
    only through the integration rule."""
    plans = _plans(window, 30)
    disc, cont = evaluate(window, plans), evaluate(_continuous(window, 1), plans)
    assert np.array_equal(disc.psi, cont.psi)
    assert disc.psi.any() and not disc.psi.all()
    assert not np.allclose(disc.objective, cont.objective, rtol=1e-6)
    for k in disc.violations:  # the constraints do not depend on the rule
        assert np.array_equal(disc.violations[k], cont.violations[k])


# --- the window under the continuous rule against solve_ivp ------------------------------------


def _reference_covariances(w, controls):
    """Step-end covariances ``(H, J, 4, 4)`` of the Riccati equation with the information rate of
    the geometry at every instant — UAVs on their arcs (the closed-form unicycle), targets on
    their lines, sight by the numpy line-of-sight test, contact and range — integrated by
    ``solve_ivp`` (independent of the compiled evaluator)."""
    faces = building_faces(w.buildings, w.los_margin_m)
    q_bar = cv_continuous_noise(w.process_noise_psd)

    def uav_at(u, t):
        k = min(int(t // w.dt_s), w.horizon_steps - 1)
        x, y, th = (*w.uavs[u].xy_m, w.uavs[u].heading_rad)
        for i in range(k):
            s, d = controls[u, i]
            x, y = _arc(x, y, th, s, d, w.dt_s)
            th += d
        s, d = controls[u, k]
        x, y = _arc(x, y, th, s, d, t - k * w.dt_s)  # same speed and turn rate, shorter time
        return np.array([x, y, w.uavs[u].altitude_m])

    def _arc(x, y, th, s, d, tau):
        rate = d / w.dt_s
        if abs(rate) < 1e-12:
            return x + s * tau * np.cos(th), y + s * tau * np.sin(th)
        return (x + s / rate * (np.sin(th + rate * tau) - np.sin(th)),
                y - s / rate * (np.cos(th + rate * tau) - np.cos(th)))

    def rate_at(t, j):
        tgt = np.array([*(w.track_mean[j, :2] + t * w.track_mean[j, 2:]), 0.0])
        lead = uav_at(0, t)
        total = np.zeros((4, 4))
        for u, spec in enumerate(w.uavs):
            pos = uav_at(u, t)
            if u > 0 and w.comm_limited and np.linalg.norm(pos - lead) > w.uavs[0].comm_radius_m:
                continue
            if spec.radar.range_max_m is not None and np.linalg.norm(tgt - pos) > spec.radar.range_max_m:
                continue
            if blocked(pos, tgt, faces, w.los_mode):
                continue
            total += H_POS.T @ np.linalg.inv(expected_ground_covariance(pos, tgt, spec.radar)) @ H_POS
        return total / w.dt_s

    out = np.empty((w.horizon_steps, w.n_targets, 4, 4))
    for j in range(w.n_targets):
        p = np.array(w.track_cov[j])
        for k in range(w.horizon_steps):
            sol = scipy.integrate.solve_ivp(
                lambda t, y, j=j: kalman_bucy_rhs(y.reshape(4, 4), q_bar, rate_at(t, j)).ravel(),
                (k * w.dt_s, (k + 1) * w.dt_s), p.ravel(), rtol=1e-10, atol=1e-10, max_step=w.dt_s / 400,
                method="RK45")
            p = sol.y[:, -1].reshape(4, 4)
            out[k, j] = p
    return out


def test_continuous_rule_converges_to_the_equation_with_varying_geometry(window):
    """As the sub-intervals are refined the evaluator's covariances tend to the reference's, at
    first order (the rate is held from each sub-interval's end)."""
    plan = _plans(window, 1, seed=4)[0]
    ref = _reference_covariances(window, plan)
    errors = []
    for n in (2, 4, 8, 16):
        cov = evaluate(_continuous(window, n), plan).cov[0]
        errors.append(np.abs(cov - ref).max() / np.abs(ref).max())
    assert all(a > b for a, b in itertools.pairwise(errors)), errors
    assert errors[0] / errors[-1] > 4.0, errors  # 8 times finer: first order would be 8
    assert errors[-1] < 5e-3, errors


# --- window file ---------------------------------------------------------------------------


def test_window_file_records_the_rule(window, tmp_path):
    w = _continuous(window, 6)
    back = load_window(w.save(tmp_path / "w.json"))
    assert (back.integration, back.integration_subintervals) == ("kalman-bucy", 6)
    plans = _plans(w, 5)
    np.testing.assert_array_equal(evaluate(back, plans).objective, evaluate(w, plans).objective)


def test_a_window_file_without_the_rule_is_discrete(window):
    d = window.to_dict()
    del d["integration"], d["integration_subintervals"]
    w = window_from_dict(d)
    assert (w.integration, w.integration_subintervals) == ("discrete", 4)


@pytest.mark.parametrize(("key", "value", "words"), [
    ("integration", "runge-kutta", "must be one of discrete, kalman-bucy"),
    ("integration", 1, "must be a string"),
    ("integration_subintervals", 0, "must be >= 1"),
    ("integration_subintervals", 33, "must be <= 32"),
    ("integration_subintervals", 2.5, "must be an integer"),
])
def test_bad_rule_in_a_window_file_is_refused_by_name(window, key, value, words):
    d = json.loads(json.dumps(window.to_dict()))
    d[key] = value
    with pytest.raises(WindowFieldError, match=words) as err:
        window_from_dict(d)
    assert key in str(err.value)


def test_bad_rule_in_the_constructor_is_refused(window):
    with pytest.raises(ValueError, match="integration = 'rk4'"):
        replace(window, integration="rk4")
    with pytest.raises(ValueError, match="integration_subintervals = 0"):
        replace(window, integration_subintervals=0)


def test_sampling_window_flies_the_same_arcs(window):
    """A plan of the window, each control repeated n times with its turn divided by n, flies the
    sampling window to the measurement times: the continuous rule's geometry."""
    w = _continuous(window, 3)
    g = w.sampling_window()
    plan = _plans(w, 1, seed=2)[0]
    fine = np.repeat(plan, 3, axis=1)
    fine[..., 1] /= 3
    coarse_xy, fine_xy = evaluate(w, plan).xy[0], evaluate(g, fine).xy[0]
    np.testing.assert_allclose(fine_xy[:, ::3], coarse_xy, atol=1e-9)
    assert g.horizon_steps == 9 and g.dt_s == pytest.approx(w.dt_s / 3)
    np.testing.assert_allclose(w.sample_xyz[:, 2::3], w.predicted_xyz[:, 1:], atol=1e-9)


# --- the certificate under the continuous rule -----------------------------------------------


@pytest.mark.parametrize("n", [1, 3])
def test_box_bound_and_information_bound_are_valid_under_the_rule(window, n):
    """For random boxes, no sampled plan's objective (evaluator, continuous rule) lies below the
    box's bound, and no feasible plan lies in a box called infeasible; the information bound lies
    below every plan."""
    w = _continuous(window, n)
    ctx = BoxContext.of(w)
    assert not ctx.tangent  # the tangent bound is of the discrete rule
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(11)
    ib = information_bound(w).bound
    for _ in range(60):
        a, b = lo + (hi - lo) * rng.random(lo.shape), lo + (hi - lo) * rng.random(lo.shape)
        blo, bhi = np.minimum(a, b), np.maximum(a, b)
        lb, infeasible = box_lower_bounds(ctx, blo[None], bhi[None])
        ev = evaluate(w, blo + (bhi - blo) * rng.random((40, *lo.shape)))
        assert np.all(ev.objective >= lb[0] - 1e-9 * abs(lb[0]))
        assert np.all(ev.objective >= ib - 1e-9 * ib)
        if infeasible[0]:
            assert not ev.feasible.any()


def test_branch_and_bound_certifies_a_window_under_the_rule():
    """One UAV, H = 2: the search closes the gap under the continuous rule, its incumbent is
    the evaluator's value under that rule, and its bound lies below every sampled plan."""
    w = _continuous(synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=2)), 4)
    result, _ = branch_and_bound(w, 600.0, 1e-3, max_nodes=5_000)
    assert result.bound_certified and result.has_plan
    assert result.objective - result.bound <= 1e-3 * result.objective
    assert result.objective == pytest.approx(float(evaluate(w, result.controls).objective[0]), rel=1e-12)
    assert evaluate(w, _plans(w, 500, seed=5)).objective.min() >= result.bound
    disc, _ = branch_and_bound(replace(w, integration="discrete"), 600.0, 1e-3, max_nodes=5_000)
    assert disc.objective != pytest.approx(result.objective, rel=1e-6)  # the rule matters


# --- command line ----------------------------------------------------------------------------


def test_window_command_records_the_rule(tmp_path, capsys):
    out = tmp_path / "w.json"
    assert main(["window", "--step", "2", "--horizon", "2", "--evaluations", "50", "--starts", "1",
                 "--integration", "kalman-bucy", "--subintervals", "2", "--out", str(out)]) == 0
    w = load_window(out)
    assert (w.integration, w.integration_subintervals) == ("kalman-bucy", 2)
    assert "Kalman-Bucy rule (2 sub-intervals per step)" in capsys.readouterr().out


def test_gap_on_a_saved_window_under_either_rule(window, tmp_path, capsys):
    path = _continuous(replace(window, horizon_steps=1), 2).save(tmp_path / "w.json")
    j = tmp_path / "gap.json"
    assert main(["gap", "--window", str(path), "--node-limit", "200", "--json", str(j)]) == 0
    assert "Kalman-Bucy rule (2 sub-intervals per step)" in capsys.readouterr().out
    assert json.loads(j.read_text())["window"]["integration"] == "kalman-bucy"
    assert main(["gap", "--window", str(path), "--integration", "discrete", "--node-limit", "200"]) == 0
    assert "discrete rule" in capsys.readouterr().out


def test_subintervals_without_the_continuous_rule_is_refused(capsys):
    assert main(["gap", "--subintervals", "3"]) == 2
    assert "--subintervals 3: read only by --integration kalman-bucy" in capsys.readouterr().err


def test_the_tangent_bound_s_parts_are_refused_under_the_continuous_rule(window):
    from minlp_track.exact.branch_bound import tangent_terms

    w = _continuous(window, 2)
    lo, hi = w.control_bounds()
    with pytest.raises(ValueError, match="tangent bound is of the discrete integration rule"):
        tangent_terms(BoxContext.of(w), lo[None], hi[None])
