"""Window JSON is validated as scenarios are: each bad field is refused, naming its key.

Each of these once ran and printed numbers (a gap of "nan %", "-100 %", "-inf %")."""

from __future__ import annotations

import json
import math
from typing import Any

import pytest

from minlp_track.cli import main
from minlp_track.errors import WindowFieldError, WindowFileError
from minlp_track.window import load_window, window_from_dict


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


def _cov(j: int, i: int, k: int, value: float) -> Any:
    def mutate(d: Any) -> None:
        d["track_cov"][j][i][k] = value
    return mutate


BAD = [
    ("nan mean", _set("track_mean", [[math.nan, 0, 0, 0]]), "track_mean", "finite"),
    ("zero sigma", _set("importance.sigma_m", 0.0), "importance.sigma_m", "must be in [0.01, 1e+07] m"),
    ("negative dt", _set("dt_s", -1.0), "dt_s", "must be in (0, 3600] s"),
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
