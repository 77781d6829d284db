"""The command line loads only what a command runs: ``--help`` (of the program and of every
command), ``--version`` and ``scenario`` import no Pyomo, CasADi, Dask nor any solver's module.

Each case runs in a fresh interpreter, whose ``sys.modules`` after the command is the proof (in
this process a test before may have imported them already)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

#: What no command may load unless it runs a method or a sweep that needs it.
HEAVY = frozenset({"pyomo", "casadi", "dask", "distributed", "pyscipopt", "maingopy", "gurobipy"})
def _commands() -> tuple[str, ...]:
    """Every command the parser declares (a new one is covered without editing this file)."""
    import argparse

    from minlp_track.cli.parser import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return tuple(sub.choices)


COMMANDS = _commands()


def _loaded(argv: list[str], cwd: Path, prelude: str = "") -> tuple[int, set[str]]:
    """The exit status of ``minlp-track ARGV`` and the top-level packages loaded when it ended."""
    code = (f"{prelude}\n"
            "import contextlib, io, json, sys\n"
            "from minlp_track.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            f"    status = main({argv!r})\n"
            "print(json.dumps([status, sorted({m.partition('.')[0] for m in sys.modules})]))\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True,
                          check=True, timeout=300)
    status, modules = json.loads(done.stdout.splitlines()[-1])
    return status, set(modules)


@pytest.mark.parametrize("argv", [["--help"], ["--version"], ["scenario"],
                                  *([command, "--help"] for command in COMMANDS)],
                         ids=" ".join)
def test_command_line_imports_no_solver_stack(argv: list[str], tmp_path: Path):
    status, modules = _loaded(argv, tmp_path)
    assert status == 0
    assert not modules & HEAVY, f"minlp-track {' '.join(argv)} imported {sorted(modules & HEAVY)}"


def test_the_check_sees_a_heavy_import(tmp_path: Path):
    # the same probe with CasADi imported first: what the test above looks for is visible
    status, modules = _loaded(["--help"], tmp_path, prelude="import casadi")
    assert status == 0 and "casadi" in modules
