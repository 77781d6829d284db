"""The registry of methods: names, capabilities, availability without imports, outside methods."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from minlp_track.core.errors import SolverMissingError
from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.results import MethodResult
from minlp_track.methods import registry
from minlp_track.methods.registry import Availability, AvailabilityState, Capability, MethodSpec


def test_every_built_in_method_is_declared_by_its_module_in_report_order():
    assert registry.names()[:2] == ("heuristic", "aimed")
    for name, module in registry.BACKENDS.items():
        spec = registry.get(name)
        assert spec.name == name and spec.run.__module__ == module  # its entry point beside its spec
        assert spec.label and spec.short and spec.summary
        assert spec.has(Capability.FLIES_LOOP) == (spec.planner is not None)
    gap_order = [n for n in registry.names() if n != "aimed"]
    assert gap_order == ["heuristic", "information", "polish", "aimed-polish", "bnb", "scip", "maingo",
                         "gurobi", "ipopt", "bonmin"]


def test_the_labels_are_the_drivers_row_names():
    from minlp_track.exact.branch_bound import BRANCH_AND_BOUND_NAME
    from minlp_track.exact.polish import POLISH_NAME, POLISH_SOLVER
    from minlp_track.exact.results import HEURISTIC_NAME
    from minlp_track.exact.solvers.casadi_local import CASADI_LABELS

    assert registry.get("heuristic").label == HEURISTIC_NAME
    assert registry.get("bnb").label == BRANCH_AND_BOUND_NAME
    assert registry.get("polish").label == POLISH_NAME
    assert registry.get("polish").solver == registry.get("aimed-polish").solver == POLISH_SOLVER
    assert {n: registry.get(n).label for n in CASADI_LABELS} == CASADI_LABELS


def test_listing_the_methods_imports_no_solver():
    code = ("import sys\nfrom minlp_track.methods import registry\n"
            "for s in registry.specs():\n    s.availability(); s.version()\n"
            "heavy = {'pyomo', 'casadi', 'pyscipopt', 'maingopy', 'gurobipy', 'dask'}\n"
            "print(sorted(heavy & {m.split('.')[0] for m in sys.modules}))")
    env_free = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                              env={"PATH": "", "GRB_LICENSE_FILE": ""})
    assert env_free.stdout.strip() == "[]", env_free.stderr


def test_a_missing_package_is_the_install_hint_before_any_work(monkeypatch):
    real = registry.installed
    monkeypatch.setattr(registry, "installed", lambda m: m != "pyscipopt" and real(m))
    found = registry.get("scip").availability()
    assert found.state is AvailabilityState.MISSING and "pip install pyscipopt" in found.reason
    with pytest.raises(SolverMissingError, match=r"scip \(SCIP\) is not available: .*pip install pyscipopt"):
        registry.resolve(["bnb", "scip"])
    assert [s.name for s in registry.resolve(["scip", "bnb"], refuse_missing=False)] == ["bnb", "scip"]


def test_an_unknown_method_is_refused_naming_the_methods():
    with pytest.raises(ValueError, match="method 'cplex': no such method; the methods are heuristic, aimed"):
        registry.resolve(["cplex"])


def test_gurobi_s_pip_licence_is_a_limited_availability(monkeypatch):
    monkeypatch.delenv("GRB_LICENSE_FILE", raising=False)
    monkeypatch.setattr(registry, "distribution_version", lambda name: "12.0.1")
    monkeypatch.setattr(registry, "installed", lambda m: True)
    import minlp_track.methods.global_solvers as gs

    monkeypatch.setattr(gs, "distribution_version", lambda name: "12.0.1")
    found = registry.get("gurobi").availability()
    assert found.state is AvailabilityState.LIMITED and "200 variables" in found.reason and found.usable
    monkeypatch.setattr(gs, "distribution_version", lambda name: "11.0.3")
    found = registry.get("gurobi").availability()
    assert found.state is AvailabilityState.MISSING and "11.0.3 is too old" in found.reason


def _constant_plan(window, request) -> MethodResult:
    controls = np.asarray(request.start if request.start is not None else (window.control_bounds()[0]))
    from minlp_track.exact.results import recheck

    check = recheck(window, controls)
    return MethodResult(name="constant", termination=TerminationCondition.COMPLETED,
                        solution=check.solution(), objective=check.objective, bound=None,
                        bound_certified=False, wall_s=0.0,
                        controls=controls)


def test_a_method_from_outside_is_registered_once_and_runs_through_the_contract(tiny):
    spec = MethodSpec(name="constant", label="the slowest plan", short="constant",
                      capabilities=Capability.PLAN | Capability.LOCAL_VALUE, run=_constant_plan,
                      summary="every UAV at its least speed, straight on")
    try:
        assert registry.register(spec) is spec
        with pytest.raises(ValueError, match="method 'constant' is registered already"):
            registry.register(spec)
        with pytest.raises(ValueError, match="method 'scip' is registered already"):
            registry.register(MethodSpec(name="scip", label="x", short="x", capabilities=Capability.PLAN,
                                         run=_constant_plan, summary="x"))
        assert registry.names()[-1] == "constant" and registry.get("constant") is spec
        row = spec.solve(tiny, time_limit_s=1.0)
        assert row.solution in (SolutionStatus.FEASIBLE, SolutionStatus.INFEASIBLE)
        assert row.controls is not None
        with pytest.raises(ValueError, match="settings of 'constant': 'x': it takes no settings"):
            spec.solve(tiny, settings={"x": 1})
        from minlp_track.studies.gap import run_gap

        report = run_gap(tiny, ("constant",), settings={"heuristic": {"starts": 1, "max_evaluations": 20}})
        assert [m.name for m in report.methods] == ["heuristic (multi-start Nelder-Mead)",
                                                    "information bound", "constant"]
    finally:
        registry.unregister("constant")
    assert "constant" not in registry.names()
    with pytest.raises(ValueError, match="built in"):
        registry.unregister("bnb")


def test_a_method_that_raises_is_its_error_row_and_an_interrupt_its_interrupted_row(tiny):
    def boom(window, request):
        raise RuntimeError("the solver process ended with exit code -11")

    def stop(window, request):
        raise KeyboardInterrupt

    failing = MethodSpec(name="failing", label="a failing method", short="failing",
                         capabilities=Capability.PLAN, run=boom, summary="fails")
    row = failing.solve(tiny)
    assert row.termination is TerminationCondition.ERROR and "exit code -11" in row.message
    stopped = MethodSpec(name="stopped", label="a stopped method", short="stopped",
                         capabilities=Capability.PLAN, run=stop, summary="stops")
    row = stopped.solve(tiny)
    assert row.termination is TerminationCondition.INTERRUPTED and "before it answered" in row.message


def test_a_signal_while_the_method_announces_itself_is_its_interrupted_row(tiny):
    """The progress line is printed inside the protected call: a signal that lands while it is
    printed (a terminal's SIGINT, the StopSignal of SIGTERM) is the row's interrupt, not an
    exception that loses the report (seen: gap's table lost to a SIGTERM during 'branch and
    bound on the controls (time limit ...)')."""
    def stop_while_saying(_line):
        raise KeyboardInterrupt

    bnb = registry.get("bnb")
    row = bnb.solve(tiny, time_limit_s=1.0, node_limit=5, progress=stop_while_saying)
    assert row.termination is TerminationCondition.INTERRUPTED


def test_bad_specs_are_refused():
    with pytest.raises(ValueError, match="name = 'a b'"):
        MethodSpec(name="a b", label="x", short="x", capabilities=Capability.PLAN, run=_constant_plan,
                   summary="x")
    with pytest.raises(ValueError, match="needs its planner factory"):
        MethodSpec(name="ab", label="x", short="x", capabilities=Capability.FLIES_LOOP, run=_constant_plan,
                   summary="x")
    with pytest.raises(TypeError, match="is not a MethodSpec"):
        registry.register("scip")  # type: ignore[arg-type]


def test_availability_reads_as_a_sentence():
    assert str(Availability.available()) == "available"
    assert str(Availability.limited("the pip licence")) == "limited: the pip licence"
    assert not Availability.missing("pip install x").usable


def test_a_registered_planner_flies_the_loop_by_name():
    from minlp_track.loop.planners import PLANNER_NAMES, make_planner, planner_names
    from minlp_track.planning.nelder_mead import NelderMeadPlanner

    def cheap(options):
        return NelderMeadPlanner(starts=1, max_evaluations=options.evaluations, name="cheap")

    spec = MethodSpec(name="cheap", label="one descent", short="cheap",
                      capabilities=Capability.PLAN | Capability.FLIES_LOOP, run=_constant_plan, planner=cheap,
                      summary="one Nelder-Mead descent")
    with pytest.raises(ValueError, match="planner = 'cheap': must be one of heuristic, aimed"):
        make_planner("cheap")
    registry.register(spec)
    try:
        assert planner_names()[-1] == "cheap" and "cheap" not in PLANNER_NAMES  # (the built-in choices)
        planner = make_planner("cheap", evaluations=30)
        assert planner.name == "cheap" and planner.max_evaluations == 30
    finally:
        registry.unregister("cheap")
