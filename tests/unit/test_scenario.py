"""The scenario loader: the default file loads, every validation rule rejects with its message."""

from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path
from typing import Any

import pytest

from minlp_track import ScenarioError, default_scenario, load_scenario
from minlp_track.world.scenario import default_scenario_text

BOX = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]

MPH_TO_MPS = 0.44704  # exact: 1 mile = 1609.344 m, 1 h = 3600 s (the paper states speeds in mph)


def test_default_scenario_is_the_papers_world(scenario):
    assert len(scenario.buildings) == 8
    assert all(b.height_m == 150.0 for b in scenario.buildings)
    assert scenario.target_names() == ["T1", "T2", "T3", "T4", "T5", "T6"]
    assert [list(m) for m in scenario.importance.means_m] == [
        [174, 358], [620, 251], [620, 412], [273, 466], [694, 501], [347, 573], [322, 680]]
    assert scenario.importance.sigma_m == 250.0
    assert scenario.target_limits.speed_max_mps == pytest.approx(30 * MPH_TO_MPS)
    for u in scenario.uavs:
        assert u.speed_min_mps == pytest.approx(50 * MPH_TO_MPS)
        assert u.speed_max_mps == pytest.approx(85 * MPH_TO_MPS)
        assert u.altitude_m == 100.0 < 150.0
        assert u.heading_change_max_rad == pytest.approx(math.radians(30))
    assert "RECONSTRUCTION" in default_scenario_text()


def _keys(obj: Any) -> set[str]:
    return {f.name for f in dataclasses.fields(obj)}


def test_dataclass_fields_mirror_toml_keys(scenario):
    data = tomllib.loads(default_scenario_text())
    assert set(data) <= _keys(scenario)
    for table in ("world", "time", "team", "target_limits", "importance", "tracking"):
        assert set(data[table]) <= _keys(getattr(scenario, table)), table
    assert set(data["buildings"][0]) <= _keys(scenario.buildings[0])
    assert set(data["targets"][0]) <= _keys(scenario.targets[0])
    assert set(data["uavs"][0]) <= _keys(scenario.uavs[0])
    assert set(data["uavs"][0]["radar"]) <= _keys(scenario.uavs[0].radar)


def test_scenario_is_frozen(scenario):
    with pytest.raises(dataclasses.FrozenInstanceError):
        scenario.time.dt_s = 2.0  # type: ignore[misc]


def _set(path: str, value: Any):
    """A mutator that sets data[path] (dots and [i] indices) to value."""

    def mutate(data: dict[str, Any]) -> None:
        node: Any = data
        parts = path.replace("]", "").replace("[", ".").split(".")
        for p in parts[:-1]:
            node = node[int(p)] if p.isdigit() else node[p]
        last = parts[-1]
        if value is _DELETE:
            del node[last]
        else:
            node[int(last) if last.isdigit() else last] = value

    return mutate


_DELETE = object()

CASES = [
    # (mutation, key named in the error, words of the rule)
    (_set("buildings[1].footprint_m", [[150, 200], [300, 200], [300, 320], [150, 320]]),
     "buildings[1].footprint_m", "overlaps building 'B1'"),
    (_set("targets[0].waypoints_m", [[20, 200], [880, 200]]),
     "targets[0].waypoints_m", "passes through building 'B1'"),
    (_set("buildings[0].footprint_m", [[60, 130], [190, 130], [120, 200], [190, 290], [60, 290]]),
     "buildings[0].footprint_m", "strictly convex"),
    (_set("buildings[0].footprint_m", [[60, 130], [60, 290], [190, 290], [190, 130]]),
     "buildings[0].footprint_m", "counter-clockwise"),
    (_set("targets[2].speed_mps", -1.0), "targets[2].speed_mps", "speeds must be >= 0"),
    (_set("targets[2].speed_mps", 20.0), "targets[2].speed_mps", "target_limits"),
    (_set("uavs[0].speed_min_mps", -5.0), "uavs[0].speed_min_mps", "must be in [0, 1000] m/s"),
    (_set("uavs[0].speed_min_mps", 40.0), "uavs[0].speed_min_mps", "<= speed_max_mps"),
    (_set("uavs[1].start_xy_m", [120.0, 200.0]), "uavs[1].start_xy_m",
     "starts inside building 'B1'"),
    (_set("uavs[1].start_xy_m", [65.0, 45.0]), "uavs[1].start_xy_m", "closer than"),
    (_set("uavs[0].start_heading_deg", 90.0), "uavs[0].start_heading_deg", "neither loiter circle"),
    (_set("uavs[0].start_speed_mps", 50.0), "uavs[0].start_speed_mps", "must lie in"),
    (_set("uavs[0].speed_max_mph", 85.0), "uavs[0].speed_max_mph", "unknown key"),
    (_set("time.dt_ms", 1000.0), "time.dt_ms", "unknown key"),
    (_set("time.dt_s", _DELETE), "time.dt_s", "required"),
    (_set("buildings[0].height_m", "150"), "buildings[0].height_m", "must be a number"),
    (_set("buildings[0].height_m", True), "buildings[0].height_m", "must be a number"),
    (_set("buildings[0].height_m", -1.0), "buildings[0].height_m", "must be in (0, 10000] m"),
    (_set("time.horizon_steps", 5.0), "time.horizon_steps", "must be an integer"),
    (_set("time.horizon_steps", 0), "time.horizon_steps", "must be >= 1"),
    (_set("uavs[0].heading_change_max_deg", 0.0), "uavs[0].heading_change_max_deg", "(0, 180]"),
    (_set("team.separation_min_m", 400.0), "uavs[0].comm_radius_m", "must exceed"),
    (_set("targets[1].name", "T1"), "targets[1].name", "unique"),
    (_set("targets[0].waypoints_m", [[20, 370], [2000, 370]]), "targets[0].waypoints_m",
     "outside world.extent_m"),
    (_set("targets[1].speed_mps", [7.5, 7.5]), "targets[1].speed_mps", "list of 3"),
    (_set("targets[0].waypoints_m", [[20, 370]]), "targets[0].waypoints_m", "at least 2"),
    (_set("importance.form", "gauss"), "importance.form", "one of pdf, literal"),
    (_set("tracking.fusion", "naive"), "tracking.fusion", "one of"),
    (_set("uavs[0].radar.range_std_m", 0.0), "uavs[0].radar.range_std_m", "must be >= 0.001 m"),
    (_set("uavs[0].radar", {"range_std_m": 1.0, "azimuth_std_deg": 1.0}),
     "uavs[0].radar.elevation_std_deg", "required"),
    (_set("world.extent_m", [[0, 0], [0, 850]]), "world.extent_m", "x_min < x_max"),
    (_set("buildings[0].footprint_m", [[60, 130], [190]]), "buildings[0].footprint_m",
     "at least 3"),
    (_set("buildings[0].footprint_m", [[60, 130], [190, 130], [190, "x"]]),
     "buildings[0].footprint_m[2]", "point [x, y]"),
    (_set("uavs", []), "uavs", "at least 1"),
]


@pytest.mark.parametrize(("mutate", "key", "rule"), CASES, ids=[c[1] + ":" + c[2] for c in CASES])
def test_each_rule_rejects_a_bad_file_with_its_message(mutate, key, rule, build_scenario):
    with pytest.raises(ScenarioError) as info:
        build_scenario(mutate)
    err = info.value
    assert err.key == key
    assert rule in err.rule
    text = str(err)
    assert key in text and rule in text


def test_error_message_shows_the_value(build_scenario):
    with pytest.raises(ScenarioError) as info:
        build_scenario(_set("targets[2].speed_mps", -1.0))
    assert "-1.0" in str(info.value)


def test_load_names_the_file(tmp_path: Path):
    bad = tmp_path / "bad.toml"
    bad.write_text(default_scenario_text().replace("dt_s = 1.0", "dt_s = -1.0"))
    with pytest.raises(ScenarioError, match=r"bad\.toml: time\.dt_s = -1\.0: must be in \[0\.001, 3600\] s"):
        load_scenario(bad)


def test_missing_and_malformed_files(tmp_path: Path):
    with pytest.raises(ScenarioError, match="cannot be read"):
        load_scenario(tmp_path / "nope.toml")
    broken = tmp_path / "broken.toml"
    broken.write_text("name = [unclosed")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_scenario(broken)


def test_round_trip_through_a_file(tmp_path: Path):
    path = tmp_path / "copy.toml"
    path.write_text(default_scenario_text())
    assert load_scenario(path) == default_scenario()


def test_shipped_model_scenarios_load():
    root = Path(__file__).resolve().parents[2] / "models" / "scenarios"
    files = sorted(root.glob("*.toml"))
    assert files, "models/scenarios holds at least one scenario"
    for f in files:
        load_scenario(f)


def test_a_loop_route_checks_its_closing_leg(build_scenario):
    # T4 ends at (30, 500); closing the loop back to (880, 60) cuts through buildings
    with pytest.raises(ScenarioError, match="passes through building"):
        build_scenario(lambda d: d["targets"][3].update(loop=True, speed_mps=6.0))


def test_touching_buildings_are_not_overlapping(build_scenario):
    def mutate(d: dict[str, Any]) -> None:
        d["buildings"] = [
            {"name": "A", "footprint_m": BOX, "height_m": 10.0},
            {"name": "B", "footprint_m": [[10, 0], [20, 0], [20, 10], [10, 10]], "height_m": 10.0},
        ]
        d["targets"] = [{"name": "T", "waypoints_m": [[0, 20], [20, 20]], "speed_mps": 1.0}]
        for u in d["uavs"]:
            for key in ("start_xy_m", "start_heading_deg", "start_speed_mps"):
                u.pop(key)

    sc = build_scenario(mutate)
    assert len(sc.buildings) == 2
