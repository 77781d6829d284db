"""Planners written outside the package, good and bad, for the plug-in tests (copied into a
temporary folder under a fresh module name, then named as ``module:attribute``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from minlp_track.planning.base import PlanResult, result_from_evaluation

__version__ = "2.5"


class Straight:
    """Every UAV flies straight at the middle of its speed range (one evaluation)."""

    name = "straight"

    def plan(self, window: Any, rng: np.random.Generator) -> PlanResult:
        lo, hi = window.control_bounds()
        controls = (lo + hi) / 2
        controls[..., 1] = np.clip(0.0, lo[..., 1], hi[..., 1])
        return result_from_evaluation(self.name, window, controls, 1, 0.0)


def make() -> Straight:
    """A factory."""
    return Straight()


instance = Straight()
not_a_planner = 3


class NeedsArguments(Straight):
    def __init__(self, k: int) -> None:
        self.k = k


def broken_factory() -> Straight:
    raise RuntimeError("no licence")


class NoPlan:
    name = "no-plan"


class Raises(Straight):
    name = "raises"

    def plan(self, window: Any, rng: np.random.Generator) -> PlanResult:
        raise ZeroDivisionError("boom")


class RaisesForTheSecondUav(Straight):
    """Fails in every window planned by the second UAV (its runs fail; one-UAV runs do not)."""

    name = "second-fails"

    def plan(self, window: Any, rng: np.random.Generator) -> PlanResult:
        if window.uavs[0].name == "U2":  # the planning UAV comes first
            raise ZeroDivisionError("second UAV")
        return super().plan(window, rng)


class _Altered(Straight):
    def alter(self, res: PlanResult) -> Any:
        raise NotImplementedError

    def plan(self, window: Any, rng: np.random.Generator) -> Any:
        return self.alter(super().plan(window, rng))


class WrongShape(_Altered):
    def alter(self, res: PlanResult) -> Any:
        return PlanResult(self.name, res.solution, res.objective, res.violations, res.controls[:, :1],
                          res.xy, 1, 0.0)


class NotFinite(_Altered):
    def alter(self, res: PlanResult) -> Any:
        c = res.controls.copy()
        c[0, 0, 0] = np.nan
        return PlanResult(self.name, res.solution, res.objective, res.violations, c, res.xy, 1, 0.0)


class NotAResult(_Altered):
    def alter(self, res: PlanResult) -> Any:
        return {"controls": res.controls}


class Boasts(_Altered):
    """Claims an objective far below its plan's: the evaluator's is recorded."""

    def alter(self, res: PlanResult) -> Any:
        return PlanResult(self.name, res.solution, -1e9, {}, res.controls, res.xy, 1, 0.0)


class Sleeps(Straight):
    """Takes at least 50 ms per plan (for a time limit far below it)."""

    name = "sleeps"

    def plan(self, window: Any, rng: np.random.Generator) -> PlanResult:
        import time

        time.sleep(0.05)
        return super().plan(window, rng)
