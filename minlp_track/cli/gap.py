"""``minlp-track gap``: the heuristic against certified bounds on one window (the optimality gap)."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .console import CliError, Progress
from .options import (
    Commands,
    add_gap_tol,
    add_methods,
    add_node_limit,
    add_time_limit,
    add_window_selection,
    resolved_methods,
    window_from_args,
)
from .outputs import distinct_paths, input_file, output_path, writes_outputs

if TYPE_CHECKING:
    from ..problem.window import Window
    from ..studies.gap import GapReport


#: The old flags, kept as aliases of ``--method``: each adds its methods.
ALIASES = {"scip": ("scip",), "maingo": ("maingo",), "gurobi": ("gurobi",), "casadi": ("ipopt", "bonmin"),
           "polish": ("polish",)}


def add_parser(sub: Commands) -> None:
    from ..methods.registry import names
    from ..studies.gap import ALWAYS, DEFAULT_METHODS

    p = sub.add_parser("gap", help="heuristic vs certified bounds on one window: the optimality gap")
    add_window_selection(p, "solve")
    add_methods(p, f"the methods to run besides the {' and the '.join(ALWAYS)} bound, comma separated "
                   f"(default {','.join(DEFAULT_METHODS)}; `minlp-track methods` lists them): "
                   f"{', '.join(n for n in names() if n not in ALWAYS)}")
    add_time_limit(p, "time limit in s of each exact method (default 60)", default=60.0)
    add_gap_tol(p, "branch and bound stops at this certified relative gap (default 0.01)", default=None)
    add_node_limit(p, "branch and bound stops after this many boxes: a bound that does not "
                      "depend on the machine's speed (the time limit still applies)")
    p.add_argument("--scip", action="store_true",
                   help="also SCIP on the tightened MINLP (alias of --method scip; off by default: on the "
                        "windows of docs/results.md it never moved the plan or the bound)")
    p.add_argument("--no-branch-bound", action="store_true",
                   help="do not run the branch and bound on the controls (drops bnb from the methods)")
    p.add_argument("--maingo", action="store_true",
                   help="also MAiNGO, a second deterministic global solver, on the tightened MINLP "
                        "(alias of --method maingo; needs pip install 'minlp-track[maingo]')")
    p.add_argument("--gurobi", action="store_true",
                   help="also Gurobi (12+, pip install gurobipy) where the window fits its pip licence "
                        "(200 variables); skipped with the reason otherwise (alias of --method gurobi)")
    p.add_argument("--casadi", action="store_true",
                   help="also Ipopt (relaxation) and Bonmin through CasADi: local values, not bounds "
                        "(alias of --method ipopt,bonmin)")
    p.add_argument("--polish", action="store_true",
                   help="also Ipopt on the smooth piece around the heuristic's plan (native CasADi; local, "
                        "re-checked; the better plan then starts the exact methods; alias of --method "
                        "polish)")
    p.add_argument("--scip-settings", metavar="FILE.set",
                   help="SCIP parameters (default: the packaged minlp_track/data/scip.set)")
    p.add_argument("--planner", metavar="NAMES", type=_planner_names, action="extend",
                   help="also run these planners on the window, comma separated or repeated: any the "
                        "closed loop flies (the registry's, module:attribute, an entry point; docs: "
                        "Planners), each with a generator of --seed, its plan re-evaluated and its gap "
                        "to the best certified bound reported")
    p.add_argument("--json", metavar="FILE", help="the table as JSON")
    p.set_defaults(func=run)


def _planner_names(text: str) -> list[str]:
    """``aimed,mymod:Planner`` → planners' names (argparse type of ``--planner``), each checked by
    its syntax (:func:`~minlp_track.loop.planners.is_planner_name`); made before any work by
    :func:`_made_planners`."""
    from ..loop.planners import is_planner_name, planner_rule

    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names:
        raise argparse.ArgumentTypeError(f"--planner {text!r}: name a planner: {planner_rule()}")
    bad = [n for n in names if not is_planner_name(n)]
    if bad:
        raise argparse.ArgumentTypeError(f"--planner {text!r}: {bad[0]!r} is no planner: it {planner_rule()}")
    return names


@writes_outputs
def run(args: argparse.Namespace) -> int:
    distinct_paths({"--window": args.window, "--scenario": args.scenario,
                    "--scip-settings": args.scip_settings}, {"--json": args.json})
    methods = _methods(args)
    _check_options(args, methods)
    _made_planners(args)
    json_out = output_path(args.json, "--json") if args.json is not None else None
    settings = _scip_settings(args, methods)
    say = Progress()
    win = window_from_args(args, say)
    report = _run_gap(args, win, methods, settings, say)
    return _report(report, json_out, say)


def _methods(args: argparse.Namespace) -> tuple[str, ...]:
    """The registry's names of the methods asked for: ``--method`` (default the branch and bound),
    the alias flags' methods, without the branch and bound with ``--no-branch-bound`` (the
    heuristic and the information bound always run; :func:`minlp_track.studies.gap.run_gap`
    orders them)."""
    from ..studies.gap import DEFAULT_METHODS

    chosen = list(args.method or DEFAULT_METHODS)
    for flag, names in ALIASES.items():
        if getattr(args, flag):
            chosen += names
    return tuple(n for n in dict.fromkeys(chosen) if not (args.no_branch_bound and n == "bnb"))


def _check_options(args: argparse.Namespace, methods: tuple[str, ...]) -> None:
    """Before any work: every method can run here (the install hint otherwise), and options that
    would be ignored are refused: the branch and bound's without it, SCIP's settings without SCIP."""
    if "bnb" not in methods:
        given = [f"--{k.replace('_', '-')}" for k in ("node_limit", "gap_tol")
                 if getattr(args, k) is not None]
        if given:
            why = "--no-branch-bound switches off" if args.no_branch_bound else "--method leaves out (bnb)"
            raise CliError(f"{', '.join(given)}: set the branch and bound, which {why}")
    if "scip" not in methods and args.scip_settings is not None:
        raise CliError("--scip-settings: set SCIP, which runs only with --scip (or --method scip)")
    resolved_methods(methods)


def _made_planners(args: argparse.Namespace) -> None:
    """Before any work: every planner of ``--planner`` is made (an outside one imported and checked
    against the protocol, a registry one available here), else one line naming ``--planner``, the
    value and why."""
    from ..core.errors import SolverMissingError
    from ..loop.plugins import PlannerLoadError
    from ..studies.gap import gap_planners

    for name in dict.fromkeys(args.planner or ()):
        try:
            gap_planners([name], args.time_limit)
        except PlannerLoadError as exc:
            raise CliError(f"--planner {name!r}: {exc.reason}") from None
        except SolverMissingError as exc:
            raise CliError(f"--planner {name!r}: {exc}") from None


def _scip_settings(args: argparse.Namespace, methods: tuple[str, ...]) -> dict[str, Any]:
    """``--scip-settings`` (or the packaged file), read once and checked if SCIP runs."""
    from ..exact.solvers.options import check_scip_settings, read_scip_settings

    try:
        settings = read_scip_settings(input_file(args.scip_settings, "--scip-settings", reads_once=True)
                                      if args.scip_settings is not None else None)
        if "scip" in methods:
            check_scip_settings(settings, args.scip_settings or "<built-in scip.set>")
    except ValueError as exc:
        raise CliError(str(exc)) from None
    return settings


def _run_gap(args: argparse.Namespace, win: Window, methods: tuple[str, ...], settings: dict[str, Any],
             say: Callable[[str], None]) -> GapReport:
    """Every method asked for on the window (:func:`minlp_track.studies.gap.run_gap`)."""
    from ..core.errors import SolverMissingError
    from ..studies.gap import run_gap

    gap_tol = 0.01 if args.gap_tol is None else args.gap_tol
    try:
        return run_gap(win, methods, time_limit_s=args.time_limit, seed=args.seed,
                       settings={"scip": settings} if "scip" in methods else None, node_limit=args.node_limit,
                       gap_tol=gap_tol, planners=args.planner or (),
                       progress=lambda what: say(what if what.startswith(" ") else f"running {what} ..."))
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None


def _report(report: GapReport, json_out: Path | None, say: Callable[[str], None]) -> int:
    """The JSON first, then the table (a second stop signal waits until both are out), then the
    line about a JSON the disk refused; 130 if a method was interrupted."""
    from ..core.signals import deferred
    from ..core.status import TerminationCondition

    with deferred():  # a second stop signal waits until the report is out
        json_error = _save_json(report, json_out)  # the results first: nothing printed can lose them
        print(report.table())
    if json_error is not None:  # the table is out; the one line says which file was lost
        raise CliError(json_error)
    if json_out is not None:
        print(f"wrote {json_out}")
    from ..studies.gap import PlannerStatus

    if any(m.termination is TerminationCondition.INTERRUPTED for m in report.methods) or \
            any(p.status is PlannerStatus.INTERRUPTED for p in report.planners):
        say("minlp-track: interrupted (the table holds what was done)")
        return 130
    return 0


def _save_json(report: GapReport, path: Path | None) -> str | None:
    """Write the gap report's JSON; the one-line error naming the file if the disk refused it
    (printed by the caller after the table, which must not be lost with the file)."""
    from ..core.fileio import OutputError

    if path is None:
        return None
    try:
        report.save_json(path)
    except OutputError as exc:
        return f"--json {exc}"
    return None
