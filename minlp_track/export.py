"""Export windows as standard MINLP files (``.nl``, ``.gms``) with a table of best known bounds.

So that any MINLP solver (BARON, Couenne, SCIP, Octeract, …) can be run on exactly our
problems: each instance is the literal model of :mod:`minlp_track.exact.formulations.pyomo_literal`,
written by Pyomo with symbolic names (equation numbers in the constraint names), beside the
window's JSON. ``bounds.csv`` lists, MINLPLib-style, the best known primal value (a plan
re-checked by the evaluator) and the best known certified dual bound, each with its source.
"""

from __future__ import annotations

import csv
import datetime as dt
import io
import re
from dataclasses import replace
from pathlib import Path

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
           "constraints", "primal", "primal_source", "dual", "dual_source", "date")


def export_window(window: Window, name: str, out_dir: str | Path, seed: int = 0,
                  time_limit_s: float = 60.0, gap_tol: float = 1e-4) -> dict[str, str]:
    """Write ``name.nl`` (with its ``.row``/``.col`` labels), ``name.gms`` and
    ``name.window.json`` into ``out_dir`` and update its ``bounds.csv`` row. Returns the table row.

    A better known bound is never replaced by a worse one: when the table already has a row for
    the same instance (the same window, compared through its JSON), the row keeps the lower
    primal and the higher dual of the two, each with its source (:func:`merge_rows`). A row of a
    different window under the same name is replaced.

    The primal value is the better of the heuristic's plan and the branch and bound's incumbent
    (both re-checked by the evaluator); the dual is the best certified bound of the information
    bound and the branch and bound (run for ``time_limit_s`` or to ``gap_tol``)."""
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
    plan = NelderMeadPlanner().plan(window, np.random.default_rng(seed))
    bound = information_bound(window)
    # the exported model leaves out the window's closed-loop additions (arcs between samples, area,
    # terminal loiter), so its dual bound must come from the same relaxation
    as_exported = replace(window, area_m=None, terminal_loiter=False, arc_substeps=0)
    bb, _ = branch_and_bound(as_exported, time_limit_s, gap_tol, plan.controls if plan.feasible else None)
    primal, primal_source = (plan.objective, f"minlp-track nelder-mead (seed {seed}), re-checked") \
        if plan.feasible else (None, "")
    if bb.objective is not None and (primal is None or bb.objective < primal):
        primal, primal_source = bb.objective, ("minlp-track branch and bound incumbent, re-checked "
                                               "(without the closed-loop additions)")
    dual, dual_source = bound.bound, "minlp-track information bound (certified)"
    if bb.bound is not None and bb.bound > dual:
        dual = bb.bound
        dual_source = (f"minlp-track branch and bound on the controls (certified; {bb.termination} "
                       f"after {bb.wall_s:.0f} s)")
    free = [v for v in model.component_data_objects(pyo.Var) if not v.fixed]
    row = {
        "instance": name, "sense": "min", "uavs": str(window.n_uavs), "targets": str(window.n_targets),
        "horizon_steps": str(window.horizon_steps),
        "binaries": str(sum(v.is_binary() for v in free)), "variables": str(len(free)),
        "constraints": str(sum(1 for _ in model.component_data_objects(pyo.Constraint, active=True))),
        "primal": "" if primal is None else f"{primal:.10g}", "primal_source": primal_source,
        "dual": f"{dual:.10g}", "dual_source": dual_source,
        "date": dt.date.today().isoformat(),
    }
    table = out / TABLE
    rows: list[dict[str, str]] = []
    if table.exists():
        with table.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))
    old = next((r for r in rows if r.get("instance") == name), None)
    if old is not None and same_instance:
        row = merge_rows(old, row)
    rows = [r for r in rows if r.get("instance") != name]
    rows.append(row)
    rows.sort(key=lambda r: r["instance"])
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    with atomic_path(table) as tmp:
        tmp.write_text(buf.getvalue(), encoding="utf-8")
    if bb.termination is TerminationCondition.INTERRUPTED:  # the row holds a valid bound; stop here
        raise KeyboardInterrupt
    return row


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
    return out
