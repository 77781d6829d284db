"""The ``minlp-track`` command line."""

from __future__ import annotations

import argparse
import math
import os
import sys
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import ScenarioError, WindowFileError
from ..core.status import SolutionStatus
from ..core.version import __version__
from ..loop.planners import EXACT_PLANNERS, PLANNER_NAMES
from ..problem.window import Window
from ..world.entities import Scenario
from ..world.scenario import HORIZON_STEPS_MAX, RUN_STEPS_MAX, default_scenario, load_scenario

#: The exact planner's time limit per plan when --exact-time-limit is not given (s).
EXACT_TIME_LIMIT_S = 10.0
#: The census's branch-and-bound budget per window when neither limit is given (boxes).
CENSUS_NODE_LIMIT = 20_000
#: What ``--planner`` accepts.
PLANNER_CHOICES = PLANNER_NAMES
#: The planners that take ``--exact-time-limit`` (per plan).
TIMED_PLANNERS = (*EXACT_PLANNERS, "polish")


class CliError(Exception):
    """A user-facing error: printed as one line, exit status 2."""


def _scenario(path: str | None) -> Scenario:
    if path is not None:
        _input_file(path, "--scenario", reads_once=True, missing_ok=True)
    return default_scenario() if path is None else load_scenario(path)


#: The largest text input read (bytes): a scenario, a window, a settings file are kilobytes.
INPUT_TEXT_MAX_BYTES = 256 * 2**20


def _scenario_with_text(path: str | None) -> tuple[Scenario, str]:
    """The scenario and its TOML text (the sweeps store the text in their files to resume), the
    file read once: ``--scenario <(cat f)`` (a pipe) can be read only once."""
    import tomllib

    from ..world.scenario import default_scenario_text, scenario_from_dict

    if path is None:
        return default_scenario(), default_scenario_text()
    _input_file(path, "--scenario", reads_once=True, missing_ok=True)
    try:
        with open(path, "rb") as f:
            raw = f.read(INPUT_TEXT_MAX_BYTES + 1)
    except OSError as exc:
        raise ScenarioError("<file>", path, f"cannot be read ({exc.strerror or exc})", path) from None
    if len(raw) > INPUT_TEXT_MAX_BYTES:
        raise ScenarioError("<file>", path, f"is larger than {INPUT_TEXT_MAX_BYTES} bytes: not a scenario",
                            path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError("<file>", path, f"is not UTF-8 text (byte {exc.start}): not a TOML file",
                            path) from None
    try:
        data = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError) as exc:
        raise ScenarioError("<file>", path, f"is not valid TOML: {exc}", path) from None
    return scenario_from_dict(data, source=path), text


#: The output locks a command holds (see :func:`_writes_outputs`), innermost command last.
_HELD_LOCKS: list[Any] = []


def _writes_outputs(command: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """Run a command holding the lock of every output it checked (:func:`_hold_lock`) until it
    ends, and turn a disk fault of any output (:class:`~minlp_track.core.fileio.OutputError`: full,
    read-only, ...) into the one-line error naming the file."""
    import contextlib
    import functools

    from ..core.fileio import OutputError

    @functools.wraps(command)
    def run(args: argparse.Namespace) -> int:
        with contextlib.ExitStack() as locks:
            _HELD_LOCKS.append(locks)
            try:
                return command(args)
            except OutputError as exc:
                raise CliError(str(exc)) from None
            except BrokenPipeError:  # stdout closed (``| head``): main stops quietly
                raise
            except OSError as exc:  # a writer outside fileio's (a library's own staging): still one line
                raise CliError(_os_error_line(exc)) from None
            finally:
                _HELD_LOCKS.remove(locks)

    return run


def _os_error_line(exc: OSError) -> str:
    """``FILE: reason`` of an ``OSError`` (its one line, with the file it names if it names one)."""
    if exc.filename is None:
        return str(exc) or type(exc).__name__
    return f"{exc.filename}: {exc.strerror or exc}"


def _hold_lock(path: Path, what: str) -> None:
    """Take the lock of the output ``path`` for the rest of the command (a second process
    writing it is refused in one line, before any work)."""
    from ..core.fileio import OutputError, output_lock

    if not _HELD_LOCKS:  # a helper called outside a command: nothing to hold the lock for
        return
    try:
        _HELD_LOCKS[-1].enter_context(output_lock(path))
    except OutputError as exc:
        raise CliError(f"{what}: {str(exc).removeprefix(f'{path}: ')}") from None


def _output_path(value: str, option: str, suffixes: tuple[str, ...] = ()) -> Path:
    """An output file checked before any work starts: its folder exists and is writable, it is
    not a folder nor any other non-regular file (a FIFO would block, a device be replaced), its
    extension is one of ``suffixes`` (any, if empty); then locked for the command. A symbolic
    link is written through (the file it names is replaced, the link kept)."""
    from ..core.fileio import file_kind, output_target

    p = Path(value)
    if suffixes and p.suffix.lower() not in suffixes:
        raise CliError(f"{option} {value}: the file name must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise CliError(f"{option} {value}: is a directory, expected a file name")
    kind = file_kind(p)
    if kind not in (None, "a regular file"):
        raise CliError(f"{option} {value}: is {kind}, not a regular file (outputs are regular files)")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise CliError(f"{option} {value}: directory {parent} does not exist")
    target = output_target(p)
    if not target.parent.is_dir():
        raise CliError(f"{option} {value}: a link to {target}, whose directory does not exist")
    _check_writable_dir(target.parent, f"{option} {value}")
    if target.exists() and not os.access(target, os.W_OK):
        raise CliError(f"{option} {value}: not writable")
    _hold_lock(p, f"{option} {value}")
    return p


def _check_writable_dir(folder: Path, what: str) -> None:
    """Create and remove a file in ``folder``: the only test that also holds for root and for
    file systems that refuse files whatever the permission bits say (``/proc``)."""
    import tempfile

    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".minlp-track-check-"):
            pass
    except OSError as exc:
        raise CliError(f"{what}: cannot write there ({exc.strerror or exc})") from None


def _output_dir(value: str, option: str) -> Path:
    """An output folder checked before any work starts: not a file, its parent exists (it is
    made, with :func:`_make_output_dir`, only once the work is about to write); then locked for
    the command (the lock file ``.NAME.lock`` is beside it)."""
    from ..core.fileio import file_kind

    out = Path(value)
    kind = file_kind(out)
    if kind not in (None, "a directory"):
        raise CliError(f"{option} {value}: is {'a file' if kind == 'a regular file' else kind}, "
                       "expected a directory")
    if not (out.parent if str(out.parent) else Path(".")).is_dir():
        raise CliError(f"{option} {value}: its parent directory does not exist")
    _hold_lock(out, f"{option} {value}")
    return out


def _make_output_dir(out: Path, option: str) -> Path:
    """Make the folder :func:`_output_dir` checked, and prove it can be written."""
    try:
        out.mkdir(exist_ok=True)
    except OSError as exc:
        raise CliError(f"{option} {out}: cannot make the directory ({exc.strerror or exc})") from None
    _check_writable_dir(out, f"{option} {out}")
    return out


def _free_names(folder: Path, names: Sequence[str], what: str) -> None:
    """Refuse, before the work, an output ``folder/NAME`` that exists and is not a regular file
    (a folder named like a figure, a FIFO named like the table): writing it would fail at the
    end, or block."""
    from ..core.fileio import OutputError, check_outputs

    try:
        check_outputs(folder, names)
    except OutputError as exc:
        raise CliError(f"{what}: {exc}") from None


def _free_prefix(folder: Path, prefix: str, what: str) -> None:
    """:func:`_free_names` for every entry of ``folder`` whose name starts with ``prefix``."""
    if folder.is_dir():
        _free_names(folder, sorted(p.name for p in folder.iterdir() if p.name.startswith(prefix)), what)


def _exact_time_limit(args: argparse.Namespace) -> float:
    """``--exact-time-limit``, refused where no exact planner runs (it would be ignored)."""
    if args.planner not in TIMED_PLANNERS and args.exact_time_limit is not None:
        raise CliError(f"--exact-time-limit: applies only with --planner {' or '.join(TIMED_PLANNERS)}")
    return EXACT_TIME_LIMIT_S if args.exact_time_limit is None else float(args.exact_time_limit)


def _distinct_paths(inputs: dict[str, str | None], outputs: dict[str, str | None]) -> None:
    """No output may overwrite an input or another output."""
    seen: dict[Path, str] = {}
    for option, value in [*inputs.items(), *outputs.items()]:
        if value is None:
            continue
        key = Path(os.path.realpath(value))  # Path.resolve raises on a loop of links
        if key in seen:
            kind = "an input" if seen[key] in inputs else "another output"
            raise CliError(f"{option} {value}: the same file as {seen[key]} ({kind}); "
                           "it would be overwritten")
        seen[key] = option


def _input_file(value: str, option: str, reads_once: bool = False, missing_ok: bool = False) -> Path:
    """An input file checked before any work starts: a regular file, or a FIFO where the command
    reads the input once (``reads_once``: ``--window <(cat w.json)``). A folder, device or socket
    is refused (``/dev/zero`` would be read for ever), as is a FIFO for an input read more than
    once. ``missing_ok``: a missing file is left to the reader (its own message)."""
    from ..core.fileio import file_kind

    p = Path(value)
    kind = file_kind(p)
    if kind == "a directory":
        raise CliError(f"{option} {value}: is a directory, expected a file")
    if kind is None:
        if missing_ok:
            return p
        raise CliError(f"{option} {value}: no such file")
    if kind == "a FIFO" and not reads_once:
        raise CliError(f"{option} {value}: is a FIFO (a pipe), which can be read only once; this command "
                       "reads its input more than once: give a regular file")
    if kind not in ("a regular file", "a FIFO"):
        raise CliError(f"{option} {value}: is {kind}, expected a regular file")
    if not os.access(p, os.R_OK):
        raise CliError(f"{option} {value}: not readable")
    return p


def _checked_number(name: str, check: Callable[[float], bool], rule: str,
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


#: The longest time limit accepted (SCIP refuses more than 1e20 s; no run here needs a year).
TIME_LIMIT_MAX_S = 3.2e7


def _positive_seconds(name: str) -> Callable[[str], float]:
    """A finite number of seconds > 0 (nan and inf would never stop), at most a year."""
    return _checked_number(name, lambda v: 0 < v <= TIME_LIMIT_MAX_S,
                           f"must be a finite number of seconds > 0 and <= {TIME_LIMIT_MAX_S:g}",
                           "a number of seconds")


def _fraction(name: str) -> Callable[[str], float]:
    """A finite number in [0, 1)."""
    return _checked_number(name, lambda v: 0.0 <= v < 1.0, "must be in [0, 1)")


class _Progress:
    """Progress lines on stderr that never cost the results: if stderr goes away (a closed
    pipe), progress stops and the work goes on."""

    def __init__(self) -> None:
        self.alive = True

    def __call__(self, text: str) -> None:
        if not self.alive:
            return
        try:
            print(text, file=sys.stderr, flush=True)
        except (BrokenPipeError, OSError):
            self.alive = False


PICTURE_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def scenario_summary(sc: Scenario) -> str:
    """A human-readable summary of a scenario."""
    from ..world.dynamics import initial_uav_states

    (x0, y0), (x1, y1) = sc.world.extent_m
    lines = [
        f"scenario   {sc.name}",
        f"           {sc.description}" if sc.description else "",
        f"world      x {x0:g}..{x1:g} m, y {y0:g}..{y1:g} m",
        f"time       dt {sc.time.dt_s:g} s, horizon H = {sc.time.horizon_steps} steps, "
        f"run {sc.time.run_steps} steps",
        f"buildings  {len(sc.buildings)} convex prisms, heights "
        f"{min(b.height_m for b in sc.buildings):g}..{max(b.height_m for b in sc.buildings):g} m"
        if sc.buildings else "buildings  none",
        f"targets    {len(sc.targets)}, speed limits {sc.target_limits.speed_min_mps:g}.."
        f"{sc.target_limits.speed_max_mps:g} m/s",
    ]
    for t in sc.targets:
        pts = np.asarray(t.waypoints_m)
        length = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
        speeds = ", ".join(f"{v:g}" for v in t.speed_mps)
        lines.append(f"  {t.name:<6} {len(pts)} waypoints, {length:7.1f} m, speed {speeds} m/s"
                     f"{' (loop)' if t.loop else ''}, start ({pts[0, 0]:g}, {pts[0, 1]:g})")
    lines.append(f"uavs       {len(sc.uavs)}, separation eps1 {sc.team.separation_min_m:g} m")
    fixed = all(u.has_fixed_start for u in sc.uavs)
    starts = initial_uav_states(sc, len(sc.uavs)) if fixed else None
    for k, u in enumerate(sc.uavs):
        start = (f"start ({starts[k].xy_m[0]:g}, {starts[k].xy_m[1]:g}) "
                 f"heading {math.degrees(starts[k].heading_rad):g} deg" if starts else "random start")
        rng = "unlimited" if u.radar.range_max_m is None else f"{u.radar.range_max_m:g} m"
        lines.append(
            f"  {u.name:<6} speed {u.speed_min_mps:g}..{u.speed_max_mps:g} m/s, turn <= "
            f"{u.heading_change_max_deg:g} deg/step, alt {u.altitude_m:g} m, comms {u.comm_radius_m:g} m, "
            f"radar sd ({u.radar.range_std_m:g} m, {u.radar.azimuth_std_deg:g} deg, "
            f"{u.radar.elevation_std_deg:g} deg), range {rng}, {start}")
    lines += [
        f"importance {len(sc.importance.means_m)} Gaussians, sigma {sc.importance.sigma_m:g} m, "
        f"form {sc.importance.form}",
        f"tracking   CV model q = {sc.tracking.process_noise_psd:g} m^2/s^3, new-track velocity sd "
        f"{sc.tracking.initial_velocity_std_mps:g} m/s, drop after {sc.tracking.drop_after_steps} "
        f"steps, |Sigma| of {sc.tracking.determinant}, fusion {sc.tracking.fusion}",
    ]
    return "\n".join(line for line in lines if line)


@_writes_outputs
def cmd_scenario(args: argparse.Namespace) -> int:
    _distinct_paths({"--scenario": args.scenario}, {"--plot": args.plot})
    sc = _scenario(args.scenario)
    plot = _output_path(args.plot, "--plot", PICTURE_SUFFIXES) if args.plot is not None else None
    print(scenario_summary(sc))
    if plot is not None:
        from ..plots.loop import save_scenario_plot
        from ..world.dynamics import initial_uav_states

        fixed = all(u.has_fixed_start for u in sc.uavs)
        save_scenario_plot(sc, plot, initial_uav_states(sc, len(sc.uavs)) if fixed else None)
        print(f"wrote {plot}")
    return 0


def _int_at_least(name: str, minimum: int, maximum: int | None = None,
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


def _horizon(name: str = "--horizon") -> Callable[[str], int]:
    return _int_at_least(name, 1, HORIZON_STEPS_MAX, " (the evaluator's memory grows with the horizon)")


def _steps(name: str, minimum: int = 0) -> Callable[[str], int]:
    return _int_at_least(name, minimum, RUN_STEPS_MAX, " (a run's records grow with its steps)")


def _seed() -> Callable[[str], int]:
    return _int_at_least("--seed", 0)


@_writes_outputs
def cmd_simulate(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ..loop.planners import make_planner
    from ..loop.simulation import LoopOptions, check_contact_margin, simulate

    _distinct_paths({"--scenario": args.scenario},
                    {"--plot": args.plot, "--animate": args.animate, "--json": args.json})
    exact_time_limit_s = _exact_time_limit(args)
    sc = _scenario(args.scenario)
    if args.uavs > len(sc.uavs):
        raise CliError(f"--uavs {args.uavs}: the scenario defines only {len(sc.uavs)} UAVs")
    outputs = {opt: _output_path(v, opt, suffixes) for opt, v, suffixes in
               (("--plot", args.plot, PICTURE_SUFFIXES), ("--animate", args.animate, (".gif",)),
                ("--json", args.json, ())) if v is not None}
    steps = args.steps if args.steps is not None else sc.time.run_steps
    for warning in check_contact_margin(sc, args.uavs):
        print(f"warning: UAVs out of contact could collide within one step: {warning}", file=sys.stderr)
    planner = make_planner(args.planner, args.starts, args.evaluations, exact_time_limit_s)
    options = LoopOptions(horizon_steps=args.horizon)
    with tqdm(total=steps, desc=f"simulate {args.uavs} UAV(s)", unit="step",
              disable=args.quiet or None) as bar:
        run = simulate(sc, args.uavs, steps, args.seed, planner, options,
                       random_starts=args.random_starts, progress=lambda k: bar.update(1))
    infeasible = sum(not SolutionStatus(s).has_plan for row in run.plan_status for s in row)
    plans = sum(len(row) for row in run.plan_status)
    final = run.min_det[:, -1]
    print(f"{sc.name}: {args.uavs} UAV(s), {steps} steps of {run.dt_s:g} s, seed {args.seed}")
    print(f"plans: {plans}, infeasible {infeasible}, median planning time "
          f"{np.median(run.plan_wall_s) * 1e3 if plans else 0.0:.0f} ms; "
          f"building entries {run.building_entries}; min separation "
          + (f"{run.min_separation_m:.1f} m" if math.isfinite(run.min_separation_m) else "- (one UAV)"))
    for j, name in enumerate(run.target_names):
        held = np.flatnonzero(~np.isnan(run.min_det[j]))
        first = f"first tracked at step {held[0]}" if held.size else "never tracked"
        last = "untracked" if math.isnan(final[j]) else f"{final[j]:.4g} m^4"
        print(f"  {name}: {first}; min |Sigma| at the end {last}")
    if "--json" in outputs:
        run.save_json(outputs["--json"])
        print(f"wrote {outputs['--json']}")
    if "--plot" in outputs:
        from ..plots.loop import save_run_plot

        save_run_plot(sc, run, outputs["--plot"])
        print(f"wrote {outputs['--plot']}")
    if "--animate" in outputs:
        from ..plots.loop import save_run_animation

        save_run_animation(sc, run, outputs["--animate"])
        print(f"wrote {outputs['--animate']}")
    return 0


@_writes_outputs
def cmd_window(args: argparse.Namespace) -> int:
    from ..loop.simulation import LoopOptions, window_at
    from ..planning.nelder_mead import NelderMeadPlanner
    from ..studies.gap import rule_text

    sc = _scenario(args.scenario)
    if args.uavs > len(sc.uavs):
        raise CliError(f"--uavs {args.uavs}: the scenario defines only {len(sc.uavs)} UAVs")
    if args.uav > args.uavs:
        raise CliError(f"--uav {args.uav}: must be <= --uavs {args.uavs}")
    _distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    out = _output_path(args.out, "--out", (".json",))
    rule, n = _integration_choice(args)
    planner = NelderMeadPlanner(starts=args.starts, max_evaluations=args.evaluations)
    say = _Progress()
    say(f"building the window: closed loop with {args.uavs} UAV(s) to step {args.step} "
        f"(seed {args.seed}) ...")
    win = window_at(sc, args.uavs, args.step, args.seed, args.uav - 1, planner,
                    LoopOptions(horizon_steps=args.horizon, integration=rule, integration_subintervals=n),
                    args.random_starts, progress=_step_progress(say, args.step))
    win.save(out)
    print(f"window of {win.uavs[0].name} at step {args.step}: {win.n_uavs} UAV(s), "
          f"{win.n_targets} target(s) in its picture, H = {win.horizon_steps}, "
          f"{rule_text(win)}; wrote {out}")
    return 0


@_writes_outputs
def cmd_gap(args: argparse.Namespace) -> int:
    from ..core.errors import SolverMissingError
    from ..core.status import TerminationCondition
    from ..exact.solvers.options import check_scip_settings, read_scip_settings
    from ..studies.gap import run_gap

    _distinct_paths({"--window": args.window, "--scenario": args.scenario,
                     "--scip-settings": args.scip_settings}, {"--json": args.json})
    if args.no_branch_bound:
        given = [f"--{k.replace('_', '-')}" for k in ("node_limit", "gap_tol")
                 if getattr(args, k) is not None]
        if given:
            raise CliError(f"{', '.join(given)}: set the branch and bound, which --no-branch-bound "
                           "switches off")
    if not args.scip and args.scip_settings is not None:
        raise CliError("--scip-settings: set SCIP, which runs only with --scip")
    gap_tol = 0.01 if args.gap_tol is None else args.gap_tol
    json_out = _output_path(args.json, "--json") if args.json is not None else None
    try:
        settings = read_scip_settings(_input_file(args.scip_settings, "--scip-settings", reads_once=True)
                                      if args.scip_settings is not None else None)
        if args.scip:
            check_scip_settings(settings, args.scip_settings or "<built-in scip.set>")
    except ValueError as exc:
        raise CliError(str(exc)) from None
    say = _Progress()
    win = _window_from_args(args, say)
    try:
        report = run_gap(win, args.time_limit, args.seed, scip=args.scip,
                         progress=lambda what: say(what if what.startswith(" ") else f"running {what} ..."),
                         scip_settings=settings if args.scip else None, casadi=args.casadi,
                         branch_bound=not args.no_branch_bound, gap_tol=gap_tol,
                         node_limit=args.node_limit, maingo=args.maingo, gurobi=args.gurobi,
                         polish=args.polish)
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None
    from ..core.signals import deferred

    with deferred():  # a second stop signal waits until the report is out
        json_error = _save_gap_json(report, json_out)  # the results first: nothing printed can lose them
        print(report.table())
    if json_error is not None:  # the table is out; the one line says which file was lost
        raise CliError(json_error)
    if json_out is not None:
        print(f"wrote {json_out}")
    if any(m.termination is TerminationCondition.INTERRUPTED for m in report.methods):
        say("minlp-track: interrupted (the table holds what was done)")
        return 130
    return 0


def _save_gap_json(report: Any, path: Path | None) -> str | None:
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


WINDOW_DEFAULTS = {"horizon": 5, "uavs": 1, "step": 5}


def _window_from_args(args: argparse.Namespace, say: Callable[[str], None] | None = None) -> Window:
    """The window a command works on: ``--window FILE``, or UAV 1's window of a closed-loop run.
    A saved window fixes its UAVs, step, horizon and scenario: options that would choose them
    are refused beside ``--window`` rather than ignored."""
    from ..loop.simulation import LoopOptions, window_at
    from ..problem.window import load_window, nothing_to_plan

    say = say or _Progress()
    chosen = [f"--{k}" for k in ("horizon", "uavs", "step", "scenario") if getattr(args, k) is not None]
    if args.window is not None:
        if chosen:
            raise CliError(f"--window {args.window}: cannot be combined with {', '.join(chosen)} "
                           "(the saved window fixes them)")
        win = load_window(_input_file(args.window, "--window", reads_once=True))
        rule, n = _integration_choice(args, win)
        if (rule, n) != (win.integration, win.integration_subintervals):
            win = replace(win, integration=rule, integration_subintervals=n)
        return win
    rule, n = _integration_choice(args)
    for key, default in WINDOW_DEFAULTS.items():
        if getattr(args, key) is None:
            setattr(args, key, default)
    sc = _scenario(args.scenario)
    if args.uavs > len(sc.uavs):
        raise CliError(f"--uavs {args.uavs}: the scenario defines only {len(sc.uavs)} UAVs")
    say(f"building the window: closed loop with {args.uavs} UAV(s) to step {args.step} "
        f"(seed {args.seed}) ...")
    options = LoopOptions(horizon_steps=args.horizon, integration=rule, integration_subintervals=n)
    win = window_at(sc, args.uavs, args.step, args.seed, options=options,
                    progress=_step_progress(say, args.step))
    empty = nothing_to_plan(win)  # as load_window refuses such a file (window.check_plannable)
    if empty is not None:
        raise CliError(f"--step {args.step}: the window of {win.uavs[0].name} at step {args.step} of the "
                       f"run (seed {args.seed}): {empty[0]} = {empty[1]!r}: {empty[2]}")
    return win


def _step_progress(say: Callable[[str], None], last: int, every_s: float = 10.0) -> Callable[[int], None]:
    """A ``progress(k)`` for the closed loop that says how far it is every ``every_s`` seconds."""
    import time

    t0 = [time.perf_counter(), time.perf_counter()]

    def progress(k: int) -> None:
        now = time.perf_counter()
        if now - t0[1] >= every_s:
            t0[1] = now
            say(f"  step {k} of {last} ({now - t0[0]:.0f} s)")

    return progress


@_writes_outputs
def cmd_export(args: argparse.Namespace) -> int:
    from ..core.errors import SolverMissingError
    from ..studies.export import CERTIFIERS, SOLU, TABLE, check_instance_name, check_table, export_window

    out = _output_dir(args.out, "--out")
    _free_names(out, (TABLE, SOLU), f"--out {args.out}")  # before check_table reads the table
    try:
        if args.name is not None:
            check_instance_name(args.name)
        if out.is_dir():
            check_table(out)
        if args.maingo:  # before the window is built
            from ..exact.solvers.maingo import require_maingo

            require_maingo()
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None
    if args.integration == "kalman-bucy":  # before the closed loop that builds the window
        raise CliError("--integration kalman-bucy: export writes the exact formulations, which transcribe "
                       "the discrete integration rule")
    win = _window_from_args(args)  # checks --window before the folder is made
    from ..exact.formulations.pyomo_literal import unsupported_reason

    reason = unsupported_reason(win)
    if reason is not None:
        raise CliError(f"--window {args.window}: {reason}")
    scen = win.meta.get("scenario", "window")
    name = args.name or f"w_{scen}_u{win.n_uavs}_h{win.horizon_steps}_s{win.step}"
    _free_prefix(out, f"{name}.", f"--out {args.out}")  # NAME.nl, NAME.sol, ...: before the solvers run
    _make_output_dir(out, "--out")
    try:
        solvers = tuple(s for s, on in (("scip", args.scip), ("maingo", args.maingo)) if on)
        row = export_window(win, name, out, args.seed, args.time_limit, solvers=solvers)
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None
    except OSError as exc:  # the library's files are staged in a hidden folder: name the file, not it
        if isinstance(exc, BrokenPipeError):
            raise
        raise CliError(_export_error(out, exc)) from None
    print(f"wrote {out / (name + '.nl')}, {out / (name + '.gms')}, {out / (name + '.window.json')}")
    print(f"{name}: {row['binaries']} binaries, {row['variables']} variables, {row['constraints']} "
          f"constraints; primal {row['primal'] or '-'}, certified dual {row['dual']} "
          f"(table: {out / 'bounds.csv'})")
    for c in CERTIFIERS:
        if row.get(f"dual_{c}"):
            print(f"  certified by {c}: {row[f'dual_{c}']}")
    return 0


def _export_error(out: Path, exc: OSError) -> str:
    """The one line of a disk fault while the library was written: the folder, the file (by its
    name in the library, not in the hidden staging folder) and the reason."""
    what = f"cannot write {Path(exc.filename).name}" if exc.filename else "cannot write the library"
    return f"--out {out}: {what} ({exc.strerror or exc})"


def _uav_counts(text: str) -> tuple[int, ...]:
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


@_writes_outputs
def cmd_experiment(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ..studies.experiment import ExperimentSpec, run_experiment
    _distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    exact_time_limit_s = _exact_time_limit(args)
    sc, text = _scenario_with_text(args.scenario)
    out = _output_path(args.out, "--out", (".nc",))
    try:
        steps = args.steps if args.steps is not None else sc.time.run_steps
        spec = ExperimentSpec(args.uavs, args.runs, steps, args.seed, args.planner, args.starts,
                              args.evaluations, exact_time_limit_s, args.horizon)
    except ValueError as exc:
        raise CliError(str(exc)) from None
    bar = tqdm(total=len(spec.uav_counts) * spec.runs, desc="experiment runs", unit="run")

    def progress(done: int, total: int) -> None:
        bar.n = done
        bar.refresh()

    try:
        ds = run_experiment(sc, text, spec, out, args.workers, args.scheduler, progress)
    except (ValueError, RuntimeError, OSError) as exc:
        raise CliError(str(exc)) from None
    finally:
        bar.close()
    errors = ds["error"].values.astype(str)
    failed = int((errors != "").sum())
    for c, r in zip(*np.nonzero(errors != ""), strict=True):
        reason = errors[c, r].strip().splitlines()[0] if errors[c, r].strip() else "unknown error"
        print(f"run {int(r)} with {spec.uav_counts[int(c)]} UAV(s) failed: {reason}", file=sys.stderr)
    print(f"wrote {out}: {int(ds['done'].values.sum())} of {ds['done'].size} runs done, {failed} failed")
    return 1 if failed else 0


def _horizons(text: str) -> tuple[int, ...]:
    """``5`` or ``3,5`` → horizons (argparse type), each in 1..HORIZON_STEPS_MAX."""
    parse = _horizon()
    out = tuple(dict.fromkeys(parse(part) for part in text.split(",")))
    return out


def _planner_list(text: str) -> tuple[str, ...]:
    """``heuristic,scip`` → planner names (argparse type)."""
    out = tuple(dict.fromkeys(p.strip() for p in text.split(",")))
    bad = [p for p in out if p not in PLANNER_NAMES]
    if bad or not out:
        raise argparse.ArgumentTypeError(f"--compare {text!r}: planners are {', '.join(PLANNER_NAMES)}")
    return out


def _census_spec(args: argparse.Namespace, sc: Scenario) -> Any:
    """The census's spec from its options, checked (a CliError naming the option otherwise)."""
    from ..studies.census import CensusSpec

    if max(args.uavs) > len(sc.uavs):
        raise CliError(f"--uavs {max(args.uavs)}: the scenario defines only {len(sc.uavs)} UAVs")
    steps = args.steps if args.steps is not None else sc.time.run_steps
    if args.every > steps:
        raise CliError(f"--every {args.every}: must be <= --steps {steps} (no window would be taken "
                       "after step 0 otherwise)")
    if args.compare and args.planner in args.compare:
        raise CliError(f"--compare {','.join(args.compare)}: names the flown --planner {args.planner}")
    if not {args.planner, *(args.compare or ())} & set(TIMED_PLANNERS) and args.exact_time_limit is not None:
        raise CliError(f"--exact-time-limit: applies only when --planner or --compare names "
                       f"{' or '.join(TIMED_PLANNERS)}")
    limit = EXACT_TIME_LIMIT_S if args.exact_time_limit is None else float(args.exact_time_limit)
    node_limit = CENSUS_NODE_LIMIT if args.time_limit is None and args.node_limit is None else args.node_limit
    try:
        return CensusSpec(args.uavs, args.runs, steps, args.every, args.horizon or (sc.time.horizon_steps,),
                          args.seed, node_limit, args.time_limit, args.gap_tol, args.planner,
                          tuple(args.compare or ()), args.starts, args.evaluations, args.save_above, limit)
    except ValueError as exc:
        raise CliError(str(exc)) from None


def _report_census(ds: Any, spec: Any, out: Path) -> int:
    """Print the census's table, its failed windows (stderr) and where the files are."""
    from ..studies.census import census_table, windows_dir

    print(census_table(ds))
    errors = ds["error"].values.astype(str)
    for at in zip(*np.nonzero(errors != ""), strict=True):
        reason = errors[at].strip().splitlines()[0] if errors[at].strip() else "unknown error"
        h, c, r, k, o = (int(v) for v in at)
        print(f"window failed (H = {spec.horizons[h]}, {spec.uav_counts[c]} UAV(s), run {r}, step "
              f"{spec.sampled_steps[k]}, UAV {o + 1}): {reason}", file=sys.stderr)
    saved = windows_dir(out)
    n_saved = len(list(saved.glob("*.json"))) if saved.is_dir() else 0
    print(f"wrote {out}" + (f"; {n_saved} window(s) with a certified gap above "
                            f"{100 * spec.save_above:g} % in {saved}/" if n_saved else ""))
    return 1 if (errors != "").any() else 0


def _census_windows_free(out: Path) -> None:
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
        _free_names(folder, sorted(p.name for p in folder.iterdir() if p.suffix == ".json"), f"--out {out}")


@_writes_outputs
def cmd_census(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ..studies.census import run_census
    _distinct_paths({"--scenario": args.scenario}, {"--out": args.out})
    sc, text = _scenario_with_text(args.scenario)
    out = _output_path(args.out, "--out", (".nc",))
    _census_windows_free(out)
    spec = _census_spec(args, sc)
    total = sum(len(spec.sampled_steps) * n for n in spec.uav_counts) * spec.runs * len(spec.horizons)
    bar = tqdm(total=total, desc="census windows", unit="window")

    def progress(done: int, total: int) -> None:
        bar.n = done
        bar.refresh()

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
    return _report_census(ds, spec, out)


@_writes_outputs
def cmd_plot(args: argparse.Namespace) -> int:
    from ..plots.loop import save_experiment_figures
    from ..studies.census import is_census_file, open_census
    from ..studies.experiment import check_results_file, is_results_file

    src = _input_file(args.results, "results")
    census = is_census_file(src)
    try:  # the whole file is checked (its layout) before any figure is drawn
        ds = open_census(src) if census else check_results_file(src)
    except ValueError as exc:
        raise CliError(str(exc) if census or is_results_file(src) else f"{exc} (nor a census file)") from None
    if not (ds["done"].values == 1).any():
        failed = int((ds["error"].values.astype(str) != "").sum())
        what = "window" if census else "run"
        raise CliError(f"{src}: no finished {what} yet ({failed} failed): nothing to plot (the "
                       f"{'census' if census else 'experiment'} command that wrote it resumes it)")
    out = _make_output_dir(_output_dir(args.out, "--out"), "--out")
    if census:
        from ..plots.census import save_census_figures

        paths = save_census_figures(src, out)
    else:
        paths = save_experiment_figures(src, out)
    for path in paths:
        print(f"wrote {path}")
    return 0


def _window_arguments(p: argparse.ArgumentParser, verb: str) -> None:
    """The options that choose a window (see :func:`_window_from_args`)."""
    p.add_argument("--horizon", type=_horizon(), help="horizon H (default 5)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    p.add_argument("--uavs", type=_int_at_least("--uavs", 1), help="UAVs in the run (default 1)")
    p.add_argument("--step", type=_steps("--step"), help="step of the window (default 5)")
    p.add_argument("--seed", type=_seed(), default=0, help="seed of the run and the heuristic (default 0)")
    p.add_argument("--window", metavar="FILE.json", help=f"{verb} this saved window instead")
    _integration_arguments(p, "(default: discrete; with --window: the window's)")


def _integration_arguments(p: argparse.ArgumentParser, default: str) -> None:
    """The covariance rule of the windows (:attr:`minlp_track.problem.window.Window.integration`)."""
    from ..problem.window import INTEGRATION_RULES, SUBINTERVALS_MAX

    p.add_argument("--integration", choices=INTEGRATION_RULES, default=None,
                   help="how the covariances (12)-(14) are carried over a step: the exact discrete "
                        "equivalent, or the paper's Kalman-Bucy equation solved exactly over "
                        f"sub-intervals {default}")
    p.add_argument("--subintervals", type=_int_at_least("--subintervals", 1, SUBINTERVALS_MAX),
                   default=None, help="sub-intervals per step of --integration kalman-bucy (default 4)")


def _integration_choice(args: argparse.Namespace, window: Window | None = None) -> tuple[str, int]:
    """The rule and sub-intervals asked for: the options, else the window's, else the defaults;
    ``--subintervals`` without the continuous rule is refused rather than ignored."""
    rule = args.integration or (window.integration if window is not None else "discrete")
    n = args.subintervals or (window.integration_subintervals if window is not None else 4)
    if args.subintervals is not None and rule != "kalman-bucy":
        raise CliError(f"--subintervals {args.subintervals}: read only by --integration kalman-bucy "
                       f"(the rule here is {rule})")
    return rule, n


def _planner_budget_arguments(p: argparse.ArgumentParser) -> None:
    """What every planner flown or compared gets: the heuristic's starts and evaluations per plan,
    and an exact planner's time limit per plan (``simulate``, ``experiment``, ``census``)."""
    p.add_argument("--starts", type=_int_at_least("--starts", 1, 10_000), default=8,
                   help="Nelder-Mead starts per plan")
    p.add_argument("--evaluations", type=_int_at_least("--evaluations", 1, 100_000_000), default=1200,
                   help="evaluation budget per plan")
    p.add_argument("--exact-time-limit", type=_positive_seconds("--exact-time-limit"), default=None,
                   help=f"time limit per plan of a planner {' / '.join(TIMED_PLANNERS)} "
                        f"(default {EXACT_TIME_LIMIT_S:g} s)")


def _dask_arguments(p: argparse.ArgumentParser) -> None:
    """Where a sweep's tasks run (:mod:`minlp_track.loop.dist`): ``--workers`` or ``--scheduler``."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_int_at_least("--workers", 1),
                       help="local Dask cluster of N worker processes")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, tcp://host:port")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="minlp-track",
        description="Decentralized UAV tracking among buildings and the exact MINLP behind it.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("scenario", help="summarise a scenario and draw it (the paper's Fig. 2)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    p.add_argument("--plot", metavar="FILE.png", help="write the scenario picture here")
    p.set_defaults(func=cmd_scenario)

    p = sub.add_parser("simulate", help="run the decentralized receding-horizon closed loop")
    p.add_argument("--uavs", type=_int_at_least("--uavs", 1), default=1, help="number of UAVs (default 1)")
    p.add_argument("--steps", type=_steps("--steps"),
                   help="steps (default: the scenario's run_steps)")
    p.add_argument("--seed", type=_seed(), default=0, help="seed of every random draw (default 0)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    p.add_argument("--horizon", type=_horizon(),
                   help="planning horizon H (default: scenario)")
    p.add_argument("--random-starts", action="store_true", help="random UAV starts from the seed")
    p.add_argument("--planner", choices=PLANNER_CHOICES, default="heuristic",
                   help="aimed: the aimed planner; scip / bnb: SCIP or the branch and bound on the "
                        "controls (to a 1 %% gap), warm-started with the heuristic, the better plan flown")
    _planner_budget_arguments(p)
    p.add_argument("--plot", metavar="FILE.png", help="paths and min |Sigma| per target")
    p.add_argument("--animate", metavar="FILE.gif", help="animation of the run")
    p.add_argument("--json", metavar="FILE", help="the run's numbers as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("window", help="run the loop to a step and save one UAV's planning window (JSON)")
    p.add_argument("--uavs", type=_int_at_least("--uavs", 1), default=1, help="UAVs in the run (default 1)")
    p.add_argument("--step", type=_steps("--step"), default=5,
                   help="step of the window (default 5)")
    p.add_argument("--uav", type=_int_at_least("--uav", 1), default=1,
                   help="whose window, 1-based (default 1)")
    p.add_argument("--seed", type=_seed(), default=0, help="seed of the run (default 0)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    p.add_argument("--horizon", type=_horizon(), help="horizon H (default: scenario)")
    p.add_argument("--random-starts", action="store_true", help="random UAV starts from the seed")
    p.add_argument("--starts", type=_int_at_least("--starts", 1, 10_000), default=8,
                   help="Nelder-Mead starts of the plans before it")
    p.add_argument("--evaluations", type=_int_at_least("--evaluations", 1, 100_000_000), default=1200,
                   help="evaluation budget of the plans before it")
    p.add_argument("--out", metavar="FILE.json", required=True, help="where to write the window")
    _integration_arguments(p, "(default discrete); the window file records it")
    p.set_defaults(func=cmd_window)

    p = sub.add_parser("gap", help="heuristic vs certified bounds on one window: the optimality gap")
    _window_arguments(p, "solve")
    p.add_argument("--time-limit", type=_positive_seconds("--time-limit"), default=60.0,
                   help="time limit in s of each exact method (default 60)")
    p.add_argument("--gap-tol", type=_fraction("--gap-tol"), default=None,
                   help="branch and bound stops at this certified relative gap (default 0.01)")
    p.add_argument("--node-limit", type=_int_at_least("--node-limit", 1), default=None,
                   help="branch and bound stops after this many boxes: a bound that does not "
                        "depend on the machine's speed (the time limit still applies)")
    p.add_argument("--scip", action="store_true",
                   help="also SCIP on the tightened MINLP (off by default: on the README's windows "
                        "it never moved the plan or the bound)")
    p.add_argument("--no-branch-bound", action="store_true",
                   help="do not run the branch and bound on the controls")
    p.add_argument("--maingo", action="store_true",
                   help="also MAiNGO, a second deterministic global solver, on the tightened MINLP "
                        "(needs pip install 'minlp-track[maingo]')")
    p.add_argument("--gurobi", action="store_true",
                   help="also Gurobi (12+, pip install gurobipy) where the window fits its pip licence "
                        "(200 variables); skipped with the reason otherwise")
    p.add_argument("--casadi", action="store_true",
                   help="also Ipopt (relaxation) and Bonmin through CasADi: local values, not bounds")
    p.add_argument("--polish", action="store_true",
                   help="also Ipopt on the smooth piece around the heuristic's plan (native CasADi; local, "
                        "re-checked; the better plan then starts the exact methods)")
    p.add_argument("--scip-settings", metavar="FILE.set",
                   help="SCIP parameters (default: the packaged minlp_track/data/scip.set)")
    p.add_argument("--json", metavar="FILE", help="the table as JSON")
    p.set_defaults(func=cmd_gap)

    p = sub.add_parser("export", help="write a window as .nl and .gms with a table of best known bounds")
    _window_arguments(p, "export")
    p.add_argument("--name", help="instance name (default: from the window)")
    p.add_argument("--out", default="exported",
                   help="directory, created if absent (default ./exported; the committed library is "
                        "models/instances, whose better known bounds are never replaced by worse ones)")
    p.add_argument("--time-limit", type=_positive_seconds("--time-limit"), default=60.0,
                   help="time of the branch and bound (and of SCIP and MAiNGO if asked for) for the "
                        "table's certified dual bounds, in s each (default 60)")
    p.add_argument("--scip", action="store_true", help="also SCIP: its bound in the table's dual_scip")
    p.add_argument("--maingo", action="store_true",
                   help="also MAiNGO (pip install 'minlp-track[maingo]'): its bound in dual_maingo")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("experiment", help="the paper's experiment: runs x UAV counts, results as NetCDF")
    p.add_argument("--uavs", type=_uav_counts, default=(1, 2, 3, 4, 5), help="UAV counts, e.g. 1-5 (default)")
    p.add_argument("--runs", type=_int_at_least("--runs", 1, 10_000), default=10,
                   help="runs per UAV count (default 10)")
    p.add_argument("--steps", type=_steps("--steps", 1), help="steps per run (default: scenario)")
    p.add_argument("--seed", type=_seed(), default=0, help="root seed (default 0)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    p.add_argument("--planner", choices=PLANNER_CHOICES, default="heuristic")
    _planner_budget_arguments(p)
    p.add_argument("--horizon", type=_horizon(), help="horizon H (default: scenario)")
    _dask_arguments(p)
    p.add_argument("--out", required=True, metavar="results.nc", help="results file (resumed if it exists)")
    p.set_defaults(func=cmd_experiment)

    p = sub.add_parser("census", help="certify the windows the closed loop plans: the heuristic's "
                                      "optimality gap over the whole experiment")
    p.add_argument("--uavs", type=_uav_counts, default=(1, 2, 3, 4, 5), help="UAV counts, e.g. 1-5 (default)")
    p.add_argument("--runs", type=_int_at_least("--runs", 1, 10_000), default=10,
                   help="runs per UAV count (default 10)")
    p.add_argument("--steps", type=_steps("--steps", 1), help="steps per run (default: scenario)")
    p.add_argument("--every", type=_int_at_least("--every", 1), default=10,
                   help="certify every UAV's window at steps 0, K, 2K, ... (default 10)")
    p.add_argument("--horizon", type=_horizons, help="horizon H, or several: 3,5 (default: scenario)")
    p.add_argument("--seed", type=_seed(), default=0, help="root seed: the experiment's runs (default 0)")
    p.add_argument("--scenario", metavar="PATH", help="scenario TOML (default: built-in Fig. 2)")
    budget = p.add_mutually_exclusive_group()
    budget.add_argument("--node-limit", type=_int_at_least("--node-limit", 1), default=None,
                        help=f"boxes per window for the branch and bound (default {CENSUS_NODE_LIMIT:,}; "
                             "reproducible on every machine)")
    budget.add_argument("--time-limit", type=_positive_seconds("--time-limit"), default=None,
                        help="seconds per window for the branch and bound instead (not reproducible)")
    p.add_argument("--gap-tol", type=_fraction("--gap-tol"), default=0.01,
                   help="the branch and bound stops at this certified gap (default 0.01)")
    p.add_argument("--planner", choices=PLANNER_CHOICES, default="heuristic", help="the planner flown")
    p.add_argument("--compare", type=_planner_list, default=None,
                   help="planners also run on the same windows, e.g. heuristic (comma-separated)")
    _planner_budget_arguments(p)
    p.add_argument("--save-above", type=_checked_number("--save-above", lambda v: v >= 0, "must be >= 0"),
                   default=0.05, help="save windows whose certified gap exceeds this (default 0.05) "
                                      "as JSON in <out>.windows/")
    _dask_arguments(p)
    p.add_argument("--out", required=True, metavar="census.nc", help="census file (resumed if it exists)")
    p.set_defaults(func=cmd_census)

    p = sub.add_parser("plot", help="figures of an experiment's results (the paper's Figs. 2-9) "
                                    "or of a census")
    p.add_argument("results", metavar="results.nc")
    p.add_argument("--out", required=True, metavar="DIR", help="directory for the figures")
    p.set_defaults(func=cmd_plot)
    return parser


def _by_signal() -> str:
    """`` by SIGTERM`` when a signal other than Ctrl-C's stopped the command, else nothing."""
    import signal

    from ..core.signals import received, signal_name

    signum = received()
    return "" if signum in (None, signal.SIGINT) else f" by {signal_name(signum)}"


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse printed its one-line error (or --help): return its code
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    from ..core.signals import exit_status, stop_signals

    try:
        with stop_signals():  # SIGTERM and SIGHUP stop a command as Ctrl-C does
            status = int(args.func(args))
        return exit_status() if status == 130 else status  # 128 + the signal's number
    except (ScenarioError, CliError, WindowFileError) as exc:
        print(f"minlp-track: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"minlp-track: interrupted{_by_signal()}", file=sys.stderr)
        return exit_status()
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
