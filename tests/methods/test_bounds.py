"""The cheap information bound: its lemma holds, and it stays below every plan."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track.exact.information_bound import information_bound, min_eigenvalue_bound
from minlp_track.examples import synthetic_window
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.world.entities import Radar
from minlp_track.world.sensing import expected_ground_covariance


@settings(max_examples=200)
@given(st.floats(0.5, 30), st.floats(0.1, 5), st.floats(0.0, 5), st.floats(-800, 800), st.floats(-800, 800),
       st.floats(20, 300))
def test_smallest_eigenvalue_of_the_measurement_covariance_is_bounded_below(sr, sa, se, dx, dy, alt):
    radar = Radar(sr, sa, se)
    r = expected_ground_covariance(np.zeros(3), np.array([dx, dy, -alt]), radar)
    lam = np.linalg.eigvalsh(r)[0]
    assert lam >= min_eigenvalue_bound(radar, dx * dx + dy * dy, -alt) * (1 - 1e-9) - 1e-9


@pytest.mark.parametrize(("n_uavs", "step"), [(1, 4), (1, 12), (2, 8), (3, 15)])
def test_bound_is_below_every_plan(scenario, n_uavs, step):
    w = synthetic_window(scenario, n_uavs, step)
    b = information_bound(w)
    assert b.certified and b.bound > 0
    lo, hi = w.control_bounds()
    plans = np.random.default_rng(step).uniform(lo, hi, (300, *lo.shape))
    assert np.all(evaluate(w, plans).objective >= b.bound)
    best = NelderMeadPlanner(starts=4, max_evaluations=400).plan(w, np.random.default_rng(0))
    assert best.objective >= b.bound


def test_discs_proved_hidden_are_hidden_everywhere(scenario):
    """Points sampled in every disc that sight_possible declares hidden have no line of sight."""
    from minlp_track.exact.shadows import reachable_discs, sight_possible
    from minlp_track.world.geometry import line_of_sight

    rng = np.random.default_rng(3)
    checked = 0
    for step in (3, 9, 15, 21):
        w = synthetic_window(scenario, 1, step)
        possible = sight_possible(w)
        centres, radii = reachable_discs(w)
        for k, j in zip(*np.nonzero(~possible[0]), strict=True):
            ang = rng.uniform(0, 2 * np.pi, 400)
            rad = radii[0, k] * np.sqrt(rng.uniform(0, 1, 400))
            pts = centres[0] + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
            p3 = np.column_stack([pts, np.full(400, w.uavs[0].altitude_m)])
            assert not line_of_sight(scenario, p3, w.predicted_xyz[j, k + 1]).any()
            checked += 1
    assert checked > 10
