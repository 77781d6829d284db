"""The code base passes its linter (ruff, configured in pyproject.toml)."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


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
    cmd = [sys.executable, "-m", "mypy", "minlp_track", "--ignore-missing-imports", "--no-incremental"]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
