"""``minlp-track census``: certify the windows the closed loop plans (the heuristic's
optimality gap over the whole experiment)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from . import values
from .console import CliError, failure_line, sweep_bar
from .options import (
    Commands,
    add_dask,
    add_gap_tol,
    add_integration,
    add_node_limit,
    add_planner,
    add_planner_budget,
    add_run_steps,
    add_runs,
    add_scenario,
    add_seed,
    add_time_limit,
    add_uav_counts,
    check_uav_count,
    exact_time_limit,
    integration_choice,
    made_planners,
    plan_time_limit,
)
from .outputs import distinct_paths, free_names, output_path, read_scenario_with_text, writes_outputs

if TYPE_CHECKING:
    from ..studies.census import CensusSpec
    from ..world.entities import Scenario

#: The census's branch-and-bound budget per window when neither limit is given (boxes).
CENSUS_NODE_LIMIT = 20_000


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("census", help="certify the windows the closed loop plans: the heuristic's "
                                      "optimality gap over the whole experiment")
    add_uav_counts(p)
    add_runs(p)
    add_run_steps(p)
    p.add_argument("--every", type=values.int_at_least("--every", 1), default=10,
                   help="certify every UAV's window at steps 0, K, 2K, ... (default 10)")
    p.add_argument("--horizon", type=values.horizons, help="horizon H, or several: 3,5 (default: scenario)")
    add_seed(p, "root seed: the experiment's runs (default 0)")
    add_scenario(p)
    add_integration(p, "(default: discrete); the loop and the certified windows use it")
    budget = p.add_mutually_exclusive_group()
    add_node_limit(budget, f"boxes per window for the branch and bound (default {CENSUS_NODE_LIMIT:,}; "
                           "reproducible on every machine)")
    add_time_limit(budget, "seconds per window for the branch and bound instead (not reproducible)",
                   default=None)
    add_gap_tol(p, "the branch and bound stops at this certified gap (default 0.01)", default=0.01)
    add_planner(p, "the planner flown")
    p.add_argument("--compare", type=values.planner_list, default=None,
                   help="planners also run on the same windows, e.g. heuristic (comma-separated)")
    add_planner_budget(p)
    at_least_0 = values.checked_number("--save-above", lambda v: v >= 0, "must be >= 0")
    p.add_argument("--save-above", type=at_least_0, default=0.05,
                   help="save windows whose certified gap exceeds this (default 0.05) as JSON in "
                        "<out>.windows/")
    add_dask(p)
    p.add_argument("--out", required=True, metavar="census.nc", help="census file (resumed if it exists)")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..studies.census import run_census

    distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    sc, text = read_scenario_with_text(args.scenario)
    out = output_path(args.out, "--out", (".nc",))
    _windows_free(out)
    spec = _spec(args, sc)
    total = sum(len(spec.sampled_steps) * n for n in spec.uav_counts) * spec.runs * len(spec.horizons)
    bar, progress = sweep_bar(total, "census windows", "window")
    try:
        ds = run_census(sc, text, spec, out, args.workers, args.scheduler, progress)
    except KeyboardInterrupt:
        bar.close()
        print(f"minlp-track: interrupted; the finished windows are in {out} (the same command "
              "resumes)", file=sys.stderr)
        return 130
    except (ValueError, RuntimeError, OSError) as exc:
        raise CliError(str(exc)) from None
    finally:
        bar.close()
    return _report(ds, spec, out)


def _spec(args: argparse.Namespace, sc: Scenario) -> CensusSpec:
    """The census's spec from its options, checked (a CliError naming the option otherwise)."""
    from ..studies.census import CensusSpec

    check_uav_count(max(args.uavs), sc)
    steps = args.steps if args.steps is not None else sc.time.run_steps
    if args.every > steps:
        raise CliError(f"--every {args.every}: must be <= --steps {steps} (no window would be taken "
                       "after step 0 otherwise)")
    if args.compare and args.planner in args.compare:
        raise CliError(f"--compare {','.join(args.compare)}: names the flown --planner {args.planner}")
    limit = exact_time_limit(args, compare=args.compare or ())
    rule, n = integration_choice(args)
    made_planners(args, args.compare or ())
    node_limit = CENSUS_NODE_LIMIT if args.time_limit is None and args.node_limit is None else args.node_limit
    try:
        return CensusSpec(args.uavs, args.runs, steps, args.every, args.horizon or (sc.time.horizon_steps,),
                          args.seed, node_limit, args.time_limit, args.gap_tol, args.planner,
                          tuple(args.compare or ()), args.starts, args.evaluations, args.save_above, limit,
                          plan_time_limit(args, args.compare or ()), rule, n if rule == "kalman-bucy" else 4)
    except ValueError as exc:
        raise CliError(str(exc)) from None


def _report(ds: Any, spec: CensusSpec, out: Path) -> int:
    """Print the census's table, its failed windows (stderr) and where the files are."""
    from ..studies.census import census_table, windows_dir

    print(census_table(ds))
    errors = ds["error"].values.astype(str)
    for at in zip(*np.nonzero(errors != ""), strict=True):
        h, c, r, k, o = (int(v) for v in at)
        print(f"window failed (H = {spec.horizons[h]}, {spec.uav_counts[c]} UAV(s), run {r}, step "
              f"{spec.sampled_steps[k]}, UAV {o + 1}): {failure_line(errors[at])}", file=sys.stderr)
    saved = windows_dir(out)
    n_saved = len(list(saved.glob("*.json"))) if saved.is_dir() else 0
    print(f"wrote {out}" + (f"; {n_saved} window(s) with a certified gap above "
                            f"{100 * spec.save_above:g} % in {saved}/" if n_saved else ""))
    return 1 if (errors != "").any() else 0


def _windows_free(out: Path) -> None:
    """The census's folder of saved windows, ``<out>.windows/``: refused before the work if a
    file (or anything but a folder) has its name, or holds a non-file named like a window."""
    from ..core.fileio import file_kind
    from ..studies.census import windows_dir

    folder = windows_dir(out)
    kind = file_kind(folder)
    if kind not in (None, "a directory"):
        raise CliError(f"--out {out}: {folder} is {kind}; the census saves its windows in a folder of "
                       "that name (move it away or choose another --out)")
    if kind is not None:
        free_names(folder, sorted(p.name for p in folder.iterdir() if p.suffix == ".json"), f"--out {out}")
