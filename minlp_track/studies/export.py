"""Export windows as standard MINLP files (``.nl``, ``.gms``) with a table of best known bounds.

So that any MINLP solver (BARON, Couenne, SCIP, Octeract, …) can be run on exactly our
problems: each instance is the literal model of :mod:`minlp_track.exact.formulations.pyomo_literal`
of the window's relaxation (:func:`exported_relaxation`, saved beside it), written by Pyomo with
the names (equation numbers in the constraint names) in ``.row``/``.col`` files, beside the
stricter window's JSON. ``bounds.csv`` lists, MINLPLib-style, the best known primal value (a plan
re-checked by the evaluator) and the best known certified dual bound, each with its source;
``instances.solu`` sums it up in MINLPLib's form, and beside each instance its primal point (the
controls, and the full point of every ``.nl`` column, ``NAME.sol``, which SCIP's ``checkSol``
accepts on the ``.nl`` alone) and its metadata (who gave each bound, with which settings, in what
time, on which model) are kept.
"""

from __future__ import annotations

import contextlib
import csv
import datetime as dt
import io
import math
import os
import re
import signal
import threading
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from ..core.fileio import atomic_path, move_into
from ..core.status import TerminationCondition
from ..exact.formulations.pyomo_literal import FormulationOptions, build_model
from ..exact.information_bound import information_bound
from ..exact.results import MethodResult, bound_contradicts
from ..methods import registry
from ..planning.nelder_mead import NelderMeadPlanner
from ..problem.objective import evaluate
from ..problem.window import Window

TABLE = "bounds.csv"
#: The bound every instance starts from (the table's floor): the information bound, a registered
#: method without a column of its own.
FLOOR = "information"
#: On which model each certified bound of the library (``dual_<name>``, and the floor's) is
#: computed: all are bounds of the relaxation's problem (the optimum of ``NAME.nl``), none was
#: computed on the ``.nl`` file itself. The built-in methods of the registry that state one
#: (:attr:`~minlp_track.methods.registry.MethodSpec.library_model`), in its order.
BOUND_MODELS = {spec.name: spec.library_model for spec in map(registry.get, registry.BACKENDS)
                if spec.library_model}
#: The certifiers whose bounds the table keeps side by side (``dual_<name>``; empty: not run, or no
#: bound); ``dual`` is the best of them and of the floor. The branch and bound always runs
#: (:data:`ALWAYS_CERTIFIER`), the others when asked for (:data:`OPTIONAL_CERTIFIERS`).
CERTIFIERS = tuple(name for name in BOUND_MODELS if name != FLOOR)
ALWAYS_CERTIFIER = "bnb"
OPTIONAL_CERTIFIERS = tuple(c for c in CERTIFIERS if c != ALWAYS_CERTIFIER)
COLUMNS = ("instance", "sense", "uavs", "targets", "horizon_steps", "binaries", "variables",
           "constraints", "primal", "primal_source", "dual", "dual_source",
           *(f"dual_{c}" for c in CERTIFIERS), "date")


def export_window(window: Window, name: str, out_dir: str | Path, seed: int = 0,
                  time_limit_s: float = 60.0, gap_tol: float = 1e-4,
                  solvers: tuple[str, ...] = ()) -> dict[str, str]:
    """Write instance ``name`` of ``window`` into ``out_dir`` (:data:`INSTANCE_FILES`: ``name.nl``
    with its ``.row``/``.col`` names, ``name.gms``, the window and its relaxation, the primal point
    ``name.plan.json`` and ``name.sol``, the metadata ``name.meta.json``) and update its
    ``bounds.csv`` row and ``instances.solu`` (:func:`solu_text`). Returns the table row.

    Nothing is written into ``out_dir`` before the solvers are done: every file is written into a
    temporary folder inside it and then moved in, the table and the summary last, with the stop
    signals held off for those moves (:func:`_commit`); a process killed even then leaves the
    folder ``.commit-name``, whose moves the next export finishes first
    (:func:`finish_interrupted_exports`). So an export killed at any moment leaves a library whose
    every instance is whole and agrees with its table.

    A better known bound is never replaced by a worse one: when the table already has a row for
    the same instance (the same window, compared through its JSON), the row keeps the lower
    primal and the higher dual of the two, each with its source (:func:`merge_rows`). A row of a
    different window under the same name is replaced.

    The primal value is the best of the heuristic's plan and the incumbents of the branch and bound
    and of ``solvers`` (``"scip"``, ``"maingo"``; each re-checked by the evaluator); the dual is
    the best certified bound of the information bound, the branch and bound (run for
    ``time_limit_s`` or to ``gap_tol``) and ``solvers`` (each given ``time_limit_s``), each
    certifier's own bound kept in its ``dual_<name>`` column and in the metadata's ``duals``."""
    unknown = [s for s in solvers if s not in OPTIONAL_CERTIFIERS]
    if unknown:
        raise ValueError(f"solvers: {unknown!r}; the export runs {', '.join(OPTIONAL_CERTIFIERS)}")
    registry.resolve(solvers)  # a solver not installed: the install hint, before any work
    out = Path(out_dir)
    if not out.is_dir():
        raise FileNotFoundError(f"{out}: directory does not exist")
    check_instance_name(name)
    check_table(out)
    finish_interrupted_exports(out)
    window_file = out / f"{name}{WINDOW_SUFFIX}"
    same_instance = window_file.is_file() and _window_text(window_file) == _window_text(window)
    opt = FormulationOptions(los=window.los_mode)
    model = build_model(window, opt)
    found = _best_known(window, seed, time_limit_s, gap_tol, solvers)
    row = _table_row(window, name, model, found)
    rows = _read_rows(out / TABLE)
    old = next((r for r in rows if r.get("instance") == name), None)
    new_meta = _metadata(window, name, row, found.point, found.dual_meta, found.duals)
    meta, plan = new_meta, None
    if found.primal is not None:
        plan = {"instance": name, "objective": found.primal, **found.point, "evaluated_on": RELAXATION}
    if old is not None and same_instance:
        old_plan = _read_json(out / f"{name}{PLAN_SUFFIX}")
        if old_plan is None:
            old = {**old, "primal": ""}  # a primal without its point cannot be re-checked: not kept
        row = merge_rows(old, row)
        meta = _merge_metadata(_read_json(out / f"{name}{META_SUFFIX}"), new_meta, row, old.get("date", ""))
        if row["primal"] != new_meta["primal"]["value"]:  # the old point is the better one
            plan = old_plan
    rows = sorted([r for r in rows if r.get("instance") != name] + [row], key=lambda r: r["instance"])
    with _staging(out) as stage:
        _write_instance(stage, name, window, model, opt, plan, meta)
        _write_table(stage, rows)
        _commit(stage, out, name)
    if found.interrupted:  # the rows hold what was proved before the interrupt; stop here
        raise KeyboardInterrupt
    return row


def _table_row(window: Window, name: str, model: Any, found: _Found) -> dict[str, str]:
    """The table row of one export's findings (before merging with a recorded row)."""
    import pyomo.environ as pyo

    free = [v for v in model.component_data_objects(pyo.Var) if not v.fixed]
    return {
        "instance": name, "sense": "min", "uavs": str(window.n_uavs), "targets": str(window.n_targets),
        "horizon_steps": str(window.horizon_steps),
        "binaries": str(sum(v.is_binary() for v in free)), "variables": str(len(free)),
        "constraints": str(sum(1 for _ in model.component_data_objects(pyo.Constraint, active=True))),
        "primal": "" if found.primal is None else f"{found.primal:.10g}",
        "primal_source": found.primal_source,
        "dual": f"{found.dual:.10g}", "dual_source": found.dual_source,
        **{f"dual_{c}": "" if found.duals.get(c) is None else f"{found.duals[c]['value']:.10g}"
           for c in CERTIFIERS},
        "date": dt.date.today().isoformat(),
    }


def _read_rows(table: Path) -> list[dict[str, str]]:
    if not table.exists():
        return []
    with table.open(newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _write_instance(stage: Path, name: str, window: Window, model: Any, opt: FormulationOptions,
                    plan: dict[str, Any] | None, meta: dict[str, Any]) -> None:
    """Every file of instance ``name`` into the folder ``stage``: the model (:func:`write_model`),
    the window and its relaxation, and — with a primal ``plan`` — the plan and its full point
    ``name.sol`` (:func:`write_solution`), then the metadata."""
    write_model(model, stage, name)
    window.save(stage / f"{name}{WINDOW_SUFFIX}")
    relaxation = exported_relaxation(window)
    relaxation.save(stage / f"{name}{RELAXATION_SUFFIX}")
    if plan is not None:
        controls = np.asarray(plan["controls"], dtype=float)
        stricter = evaluate(window, controls)
        plan = {**plan, "feasible_in_window_json": bool(stricter.feasible[0])}
        _write_json(stage / f"{name}{PLAN_SUFFIX}", plan)
        write_solution(model, relaxation, controls, opt, stage / name, float(plan["objective"]))
        meta = {**meta, "primal": {**meta["primal"], "feasible_in_window_json": bool(stricter.feasible[0]),
                                   "violations_in_window_json": {
                                       k: float(v[0]) for k, v in stricter.violations.items() if v[0] > 0}}}
    _write_json(stage / f"{name}{META_SUFFIX}", meta)


def _write_table(stage: Path, rows: list[dict[str, str]]) -> None:
    """``bounds.csv`` and ``instances.solu`` of ``rows`` into ``stage``."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    (stage / TABLE).write_text(buf.getvalue(), encoding="utf-8")
    (stage / SOLU).write_text(solu_text(rows), encoding="utf-8")


#: The files of an instance ``NAME`` (suffixes); the table and the summary come last.
WINDOW_SUFFIX, RELAXATION_SUFFIX, SOL_SUFFIX = ".window.json", ".relaxation.window.json", ".sol"
INSTANCE_FILES = (".nl", ".row", ".col", ".gms", WINDOW_SUFFIX, RELAXATION_SUFFIX, ".plan.json", SOL_SUFFIX,
                  ".meta.json")
_COMMIT_PREFIX, _STAGE_PREFIX = ".commit-", ".partial-"


def _commit(stage: Path, out: Path, name: str) -> None:
    """Move the staged files of instance ``name`` into ``out``: the folder is first renamed
    ``.commit-name`` (one atomic step: from then on the export is decided, and
    :func:`finish_interrupted_exports` completes it if this process dies), then each file is moved
    (each move atomic) with SIGINT, SIGTERM and SIGHUP held off, the instance's files first, the
    table and the summary last; an instance file the new export does not have (a point no longer
    kept) is removed."""
    pending = out / f"{_COMMIT_PREFIX}{name}"
    if pending.exists():
        finish_interrupted_exports(out)
    with _signals_held():
        stage.rename(pending)
        for suffix in INSTANCE_FILES:
            if not (pending / f"{name}{suffix}").exists():
                (out / f"{name}{suffix}").unlink(missing_ok=True)
        _move_all(pending, out)


@contextlib.contextmanager
def _staging(out: Path) -> Iterator[Path]:
    """A new temporary folder in ``out`` (``.partial-PID-…``), removed with what is left in it (by
    :func:`finish_interrupted_exports` if process PID was killed first)."""
    import shutil
    import tempfile

    stage = Path(tempfile.mkdtemp(prefix=f"{_STAGE_PREFIX}{os.getpid()}-", dir=out))
    try:
        yield stage
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _move_all(pending: Path, out: Path) -> None:
    """Move every file of ``pending`` into ``out`` (the table and the summary last) and remove it."""
    order = {TABLE: 1, SOLU: 2}
    for f in sorted(pending.iterdir(), key=lambda f: (order.get(f.name, 0), f.name)):
        _move(f, out / f.name)
    pending.rmdir()


_move = move_into  # links written through, disk faults named (a test replaces it to kill an export midway)


def finish_interrupted_exports(out_dir: str | Path) -> list[str]:
    """Finish the moves of exports killed while they moved their files (``.commit-NAME`` folders
    in ``out_dir``: each holds the rest of one decided export), and remove the staging folders of
    exports killed before (``.partial-PID-…`` of a process that no longer runs: nothing of them
    had reached the library). Returns the names of the instances finished."""
    import shutil

    out = Path(out_dir)
    done = []
    for pending in sorted(out.glob(f"{_COMMIT_PREFIX}*")):
        if pending.is_dir():
            with _signals_held():
                _move_all(pending, out)
            done.append(pending.name[len(_COMMIT_PREFIX):])
    for stage in out.glob(f"{_STAGE_PREFIX}*-*"):
        pid = stage.name[len(_STAGE_PREFIX):].split("-", 1)[0]
        if stage.is_dir() and pid.isdigit() and not _running(int(pid)):
            shutil.rmtree(stage, ignore_errors=True)
    return done


def _running(pid: int) -> bool:
    """Whether a process ``pid`` exists (this one does)."""
    if pid == os.getpid() or os.name == "nt":  # (on Windows signal 0 would be CTRL_C_EVENT)
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # exists (another user's), or cannot tell: keep its folder
    return True


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP held off: one that arrives within the block is raised again,
    to the handler it would have met, when the block ends (in the main thread; elsewhere Python
    runs no handler)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    saved: dict[int, Any] = {}
    for s in (signal.SIGINT, getattr(signal, "SIGTERM", None), getattr(signal, "SIGHUP", None)):
        if s is None:
            continue
        before = signal.getsignal(s)
        if before in (signal.SIG_IGN, None):
            continue
        saved[s] = before
        signal.signal(s, lambda signum, _frame: caught.append(signum))
    try:
        yield
    finally:
        for s, before in saved.items():
            signal.signal(s, before)
        if caught:
            signal.raise_signal(caught[0])


def write_model(model: Any, folder: Path, name: str) -> None:
    """``name.nl`` with ``name.row``/``name.col`` (the names, in the ``.nl``'s order) and
    ``name.gms`` of ``model`` into ``folder``. The ``.nl`` holds no comments (Pyomo's symbolic
    labels are comments, at which CasADi's ``.nl`` reader stops): the names are in ``.row`` and
    ``.col`` only. The ``.gms`` is a plain scalar model ending with its SOLVE statement (Pyomo's
    reporting code after it is dropped: parsers other than GAMS reject it)."""
    for suffix, fmt in (("nl", "nl"), ("gms", "gams")):
        model.write(str(folder / f"{name}.{suffix}"), format=fmt, io_options={"symbolic_solver_labels": True})
    nl = folder / f"{name}.nl"
    lines = nl.read_text(encoding="utf-8").splitlines()
    nl.write_text("".join(line.split("#", 1)[0].rstrip() + "\n" for line in lines), encoding="utf-8")
    gms = folder / f"{name}.gms"
    text = gms.read_text(encoding="utf-8")
    solve = re.search(r"^SOLVE [^\n]*;[ \t]*$", text, flags=re.MULTILINE | re.IGNORECASE)
    if solve is None:
        raise RuntimeError(f"{gms}: Pyomo's GAMS writer wrote no SOLVE statement")
    gms.write_text(text[:solve.end()] + "\n", encoding="utf-8")


def write_solution(model: Any, window: Window, controls: np.ndarray, opt: FormulationOptions,
                   stem: Path, objective: float) -> None:
    """``stem.sol``: the full primal point of ``model`` (the exported model of ``window``'s
    relaxation) at ``controls`` — every column of ``stem.nl``, in its order, one ``name value``
    line each, names as in ``stem.col`` — set by the formulation's own
    :func:`~minlp_track.exact.formulations.pyomo_literal.assign_solution`, after checking that the
    model accepts it (relative violation below 1e-7) with ``objective``."""
    import pyomo.environ as pyo

    from ..exact.formulations.pyomo_literal import assign_solution, max_violation

    assign_solution(model, window, controls, opt)
    worst, where = max_violation(model)
    value = pyo.value(model.obj)
    if worst > 1e-7 or not math.isclose(value, objective, rel_tol=1e-7):
        raise RuntimeError(f"{stem.name}: the primal point violates {where} by {worst:.3g} or its objective "
                           f"{value!r} is not the recorded {objective!r}")
    by_name = {v.name: v for v in model.component_data_objects(pyo.Var)}
    names = Path(f"{stem}.col").read_text(encoding="utf-8").split()
    lines = []
    for n in names:
        v = by_name[n]
        x = float(v.value)
        lines.append(f"{n} {round(x) if v.is_binary() or v.is_integer() else x!r}")
    Path(f"{stem}{SOL_SUFFIX}").write_text("\n".join(lines) + "\n", encoding="utf-8")


@dataclass(frozen=True)
class _Found:
    """What one export found for its instance: the best primal (value, source, point) and the best
    certified dual (value, source, solver record), and the branch and bound's row."""

    primal: float | None
    primal_source: str
    point: dict[str, Any]
    dual: float
    dual_source: str
    dual_meta: dict[str, Any]
    bb: MethodResult
    duals: dict[str, dict[str, Any]]  # certifier → its certified bound's record (absent: none)
    interrupted: bool = False  # a certifier was interrupted (the ones after it did not run)



def _best_known(window: Window, seed: int, time_limit_s: float, gap_tol: float,
                solvers: tuple[str, ...] = ()) -> _Found:
    """The heuristic, the information bound, the branch and bound and ``solvers`` on the exported
    relaxation."""
    planner = NelderMeadPlanner()
    plan = planner.plan(window, np.random.default_rng(seed))
    as_exported = exported_relaxation(window)
    bound = information_bound(as_exported)
    start = plan.controls if plan.feasible else None
    certified = _certifier_rows(as_exported, time_limit_s, start, (ALWAYS_CERTIFIER, *solvers), gap_tol)
    bb = certified[0][1]
    rows = [("minlp-track branch and bound", ALWAYS_CERTIFIER, bb,
             f"time limit {time_limit_s:g} s, gap tolerance {gap_tol:g}; {bb.nodes} boxes, {bb.termination}")]
    rows += [(r.solver or r.name, c, r, f"{r.name}, time limit {time_limit_s:g} s, started at the "
                                       f"heuristic's plan; {r.nodes} nodes, {r.termination}")
             for c, r in certified[1:]]
    primal, primal_source = (plan.objective, f"minlp-track nelder-mead (seed {seed}), re-checked") \
        if plan.feasible else (None, "")
    point = {"controls": plan.controls.tolist(), "solver": "minlp-track nelder-mead",
             "settings": f"{planner.starts} starts, {planner.max_evaluations} evaluations, seed {seed}",
             "time_s": round(plan.wall_s, 3)}
    for solver, _, r, settings in rows:
        if r.has_plan and r.objective is not None and (primal is None or r.objective < primal):
            primal = r.objective
            primal_source = f"{solver} incumbent, re-checked (without the closed-loop additions)"
            point = {"controls": np.asarray(r.controls).tolist(), "solver": solver, "settings": settings,
                     "time_s": round(r.wall_s, 3)}
    duals: dict[str, dict[str, Any]] = {
        c: {"value": float(r.bound), "solver": solver, "termination": str(r.termination),
            "settings": settings, "time_s": round(r.wall_s, 3)}
             for solver, c, r, settings in rows
             if r.bound_certified and r.bound is not None and math.isfinite(r.bound)
             and (primal is None or not bound_contradicts(r.bound, primal))}
    dual, dual_source = bound.bound, "minlp-track information bound (certified)"
    dual_meta = {"solver": "minlp-track information bound", "settings": "", "time_s": round(bound.wall_s, 3),
                 "model": BOUND_MODELS["information"]}
    for c, rec in duals.items():
        if float(rec["value"]) > dual:
            dual = float(rec["value"])
            who = "minlp-track branch and bound on the controls" if c == "bnb" else rec["solver"]
            dual_source = f"{who} (certified; {rec['termination']} after {rec['time_s']:.0f} s)"
            dual_meta = {"solver": who, "settings": rec["settings"], "time_s": rec["time_s"],
                         "model": BOUND_MODELS[c]}
    interrupted = any(r.termination is TerminationCondition.INTERRUPTED for _, r in certified)
    return _Found(primal, primal_source, point, dual, dual_source, dual_meta, bb, duals, interrupted)


def _certifier_rows(window: Window, time_limit_s: float, start: np.ndarray | None,
                    solvers: tuple[str, ...], gap_tol: float = 1e-4) -> list[tuple[str, MethodResult]]:
    """``(name, MethodResult)`` of each of ``solvers`` on ``window``, through the registry's
    contract: a solver that fails is its ``error`` row, never the end of the export; after an
    interrupt (an ``interrupted`` row) the rest do not run."""
    out: list[tuple[str, MethodResult]] = []
    for c in solvers:
        row = registry.get(c).solve(window, time_limit_s=time_limit_s, start=start, gap_tol=gap_tol)
        out.append((c, row))
        if row.termination is TerminationCondition.INTERRUPTED:
            break
    return out


#: Beside each instance: the primal point (controls) and the instance's metadata.
PLAN_SUFFIX, META_SUFFIX = ".plan.json", ".meta.json"
#: The MINLPLib-style summary of the library's table.
SOLU = "instances.solu"
#: ``=opt=`` when the certified gap ``(primal - dual) / abs(primal)`` is at most this (the export's default
#: gap tolerance of the branch and bound).
OPT_GAP = 1e-4
#: What the primal points are evaluated on: the exported model (module docstring).
RELAXATION = ("NAME.relaxation.window.json, the window without its closed-loop additions: "
              "arc_substeps 0, area_m None, "
              "terminal_loiter false (minlp_track.studies.export.exported_relaxation)")


def exported_relaxation(window: Window) -> Window:
    """The window the exported model is: without the closed-loop additions (arcs between samples,
    area, terminal loiter), which the literal MINLP (1)–(30) does not have. Its dual bounds and
    primal points belong to this window."""
    return replace(window, area_m=None, terminal_loiter=False, arc_substeps=0)


def solu_text(rows: list[dict[str, str]]) -> str:
    """The table as a MINLPLib ``.solu`` file: ``=opt=`` (certified within :data:`OPT_GAP`),
    else ``=best=`` (best known primal) and ``=bestdual=`` (best known certified dual), and
    ``=inf=`` for an instance proved infeasible (a dual of ``inf``)."""
    lines = []
    for r in sorted(rows, key=lambda r: r["instance"]):
        name, primal, dual = r["instance"], _value(r.get("primal")), _value(r.get("dual"))
        if dual is not None and math.isinf(dual) and dual > 0:
            lines.append(f"=inf=      {name}")
        elif primal is not None and dual is not None and (primal - dual) <= OPT_GAP * abs(primal):
            lines.append(f"=opt=      {name:<40} {r['primal']}")
        else:
            if primal is not None:
                lines.append(f"=best=     {name:<40} {r['primal']}")
            if dual is not None:
                lines.append(f"=bestdual= {name:<40} {r['dual']}")
    return "\n".join(lines) + "\n"


def _metadata(window: Window, name: str, row: dict[str, str], point: dict[str, Any],
              dual: dict[str, Any], duals: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    """An instance's metadata, MINLPLib style: where it comes from, what it is, and who gave
    each bound with which settings and time."""
    return {
        "instance": name,
        "source": f"minlp-track export: planning window of {window.meta.get('owner', 'UAV 1')} at step "
                  f"{window.step} of a closed-loop run, scenario {window.meta.get('scenario', '-')}",
        "application": "cooperative UAV tracking of ground targets among buildings: one receding-horizon "
                       "planning window (the paper's MINLP (1)-(30))",
        "problem_type": "nonconvex MINLP (binary line-of-sight and building-face indicators; "
                        "determinants of Kalman covariances in the objective)",
        "size": {k: int(row[k]) for k in ("uavs", "targets", "horizon_steps", "binaries", "variables",
                                          "constraints")},
        "date": row["date"],
        "primal": {"value": row["primal"], "source": row["primal_source"], "date": row["date"],
                   **{k: point[k] for k in ("solver", "settings", "time_s")}},
        "dual": {"value": row["dual"], "source": row["dual_source"], "date": row["date"], **dual},
        "duals": {c: {**rec, "value": row[f"dual_{c}"], "date": row["date"], "model": BOUND_MODELS[c]}
                  for c, rec in (duals or {}).items()},
        "evaluated_on": RELAXATION,
    }


def _merge_metadata(old: dict[str, Any] | None, new: dict[str, Any], row: dict[str, str],
                    old_date: str) -> dict[str, Any]:
    """``new`` with each bound's record taken from ``old`` where the merged row kept the old bound
    (from the old table row, dated ``old_date``, when there is no older metadata)."""
    out = dict(new)
    duals = dict(new.get("duals", {}))
    for c in CERTIFIERS:
        value = row.get(f"dual_{c}", "")
        if value and duals.get(c, {}).get("value") != value:  # the old bound was kept
            kept = (old or {}).get("duals", {}).get(c)
            duals[c] = kept if kept is not None and kept.get("value") == value else {
                "value": value, "date": old_date}
            duals[c] = {**duals[c], "model": duals[c].get("model", BOUND_MODELS[c])}
        elif not value:
            duals.pop(c, None)
    out["duals"] = duals
    for side in ("primal", "dual"):
        kept_old = row[side] != new[side]["value"]
        if old is not None and kept_old and old.get(side, {}).get("value") == row[side]:
            out[side] = old[side]
        elif kept_old:  # kept from a table row without metadata
            out[side] = {"value": row[side], "source": row[f"{side}_source"], "date": old_date}
    if "model" not in out["dual"]:  # recorded before the metadata named the models
        out["dual"] = {**out["dual"], "model": _model_of(out["dual"].get("source", ""))}
    return out


def _model_of(source: str) -> str:
    """The model a recorded dual bound was computed on, from its source's wording."""
    for key, word in (("scip", "SCIP"), ("maingo", "MAiNGO"), ("bnb", "branch and bound")):
        if word in source:
            return BOUND_MODELS[key]
    return BOUND_MODELS["information"] if "information bound" in source else "not recorded"


def _read_json(path: Path) -> dict[str, Any] | None:
    import json

    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _write_json(path: Path, data: dict[str, Any]) -> None:
    import json

    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")


_NAME = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]*")


def check_instance_name(name: str) -> None:
    """An instance name is letters, digits, ``-``, ``_`` and ``.``, not starting with ``.``
    (it names files: ``NAME.nl``, ``NAME.col``, ...)."""
    if not _NAME.fullmatch(name or ""):
        raise ValueError(f"name = {name!r}: use letters, digits, '-', '_' and '.' only (not first)")


def check_table(out_dir: str | Path) -> None:
    """The bounds table in ``out_dir``, if there is one, is a table this module wrote (checked
    before any file is written beside it)."""
    table = Path(out_dir) / TABLE
    if not table.exists():
        return
    try:
        with table.open(newline="", encoding="utf-8") as fh:
            header = next(csv.reader(fh), [])
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"{table}: not a bounds table this tool can read ({exc})") from None
    if "instance" not in header or not set(header) <= set(COLUMNS):
        raise ValueError(f"{table}: not a bounds table of minlp-track (columns {header}); move it or "
                         "choose another --out")


def _window_text(source: Window | Path) -> str:
    """A window's canonical JSON text (to tell whether two exports are the same instance): a file
    as the window it loads as (a file written before a field existed has that field's default),
    or as its raw JSON if it does not load."""
    import json

    from ..problem.window import load_window

    if isinstance(source, Window):
        data = source.to_dict()
    else:
        try:
            data = load_window(source).to_dict()
        except (OSError, ValueError, KeyError, TypeError):
            data = json.loads(source.read_text(encoding="utf-8"))
    return json.dumps(data, sort_keys=True)


def _value(text: str | None) -> float | None:
    try:
        return float(text) if text else None
    except ValueError:
        return None


def merge_rows(old: dict[str, str], new: dict[str, str]) -> dict[str, str]:
    """The better of two table rows of one instance: the lower primal (a plan's value: lower is
    better) and the higher certified dual, each with its own source — unless the recorded dual
    lies above the merged primal (then it was no bound, and is dropped)."""
    out = dict(new)
    p_old, p_new = _value(old.get("primal")), _value(new.get("primal"))
    if p_old is not None and (p_new is None or p_old < p_new):
        out["primal"], out["primal_source"] = old["primal"], old.get("primal_source", "")
    d_old, d_new = _value(old.get("dual")), _value(new.get("dual"))
    primal = _value(out.get("primal"))
    if d_old is not None and primal is not None and bound_contradicts(d_old, primal):
        # a recorded "certified" dual above a plan the evaluator accepts is refuted: drop it
        out["dual_source"] = (f"{new.get('dual_source', '')}; a recorded dual {old['dual']} above the "
                              f"plan's {out['primal']} was dropped as refuted")
        return out
    if d_old is not None and (d_new is None or d_old > d_new):
        out["dual"], out["dual_source"] = old["dual"], old.get("dual_source", "")
    for c in CERTIFIERS:  # each certifier's own bound: the higher, unless refuted by the primal
        key = f"dual_{c}"
        c_old, c_new = _value(old.get(key)), _value(new.get(key))
        if c_old is not None and not (primal is not None and bound_contradicts(c_old, primal)) \
                and (c_new is None or c_old > c_new):
            out[key] = old[key]
    return out
