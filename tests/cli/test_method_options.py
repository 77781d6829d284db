"""The methods on the command line: ``gap --method``, ``export --method`` and ``--planner`` take the
registry's names, the old flags are aliases, a method that cannot run is refused in one line with
its install hint before any work, and ``minlp-track methods`` lists the registry."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from minlp_track.cli import build_parser, main
from minlp_track.methods import registry

HEURISTIC, BNB = "heuristic (multi-start Nelder-Mead)", "branch and bound on the controls"
HEAVY = frozenset({"pyomo", "casadi", "pyscipopt", "maingopy", "gurobipy", "dask", "distributed"})


def _gap_json(tmp_path: Path, window: Path, *options: str) -> dict:
    out = tmp_path / f"gap{len(list(tmp_path.iterdir()))}.json"
    assert main(["gap", "--window", str(window), "--json", str(out), *options]) == 0
    return json.loads(out.read_text())


def _rows(data: dict) -> list[tuple]:
    """The rows without their times (the same methods give the same rows)."""
    return [tuple((k, v) for k, v in m.items() if k != "wall_s") for m in data["methods"]]


def test_gap_without_a_pyomo_method_imports_no_pyomo(tmp_path):
    code = ("import contextlib, io, json, sys\nfrom minlp_track.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):\n"
            "    status = main(['gap', '--horizon', '1', '--node-limit', '20'])\n"
            "print(json.dumps([status, sorted({m.partition('.')[0] for m in sys.modules})]))\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                          check=True, timeout=600)
    status, modules = json.loads(done.stdout.splitlines()[-1])
    assert status == 0 and not set(modules) & HEAVY, sorted(set(modules) & HEAVY)


def test_the_old_flags_are_aliases_of_method(tiny, tmp_path):
    window = tiny.save(tmp_path / "w.json")
    default = _gap_json(tmp_path, window, "--node-limit", "30")
    assert _rows(_gap_json(tmp_path, window, "--method", "bnb", "--node-limit", "30")) == _rows(default)
    assert [m["name"] for m in default["methods"]] == [HEURISTIC, "information bound", BNB]
    bare = _gap_json(tmp_path, window, "--no-branch-bound")
    assert _rows(_gap_json(tmp_path, window, "--method", "information")) == _rows(bare)
    assert len(bare["methods"]) == 2


@pytest.mark.solver
def test_method_lists_solvers_in_the_registry_s_order_whatever_their_order(tiny, tmp_path):
    window = tiny.save(tmp_path / "w.json")
    flags = _gap_json(tmp_path, window, "--casadi", "--polish", "--node-limit", "30", "--time-limit", "60")
    named = _gap_json(tmp_path, window, "--method", "bonmin,ipopt", "--method", "polish,bnb",
                      "--node-limit", "30", "--time-limit", "60")
    assert [m["name"] for m in named["methods"]] == [m["name"] for m in flags["methods"]] == [
        HEURISTIC, "information bound", "heuristic + Ipopt polish (local, CasADi native)", BNB,
        "Ipopt (continuous relaxation, local)", "Bonmin B-BB (local on this nonconvex MINLP)"]
    for a, b in zip(named["methods"], flags["methods"], strict=True):  # the same values, run again
        assert [a[k] for k in ("objective", "bound", "termination")] == [
            b[k] for k in ("objective", "bound", "termination")]


@pytest.mark.parametrize(("argv", "said"), [
    (["gap", "--method", "cplex"], "'cplex' is no method; the methods are heuristic, aimed"),
    (["gap", "--method", ","], "--method ',': name a method"),
    (["gap", "--method", "scip", "--node-limit", "5"],
     "--node-limit: set the branch and bound, which --method leaves out (bnb)"),
    (["gap", "--method", "bnb", "--scip-settings", "x.set"], "--scip-settings: set SCIP, which runs only"),
    (["export", "--method", "gurobi", "--out", "{dir}/lib"], "--method gurobi: not a certifier of the"),
    (["export", "--method", "heuristic", "--out", "{dir}/lib"], "--method heuristic: not a certifier"),
])
def test_a_method_that_does_not_fit_is_one_line(argv, said, tmp_path, capsys):
    assert main([a.replace("{dir}", str(tmp_path)) for a in argv]) == 2
    err = capsys.readouterr().err
    assert said in err.strip().splitlines()[-1], err  # one line (after argparse's usage, if its own)
    assert not (tmp_path / "lib").exists()  # refused before any work


@pytest.mark.parametrize(("argv", "package", "hint"), [
    (["gap", "--horizon", "1", "--method", "scip"], "pyscipopt", "pip install pyscipopt"),
    (["gap", "--horizon", "1", "--casadi"], "casadi", "pip install casadi"),
    (["gap", "--horizon", "1", "--method", "polish"], "casadi", "pip install casadi"),
    (["export", "--horizon", "1", "--method", "maingo", "--out", "{dir}/lib"], "maingopy",
     "minlp-track[maingo]"),
])
def test_a_method_not_installed_is_refused_with_its_hint_before_any_work(argv, package, hint, tmp_path,
                                                                        capsys, monkeypatch):
    import minlp_track.loop.simulation as simulation

    real = registry.installed
    monkeypatch.setattr(registry, "installed", lambda m: m != package and real(m))

    def no_work(*args, **kwargs):
        raise AssertionError("work started before the methods were checked")

    monkeypatch.setattr(simulation, "window_at", no_work)
    assert main([a.replace("{dir}", str(tmp_path)) for a in argv]) == 2
    err = capsys.readouterr().err
    assert hint in err and len(err.strip().splitlines()) == 1, err


def test_the_choices_are_the_registry_s():
    from minlp_track.loop.planners import PLANNER_NAMES, TIMED_PLANNERS
    from minlp_track.methods.registry import Capability
    from minlp_track.studies.export import OPTIONAL_CERTIFIERS

    flies = tuple(s.name for s in registry.specs(Capability.FLIES_LOOP))
    assert PLANNER_NAMES == flies == ("heuristic", "aimed", "polish", "aimed-polish", "bnb", "scip")
    assert set(TIMED_PLANNERS) == {"polish", "aimed-polish", "bnb", "scip"}
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    simulate = sub.choices["simulate"]
    planner = next(a for a in simulate._actions if a.dest == "planner")  # (outside planners too: no choices)
    assert planner.help.startswith(", ".join(flies) + ", or an outside planner")
    export = next(a for a in sub.choices["export"]._actions if a.dest == "method")
    assert export.help.endswith(", ".join(OPTIONAL_CERTIFIERS))
    gap = next(a for a in sub.choices["gap"]._actions if a.dest == "method")
    assert gap.help.endswith(", ".join(n for n in registry.names() if n not in ("heuristic", "information")))


def test_methods_lists_every_method_with_its_availability_and_version(capsys, monkeypatch):
    real = registry.installed
    monkeypatch.setattr(registry, "installed", lambda m: m != "maingopy" and real(m))
    assert main(["methods", "--verbose"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0].split() == ["method", "does", "availability", "version"]
    table = {line.split()[0]: line for line in lines[1:len(registry.names()) + 1]}
    assert list(table) == list(registry.names())
    assert "missing" in table["maingo"] and "maingo: missing: install it with" in out
    assert "loop, plan, certified bound, warm start, node limit" in table["bnb"]
    assert "available" in table["heuristic"] and "minlp-track" in table["heuristic"]
    assert registry.get("scip").summary in out
