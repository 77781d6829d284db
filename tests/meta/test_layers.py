"""The package is a stack of layers, one folder each, and every import points down the stack.

A module may import only from its own layer or a layer listed before it in :data:`LAYERS`. Every
import counts: at module level, inside functions, under ``if TYPE_CHECKING:``, relative or
absolute, and ``importlib.import_module("...")`` with a literal name. The package root
(``minlp_track/__init__.py``, the lazily loaded public names) stands above every layer; a layer
that imported it would import everything. Outside the layers, the top level holds only
``__init__.py``, ``examples.py`` (the fixtures of tests and documentation, just above the closed
loop whose window builder it uses) and ``__main__.py``.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "minlp_track"
ROOT = "minlp_track"

#: The layers, bottom first: each may import from itself and from those before it.
LAYERS = (
    "core",        # vocabulary: errors, validation, statuses, file output, signals, constants
    "kernels",     # compiled numba code
    "world",       # scenario, geometry, dynamics, sensing, importance
    "estimation",  # tracking, fusion, metrics
    "problem",     # the planning window and its evaluator
    "planning",    # the planner interface and the heuristics
    "exact",       # formulations, bounds, solver drivers
    "methods",     # the registry of methods, their contract, the exact planner
    "loop",        # the closed loop, Dask, planners by name
    "examples",    # fixtures (a module, not a folder)
    "studies",     # gap, export, census, experiment, their files
    "plots",       # figures
    "interop",     # Stone Soup
    "cli",         # the command line
)
TOP_LEVEL_FILES = {"__init__.py", "examples.py", "__main__.py"}


def package_modules(package: Path = PACKAGE) -> dict[str, Path]:
    """Module name -> file, for every ``.py`` file of the package."""
    out = {}
    for path in sorted(package.rglob("*.py")):
        parts = list(path.relative_to(package.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def imports_of(module: str, is_package: bool, source: str, known: set[str]) -> list[tuple[int, str]]:
    """``(line, imported module)`` for every package import in ``source``, anywhere in it.

    ``from pkg import name`` is an import of ``pkg.name`` when that is a module, else of ``pkg``.
    """
    here = module.split(".") if is_package else module.split(".")[:-1]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            base = here[: len(here) - node.level + 1] if node.level else []
            target = ".".join([*base, *(node.module.split(".") if node.module else [])])
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                out.append((node.lineno, sub if sub in known else target))
        elif isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif (isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", ""))
              == "import_module" and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)):
            out.append((node.lineno, node.args[0].value))
    return [(line, m) for line, m in out if m == ROOT or m.startswith(ROOT + ".")]


def layer_of(module: str) -> int | None:
    """The index of ``module``'s layer in :data:`LAYERS`; the root package is above all of them;
    None for a module outside every layer."""
    if module == ROOT:
        return len(LAYERS)
    first = module.split(".")[1]
    return LAYERS.index(first) if first in LAYERS else None


def violations(modules: dict[str, tuple[bool, str]]) -> list[str]:
    """Every import of ``modules`` (name -> (is a package's ``__init__``, source)) that points to a
    higher layer, or to or from a module outside every layer."""
    known = set(modules)
    bad = []
    for module, (is_package, source) in sorted(modules.items()):
        own = layer_of(module)
        for line, target in imports_of(module, is_package, source, known):
            theirs = layer_of(target)
            if own is None or theirs is None or theirs > own:
                where = "outside the layers" if theirs is None else f"layer {LAYERS[theirs]}" \
                    if theirs < len(LAYERS) else "the package root"
                mine = "outside the layers" if own is None else \
                    (LAYERS[own] if own < len(LAYERS) else "the package root")
                bad.append(f"{module}:{line} ({mine}) imports {target} ({where})")
    return bad


def stray_modules(package: Path = PACKAGE) -> list[str]:
    """Top-level files other than :data:`TOP_LEVEL_FILES`, and folders of Python code that are not
    a layer."""
    out = []
    for path in sorted(package.iterdir()):
        if path.is_file() and path.suffix == ".py" and path.name not in TOP_LEVEL_FILES:
            out.append(path.name)
        elif path.is_dir() and path.name not in LAYERS and any(path.rglob("*.py")):
            out.append(path.name + "/")
    return out


def _sources() -> dict[str, tuple[bool, str]]:
    return {m: (p.name == "__init__.py", p.read_text(encoding="utf-8")) for m, p in package_modules().items()}


def test_every_import_points_to_its_own_layer_or_a_lower_one():
    modules = _sources()
    assert len(modules) > 60 and "minlp_track.world.scenario" in modules  # it does read the package
    bad = violations(modules)
    assert not bad, "imports against the layer order " + " < ".join(LAYERS) + ":\n" + "\n".join(bad)


def test_every_layer_exists_and_every_module_is_in_one():
    assert stray_modules() == []
    for layer in LAYERS:
        assert (PACKAGE / layer / "__init__.py").is_file() or (PACKAGE / f"{layer}.py").is_file(), layer
    assert all(layer_of(m) is not None for m in package_modules())


def test_the_checks_find_a_wrong_way_import_in_each_form():
    """The checks can fail: a kernel module importing upwards at module level (relative), in a
    function (absolute), under TYPE_CHECKING and through importlib; a world module importing the
    package root; a stray top-level module and folder."""
    modules = _sources()
    modules["minlp_track.kernels._probe"] = (False, (
        "from typing import TYPE_CHECKING\n"
        "from ..world import geometry\n"
        "def f():\n"
        "    from minlp_track.studies.gap import run_gap\n"
        "if TYPE_CHECKING:\n"
        "    from ..cli import main\n"
        "import importlib\n"
        "importlib.import_module('minlp_track.plots.loop')\n"))
    modules["minlp_track.world._probe"] = (False, "from .. import simulate\nfrom .geometry import blocked\n")
    bad = violations(modules)
    assert [b.split(" imports ")[1].split(" ")[0] for b in bad] == [
        "minlp_track.world.geometry", "minlp_track.studies.gap", "minlp_track.cli",
        "minlp_track.plots.loop", "minlp_track"]
    assert all(b.startswith(("minlp_track.kernels._probe", "minlp_track.world._probe")) for b in bad)


def test_a_stray_module_or_folder_is_found(tmp_path):
    package = tmp_path / "minlp_track"
    (package / "core").mkdir(parents=True)
    (package / "core" / "__init__.py").write_text("")
    (package / "data").mkdir()
    (package / "data" / "scip.set").write_text("")  # data, not code: allowed
    (package / "helpers").mkdir()
    (package / "helpers" / "__init__.py").write_text("")
    for name in ("__init__.py", "examples.py", "stray.py"):
        (package / name).write_text("")
    assert stray_modules(package) == ["helpers/", "stray.py"]
