"""The argparse types of the options' values: each a finite, bounded number (or list) whose
error names the option and the value given (argparse prints it in one line, exit status 2)."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

from ..loop.planners import is_planner_name, planner_rule
from ..world.scenario import HORIZON_STEPS_MAX, RUN_STEPS_MAX

#: The longest time limit accepted (SCIP refuses more than 1e20 s; no run here needs a year).
TIME_LIMIT_MAX_S = 3.2e7


def checked_number(name: str, check: Callable[[float], bool], rule: str,
                   kind: str = "a number") -> Callable[[str], float]:
    """An argparse type: a finite number passing ``check``; the error names the option and value."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: must be {kind}") from None
        if not (math.isfinite(value) and check(value)):
            raise argparse.ArgumentTypeError(f"{name} {text!r}: {rule}")
        return value

    return parse


def method_names(text: str) -> list[str]:
    """``scip,maingo`` → registered method names (argparse type of ``--method``): an unknown one is
    refused naming it and the methods there are."""
    from ..methods import registry

    names = [n.strip() for n in text.split(",") if n.strip()]
    known = registry.names()
    if not names:
        raise argparse.ArgumentTypeError(f"--method {text!r}: name a method ({', '.join(known)})")
    unknown = [n for n in names if n not in known]
    if unknown:
        raise argparse.ArgumentTypeError(f"--method {text!r}: {unknown[0]!r} is no method; the methods are "
                                         f"{', '.join(known)} (minlp-track methods lists them)")
    return names


def positive_seconds(name: str) -> Callable[[str], float]:
    """A finite number of seconds > 0 (nan and inf would never stop), at most a year."""
    return checked_number(name, lambda v: 0 < v <= TIME_LIMIT_MAX_S,
                          f"must be a finite number of seconds > 0 and <= {TIME_LIMIT_MAX_S:g}",
                          "a number of seconds")


def fraction(name: str) -> Callable[[str], float]:
    """A finite number in [0, 1)."""
    return checked_number(name, lambda v: 0.0 <= v < 1.0, "must be in [0, 1)")


def int_at_least(name: str, minimum: int, maximum: int | None = None,
                 why: str = "") -> Callable[[str], int]:
    """An argparse type: an integer >= ``minimum`` (and <= ``maximum``, for the reason ``why``);
    the error names the option and the value."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: must be an integer") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: must be >= {minimum}")
        if maximum is not None and value > maximum:
            raise argparse.ArgumentTypeError(f"{name} {text!r}: must be <= {maximum}{why}")
        return value

    return parse


def horizon(name: str = "--horizon") -> Callable[[str], int]:
    """A planning horizon H in 1..HORIZON_STEPS_MAX."""
    return int_at_least(name, 1, HORIZON_STEPS_MAX, " (the evaluator's memory grows with the horizon)")


def steps(name: str, minimum: int = 0) -> Callable[[str], int]:
    """A step count (or step index) in ``minimum``..RUN_STEPS_MAX."""
    return int_at_least(name, minimum, RUN_STEPS_MAX, " (a run's records grow with its steps)")


def seed() -> Callable[[str], int]:
    """A seed: an integer >= 0."""
    return int_at_least("--seed", 0)


def uav_counts(text: str) -> tuple[int, ...]:
    """``1-5`` or ``1,3,5`` → a tuple of UAV counts (argparse type)."""
    try:
        out: list[int] = []
        for part in text.split(","):
            lo, _, hi = part.partition("-")
            if hi and int(hi) < int(lo):
                raise argparse.ArgumentTypeError(f"--uavs {text!r}: the range {part} runs backwards "
                                                 f"(write {hi}-{lo})")
            out.extend(range(int(lo), int(hi) + 1) if hi else [int(lo)])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--uavs {text!r}: use a range like 1-5 or a list like 1,3,5") from None
    if not out or min(out) < 1:
        raise argparse.ArgumentTypeError(f"--uavs {text!r}: UAV counts must be >= 1")
    return tuple(dict.fromkeys(out))


def horizons(text: str) -> tuple[int, ...]:
    """``5`` or ``3,5`` → horizons (argparse type), each in 1..HORIZON_STEPS_MAX."""
    parse = horizon()
    return tuple(dict.fromkeys(parse(part) for part in text.split(",")))


def planner_name(name: str) -> Callable[[str], str]:
    """A planner's name (argparse type): the registry's, ``module:attribute`` or an entry point's
    (:mod:`minlp_track.loop.plugins`); the module is imported only by the command, before its work
    (:func:`~minlp_track.cli.options.made_planners`)."""

    def parse(text: str) -> str:
        """a planner's name, module:attribute or an entry point's name"""
        if not is_planner_name(text):
            raise argparse.ArgumentTypeError(f"{name} {text!r}: {planner_rule()}")
        return text

    return parse


def planner_list(text: str) -> tuple[str, ...]:
    """``heuristic,scip`` → planners' names (argparse type), each one ``--planner`` takes.

    Each is checked as :func:`planner_name` checks one."""
    out = tuple(dict.fromkeys(p.strip() for p in text.split(",")))
    bad = [p for p in out if not is_planner_name(p)]
    if bad or not out:
        what = f"{bad[0]!r} is no planner: it " if bad else "name planners: each "
        raise argparse.ArgumentTypeError(f"--compare {text!r}: {what}{planner_rule()}")
    return out
