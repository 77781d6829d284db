"""The options several commands share, each declared once here (its name, type, default and
checks; the help text may say what it means for the command), and the checks that read them:
the UAV count against the scenario, ``--exact-time-limit`` against the planners, the covariance
rule, and the window a command works on (:func:`window_from_args`).

A command declares its options in the order ``--help`` lists them, calling these functions.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import TypeAlias

from ..loop.planners import PLANNER_NAMES, TIMED_PLANNERS
from ..problem.window import Window
from ..world.entities import Scenario
from . import values
from .console import CliError, Progress, step_progress
from .outputs import input_file, read_scenario

#: The exact planner's time limit per plan when --exact-time-limit is not given (s).
EXACT_TIME_LIMIT_S = 10.0
#: What ``--planner`` accepts: the registry's methods that fly the loop (``TIMED_PLANNERS``, those
#: of them with a time limit per plan, take ``--exact-time-limit``).
PLANNER_CHOICES = PLANNER_NAMES
#: The window chosen when neither ``--window`` nor these options are given.
WINDOW_DEFAULTS = {"horizon": 5, "uavs": 1, "step": 5}

#: Where options are declared: a parser, or one of its (mutually exclusive) groups.
Options: TypeAlias = argparse._ActionsContainer
#: What each command's ``add_parser`` adds its parser to (``add_subparsers()``).
Commands: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"


def add_scenario(p: Options) -> None:
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")


def add_seed(p: Options, help: str) -> None:
    p.add_argument("--seed", type=values.seed(), default=0, help=help)


def add_uavs(p: Options, help: str, default: int | None = None) -> None:
    """``--uavs N``: the UAVs of one run (see :func:`check_uav_count`)."""
    p.add_argument("--uavs", type=values.int_at_least("--uavs", 1), default=default, help=help)


def add_uav_counts(p: Options) -> None:
    """``--uavs 1-5``: the UAV counts of a sweep."""
    p.add_argument("--uavs", type=values.uav_counts, default=(1, 2, 3, 4, 5),
                   help="UAV counts, e.g. 1-5 (default)")


def add_horizon(p: Options, help: str) -> None:
    p.add_argument("--horizon", type=values.horizon(), help=help)


def add_random_starts(p: Options) -> None:
    p.add_argument("--random-starts", action="store_true", help="random UAV starts from the seed")


def add_runs(p: Options) -> None:
    """A sweep's runs per UAV count and steps per run."""
    p.add_argument("--runs", type=values.int_at_least("--runs", 1, 10_000), default=10,
                   help="runs per UAV count (default 10)")


def add_run_steps(p: Options) -> None:
    p.add_argument("--steps", type=values.steps("--steps", 1), help="steps per run (default: scenario)")


def add_planner(p: Options, help: str | None = None) -> None:
    """``--planner``: a registry planner (:data:`PLANNER_CHOICES`) or an outside one."""
    p.add_argument("--planner", type=values.planner_name("--planner"), default="heuristic", metavar="PLANNER",
                   help=f"{', '.join(PLANNER_CHOICES)}, or an outside planner (docs: Planners)"
                        + (f"; {help}" if help else ""))


def made_planners(args: argparse.Namespace, compare: Sequence[str] = ()) -> None:
    """Before any work: every outside planner of ``--planner`` and ``compare`` (``--compare``)
    imports and is a planner, else one line naming the option, the value and why
    (:class:`~minlp_track.loop.plugins.PlannerLoadError`)."""
    from ..loop.planners import planner_source
    from ..loop.plugins import PlannerLoadError

    for option, name in [("--planner", args.planner), *(("--compare", n) for n in compare)]:
        try:
            planner_source(name)
        except PlannerLoadError as exc:
            raise CliError(f"{option} {name!r}: {exc.reason}") from None


def add_heuristic_budget(p: Options, starts_help: str, evaluations_help: str) -> None:
    """The Nelder-Mead heuristic's starts and evaluations per plan."""
    p.add_argument("--starts", type=values.int_at_least("--starts", 1, 10_000), default=8, help=starts_help)
    p.add_argument("--evaluations", type=values.int_at_least("--evaluations", 1, 100_000_000), default=1200,
                   help=evaluations_help)


def add_planner_budget(p: Options) -> None:
    """What every planner flown or compared gets: the heuristic's starts and evaluations per plan,
    and an exact planner's time limit per plan (``simulate``, ``experiment``, ``census``)."""
    add_heuristic_budget(p, "Nelder-Mead starts per plan", "evaluation budget per plan")
    p.add_argument("--exact-time-limit", type=values.positive_seconds("--exact-time-limit"), default=None,
                   help=f"time limit per plan of a planner {' / '.join(TIMED_PLANNERS)} "
                        f"(default {EXACT_TIME_LIMIT_S:g} s)")
    p.add_argument("--plan-time-limit", type=values.positive_seconds("--plan-time-limit"), default=None,
                   help="an outside planner's time limit per plan: a plan that takes longer fails "
                        "(checked when it returns; default none)")


def add_methods(p: Options, help: str) -> None:
    """``--method scip,maingo`` (repeatable): methods of the registry by name."""
    p.add_argument("--method", metavar="NAMES", type=values.method_names, action="extend", help=help)


def resolved_methods(names: Sequence[str], option: str = "--method") -> None:
    """Before any work: every method named can run here, else one line naming it with the install
    hint (:func:`minlp_track.methods.registry.resolve`)."""
    from ..core.errors import SolverMissingError
    from ..methods import registry

    try:
        registry.resolve(names)
    except (SolverMissingError, ValueError) as exc:
        raise CliError(f"{option}: {exc}") from None


def add_time_limit(p: Options, help: str, default: float | None) -> None:
    p.add_argument("--time-limit", type=values.positive_seconds("--time-limit"), default=default, help=help)


def add_node_limit(p: Options, help: str) -> None:
    p.add_argument("--node-limit", type=values.int_at_least("--node-limit", 1), default=None, help=help)


def add_gap_tol(p: Options, help: str, default: float | None) -> None:
    p.add_argument("--gap-tol", type=values.fraction("--gap-tol"), default=default, help=help)


def add_integration(p: Options, default: str) -> None:
    """The covariance rule of the windows (:attr:`minlp_track.problem.window.Window.integration`)."""
    from ..problem.window import INTEGRATION_RULES, SUBINTERVALS_MAX

    p.add_argument("--integration", choices=INTEGRATION_RULES, default=None,
                   help="how the covariances (12)-(14) are carried over a step: the exact discrete "
                        "equivalent, or the paper's Kalman-Bucy equation solved exactly over "
                        f"sub-intervals {default}")
    p.add_argument("--subintervals", type=values.int_at_least("--subintervals", 1, SUBINTERVALS_MAX),
                   default=None, help="sub-intervals per step of --integration kalman-bucy (default 4)")


def add_window_selection(p: Options, verb: str) -> None:
    """The options that choose a window (see :func:`window_from_args`)."""
    add_horizon(p, "horizon H (default 5)")
    add_scenario(p)
    add_uavs(p, "UAVs in the run (default 1)")
    p.add_argument("--step", type=values.steps("--step"), help="step of the window (default 5)")
    add_seed(p, "seed of the run and the heuristic (default 0)")
    p.add_argument("--window", metavar="FILE.json", help=f"{verb} this saved window instead")
    add_integration(p, "(default: discrete; with --window: the window's)")


def add_dask(p: argparse.ArgumentParser) -> None:
    """Where a sweep's tasks run (:mod:`minlp_track.loop.dist`): ``--workers`` or ``--scheduler``."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=values.int_at_least("--workers", 1),
                       help="local Dask cluster of N worker processes")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, tcp://host:port")


def check_uav_count(n: int, sc: Scenario) -> None:
    """``--uavs n`` refused if the scenario defines fewer UAVs."""
    if n > len(sc.uavs):
        raise CliError(f"--uavs {n}: the scenario defines only {len(sc.uavs)} UAVs")


def exact_time_limit(args: argparse.Namespace, compare: Sequence[str] | None = None) -> float:
    """``--exact-time-limit``, refused where no planner flown (``--planner``) or compared
    (``compare``: the census's ``--compare``; None for a command without it) reads it (it
    would be ignored)."""
    if args.exact_time_limit is not None and not {args.planner, *(compare or ())} & set(TIMED_PLANNERS):
        where = "with --planner" if compare is None else "when --planner or --compare names"
        raise CliError(f"--exact-time-limit: applies only {where} {' or '.join(TIMED_PLANNERS)}")
    return EXACT_TIME_LIMIT_S if args.exact_time_limit is None else float(args.exact_time_limit)


def plan_time_limit(args: argparse.Namespace, compare: Sequence[str] = ()) -> float | None:
    """``--plan-time-limit``, refused unless ``--planner`` or ``compare`` (``--compare``) names an
    outside planner (the only ones it applies to)."""
    from ..loop.planners import is_outside

    if args.plan_time_limit is not None and not any(map(is_outside, [args.planner, *compare])):
        raise CliError("--plan-time-limit: applies only to an outside planner (module:attribute or an "
                       "entry point's name)")
    return None if args.plan_time_limit is None else float(args.plan_time_limit)


def integration_choice(args: argparse.Namespace, window: Window | None = None) -> tuple[str, int]:
    """The rule and sub-intervals asked for: the options, else the window's, else the defaults;
    ``--subintervals`` without the continuous rule is refused rather than ignored."""
    rule = args.integration or (window.integration if window is not None else "discrete")
    n = args.subintervals or (window.integration_subintervals if window is not None else 4)
    if args.subintervals is not None and rule != "kalman-bucy":
        raise CliError(f"--subintervals {args.subintervals}: read only by --integration kalman-bucy "
                       f"(the rule here is {rule})")
    return rule, n


def window_from_args(args: argparse.Namespace, say: Callable[[str], None] | None = None) -> Window:
    """The window a command works on: ``--window FILE``, or UAV 1's window of a closed-loop run.
    A saved window fixes its UAVs, step, horizon and scenario: options that would choose them
    are refused beside ``--window`` rather than ignored."""
    if args.window is None:
        return _window_of_run(args, say or Progress())
    from ..problem.window import load_window

    chosen = [f"--{k}" for k in ("horizon", "uavs", "step", "scenario") if getattr(args, k) is not None]
    if chosen:
        raise CliError(f"--window {args.window}: cannot be combined with {', '.join(chosen)} "
                       "(the saved window fixes them)")
    win = load_window(input_file(args.window, "--window", reads_once=True))
    rule, n = integration_choice(args, win)
    if (rule, n) != (win.integration, win.integration_subintervals):
        win = replace(win, integration=rule, integration_subintervals=n)
    return win


def _window_of_run(args: argparse.Namespace, say: Callable[[str], None]) -> Window:
    """UAV 1's window at ``--step`` of the closed loop the options describe (their defaults:
    :data:`WINDOW_DEFAULTS`, written into ``args``)."""
    from ..loop.simulation import LoopOptions, window_at
    from ..problem.window import nothing_to_plan

    rule, n = integration_choice(args)
    for key, default in WINDOW_DEFAULTS.items():
        if getattr(args, key) is None:
            setattr(args, key, default)
    sc = read_scenario(args.scenario)
    check_uav_count(args.uavs, sc)
    say(f"building the window: closed loop with {args.uavs} UAV(s) to step {args.step} "
        f"(seed {args.seed}) ...")
    options = LoopOptions(horizon_steps=args.horizon, integration=rule, integration_subintervals=n)
    win = window_at(sc, args.uavs, args.step, args.seed, options=options,
                    progress=step_progress(say, args.step))
    empty = nothing_to_plan(win)  # as load_window refuses such a file (window.check_plannable)
    if empty is not None:
        raise CliError(f"--step {args.step}: the window of {win.uavs[0].name} at step {args.step} of the "
                       f"run (seed {args.seed}): {empty[0]} = {empty[1]!r}: {empty[2]}")
    return win
