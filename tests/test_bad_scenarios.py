"""Scenario files that used to run and give wrong numbers: each is refused, naming the key."""

from __future__ import annotations

import math
from typing import Any

import pytest

from minlp_track.errors import ScenarioError
from minlp_track.geometry import footprint_problem, points_in_polygon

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
    ("huge step", _time(dt_s=1e308), "time.dt_s", "must be in (0, 3600] s"),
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

    from minlp_track.objective import evaluate
    from minlp_track.simulation import LoopOptions, synthetic_window

    sc = build_scenario(_radar(range_std_m=1e-3, azimuth_std_deg=1e-2, elevation_std_deg=1e-2))
    w = synthetic_window(sc, 2, 5, LoopOptions(horizon_steps=3))
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(0)
    ev = evaluate(w, lo + (hi - lo) * rng.random((16, *lo.shape)))
    assert np.all(np.isfinite(ev.objective)) and np.all(ev.objective >= 0)
