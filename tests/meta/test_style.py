"""The code base passes its linter and type checker (ruff and mypy, configured in pyproject.toml)."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(importlib.util.find_spec("ruff") is None,
                    reason="ruff not installed (pip install '.[test]')")
def test_ruff_check_passes():
    cmd = [sys.executable, "-m", "ruff", "check", "minlp_track", "tests", "benchmarks"]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.slow
@pytest.mark.skipif(importlib.util.find_spec("mypy") is None,
                    reason="mypy not installed (pip install '.[test]')")
def test_mypy_passes_on_the_library():
    # exactly `mypy minlp_track` with pyproject's [tool.mypy] (untyped defs refused in the library)
    cmd = [sys.executable, "-m", "mypy", "minlp_track", "--no-incremental"]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.skipif(importlib.util.find_spec("ruff") is None,
                    reason="ruff not installed (pip install '.[test]')")
def test_complexity_ceiling_is_enforced():
    """pyproject's C901 ceiling (the library's most complex function when it was set) is in force:
    a function one branch beyond it is refused."""
    ceiling = 12
    probe = "def f(x: int) -> int:\n" + "".join(
        f"    if x == {i}:\n        return {i}\n" for i in range(ceiling)) + "    return -1\n"
    cmd = [sys.executable, "-m", "ruff", "check", "--select", "C901", "--stdin-filename",
           "minlp_track/_probe.py", "-"]
    result = subprocess.run(cmd, cwd=ROOT, input=probe, capture_output=True, text=True)
    assert result.returncode == 1 and f"({ceiling + 1} > {ceiling})" in result.stdout, result.stdout


def test_no_source_file_holds_control_characters():
    """A docstring written without its ``r`` prefix once turned ``\\frac``, ``\\tau`` and ``\\big``
    into a form feed, a tab and a backspace in the source (and in the rendered maths)."""
    bad = []
    for p in sorted((ROOT / "minlp_track").rglob("*.py")):
        for lineno, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1):
            if any(c in line for c in "\x08\x0b\x0c\t"):
                bad.append(f"{p.relative_to(ROOT)}:{lineno}")
    assert not bad, "control characters in: " + ", ".join(bad)
