from __future__ import annotations

import copy
import signal
import tomllib
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, settings

from minlp_track import Scenario, default_scenario, load_scenario, scenario_from_dict
from minlp_track.problem.window import Window
from minlp_track.world.scenario import default_scenario_text

# derandomize: every run draws the same examples (a red run can be rerun and looked at; a
# once-in-a-while example does not turn CI red at random — it is found by running with
# --hypothesis-seed, and then it becomes a test of its own)
settings.register_profile(
    "ci", max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow],
    derandomize=True,
)
settings.load_profile("ci")


def pytest_configure(config: pytest.Config) -> None:
    """The tests of signals stop commands the way a terminal does, so the suite starts from a
    terminal's signal dispositions: a runner that starts it in the background (a non-interactive
    shell ignores SIGINT in its background jobs) or under ``nohup`` (SIGHUP ignored) would pass the
    ignoring on to every child command, which then rightly keeps ignoring it (the CLI leaves an
    ignored signal ignored), and those tests would fail for the way the suite was started."""
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    for sig in (signal.SIGHUP, signal.SIGTERM):
        if signal.getsignal(sig) is signal.SIG_IGN:
            signal.signal(sig, signal.SIG_DFL)


@pytest.fixture(scope="session")
def scenario() -> Scenario:
    return default_scenario()


@pytest.fixture(scope="session")
def tiny() -> Any:
    """A one-step window of the one-building world with one target: small enough for SCIP."""
    from minlp_track.examples import synthetic_window
    from minlp_track.loop.simulation import LoopOptions

    sc = load_scenario(Path(__file__).resolve().parents[1] / "models" / "scenarios" / "one_building.toml")
    w = synthetic_window(sc, 1, 3, LoopOptions(horizon_steps=1))
    return replace(w, target_names=w.target_names[:1], track_mean=w.track_mean[:1],
                   track_cov=w.track_cov[:1])


@pytest.fixture
def scenario_dict() -> dict[str, Any]:
    return tomllib.loads(default_scenario_text())


def _modified(mutate: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    data = copy.deepcopy(tomllib.loads(default_scenario_text()))
    mutate(data)
    return data


def _build(mutate: Callable[[dict[str, Any]], None]) -> Scenario:
    return scenario_from_dict(_modified(mutate))


def _make_window(scenario: Scenario, n_uavs: int = 1, step: int = 5, horizon: int | None = None,
                 **options: Any) -> Window:
    from minlp_track.examples import synthetic_window
    from minlp_track.loop.simulation import LoopOptions

    return synthetic_window(scenario, n_uavs, step, LoopOptions(horizon_steps=horizon, **options))


# Helpers as fixtures (not ``from conftest import ...``, which breaks under --import-mode=importlib).
# Session-scoped: they return plain functions, and hypothesis tests may use them.


@pytest.fixture(scope="session")
def build_scenario() -> Callable[[Callable[[dict[str, Any]], None]], Scenario]:
    """``build_scenario(mutate)``: the default scenario's TOML data, changed in place by
    ``mutate(data)``, loaded (so validation errors are raised)."""
    return _build


@pytest.fixture(scope="session")
def make_window() -> Callable[..., Window]:
    """``make_window(scenario, n_uavs=1, step=5, horizon=None, **loop_options)``: a window of the
    first n UAVs (all in it), every target tracked near its true state."""
    return _make_window
