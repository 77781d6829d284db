"""Stone Soup interchange: the round trip is exact, Stone Soup's OSPA/GOSPA equal ours, and its
2-D obstacle visibility equals our 3-D line of sight below the roofs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track import default_scenario
from minlp_track.cli import main
from minlp_track.estimation.metrics import gospa, ospa
from minlp_track.loop.simulation import simulate
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.world.geometry import line_of_sight, points_in_polygon

pytest.importorskip("stonesoup")

from minlp_track.interop.stonesoup import (
    TrackHistory,
    from_stonesoup,
    stonesoup_distances,
    stonesoup_visible,
    to_stonesoup,
)


@pytest.fixture(scope="module")
def run():
    """A short 3-UAV run of the default scenario (tracks held, dropped and re-acquired)."""
    return simulate(default_scenario(), 3, 12, 4, NelderMeadPlanner(starts=2, max_evaluations=60),
                    random_starts=True)


def _same(a, b):
    np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
    np.testing.assert_array_equal(np.nan_to_num(a), np.nan_to_num(b))


def test_round_trip_through_stone_soup_is_exact(run):
    ss = to_stonesoup(run)
    assert {p.id for p in ss.truths} == set(run.target_names)
    assert {p.id for p in ss.uav_paths} == set(run.uav_names)
    n_states = sum(len(t.states) for tracks in ss.tracks.values() for t in tracks)
    assert n_states == int((~np.isnan(run.track_xy_m[..., 0])).sum()) > 0
    back = from_stonesoup(ss, run.dt_s)
    h = TrackHistory.from_run(run)
    assert back.uav_names == h.uav_names and back.target_names == h.target_names
    for name in ("uav_xy_m", "uav_heading_rad", "target_xy_m", "track_xy_m", "track_cov_xy_m2"):
        _same(getattr(back, name), getattr(h, name))
    # the states are Stone Soup's own types, at step k's time
    track = next(iter(next(iter(ss.tracks.values()))))
    first = track.states[0]
    assert type(first).__name__ == "GaussianState" and first.covar.shape == (2, 2)
    assert (ss.timestamps[1] - ss.timestamps[0]).total_seconds() == run.dt_s


def test_the_simulate_json_file_carries_the_tracks(run, tmp_path, capsys):
    out = tmp_path / "run.json"
    assert main(["simulate", "--uavs", "2", "--steps", "4", "--evaluations", "40", "--starts", "2",
                 "--json", str(out)]) == 0
    h = TrackHistory.load_json(out)
    ss = to_stonesoup(h)
    back = from_stonesoup(ss, h.dt_s)
    _same(back.track_xy_m, h.track_xy_m)
    data = json.loads(out.read_text())
    assert np.shape(data["track_cov_xy_m2"]) == (2, len(h.target_names), 5, 2, 2)
    # the file from a run equals the run's own arrays
    run_file = tmp_path / "r.json"
    run.save_json(run_file)
    _same(TrackHistory.load_json(run_file).track_cov_xy_m2, run.track_cov_xy)


def test_a_file_without_tracks_is_refused_by_name(tmp_path):
    f = tmp_path / "old.json"
    f.write_text(json.dumps({"dt_s": 1.0, "uav_names": ["U1"]}))
    with pytest.raises(ValueError, match="missing target_names"):
        TrackHistory.load_json(f)


@pytest.mark.parametrize("c, p", [(100.0, 2.0), (40.0, 1.0)])
def test_our_ospa_and_gospa_equal_stone_soups_on_a_run(run, c, p):
    ss = to_stonesoup(run)
    checked = 0
    for u, uav in enumerate(run.uav_names):
        ref = stonesoup_distances(ss, uav, c, p)
        for k in range(run.target_xy_m.shape[1]):
            have = ~np.isnan(run.track_xy_m[u, :, k, 0])
            est, truth = run.track_xy_m[u, have, k], run.target_xy_m[:, k]
            assert ospa(est, truth, c, p) == pytest.approx(ref["ospa"][k], rel=1e-9, abs=1e-9)
            assert gospa(est, truth, c, p) == pytest.approx(ref["gospa"][k], rel=1e-9, abs=1e-9)
            checked += 1
    assert checked == 3 * 13


points = st.lists(st.tuples(st.floats(-300, 300), st.floats(-300, 300)), min_size=0, max_size=5)


@settings(max_examples=40, deadline=None)
@given(est=points, truth=points, c=st.sampled_from([10.0, 100.0]), p=st.sampled_from([1.0, 2.0, 3.0]))
def test_ospa_and_gospa_equal_stone_soups_on_random_point_sets(est, truth, c, p):
    import datetime as dt

    from stonesoup.metricgenerator.ospametric import GOSPAMetric, OSPAMetric
    from stonesoup.types.array import StateVector
    from stonesoup.types.state import State

    t = dt.datetime(2000, 1, 1)
    e = [State(StateVector(list(x)), timestamp=t) for x in est]
    g = [State(StateVector(list(x)), timestamp=t) for x in truth]
    if not est and not truth:  # Stone Soup needs a state to know the time
        none = np.zeros((0, 2))
        assert ospa(none, none, c, p) == gospa(none, none, c, p) == 0
        return
    ref_g = GOSPAMetric(c=c, p=p).compute_gospa_metric(e, g)[0].value["distance"]
    assert gospa(np.array(est), np.array(truth), c, p) == pytest.approx(ref_g, rel=1e-9, abs=1e-9)
    ref_o = OSPAMetric(c=c, p=p).compute_OSPA_distance(e, g).value
    ours = ospa(np.array(est), np.array(truth), c, p)
    assert ours == pytest.approx(_ospa_by_permutations(est, truth, c, p), rel=1e-9, abs=1e-9)
    # Stone Soup 1.9 assigns by the least sum of distances, not of their p-th powers (below):
    # equal for p = 1, never below the optimal assignment otherwise
    if p == 1.0:
        assert ours == pytest.approx(ref_o, rel=1e-9, abs=1e-9)
    else:
        assert ours <= ref_o * (1 + 1e-9) + 1e-9


def _ospa_by_permutations(est, truth, c, p):
    """OSPA by its definition: the least over every assignment of the cut-off distances' p-th
    powers (brute force over permutations: an independent reference)."""
    import itertools

    small, large = (est, truth) if len(est) <= len(truth) else (truth, est)
    m, n = len(small), len(large)
    if n == 0:
        return 0.0
    if m == 0:
        return c
    best = min(sum(min(c, math.dist(small[i], large[perm[i]])) ** p for i in range(m))
               for perm in itertools.permutations(range(n), m))
    return ((best + c**p * (n - m)) / n) ** (1 / p)


def test_ospa_assigns_by_the_p_th_powers_where_stone_soup_does_not():
    """Found by the property test above: with p = 2 the optimal assignment pairs (-1, 0) with
    (-2, 0) and (0, 0) with (-1, 0) (1 + 1 = 2), not (-1, 0) with itself (0 + 4 = 4). Stone Soup
    1.9's ``OSPAMetric`` minimises the sum of distances (both 2, a tie it breaks the other way)
    and reports √2; the definition (its own docstring's) gives 1."""
    import datetime as dt

    from stonesoup.metricgenerator.ospametric import OSPAMetric
    from stonesoup.types.array import StateVector
    from stonesoup.types.state import State

    est, truth = [(-1.0, 0.0), (0.0, 0.0)], [(-1.0, 0.0), (-2.0, 0.0)]
    assert ospa(np.array(est), np.array(truth), 10.0, 2.0) == pytest.approx(1.0, rel=1e-12)
    t = dt.datetime(2000, 1, 1)
    ref = OSPAMetric(c=10.0, p=2.0).compute_OSPA_distance(
        [State(StateVector(list(x)), timestamp=t) for x in est],
        [State(StateVector(list(x)), timestamp=t) for x in truth]).value
    assert ref == pytest.approx(math.sqrt(2.0), rel=1e-12)  # if this changes, Stone Soup was mended


def test_stone_soups_visibility_equals_our_line_of_sight_below_the_roofs():
    """Random UAV/target pairs outside the buildings of the default scenario, the UAV at its
    altitude below every roof: Stone Soup's 2-D ray cast against the footprints and our 3-D
    segment test agree on every pair (and the sample has both verdicts)."""
    sc = default_scenario()
    alt = sc.uavs[0].altitude_m
    assert all(b.height_m > alt for b in sc.buildings)
    rng = np.random.default_rng(7)
    corners = np.concatenate([np.asarray(b.footprint_m) for b in sc.buildings])
    lo, hi = corners.min(axis=0) - 150.0, corners.max(axis=0) + 150.0

    def outside(n):
        pts = rng.uniform(lo, hi, size=(4 * n, 2))
        inside = np.zeros(len(pts), dtype=bool)
        for b in sc.buildings:
            inside |= points_in_polygon(pts, b.footprint_m, margin_m=1.0)
        return pts[~inside][:n]

    uav, tgt = outside(400), outside(400)
    ours = line_of_sight(sc, np.column_stack([uav, np.full(len(uav), alt)]),
                         np.column_stack([tgt, np.zeros(len(tgt))]))
    theirs = stonesoup_visible(sc, uav, tgt)
    assert 0.1 < ours.mean() < 0.9
    np.testing.assert_array_equal(ours, theirs)
