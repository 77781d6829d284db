"""The public API of ``import minlp_track``: cheap to import, and every listed name resolves."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import minlp_track

ROOT = Path(__file__).resolve().parents[2]

#: What ``import minlp_track`` must not load: the compiled kernels (and numba), the modelling and
#: solver layers, Dask, and the plotting and file-format stacks.
HEAVY = ("numba", "minlp_track.kernels", "pyomo", "pyscipopt", "casadi", "maingopy", "gurobipy", "dask",
         "distributed", "matplotlib", "xarray", "scipy", "stonesoup")

PUBLIC = ["Scenario", "ScenarioError", "default_scenario", "load_scenario", "scenario_from_dict",
          "line_of_sight", "Window", "load_window", "window_at", "evaluate", "NelderMeadPlanner",
          "AimedPlanner", "information_bound", "branch_and_bound", "solve_scip", "run_gap", "simulate",
          "__version__"]


def _loaded_after(code: str) -> list[str]:
    """The modules loaded in a fresh interpreter after running ``code``."""
    probe = f"import sys\n{code}\nimport json\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.splitlines()[-1])


def _heavy(modules: list[str]) -> list[str]:
    return [m for m in modules if any(m == h or m.startswith(h + ".") for h in HEAVY)]


def test_import_minlp_track_loads_nothing_heavy():
    assert _heavy(_loaded_after("import minlp_track")) == []


def test_the_probe_sees_a_heavy_import():
    """The check can fail: a public name that needs the kernels loads them."""
    assert "minlp_track.kernels" in _heavy(_loaded_after("import minlp_track\nminlp_track.evaluate"))


def test_every_public_name_resolves_to_the_object_its_module_defines():
    import importlib

    assert sorted(minlp_track.__all__) == sorted(PUBLIC)
    listed = dir(minlp_track)
    for name in PUBLIC:
        assert name in listed
        value = getattr(minlp_track, name)
        if name == "__version__":
            assert value == importlib.import_module("minlp_track.core.version").__version__
            continue
        assert value is getattr(importlib.import_module(value.__module__), name)
        assert value.__module__.startswith("minlp_track.")


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        minlp_track.nonexistent  # noqa: B018
