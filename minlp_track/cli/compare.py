"""``minlp-track compare``: the closed loop flown by several planners on the same runs, their
paired differences with 95 % bootstrap intervals (:mod:`minlp_track.studies.compare`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .console import CliError, failure_line, sweep_bar
from .options import (
    EXACT_TIME_LIMIT_S,
    Commands,
    add_dask,
    add_horizon,
    add_integration,
    add_planner_budget,
    add_run_steps,
    add_runs,
    add_scenario,
    add_seed,
    add_uav_counts,
    check_uav_count,
    integration_choice,
)
from .outputs import distinct_paths, output_path, read_scenario_with_text, writes_outputs

if TYPE_CHECKING:
    from ..studies.compare import CompareSpec
    from ..world.entities import Scenario


def planners_option(text: str) -> tuple[str, ...]:
    """``heuristic,aimed`` → at least two distinct planners' names (argparse type of
    ``--planners``), each one ``--planner`` takes; the error names the option and the value."""
    from ..loop.planners import is_planner_name, planner_rule

    names = tuple(p.strip() for p in text.split(","))
    if len([n for n in names if n]) < 2 or "" in names:
        raise argparse.ArgumentTypeError(f"--planners {text!r}: name at least two planners, "
                                         "comma-separated (the first is the reference)")
    twice = [n for i, n in enumerate(names) if n in names[:i]]
    if twice:
        raise argparse.ArgumentTypeError(f"--planners {text!r}: names {twice[0]} twice")
    bad = [n for n in names if not is_planner_name(n)]
    if bad:
        raise argparse.ArgumentTypeError(f"--planners {text!r}: {bad[0]!r} is no planner: it "
                                         f"{planner_rule()}")
    return names


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("compare", help="the closed loop flown by several planners on the same runs: "
                                       "paired differences with bootstrap intervals")
    p.add_argument("--planners", type=planners_option, required=True, metavar="P1,P2,...",
                   help="planners to compare, the first the reference (e.g. heuristic,aimed,polish; "
                        "outside planners as module:attribute)")
    add_uav_counts(p)
    add_runs(p)
    add_run_steps(p)
    add_seed(p, "root seed: the experiment's runs (default 0)")
    add_scenario(p)
    add_horizon(p, "horizon H (default: scenario)")
    add_integration(p, "(default: discrete)")
    add_planner_budget(p)
    add_dask(p)
    p.add_argument("--out", required=True, metavar="compare.nc",
                   help="comparison file (resumed if it exists)")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..studies.compare import compare_table, run_compare

    distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    sc, text = read_scenario_with_text(args.scenario)
    out = output_path(args.out, "--out", (".nc",))
    spec = _spec(args, sc)
    total = len(spec.planners) * len(spec.uav_counts) * spec.runs
    bar, progress = sweep_bar(total, "compare runs", "run")
    try:
        ds = run_compare(sc, text, spec, out, args.workers, args.scheduler, progress)
    except KeyboardInterrupt:
        bar.close()
        print(f"minlp-track: interrupted; the finished runs are in {out} (the same command resumes)",
              file=sys.stderr)
        return 130
    except (ValueError, RuntimeError, OSError) as exc:
        raise CliError(str(exc)) from None
    finally:
        bar.close()
    print(compare_table(ds))
    return _report(ds, out)


def _spec(args: argparse.Namespace, sc: Scenario) -> CompareSpec:
    """The comparison's spec from its options, checked (a CliError naming the option otherwise)."""
    from ..loop.planners import TIMED_PLANNERS, is_outside, planner_source
    from ..loop.plugins import PlannerLoadError
    from ..studies.compare import CompareSpec

    check_uav_count(max(args.uavs), sc)
    if args.exact_time_limit is not None and not set(args.planners) & set(TIMED_PLANNERS):
        raise CliError("--exact-time-limit: applies only when --planners names "
                       f"{' or '.join(TIMED_PLANNERS)}")
    if args.plan_time_limit is not None and not any(map(is_outside, args.planners)):
        raise CliError("--plan-time-limit: applies only to an outside planner (module:attribute or an "
                       "entry point's name)")
    for name in args.planners:  # an outside planner is made before any work
        try:
            planner_source(name)
        except PlannerLoadError as exc:
            raise CliError(f"--planners {name!r}: {exc.reason}") from None
    rule, n = integration_choice(args)
    steps = args.steps if args.steps is not None else sc.time.run_steps
    limit = EXACT_TIME_LIMIT_S if args.exact_time_limit is None else float(args.exact_time_limit)
    try:
        return CompareSpec(args.planners, args.uavs, args.runs, steps, args.seed, args.starts,
                           args.evaluations, limit, args.horizon, rule, n, args.plan_time_limit)
    except ValueError as exc:
        raise CliError(str(exc)) from None


def _report(ds: Any, out: Path) -> int:
    """Print the failed runs (stderr) and where the file is; 1 if any failed."""
    from ..studies.compare import planner_failures

    failures = planner_failures(ds)
    for planner, n, r, error in failures:
        print(f"run {r} with {n} UAV(s), planner {planner}, failed: {failure_line(error)}", file=sys.stderr)
    done = int(ds["done"].values.sum())
    print(f"wrote {out}: {done} of {ds['done'].size} runs done, {len(failures)} failed")
    return 1 if failures else 0
