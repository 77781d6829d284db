"""``minlp-track window``: run the loop to a step and save one UAV's planning window (JSON)."""

from __future__ import annotations

import argparse

from . import values
from .console import CliError, Progress, step_progress
from .options import (
    Commands,
    add_heuristic_budget,
    add_horizon,
    add_integration,
    add_random_starts,
    add_scenario,
    add_seed,
    add_uavs,
    check_uav_count,
    integration_choice,
)
from .outputs import distinct_paths, output_path, read_scenario, writes_outputs


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("window", help="run the loop to a step and save one UAV's planning window (JSON)")
    add_uavs(p, "UAVs in the run (default 1)", default=1)
    p.add_argument("--step", type=values.steps("--step"), default=5, help="step of the window (default 5)")
    p.add_argument("--uav", type=values.int_at_least("--uav", 1), default=1,
                   help="whose window, 1-based (default 1)")
    add_seed(p, "seed of the run (default 0)")
    add_scenario(p)
    add_horizon(p, "horizon H (default: scenario)")
    add_random_starts(p)
    add_heuristic_budget(p, "Nelder-Mead starts of the plans before it",
                         "evaluation budget of the plans before it")
    p.add_argument("--out", metavar="FILE.json", required=True, help="where to write the window")
    add_integration(p, "(default discrete); the window file records it")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..loop.simulation import LoopOptions, window_at
    from ..planning.nelder_mead import NelderMeadPlanner
    from ..studies.gap import rule_text

    sc = read_scenario(args.scenario)
    check_uav_count(args.uavs, sc)
    if args.uav > args.uavs:
        raise CliError(f"--uav {args.uav}: must be <= --uavs {args.uavs}")
    distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    out = output_path(args.out, "--out", (".json",))
    rule, n = integration_choice(args)
    planner = NelderMeadPlanner(starts=args.starts, max_evaluations=args.evaluations)
    say = Progress()
    say(f"building the window: closed loop with {args.uavs} UAV(s) to step {args.step} "
        f"(seed {args.seed}) ...")
    win = window_at(sc, args.uavs, args.step, args.seed, args.uav - 1, planner,
                    LoopOptions(horizon_steps=args.horizon, integration=rule, integration_subintervals=n),
                    args.random_starts, progress=step_progress(say, args.step))
    win.save(out)
    print(f"window of {win.uavs[0].name} at step {args.step}: {win.n_uavs} UAV(s), "
          f"{win.n_targets} target(s) in its picture, H = {win.horizon_steps}, "
          f"{rule_text(win)}; wrote {out}")
    return 0
