"""``minlp-track experiment``: the paper's experiment, runs x UAV counts, results as NetCDF."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .console import CliError, failure_line, sweep_bar
from .options import (
    Commands,
    add_dask,
    add_horizon,
    add_planner,
    add_planner_budget,
    add_run_steps,
    add_runs,
    add_scenario,
    add_seed,
    add_uav_counts,
    exact_time_limit,
    made_planners,
    plan_time_limit,
)
from .outputs import distinct_paths, output_path, read_scenario_with_text, writes_outputs

if TYPE_CHECKING:
    from ..studies.experiment import ExperimentSpec


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("experiment", help="the paper's experiment: runs x UAV counts, results as NetCDF")
    add_uav_counts(p)
    add_runs(p)
    add_run_steps(p)
    add_seed(p, "root seed (default 0)")
    add_scenario(p)
    add_planner(p)
    add_planner_budget(p)
    add_horizon(p, "horizon H (default: scenario)")
    add_dask(p)
    p.add_argument("--out", required=True, metavar="results.nc", help="results file (resumed if it exists)")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..studies.experiment import ExperimentSpec, run_experiment

    distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    exact_time_limit_s = exact_time_limit(args)
    made_planners(args)
    sc, text = read_scenario_with_text(args.scenario)
    out = output_path(args.out, "--out", (".nc",))
    try:
        steps = args.steps if args.steps is not None else sc.time.run_steps
        spec = ExperimentSpec(args.uavs, args.runs, steps, args.seed, args.planner, args.starts,
                              args.evaluations, exact_time_limit_s, args.horizon,
                              plan_time_limit_s=plan_time_limit(args))
    except ValueError as exc:
        raise CliError(str(exc)) from None
    bar, progress = sweep_bar(len(spec.uav_counts) * spec.runs, "experiment runs", "run")
    try:
        ds = run_experiment(sc, text, spec, out, args.workers, args.scheduler, progress)
    except (ValueError, RuntimeError, OSError) as exc:
        raise CliError(str(exc)) from None
    finally:
        bar.close()
    return _report(ds, spec, out)


def _report(ds: Any, spec: ExperimentSpec, out: Path) -> int:
    """Print the failed runs (stderr) and how many runs the file holds; 1 if any failed."""
    errors = ds["error"].values.astype(str)
    failed = int((errors != "").sum())
    for c, r in zip(*np.nonzero(errors != ""), strict=True):
        print(f"run {int(r)} with {spec.uav_counts[int(c)]} UAV(s) failed: {failure_line(errors[c, r])}",
              file=sys.stderr)
    print(f"wrote {out}: {int(ds['done'].values.sum())} of {ds['done'].size} runs done, {failed} failed")
    return 1 if failed else 0
