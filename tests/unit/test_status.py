"""The status vocabulary: enumerations, per-backend tables, and the records that use them."""

from __future__ import annotations

import ast
import json
import math
from pathlib import Path

import numpy as np
import pytest

from minlp_track.core.status import SolutionStatus, TerminationCondition, termination_from
from minlp_track.exact.results import MethodResult, from_plan, recheck
from minlp_track.exact.solvers.casadi_local import BONMIN_TERMINATION, IPOPT_TERMINATION
from minlp_track.exact.solvers.gurobi import GUROBI_TERMINATION
from minlp_track.exact.solvers.maingo import MAINGO_TERMINATION
from minlp_track.exact.solvers.scip import SCIP_TERMINATION
from minlp_track.planning.base import PlanResult

PACKAGE = Path(__file__).resolve().parents[2] / "minlp_track"


@pytest.mark.parametrize("table", [SCIP_TERMINATION, IPOPT_TERMINATION, BONMIN_TERMINATION,
                                   MAINGO_TERMINATION, GUROBI_TERMINATION])
def test_a_word_the_table_lacks_is_unknown_and_known_words_map(table):
    for word, term in table.items():
        assert termination_from(table, word) is term
    assert termination_from(table, "SomethingNewInVersion99") is TerminationCondition.UNKNOWN


def test_scip_words_that_matter():
    assert termination_from(SCIP_TERMINATION, "timelimit") is TerminationCondition.TIME_LIMIT
    assert termination_from(SCIP_TERMINATION, "infeasible") is TerminationCondition.INFEASIBLE
    assert termination_from(SCIP_TERMINATION, "optimal") is TerminationCondition.OPTIMAL
    # a local solver's verdict is never a proof
    local = termination_from(IPOPT_TERMINATION, "Infeasible_Problem_Detected")
    assert local is TerminationCondition.LOCALLY_INFEASIBLE
    assert termination_from(BONMIN_TERMINATION, "SUCCESS") is not TerminationCondition.OPTIMAL


def test_only_global_methods_can_claim_optimal_or_proved_infeasible():
    """A local solver's words never map to a proof (a word its table lacks is ``unknown``)."""
    for local in (IPOPT_TERMINATION, BONMIN_TERMINATION):
        assert TerminationCondition.OPTIMAL not in local.values()
        assert TerminationCondition.INFEASIBLE not in local.values()


def test_enums_keep_their_words_in_tables_and_json():
    assert f"{TerminationCondition.TIME_LIMIT}" == "time limit"
    assert json.dumps({"t": TerminationCondition.GAP_LIMIT}) == '{"t": "gap limit"}'
    assert TerminationCondition("node limit") is TerminationCondition.NODE_LIMIT
    assert TerminationCondition.TIME_LIMIT.is_limit and not TerminationCondition.OPTIMAL.is_limit
    assert not TerminationCondition.INTERRUPTED.is_limit
    assert SolutionStatus.OPTIMAL.has_plan and SolutionStatus.FEASIBLE.has_plan
    assert not SolutionStatus.INFEASIBLE.has_plan and not SolutionStatus.NONE.has_plan


def test_method_result_coerces_words_and_refuses_unknown_ones():
    r = MethodResult(name="x", termination="time limit", solution="feasible", objective=1.0, bound=0.5,
                     bound_certified=True, wall_s=0.1, controls=np.zeros((1, 1, 2)))
    assert r.termination is TerminationCondition.TIME_LIMIT and r.solution is SolutionStatus.FEASIBLE
    assert r.has_plan and not r.proved_optimal and not r.proved_infeasible
    with pytest.raises(ValueError):
        MethodResult(name="x", termination="evaluation budget", solution="feasible", objective=1.0,
                     bound=None, bound_certified=False, wall_s=0.1)
    with pytest.raises(ValueError):
        MethodResult(name="x", termination="optimal", solution="globally optimal", objective=1.0,
                     bound=None, bound_certified=False, wall_s=0.1)
    d = r.to_dict()
    assert d["termination"] == "time limit" and d["solution"] == "feasible" and "status" not in d
    assert json.loads(json.dumps(d)) == d


def test_proved_optimal_needs_both_statuses_and_a_plan_needs_controls():
    opt = MethodResult(name="x", termination="optimal", solution="optimal", objective=1.0, bound=1.0,
                       bound_certified=True, wall_s=0.1, controls=np.zeros((1, 1, 2)))
    assert opt.proved_optimal and opt.has_plan
    no_controls = MethodResult(name="x", termination="optimal", solution="optimal", objective=1.0,
                               bound=1.0, bound_certified=True, wall_s=0.1)
    assert not no_controls.has_plan
    rejected = MethodResult(name="x", termination="optimal", solution="infeasible", objective=1.0,
                            bound=1.0, bound_certified=True, wall_s=0.1, controls=np.zeros((1, 1, 2)))
    assert not rejected.proved_optimal and not rejected.has_plan
    infeasible = MethodResult(name="x", termination="infeasible", solution="none", objective=None,
                              bound=math.inf, bound_certified=True, wall_s=0.1)
    assert infeasible.proved_infeasible and not infeasible.has_plan


def test_heuristic_row_and_recheck_agree_with_the_evaluator(tiny):
    from minlp_track.planning.nelder_mead import NelderMeadPlanner

    plan = NelderMeadPlanner(starts=2, max_evaluations=200).plan(tiny, np.random.default_rng(0))
    row = from_plan(plan)
    assert row.termination is TerminationCondition.EVALUATION_LIMIT
    assert row.solution is plan.solution and row.has_plan == plan.feasible
    check = recheck(tiny, plan.controls)
    assert check.objective == pytest.approx(plan.objective, rel=1e-12) and check.feasible == plan.feasible
    assert check.solution(proved_optimal=True) is (SolutionStatus.OPTIMAL if plan.feasible
                                                   else SolutionStatus.INFEASIBLE)


def test_plan_result_refuses_a_word_outside_the_vocabulary():
    with pytest.raises(ValueError):
        PlanResult("m", "fails the window's check", 1.0, {}, np.zeros((1, 1, 2)), np.zeros((1, 2, 2)), 1, 0.0)


def _package_modules() -> dict[str, Path]:
    modules = {}
    for path in PACKAGE.rglob("*.py"):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        modules[".".join(parts)] = path
    return modules


def _runtime_nodes(tree: ast.AST) -> list[ast.AST]:
    """Every node except those under ``if TYPE_CHECKING:`` (imports for annotations only)."""
    out: list[ast.AST] = []
    todo = [tree]
    while todo:
        node = todo.pop()
        out.append(node)
        test = getattr(node, "test", None)
        if isinstance(node, ast.If) and getattr(test, "id", getattr(test, "attr", "")) == "TYPE_CHECKING":
            todo.extend(node.orelse)
            continue
        todo.extend(ast.iter_child_nodes(node))
    return out


def import_graph(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the package modules it imports at run time (module level or inside functions;
    not under ``TYPE_CHECKING``). ``from pkg import sub`` is an edge to the submodule ``pkg.sub``,
    not to ``pkg``'s ``__init__``."""
    graph: dict[str, set[str]] = {}
    for mod, path in modules.items():
        pkg = mod.split(".") if path.name == "__init__.py" else mod.split(".")[:-1]
        edges: set[str] = set()
        for node in _runtime_nodes(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                base = pkg[: len(pkg) - node.level + 1] if node.level else []
                name = ".".join([*base, *(node.module.split(".") if node.module else [])])
                for alias in node.names:
                    sub = f"{name}.{alias.name}"
                    edges.add(sub if sub in modules else name)
            elif isinstance(node, ast.Import):
                edges.update(a.name for a in node.names)
        graph[mod] = {e for e in edges if e in modules and e != mod}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                return [*stack[stack.index(n):], n]
            if n not in state and (found := visit(n)):
                return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state and (found := visit(m)):
            return found
    return None


def test_the_package_import_graph_has_no_cycle():
    graph = import_graph(_package_modules())
    assert "minlp_track.exact.results" in graph["minlp_track.exact.solvers.scip"]  # the graph sees imports
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def test_the_cycle_finder_finds_a_cycle():
    graph = import_graph(_package_modules())
    graph["minlp_track.core.status"] = {"minlp_track.exact.results"}  # results imports status
    assert find_cycle(graph) is not None


def test_the_status_module_and_the_result_records_sit_below_every_driver():
    graph = import_graph(_package_modules())
    assert not graph["minlp_track.core.status"]
    drivers = {"minlp_track.exact.solvers.scip", "minlp_track.exact.solvers.casadi_local",
               "minlp_track.exact.branch_bound", "minlp_track.methods.exact_planner",
               "minlp_track.exact.information_bound"}
    assert not graph["minlp_track.exact.results"] & (drivers | {"minlp_track.exact"})
