"""Free SCIP on the instance library: each ``NAME.nl`` read by SCIP's own reader, default settings,
no start point, no Pyomo — what a MINLPLib user gets.

Run: ``python -m benchmarks.bench_library_scip [--library DIR] [--time-limit S] [--instances NAMES]
[--nodes N]``

Per instance: SCIP's status, whether it found a feasible point by itself (and when: seconds and
the node of its first solution), its best objective beside the library's ``.solu`` value, its
dual bound and nodes. The instance's own point ``NAME.sol`` is checked first (``checkSol``: all
rows, bounds and integrality) so that a bad file cannot pass for a hard instance. A status of
*infeasible* on an instance with an accepted point is a false verdict and is flagged. The table
is what ``models/instances/README.md`` quotes.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .harness import machine

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "models" / "instances"


def solu_values(library: Path) -> dict[str, float]:
    """The ``.solu`` primal (``=opt=`` or ``=best=``) of each instance."""
    out: dict[str, float] = {}
    for line in (library / "instances.solu").read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] in ("=opt=", "=best="):
            out[parts[1]] = float(parts[2])
    return out


def point_accepted(stem: Path, objective: float) -> bool:
    """Whether SCIP, reading ``stem.nl``, accepts ``stem.sol`` with the objective ``objective``
    (SCIP's own objective column, which the ``.nl`` does not have, set to it)."""
    import pyscipopt

    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(f"{stem}.nl")
    sol = m.readSolFile(f"{stem}.sol")
    names = set(Path(f"{stem}.col").read_text(encoding="utf-8").split())
    for v in m.getVars():
        if v.name not in names:
            m.setSolVal(sol, v, objective)
    return bool(m.checkSol(sol, completely=True, checkbounds=True, checkintegrality=True, checklprows=True,
                           original=True))


class _FirstSolution:
    """Records the time and node of SCIP's first feasible solution (an event handler)."""

    def __init__(self) -> None:
        self.time_s: float | None = None
        self.node: int | None = None


def free_scip(stem: Path, time_limit_s: float, nodes: int | None) -> dict[str, Any]:
    """SCIP with its default settings on ``stem.nl``: status, solutions, first solution's time
    and node, best objective, dual bound, nodes, wall time."""
    import pyscipopt

    first = _FirstSolution()

    class Handler(pyscipopt.Eventhdlr):  # type: ignore[misc]
        def eventinit(self) -> None:
            self.model.catchEvent(pyscipopt.SCIP_EVENTTYPE.BESTSOLFOUND, self)

        def eventexit(self) -> None:
            self.model.dropEvent(pyscipopt.SCIP_EVENTTYPE.BESTSOLFOUND, self)

        def eventexec(self, event: Any) -> None:
            if first.time_s is None:
                first.time_s = self.model.getSolvingTime()
                first.node = self.model.getNNodes()

    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(f"{stem}.nl")
    m.includeEventhdlr(Handler(), "first", "first solution")
    m.setParam("limits/time", time_limit_s)
    if nodes is not None:
        m.setParam("limits/nodes", nodes)
    t0 = time.perf_counter()
    m.optimize()
    wall = time.perf_counter() - t0
    has = m.getNSols() > 0
    return {"status": m.getStatus(), "solutions": m.getNSols(), "first_s": first.time_s,
            "first_node": first.node, "objective": m.getObjVal() if has else None,
            "dual": m.getDualbound(), "nodes": m.getNTotalNodes(), "wall_s": wall,
            "version": m.version() if hasattr(m, "version") else ""}


def main(argv: Sequence[str] | None = None) -> list[dict[str, Any]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--library", type=Path, default=LIBRARY)
    ap.add_argument("--time-limit", type=float, default=60.0, help="SCIP's time limit per instance, s")
    ap.add_argument("--nodes", type=int, default=None, help="SCIP's node limit (default none)")
    ap.add_argument("--instances", default=None, help="comma-separated names (default: every instance)")
    args = ap.parse_args(argv)
    solu = solu_values(args.library)
    names = sorted(solu) if args.instances is None else args.instances.split(",")
    rows = []
    for name in names:
        stem = args.library / name
        accepted = point_accepted(stem, solu[name])
        r = {"instance": name, "point_accepted": accepted, "solu": solu[name],
             **free_scip(stem, args.time_limit, args.nodes)}
        r["false_infeasible"] = accepted and r["status"] == "infeasible"
        rows.append(r)
    print(f"## Free SCIP on the library\n\nmachine: {machine()}; SCIP default settings, time limit "
          f"{args.time_limit:g} s, no start point; `.nl` read by SCIP\n")
    print("| instance | NAME.sol accepted | status | first feasible (s, node) | SCIP best | .solu | "
          "SCIP dual | nodes |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        first = "none" if r["first_s"] is None else f"{r['first_s']:.1f} s, node {r['first_node']}"
        best = "-" if r["objective"] is None else f"{r['objective']:.10g}"
        flag = " (FALSE)" if r["false_infeasible"] else ""
        accepted = "yes" if r["point_accepted"] else "NO"
        print(f"| {r['instance']} | {accepted} | {r['status']}{flag} | {first} | {best} | {r['solu']:.10g} | "
              f"{r['dual']:.6g} | {r['nodes']} |")
    return rows


if __name__ == "__main__":
    main()
