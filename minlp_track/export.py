"""Export windows as standard MINLP files (``.nl``, ``.gms``) with a table of best known bounds.

So that any MINLP solver (BARON, Couenne, SCIP, Octeract, …) can be run on exactly our
problems: each instance is the literal model of :mod:`minlp_track.formulations.pyomo_literal`,
written by Pyomo with symbolic names (equation numbers in the constraint names), beside the
window's JSON. ``bounds.csv`` lists, MINLPLib-style, the best known primal value (a plan
re-checked by the evaluator) and the best known certified dual bound, each with its source.
"""

from __future__ import annotations

import csv
import datetime as dt
import io
from pathlib import Path

import numpy as np

from .bounds import information_bound
from .fileio import atomic_files, atomic_path
from .formulations.pyomo_literal import FormulationOptions, build_model
from .planning import NelderMeadPlanner
from .window import Window

TABLE = "bounds.csv"
COLUMNS = ("instance", "sense", "uavs", "targets", "horizon_steps", "binaries", "variables",
           "constraints", "primal", "primal_source", "dual", "dual_source", "date")


def export_window(window: Window, name: str, out_dir: str | Path, seed: int = 0) -> dict[str, str]:
    """Write ``name.nl`` (with its ``.row``/``.col`` labels), ``name.gms`` and
    ``name.window.json`` into ``out_dir`` and update its ``bounds.csv`` row (replacing an older
    row of the same name). Returns the table row."""
    import pyomo.environ as pyo

    out = Path(out_dir)
    if not out.is_dir():
        raise FileNotFoundError(f"{out}: directory does not exist")
    if not name or any(c in name for c in "/\\ ,"):
        raise ValueError(f"name = {name!r}: use letters, digits, '-', '_' and '.' only")
    model = build_model(window, FormulationOptions(los=window.los_mode))
    with atomic_files(out) as tmp:  # the .nl writer adds .row/.col label files beside it
        for suffix, fmt in (("nl", "nl"), ("gms", "gams")):
            model.write(str(tmp / f"{name}.{suffix}"), format=fmt,
                        io_options={"symbolic_solver_labels": True})
    window.save(out / f"{name}.window.json")
    plan = NelderMeadPlanner().plan(window, np.random.default_rng(seed))
    bound = information_bound(window)
    free = [v for v in model.component_data_objects(pyo.Var) if not v.fixed]
    row = {
        "instance": name, "sense": "min", "uavs": str(window.n_uavs), "targets": str(window.n_targets),
        "horizon_steps": str(window.horizon_steps),
        "binaries": str(sum(v.is_binary() for v in free)), "variables": str(len(free)),
        "constraints": str(sum(1 for _ in model.component_data_objects(pyo.Constraint, active=True))),
        "primal": f"{plan.objective:.10g}" if plan.feasible else "",
        "primal_source": f"minlp-track nelder-mead (seed {seed}), re-checked" if plan.feasible else "",
        "dual": f"{bound.bound:.10g}", "dual_source": "minlp-track information bound (certified)",
        "date": dt.date.today().isoformat(),
    }
    table = out / TABLE
    rows: list[dict[str, str]] = []
    if table.exists():
        with table.open(newline="", encoding="utf-8") as fh:
            rows = [r for r in csv.DictReader(fh) if r.get("instance") != name]
    rows.append(row)
    rows.sort(key=lambda r: r["instance"])
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    with atomic_path(table) as tmp:
        tmp.write_text(buf.getvalue(), encoding="utf-8")
    return row
