"""Export windows as standard MINLP files (``.nl``, ``.gms``) with a table of best known bounds.

So that any MINLP solver (BARON, Couenne, SCIP, Octeract, …) can be run on exactly our
problems: each instance is the literal model of :mod:`minlp_track.exact.formulations.pyomo_literal`,
written by Pyomo with symbolic names (equation numbers in the constraint names), beside the
window's JSON. ``bounds.csv`` lists, MINLPLib-style, the best known primal value (a plan
re-checked by the evaluator) and the best known certified dual bound, each with its source;
``instances.solu`` sums it up in MINLPLib's form, and beside each instance its primal point and
its metadata (who gave each bound, with which settings, in what time) are kept.
"""

from __future__ import annotations

import csv
import datetime as dt
import io
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from .exact.branch_bound import branch_and_bound
from .exact.formulations.pyomo_literal import FormulationOptions, build_model
from .exact.information_bound import information_bound
from .exact.results import bound_contradicts
from .fileio import atomic_files, atomic_path
from .planning import NelderMeadPlanner
from .status import TerminationCondition
from .window import Window

TABLE = "bounds.csv"
COLUMNS = ("instance", "sense", "uavs", "targets", "horizon_steps", "binaries", "variables",
           "constraints", "primal", "primal_source", "dual", "dual_source", "dual_bnb", "dual_scip",
           "dual_maingo", "date")
#: The certifiers whose bounds the table keeps side by side (``dual_<name>``; empty: not run, or no
#: bound); ``dual`` is the best of them and of the information bound.
CERTIFIERS = ("bnb", "scip", "maingo")


def export_window(window: Window, name: str, out_dir: str | Path, seed: int = 0,
                  time_limit_s: float = 60.0, gap_tol: float = 1e-4,
                  solvers: tuple[str, ...] = ()) -> dict[str, str]:
    """Write ``name.nl`` (with its ``.row``/``.col`` labels), ``name.gms``, ``name.window.json``,
    the primal point ``name.plan.json`` and the metadata ``name.meta.json`` into ``out_dir``, and
    update its ``bounds.csv`` row and ``instances.solu`` (:func:`solu_text`). Returns the table row.

    A better known bound is never replaced by a worse one: when the table already has a row for
    the same instance (the same window, compared through its JSON), the row keeps the lower
    primal and the higher dual of the two, each with its source (:func:`merge_rows`). A row of a
    different window under the same name is replaced.

    The primal value is the best of the heuristic's plan and the incumbents of the branch and bound
    and of ``solvers`` (``"scip"``, ``"maingo"``; each re-checked by the evaluator); the dual is
    the best certified bound of the information bound, the branch and bound (run for
    ``time_limit_s`` or to ``gap_tol``) and ``solvers`` (each given ``time_limit_s``), each
    certifier's own bound kept in its ``dual_<name>`` column and in the metadata's ``duals``."""
    unknown = [s for s in solvers if s not in CERTIFIERS[1:]]
    if unknown:
        raise ValueError(f"solvers: {unknown!r}; the export runs {', '.join(CERTIFIERS[1:])}")
    import pyomo.environ as pyo

    out = Path(out_dir)
    if not out.is_dir():
        raise FileNotFoundError(f"{out}: directory does not exist")
    check_instance_name(name)
    check_table(out)
    window_file = out / f"{name}.window.json"
    same_instance = window_file.is_file() and _window_text(window_file) == _window_text(window)
    model = build_model(window, FormulationOptions(los=window.los_mode))
    with atomic_files(out) as tmp:  # the .nl writer adds .row/.col label files beside it
        for suffix, fmt in (("nl", "nl"), ("gms", "gams")):
            model.write(str(tmp / f"{name}.{suffix}"), format=fmt,
                        io_options={"symbolic_solver_labels": True})
    window.save(window_file)
    found = _best_known(window, seed, time_limit_s, gap_tol, solvers)
    primal, primal_source, point = found.primal, found.primal_source, found.point
    dual, dual_source, dual_meta, bb = found.dual, found.dual_source, found.dual_meta, found.bb
    free = [v for v in model.component_data_objects(pyo.Var) if not v.fixed]
    row = {
        "instance": name, "sense": "min", "uavs": str(window.n_uavs), "targets": str(window.n_targets),
        "horizon_steps": str(window.horizon_steps),
        "binaries": str(sum(v.is_binary() for v in free)), "variables": str(len(free)),
        "constraints": str(sum(1 for _ in model.component_data_objects(pyo.Constraint, active=True))),
        "primal": "" if primal is None else f"{primal:.10g}", "primal_source": primal_source,
        "dual": f"{dual:.10g}", "dual_source": dual_source,
        **{f"dual_{c}": "" if found.duals.get(c) is None else f"{found.duals[c]['value']:.10g}"
           for c in CERTIFIERS},
        "date": dt.date.today().isoformat(),
    }
    table = out / TABLE
    rows: list[dict[str, str]] = []
    if table.exists():
        with table.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))
    old = next((r for r in rows if r.get("instance") == name), None)
    new_meta = _metadata(window, name, row, point, dual_meta, found.duals)
    meta = new_meta
    if old is not None and same_instance:
        old_meta = _read_json(out / f"{name}{META_SUFFIX}")
        if not (out / f"{name}{PLAN_SUFFIX}").is_file():
            old = {**old, "primal": ""}  # a primal without its point cannot be re-checked: not kept
        row = merge_rows(old, row)
        meta = _merge_metadata(old_meta, new_meta, row, old.get("date", ""))
    if row["primal"] == new_meta["primal"]["value"] and primal is not None:
        _write_json(out / f"{name}{PLAN_SUFFIX}", {"instance": name, "objective": primal, **point,
                                                   "evaluated_on": RELAXATION})
    _write_json(out / f"{name}{META_SUFFIX}", meta)
    rows = [r for r in rows if r.get("instance") != name]
    rows.append(row)
    rows.sort(key=lambda r: r["instance"])
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    with atomic_path(table) as tmp:
        tmp.write_text(buf.getvalue(), encoding="utf-8")
    with atomic_path(out / SOLU) as tmp:
        tmp.write_text(solu_text(rows), encoding="utf-8")
    if bb.termination is TerminationCondition.INTERRUPTED:  # the row holds a valid bound; stop here
        raise KeyboardInterrupt
    return row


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
    bb: Any
    duals: dict[str, dict[str, Any]]  # certifier → its certified bound's record (absent: none)


def _best_known(window: Window, seed: int, time_limit_s: float, gap_tol: float,
                solvers: tuple[str, ...] = ()) -> _Found:
    """The heuristic, the information bound, the branch and bound and ``solvers`` on the exported
    relaxation."""
    planner = NelderMeadPlanner()
    plan = planner.plan(window, np.random.default_rng(seed))
    bound = information_bound(window)
    as_exported = exported_relaxation(window)
    start = plan.controls if plan.feasible else None
    bb, _ = branch_and_bound(as_exported, time_limit_s, gap_tol, start)
    rows = [("minlp-track branch and bound", "bnb", bb,
             f"time limit {time_limit_s:g} s, gap tolerance {gap_tol:g}; {bb.nodes} boxes, {bb.termination}")]
    rows += [(r.solver or r.name, c, r, f"{r.name}, time limit {time_limit_s:g} s, started at the "
                                       f"heuristic's plan; {r.nodes} nodes, {r.termination}")
             for c, r in _certifier_rows(as_exported, time_limit_s, start, solvers)]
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
    dual_meta = {"solver": "minlp-track information bound", "settings": "", "time_s": round(bound.wall_s, 3)}
    for c, rec in duals.items():
        if float(rec["value"]) > dual:
            dual = float(rec["value"])
            who = "minlp-track branch and bound on the controls" if c == "bnb" else rec["solver"]
            dual_source = f"{who} (certified; {rec['termination']} after {rec['time_s']:.0f} s)"
            dual_meta = {"solver": who, "settings": rec["settings"], "time_s": rec["time_s"]}
    return _Found(primal, primal_source, point, dual, dual_source, dual_meta, bb, duals)


def _certifier_rows(window: Window, time_limit_s: float, start: np.ndarray | None,
                    solvers: tuple[str, ...]) -> list[tuple[str, Any]]:
    """``(name, MethodResult)`` of each of ``solvers`` on ``window``."""
    out: list[tuple[str, Any]] = []
    for c in solvers:
        if c == "scip":
            from .exact.scip import solve_scip

            out.append((c, solve_scip(window, time_limit_s, warm_start=start)))
        else:
            from .exact.maingo import solve_maingo

            out.append((c, solve_maingo(window, time_limit_s, warm_start=start)))
    return out


#: Beside each instance: the primal point (controls) and the instance's metadata.
PLAN_SUFFIX, META_SUFFIX = ".plan.json", ".meta.json"
#: The MINLPLib-style summary of the library's table.
SOLU = "instances.solu"
#: ``=opt=`` when the certified gap ``(primal - dual) / abs(primal)`` is at most this (the export's default
#: gap tolerance of the branch and bound).
OPT_GAP = 1e-4
#: What the primal points are evaluated on: the exported model (module docstring).
RELAXATION = ("the window without its closed-loop additions: arc_substeps 0, area_m None, "
              "terminal_loiter false (minlp_track.export.exported_relaxation)")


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
        "duals": {c: {**rec, "value": row[f"dual_{c}"], "date": row["date"]}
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
        elif not value:
            duals.pop(c, None)
    out["duals"] = duals
    for side in ("primal", "dual"):
        kept_old = row[side] != new[side]["value"]
        if old is not None and kept_old and old.get(side, {}).get("value") == row[side]:
            out[side] = old[side]
        elif kept_old:  # kept from a table row without metadata
            out[side] = {"value": row[side], "source": row[f"{side}_source"], "date": old_date}
    return out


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
    """A window's canonical JSON text (to tell whether two exports are the same instance)."""
    import json

    data = source.to_dict() if isinstance(source, Window) else json.loads(source.read_text(encoding="utf-8"))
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
