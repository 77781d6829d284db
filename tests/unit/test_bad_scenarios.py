"""Scenario files that used to run and give wrong numbers: each is refused, naming the key."""

from __future__ import annotations

import math
from typing import Any

import pytest

from minlp_track.core.errors import ScenarioError
from minlp_track.world.geometry import footprint_problem, points_in_polygon

STAR = [[400 + 60 * math.cos(math.pi / 2 + k * 4 * math.pi / 5),
         400 + 60 * math.sin(math.pi / 2 + k * 4 * math.pi / 5)] for k in range(5)]


def _building(fp: list[list[float]]) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        d["buildings"][0]["footprint_m"] = fp
    return mutate


def _uav0(**changes: Any) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        for k, v in changes.items():
            if v is None:
                d["uavs"][0].pop(k)
            else:
                d["uavs"][0][k] = v
    return mutate


def _radar(**changes: float) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        for u in d["uavs"]:
            u["radar"] = {**u["radar"], **changes}
    return mutate


def _table(name: str, **changes: Any) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        d[name].update(changes)
    return mutate


def _time(**changes: Any) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        d["time"].update(changes)
    return mutate


def _at(path: str, value: Any) -> Any:
    """Set ``data[a][i][b]...`` (``path`` dotted, list indices as numbers) to ``value``."""
    def mutate(d: dict[str, Any]) -> None:
        *parents, last = path.split(".")
        node: Any = d
        for p in parents:
            node = node[int(p)] if isinstance(node, list) else node[p]
        node[int(last) if isinstance(node, list) else last] = value
    return mutate


def _both(*mutations: Any) -> Any:
    def mutate(d: dict[str, Any]) -> None:
        for m in mutations:
            m(d)
    return mutate


def _route(waypoints: list[list[float]]) -> Any:
    return _at("targets.0.waypoints_m", waypoints)


#: The world with no separation, so that only the buildings' walls stand in a start's way.
NO_SEPARATION = _at("team.separation_min_m", 0.0)

# B1 is [60, 190] x [130, 290], 150 m tall; the UAVs fly at 100 m.
BAD = [
    ("pentagram", _building(STAR), "buildings[0].footprint_m", "simple polygon"),
    ("sliver", _building([[100, 100], [300, 100], [200, 100.0000001]]), "buildings[0].footprint_m",
     "degenerate"),
    ("needle", _building([[100, 100], [300, 100], [100, 100.5]]), "buildings[0].footprint_m",
     "degenerate"),
    ("xy only", _uav0(start_heading_deg=None, start_speed_mps=None), "uavs[0].start_heading_deg",
     "is required with start_xy_m"),
    ("no heading", _uav0(start_heading_deg=None), "uavs[0].start_heading_deg", "is required with"),
    ("heading only", _uav0(start_xy_m=None, start_speed_mps=None), "uavs[0].start_xy_m", "is required with"),
    ("tiny range noise", _radar(range_std_m=1e-300), "uavs[0].radar.range_std_m", "must be >= 0.001 m"),
    ("tiny angle noise", _radar(azimuth_std_deg=1e-6), "uavs[0].radar.azimuth_std_deg", "must be >= 0.01"),
    ("no elevation noise", _radar(elevation_std_deg=0.0), "uavs[0].radar.elevation_std_deg",
     "must be >= 0.01"),
    ("long horizon", _time(horizon_steps=100000), "time.horizon_steps", "must be <= 200"),
    ("long run", _time(run_steps=9223372036854775807), "time.run_steps", "must be <= 100000"),
    ("huge step", _time(dt_s=1e308), "time.dt_s", "must be in [0.001, 3600] s"),
    ("400-digit step", _time(dt_s=10**400), "time.dt_s", "must be finite"),
    ("huge range noise", _radar(range_std_m=1e300), "uavs[0].radar.range_std_m", "<= 100000 m"),
    ("huge azimuth noise", _radar(azimuth_std_deg=1e6), "uavs[0].radar.azimuth_std_deg", "<= 45"),
    ("full-circle elevation noise", _radar(elevation_std_deg=360.0), "uavs[0].radar.elevation_std_deg",
     "<= 45"),
    ("high flight", _uav0(altitude_m=1e300), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("spun start", _uav0(start_heading_deg=1e17), "uavs[0].start_heading_deg", "must be in [-3600"),
    ("tiny importance", _table("importance", sigma_m=1e-300), "importance.sigma_m", "must be in [0.01"),
    ("huge importance", _table("importance", sigma_m=1e300), "importance.sigma_m", "must be in [0.01"),
    ("huge process noise", _table("tracking", process_noise_psd=1e300), "tracking.process_noise_psd",
     "must be in [1e-09"),
    ("huge new-track spread", _table("tracking", initial_velocity_std_mps=1e200),
     "tracking.initial_velocity_std_mps", "must be in [0.001"),
    ("tiny new-track spread", _table("tracking", initial_velocity_std_mps=1e-200),
     "tracking.initial_velocity_std_mps", "must be in [0.001"),
    ("far world", _table("world", extent_m=[[-1e308, -1e308], [1e308, 1e308]]), "world.extent_m",
     "must lie within"),
    # valid field by field, impossible as a whole (issue 23 section 5)
    ("empty uav name", _uav0(name=""), "uavs[0].name", "must not be empty"),
    ("blank target name", _at("targets.1.name", "  "), "targets[1].name", "must not be empty"),
    ("padded building name", _at("buildings.0.name", " B1"), "buildings[0].name", "blanks"),
    ("newline in a name", _at("targets.0.name", "T\n1"), "targets[0].name", "printable"),
    ("long name", _uav0(name="U" * 65), "uavs[0].name", "at most 64"),
    ("empty scenario name", _at("name", ""), "name", "must not be empty"),
    ("two uavs one name", _at("uavs.1.name", "U1"), "uavs[1].name", "unique"),
    ("two buildings one name", _at("buildings.1.name", "B1"), "buildings[1].name", "unique"),
    ("two uavs one point", _both(NO_SEPARATION, _at("uavs.1.start_xy_m", [60.0, 40.0])),
     "uavs[1].start_xy_m", "cannot start at one point"),
    ("uav on a wall", _both(NO_SEPARATION, _uav0(start_xy_m=[190.0, 200.0])), "uavs[0].start_xy_m",
     "inside building 'B1' (or on it"),
    ("uav on a corner", _both(NO_SEPARATION, _uav0(start_xy_m=[190.0, 290.0])), "uavs[0].start_xy_m",
     "inside building 'B1' (or on it"),
    ("uav on a roof", _both(NO_SEPARATION, _uav0(start_xy_m=[100.0, 200.0], altitude_m=150.0)),
     "uavs[0].start_xy_m", "inside building 'B1' (or on it"),
    ("uav inside", _uav0(start_xy_m=[100.0, 200.0]), "uavs[0].start_xy_m", "inside building 'B1'"),
    ("uav below ground", _uav0(altitude_m=-1.0), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("uav on the ground", _uav0(altitude_m=0.0), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("target route ends on a wall", _route([[100.0, 20.0], [100.0, 130.0]]), "targets[0].waypoints_m",
     "touches building 'B1'"),
    ("target route ends at a corner", _route([[20.0, 20.0], [60.0, 130.0]]), "targets[0].waypoints_m",
     "touches building 'B1'"),
    ("target route along a wall", _route([[60.0, 290.0], [190.0, 290.0]]), "targets[0].waypoints_m",
     "touches building 'B1'"),
    ("target route cuts a corner", _route([[20.0, 330.0], [100.0, 250.0]]), "targets[0].waypoints_m",
     "passes through building 'B1'"),
    ("target route grazes a corner", _route([[20.0, 250.0], [100.0, 330.0]]), "targets[0].waypoints_m",
     "touches building 'B1'"),
    ("target route 1 nm off a wall", _route([[100.0, 20.0], [100.0, 130.0 - 1e-9]]),
     "targets[0].waypoints_m", "touches building 'B1'"),
    ("target route through", _route([[100.0, 20.0], [100.0, 320.0]]), "targets[0].waypoints_m",
     "passes through building 'B1'"),
    ("float run steps", _time(run_steps=1e18), "time.run_steps", "must be an integer"),
    ("whole float horizon", _time(horizon_steps=5.0), "time.horizon_steps", "must be an integer"),
    ("boolean horizon", _time(horizon_steps=True), "time.horizon_steps", "must be an integer"),
    ("negative run", _time(run_steps=-3), "time.run_steps", "must be >= 1"),
    ("zero horizon", _time(horizon_steps=0), "time.horizon_steps", "must be >= 1"),
    ("nan run steps", _time(run_steps=math.nan), "time.run_steps", "must be an integer"),
    ("inf dt", _time(dt_s=math.inf), "time.dt_s", "must be finite"),
    ("subnormal dt", _time(dt_s=1e-300), "time.dt_s", "must be in [0.001, 3600] s"),
    ("string dt", _time(dt_s="1"), "time.dt_s", "must be a number"),
    ("boolean dt", _time(dt_s=True), "time.dt_s", "must be a number"),
    ("huge drop", _table("tracking", drop_after_steps=10**30), "tracking.drop_after_steps",
     "must be <= 100000"),
    ("negative drop", _table("tracking", drop_after_steps=-1), "tracking.drop_after_steps", "must be >= 0"),
    ("no targets", _at("targets", []), "targets", "at least 1"),
    ("no uavs", _at("uavs", []), "uavs", "at least 1"),
    ("400-digit target speed", _at("targets.0.speed_mps", 10**400), "targets[0].speed_mps", "must be finite"),
    ("400-digit leg speed", _at("targets.3.speed_mps", [10**400, 6.0]), "targets[3].speed_mps",
     "must be finite"),
]


@pytest.mark.parametrize(("mutate", "key", "rule"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_a_bad_scenario_is_refused_naming_the_key(build_scenario, mutate, key, rule):
    with pytest.raises(ScenarioError) as exc_info:
        build_scenario(mutate)
    assert exc_info.value.key == key and rule in exc_info.value.rule


def test_why_the_pentagram_must_go_the_half_plane_test_answers_for_another_set():
    # its turns all have one sign, so the old check took it for convex; the half-plane test then
    # calls the star's tip outside and the inner pentagon inside only
    tip = (STAR[0][0], STAR[0][1] - 5.0)  # just inside the star's top arm
    assert not points_in_polygon(tip, STAR)
    assert footprint_problem(STAR) is not None


@pytest.mark.parametrize("n", [3, 4, 5, 8, 32])
def test_regular_polygons_are_fine_and_their_mirror_images_are_clockwise(n):
    fp = [[100 * math.cos(2 * math.pi * k / n), 100 * math.sin(2 * math.pi * k / n)] for k in range(n)]
    assert footprint_problem(fp) is None
    assert "clockwise" in footprint_problem(fp[::-1])


def test_the_floors_are_where_the_evaluator_still_works(build_scenario):
    """At the noise floors the evaluator gives finite, positive determinants."""
    import numpy as np

    from minlp_track.examples import synthetic_window
    from minlp_track.loop.simulation import LoopOptions
    from minlp_track.problem.objective import evaluate

    sc = build_scenario(_radar(range_std_m=1e-3, azimuth_std_deg=1e-2, elevation_std_deg=1e-2))
    w = synthetic_window(sc, 2, 5, LoopOptions(horizon_steps=3))
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(0)
    ev = evaluate(w, lo + (hi - lo) * rng.random((16, *lo.shape)))
    assert np.all(np.isfinite(ev.objective)) and np.all(ev.objective >= 0)
