"""Window JSON is validated as scenarios are: each bad field is refused, naming its key.

Each of these once ran and printed numbers (a gap of "nan %", "-100 %", "-inf %")."""

from __future__ import annotations

import json
import math
from typing import Any

import pytest

from minlp_track.cli import main
from minlp_track.core.errors import WindowFieldError, WindowFileError
from minlp_track.problem.window import load_window, window_from_dict


def _set(path: str, value: Any) -> Any:
    def mutate(d: Any) -> None:
        node = d
        *parents, last = path.split(".")
        for p in parents:
            node = node[int(p)] if isinstance(node, list) else node[p]
        if isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value
    return mutate


def _both(*mutations: Any) -> Any:
    def mutate(d: Any) -> None:
        for m in mutations:
            m(d)
    return mutate


def _cov(j: int, i: int, k: int, value: float) -> Any:
    def mutate(d: Any) -> None:
        d["track_cov"][j][i][k] = value
    return mutate


def _second_uav(**changes: Any) -> Any:
    """A second UAV: a copy of the first, 100 m east, with ``changes``."""
    def mutate(d: Any) -> None:
        u = json.loads(json.dumps(d["uavs"][0]))
        u.update({"name": "U9", "xy_m": [u["xy_m"][0] + 100.0, u["xy_m"][1]], **changes})
        d["uavs"].append(u)
    return mutate


BAD = [
    ("nan mean", _set("track_mean", [[math.nan, 0, 0, 0]]), "track_mean", "finite"),
    ("zero sigma", _set("importance.sigma_m", 0.0), "importance.sigma_m", "must be in [0.01, 1e+07] m"),
    ("negative dt", _set("dt_s", -1.0), "dt_s", "must be in [0.001, 3600] s"),
    ("negative variance", _cov(0, 0, 0, -5.0), "track_cov[0]", "positive definite"),
    ("asymmetric covariance", _cov(0, 0, 1, 3.0), "track_cov[0]", "symmetric"),
    ("clockwise footprint", _set("buildings.0.footprint_m", [[0, 0], [0, 10], [10, 10], [10, 0]]),
     "buildings[0].footprint_m", "clockwise"),
    ("uav inside a building", _set("uavs.0.xy_m", [5.0, 5.0]), "uavs[0].xy_m", "inside building"),
    ("unknown key", _set("dt", 1.0), "dt", "unknown key"),
    ("unknown uav key", _set("uavs.0.speed_kmh", 100.0), "uavs[0].speed_kmh", "unknown key"),
    ("tiny radar noise", _set("uavs.0.radar.range_std_m", 1e-300), "uavs[0].radar.range_std_m", ">= 0.001"),
    ("bad los mode", _set("los_mode", "ray"), "los_mode", "must be one of segment, line"),
    ("long horizon", _set("horizon_steps", 100000), "horizon_steps", "must be <= 200"),
    ("wrong mean shape", _set("track_mean", [[0, 0, 0]]), "track_mean", "must have shape (1, 4)"),
    ("fixed control too fast", _set("uavs.0.fixed_controls", [[1000.0, 0.0]]), "uavs[0].fixed_controls[0]",
     "outside the UAV's limits"),
    ("string step", _set("step", "five"), "step", "must be an integer"),
    # values whose arithmetic overflowed into NaN, once printed as a feasible plan and a
    # certified infeasibility
    ("tiny sigma", _set("importance.sigma_m", 1e-300), "importance.sigma_m", "must be in [0.01"),
    ("huge mean", _set("track_mean", [[1e300, 0, 0, 0]]), "track_mean", "positions must lie within"),
    ("huge variance", _cov(0, 0, 0, 1e300), "track_cov[0]", "entries must be <="),
    ("huge process noise", _set("process_noise_psd", 1e300), "process_noise_psd", "must be in [1e-09"),
    ("huge heading", _set("uavs.0.heading_rad", 1e308), "uavs[0].heading_rad", "must be in [-10000"),
    ("400-digit step length", _set("dt_s", 10**400), "dt_s", "must be finite"),
    ("huge arc check", _set("arc_substeps", 1000000), "arc_substeps", "must be <= 64"),
    ("long prior plan", _set("uavs.0.prior_controls", [[30.0, 0.0]] * 50), "uavs[0].prior_controls",
     "must hold 1 to horizon_steps"),
    ("empty prior plan", _set("uavs.0.prior_controls", []), "uavs[0].prior_controls", "must hold 1"),
    ("too fast now", _set("uavs.0.speed_mps", 500.0), "uavs[0].speed_mps", "must be <= speed_max_mps"),
    # valid field by field, impossible as a whole (issue 23 section 5); building B is [0, 10]^2, 150 m
    ("uav on a wall", _set("uavs.0.xy_m", [10.0, 5.0]), "uavs[0].xy_m", "(or on a wall, corner or roof"),
    ("uav at a corner", _set("uavs.0.xy_m", [0.0, 0.0]), "uavs[0].xy_m", "(or on a wall, corner or roof"),
    ("uav 1 nm off a wall", _set("uavs.0.xy_m", [10.0 + 1e-9, 5.0]), "uavs[0].xy_m", "or on a wall"),
    ("uav on the roof", _both(_set("uavs.0.xy_m", [5.0, 5.0]), _set("uavs.0.altitude_m", 150.0)),
     "uavs[0].xy_m", "or on a wall, corner or roof"),
    ("uav below ground", _set("uavs.0.altitude_m", -1.0), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("uav on the ground", _set("uavs.0.altitude_m", 0.0), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("uav in orbit", _set("uavs.0.altitude_m", 4e5), "uavs[0].altitude_m", "must be in (0, 10000] m"),
    ("two uavs one name", _second_uav(name="U1"), "uavs[1].name", "names must be unique"),
    ("two uavs one point", _second_uav(xy_m=[50.0, 300.0]), "uavs[1].xy_m",
     "two UAVs cannot be at one point"),
    ("two uavs one point in xy", _second_uav(xy_m=[50.0, 300.0], altitude_m=120.0), "uavs[1].xy_m",
     "at one point"),
    ("empty uav name", _set("uavs.0.name", ""), "uavs[0].name", "must not be empty"),
    ("blank uav name", _set("uavs.0.name", "   "), "uavs[0].name", "must not be empty"),
    ("two-line uav name", _set("uavs.0.name", "U\n1"), "uavs[0].name", "printable"),
    ("padded target name", _set("target_names", ["T1 "]), "target_names[0]", "blanks"),
    ("empty target name", _set("target_names", [""]), "target_names[0]", "must not be empty"),
    ("two targets one name", _set("target_names", ["T1", "T1"]), "target_names[1]", "names must be unique"),
    ("empty building name", _set("buildings.0.name", ""), "buildings[0].name", "must not be empty"),
    ("float step 1e18", _set("step", 1e18), "step", "must be an integer"),
    ("integer step 1e18", _set("step", 10**18), "step", "must be <= 100000"),
    ("negative step", _set("step", -1), "step", "must be >= 0"),
    ("whole float step", _set("step", 5.0), "step", "must be an integer"),
    ("boolean step", _set("step", True), "step", "must be an integer"),
    ("nan step", _set("step", math.nan), "step", "must be an integer"),
    ("null step", _set("step", None), "step", "must be an integer"),
    ("float horizon", _set("horizon_steps", 1.5), "horizon_steps", "must be an integer"),
    ("boolean horizon", _set("horizon_steps", True), "horizon_steps", "must be an integer"),
    ("zero horizon", _set("horizon_steps", 0), "horizon_steps", "must be >= 1"),
    ("boolean arc check", _set("arc_substeps", False), "arc_substeps", "must be an integer"),
    ("huge sub-intervals", _set("integration_subintervals", 10**30), "integration_subintervals",
     "must be <="),
    ("float sub-intervals", _set("integration_subintervals", 4.0), "integration_subintervals",
     "must be an integer"),
    ("infinite dt", _set("dt_s", math.inf), "dt_s", "must be finite"),
    ("subnormal dt", _set("dt_s", 1e-300), "dt_s", "must be in [0.001, 3600] s"),
    ("nan dt", _set("dt_s", math.nan), "dt_s", "must be finite"),
    ("boolean dt", _set("dt_s", True), "dt_s", "must be a number"),
    ("string dt", _set("dt_s", "1"), "dt_s", "must be a number"),
    ("infinite separation", _set("separation_min_m", -math.inf), "separation_min_m", "must be finite"),
    # integers of 400 digits have no float: an OverflowError traceback in the array readers
    ("400-digit mean", _set("track_mean", [[10**400, 100, 0, 0]]), "track_mean", "must be finite"),
    ("400-digit variance", _cov(0, 0, 0, 10**400), "track_cov", "must be finite"),
]


@pytest.fixture
def window_dict(tiny):
    d = tiny.to_dict()
    d["buildings"] = [{"name": "B", "footprint_m": [[0, 0], [10, 0], [10, 10], [0, 10]], "height_m": 150.0}]
    window_from_dict(json.loads(json.dumps(d)))  # the base is valid
    return d


@pytest.mark.parametrize(("mutate", "key", "rule"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_a_bad_window_field_is_refused_naming_its_key(window_dict, mutate, key, rule):
    d = json.loads(json.dumps(window_dict))
    mutate(d)
    with pytest.raises(WindowFieldError) as exc_info:
        window_from_dict(d, "w.json")
    assert exc_info.value.key == key and rule in exc_info.value.rule
    assert str(exc_info.value).startswith(f"w.json: {key} = ")


def test_duplicate_or_overlapping_buildings_are_refused(window_dict):
    same_name = {"name": "B", "footprint_m": [[20, 0], [30, 0], [30, 10], [20, 10]], "height_m": 9.0}
    overlapping = {"name": "C", "footprint_m": [[5, 5], [15, 5], [15, 15], [5, 15]], "height_m": 9.0}
    for second, rule in ((same_name, "names must be unique"), (overlapping, "overlaps building 'B'")):
        d = json.loads(json.dumps(window_dict))
        d["buildings"].append(second)
        with pytest.raises(WindowFieldError, match=rule):
            window_from_dict(d)


def test_a_top_level_list_is_not_a_window(tmp_path):
    path = tmp_path / "w.json"
    path.write_text("[1, 2, 3]")
    with pytest.raises(WindowFileError, match="must be a table"):
        load_window(path)


def test_the_gap_command_refuses_a_bad_window_before_any_work(window_dict, tmp_path, capsys):
    d = json.loads(json.dumps(window_dict))
    d["track_mean"] = [[float("nan"), 0, 0, 0]]
    path = tmp_path / "w.json"
    path.write_text(json.dumps(d))  # json writes NaN
    assert main(["gap", "--window", str(path)]) == 2
    err = capsys.readouterr().err
    assert "track_mean" in err and "finite" in err and "running" not in err and "Traceback" not in err


def test_a_saved_window_round_trips(tiny, tmp_path):
    w = load_window(tiny.save(tmp_path / "w.json"))
    assert w.to_dict() == json.loads(json.dumps(tiny.to_dict()))


def test_a_key_given_twice_is_refused_not_silently_the_last(tmp_path):
    path = tmp_path / "w.json"
    path.write_text('{"format": "minlp-track-window/1", "step": 1, "step": 2}')
    with pytest.raises(WindowFileError, match="'step' appears twice"):
        load_window(path)


def _track(x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> Any:
    return _set("track_mean", [[x, y, vx, vy]])


def _no_targets(d: Any) -> None:
    d.update(target_names=[], track_mean=[], track_cov=[])


# Windows the closed loop can build (an estimate extrapolated through a corner, a UAV that lost
# every target): the constructor and window_from_dict (census files) take them, the --window
# reader refuses them. The one-step window's target is at (44, 100) now.
UNPLANNABLE = [
    ("target inside a building", _track(5.0, 5.0), "track_mean[0]", "passes through or touches building 'B'"),
    ("target on a wall", _track(10.0, 5.0), "track_mean[0]", "building 'B'"),
    ("target at a corner", _track(10.0, 10.0), "track_mean[0]", "building 'B'"),
    ("target 1 nm off a wall", _track(10.0 + 1e-9, 5.0), "track_mean[0]", "building 'B'"),
    ("target drives into a building", _track(14.0, 5.0, -8.0, 0.0), "track_mean[0]", "building 'B'"),
    ("target drives through between samples", _track(-3.0, 5.0, 16.0, 0.0), "track_mean[0]", "building 'B'"),
    ("target grazes a corner", _track(-2.0, 8.0, 8.0, 8.0), "track_mean[0]", "building 'B'"),
    ("no targets", _no_targets, "target_names", "no targets: nothing to plan"),
    ("no importance anywhere", _set("importance.sigma_m", 0.01), "importance.sigma_m",
     "the importance is 0 at every predicted target position"),
]


@pytest.mark.parametrize(("mutate", "key", "rule"), [b[1:] for b in UNPLANNABLE],
                         ids=[b[0] for b in UNPLANNABLE])
def test_a_window_with_nothing_true_to_plan_is_refused_by_the_file_reader(
        window_dict, tmp_path, capsys, mutate, key, rule):
    d = json.loads(json.dumps(window_dict))
    mutate(d)
    window_from_dict(d)  # the loop can build it: accepted as data
    path = tmp_path / "w.json"
    path.write_text(json.dumps(d))
    with pytest.raises(WindowFieldError) as exc_info:
        load_window(path)
    assert exc_info.value.key == key and rule in exc_info.value.rule
    assert main(["gap", "--window", str(path), "--no-branch-bound"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and key in err and rule in err, err
    assert "running" not in err and "Traceback" not in err


@pytest.mark.parametrize("xy", [[10.0 + 1e-3, 5.0], [-1e-3, -1e-3]], ids=["beside a wall", "beside a corner"])
def test_a_target_just_off_a_building_is_plannable(window_dict, tmp_path, xy):
    d = json.loads(json.dumps(window_dict))
    _track(*xy, 0.0, 1.0)(d)
    path = tmp_path / "w.json"
    path.write_text(json.dumps(d))
    assert load_window(path).n_targets == 1


def test_a_uav_over_a_roof_is_fine(window_dict):
    d = json.loads(json.dumps(window_dict))
    _both(_set("uavs.0.xy_m", [5.0, 5.0]), _set("uavs.0.altitude_m", 150.5))(d)
    assert window_from_dict(d).uavs[0].altitude_m == 150.5


def test_the_constructor_refuses_duplicate_names_and_bad_steps(tiny):
    from dataclasses import replace

    two = replace(tiny.uavs[0], xy_m=(0.0, 400.0))
    for changes, what in (({"uavs": (tiny.uavs[0], two)}, "uavs: names"),
                          ({"step": -1}, "step = -1"), ({"step": 2.5}, "step = 2.5"),
                          ({"target_names": ("T", "T"), "track_mean": [tiny.track_mean[0]] * 2,
                            "track_cov": [tiny.track_cov[0]] * 2}, "target_names: names")):
        with pytest.raises(ValueError, match=what.replace("(", "\\(")):
            replace(tiny, **changes)


def test_every_window_the_closed_loop_builds_reads_back(scenario):
    """What the census stores (window_from_dict of the loop's windows) is never refused."""
    from minlp_track.loop.planners import make_planner
    from minlp_track.loop.simulation import simulate

    seen: list[int] = []

    def check(k: int, i: int, w: Any) -> None:
        seen.append(k)
        assert window_from_dict(json.loads(json.dumps(w.to_dict()))).to_dict() == json.loads(
            json.dumps(w.to_dict()))

    simulate(scenario, 3, 12, 3, make_planner("heuristic", starts=1, evaluations=20), on_window=check,
             random_starts=True)
    assert len(seen) == 36


def test_a_loop_window_without_targets_is_refused_as_a_file_without_them(tiny, monkeypatch, capsys):
    """gap and export on a closed-loop window (no --window) whose picture is empty: one line."""
    from dataclasses import replace

    import numpy as np

    import minlp_track.loop.simulation as simulation

    empty = replace(tiny, target_names=(), track_mean=np.zeros((0, 4)), track_cov=np.zeros((0, 4, 4)))
    monkeypatch.setattr(simulation, "window_at", lambda *args, **kwargs: empty)
    assert main(["gap", "--step", "7", "--no-branch-bound"]) == 2
    err = capsys.readouterr().err
    assert ("minlp-track: error: --step 7: the window of U1 at step 7 of the run (seed 0): "
            "target_names = []") in err
    assert "nothing to plan" in err and "Traceback" not in err
