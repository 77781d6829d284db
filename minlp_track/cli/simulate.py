"""``minlp-track simulate``: run the decentralized receding-horizon closed loop."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..core.status import SolutionStatus
from . import values
from .console import CliError
from .options import (
    Commands,
    add_horizon,
    add_planner,
    add_planner_budget,
    add_random_starts,
    add_scenario,
    add_seed,
    add_uavs,
    check_uav_count,
    exact_time_limit,
    plan_time_limit,
)
from .outputs import PICTURE_SUFFIXES, distinct_paths, output_path, read_scenario, writes_outputs

if TYPE_CHECKING:
    from ..loop.simulation import RunResult
    from ..world.entities import Scenario


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("simulate", help="run the decentralized receding-horizon closed loop")
    add_uavs(p, "number of UAVs (default 1)", default=1)
    p.add_argument("--steps", type=values.steps("--steps"), help="steps (default: the scenario's run_steps)")
    add_seed(p, "seed of every random draw (default 0)")
    add_scenario(p)
    add_horizon(p, "planning horizon H (default: scenario)")
    add_random_starts(p)
    add_planner(p, "aimed: the aimed planner; scip / bnb: SCIP or the branch and bound on the "
                   "controls (to a 1 %% gap), warm-started with the heuristic, the better plan flown")
    add_planner_budget(p)
    p.add_argument("--plot", metavar="FILE.png", help="paths and min |Sigma| per target")
    p.add_argument("--animate", metavar="FILE.gif", help="animation of the run")
    p.add_argument("--json", metavar="FILE", help="the run's numbers as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ..loop.planners import make_planner
    from ..loop.plugins import PlannerFailure, PlannerLoadError
    from ..loop.simulation import LoopOptions, check_contact_margin, simulate

    distinct_paths({"--scenario": args.scenario},
                   {"--plot": args.plot, "--animate": args.animate, "--json": args.json})
    exact_time_limit_s = exact_time_limit(args)
    sc = read_scenario(args.scenario)
    check_uav_count(args.uavs, sc)
    outputs = {opt: output_path(v, opt, suffixes) for opt, v, suffixes in
               (("--plot", args.plot, PICTURE_SUFFIXES), ("--animate", args.animate, (".gif",)),
                ("--json", args.json, ())) if v is not None}
    steps = args.steps if args.steps is not None else sc.time.run_steps
    for warning in check_contact_margin(sc, args.uavs):
        print(f"warning: UAVs out of contact could collide within one step: {warning}", file=sys.stderr)
    try:
        planner = make_planner(args.planner, args.starts, args.evaluations, exact_time_limit_s,
                               plan_time_limit(args))
    except PlannerLoadError as exc:
        raise CliError(f"--planner {args.planner!r}: {exc.reason}") from None
    options = LoopOptions(horizon_steps=args.horizon)
    with tqdm(total=steps, desc=f"simulate {args.uavs} UAV(s)", unit="step",
              disable=args.quiet or None) as bar:
        try:
            result = simulate(sc, args.uavs, steps, args.seed, planner, options,
                              random_starts=args.random_starts, progress=lambda k: bar.update(1))
        except PlannerFailure as exc:  # an outside planner's failure: the run has no result
            raise CliError(f"--planner {args.planner}: {exc}") from None
    print(f"{sc.name}: {args.uavs} UAV(s), {steps} steps of {result.dt_s:g} s, seed {args.seed}")
    _print_run(result)
    _save_outputs(sc, result, outputs)
    return 0


def _print_run(result: RunResult) -> None:
    """The run's plans, collisions, separation and each target's tracking."""
    infeasible = sum(not SolutionStatus(s).has_plan for row in result.plan_status for s in row)
    plans = sum(len(row) for row in result.plan_status)
    final = result.min_det[:, -1]
    print(f"plans: {plans}, infeasible {infeasible}, median planning time "
          f"{np.median(result.plan_wall_s) * 1e3 if plans else 0.0:.0f} ms; "
          f"building entries {result.building_entries}; min separation "
          + (f"{result.min_separation_m:.1f} m" if math.isfinite(result.min_separation_m) else "- (one UAV)"))
    for j, name in enumerate(result.target_names):
        held = np.flatnonzero(~np.isnan(result.min_det[j]))
        first = f"first tracked at step {held[0]}" if held.size else "never tracked"
        last = "untracked" if math.isnan(final[j]) else f"{final[j]:.4g} m^4"
        print(f"  {name}: {first}; min |Sigma| at the end {last}")


def _save_outputs(sc: Scenario, result: RunResult, outputs: dict[str, Path]) -> None:
    """``--json``, ``--plot`` and ``--animate``, in that order, each announced once written."""
    if "--json" in outputs:
        result.save_json(outputs["--json"])
        print(f"wrote {outputs['--json']}")
    if "--plot" in outputs:
        from ..plots.loop import save_run_plot

        save_run_plot(sc, result, outputs["--plot"])
        print(f"wrote {outputs['--plot']}")
    if "--animate" in outputs:
        from ..plots.loop import save_run_animation

        save_run_animation(sc, result, outputs["--animate"])
        print(f"wrote {outputs['--animate']}")
