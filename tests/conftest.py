from __future__ import annotations

import copy
import tomllib
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, settings

from minlp_track import Scenario, default_scenario, load_scenario, scenario_from_dict
from minlp_track.scenario import default_scenario_text

settings.register_profile(
    "ci", max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("ci")


@pytest.fixture(scope="session")
def scenario() -> Scenario:
    return default_scenario()


@pytest.fixture(scope="session")
def tiny() -> Any:
    """A one-step window of the one-building world with one target: small enough for SCIP."""
    from minlp_track.simulation import LoopOptions, synthetic_window

    sc = load_scenario(Path(__file__).resolve().parents[1] / "models" / "scenarios" / "one_building.toml")
    w = synthetic_window(sc, 1, 3, LoopOptions(horizon_steps=1))
    return replace(w, target_names=w.target_names[:1], track_mean=w.track_mean[:1],
                   track_cov=w.track_cov[:1])


@pytest.fixture
def scenario_dict() -> dict[str, Any]:
    return tomllib.loads(default_scenario_text())


def modified(mutate: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    data = copy.deepcopy(tomllib.loads(default_scenario_text()))
    mutate(data)
    return data


def build(mutate: Callable[[dict[str, Any]], None]) -> Scenario:
    return scenario_from_dict(modified(mutate))



def make_window(scenario: Scenario, n_uavs: int = 1, step: int = 5, horizon: int | None = None,
                **options: Any):
    """A window of the first n UAVs (all in it), every target tracked near its true state."""
    from minlp_track.simulation import LoopOptions, synthetic_window

    return synthetic_window(scenario, n_uavs, step, LoopOptions(horizon_steps=horizon, **options))
